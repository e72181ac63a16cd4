"""Closest by evidence: types proposed for an unknown object and actions for a missing one,
ranked by what was measured against the types' has-structure and recognition signatures, with
the reason; --yes makes no permanent change on weak evidence."""

from __future__ import annotations

import pytest

from semmem.dialogue.channels import AcceptFirst
from semmem.grounding.evidence import STRONG_EVIDENCE, rank_types, type_evidence
from semmem.memory.embedded import EmbeddedStore
from semmem.memory.scene_update import load_scene
from semmem.memory.scenefile import read_scene_file
from semmem.memory.validation import Validator
from semmem.records import PerceivedObject, SceneObject, SceneSpec
from semmem.session import Session
from tests.conftest import SCENES


def _unknown(dims: tuple[float, float, float] | None, shape: str | None = None,
             color: str | None = "orange") -> SceneObject:
    return SceneObject(name="new_obj_1", type="NewObject", position=(0.4, 0.0, 0.01),
                       color=color, shape=shape, dimensions=dims)


@pytest.mark.parametrize(("dims", "shape", "best"), [
    ((0.0150, 0.0130, 0.0065), "hexagonal", "Nut"),      # an M8 nut the camera did not type
    ((0.0160, 0.0159, 0.0017), "ring", "Washer"),
    ((0.0470, 0.0100, 0.0100), None, "Screw"),           # a long screw, shape not seen
    ((0.1190, 0.0890, 0.0490), "rectangular", "Box"),
])
def test_the_type_the_measurements_fit_comes_first_and_strong(
        store: EmbeddedStore, dims: tuple[float, float, float], shape: str | None,
        best: str) -> None:
    ranked = rank_types(_unknown(dims, shape), store.vocabulary())
    assert ranked[0].type == best
    assert ranked[0].score >= STRONG_EVIDENCE > ranked[1].score
    assert "like a" in ranked[0].reason


def test_an_object_like_no_type_has_only_weak_proposals_with_reasons(
        store: EmbeddedStore) -> None:
    orange = _unknown((0.028, 0.028, 0.012), "irregular")  # the paper's Experiment 3 part
    ranked = rank_types(orange, store.vocabulary())
    assert all(e.score < STRONG_EVIDENCE for e in ranked)
    clip = type_evidence(orange, "Clip", store.vocabulary())
    assert "short side differs" in clip.reason and clip.score < 0.1


def test_a_shape_that_contradicts_the_type_weakens_it(store: EmbeddedStore) -> None:
    vocab = store.vocabulary()
    hexagonal = type_evidence(_unknown((0.015, 0.013, 0.0065), "hexagonal"), "Nut", vocab)
    round_one = type_evidence(_unknown((0.015, 0.013, 0.0065), "cylindrical"), "Nut", vocab)
    assert round_one.score < 0.5 * hexagonal.score
    assert "cylindrical, a nut is hexagonal" in round_one.reason


def test_without_dimensions_the_evidence_is_never_strong(store: EmbeddedStore) -> None:
    ranked = rank_types(_unknown(None, "hexagonal"), store.vocabulary())
    assert ranked[0].type == "Nut" and ranked[0].score < STRONG_EVIDENCE


def _experiment3(store: EmbeddedStore, validator: Validator) -> None:
    load_scene(store, read_scene_file(SCENES / "experiment3.yaml"), validator)


def test_yes_does_not_retype_the_orange_part_as_anything(store: EmbeddedStore,
                                                       validator: Validator) -> None:
    _experiment3(store, validator)
    before = store.ontology_path.read_bytes()
    result = Session(store, validator, AcceptFirst()).run("pick the new object")
    assert result.status == "needs_answer"
    assert result.message is not None and "evidence 0.75 or more" in result.message
    assert store.scene_snapshot()["new_obj_1"].type == "NewObject"
    assert store.ontology_path.read_bytes() == before
    assert result.question is not None and all(
        p.evidence is not None and p.evidence < STRONG_EVIDENCE
        for p in result.question.proposals)


def test_yes_retypes_on_strong_evidence_of_a_learned_type(store: EmbeddedStore,
                                                         validator: Validator) -> None:
    from semmem.dialogue.channels import Scripted

    _experiment3(store, validator)
    Session(store, validator, Scripted(["sprocket is a part", "pick_nut"])).run(
        "pick the new object")
    another = PerceivedObject(position=(0.45, 0.12, 0.006), color="orange",
                              dimensions=(0.0281, 0.0279, 0.0121), shape="irregular")
    load_scene(store, SceneSpec(objects=(*[o.to_perceived() for o in store.scene_objects()],
                                         another)), validator)
    assert store.scene_snapshot()["new_obj_2"].type == "NewObject"
    result = Session(store, validator, AcceptFirst()).run("pick the new object")
    assert result.status == "done", result.to_json()
    assert store.scene_snapshot()["new_obj_2"].type == "Sprocket"
    assert [s.name for s in store.vocabulary().signatures_of("Sprocket")] == [
        "signature_sprocket_1", "signature_sprocket_2"]  # a second example refines it


def test_missing_actions_are_proposed_by_what_the_object_resembles(
        store: EmbeddedStore, validator: Validator) -> None:
    from semmem.dialogue.channels import NoInput

    load_scene(store, read_scene_file(SCENES / "experiment1.yaml"), validator)
    result = Session(store, validator, NoInput()).run("pick the box")
    assert result.status == "refused" and result.question is not None
    proposals = result.question.proposals
    assert all(p.evidence is not None and p.evidence < STRONG_EVIDENCE for p in proposals)
    assert "for Clip" in next(p.reason for p in proposals if p.answer == "pick_clip")
    yes = Session(store, validator, AcceptFirst()).run("pick the box")
    assert yes.status == "needs_answer" and not yes.learned
    assert "pick_box" not in {a.name for a in store.vocabulary().actions}
