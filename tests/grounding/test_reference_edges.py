"""The branches of reference resolution that the mutation run of ``references.py`` found no
test for (2026-12-25): a rank past the end of a row or a ranking, a question about a
relation's anchor (not fitting, or not as many as its number says), demonstratives that fit
nothing or several, a negated list of types, and the closest match of a negated attribute.

Each test asserts the objects chosen, or that nothing is planned and what is asked.
"""

from __future__ import annotations

from dataclasses import replace

import pytest

from semmem.memory.embedded import EmbeddedStore
from semmem.memory.validation import Validator
from semmem.records import PerceivedObject
from tests.grounding.test_decisions import BOX, SCREW, Table, nut, table, thing

AGAIN = " Say the instruction again naming the one you mean."


def _row(memory: EmbeddedStore, validator: Validator) -> Table:
    """Three nuts in a row from the robot's left (y 0.10, 0.0, -0.10), a box and a screw."""
    return table(memory, validator, thing("Box", 0.55, -0.25, 0.025, BOX),
                 nut(0.40, 0.10, "green"), nut(0.30, 0.0, "blue"), nut(0.45, -0.10, "red"),
                 thing("Screw", 0.25, 0.25, SCREW[2] / 2, SCREW, "red"))


# --------------------------------------------------------------------- ranks past the end
def test_the_last_place_of_a_row_is_taken_and_one_past_it_is_asked(
        memory: EmbeddedStore, validator: Validator) -> None:
    t = _row(memory, validator)
    assert t.targets("pick the third nut from the left") == [t["Nut", "red"]]
    assert t.targets("pick the third nut from the right") == [t["Nut", "green"]]
    g = t.plan("pick the fourth nut from the left")
    assert g.steps == [] and g.question is not None
    assert (g.question.kind, g.question.status) == ("closest_match", "no_match")
    assert g.question.proposals == ()
    assert g.question.text == (f"There is no fourth nut from the left: only 3 fit "
                               f"({t['Nut', 'green']}, {t['Nut', 'blue']}, {t['Nut', 'red']}).")


@pytest.mark.parametrize(("rank", "said"), [
    ("tenth", "tenth"), ("11th", "11th"), ("12th", "12th"), ("13th", "13th"),
    ("21st", "21st"), ("22nd", "22nd"), ("103rd", "103rd"), ("111th", "111th")])
def test_a_place_far_past_the_end_is_named_as_it_was_said(
        memory: EmbeddedStore, validator: Validator, rank: str, said: str) -> None:
    t = _row(memory, validator)
    g = t.plan(f"pick the {rank} nut from the left")
    assert g.steps == [] and g.question is not None
    assert g.question.text == (f"There is no {said} nut from the left: only 3 fit "
                               f"({t['Nut', 'green']}, {t['Nut', 'blue']}, {t['Nut', 'red']}).")


def test_too_few_anchors_for_between_are_counted_and_asked_about(
        memory: EmbeddedStore, validator: Validator) -> None:
    t = _row(memory, validator)
    g = t.plan("pick the nut between the two boxes")
    assert g.steps == [] and g.question is not None
    assert (g.question.kind, g.question.subject) == ("quantity", "box")
    assert g.question.text == (f"You said 2 boxes, but I see only 1: {t['Box', 'gray']}. Say "
                               "the instruction again naming the ones you mean.")
    assert g.question.proposals == () and g.question.context == {"role": "anchor"}
    assert g.explanation[-1] == "'box': 1 fit, not 2"
    # more anchors than a question lists: ten by name and how many more
    nuts = [nut(0.30 + 0.05 * (i % 4), -0.15 + 0.1 * (i // 4), "blue") for i in range(12)]
    t = table(memory, validator, *nuts, thing("Screw", 0.25, 0.25, SCREW[2] / 2, SCREW, "red"))
    g = t.plan("pick the screw between the two nuts")
    assert g.question is not None and g.question.kind == "quantity"
    named = ", ".join(f"nut_{i}" for i in range(1, 11))
    assert g.question.text.startswith(f"You said 2 nuts, but I see 12: {named} and 2 more.")


def test_the_last_place_of_a_ranking_by_distance_is_taken_and_one_past_it_is_asked(
        memory: EmbeddedStore, validator: Validator) -> None:
    # from the robot's base at the origin: blue 0.30, green 0.41, red 0.46
    t = _row(memory, validator)
    assert t.targets("pick the third closest nut to you") == [t["Nut", "red"]]
    assert t.targets("pick the second furthest nut from you") == [t["Nut", "green"]]
    # a rank before the head with proximity after it is the rank of proximity
    assert t.targets("pick the second nut closest to you") == [t["Nut", "green"]]
    assert t.targets("pick the third nut furthest from you") == [t["Nut", "blue"]]
    g = t.plan("pick the nut fourth closest to you")
    assert g.steps == [] and g.question is not None
    assert (g.question.kind, g.question.status) == ("closest_match", "no_match")
    assert g.question.text == (f"There is no fourth nut closest to me (the robot): only 3 fit "
                               f"({t['Nut', 'blue']}, {t['Nut', 'green']}, {t['Nut', 'red']}).")


# --------------------------------------------------------------- questions about an anchor
@pytest.mark.parametrize("text", [
    "pick the nut in the red box",              # a relation's anchor
    "pick the nut closest to the red box",      # a ranking's anchor
    "pick the nut between the screw and the red box",  # the second anchor of "between"
])
def test_an_anchor_that_only_comes_close_is_asked_about_and_not_offered(
        memory: EmbeddedStore, validator: Validator, text: str) -> None:
    """The only box is gray: taking it would be a guess, and an answer naming it could not
    be taken as the step's object, so the question offers nothing and asks again."""
    t = _row(memory, validator)
    kind, status, offered = t.asks(text)
    assert (kind, status, offered) == ("closest_match", "needs_answer", [])
    g = t.plan(text)
    assert g.question is not None and g.question.context == {"role": "anchor"}
    assert g.question.text == (f"I see no red box. The closest is {t['Box', 'gray']}: "
                               f"{t['Box', 'gray']} is a gray big box; is gray, not red. Do you "
                               "mean it?" + AGAIN)


def _three_boxes(memory: EmbeddedStore, validator: Validator) -> Table:
    return table(memory, validator, thing("Box", 0.45, -0.15, 0.025, BOX),
                 thing("Box", 0.45, 0.15, 0.025, BOX, "blue"),
                 thing("Box", 0.30, 0.0, 0.025, BOX, "black"),
                 nut(0.45, -0.15, "red"), nut(0.40, 0.0, "green"), nut(0.55, 0.30, "blue"))


@pytest.mark.parametrize("text", [
    "pick the nut between the two boxes", "pick the nut next to the two boxes",
    "pick the nut closest to the two boxes", "pick the nut next to both boxes"])
def test_an_anchor_with_a_number_that_does_not_fit_is_asked_about(
        memory: EmbeddedStore, validator: Validator, text: str) -> None:
    """Regression: "the two boxes" among three took all three as anchors and picked the green
    nut (between, next to) or the red one (closest), choosing which two on a guess."""
    t = _three_boxes(memory, validator)
    g = t.plan(text)
    assert g.steps == [] and g.question is not None
    assert (g.question.kind, g.question.proposals) == ("quantity", ())
    assert g.question.context == {"role": "anchor"}
    boxes = ", ".join(t["Box", c] for c in ("gray", "blue", "black"))
    assert g.question.text == (f"You said 2 boxes, but I see 3: {boxes}. Say the instruction "
                               "again naming the ones you mean.")


def test_an_anchor_with_a_number_fewer_than_it_says_is_asked_about(
        memory: EmbeddedStore, validator: Validator) -> None:
    t = _row(memory, validator)
    g = t.plan("pick the nut next to the two boxes")
    assert g.steps == [] and g.question is not None
    assert g.question.kind == "quantity"
    assert g.question.text == (f"You said 2 boxes, but I see only 1: {t['Box', 'gray']}. Say "
                               "the instruction again naming the ones you mean.")


def test_an_anchor_with_as_many_as_its_number_or_no_number_is_taken(
        memory: EmbeddedStore, validator: Validator) -> None:
    t = _three_boxes(memory, validator)
    # "the box" and "the boxes" stand for any of them: the green nut alone is next to one
    assert t.targets("pick the nut next to the box") == [t["Nut", "green"]]
    assert t.targets("pick the nut in the boxes") == [t["Nut", "red"]]
    assert t.targets("pick the nut between the three boxes") == [t["Nut", "green"]]


# --------------------------------------------------------------------------- demonstratives
def test_a_demonstrative_that_fits_nothing_offers_the_closest(
        memory: EmbeddedStore, validator: Validator) -> None:
    t = _row(memory, validator)
    g = t.plan("pick that yellow nut")
    assert g.steps == [] and g.question is not None
    assert g.question.kind == "closest_match"
    assert g.question.text.startswith("I see no yellow nut. The closest is ")
    assert sorted(p.answer for p in g.question.proposals) == sorted(
        t["Nut", c] for c in ("green", "blue", "red"))
    assert any("(I cannot see where you point)" in line for line in g.explanation)


def test_a_plural_demonstrative_offers_all_that_fit_first(
        memory: EmbeddedStore, validator: Validator) -> None:
    t = _row(memory, validator)
    nuts = tuple(sorted(t["Nut", c] for c in ("green", "blue", "red")))
    g = t.plan("pick those nuts")
    assert g.steps == [] and g.question is not None
    assert g.question.kind == "ambiguous"
    first = g.question.proposals[0]
    assert (first.answer, tuple(sorted(first.targets))) == ("all", nuts)
    assert first.reason == "all 3 that fit"
    assert g.question.text == ("I cannot see where you point: which ones do you mean by "
                               f"'those nuts'? 3 fit: {', '.join(nuts)}.")


def test_a_demonstrative_with_a_number_is_taken_only_when_exactly_that_many_fit(
        memory: EmbeddedStore, validator: Validator) -> None:
    t = _row(memory, validator)
    nuts = sorted(t["Nut", c] for c in ("green", "blue", "red"))
    assert t.targets("pick these three nuts") == nuts
    kind, _, offered = t.asks("pick these two nuts")
    assert (kind, offered) == ("ambiguous", [])


# ------------------------------------------------------------------------- negated types
def test_a_negated_list_of_types_excludes_each_of_them(
        memory: EmbeddedStore, validator: Validator) -> None:
    t = _row(memory, validator)
    assert t.targets("pick the object that is not a nut or a box") == [t["Screw", "red"]]
    # three nuts are left for one object: asked, offering each of them
    kind, _, offered = t.asks("pick the object that is not a screw or a box")
    assert (kind, offered) == ("ambiguous", sorted(t["Nut", c] for c in ("green", "blue", "red")))
    assert t.targets("pick the objects that are neither nuts nor boxes") == [t["Screw", "red"]]


def test_the_closest_match_of_a_negated_list_of_types_says_which_type_each_one_is(
        memory: EmbeddedStore, validator: Validator) -> None:
    """The red things are a nut and a screw: "not a nut or a screw" leaves none, and the
    closest matches say which of the excluded types each one is."""
    t = _row(memory, validator)
    g = t.plan("pick the red object that is not a nut or a screw")
    assert g.steps == [] and g.question is not None
    assert g.question.kind == "closest_match"
    box, red_nut, screw = t["Box", "gray"], t["Nut", "red"], t["Screw", "red"]
    green, blue = t["Nut", "green"], t["Nut", "blue"]
    assert g.question.text == (f"I see no red object that is not a nut or a screw. The closest "
                               f"is {box}: {box} is a gray big box; is gray, not red. Do you "
                               f"mean it?")
    assert [p.reason for p in g.question.proposals] == [
        f"{box} is a gray big box; is gray, not red",
        f"{red_nut} is a red small nut; is a nut",
        f"{screw} is a red small screw; is a screw",
        f"{green} is a green small nut; is green, not red; is a nut",
        f"{blue} is a blue small nut; is blue, not red; is a nut"]


def test_a_negated_relation_never_leaves_its_own_anchor(
        memory: EmbeddedStore, validator: Validator) -> None:
    """Regression: the red nut is "not next to" itself, so "the nut not next to the red nut"
    picked the red nut when the only other nut lay next to it. The anchor of a negated
    relation is not one of the objects it leaves."""
    t = table(memory, validator, nut(0.40, 0.10, "red"), nut(0.40, 0.14, "blue"),
              thing("Box", 0.55, -0.20, 0.025, BOX, "red"),
              thing("Box", 0.55, -0.05, 0.025, BOX, "blue"))
    g = t.plan("pick the nut not next to the red nut")
    assert g.steps == [] and g.question is not None
    assert (g.question.kind, g.question.status) == ("closest_match", "no_match")
    assert "not next to: none" in g.explanation
    # with a third nut away from both, that one is meant
    t = table(memory, validator, nut(0.40, 0.10, "red"), nut(0.40, 0.14, "blue"),
              nut(0.30, -0.15, "green"))
    assert t.targets("pick the nut not next to the red nut") == [t["Nut", "green"]]
    assert t.targets("pick the nut that is not next to the blue nut") == [t["Nut", "green"]]
    # the anchors of "between" are left out as well
    t = _row(memory, validator)
    assert t.targets("pick the nut not between the green nut and the red nut") == \
        [t["Nut", "blue"]]
    # a pronoun's referent as the anchor
    kind, _, offered = t.asks("pick the object not in it", t["Nut", "green"])
    assert kind == "ambiguous" and t["Nut", "green"] not in offered
    assert sorted(offered) == sorted([t["Box", "gray"], t["Nut", "blue"], t["Nut", "red"],
                                      t["Screw", "red"]])


def test_a_closest_match_never_proposes_the_anchor_of_the_phrase(
        memory: EmbeddedStore, validator: Validator) -> None:
    """Regression: no nut lies next to the green nut, and the closest match offered the green
    nut itself ("The closest is nut_1 … Do you mean it?"): a yes would have picked the anchor
    of "next to the green nut"."""
    t = _row(memory, validator)
    green = t["Nut", "green"]
    for text in ("pick the nut next to the green nut", "pick the nut left of the green nut",
                 "pick the nut that is behind the green nut and not in the box"):
        g = t.plan(text)
        assert g.steps == [] and g.question is not None, text
        assert g.question.kind == "closest_match", text
        offered = [p.answer for p in g.question.proposals]
        assert offered and green not in offered, (text, offered)
        assert f"The closest is {green}" not in g.question.text
    g = t.plan("pick the nut next to the green nut")
    assert g.question is not None and g.question.proposals[0].answer == t["Nut", "blue"]


def test_the_explanation_says_each_negation_after_a_negated_relation(
        memory: EmbeddedStore, validator: Validator) -> None:
    """What a plan was chosen by names every negation, whatever comes before it."""
    t = _row(memory, validator)
    red = t["Nut", "red"]
    g = t.plan("pick the nut that is not in the box and is not green or blue")
    assert [s.target.name for s in g.steps] == [red]
    assert f"not green or blue: {red}" in g.explanation
    assert "not in: " + red in g.explanation
    screw = t["Screw", "red"]
    g = t.plan("pick the object that is not a nut or a box")
    assert [s.target.name for s in g.steps] == [screw]
    assert f"not a nut or a box: {screw}" in g.explanation
    g = t.plan("pick the red thing not next to the red nut")
    assert [s.target.name for s in g.steps] == [screw]
    assert f"not next to: {screw}" in g.explanation
    g = t.plan("pick the object that is not red and not a nut")
    assert f"not red, not a nut: {t['Box', 'gray']}" in g.explanation
    # "not that one" is no part of what was not found: the screw was that one
    g = t.plan("not that one, the screw", screw)
    assert g.question is not None
    assert g.question.text == "I see no screw, and nothing close to it."


def test_types_saved_without_labels_are_named_by_their_classes_in_negations(
        memory: EmbeddedStore, validator: Validator, monkeypatch: pytest.MonkeyPatch) -> None:
    """A class Protégé saved without a label is named by its own name, in what a question
    says was excluded and in why a closest match does not fit."""
    t = _row(memory, validator)
    vocab = memory.vocabulary()
    bare = replace(vocab, labels={k: v for k, v in vocab.labels.items()
                                  if k not in ("Nut", "Screw")})
    monkeypatch.setattr(memory, "vocabulary", lambda: bare)
    g = t.plan("pick the red object that is not a nut or a screw")
    assert g.question is not None
    assert g.question.text.startswith("I see no red object that is not a Nut or a Screw. ")
    red_nut, screw = t["Nut", "red"], t["Screw", "red"]
    reasons = [p.reason for p in g.question.proposals]
    assert f"{red_nut} is a red small Nut; is a Nut" in reasons
    assert f"{screw} is a red small Screw; is a Screw" in reasons


def test_the_closest_match_of_a_negated_colour_says_the_colour_it_has(
        memory: EmbeddedStore, validator: Validator) -> None:
    """The only screw is red: "not red" leaves none, and the red screw comes close, saying
    why it does not fit."""
    t = _row(memory, validator)
    g = t.plan("pick the screw that is not red")
    assert g.steps == [] and g.question is not None
    assert g.question.kind == "closest_match"
    assert [p.answer for p in g.question.proposals] == [t["Screw", "red"]]
    screw = t["Screw", "red"]
    assert g.question.text == (f"I see no screw that is not red. The closest is {screw}: "
                               f"{screw} is a red small screw; is red. Do you mean it?")


# ------------------------------------------------------------------- corrections
def _reds(memory: EmbeddedStore, validator: Validator) -> Table:
    """Two red nuts and a blue one, and a box none of them is in."""
    return table(memory, validator, thing("Box", 0.55, -0.25, 0.025, BOX),
                 nut(0.40, 0.10, "red"), nut(0.30, 0.0, "blue"), nut(0.45, -0.10, "red"))


def test_not_that_one_excludes_it_before_choosing(memory: EmbeddedStore,
                                                  validator: Validator) -> None:
    """Regression: "not that one, the red one" after nut_3 asked between nut_1 and nut_3,
    offering again the one the operator had just refused; the exclusion came only after a
    choice, so an ambiguity kept it."""
    t = _reds(memory, validator)
    assert t.names[("Nut", "blue")] == "nut_2"
    assert t.targets("not that one, the red one", "nut_3") == ["nut_1"]
    assert t.targets("not that one, the red one", "nut_1") == ["nut_3"]
    for text in ("not that one", "not that one, the nut", "not that one, the one not in the box"):
        kind, _, offered = t.asks(text, "nut_1")
        assert (kind, offered) == ("ambiguous", ["nut_2", "nut_3"]), text
    g = t.plan("not that one, the red one", "nut_3")
    assert "not that one: nut_1" in g.explanation


def test_a_correction_without_not_that_one_may_name_the_same_object(
        memory: EmbeddedStore, validator: Validator) -> None:
    t = _reds(memory, validator)
    kind, _, offered = t.asks("no, the red one", "nut_3")
    assert (kind, offered) == ("ambiguous", ["nut_1", "nut_3"])
    assert t.targets("no, the blue one", "nut_3") == ["nut_2"]


def test_a_correction_that_leaves_nothing_offers_the_closest_but_not_the_one_refused(
        memory: EmbeddedStore, validator: Validator) -> None:
    t = _reds(memory, validator)
    g = t.plan("not that one, the blue one", "nut_2")
    assert g.steps == [] and g.question is not None
    assert g.question.kind == "closest_match"
    assert [p.answer for p in g.question.proposals] == ["nut_1", "nut_3"]


def test_not_that_one_with_nothing_before_is_refused(memory: EmbeddedStore,
                                                     validator: Validator) -> None:
    t = _reds(memory, validator)
    kind, status, offered = t.asks("not that one, the red one")
    assert (kind, status, offered) == ("ambiguous", "refused", [])


# ------------------------------------------------------------- the closest, in full
def _near_misses(memory: EmbeddedStore, validator: Validator) -> Table:
    """Red and blue nuts, a green screw, a black washer, a green object of no known type."""
    return table(memory, validator, thing("Box", 0.55, -0.25, 0.025, BOX),
                 nut(0.40, 0.10, "red"), nut(0.30, 0.0, "blue"), nut(0.45, -0.10, "red"),
                 thing("Screw", 0.25, 0.25, SCREW[2] / 2, SCREW, "green"),
                 thing("NewObject", 0.35, -0.20, 0.01, (0.03, 0.03, 0.02), "green"),
                 thing("Washer", 0.20, -0.10, 0.001, (0.02, 0.02, 0.002), "black"))


def _offered(t: Table, text: str, *previous: str) -> tuple[str, list[tuple[str, float, str]]]:
    g = t.plan(text, *previous)
    assert g.steps == [] and g.question is not None
    assert g.question.kind == "closest_match"
    return g.question.text, [(p.answer, p.score, p.reason) for p in g.question.proposals]


def test_the_closest_ranks_an_unknown_object_then_attributes_then_other_types(
        memory: EmbeddedStore, validator: Validator) -> None:
    t = _near_misses(memory, validator)
    assert t.names[("NewObject", "green")] == "new_obj_1"
    text, offered = _offered(t, "pick the green nut")
    unknown = ("new_obj_1 is an object I do not know (green small new object); it may be a "
               "nut: 30 x 30 x 20 mm, a nut is 15 x 13 x 6 mm (height differs); evidence 0.00")
    assert offered == [
        ("new_obj_1", 0.5, unknown),
        ("nut_1", 1.0, "nut_1 is a red small nut; is red, not green"),
        ("nut_2", 1.0, "nut_2 is a blue small nut; is blue, not green"),
        ("nut_3", 1.0, "nut_3 is a red small nut; is red, not green"),
        ("screw_1", 2.0, "screw_1 is a green small screw; is a screw, not a nut")]
    assert text == f"I see no green nut. The closest is new_obj_1: {unknown}. Do you mean it?"
    g = t.plan("pick the green nut")
    assert g.question is not None
    assert [p.evidence for p in g.question.proposals] == [0.0, None, None, None, None]
    # an unknown object of another colour than the one asked for is not offered
    _, offered = _offered(t, "pick the black nut")
    assert [a for a, _, _ in offered] == ["nut_1", "nut_2", "nut_3", "washer_1"]


def test_the_closest_says_the_relation_and_the_negations_that_failed(
        memory: EmbeddedStore, validator: Validator) -> None:
    t = _near_misses(memory, validator)
    text, offered = _offered(t, "pick the nut next to the box")
    assert text.startswith("I see no nut next to the box. The closest is new_obj_1")
    assert offered[1:] == [(f"nut_{i}", 0.5, f"nut_{i} is a {c} small nut; not next to the box")
                           for i, c in ((1, "red"), (2, "blue"), (3, "red"))]
    text, offered = _offered(t, "pick the nut next to it", "box_1")
    assert text.startswith("I see no nut next to it. ")
    assert offered[1][2] == "nut_1 is a red small nut; not next to it"
    # a negated list of colours: each nut has one of them
    text, offered = _offered(t, "pick the nut that is not red and not blue")
    assert text.startswith("I see no nut that is not red or blue. ")
    assert offered[1:] == [("nut_1", 1.0, "nut_1 is a red small nut; is red"),
                           ("nut_2", 1.0, "nut_2 is a blue small nut; is blue"),
                           ("nut_3", 1.0, "nut_3 is a red small nut; is red")]


def test_the_closest_of_a_negated_type_says_the_type(memory: EmbeddedStore,
                                                     validator: Validator) -> None:
    t = table(memory, validator, nut(0.40, 0.10, "red"), nut(0.30, 0.0, "blue"))
    text, offered = _offered(t, "pick the part that is not a nut")
    assert text == ("I see no part that is not a nut. The closest is nut_1: nut_1 is a red "
                    "small nut; is a nut. Do you mean it?")
    assert offered == [("nut_1", 1.0, "nut_1 is a red small nut; is a nut"),
                       ("nut_2", 1.0, "nut_2 is a blue small nut; is a nut")]


def test_the_closest_offers_at_most_five(memory: EmbeddedStore, validator: Validator) -> None:
    colours = ("red", "blue", "green", "black", "white", "orange")
    t = table(memory, validator, *(nut(0.30 + 0.04 * i, 0.0, c) for i, c in enumerate(colours)))
    _, offered = _offered(t, "pick the yellow nut")
    assert [a for a, _, _ in offered] == [f"nut_{i}" for i in range(1, 6)]


def test_a_refusal_of_between_the_robot_and_an_object_names_both(
        memory: EmbeddedStore, validator: Validator) -> None:
    t = _reds(memory, validator)
    g = t.plan("pick the nut between you and the box")
    assert g.question is not None and g.question.status == "refused"
    assert g.question.text == "I cannot tell what is between me and the box: name two objects."


# ----------------------------------------------------- pronouns and "same" as anchors
def test_a_pronoun_anchor_is_what_was_mentioned_before(memory: EmbeddedStore,
                                                       validator: Validator) -> None:
    t = _reds(memory, validator)
    assert t.targets("pick the nut closest to it", "box_1") == ["nut_3"]
    kind, _, _ = t.asks("pick the nut closest to it")
    assert kind == "ambiguous"


def test_the_same_nut_is_the_last_nut_mentioned_not_the_last_object(
        memory: EmbeddedStore, validator: Validator) -> None:
    t = _reds(memory, validator)
    assert t.targets("pick the same nut", "nut_2", "box_1") == ["nut_2"]
    assert t.targets("pick the same one", "nut_3") == ["nut_3"]


def test_a_quantity_below_what_fits_takes_the_nearest_by_distance_not_along_an_axis(
        memory: EmbeddedStore, validator: Validator) -> None:
    """From the robot's base: blue 0.350 m, red 0.380 m, green 0.391 m (but nearest in x
    alone, and in x² - y²)."""
    t = table(memory, validator, nut(0.30, 0.25, "green"), nut(0.35, 0.0, "blue"),
              nut(0.38, 0.0, "red"))
    assert t.targets("pick two nuts") == sorted([t["Nut", "blue"], t["Nut", "red"]])


def test_the_closest_of_a_part_is_a_part_not_a_container_of_the_same_colour(
        memory: EmbeddedStore, validator: Validator) -> None:
    t = table(memory, validator, thing("Box", 0.55, -0.25, 0.025, BOX, "yellow"),
              nut(0.40, 0.10, "red"))
    _, offered = _offered(t, "pick the yellow nut")
    assert [a for a, _, _ in offered] == [t["Nut", "red"]]


def test_the_words_of_a_reference_are_explained_each(memory: EmbeddedStore,
                                                     validator: Validator) -> None:
    t = table(memory, validator, nut(0.40, 0.10, "red"), nut(0.30, 0.0, "blue"))
    g = t.plan("pick the small red nut")
    assert f"'red small nut' -> Nut with color red, size small: candidates {t['Nut', 'red']}" \
        in g.explanation


def test_an_unknown_object_is_offered_once(memory: EmbeddedStore, validator: Validator) -> None:
    """The closest of a part are parts (and each object memory could not type, once, as what
    the word may name), not every physical object: else the unknown object came again as
    "a new object, not a part"."""
    t = table(memory, validator, nut(0.40, 0.10, "red"),
              thing("NewObject", 0.35, -0.20, 0.01, (0.03, 0.03, 0.02), "yellow"))
    _, offered = _offered(t, "pick the yellow part")
    assert [(a, s) for a, s, _ in offered] == [("new_obj_1", 0.5), (t["Nut", "red"], 1.0)]


def test_a_row_exactly_5_mm_apart_is_not_level(memory: EmbeddedStore,
                                               validator: Validator) -> None:
    """y = 0.005 and y = 0.0: the difference is the float 0.005 itself, the edge of the row's
    tolerance (level when closer than 5 mm)."""
    t = table(memory, validator, nut(0.30, 0.005, "green"), nut(0.40, 0.0, "red"),
              nut(0.35, -0.10, "blue"))
    assert t.targets("pick the leftmost nut") == [t["Nut", "green"]]
    t = table(memory, validator, nut(0.30, 0.004, "green"), nut(0.40, 0.0, "red"),
              nut(0.35, -0.10, "blue"))
    kind, _, offered = t.asks("pick the leftmost nut")
    assert (kind, offered) == ("ambiguous", sorted([t["Nut", "green"], t["Nut", "red"]]))


@pytest.mark.parametrize(("text", "kind"), [
    ("pick the nut next to another nut", "relation"),
    ("pick the screw between the red nut and another nut", "between"),
    ("pick the screw closest to another nut", "proximity")])
def test_another_as_an_anchor_needs_nothing_mentioned_before(
        memory: EmbeddedStore, validator: Validator, text: str, kind: str) -> None:
    """ "another nut" in an anchor is another than the object related, which the relation
    ensures: it is not refused as "other than which?"."""
    t = table(memory, validator, nut(0.40, 0.10, "red"), nut(0.40, 0.13, "green"),
              nut(0.40, -0.15, "blue"),
              thing("Screw", 0.40, -0.02, SCREW[2] / 2, SCREW, "black"))
    g = t.plan(text)
    assert g.question is None or g.question.status != "refused", g.question.text
    if kind == "relation":  # red and green lie next to each other
        kind_, _, offered = t.asks(text)
        assert (kind_, offered) == ("ambiguous", sorted([t["Nut", "red"], t["Nut", "green"]]))
    else:
        assert [s.target.name for s in g.steps] == [t["Screw", "black"]]


@pytest.mark.parametrize("text", [
    "pick the nut under the table", "pick the nut next to you", "pick the nut above you",
    "pick the nut fourth closest to you", "pick the fourth nut from the left",
    "pick four nuts", "pick the biggest washer"])
def test_a_refusal_or_question_keeps_the_words_found_before_it(
        memory: EmbeddedStore, validator: Validator, text: str) -> None:
    t = table(memory, validator, nut(0.40, 0.10, "green"), nut(0.30, 0.0, "blue"),
              nut(0.45, -0.10, "red"),
              PerceivedObject(position=(0.35, -0.20, 0.003), type="Washer", color="black"))
    g = t.plan(text)
    assert g.question is not None
    noun = "washer" if "washer" in text else "nut"
    assert any(line.startswith("'") and f"-> {noun.capitalize()}" in line
               for line in g.explanation), g.explanation
