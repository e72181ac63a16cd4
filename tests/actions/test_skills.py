"""The skills in the simulated cell: the paper's experiments at skill level, failures, determinism.

Every test builds its own headless cell; a pick takes a few seconds of wall time.
"""

from __future__ import annotations

import numpy as np
import pytest

from semmem.actions.base import SkillRequest
from semmem.actions.pick import PickSkill
from semmem.actions.place import PlaceSkill
from semmem.actions.registry import SkillRegistry
from semmem.errors import SkillError
from semmem.records import PerceivedObject, SceneSpec
from semmem.sim.cell import SimCell
from semmem.sim.parts import part_model
from semmem.sim.scenes import demo_scene, random_scene
from tests.actions.skill_helpers import (
    PICK_PARAMETERS,
    PLACE_IN_CONTAINER,
    PLACE_PART,
    by_type,
    scene_object,
)

pytest.importorskip("pybullet")
pytestmark = pytest.mark.slow  # each test runs skills in a simulated cell (seconds)


def pick_request(record: PerceivedObject, name: str, **kwargs) -> SkillRequest:
    return SkillRequest(
        action="pick",
        action_individual=f"pick_{str(record.type).lower()}",
        actor="yumi_1",
        target=scene_object(
            record, name, **{k: kwargs.pop(k) for k in ("dx", "dy") if k in kwargs}
        ),
        parameters=PICK_PARAMETERS[str(record.type)],
        **kwargs,
    )


def test_skills_are_registered_under_their_entry_point_names() -> None:
    registry = SkillRegistry.from_entry_points()
    assert {"pick", "place", "replay"} <= set(registry.names())
    assert registry.get("pick").name == "pick"
    assert registry.get("place").name == "place"
    assert registry.get("replay").name == "replay"


def test_experiment_1_pick_the_screw_then_the_nut() -> None:
    """The paper's Experiment 1 table: pick the blue screw, then (same cell) the green nut."""
    with SimCell.from_scene(demo_scene()) as cell:
        seen = by_type(cell.observe_ground_truth())
        outcome = PickSkill().run(cell, pick_request(seen["Screw"], "screw_1"))
        assert outcome.success, outcome.message
        assert outcome.sim_time > 1.0 and outcome.cause is None
        left = by_type(cell.observe_ground_truth())
        assert "Screw" not in left and set(left) == {"Nut", "Box"}
        outcome = PickSkill().run(cell, pick_request(left["Nut"], "nut_1"))
        assert outcome.success, outcome.message
        assert set(by_type(cell.observe_ground_truth())) == {"Box"}


def test_pick_and_place_the_nut_in_the_box() -> None:
    with SimCell.from_scene(demo_scene()) as cell:
        seen = by_type(cell.observe_ground_truth())
        held = PickSkill().run(cell, pick_request(seen["Nut"], "nut_1", keep_holding=True))
        assert held.success, held.message
        assert any(r.label and r.label.startswith("held by") for r in cell.observe_ground_truth())
        placed = PlaceSkill().run(
            cell,
            SkillRequest(
                action="place",
                action_individual="place_in_container",
                actor="yumi_1",
                target=scene_object(seen["Nut"], "nut_1"),
                destination=scene_object(seen["Box"], "box_1"),
                relation="in",
                parameters=PLACE_IN_CONTAINER,
            ),
        )
        assert placed.success, placed.message
        after = by_type(cell.observe_ground_truth())
        box = np.asarray(after["Box"].position)
        nut = np.asarray(after["Nut"].position)
        assert np.all(np.abs(nut[:2] - box[:2]) < np.asarray(part_model("Box").extents[:2]) / 2)
        assert nut[2] < part_model("Box").extents[2]


def test_place_picks_first_and_puts_left_of_the_box() -> None:
    with SimCell.from_scene(demo_scene()) as cell:
        seen = by_type(cell.observe_ground_truth())
        placed = PlaceSkill().run(
            cell,
            SkillRequest(
                action="place",
                action_individual="place_part",
                actor="yumi_1",
                target=scene_object(seen["Screw"], "screw_1"),
                destination=scene_object(seen["Box"], "box_1"),
                relation="left_of",
                parameters=PLACE_PART,
            ),
        )
        assert placed.success, placed.message
        after = by_type(cell.observe_ground_truth())
        assert (
            after["Screw"].position[1] > after["Box"].position[1] + part_model("Box").extents[1] / 2
        )
        assert after["Screw"].position[2] < 0.01


def test_place_without_destination_is_a_skill_error() -> None:
    with SimCell.from_scene(demo_scene()) as cell:
        seen = by_type(cell.observe_ground_truth())
        request = SkillRequest(
            action="place",
            action_individual="place_part",
            actor="yumi_1",
            target=scene_object(seen["Nut"], "nut_1"),
            relation="in",
            parameters=PLACE_PART,
        )
        with pytest.raises(SkillError, match="destination"):
            PlaceSkill().run(cell, request)


def test_unreachable_target_is_reported_not_attempted() -> None:
    far = PerceivedObject(
        position=(0.85, 0.0, 0.00325), type="Nut", color="red", dimensions=part_model("Nut").extents
    )
    with SimCell.from_scene(SceneSpec(objects=(far,))) as cell:
        (seen,) = cell.observe_ground_truth()
        outcome = PickSkill().run(cell, pick_request(seen, "nut_1"))
        assert not outcome.success and outcome.cause == "unreachable"
        assert np.allclose(cell.observe_ground_truth()[0].position, seen.position, atol=1e-4)


def test_a_stale_pose_gives_no_grasp_and_nothing_moves_to_the_bin() -> None:
    """Memory says the nut is 4 cm from where it lies: the fingers close on nothing."""
    with SimCell.from_scene(demo_scene()) as cell:
        seen = by_type(cell.observe_ground_truth())
        outcome = PickSkill().run(cell, pick_request(seen["Nut"], "nut_1", dx=-0.04))
        assert not outcome.success and outcome.cause == "no_grasp"
        assert "Nut" in by_type(cell.observe_ground_truth())


def test_the_skill_acts_on_the_remembered_pose_not_the_true_one() -> None:
    """A 3 mm perception error is within the fingers' reach: the pick still succeeds."""
    with SimCell.from_scene(demo_scene()) as cell:
        seen = by_type(cell.observe_ground_truth())
        outcome = PickSkill().run(cell, pick_request(seen["Nut"], "nut_1", dx=0.003, dy=-0.002))
        assert outcome.success, outcome.message


def test_same_seed_same_outcome() -> None:
    """Two cells built from the same seeded scene end in the same state after the same pick."""
    spec = random_scene(np.random.default_rng(42), 4, first="Clip")
    results = []
    for _ in range(2):
        with SimCell.from_scene(spec, seed=42) as cell:
            target = cell.observe_ground_truth()[0]
            outcome = PickSkill().run(cell, pick_request(target, "clip_1"))
            results.append(
                (
                    outcome.success,
                    outcome.cause,
                    round(outcome.sim_time, 6),
                    [r.position for r in cell.observe_ground_truth()],
                )
            )
    assert results[0] == results[1]
    assert results[0][0]


def test_a_held_part_stays_held_across_save_and_load(tmp_path) -> None:
    """`semmem run` continues in the same cell in a later process: the grasp survives."""
    path = tmp_path / "cell.json"
    with SimCell.from_scene(demo_scene()) as cell:
        seen = by_type(cell.observe_ground_truth())
        assert PickSkill().run(cell, pick_request(seen["Nut"], "nut_1", keep_holding=True)).success
        cell.save_state(path)
    with SimCell.load_state(path) as cell:
        assert cell.held["l"] or cell.held["r"]
        cell.run(0.5)
        nut = by_type(cell.observe_ground_truth())["Nut"]
        assert nut.label is not None and nut.label.startswith("held by")
        assert nut.position[2] > 0.05
        placed = PlaceSkill().run(
            cell,
            SkillRequest(
                action="place",
                action_individual="place_in_container",
                actor="yumi_1",
                target=scene_object(seen["Nut"], "nut_1"),
                destination=scene_object(seen["Box"], "box_1"),
                relation="in",
                parameters=PLACE_IN_CONTAINER,
            ),
        )
        assert placed.success, placed.message
