"""Demonstrations as data and the replay skill."""

from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from semmem.actions.demonstration import (
    Demonstration,
    DemoStep,
    object_frame,
    to_object,
    to_world,
)
from semmem.errors import SkillError
from semmem.records import PerceivedObject, SceneObject, SceneSpec

DEMO = {
    "format": "semmem-demonstration",
    "version": 1,
    "object_type": "Nut",
    "steps": [
        {"pose": [0.0, 0.0, 0.08, 0.0], "motion": "joint", "gripper": "open", "width": 0.03},
        {"pose": [0.0, 0.0, 0.0, 0.0], "gripper": "close", "force": 10.0},
        {"pose": [0.0, 0.0, 0.06, 0.0]},
    ],
}


def test_demonstration_round_trips_through_json(tmp_path: Path) -> None:
    demo = Demonstration.from_json(json.dumps(DEMO))
    assert demo.object_type == "Nut"
    assert demo.steps[1] == DemoStep((0.0, 0.0, 0.0, 0.0), "linear", "close", 0.03, 10.0)
    demo.save(tmp_path / "demo.json")
    assert Demonstration.load(tmp_path / "demo.json") == demo
    assert Demonstration.from_json(demo.to_json()) == demo


@pytest.mark.parametrize(
    ("change", "message"),
    [
        ({"format": "other"}, "format"),
        ({"version": 7}, "version"),
        ({"steps": []}, "non-empty"),
        ({"steps": [{"pose": [0, 0, 0]}]}, "dx, dy, dz, dyaw"),
        ({"steps": [{"pose": [0, 0, 5, 0]}]}, "within 1 m"),
        ({"steps": [{"pose": [0, 0, 0, 0], "gripper": "squeeze"}]}, "open, close or null"),
        ({"steps": [{"pose": [0, 0, 0, 0], "motion": "teleport"}]}, "motion"),
        ({"steps": [{"pose": [0, 0, 0, 0], "force": 400}]}, "force"),
    ],
)
def test_invalid_demonstrations_say_what_was_expected(change: dict, message: str) -> None:
    with pytest.raises(SkillError, match=message):
        Demonstration.from_json(json.dumps({**DEMO, **change}))
    with pytest.raises(SkillError, match="JSON"):
        Demonstration.from_json("import os")


def test_poses_are_relative_to_the_object_frame() -> None:
    origin, yaw = np.array([0.4, 0.1, 0.003]), 0.5
    position, gripper_yaw = to_world((0.0, 0.08, 0.05, 0.2), origin, yaw)
    assert position == pytest.approx(
        [0.4 - 0.08 * math.sin(0.5), 0.1 + 0.08 * math.cos(0.5), 0.053]
    )
    assert gripper_yaw == pytest.approx(0.7)
    assert to_object(position, gripper_yaw, origin, yaw) == pytest.approx((0.0, 0.08, 0.05, 0.2))
    target = SceneObject(
        name="nut_1", type="Nut", position=(0.4, 0.1, 0.003), orientation=(0, 0, 0.5)
    )
    assert object_frame(target)[1] == 0.5


def test_a_scripted_demonstration_replays_on_a_part_at_another_pose() -> None:
    pytest.importorskip("pybullet")
    from semmem.actions.base import SkillRequest
    from semmem.actions.demonstration import scripted_shift
    from semmem.actions.replay import ReplaySkill
    from semmem.sim.cell import SimCell
    from semmem.sim.parts import part_model
    from tests.actions.skill_helpers import scene_object

    extents = part_model("Nut").extents

    def nut_at(x: float, y: float, yaw: float) -> SceneSpec:
        record = PerceivedObject(
            position=(x, y, extents[2] / 2),
            type="Nut",
            color="red",
            orientation=(0, 0, yaw),
            dimensions=extents,
        )
        return SceneSpec(objects=(record,))

    with SimCell.from_scene(nut_at(0.38, -0.12, 0.0)) as cell:
        before = cell.observe_ground_truth()[0]
        demo = scripted_shift(cell, scene_object(before, "nut_1"), (0.0, 0.08))
        after = cell.observe_ground_truth()[0]
        assert np.allclose(
            np.subtract(after.position, before.position)[:2], (0.0, 0.08), atol=0.006
        )
    text = demo.to_json()
    assert json.loads(text)["format"] == "semmem-demonstration"

    yaw = math.pi / 2  # the part is turned a quarter: the taught shift (+y of the part) is now -x
    with SimCell.from_scene(nut_at(0.42, 0.06, yaw)) as cell:
        before = cell.observe_ground_truth()[0]
        outcome = ReplaySkill().run(
            cell,
            SkillRequest(
                action="shift",
                action_individual="shift_nut",
                actor="yumi_1",
                target=scene_object(before, "nut_1"),
                parameters={"demonstration": text},
            ),
        )
        assert outcome.success, outcome.message
        after = cell.observe_ground_truth()[0]
        assert np.allclose(
            np.subtract(after.position, before.position)[:2], (-0.08, 0.0), atol=0.008
        )


def test_replay_without_a_demonstration_is_a_skill_error() -> None:
    pytest.importorskip("pybullet")
    from semmem.actions.base import SkillRequest
    from semmem.actions.replay import ReplaySkill

    request = SkillRequest(
        action="shift",
        action_individual="shift_nut",
        actor="yumi_1",
        target=SceneObject(name="nut_1", type="Nut", position=(0.4, 0.0, 0.003)),
    )
    with pytest.raises(SkillError, match="demonstration"):
        ReplaySkill().run(None, request)  # type: ignore[arg-type]
