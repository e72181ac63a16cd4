"""``checks.problems``: what makes a frame unfit to act on, for frames no parse gives (grounding
checks every frame it is handed, from any client), each problem in full."""

from __future__ import annotations

from semmem.language.checks import problems
from semmem.language.frames import Frame, NounPhrase, Ordinal, Proximity, Relation, Step

NUT = NounPhrase(type="Nut")
BOX = NounPhrase(type="Box")


def _frame(*steps: Step, ok: bool = True) -> Frame:
    return Frame(instruction="x", ok=ok, steps=list(steps))


def test_a_sound_frame_and_a_refused_one_have_no_problems() -> None:
    assert problems(_frame(Step("place", NUT, Relation("in", BOX)))) == []
    assert problems(_frame(Step("pick", None), ok=False)) == []  # refused already


def test_a_step_without_an_object() -> None:
    assert problems(_frame(Step("pick", None))) == [
        "'pick' in the instruction has no object: say what to pick ('pick the nut')"]
    assert problems(_frame(Step(None, None))) == [
        "the correction in the instruction says nothing about what is meant"]
    assert problems(_frame(Step("pick", NUT), Step(None, None))) == [
        "the correction in step 2 says nothing about what is meant"]


def test_a_destination_that_names_nothing() -> None:
    ranked = NounPhrase(type=None, superlative="biggest")  # names something as an object
    assert problems(_frame(Step("place", NUT, Relation("in", ranked)))) == [
        "the destination in the instruction names no object: say where it goes ('in the box', "
        "'next to the tray')"]
    assert problems(_frame(Step("pick", NUT), Step("place", NUT, Relation("in", NounPhrase(
        type=None))))) == [
        "a phrase in step 2 names no object (the anchor of nothing): name it",
        "the destination in step 2 names no object: say where it goes ('in the box', 'next "
        "to the tray')"]


def test_anchors_and_relations_grounding_cannot_evaluate() -> None:
    nothing = NounPhrase(type=None)
    between = NounPhrase(type="Nut", relation=Relation("between", BOX, second=nothing))
    assert problems(_frame(Step("pick", between))) == [
        "a phrase in the instruction names no object (the anchor of nothing): name it"]
    assert problems(_frame(Step("pick", NounPhrase(type="Nut", relation=Relation("atop", BOX)))
                           )) == ["'atop' in the instruction is no relation I can evaluate"]
    negated = NounPhrase(type="Nut", negated={"relation": Relation("beside", nothing)})
    assert problems(_frame(Step("pick", NUT), Step("pick", negated))) == [
        "'beside' in step 2 is no relation I can evaluate",
        "a phrase in step 2 names no object (the anchor of nothing): name it"]
    assert problems(_frame(Step("pick", NounPhrase(type=None)))) == [
        "a phrase in the instruction names no object (the object of nothing): name it"]


def test_pronouns_ranks_and_distances() -> None:
    assert problems(_frame(Step("pick", NounPhrase(pronoun="yonder", quantity=None)))) == [
        "'yonder' in the instruction refers to nothing I know"]
    twice = NounPhrase(type="Nut", ordinal=Ordinal(1, "left"), superlative="biggest")
    assert problems(_frame(Step("pick", twice))) == [
        "a phrase in the instruction ranks its object twice (by row, size or distance): say "
        "one"]
    odd = NounPhrase(type="Nut", proximity=Proximity("middlest", NounPhrase(type=None)))
    assert problems(_frame(Step("pick", odd))) == [
        "'middlest' in the instruction is no distance I can evaluate",
        "a phrase in the instruction names no object (the anchor of nothing): name it"]
    rank0 = NounPhrase(type="Nut", proximity=Proximity("nearest", BOX, rank=0))
    assert problems(_frame(Step("pick", rank0))) == [
        "'nearest' in the instruction is no distance I can evaluate"]
    fine = NounPhrase(type="Nut", proximity=Proximity("furthest", BOX, rank=2))
    assert problems(_frame(Step("pick", fine))) == []


def test_what_names_an_object_but_no_destination() -> None:
    # an object may rest on a rank, a relation or "other"; a destination may not
    for np in (NounPhrase(type=None, ordinal=Ordinal(1, "left")),
               NounPhrase(type=None, proximity=Proximity("nearest", BOX)),
               NounPhrase(type=None, relation=Relation("next_to", BOX)),
               NounPhrase(type=None, negated={"pronoun": "that one"}),
               NounPhrase(type=None, color="red"), NounPhrase(type=None, colors=["red", "blue"]),
               NounPhrase(type=None, size="big"), NounPhrase(type=None, shape="round"),
               NounPhrase(type=None, noun="gizmo")):
        assert problems(_frame(Step("pick", np))) == [], np
    for np in (NounPhrase(type=None, color="red"), NounPhrase(type=None, noun="gizmo"),
               NounPhrase(pronoun="it", quantity=None)):
        assert problems(_frame(Step("place", NUT, Relation("in", np)))) == [], np
