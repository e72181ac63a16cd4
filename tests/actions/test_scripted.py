"""Scripted demonstrations of pick and place: recorded in one cell, replayed on a part at
another pose in another, with the task's effect checked (a taught pick really picks)."""

from __future__ import annotations

import json
import math

import numpy as np
import pytest

from semmem.errors import SkillError
from semmem.records import PerceivedObject, SceneSpec
from tests.actions.skill_helpers import PICK_PARAMETERS, scene_object

pytest.importorskip("pybullet")
pytestmark = pytest.mark.slow  # scripted demonstrations and replays in the simulated cell


def _part(type_name: str, x: float, y: float, yaw: float) -> PerceivedObject:
    from semmem.sim.parts import part_model

    extents = part_model(type_name).extents
    return PerceivedObject(position=(x, y, extents[2] / 2), type=type_name, color="red",
                           orientation=(0, 0, yaw), dimensions=extents)


def _replay(cell: object, demo: str, target: object, destination: object = None,
            action: str = "pick") -> object:
    from semmem.actions.base import SkillRequest
    from semmem.actions.replay import ReplaySkill

    return ReplaySkill().run(cell, SkillRequest(  # type: ignore[arg-type]
        action=action, action_individual=f"{action}_taught", actor="yumi_1",
        target=target, destination=destination,  # type: ignore[arg-type]
        parameters={"demonstration": demo}))


@pytest.mark.parametrize("type_name", ["Nut", "Screw", "Clip"])
def test_a_taught_pick_replayed_leaves_the_part_in_the_output_bin(type_name: str) -> None:
    from semmem.actions.scripted import scripted_pick
    from semmem.sim.cell import SimCell

    with SimCell.from_scene(SceneSpec(objects=(_part(type_name, 0.38, -0.12, 0.2),))) as cell:
        demo = scripted_pick(cell, scene_object(cell.observe_ground_truth()[0], "part_1"),
                             PICK_PARAMETERS[type_name])
        assert cell.in_output_bin("obj_1")
    data = json.loads(demo.to_json())
    assert data["task"] == "pick"
    assert {s.get("frame", "object") for s in data["steps"]} == {"object", "base"}
    with SimCell.from_scene(SceneSpec(objects=(_part(type_name, 0.45, 0.08, 1.9),))) as cell:
        before = cell.observe_ground_truth()[0]
        outcome = _replay(cell, demo.to_json(), scene_object(before, "part_1"))
        assert outcome.success, outcome.message  # type: ignore[attr-defined]
        assert cell.in_output_bin("obj_1")
        assert cell.observe_ground_truth() == []  # what lies in the bin is not seen


def test_a_replayed_pick_that_misses_the_bin_is_a_failure() -> None:
    """A 'pick' whose demonstration lets the part go on the table is not a pick."""
    from semmem.actions.demonstration import scripted_shift
    from semmem.sim.cell import SimCell

    with SimCell.from_scene(SceneSpec(objects=(_part("Nut", 0.38, -0.12, 0.0),))) as cell:
        shift = scripted_shift(cell, scene_object(cell.observe_ground_truth()[0], "nut_1"))
    data = json.loads(shift.to_json())
    data["task"] = "pick"
    with SimCell.from_scene(SceneSpec(objects=(_part("Nut", 0.40, 0.05, 0.5),))) as cell:
        outcome = _replay(cell, json.dumps(data),
                          scene_object(cell.observe_ground_truth()[0], "nut_1"))
    assert not outcome.success  # type: ignore[attr-defined]
    assert outcome.cause == "missed_destination"  # type: ignore[attr-defined]
    assert "output bin" in outcome.message  # type: ignore[attr-defined]


def test_a_taught_place_puts_the_part_in_the_destination_where_it_is_now() -> None:
    from semmem.actions.scripted import scripted_place
    from semmem.sim.cell import SimCell

    first = SceneSpec(objects=(_part("Nut", 0.36, -0.10, 0.0), _part("Box", 0.46, 0.05, 0.0)))
    with SimCell.from_scene(first) as cell:
        seen = cell.observe_ground_truth()
        demo = scripted_place(cell, scene_object(seen[0], "nut_1"),
                              scene_object(seen[1], "box_1"), PICK_PARAMETERS["Nut"])
    assert json.loads(demo.to_json())["task"] == "place"
    second = SceneSpec(objects=(_part("Nut", 0.40, 0.12, 1.0),
                                _part("Box", 0.45, -0.10, math.pi / 2)))
    with SimCell.from_scene(second) as cell:
        seen = cell.observe_ground_truth()
        box = scene_object(seen[1], "box_1")
        outcome = _replay(cell, demo.to_json(), scene_object(seen[0], "nut_1"), box, "place")
        assert outcome.success, outcome.message  # type: ignore[attr-defined]
        nut, _ = cell.object_pose("obj_1")
        assert np.hypot(nut[0] - 0.45, nut[1] + 0.10) < 0.05


def test_a_place_demonstration_needs_a_destination_when_replayed() -> None:
    from semmem.actions.scripted import scripted_place
    from semmem.sim.cell import SimCell

    first = SceneSpec(objects=(_part("Nut", 0.36, -0.10, 0.0), _part("Box", 0.46, 0.05, 0.0)))
    with SimCell.from_scene(first) as cell:
        seen = cell.observe_ground_truth()
        demo = scripted_place(cell, scene_object(seen[0], "nut_1"),
                              scene_object(seen[1], "box_1"))
        with pytest.raises(SkillError, match="destination"):
            _replay(cell, demo.to_json(), scene_object(seen[0], "nut_1"), None, "place")
