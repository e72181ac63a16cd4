"""References resolved on the workbench table, checked by value: several colours, negations and
what they leave, rows and ordinals, pronouns, the questions asked and how candidates differ, and
the known types proposed for an unknown object.

The table (tests/data/scenes/workbench.yaml): nut_1 green (0.33, 0.15), nut_2 red (0.33, -0.15),
nut_3 blue (0.40, 0.05), screw_1 blue (0.36, -0.05), screw_2 blue (0.30, 0.02), washer_1 gray
(0.45, 0.22), box_1 gray (0.46, -0.15), tray_1 black (0.48, 0.12); y is the robot's left.
"""

from __future__ import annotations

from pathlib import Path

import pytest

from semmem.grounding.model import Grounding
from semmem.grounding.planner import PlanContext, ground, similar_types
from semmem.language.parser import parse
from semmem.memory.embedded import EmbeddedStore
from semmem.memory.scene_update import load_scene
from semmem.memory.scenefile import read_scene_file
from semmem.memory.validation import Validator
from semmem.records import SceneObject
from tests.conftest import SCENES, SKILLS


def plan(table: EmbeddedStore, text: str, *previous: str) -> Grounding:
    frame = parse(text, table.lexicon())
    assert frame.ok, frame.error
    return ground(frame, table, PlanContext(last_referents=list(previous)))


def targets(grounding: Grounding) -> list[str]:
    assert grounding.question is None, grounding.question.text
    return [s.target.name for s in grounding.steps]


def test_any_of_several_colours_fits(table: EmbeddedStore) -> None:
    g = plan(table, "pick the red and blue nuts")
    assert targets(g) == ["nut_2", "nut_3"]
    assert "'red or blue nut' -> Nut: candidates nut_2, nut_3" in g.explanation


def test_a_negated_colour_leaves_the_others_and_says_so(table: EmbeddedStore) -> None:
    g = plan(table, "pick the nut that is not green")
    assert g.question is not None and g.steps == []
    assert [p.answer for p in g.question.proposals] == ["nut_2", "nut_3"]
    assert "not green: nut_2, nut_3" in g.explanation


def test_negated_colours_in_a_list_are_said_with_or(table: EmbeddedStore) -> None:
    g = plan(table, "pick the screw that is not blue or green")
    assert "not blue or green: none" in g.explanation
    assert g.question is not None and g.question.kind == "closest_match"


def test_the_other_one_is_not_the_one_meant_before(table: EmbeddedStore) -> None:
    g = plan(table, "pick the other nut", "nut_1")
    assert "not that one: nut_2, nut_3" in g.explanation
    assert targets(plan(table, "pick the other nut", "nut_1", "nut_3")) == ["nut_2"]


def test_an_ambiguity_question_lists_how_the_candidates_differ(table: EmbeddedStore) -> None:
    g = plan(table, "pick the nut")
    assert g.question is not None and g.question.kind == "ambiguous"
    assert g.question.text == (
        "Which nut do you mean? 3 fit 'nut': nut_1 (green, centre left, at (0.33, 0.15)); "
        "nut_2 (red, centre right, at (0.33, -0.15)); nut_3 (blue, centre left, at (0.40, 0.05)).")
    assert [(p.answer, p.targets, p.reason) for p in g.question.proposals] == [
        ("nut_1", ("nut_1",), "green, centre left, at (0.33, 0.15)"),
        ("nut_2", ("nut_2",), "red, centre right, at (0.33, -0.15)"),
        ("nut_3", ("nut_3",), "blue, centre left, at (0.40, 0.05)")]
    screws = plan(table, "pick the screw").question
    assert screws is not None   # both blue: their colour does not tell them apart
    assert [p.reason for p in screws.proposals] == ["centre right, at (0.36, -0.05)",
                                                    "centre middle, at (0.30, 0.02)"]


def test_rows_are_counted_from_the_side_said(table: EmbeddedStore) -> None:
    g = plan(table, "pick the leftmost nut")
    assert targets(g) == ["nut_1"]
    assert "first from the left: nut_1, nut_3, nut_2 -> nut_1" in g.explanation
    g = plan(table, "pick the second nut from the left")
    assert targets(g) == ["nut_3"]
    assert "second from the left: nut_1, nut_3, nut_2 -> nut_3" in g.explanation
    assert targets(plan(table, "pick the second nut from the right")) == ["nut_3"]
    assert targets(plan(table, "pick the rightmost nut")) == ["nut_2"]


def test_an_ordinal_without_a_side_asks_where_to_count_from(table: EmbeddedStore) -> None:
    g = plan(table, "pick the second nut")
    assert g.question is not None and g.question.kind == "ambiguous" and g.steps == []
    assert g.question.text == ("Counted from where? Say 'the second nut from the left' "
                               "(or right, front, back, top, bottom).")
    assert [p.answer for p in g.question.proposals] == ["nut_1", "nut_2", "nut_3"]


def test_a_pronoun_with_nothing_before_is_asked_about(table: EmbeddedStore) -> None:
    g = plan(table, "pick it")
    assert g.question is not None and g.question.kind == "ambiguous"
    assert g.question.text == ("What does 'it' refer to? Nothing I can see was mentioned "
                               "before.")
    assert g.question.proposals == ()
    assert targets(plan(table, "pick it", "screw_2")) == ["screw_2"]


def test_closest_matches_say_what_differs(table: EmbeddedStore) -> None:
    purple = plan(table, "pick the purple nut").question
    assert purple is not None and purple.kind == "closest_match"
    assert purple.text == ("I see no purple nut. The closest is nut_1: nut_1 is a green small "
                           "nut; is green, not purple. Do you mean it?")
    assert [p.reason for p in purple.proposals] == [
        "nut_1 is a green small nut; is green, not purple",
        "nut_2 is a red small nut; is red, not purple",
        "nut_3 is a blue small nut; is blue, not purple"]
    bolt = plan(table, "pick the green bolt").question
    assert bolt is not None
    assert [(p.answer, p.reason) for p in bolt.proposals] == [
        ("nut_1", "nut_1 is a green small nut; is a nut, not a bolt")]


def test_an_unknown_object_is_compared_with_the_known_leaf_types(table: EmbeddedStore) -> None:
    ring = SceneObject(name="new_obj_1", type="NewObject", position=(0.3, 0.0, 0.001),
                       shape="ring", dimensions=(0.02, 0.02, 0.002))
    ranked = similar_types(ring, table.vocabulary(), limit=20)
    # every leaf type, no abstract one (Part, Container); the washer's nearest signature is
    # 16 x 16 x 2 mm: 20/16 is 1.22 tolerances (ln 1.25 / ln 1.2) off, exp(-1.22² / 2) = 0.47,
    # and its shape agrees; every other type fixes another shape (x 0.3) and is far off in size
    assert {p.answer for p in ranked} == {"Washer", "Clip", "Bolt", "Nut", "Screw", "Bin",
                                          "Box", "Tray"}
    assert (ranked[0].answer, ranked[0].evidence) == ("Washer", pytest.approx(0.473))
    assert ranked[0].score == pytest.approx(1 - 0.473)   # lower is closer
    assert ranked[0].reason == ("20 x 20 x 2 mm, a washer is 16 x 16 x 2 mm (long side "
                                "differs); ring like it; evidence 0.47")
    assert [p.evidence for p in ranked[1:]] == [0.0] * 7
    assert ranked[1].answer == "Clip"  # the nearest in size of the rest (height 6 mm vs 2)
    assert "ring, a clip is irregular" in ranked[1].reason
    assert [p.answer for p in similar_types(ring, table.vocabulary())] == [
        p.answer for p in ranked[:4]]
    shapeless = SceneObject(name="new_obj_2", type="NewObject", position=(0.3, 0.0, 0.03),
                            dimensions=(0.08, 0.08, 0.06))
    # no shape to compare: the sizes alone; 80 mm is nearest a bin's 110 (1.75 tolerances off)
    found = similar_types(shapeless, table.vocabulary(), limit=20)
    assert [(p.answer, p.evidence) for p in found[:2]] == [
        ("Bin", pytest.approx(0.218, abs=0.002)), ("Box", pytest.approx(0.084, abs=0.002))]
    assert all(p.evidence == 0.0 for p in found[2:]) and len(found) == 8


def test_a_correction_takes_the_type_meant_before(table: EmbeddedStore) -> None:
    assert targets(plan(table, "not that one, the red one", "nut_1")) == ["nut_2"]
    assert targets(plan(table, "no, the blue one", "nut_1")) == ["nut_3"]


def test_not_that_one_excludes_the_one_meant_before(table: EmbeddedStore) -> None:
    g = plan(table, "not that one, the green one", "nut_1")
    assert g.question is not None and g.question.kind == "closest_match" and g.steps == []
    assert [p.answer for p in g.question.proposals] == ["nut_2", "nut_3"]   # never nut_1
    g = plan(table, "not that one, the blue one", "nut_3")
    assert g.question is not None
    assert [p.answer for p in g.question.proposals] == ["nut_1", "nut_2", "screw_1", "screw_2"]


def test_a_place_without_destination_asks_where_among_the_containers(
        table: EmbeddedStore) -> None:
    g = plan(table, "put the green nut")
    assert g.question is not None and g.question.kind == "ambiguous" and g.steps == []
    assert g.question.text == "Where shall I put nut_1? Name a container: box_1, tray_1."
    assert [(p.answer, p.reason) for p in g.question.proposals] == [
        ("box_1", "gray big box"), ("tray_1", "black big tray")]
    assert g.question.context == {"role": "destination"}


def test_on_the_table_is_every_object_resting_on_it(table: EmbeddedStore) -> None:
    g = plan(table, "pick the nut on the table")
    assert "on the table: nut_1, nut_2, nut_3" in g.explanation


def test_a_relation_nothing_fits_is_the_difference_named(table: EmbeddedStore) -> None:
    g = plan(table, "pick the nut in the box")
    assert g.question is not None and g.question.kind == "closest_match"
    assert [p.reason for p in g.question.proposals] == [
        "nut_1 is a green small nut; not in the box", "nut_2 is a red small nut; not in the box",
        "nut_3 is a blue small nut; not in the box"]
    assert "in box_1: none of nut_1, nut_2, nut_3" in g.explanation
    left = plan(table, "pick the washer left of the nut")  # the one washer, left of the nuts
    assert targets(left) == ["washer_1"]
    front = plan(table, "pick the box in front of the tray")  # beside it, not in front
    assert front.question is not None
    assert any("not in front of the tray" in p.reason for p in front.question.proposals)


def test_an_unknown_object_is_asked_about_with_what_is_seen(
        tmp_path: Path, validator: Validator) -> None:
    store = EmbeddedStore(tmp_path / "m.sqlite3", skill_names=SKILLS)
    load_scene(store, read_scene_file(SCENES / "experiment3.yaml"), validator)
    g = plan(store, "YuMi, pick the new object!")
    assert g.question is not None and g.question.kind == "unknown_object"
    assert g.question.text == (
        "I see an object I do not know (new_obj_1): orange, small, irregular, 28 x 28 x 12 mm, "
        "at (0.33, -0.12, 0.01). What is it? Answer with a known type, or '<name> is a <type>' "
        "for a new kind of thing.")
    assert g.question.context == {"observed": "orange small new object"}
    # 28 x 28 x 12 mm is far from every type's size (no evidence for any), the nearest first;
    # only the clip is irregular like it; no container is that small
    proposals = g.question.proposals
    assert [(p.answer, p.evidence) for p in proposals] == [
        ("Bolt", 0.0), ("Nut", 0.0), ("Screw", 0.0), ("Clip", 0.0)]
    assert proposals[0].reason == ("28 x 28 x 12 mm, a bolt is 36 x 14 x 15 mm (short side "
                                   "differs); irregular, a bolt is cylindrical; evidence 0.00")
    assert proposals[3].reason.endswith("irregular like it; evidence 0.00")
    store.close()


# -- regressions found by mutation testing --------------------------------------------------

def test_regression_a_place_from_the_operators_view_is_done_in_the_robots_frame(
        table: EmbeddedStore) -> None:
    """The skill was handed the operator's "left of" as the robot's: the wrong side."""
    (step,) = plan(table, "put the red nut left of the box from my point of view").steps
    assert (step.target.name, step.destination.name, step.relation) == (  # type: ignore[union-attr]
        "nut_2", "box_1", "right_of")
    (step,) = plan(table, "put the red nut left of the box").steps
    assert step.relation == "left_of"


@pytest.mark.parametrize("relation", ["in", "on", "behind", "next to", "in front of",
                                      "right of"])  # (the other nuts lie left of the box)
def test_regression_a_later_step_sees_where_an_earlier_place_put_the_part(
        table: EmbeddedStore, relation: str) -> None:
    """The expected effect of every place was the part on top of its destination, so "then
    pick the nut in the box" (or behind it, beside it) found nothing."""
    anchor = "tray" if relation == "on" else "box"
    g = plan(table, f"put the red nut {relation} the {anchor}, "
                    f"then pick the nut {relation} the {anchor}")
    assert [(s.action, s.target.name) for s in g.steps] == [("place", "nut_2"),
                                                           ("pick", "nut_2")], g.explanation


def test_a_word_not_understood_is_refused_with_its_near_miss(table: EmbeddedStore) -> None:
    g = ground(parse("slide the green nut", table.lexicon()), table)   # no verb known: not ok
    assert g.question is not None and g.question.kind == "unknown_word"
    assert g.question.status == "unknown_concept" and g.question.subject == "slide"
    assert g.question.text == (
        "I do not understand 'slide' in 'slide the green nut', so I will not act on it; did you "
        "mean 'side'? ('slide' is another word). Say it with words I know, or teach me the word "
        "first.")
    plain = plan(table, "pick the green nut quickly please xyzzy").question
    assert plain is not None and plain.text == (
        "I do not understand 'xyzzy' in 'pick the green nut quickly please xyzzy', so I will not "
        "act on it. Say it with words I know, or teach me the word first.")


@pytest.mark.parametrize(("text", "said"), [
    ("pick yourself", "I cannot pick myself: I only handle the parts and containers on the "
                      "table."),
    ("pick the table", "I cannot pick the table: I only handle the parts and containers on the "
                       "table."),
    ("put the nut next to you", "I cannot put anything next to myself: name a container or an "
                                "object to put it in, on or next to."),
])
def test_the_robot_and_the_table_are_not_objects_to_handle(table: EmbeddedStore, text: str,
                                                           said: str) -> None:
    g = plan(table, text)
    assert g.question is not None and g.question.status == "refused" and g.steps == []
    assert g.question.text == said


def test_relations_to_the_robot_and_the_operator(table: EmbeddedStore) -> None:
    assert "left of you: nut_1, nut_3" in plan(table, "pick the nut left of you").explanation
    assert targets(plan(table, "pick the nut left of me")) == ["nut_2"]   # facing the robot
    assert "in front of me: screw_1, screw_2" in plan(
        table, "pick the screw in front of me").explanation


def test_a_row_counted_from_the_operators_side(table: EmbeddedStore) -> None:
    g = plan(table, "pick the first nut from my left")
    assert targets(g) == ["nut_2"]       # the operator's left is the robot's right
    assert "first from the left: nut_2, nut_3, nut_1 -> nut_2" in g.explanation


def test_a_type_negation_keeps_the_other_types(table: EmbeddedStore) -> None:
    g = plan(table, "pick the screw that is not a nut")
    assert "not a nut: screw_1, screw_2" in g.explanation


def test_a_part_picked_earlier_is_gone_for_a_later_step(table: EmbeddedStore) -> None:
    g = plan(table, "pick all the nuts, then pick the green nut")
    assert g.question is not None and g.question.kind == "closest_match"
    assert [s.target.name for s in g.steps] == ["nut_1", "nut_2", "nut_3"]


def test_bring_me_is_a_pick_into_the_output_bin(table: EmbeddedStore) -> None:
    g = plan(table, "bring me the green nut")
    (step,) = g.steps
    assert (step.action, step.target.name, step.destination, step.action_individual) == (
        "pick", "nut_1", None, "pick_nut")
    assert step.parameters == table.action_parameters("pick_nut")
    assert ("step 1: to you -> pick into the output bin, where the cell hands parts over"
            in g.explanation)


def test_questions_say_what_they_are_about(table: EmbeddedStore) -> None:
    ordinal = plan(table, "pick the second nut").question
    assert ordinal is not None and (ordinal.subject, ordinal.step) == ("nut", 0)
    assert [p.reason for p in ordinal.proposals] == [
        "green, centre left, at (0.33, 0.15)", "red, centre right, at (0.33, -0.15)",
        "blue, centre left, at (0.40, 0.05)"]
    correction = plan(table, "not that one, the green one", "nut_1").question
    assert correction is not None
    assert (correction.subject, correction.step, correction.status) == (
        "green nut", 0, "needs_answer")
    zero = plan(table, "pick zero nuts").question
    assert zero is not None and (zero.kind, zero.status, zero.subject) == ("ambiguous", "refused",
                                                                           "0")
    assert zero.text == "You asked for no object at all (0), so there is nothing to do."
    beside_me = plan(table, "put the nut next to you").question
    assert beside_me is not None and beside_me.kind == "ambiguous"


@pytest.mark.parametrize(("text", "subject", "said"), [
    ("pick the nut under you", "you", "I cannot tell what is under me: name an object."),
    ("pick the nut above me", "me", "I cannot tell what is above you: name an object."),
])
def test_what_is_above_or_under_a_person_is_refused(table: EmbeddedStore, text: str,
                                                    subject: str, said: str) -> None:
    q = plan(table, text).question
    assert q is not None and (q.kind, q.subject, q.status, q.text) == (
        "ambiguous", subject, "refused", said)
