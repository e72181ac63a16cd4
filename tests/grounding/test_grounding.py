"""Grounding units: spatial relations, action specificity, closest-action proposals."""

from __future__ import annotations

import pytest

from semmem.grounding import geometry
from semmem.grounding.actions import choose_action, closest_actions
from semmem.memory.embedded import EmbeddedStore
from semmem.records import SceneObject


def obj(name: str, x: float, y: float, z: float = 0.005,
        dims: tuple[float, float, float] = (0.02, 0.02, 0.01)) -> SceneObject:
    return SceneObject(name=name, type="Nut", position=(x, y, z), dimensions=dims)


BOX = SceneObject(name="box_1", type="Box", position=(0.45, 0.0, 0.025),
                  dimensions=(0.12, 0.09, 0.05))


@pytest.mark.parametrize(("a", "relation", "frame", "expected"), [
    (obj("n", 0.45, 0.15), "left_of", None, True),       # +y is the robot's left
    (obj("n", 0.45, -0.15), "left_of", None, False),
    (obj("n", 0.45, -0.15), "right_of", None, True),
    (obj("n", 0.45, -0.15), "left_of", "operator", True),  # the operator faces the robot
    (obj("n", 0.60, 0.0), "behind", None, True),
    (obj("n", 0.30, 0.0), "in_front_of", None, True),
    (obj("n", 0.30, 0.0), "behind", "operator", True),
    (obj("n", 0.45, 0.08), "next_to", None, True),
    (obj("n", 0.45, 0.30), "next_to", None, False),
    (obj("n", 0.45, 0.01, 0.01), "in", None, True),
    (obj("n", 0.45, 0.01, 0.055), "on", None, True),
    (obj("n", 0.45, 0.01, 0.055), "in", None, False),
    (obj("n", 0.30, 0.0, 0.005), "in", None, False),
])
def test_relations_seen_from_the_robot_and_the_operator(a: SceneObject, relation: str,
                                                         frame: str | None,
                                                         expected: bool) -> None:
    assert geometry.holds(relation, a, BOX, frame) is expected


def test_an_object_is_not_related_to_itself() -> None:
    assert not geometry.holds("next_to", BOX, BOX)


def test_the_most_specific_action_wins(store: EmbeddedStore) -> None:
    vocab = store.vocabulary()
    into_box = choose_action(store, vocab, term="place", robot_type="YuMi", object_type="Nut",
                             destination_type="Box")
    assert into_box.action is not None and into_box.action.name == "place_in_container"
    assert "more specific than place_part" in into_box.explanation
    next_to_nut = choose_action(store, vocab, term="place", robot_type="YuMi",
                                object_type="Nut", destination_type="Screw")
    assert next_to_nut.action is not None and next_to_nut.action.name == "place_part"
    pick = choose_action(store, vocab, term="pick", robot_type="YuMi", object_type="Washer")
    assert pick.action is not None and pick.action.name == "pick_washer"


def test_no_action_gives_the_closest_ones(store: EmbeddedStore) -> None:
    vocab = store.vocabulary()
    choice = choose_action(store, vocab, term="pick", robot_type="YuMi", object_type="Box")
    assert choice.action is None and choice.question is not None
    assert choice.question.status == "refused"
    assert "No action lets YuMi pick a box" in choice.question.text
    ranked = closest_actions(vocab, "Pick", "Box", "YuMi")
    # every pick action is 4 steps from Box (Box, Container, PhysicalObject, Part, its type)
    assert [(p.answer, p.score) for p in ranked] == [
        ("pick_bolt", 4.0), ("pick_clip", 4.0), ("pick_nut", 4.0), ("pick_screw", 4.0),
        ("pick_washer", 4.0)]


def test_a_place_takes_the_grasp_of_the_objects_pick_action(store: EmbeddedStore) -> None:
    from semmem.grounding.planner import ground
    from semmem.language.parser import parse
    from semmem.memory.files import packaged_shapes
    from semmem.memory.scene_update import load_scene
    from semmem.memory.scenefile import read_scene_file
    from semmem.memory.validation import Validator
    from tests.conftest import SCENES

    load_scene(store, read_scene_file(SCENES / "workbench.yaml"), Validator(packaged_shapes()))
    plan = ground(parse("put the washer on the tray", store.lexicon()), store)
    (step,) = plan.steps
    washer = store.action_parameters("pick_washer")
    assert step.action_individual == "place_in_container"
    assert step.parameters["graspForce"] == washer["graspForce"] == 5.0  # the washer's grip
    assert step.parameters["openWidth"] == washer["openWidth"]
    assert step.parameters["releaseHeight"] == 0.03                     # the place's own
