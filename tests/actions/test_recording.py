"""Recordings made outside the simulator (tool poses in the robot base frame over time, with
units) become demonstrations replay can follow, or are refused with what replay cannot
follow. ``tests/data/demonstrations/sprocket-pick.recording.json`` was written by hand from
docs/formats.md, as another system would write a lead-through recording."""

from __future__ import annotations

import copy
import json
import math
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from semmem.actions.recording import Pose, Recording, is_recording, to_demonstration
from semmem.errors import SkillError

HAND_WRITTEN = Path(__file__).resolve().parents[1] / "data" / "demonstrations" / \
    "sprocket-pick.recording.json"
SPROCKET = (0.028, 0.028, 0.012)


def _hand_written() -> dict[str, Any]:
    return dict(json.loads(HAND_WRITTEN.read_text(encoding="utf-8")))


def _convert(data: dict[str, Any], task: str = "pick", **kw: Any) -> Any:
    recording = Recording.from_json(json.dumps(data))
    pose = kw.pop("object_pose", recording.object or Pose((0.38, -0.10, 0.006), 0.0))
    return to_demonstration(recording, task, object_pose=pose, object_extents=SPROCKET, **kw)


def test_the_hand_written_recording_becomes_a_demonstration_relative_to_the_part() -> None:
    text = HAND_WRITTEN.read_text(encoding="utf-8")
    assert is_recording(text)
    demo = _convert(_hand_written())
    assert demo.task == "pick" and demo.object_type == "Sprocket"
    events = [(s.gripper, s.frame) for s in demo.steps if s.gripper]
    assert events == [("open", "object"), ("close", "object"), ("open", "base")]
    grasp = next(s for s in demo.steps if s.gripper == "close")
    # the grasp 3.6 mm above the table, 2.4 mm under the part's centre, at its middle
    assert grasp.pose == pytest.approx((0.0, 0.0, -0.0024, 0.0), abs=1e-4)
    assert grasp.width == pytest.approx(0.040) and grasp.force == 10.0
    release = next(s for s in demo.steps if s.gripper == "open" and s.frame == "base")
    assert release.pose[:3] == pytest.approx((0.20, -0.03, 0.12), abs=1e-4)
    # the path from the part to the bin (over (300, -60)) is not kept: replay plans it anew
    assert not any(abs(s.pose[0] - 0.3) < 0.01 for s in demo.steps if s.frame == "base")
    assert demo.steps[0].motion == "joint" and all(s.motion == "linear" for s in demo.steps[1:])
    assert len(demo.steps) < len(_hand_written()["samples"])  # straight runs simplified


def _in_metres_xyzw(data: dict[str, Any]) -> dict[str, Any]:
    out = copy.deepcopy(data)
    out["units"] = {"length": "m", "angle": "rad"}
    out["orientation"] = "quaternion_xyzw"
    out["object"] = {"position": [v / 1000 for v in data["object"]["position"]], "yaw": 0.0}
    for sample in out["samples"]:
        sample["position"] = [v / 1000 for v in sample["position"]]
        w, x, y, z = sample["orientation"]
        sample["orientation"] = [x, y, z, w]
        sample["gripper"] = sample["gripper"] / 1000
    return out


def _in_rpy_degrees(data: dict[str, Any]) -> dict[str, Any]:
    out = copy.deepcopy(data)
    out["orientation"] = "rpy"
    for sample in out["samples"]:
        sample["orientation"] = [180.0, 0.0, 90.0]  # pointing down, fingers along base y
    return out


@pytest.mark.parametrize("variant", [_in_metres_xyzw, _in_rpy_degrees],
                         ids=["metres and xyzw quaternions", "roll pitch yaw in degrees"])
def test_the_same_recording_in_other_units_gives_the_same_demonstration(variant: Any) -> None:
    expected = _convert(_hand_written())
    other = _convert(variant(_hand_written()))
    assert len(other.steps) == len(expected.steps)
    for a, b in zip(other.steps, expected.steps, strict=True):
        assert a.pose == pytest.approx(b.pose, abs=2e-4)
        assert (a.gripper, a.frame, a.motion) == (b.gripper, b.frame, b.motion)
        assert a.width == pytest.approx(b.width)


def test_a_recording_of_the_flange_is_turned_into_fingertip_poses() -> None:
    from semmem.sim.geometry import matrix_to_quat, quat_to_matrix, transform
    from semmem.sim.kinematics import ArmChain

    data = _in_metres_xyzw(_hand_written())
    flange_to_tips = ArmChain.of("r").tool
    for sample in data["samples"]:
        tips = transform(sample["position"], quat_to_matrix(sample["orientation"]))
        flange = tips @ np.linalg.inv(flange_to_tips)
        sample["position"] = flange[:3, 3].tolist()
        sample["orientation"] = list(matrix_to_quat(flange[:3, :3]))
    data["tool"] = "flange"
    expected = _convert(_in_metres_xyzw(_hand_written()))
    for a, b in zip(_convert(data).steps, expected.steps, strict=True):
        assert a.pose == pytest.approx(b.pose, abs=1e-4)


def test_a_gripper_recorded_as_open_and_closed_gives_the_events() -> None:
    data = _hand_written()
    for sample in data["samples"]:
        sample["gripper"] = "closed" if 5.0 <= sample["t"] <= 10.0 else "open"
    demo = _convert(data)
    assert [s.gripper for s in demo.steps if s.gripper] == ["open", "close", "open"]
    assert demo.steps[0].width == pytest.approx(0.05)  # "open": as wide as the gripper opens


def test_a_place_is_kept_relative_to_its_destination() -> None:
    data = _hand_written()
    data["task"] = "place"
    box = Pose((0.21, -0.03, 0.025), math.pi / 2)
    demo = _convert(data, "place", destination=box)
    release = next(s for s in demo.steps if s.gripper == "open" and s.frame == "destination")
    # (0.200, -0.030) seen from a box at (0.210, -0.030) turned a quarter: 1 cm along its y
    assert release.pose[:3] == pytest.approx((0.0, 0.01, 0.095), abs=1e-4)
    assert release.pose[3] == pytest.approx(-math.pi / 2, abs=1e-3)


def _tilted(data: dict[str, Any]) -> dict[str, Any]:
    half = math.radians(40) / 2  # 40 degrees about the base frame's x, at the grasp
    turn = [math.cos(half), math.sin(half), 0.0, 0.0]  # w, x, y, z
    w1, x1, y1, z1 = turn
    w2, x2, y2, z2 = data["samples"][5]["orientation"]
    data["samples"][5]["orientation"] = [
        w1 * w2 - x1 * x2 - y1 * y2 - z1 * z2, w1 * x2 + x1 * w2 + y1 * z2 - z1 * y2,
        w1 * y2 - x1 * z2 + y1 * w2 + z1 * x2, w1 * z2 + x1 * y2 - y1 * x2 + z1 * w2]
    return data


def _edit(path: str, value: Any) -> Any:
    def change(data: dict[str, Any]) -> dict[str, Any]:
        keys = path.split(".")
        place: Any = data
        for key in keys[:-1]:
            place = place[int(key)] if key.isdigit() else place[key]
        last = keys[-1]
        place[int(last) if last.isdigit() else last] = value
        return data
    return change


def _no_grasp(data: dict[str, Any]) -> dict[str, Any]:
    for sample in data["samples"]:
        sample["gripper"] = 40
    return data


def _two_grasps(data: dict[str, Any]) -> dict[str, Any]:
    for sample in data["samples"]:
        if sample["t"] >= 12.0:
            sample["gripper"] = 20
    return data


def _never_lets_go(data: dict[str, Any]) -> dict[str, Any]:
    for sample in data["samples"]:
        if sample["t"] >= 5.5:
            sample["gripper"] = 27.6
    return data


@pytest.mark.parametrize(("change", "expected"), [
    (_tilted, "it leans 40 degrees"),
    (_edit("samples.5.position", [380, -100, -8]), "8.0 mm below"),
    (_no_grasp, "never closes"),
    (_two_grasps, "one grasp in a recording, got 2"),
    (_never_lets_go, "never opens again"),
    (_edit("samples.12.position", [450, 150, 120]), "let go over the output bin"),
    (_edit("units", {"length": "inch"}), "units.length to be one of m, mm"),
    (_edit("orientation", "euler"), "orientation to be one of"),
    (_edit("samples.3.t", 0.5), "times to increase"),
    (_edit("samples.2.gripper", 90), "0 to 50 mm"),
    (_edit("samples.2.orientation", [0, 0, 0, 0]), "unit quaternion"),
    (_edit("samples.2.position", [1, 2]), "position as [x, y, z]"),
    (_edit("tool", "wrist"), "tool to be one of fingertips, flange"),
    (_edit("grip_force", 400), "grip_force in newtons"),
    (_edit("version", 2), "version 1"),
    (_edit("samples", []), "at least 2 samples"),
])
def test_what_replay_cannot_follow_is_refused_with_what_and_where(change: Any,
                                                                  expected: str) -> None:
    with pytest.raises(SkillError, match=expected.replace("[", r"\[").replace("]", r"\]")):
        _convert(change(_hand_written()))


def test_a_recording_of_another_task_is_refused() -> None:
    with pytest.raises(SkillError, match="a recording of the task 'shift'; it shows 'pick'"):
        _convert(_hand_written(), "shift")


def test_a_place_needs_its_destination() -> None:
    data = _hand_written()
    data["task"] = "place"
    with pytest.raises(SkillError, match="destination's pose"):
        _convert(data, "place")
