"""Every question and refusal reference resolution asks, in full: its kind, status, the step
it is about (the second step here, so that a question about the wrong step is seen), its
subject, its context, its words and its proposals; and the lines it adds to the plan's
explanation when it chooses.

The dialogue answers a question by its kind, subject, step and context, and the operator
reads its words: a question with any of them wrong is a wrong question. Written from the
mutation run of ``references.py`` (2026-12-25), whose survivors were questions with a field
dropped or changed that no test looked at.
"""

from __future__ import annotations

from typing import Any

import pytest

from semmem.grounding.model import Grounding
from semmem.memory.embedded import EmbeddedStore
from semmem.memory.validation import Validator
from semmem.records import PerceivedObject
from tests.grounding.test_decisions import BOX, SCREW, Table, nut, table, thing

FIRST = "pick the red screw, then "
"""A first step, so that every question below is about step 1."""

# the robot's view of the table: y is left, x is away from the robot
GREEN = "nut_1 (green, centre left, at (0.40, 0.10))"
BLUE = "nut_2 (blue, centre middle, at (0.30, 0.00))"
RED = "nut_3 (red, centre right, at (0.45, -0.10))"


@pytest.fixture
def t(memory: EmbeddedStore, validator: Validator) -> Table:
    """Two boxes of one size, three nuts, a red screw and a washer of unknown size."""
    t = table(memory, validator, thing("Box", 0.55, -0.25, 0.025, BOX),
              thing("Box", 0.55, 0.25, 0.025, BOX, "blue"),
              nut(0.40, 0.10, "green"), nut(0.30, 0.0, "blue"), nut(0.45, -0.10, "red"),
              thing("Screw", 0.25, 0.25, SCREW[2] / 2, SCREW, "red"),
              PerceivedObject(position=(0.35, -0.20, 0.003), type="Washer", color="black"))
    assert t.names == {("Box", "gray"): "box_1", ("Box", "blue"): "box_2",
                       ("Nut", "green"): "nut_1", ("Nut", "blue"): "nut_2",
                       ("Nut", "red"): "nut_3", ("Screw", "red"): "screw_1",
                       ("Washer", "black"): "washer_1"}
    return t


def asked(t: Table, text: str, *previous: str) -> dict[str, Any]:
    """The question of ``text`` as a record; nothing past the first step is planned."""
    g = t.plan(text, *previous)
    assert g.question is not None, [s.target.name for s in g.steps]
    assert [s.target.name for s in g.steps] == (["screw_1"] if text.startswith(FIRST) else [])
    q = g.question
    return {"kind": q.kind, "status": q.status, "step": q.step, "subject": q.subject,
            "context": dict(q.context), "text": q.text,
            "proposals": [(p.answer, p.targets, p.reason) for p in q.proposals]}


def said(g: Grounding) -> list[str]:
    """The explanation past the first step's three lines (actor, screw, action)."""
    assert g.explanation[0] == "actor: yumi_1 (YuMi)"
    return [line for line in g.explanation[1:]
            if "red screw" not in line and "pick Screw" not in line]


def record(kind: str, status: str, subject: str | None, text: str,
           proposals: list[tuple[str, tuple[str, ...], str]] | None = None,
           context: dict[str, Any] | None = None, step: int = 1) -> dict[str, Any]:
    return {"kind": kind, "status": status, "step": step, "subject": subject,
            "context": context or {}, "text": text, "proposals": proposals or []}


NUTS = [("nut_1", ("nut_1",), "green, centre left, at (0.40, 0.10)"),
        ("nut_2", ("nut_2",), "blue, centre middle, at (0.30, 0.00)"),
        ("nut_3", ("nut_3",), "red, centre right, at (0.45, -0.10)")]
AGAIN = " Say the instruction again naming the one you mean."

QUESTIONS = [
    ("pick the sprocket", record(
        "unknown_noun", "unknown_concept", "sprocket",
        "I do not know what a 'sprocket' is. Answer with the type it is another word for "
        "(e.g. 'nut'), or say what kind of thing it is: 'a sprocket is a part'.")),
    ("pick the nut under the table", record(
        "ambiguous", "refused", "table",
        "Nothing I can reach is under the table: the table is the work surface everything "
        "lies on.")),
    ("pick the nut next to you", record(
        "ambiguous", "refused", "you",
        "I cannot tell what is near me: everything on the table is within reach. Say 'the "
        "nut closest to me' or name an object it is next to.")),
    ("pick the nut next to me", record(
        "ambiguous", "refused", "me",
        "I cannot tell what is near you: everything on the table is within reach. Say 'the "
        "nut closest to you' or name an object it is next to.")),
    ("pick the nut above you", record(
        "ambiguous", "refused", "you", "I cannot tell what is above me: name an object.")),
    ("pick the nut closest to the table", record(
        "ambiguous", "refused", "table",
        "Everything lies on the table: closest to which part of it? Name an object or say "
        "'closest to you'.")),
    ("pick the nut fourth closest to you", record(
        "closest_match", "no_match", "nut",
        "There is no fourth nut closest to me (the robot): only 3 fit (nut_2, nut_1, "
        "nut_3).")),
    ("pick the nut fourth furthest from me", record(
        "closest_match", "no_match", "nut",
        "There is no fourth nut furthest from you (across the table): only 3 fit (nut_2, "
        "nut_1, nut_3).")),
    ("pick those nuts", record(
        "ambiguous", "needs_answer", "those nuts",
        "I cannot see where you point: which ones do you mean by 'those nuts'? 3 fit: nut_1, "
        "nut_2, nut_3.", [("all", ("nut_1", "nut_2", "nut_3"), "all 3 that fit")])),
    ("pick that nut", record(
        "ambiguous", "needs_answer", "that nut",
        "I cannot see where you point: which one do you mean by 'that nut'? 3 fit: nut_1, "
        "nut_2, nut_3.", NUTS)),
    ("pick the same nut", record(
        "ambiguous", "no_match", "the same nut",
        "The same nut as what? No nut was mentioned before; name the one you mean.")),
    ("pick the second nut", record(
        "ambiguous", "needs_answer", "nut",
        "Counted from where? Say 'the second nut from the left' (or right, front, back, "
        "top, bottom).", NUTS)),
    ("pick the fourth nut from the left", record(
        "closest_match", "no_match", "nut",
        "There is no fourth nut from the left: only 3 fit (nut_1, nut_2, nut_3).")),
    ("pick the biggest washer", record(
        "ambiguous", "needs_answer", "biggest washer",
        "Which is the biggest washer? I do not know the size of washer_1.",
        [("washer_1", ("washer_1",), "centre right, at (0.35, -0.20)")])),
    ("pick the nut between the three boxes", record(
        "quantity", "needs_answer", "box",
        "You said 3 boxes, but I see only 2: box_1, box_2. Say the instruction again naming "
        "the ones you mean.", context={"role": "anchor"})),
    ("pick four nuts", record(
        "quantity", "needs_answer", "nut",
        "You asked for 4 nuts, but I see only 3: nut_1, nut_2, nut_3. Shall I take them?",
        [("yes", ("nut_1", "nut_2", "nut_3"), "the 3 that fit")])),
    ("pick two washers", record(
        "quantity", "needs_answer", "washer",
        "You asked for 2 washers, but I see only 1: washer_1. Shall I take it?",
        [("yes", ("washer_1",), "the 1 that fit")])),
    ("pick the nut", record(
        "ambiguous", "needs_answer", "nut",
        f"Which nut do you mean? 3 fit 'nut': {GREEN}; {BLUE}; {RED}.", NUTS)),
    ("pick the bolt", record(
        "closest_match", "no_match", "bolt", "I see no bolt, and nothing close to it.")),
    ("pick the yellow nut", record(
        "closest_match", "needs_answer", "yellow nut",
        "I see no yellow nut. The closest is nut_1: nut_1 is a green small nut; is green, not "
        "yellow. Do you mean it?",
        [(f"nut_{i}", (f"nut_{i}",), f"nut_{i} is a {c} small nut; is {c}, not yellow")
         for i, c in ((1, "green"), (2, "blue"), (3, "red"))], context={"type": "Nut"})),
    ("pick the nut next to the biggest box", record(
        "ambiguous", "needs_answer", "biggest box",
        "Which box do you mean? 2 fit 'biggest box': box_1 (gray, far right, at (0.55, "
        "-0.25)); box_2 (blue, far left, at (0.55, 0.25))." + AGAIN,
        context={"role": "anchor"})),
    ("pick the nut closest to the biggest box", record(
        "ambiguous", "needs_answer", "biggest box",
        "Which box do you mean? 2 fit 'biggest box': box_1 (gray, far right, at (0.55, "
        "-0.25)); box_2 (blue, far left, at (0.55, 0.25))." + AGAIN,
        context={"role": "anchor"})),
    ("pick the nut between the gray box and the biggest box", record(
        "ambiguous", "needs_answer", "biggest box",
        "Which box do you mean? 2 fit 'biggest box': box_1 (gray, far right, at (0.55, "
        "-0.25)); box_2 (blue, far left, at (0.55, 0.25))." + AGAIN,
        context={"role": "anchor"})),
    ("pick the nut between the gray box and the screw", record(
        "closest_match", "no_match", "screw",
        "I see no screw, and nothing close to it." + AGAIN, context={"role": "anchor"})),
]


@pytest.mark.parametrize(("text", "expected"), QUESTIONS, ids=[q[0] for q in QUESTIONS])
def test_a_question_about_the_second_step_is_asked_in_full(t: Table, text: str,
                                                          expected: dict[str, Any]) -> None:
    assert asked(t, FIRST + text) == expected


def test_a_pronoun_with_nothing_mentioned_is_asked_about(t: Table) -> None:
    assert asked(t, "pick it") == record(
        "ambiguous", "no_match", "it",
        "What does 'it' refer to? Nothing I can see was mentioned before.", step=0)
    assert said(t.plan("pick it", "nut_2")) == ["'it' -> nut_2 (mentioned before)",
                                                "YuMi pick Nut -> pick_nut, skill pick"]


def test_the_other_one_with_nothing_mentioned_is_refused(t: Table) -> None:
    assert asked(t, "pick the other nut") == record(
        "ambiguous", "refused", "nut",
        "'nut': other than which? Nothing was mentioned before; name the one you mean ('the "
        "red nut', 'the nut on the left').", step=0)


# ---------------------------------------------------------------- what a choice explains
def test_a_quantity_below_what_fits_says_which_it_took(t: Table) -> None:
    g = t.plan(FIRST + "pick two nuts")
    assert [s.target.name for s in g.steps] == ["screw_1", "nut_2", "nut_1"]
    assert said(g) == ["'nut' -> Nut: candidates nut_1, nut_2, nut_3",
                       "2 of 3: nut_2, nut_1 (nearest the robot first)",
                       "YuMi pick Nut -> pick_nut, skill pick",
                       "YuMi pick Nut -> pick_nut, skill pick"]


@pytest.mark.parametrize(("text", "chosen", "line"), [
    ("pick the nut closest to the gray box", "nut_3",
     "closest to box_1: nut_3 0.18 m, nut_2 0.35 m, nut_1 0.38 m -> nut_3"),
    ("pick the nut closest to the boxes", "nut_3",
     "closest to box_1, box_2: nut_3 0.18 m, nut_1 0.21 m, nut_2 0.35 m -> nut_3"),
    ("pick the nut furthest from me", "nut_2",
     "furthest from you (across the table): nut_2 0.90 m, nut_1 0.81 m, nut_3 0.76 m "
     "-> nut_2"),
    ("pick the nut second closest to you", "nut_1",
     "second closest to me (the robot): nut_2 0.30 m, nut_1 0.41 m, nut_3 0.46 m -> nut_1"),
])
def test_a_ranking_by_distance_says_the_distances(t: Table, text: str, chosen: str,
                                                  line: str) -> None:
    g = t.plan(FIRST + text)
    assert [s.target.name for s in g.steps] == ["screw_1", chosen]
    assert line in said(g)


def test_a_superlative_says_what_it_kept(memory: EmbeddedStore, validator: Validator) -> None:
    t = table(memory, validator, nut(0.30, 0.10, "green"),
              nut(0.30, -0.10, "red", dims=(0.02, 0.013, 0.0065)))
    g = t.plan("pick the biggest nut")
    assert [s.target.name for s in g.steps] == [t["Nut", "red"]]
    assert f"biggest: {t['Nut', 'red']}" in g.explanation


def test_a_superlative_exactly_5_percent_apart_is_level(memory: EmbeddedStore,
                                                        validator: Validator) -> None:
    """Volumes of 20 and 19 units of 2^-21 m^3 (each side a power of two times a small
    integer, so every product is exact): the 5 % tolerance holds at its edge."""
    unit = 2.0 ** -7
    t = table(memory, validator,
              nut(0.30, 0.10, "green", dims=(5 * unit, 4 * unit, unit)),         # 20 units
              nut(0.30, -0.10, "red", dims=(19 * unit / 4, 4 * unit, unit)),     # 19 units
              nut(0.40, 0.0, "blue", dims=(9 * unit / 2, 4 * unit, unit)))       # 18 units
    kind, _, offered = t.asks("pick the biggest nut")
    assert (kind, offered) == ("ambiguous", sorted([t["Nut", "green"], t["Nut", "red"]]))
    # 18 units is 10 % below: not level with 20
    assert t.targets("pick the nuts other than the biggest") == [t["Nut", "blue"]]


@pytest.mark.parametrize(("text", "lines"), [
    ("pick those nuts",
     ["'those nuts' -> Nut: candidates nut_1, nut_2, nut_3 (I cannot see where you point)"]),
    ("pick these three nuts",
     ["'those 3 nuts' -> Nut: candidates nut_1, nut_2, nut_3 (I cannot see where you point)",
      "'those 3 nuts': nut_1, nut_2, nut_3, the only nuts that fit"]),
    ("pick the second nut", ["'nut' -> Nut: candidates nut_1, nut_2, nut_3"]),
    ("pick the nut closest to the table", ["'nut' -> Nut: candidates nut_1, nut_2, nut_3"]),
])
def test_a_question_keeps_what_was_found_before_it(t: Table, text: str,
                                                   lines: list[str]) -> None:
    g = t.plan(FIRST + text)
    assert said(g)[:len(lines)] == lines


def test_a_demonstrative_that_fits_nothing_asks_about_its_own_step(t: Table) -> None:
    g = t.plan(FIRST + "pick that yellow nut")
    assert g.question is not None
    assert (g.question.kind, g.question.step) == ("closest_match", 1)
    assert said(g)[0] == ("'that yellow nut' -> Nut with color yellow: candidates none (I "
                          "cannot see where you point)")


def test_an_unknown_word_lists_the_objects_memory_could_not_type(
        memory: EmbeddedStore, validator: Validator) -> None:
    t = table(memory, validator, nut(0.40, 0.10, "red"),
              thing("NewObject", 0.35, -0.20, 0.01, (0.03, 0.03, 0.02), "green"))
    g = t.plan("pick the sprocket")
    assert g.question is not None and g.question.kind == "unknown_noun"
    assert g.question.text == (
        "I do not know what a 'sprocket' is. Answer with the type it is another word for "
        "(e.g. 'nut'), or say what kind of thing it is: 'a sprocket is a part'. I also see "
        "objects I do not know: new_obj_1 (green small new object).")


def _box_and_screws(memory: EmbeddedStore, validator: Validator) -> Table:
    """A red nut in the box; a green nut between the box and the blue screw; a black screw
    away from both."""
    return table(memory, validator, thing("Box", 0.45, -0.15, 0.025, BOX),
                 nut(0.45, -0.15, "red"), nut(0.45, 0.0, "green"),
                 thing("Screw", 0.45, 0.15, SCREW[2] / 2, SCREW, "blue"),
                 thing("Screw", 0.30, -0.40, SCREW[2] / 2, SCREW, "black"))


def test_between_an_anchor_and_any_of_a_second_one(memory: EmbeddedStore,
                                                   validator: Validator) -> None:
    """ "the screw" stands for either screw: the green nut is between the box and one."""
    t = _box_and_screws(memory, validator)
    assert t.names[("Screw", "blue")] == "screw_1"
    g = t.plan("pick the nut between the box and the screw")
    assert [s.target.name for s in g.steps] == [t["Nut", "green"]]
    assert (f"between box_1 and screw_1, box_1 and screw_2: {t['Nut', 'green']}"
            in g.explanation)
    # a pronoun as the second anchor is what was mentioned before
    assert t.targets("pick the nut between the box and it", "screw_1") == [t["Nut", "green"]]
    kind, _, _ = t.asks("pick the nut between the box and it", "screw_2")
    assert kind == "closest_match"


def test_not_in_the_box_that_leaves_nothing_says_so(memory: EmbeddedStore,
                                                    validator: Validator) -> None:
    t = _box_and_screws(memory, validator)
    g = t.plan("pick the red nut that is not in the box")
    assert g.question is not None and g.question.kind == "closest_match"
    assert "not in: none" in g.explanation
    assert g.question.text.startswith("I see no red nut not in the box. ")


def test_in_the_table_is_on_the_table(memory: EmbeddedStore, validator: Validator) -> None:
    t = _box_and_screws(memory, validator)
    assert t.targets("pick the nut in the table") == [t["Nut", "green"]]


def test_a_ranking_whose_anchor_is_the_only_candidate_asks(memory: EmbeddedStore,
                                                           validator: Validator) -> None:
    t = table(memory, validator, nut(0.40, 0.10, "red"),
              thing("Screw", 0.25, 0.25, SCREW[2] / 2, SCREW, "blue"))
    kind, status, offered = t.asks("pick the nut closest to the red nut")
    assert (kind, status, offered) == ("closest_match", "no_match", [])


def test_a_later_step_sees_where_an_earlier_one_put_the_object(
        memory: EmbeddedStore, validator: Validator) -> None:
    t = _box_and_screws(memory, validator)
    g = t.plan("put the red nut next to the black screw, then pick it")
    placed, picked = g.steps
    assert placed.target.name == picked.target.name == t["Nut", "red"]
    assert placed.target.position[:2] == (0.45, -0.15)
    x, y, _ = picked.target.position
    assert ((x - 0.30) ** 2 + (y + 0.40) ** 2) ** 0.5 < 0.1  # beside the black screw
