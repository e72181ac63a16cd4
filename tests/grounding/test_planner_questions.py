"""What the planner asks, and what it carries from one step to the next, asserted whole: every
question and refusal it makes itself (the robot, the frame's refusals, where to put something,
an object put in itself, one taken away before, a choice the scene no longer holds) with its
kind, status, step, subject, text, proposals and context (the answer's handler reads them),
and the plan's memory of its own steps (a picked part kept in the gripper for its place, a
placed part seen where it was put, a part put down again seen again).
"""

from __future__ import annotations

from dataclasses import replace
from pathlib import Path

import pytest

from semmem.grounding.model import Grounding, Proposal, Question
from semmem.grounding.planner import PlanContext, ground
from semmem.language.parser import parse
from semmem.learning.learner import Learner
from semmem.learning.teaching import Lesson, lesson_learning
from semmem.memory.embedded import EmbeddedStore
from semmem.memory.validation import Validator
from semmem.reasoner.hermit import ConsistencyReport
from semmem.records import PerceivedObject
from tests.conftest import SKILLS
from tests.grounding.test_decisions import BOX, SCREW, TRAY, Table, nut, thing


@pytest.fixture
def bench(memory: EmbeddedStore, validator: Validator) -> Table:
    """box_1, tray_1, a red nut (nut_1) and a green one (nut_2) beside a blue screw."""
    return Table(memory, validator, thing("Box", 0.45, -0.15, 0.025, BOX),
                 thing("Tray", 0.48, 0.12, 0.005, TRAY, "black"), nut(0.30, 0.05, "red"),
                 nut(0.30, -0.05, "green"), thing("Screw", 0.38, 0.0, SCREW[2] / 2, SCREW,
                                                  "blue"))


def plan(t: Table, text: str, context: PlanContext | None = None) -> Grounding:
    frame = parse(text, t.store.lexicon())
    assert frame.ok, frame.error
    return ground(frame, t.store, context)


def asked(t: Table, text: str, context: PlanContext | None = None) -> Question:
    """The question the plan stops at (the steps before it are planned, none after)."""
    g = plan(t, text, context)
    assert g.question is not None, [s.target.name for s in g.steps]
    return g.question


def steps(t: Table, text: str, context: PlanContext | None = None
          ) -> list[tuple[str, str, str | None, str | None, bool]]:
    g = plan(t, text, context)
    assert g.question is None, g.question.text
    return [(s.action, s.target.name, s.destination.name if s.destination else None,
             s.relation, s.keep_holding) for s in g.steps]


# ---------------------------------------------------------------------- the robot
def test_a_cell_without_the_robot_named_is_refused(bench: Table,
                                                   monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(bench.store, "robots", lambda: {})
    assert asked(bench, "pick the red nut") == Question(
        kind="no_robot", status="refused", text="There is no robot in this cell.")
    monkeypatch.setattr(bench.store, "robots", lambda: {"ur5_2": "Robot", "ur5_1": "Robot"})
    assert asked(bench, "YuMi, pick the red nut") == Question(
        kind="no_robot", status="refused",
        text="There is no YuMi in this cell (robots here: ur5_1, ur5_2).")


def test_two_robots_that_fit_are_asked_about(bench: Table,
                                             monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(bench.store, "robots", lambda: {"yumi_2": "YuMi", "yumi_1": "YuMi"})
    assert asked(bench, "pick the red nut") == Question(
        kind="ambiguous", text="Which robot do you mean? yumi_1, yumi_2",
        proposals=(Proposal(answer="yumi_1", reason="YuMi"),
                   Proposal(answer="yumi_2", reason="YuMi")))


# ---------------------------------------------------------------------- the frame's refusals
PLACES = "I can put them in, on, next to, left or right of, behind or in front of one."


@pytest.mark.parametrize(("text", "step", "subject", "said"), [
    ("pick the table", 0, "table",
     "I cannot pick the table: I only handle the parts and containers on the table."),
    ("pick the red nut and put it under the box", 1, "under",
     f"I cannot put things under objects; {PLACES}"),
    ("put the red nut between the box and the gizmo", 0, "between",   # not 'gizmo' unknown:
     f"I cannot put things between objects; {PLACES}"),                # a noun asked later
    ("pick the red nut and put it in front of the box", None, None, None),
    ("pick 6 nuts", 0, "6", "You asked for 6 objects, but the cell holds only 5 objects in all."),
    ("pick zero nuts", 0, "0", "You asked for no object at all (0), so there is nothing to do."),
    ("pick the red nut and then pick the table", 1, "table",
     "I cannot pick the table: I only handle the parts and containers on the table."),
    ("pick the red nut and pick 6 nuts", 1, "6",
     "You asked for 6 objects, but the cell holds only 5 objects in all."),
    ("pick the red nut and pick zero nuts", 1, "0",
     "You asked for no object at all (0), so there is nothing to do."),
    ("put the red nut on the table", 0, "table", "I cannot put anything on the table: name a "
     "container or an object to put it in, on or next to."),
    ("pick the red nut and put it next to you", 1, "you", "I cannot put anything next to "
     "myself: name a container or an object to put it in, on or next to."),
])
def test_a_frame_that_cannot_be_acted_on_is_refused_whole(bench: Table, text: str,
                                                          step: int | None, subject: str | None,
                                                          said: str | None) -> None:
    if said is None:  # the relation is one the place skill knows: no refusal
        assert steps(bench, text)[1][:4] == ("place", "nut_1", "box_1", "in_front_of")
        return
    assert plan(bench, text).steps == []
    assert asked(bench, text) == Question(kind="ambiguous", status="refused", step=step,
                                          subject=subject, text=said)


def test_a_frame_the_parsers_check_would_refuse_is_refused_again(bench: Table) -> None:
    """A frame handed to the planner as it is (not by the parser) is checked again: a pick of
    nothing never reaches a skill."""
    frame = parse("pick the red nut", bench.store.lexicon())
    empty = replace(frame, steps=(replace(frame.steps[0], object=None),))
    g = ground(empty, bench.store)
    assert g.steps == []
    assert g.question == Question(
        kind="ambiguous", status="refused", subject="pick the red nut",
        text="I will not act on 'pick the red nut': 'pick' in the instruction has no object: "
             "say what to pick ('pick the nut').")


def test_words_not_understood_are_named_with_their_hints(bench: Table) -> None:
    assert asked(bench, "pick the reed sml nut") == Question(
        kind="unknown_word", status="unknown_concept", subject="reed",
        text="I do not understand 'reed', 'sml' in 'pick the reed sml nut', so I will not act "
             "on it; did you mean 'red'? ('reed' is another word). Say it with words I know, "
             "or teach me the word first.")
    q = asked(bench, "pick the reed nut and the smell screw")
    assert q.text == (
        "I do not understand 'reed', 'smell' in 'pick the reed nut and the smell screw', so I "
        "will not act on it; did you mean 'red'? ('reed' is another word); did you mean "
        "'small'? ('smell' is another word). Say it with words I know, or teach me the word "
        "first.")


def test_a_noun_not_known_is_asked_about_with_the_scene_not_refused(bench: Table) -> None:
    """'gizmo' names what a phrase rests on (the destination, or the second of 'between'): it
    is asked about as a noun with the scene, not refused as a word."""
    q = asked(bench, "put the red nut in the gizmo")
    assert (q.kind, q.subject, q.context) == ("unknown_noun", "gizmo", {"role": "destination"})


def test_a_number_is_refused_from_one_more_than_the_cell_holds(memory: EmbeddedStore,
                                                              validator: Validator) -> None:
    t = Table(memory, validator, nut(0.30, 0.05, "red"))
    assert steps(t, "pick 1 nut") == [("pick", "nut_1", None, None, False)]
    assert asked(t, "pick 2 nuts") == Question(
        kind="ambiguous", status="refused", subject="2",
        text="You asked for 2 objects, but the cell holds only 1 object in all.")


def test_a_noun_under_a_negated_relation_is_asked_about_not_refused(bench: Table) -> None:
    q = asked(bench, "pick the nut not in the gizmo")
    assert (q.kind, q.step, q.subject) == ("unknown_noun", 0, "gizmo")


def test_five_objects_may_be_asked_for_where_five_are(bench: Table) -> None:
    q = asked(bench, "pick 5 nuts")  # five objects, two nuts: the count, not the refusal
    assert (q.kind, q.status) != ("ambiguous", "refused")


# ---------------------------------------------------------------------- where to
def test_a_place_without_destination_asks_where_among_the_containers(bench: Table) -> None:
    where = Question(
        kind="ambiguous", step=1, subject="nut_1",
        text="Where shall I put nut_1? Name a container: box_1, tray_1.",
        proposals=(Proposal(answer="box_1", targets=("box_1",), reason="gray big box"),
                   Proposal(answer="tray_1", targets=("tray_1",), reason="black big tray")),
        context={"role": "destination"})
    assert asked(bench, "pick the green nut and place the red nut") == where
    g = plan(bench, "pick the green nut and place the red nut")
    assert [s.target.name for s in g.steps] == ["nut_2"]


def test_with_no_container_there_is_nowhere_to_propose(memory: EmbeddedStore,
                                                       validator: Validator) -> None:
    t = Table(memory, validator, nut(0.30, 0.05, "red"), nut(0.30, -0.05, "green"))
    assert asked(t, "place the red nut") == Question(
        kind="ambiguous", subject="nut_1",
        text="Where shall I put nut_1? I see no container to put it in.",
        context={"role": "destination"})
    assert asked(t, "place the nuts") == Question(
        kind="ambiguous", subject="nut_1, nut_2",
        text="Where shall I put nut_1, nut_2? I see no container to put them in.",
        context={"role": "destination"})


def test_an_ambiguous_destination_is_asked_as_the_destination(memory: EmbeddedStore,
                                                              validator: Validator) -> None:
    t = Table(memory, validator, thing("Box", 0.45, -0.15, 0.025, BOX),
              thing("Box", 0.45, 0.15, 0.025, BOX, "blue"), nut(0.30, 0.0, "red"))
    q = asked(t, "put the red nut in the box")
    assert (q.kind, q.step, q.subject) == ("ambiguous", 0, "box")
    assert sorted(p.answer for p in q.proposals) == ["box_1", "box_2"]
    assert q.context == {"role": "destination"}   # the answer chooses the destination
    chosen = PlanContext(chosen_destinations={0: "box_2"})
    assert steps(t, "put the red nut in the box", chosen) == [
        ("place", "nut_1", "box_2", "in", False)]


def test_a_chosen_destination_is_used_and_one_the_scene_lost_is_asked_again(
        bench: Table) -> None:
    g = plan(bench, "place the red nut", PlanContext(chosen_destinations={0: "tray_1"}))
    assert [(s.target.name, s.destination.name if s.destination else None, s.relation)
            for s in g.steps] == [("nut_1", "tray_1", "to")]
    assert "destination: tray_1 (chosen by the operator)" in g.explanation
    assert asked(bench, "place the red nut", PlanContext(chosen_destinations={0: "box_9"})) \
        == Question(kind="ambiguous", status="no_match", subject="box_9",
                    text="box_9 is no longer in the scene (it changed after you chose); say "
                         "again what you mean.")


def test_chosen_objects_the_scene_lost_are_asked_again_not_acted_on_in_part(
        bench: Table) -> None:
    assert steps(bench, "pick the red nut", PlanContext(chosen_objects={0: ["nut_2"]})) == [
        ("pick", "nut_2", None, None, False)]
    both = plan(bench, "pick the screw and pick the nuts",
                PlanContext(chosen_objects={1: ["nut_2", "nut_1"]}))
    assert [s.target.name for s in both.steps] == ["screw_1", "nut_2", "nut_1"]
    assert "step 2: nut_2, nut_1 (chosen by the operator)" in both.explanation
    for chosen in (["nut_9"], ["nut_1", "nut_9"]):
        assert plan(bench, "pick the red nut", PlanContext(chosen_objects={0: chosen})
                    ).steps == []
        assert asked(bench, "pick the red nut", PlanContext(chosen_objects={0: chosen})) == \
            Question(kind="ambiguous", status="no_match", subject="nut_9",
                     text="nut_9 is no longer in the scene (it changed after you chose); say "
                          "again what you mean.")
    # two of them gone, at the second step: both named, the question at that step
    assert asked(bench, "pick the screw and pick the nuts",
                 PlanContext(chosen_objects={1: ["nut_8", "nut_1", "nut_9"]})) == \
        Question(kind="ambiguous", status="no_match", step=1, subject="nut_8",
                 text="nut_8, nut_9 are no longer in the scene (it changed after you chose); "
                      "say again what you mean.")


# ---------------------------------------------------------------------- what cannot be done
@pytest.mark.parametrize(("text", "step", "words"), [
    ("put the red nut in the two boxes", 0, "in only one object at a time, not 2: say which box"),
    ("put the red nut in both boxes", 0, "in only one object at a time, not 2: say which box"),
    ("pick the screw and put the red nut on the three nuts", 1,
     "on only one object at a time, not 3: say which nut")])
def test_a_place_into_several_destinations_is_refused_not_narrowed_to_one(
        bench: Table, text: str, step: int, words: str) -> None:
    """Regression: a destination's number was set to one before it was resolved, so "in the
    two boxes" with one box in the cell put the nut in it, and with two would have asked
    which as if one had been said."""
    q = asked(bench, text)
    assert (q.kind, q.status, q.step) == ("ambiguous", "refused", step)
    assert q.text == f"I can put things {words} you mean."
    assert q.context == {"role": "destination"}
    # one of them, or the plural without a number, is still a destination to choose
    assert steps(bench, "put the red nut in one of the boxes") == [
        ("place", "nut_1", "box_1", "in", False)]


def test_a_plural_destination_with_several_that_fit_is_asked_about(
        memory: EmbeddedStore, validator: Validator) -> None:
    """"in the boxes" with two boxes: one destination, which is not said, so asked (the
    phrase is taken as one box, never as the first of several)."""
    t = Table(memory, validator, thing("Box", 0.45, -0.15, 0.025, BOX),
              thing("Box", 0.45, 0.15, 0.025, BOX, "blue"), nut(0.30, 0.0, "red"))
    q = asked(t, "put the red nut in the boxes")
    assert (q.kind, q.subject) == ("ambiguous", "box")
    assert sorted(p.answer for p in q.proposals) == ["box_1", "box_2"]
    assert q.context == {"role": "destination"}


def test_a_destination_named_by_a_pronoun_is_the_one_mentioned_before(bench: Table) -> None:
    g = plan(bench, "put the red nut in it", PlanContext(last_referents=["tray_1"]))
    assert [(s.target.name, s.destination.name if s.destination else None) for s in g.steps] \
        == [("nut_1", "tray_1")]
    assert all(s.actor == "yumi_1" for s in g.steps)


def test_the_robot_itself_is_refused_with_the_verb_said(bench: Table) -> None:
    assert asked(bench, "put yourself in the box") == Question(
        kind="ambiguous", status="refused", subject="you",
        text="I cannot place myself: I only handle the parts and containers on the table.")


def test_an_ambiguous_destination_at_a_later_step_is_asked_at_that_step(
        memory: EmbeddedStore, validator: Validator) -> None:
    t = Table(memory, validator, thing("Box", 0.45, -0.15, 0.025, BOX),
              thing("Box", 0.45, 0.15, 0.025, BOX, "blue"), nut(0.30, 0.0, "red"),
              thing("Screw", 0.38, 0.0, SCREW[2] / 2, SCREW, "blue"))
    q = asked(t, "pick the screw and put the red nut in the box")
    assert (q.kind, q.step, q.subject) == ("ambiguous", 1, "box")
    assert q.context == {"role": "destination"}


def test_an_object_cannot_be_put_in_or_on_itself(bench: Table) -> None:
    assert asked(bench, "put the box in the box") == Question(
        kind="ambiguous", status="refused", subject="box_1",
        text="I cannot put box_1 in itself.")
    assert asked(bench, "pick the red nut and put the tray on the tray") == Question(
        kind="ambiguous", status="refused", step=1, subject="tray_1",
        text="I cannot put tray_1 on itself.")


def test_an_object_an_earlier_step_takes_away_is_not_picked_again(bench: Table) -> None:
    context = PlanContext(chosen_objects={1: ["nut_1"]})
    assert asked(bench, "pick the red nut and pick the green nut", context) == Question(
        kind="ambiguous", status="no_match", step=1, subject="nut_1",
        text="nut_1 will not be on the table any more: an earlier step takes it away.")
    both = PlanContext(chosen_objects={0: ["nut_1", "nut_2"], 1: ["nut_1", "nut_2"]})
    assert asked(bench, "pick the nuts and then pick the nuts", both) == \
        Question(kind="ambiguous", status="no_match", step=1, subject="nut_1",
                 text="nut_1, nut_2 will not be on the table any more: an earlier step takes "
                      "it away.")


def test_a_missing_place_action_is_asked_with_its_destination(bench: Table) -> None:
    q = asked(bench, "put the box on the tray")
    assert (q.kind, q.step, q.subject, q.status) == ("missing_action", 0, "box_1", "refused")
    assert q.context == {"object_type": "Box", "action_class": "Place", "robot_type": "YuMi",
                         "destination": "tray_1"}
    later = asked(bench, "pick the red nut and put the box on the tray")
    assert (later.kind, later.step, later.subject) == ("missing_action", 1, "box_1")


def test_the_place_action_is_chosen_for_the_destinations_type(bench: Table) -> None:
    """A container takes the place action for containers; a part, the one for parts."""
    for text, action in (("put the red nut in the box", "place_in_container"),
                         ("put the red nut on the tray", "place_in_container"),
                         ("put the red nut next to the screw", "place_part")):
        (step,) = plan(bench, text).steps
        assert (step.action_individual, step.skill) == (action, "place"), text


# ---------------------------------------------------------------------- step after step
def test_a_part_picked_for_its_place_is_kept_in_the_gripper(bench: Table) -> None:
    assert steps(bench, "pick the red nut and put it in the box") == [
        ("pick", "nut_1", None, None, True), ("place", "nut_1", "box_1", "in", False)]
    assert steps(bench, "pick the red nut and put the green nut in the box") == [
        ("pick", "nut_1", None, None, False), ("place", "nut_2", "box_1", "in", False)]
    assert steps(bench, "pick the red nut and pick the green nut") == [
        ("pick", "nut_1", None, None, False), ("pick", "nut_2", None, None, False)]
    assert steps(bench, "put the red nut in the box and pick the green nut") == [
        ("place", "nut_1", "box_1", "in", False), ("pick", "nut_2", None, None, False)]


def test_a_part_moved_to_a_container_is_then_in_it(bench: Table) -> None:
    assert steps(bench, "move the red nut to the box and then pick the nut in the box") == [
        ("place", "nut_1", "box_1", "to", False), ("pick", "nut_1", None, None, False)]


def test_a_part_moved_to_a_part_is_then_next_to_it(memory: EmbeddedStore,
                                                   validator: Validator) -> None:
    t = Table(memory, validator, thing("Screw", 0.38, 0.0, SCREW[2] / 2, SCREW, "blue"),
              nut(0.30, 0.18, "red"), nut(0.55, -0.20, "green"))
    assert steps(t, "move the red nut to the screw and then pick the nut next to the screw") \
        == [("place", "nut_1", "screw_1", "to", False), ("pick", "nut_1", None, None, False)]


def test_a_part_put_down_again_can_be_picked_again(bench: Table) -> None:
    assert steps(bench, "pick the red nut, put it in the box, then pick the red nut") == [
        ("pick", "nut_1", None, None, True), ("place", "nut_1", "box_1", "in", False),
        ("pick", "nut_1", None, None, False)]


# ---------------------------------------------------------------------- unknown objects
def test_an_unknown_object_is_asked_about_with_what_was_measured(
        memory: EmbeddedStore, validator: Validator) -> None:
    t = Table(memory, validator, nut(0.30, 0.05, "red"),
              PerceivedObject(position=(0.40, 0.10, 0.006), color="orange",
                              dimensions=(0.0285, 0.027, 0.012)))
    q = asked(t, "pick the red nut and pick the orange object")
    assert (q.kind, q.status, q.step, q.subject) == ("unknown_object", "unknown_concept", 1,
                                                     "new_obj_1")
    assert q.text == (
        "I see an object I do not know (new_obj_1): orange, small, 28 x 27 x 12 mm, at "
        "(0.40, 0.10, 0.01). What is it? Answer with a known type, or '<name> is a <type>' "
        "for a new kind of thing.")
    assert [p.answer for p in q.proposals][:2] == ["Bolt", "Nut"]
    bolt = q.proposals[0]   # a score of three decimals: how far the evidence is from a match
    assert bolt.score == round(1.0 - bolt.evidence, 3) and 0.99 < bolt.score < 1.0


def test_an_unknown_object_seen_with_nothing_measured_says_so(memory: EmbeddedStore,
                                                             validator: Validator) -> None:
    t = Table(memory, validator, PerceivedObject(position=(0.42, -0.10, 0.006)))
    assert asked(t, "pick the new object").text.startswith(
        "I see an object I do not know (new_obj_1): no details, at (0.42, -0.10, 0.01).")


# ---------------------------------------------------------------------- parameters
def test_a_place_after_a_taught_pick_does_not_take_its_demonstration(
        tmp_path: Path, validator: Validator) -> None:
    from tests.learning.test_teaching import DEMO

    store = EmbeddedStore(tmp_path / "m.sqlite3", skill_names=SKILLS)
    try:
        t = Table(store, validator, thing("Box", 0.45, -0.15, 0.025, BOX),
                  nut(0.30, 0.05, "red"))
        Learner(store, validator, consistency=lambda data: ConsistencyReport(True, "")).commit(
            lesson_learning(store, Lesson("Nut", "pick", DEMO)))
        (picked,) = plan(t, "pick the red nut").steps
        assert picked.skill == "replay" and "demonstration" in picked.parameters
        (placed,) = plan(t, "put the red nut in the box").steps
        # the place picks the nut first with the taught pick's grasp parameters (it has none
        # but its demonstration, which is the pick's own motion, not the place's)
        assert placed.parameters == store.action_parameters(placed.action_individual)
        assert "demonstration" not in placed.parameters
    finally:
        store.close()


def test_them_after_picks_of_one_part_each_is_all_of_them_placed_one_at_a_time(
        bench: Table) -> None:
    """Regression: "pick the red nut and the green nut and put them in the box" placed only
    the green nut ("them" was the last step's part), and the red nut, picked without being
    kept, went to the output bin. Each part is now picked just before its place and held
    for it."""
    both = [("pick", "nut_1", None, None, True), ("place", "nut_1", "box_1", "in", False),
            ("pick", "nut_2", None, None, True), ("place", "nut_2", "box_1", "in", False)]
    assert steps(bench, "pick the red nut and the green nut and put them in the box") == both
    assert steps(bench, "pick the red nut, pick the green nut and put them in the box") == both
    assert steps(bench, "pick the nuts and put them in the box") == both
    # after a step of several parts, "them" is those: the screw is only picked
    assert steps(bench, "pick the screw and then pick the nuts and put them on the tray") == [
        ("pick", "screw_1", None, None, False), ("pick", "nut_1", None, None, True),
        ("place", "nut_1", "tray_1", "on", False), ("pick", "nut_2", None, None, True),
        ("place", "nut_2", "tray_1", "on", False)]
    # "it" is the last part; the first is only picked
    assert steps(bench, "pick the red nut, pick the green nut and put it in the box") == [
        ("pick", "nut_1", None, None, False), ("pick", "nut_2", None, None, True),
        ("place", "nut_2", "box_1", "in", False)]
    # a part placed twice keeps its order
    assert steps(bench, "put the red nut in the box and then put it on the tray") == [
        ("place", "nut_1", "box_1", "in", False), ("place", "nut_1", "tray_1", "on", False)]
