"""Issue 25: grounding checks a frame again, so that a slip of the parser cannot reach a skill.

Frames are built by hand here, as a parser with a bug could give them (the parser's own check
would refuse them first): a step with no object, a destination that names nothing (the frame
that put the screw into the box for "to the upper left of the washer"), a relation grounding
cannot evaluate, a proximity to the table, "other" with nothing referred to before, "near me".
Each is refused or asked, and nothing is planned. Then proximity and demonstratives on the
workbench table, by value.

The table (tests/data/scenes/workbench.yaml): nut_1 green (0.33, 0.15), nut_2 red (0.33, -0.15),
nut_3 blue (0.40, 0.05), screw_1 blue (0.36, -0.05), screw_2 blue (0.30, 0.02), washer_1 gray
(0.45, 0.22), box_1 gray (0.46, -0.15), tray_1 black (0.48, 0.12); y is the robot's left.
"""

from __future__ import annotations

import pytest

from semmem.grounding.planner import PlanContext, ground
from semmem.language.frames import Frame, NounPhrase, Ordinal, Proximity, Relation, Step
from semmem.language.parser import parse
from semmem.memory.embedded import EmbeddedStore


def nut(**kw: object) -> NounPhrase:
    return NounPhrase(type="Nut", **kw)  # type: ignore[arg-type]


SLIPS = {
    "a step with no object": Step("pick", None),
    "a destination of no type": Step("place", NounPhrase(type="Screw"), Relation(
        "to", NounPhrase(type=None, ordinal=Ordinal(1, "top"),
                         relation=Relation("left_of", NounPhrase(type="Washer"))))),
    "a relation grounding cannot evaluate": Step("place", NounPhrase(type="Washer"), Relation(
        "away_from", NounPhrase(type="Screw"))),
    "a proximity it cannot evaluate": Step("pick", nut(proximity=Proximity(
        "beside", NounPhrase(pronoun="you", quantity=None)))),
    "a phrase that names nothing": Step("pick", nut(relation=Relation("next_to", NounPhrase()))),
    "two ranks for one object": Step("pick", nut(ordinal=Ordinal(1, "left"), proximity=Proximity(
        "nearest", NounPhrase(pronoun="you", quantity=None)))),
}


@pytest.mark.parametrize("name", list(SLIPS))
def test_a_frame_the_parser_should_have_refused_is_refused(table: EmbeddedStore,
                                                           name: str) -> None:
    frame = Frame(instruction=name, ok=True, steps=[SLIPS[name]])
    g = ground(frame, table, PlanContext())
    assert g.steps == [] and g.question is not None, name
    assert g.question.status == "refused" and "I will not act on" in g.question.text


def plan(table: EmbeddedStore, text: str, *previous: str) -> tuple[list[str], str | None]:
    frame = parse(text, table.lexicon())
    assert frame.ok, frame.error
    g = ground(frame, table, PlanContext(last_referents=list(previous)))
    return [s.target.name for s in g.steps], (g.question.text if g.question else None)


def test_proximity_is_measured_from_the_participant_or_the_anchor(table: EmbeddedStore) -> None:
    assert plan(table, "pick the screw nearest you") == (["screw_2"], None)
    assert plan(table, "pick the nut closest to me") == (["nut_3"], None)
    assert plan(table, "pick the screw furthest from you") == (["screw_1"], None)
    assert plan(table, "pick the nut closest to the tray") == (["nut_3"], None)
    assert plan(table, "pick the nut furthest from the box") == (["nut_1"], None)
    assert plan(table, "pick the second closest screw to you") == (["screw_1"], None)
    found, question = plan(table, "pick the nut closest to you")  # nut_1 and nut_2: level
    assert found == [] and question is not None and "nut_1" in question and "nut_2" in question
    found, question = plan(table, "pick the fourth closest nut to you")
    assert found == [] and question is not None and "only 3 fit" in question


def test_no_anchor_of_a_proximity_is_taken_for_itself(table: EmbeddedStore) -> None:
    assert plan(table, "pick the nut closest to the blue nut") == (["nut_1"], None)


def test_proximity_to_the_table_is_asked(table: EmbeddedStore) -> None:
    found, question = plan(table, "pick the nut closest to the table")
    assert found == [] and question is not None and "Everything lies on the table" in question


def test_a_demonstrative_is_taken_only_for_a_single_salient_object(table: EmbeddedStore) -> None:
    assert plan(table, "pick this washer") == (["washer_1"], None)
    found, question = plan(table, "pick that nut", "nut_1")  # nut_1 was referred to before
    assert found == [] and question is not None and "where you point" in question
    assert plan(table, "pick these two blue screws") == (["screw_1", "screw_2"], None)


def test_other_needs_something_referred_to_before(table: EmbeddedStore) -> None:
    found, question = plan(table, "pick the other screw")
    assert found == [] and question is not None and "other than which" in question
    assert plan(table, "pick the other screw", "screw_1") == (["screw_2"], None)
    # inside a destination, "another" is another than the object placed: nut_2 or nut_3
    found, question = plan(table, "put the green nut on top of another nut")
    assert found == [] and question is not None
    assert "nut_2" in question and "nut_3" in question and "nut_1" not in question


def test_near_a_participant_is_refused_with_what_to_say(table: EmbeddedStore) -> None:
    found, question = plan(table, "pick the nut next to me")
    assert found == [] and question is not None and "closest to you" in question


def test_the_same_is_the_last_mentioned(table: EmbeddedStore) -> None:
    found, question = plan(table, "put the green nut in the box and the red nut in the same box")
    assert question is None and found == ["nut_1", "nut_2"]
    found, question = plan(table, "put the red nut in the same box")
    assert found == [] and question is not None and "same box as what" in question.lower()
