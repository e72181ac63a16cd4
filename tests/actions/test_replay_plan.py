"""A demonstration recorded at one pose and replayed at others: planned anew for the pose at
hand (either arm, the part's yaw and symmetries), checked for reach and clearance before
anything moves, refused with the reason when no arm can follow it."""

from __future__ import annotations

import json
import math
from dataclasses import replace

import numpy as np
import pytest

from semmem.actions.demonstration import Demonstration, DemoStep
from semmem.actions.replay_plan import phases, replay_turns, runs
from semmem.records import PerceivedObject, SceneObject, SceneSpec

SPROCKET = ("rectangular", (0.028, 0.028, 0.012))
BRACKET = ("rectangular", (0.045, 0.014, 0.010))
SPACER = ("cylindrical", (0.022, 0.022, 0.018))
CAPNUT = ("hexagonal", (0.0254, 0.022, 0.016))


def _part(kind: tuple[str, tuple[float, float, float]], x: float, y: float, yaw: float,
          type_name: str = "Sprocket") -> PerceivedObject:
    shape, dims = kind
    return PerceivedObject(position=(x, y, dims[2] / 2), type=type_name, color="orange",
                           shape=shape, orientation=(0.0, 0.0, yaw), dimensions=dims)


def _held(record: PerceivedObject, name: str) -> SceneObject:
    return SceneObject(name=name, type=str(record.type), position=record.position,
                       shape=record.shape, orientation=record.orientation,
                       dimensions=record.dimensions)


def _box(x: float, y: float, yaw: float) -> PerceivedObject:
    from semmem.sim.parts import part_model

    extents = part_model("Box").extents
    return PerceivedObject(position=(x, y, extents[2] / 2), type="Box", color="gray",
                           orientation=(0.0, 0.0, yaw), dimensions=extents)


# ------------------------------------------------------------------ reading (no simulator)
def _pick_demo() -> Demonstration:
    steps = (DemoStep((0, 0, 0.08, 0), "joint", "open", 0.04),
             DemoStep((0, 0, -0.002, 0), "linear", "close", 0.04),
             DemoStep((0, 0, 0.1, 0)),
             DemoStep((0.2, -0.03, 0.12, 0), frame="base"),
             DemoStep((0.2, -0.03, 0.12, 0), gripper="open", width=0.04, frame="base"),
             DemoStep((0.2, -0.03, 0.18, 0), frame="base"))
    return Demonstration("Sprocket", steps, "pick")


def test_a_demonstration_reads_as_phases_and_runs() -> None:
    demo = _pick_demo()
    assert phases(demo) == ["approach", "grasp", "lift", "carry", "release", "retreat"]
    assert [(r.start, r.end) for r in runs(demo)] == [(0, 2), (3, 5)]  # the part's, the bin's
    free = Demonstration(None, (DemoStep((0, 0, 0.1, 0), "joint"), DemoStep((0, 0.05, 0.1, 0))))
    assert phases(free) == ["move", "move"]


@pytest.mark.parametrize(("kind", "expected"), [
    (SPROCKET, 4),  # a square block: quarter turns
    (BRACKET, 2),   # a bar: the gripper's half turn only
    (SPACER, 12),   # round, standing up: any turn (30 degree steps)
    (CAPNUT, 6),    # a hexagon: across its flats
])
def test_the_grasp_turns_with_the_parts_symmetry(
        kind: tuple[str, tuple[float, float, float]], expected: int) -> None:
    part = _held(_part(kind, 0.4, 0.0, 0.3), "part_1")
    turns = replay_turns(part)
    assert len(turns) == expected
    assert turns[0] == 0.0 and all(0 <= t < 2 * math.pi for t in turns)
    lying = replace(part, shape="cylindrical", dimensions=(0.027, 0.010, 0.011))  # a screw
    assert len(replay_turns(lying)) == 2


# ------------------------------------------------------------------ replay in the cell
def _needs_sim() -> None:
    pytest.importorskip("pybullet")


def _taught(task: str, kind: tuple[str, tuple[float, float, float]] = SPROCKET) -> str:
    from semmem.actions.scripted import scripted_demonstration
    from semmem.sim.cell import SimCell

    part = _part(kind, 0.38, -0.10, 0.0)
    objects = (part, _box(0.44, 0.08, 0.0)) if task == "place" else (part,)
    with SimCell.from_scene(SceneSpec(objects=objects)) as cell:
        destination = _held(objects[1], "box_1") if task == "place" else None
        return scripted_demonstration(task, cell, _held(part, "part_1"), destination).to_json()


def _replay(cell: object, demo: str, target: SceneObject, destination: SceneObject | None = None,
            obstacles: tuple[SceneObject, ...] = ()) -> object:
    from semmem.actions.base import SkillRequest
    from semmem.actions.replay import ReplaySkill

    task = json.loads(demo)["task"]
    return ReplaySkill().run(cell, SkillRequest(  # type: ignore[arg-type]
        action=task, action_individual=f"{task}_sprocket_taught", actor="yumi_1",
        target=target, destination=destination, relation="in" if destination else None,
        parameters={"demonstration": demo}, obstacles=obstacles))


@pytest.fixture(scope="module")
def taught_pick() -> str:
    _needs_sim()
    return _taught("pick")


@pytest.mark.slow
@pytest.mark.parametrize(("x", "y", "yaw"), [
    (0.38, -0.10, 0.0),   # where it was taught (the pose: unreachable before)
    (0.45, 0.18, 2.4),    # the other side of the table: the other arm
    (0.31, 0.02, -1.2),   # near the robot, turned
    (0.47, -0.22, 0.7),   # far out to the right
])
def test_a_taught_pick_works_wherever_the_part_lies(taught_pick: str, x: float, y: float,
                                                    yaw: float) -> None:
    from semmem.sim.cell import SimCell

    part = _part(SPROCKET, x, y, yaw)
    with SimCell.from_scene(SceneSpec(objects=(part,))) as cell:
        outcome = _replay(cell, taught_pick, _held(part, "sprocket_1"))
        assert outcome.success, outcome.message  # type: ignore[attr-defined]
        assert cell.in_output_bin("obj_1")


@pytest.mark.slow
def test_a_pose_no_arm_reaches_is_refused_before_anything_moves(taught_pick: str) -> None:
    from semmem.sim.cell import SimCell

    part = _part(SPROCKET, 0.40, 0.0, 0.0)
    with SimCell.from_scene(SceneSpec(objects=(part,))) as cell:
        before = {a: cell.robot.arm_q(a).copy() for a in ("l", "r")}
        far = replace(_held(part, "sprocket_1"), position=(0.85, 0.30, 0.006))
        outcome = _replay(cell, taught_pick, far)
        assert not outcome.success  # type: ignore[attr-defined]
        assert outcome.cause == "unreachable"  # type: ignore[attr-defined]
        assert outcome.details == {"moved": False}  # type: ignore[attr-defined]
        message = outcome.message  # type: ignore[attr-defined]
        assert "no arm can follow the demonstration of pick at sprocket_1" in message
        assert "arm r:" in message and "arm l:" in message
        assert all(np.allclose(cell.robot.arm_q(a), q) for a, q in before.items())


@pytest.mark.slow
def test_a_motion_that_would_collide_is_refused_before_anything_moves(taught_pick: str) -> None:
    """Memory holds a plate right above the part: every approach from above runs into it."""
    from semmem.sim.cell import SimCell

    part = _part(SPROCKET, 0.40, -0.05, 0.0)
    plate = SceneObject(name="plate_1", type="Part", position=(0.40, -0.05, 0.05),
                        dimensions=(0.12, 0.12, 0.01))
    with SimCell.from_scene(SceneSpec(objects=(part,))) as cell:
        before = {a: cell.robot.arm_q(a).copy() for a in ("l", "r")}
        outcome = _replay(cell, taught_pick, _held(part, "sprocket_1"), obstacles=(plate,))
        assert (outcome.success, outcome.cause) == (False, "collision")  # type: ignore[attr-defined]
        assert "would run into plate_1" in outcome.message  # type: ignore[attr-defined]
        assert all(np.allclose(cell.robot.arm_q(a), q) for a, q in before.items())
        assert not cell.in_output_bin("obj_1")


@pytest.mark.slow
def test_an_opening_too_narrow_for_the_part_is_refused_before_it_pushes_on_it() -> None:
    """A demonstration shown on a narrow part, replayed on a wide one of the same type as
    memory holds it: the open fingers would land on it."""
    _needs_sim()
    from semmem.sim.cell import SimCell

    demo = json.loads(_taught("pick", BRACKET))
    part = _part(SPROCKET, 0.40, -0.05, 0.0)
    with SimCell.from_scene(SceneSpec(objects=(part,))) as cell:
        for step in demo["steps"]:
            if step.get("gripper") == "open":
                step["width"] = 0.02  # narrower than the 28 mm part
        outcome = _replay(cell, json.dumps(demo), _held(part, "sprocket_1"))
        assert (outcome.success, outcome.cause) == (False, "collision")  # type: ignore[attr-defined]
        assert "would run into sprocket_1" in outcome.message  # type: ignore[attr-defined]


@pytest.mark.slow
@pytest.mark.parametrize(("kind", "part_at", "box_at"), [
    (SPACER, (0.43, -0.09, 1.08), (0.40, 0.16, -1.01)),
    (CAPNUT, (0.33, 0.15, -2.0), (0.44, -0.12, 0.4)),
])
def test_a_taught_place_puts_the_part_in_the_box_where_both_lie_now(
        kind: tuple[str, tuple[float, float, float]], part_at: tuple[float, float, float],
        box_at: tuple[float, float, float]) -> None:
    _needs_sim()
    from semmem.actions.scripted import on_destination
    from semmem.sim.cell import SimCell

    demo = _taught("place", kind)
    part, box = _part(kind, *part_at), _box(*box_at)
    with SimCell.from_scene(SceneSpec(objects=(part, box))) as cell:
        outcome = _replay(cell, demo, _held(part, "part_1"), _held(box, "box_1"))
        assert outcome.success, outcome.message  # type: ignore[attr-defined]
        assert on_destination(cell, "obj_1", _held(box, "box_1"))


@pytest.mark.slow
def test_the_idle_arm_moves_out_of_the_way_when_it_stands_where_the_other_must_go() -> None:
    """The part lies on the right, the box on the left under the left arm's ready pose: the
    right arm cannot reach it past the left arm, which moves aside and comes back."""
    _needs_sim()
    from semmem.actions.scripted import on_destination
    from semmem.sim.cell import SimCell
    from semmem.sim.robot import READY

    demo = _taught("place")
    part, box = _part(SPROCKET, 0.362, -0.161, 1.333), _box(0.356, 0.170, 0.946)
    with SimCell.from_scene(SceneSpec(objects=(part, box))) as cell:
        outcome = _replay(cell, demo, _held(part, "part_1"), _held(box, "box_1"))
        assert outcome.success, outcome.message  # type: ignore[attr-defined]
        details = outcome.details  # type: ignore[attr-defined]
        assert details.get("moved_aside") in ("l", "r") and details["moved_aside"] != details["arm"]
        assert on_destination(cell, "obj_1", _held(box, "box_1"))
        for arm in ("l", "r"):
            assert np.allclose(cell.robot.arm_q(arm), READY[arm], atol=0.02)
