"""The grasp that pick and place share: choose an arm, approach, close, verify, lift.

Everything here plans from the pose that memory holds for the target (``request.target``:
what perception saw), never from the simulator's ground truth. The simulator is read only the
way a real cell's sensors would be read: the fingers' opening and the bodies the fingers touch
(tactile sensing), and, to *check* an outcome, where a part has ended up.

The grasp is physical: two fingers close on the part with the action's ``graspForce`` and
hold it by friction alone. No constraint is attached to steady it, and no object is ever moved
other than by the fingers.

Parameters (from the ontology's action individuals; defaults from the part's geometry when an
action does not give one): ``openWidth`` (m, gripper opening for the approach),
``graspForce`` (N per finger), ``approachHeight`` (m above the grasp point where the descent
starts), ``graspOffset`` (the fingertips' height as a fraction of the part's height),
``liftHeight`` (m) and ``releaseHeight`` (m above the destination where the part is let go).
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Collection, Mapping, Sequence
from dataclasses import dataclass, field
from functools import lru_cache
from typing import TYPE_CHECKING

import numpy as np

from semmem.actions.base import ParameterValue, SkillOutcome
from semmem.errors import SimulationError, SkillError
from semmem.records import SceneObject
from semmem.sim.faults import SkillPhase
from semmem.sim.geometry import rot_z
from semmem.sim.kinematics import ArmChain, solve_ik
from semmem.sim.motion import (
    MotionResult,
    follow_line,
    grasp_pose,
    move_joints,
    move_linear,
    plan_linear,
    set_gripper,
)
from semmem.sim.parts import part_model
from semmem.sim.robot import READY
from semmem.sim.yumi_model import ARMS, FINGER_STROKE

if TYPE_CHECKING:
    from semmem.sim.cell import SimCell

MAX_OPENING = 2 * FINGER_STROKE
MIN_FINGERTIP_Z = 0.0002
"""The fingertips never aim lower than this above the table (a flat washer is gripped here)."""
HOLD_FORCE_MIN = 0.3
"""Newtons on each finger that count as holding."""
TOUCH_WINDOW = 30
"""Physics steps over which the fingers are felt before a grasp counts as lost."""
CLEAR_Z = 0.12
HIGH_Z = 0.22
"""Fingertip height for a carrying joint motion when no level line is possible, metres."""
CARRY_SPEED = 0.12
"""Fingertip speed while carrying a part, m/s."""
"""Height of the fingertips for moving between places, metres above the table."""


@dataclass(frozen=True)
class GraspParameters:
    """The numbers of one grasp, from an action individual's parameters."""

    open_width: float
    grasp_force: float
    approach_height: float
    grasp_offset: float
    lift_height: float
    release_height: float

    def opening_for(self, dimensions: Sequence[float]) -> float:
        """The gripper opening for approaching and letting go of a part this wide."""
        return min(MAX_OPENING, max(self.open_width, float(dimensions[1]) + 0.006))

    @classmethod
    def from_parameters(
        cls, parameters: Mapping[str, ParameterValue], dimensions: tuple[float, float, float]
    ) -> GraspParameters:
        """Read the parameters, filling what is missing from the part's dimensions.

        Raises:
            SkillError: a parameter is not a number or out of range.
        """

        def number(name: str, default: float, lo: float, hi: float) -> float:
            raw = parameters.get(name, default)
            try:
                value = float(raw)
            except (TypeError, ValueError):
                raise SkillError(
                    f"expected the parameter {name} to be a number, got {raw!r}"
                ) from None
            if not lo <= value <= hi:
                raise SkillError(f"expected the parameter {name} within [{lo}, {hi}], got {value}")
            return value

        width, height = dimensions[1], dimensions[2]
        thin = height < 0.003
        return cls(
            open_width=number("openWidth", min(MAX_OPENING, width + 0.015), 0.0, 1.0),
            grasp_force=number("graspForce", 5.0 if thin else 10.0, 0.5, 40.0),
            approach_height=number("approachHeight", 0.08, 0.01, 0.3),
            grasp_offset=number("graspOffset", 0.1 if thin else 0.3, 0.0, 1.0),
            lift_height=number("liftHeight", 0.1, 0.0, 0.3),
            release_height=number("releaseHeight", 0.03, 0.0, 0.3),
        )


@dataclass
class GraspResult:
    """How a grasp attempt ended.

    Attributes:
        ok: the part is held, lifted by ``lift_height``.
        cause: ``unreachable``, ``collision``, ``no_grasp``, ``slipped``, ``wrong_object``.
        message: one sentence.
        arm: the arm used (or tried).
        key: the cell object held.
        details: numbers worth reporting (opening, forces, yaw).
    """

    ok: bool
    cause: str | None = None
    message: str = ""
    arm: str | None = None
    key: str | None = None
    details: dict[str, object] = field(default_factory=dict)


def target_dimensions(target: SceneObject) -> tuple[float, float, float]:
    """The target's extents as memory holds them (a small default when it has none)."""
    if target.dimensions is not None:
        return tuple(float(v) for v in target.dimensions)  # type: ignore[return-value]
    return (0.02, 0.02, 2 * max(float(target.position[2]), 0.002))


def arm_order(y: float) -> tuple[str, ...]:
    """The arms to try for a point at ``y``: the one on that side first."""
    return ("r", "l") if y < 0 else ("l", "r")


@dataclass(frozen=True)
class GraspPlan:
    """A grasp planned before anything moves: the arm, where to start the descent, the paths.

    Attributes:
        arm: the arm.
        q_pre: joint angles above the part (the descent starts there).
        down: straight-line waypoints from there to the grasp.
        up: straight-line waypoints from the grasp up by the lift height.
        grasp: the fingertip pose of the grasp.
    """

    arm: str
    q_pre: np.ndarray
    down: list[np.ndarray]
    up: list[np.ndarray]
    grasp: np.ndarray


def grasp_yaws(target: SceneObject, yaw: float) -> list[float]:
    """Gripper yaws that grip the part the same way: its symmetries about the table normal.

    Every part can be gripped at its yaw and turned by π (the gripper is symmetric); a
    hexagonal part also across its other flats (steps of π/3), a ring or disc at any yaw
    (steps of π/6).
    """
    shape = target.shape
    if shape is None and target.type not in (None, "NewObject"):
        try:
            shape = part_model(target.type).shape
        except SimulationError:
            shape = None
    step = {"hexagonal": math.pi / 3, "ring": math.pi / 6}.get(shape or "", math.pi)
    return [yaw + k * step for k in range(round(2 * math.pi / step))]


def grasp_point(target: SceneObject) -> tuple[float, float]:
    """Where on a part of a known type the fingers close (its model's grasp point, own frame)."""
    if target.type in (None, "NewObject"):
        return (0.0, 0.0)
    try:
        return part_model(target.type, target.size).grasp_point
    except SimulationError:
        return (0.0, 0.0)


@lru_cache(maxsize=2)
def ik_seeds(arm: str) -> tuple[np.ndarray, ...]:
    """Start configurations for hard poses: the ready pose and a fixed spread over the joints."""
    chain = ArmChain.of(arm)
    spread = np.random.default_rng(20261213 + ord(arm))
    return (np.asarray(READY[arm]), *(spread.uniform(chain.lower, chain.upper) for _ in range(16)))


def plan_grasp(
    cell: SimCell,
    target: SceneObject,
    params: GraspParameters,
    arms: Sequence[str] | None = None,
) -> GraspPlan | None:
    """Choose an arm and a gripper yaw whose approach, descent and lift are all reachable.

    Args:
        cell: the cell.
        target: the part, as memory holds it.
        params: the grasp's numbers.
        arms: the arms to try, in order; by default the one on the part's side first.

    Returns:
        The plan, or None when no arm reaches the part from above within its joint limits.
    """
    x, y, z = (float(v) for v in target.position)
    height = target_dimensions(target)[2]
    grasp_z = max(MIN_FINGERTIP_Z, z - height / 2 + params.grasp_offset * height)
    yaw = float(target.orientation[2])
    gx, gy = grasp_point(target)
    x, y = x + gx * math.cos(yaw) - gy * math.sin(yaw), y + gx * math.sin(yaw) + gy * math.cos(yaw)
    for arm in arms if arms is not None else arm_order(y):
        best: tuple[float, GraspPlan] | None = None
        for candidate in grasp_yaws(target, yaw):
            grasp = grasp_pose((x, y, grasp_z), candidate)
            pre = grasp_pose((x, y, grasp_z + params.approach_height), candidate)
            lift = grasp_pose((x, y, grasp_z + params.lift_height), candidate)
            # the grasp, low over the table, is the hardest pose: solve it first, then plan
            # the straight lines up from it (the descent is the line to the approach, reversed)
            q_grasp = solve_ik(arm, grasp, cell.robot.arm_q(arm), extra_seeds=ik_seeds(arm))
            if q_grasp is None:
                continue
            rise = plan_linear(cell, arm, pre, start_q=q_grasp)
            if rise is None:
                continue
            q_pre = rise[-1]
            down = [*reversed(rise[:-1]), q_grasp]
            up = plan_linear(cell, arm, lift, start_q=q_grasp)
            if up is None:
                continue
            cost = float(np.sum(np.abs(q_pre - cell.robot.arm_q(arm))))
            if best is None or cost < best[0]:
                best = (cost, GraspPlan(arm, q_pre, down, up, grasp))
        if best is not None:
            return best[1]
    return None


def held_contact(cell: SimCell, arm: str) -> int | None:
    """The body both fingers of the arm press on, or None (the tactile check of a grasp).

    Contact forces flicker from one physics step to the next, so the fingers are felt for up
    to ``TOUCH_WINDOW`` steps (the arm holds still meanwhile) before the answer is no.
    """
    for k in range(TOUCH_WINDOW):
        if k:
            cell.step()
        for contact in cell.robot.finger_contacts(arm):
            if contact.body in (cell.table, cell.output_bin):
                continue
            if contact.force_a > HOLD_FORCE_MIN and contact.force_b > HOLD_FORCE_MIN:
                return contact.body
    return None


def retreat(cell: SimCell, arm: str) -> MotionResult:
    """Lift the fingertips straight up to the clear height, then go to the ready pose."""
    pose = cell.robot.chains[arm].tcp(cell.robot.arm_q(arm))
    if pose[2, 3] < CLEAR_Z:
        up = pose.copy()
        up[2, 3] = CLEAR_Z
        move_linear(cell, arm, up, speed=0.1, watch=False)
    return move_joints(cell, arm, np.asarray(READY[arm]), watch=False)


def grasp(
    cell: SimCell,
    target: SceneObject,
    params: GraspParameters,
    arms: Sequence[str] | None = None,
) -> GraspResult:
    """Approach the target from above, close on it, check the grasp and lift it.

    ``arms`` are the arms to try, in order (by default the one on the part's side first).

    Returns:
        The result; on failure the gripper is open and the arm back at its ready pose.
    """
    dims = target_dimensions(target)
    if dims[1] + 0.002 > MAX_OPENING:
        return GraspResult(
            False,
            "no_grasp",
            f"the part is {dims[1] * 1000:.0f} mm wide; "
            f"the gripper opens {MAX_OPENING * 1000:.0f} mm",
        )
    plan = plan_grasp(cell, target, params, arms)
    if plan is None:
        return GraspResult(
            False,
            "unreachable",
            f"no arm reaches {target.name} at {np.round(target.position, 3).tolist()} from above",
        )
    arm, grasp_at = plan.arm, plan.grasp
    allowed = {cell.table}
    opening = params.opening_for(dims)
    set_gripper(cell, arm, opening, params.grasp_force, timeout=1.0)
    result = move_joints(cell, arm, plan.q_pre, allowed=allowed)
    if result.ok:
        result = follow_line(cell, arm, plan.down, speed=0.06, allowed=allowed)
    if not result.ok:
        retreat(cell, arm)
        return GraspResult(False, result.cause, result.message, arm=arm)
    cell.reached(SkillPhase.CLOSING, arm)
    closed = set_gripper(cell, arm, 0.0, params.grasp_force)
    body = held_contact(cell, arm)
    details: dict[str, object] = {"arm": arm, "opening": round(closed, 5)}
    if body is None or closed < 0.0005:
        set_gripper(cell, arm, opening, params.grasp_force, timeout=0.5)
        retreat(cell, arm)
        return GraspResult(
            False, "no_grasp", "the fingers closed on nothing", arm=arm, details=details
        )
    obj = cell.object_of_body(body)
    if obj is None:
        set_gripper(cell, arm, opening, params.grasp_force, timeout=0.5)
        retreat(cell, arm)
        return GraspResult(
            False, "no_grasp", "the fingers closed on a fixture", arm=arm, details=details
        )
    cell.held[arm] = obj.key
    cell.reached(SkillPhase.LIFTING, arm)
    result = follow_line(cell, arm, plan.up, speed=0.08, allowed={cell.table, body})
    if not result.ok:
        release(cell, arm, opening, params.grasp_force)
        retreat(cell, arm)
        return GraspResult(False, result.cause, result.message, arm=arm, details=details)
    cell.run(0.2)
    if held_contact(cell, arm) != body:
        cell.held[arm] = None
        set_gripper(cell, arm, opening, params.grasp_force, timeout=0.5)
        retreat(cell, arm)
        return GraspResult(
            False,
            "slipped",
            "the part slipped out of the fingers while lifting",
            arm=arm,
            details=details,
        )
    # a part the cell built as an unknown solid may have any type memory learned for it
    if target.type not in (None, "NewObject") and obj.type_name not in ("NewObject", target.type):
        # put it back where it was and report
        details["held_type"] = obj.type_name
        move_linear(cell, arm, grasp_at, speed=0.05, watch=False)
        release(cell, arm, opening, params.grasp_force)
        retreat(cell, arm)
        return GraspResult(
            False,
            "wrong_object",
            f"the fingers held a {obj.type_name}, not the {target.type}; put it back",
            arm=arm,
            details=details,
        )
    return GraspResult(True, None, "grasped and lifted", arm=arm, key=obj.key, details=details)


def carry(
    cell: SimCell, arm: str, point: Sequence[float], *, allowed: Collection[int] = ()
) -> MotionResult:
    """Carry what the arm holds to the fingertip position ``point`` in straight lines.

    The fingertips first rise straight up to at least ``CLEAR_Z``, then travel level (so a
    part hanging from the fingers never sweeps over the table or the other parts), turning
    as little as the arm allows, and end at ``point``. Where no level line is possible, the
    arm rises to ``HIGH_Z`` and makes a joint motion to above ``point`` instead.
    """
    chain = cell.robot.chains[arm]
    held = cell.held.get(arm)
    watched = set(allowed) | ({cell.objects[held].body} if held else set())

    def rise_to(z: float) -> MotionResult | None:
        """Go straight up to ``z``; None when that line cannot be planned."""
        pose = chain.tcp(cell.robot.arm_q(arm))
        if pose[2, 3] >= z - 1e-3:
            return MotionResult(True)
        up = pose.copy()
        up[2, 3] = z
        path = plan_linear(cell, arm, up)
        if path is None:
            return None
        return follow_line(cell, arm, path, speed=CARRY_SPEED, allowed=watched)

    def lower_to(target: np.ndarray) -> MotionResult:
        if target[2, 3] - float(point[2]) <= 1e-3:
            return MotionResult(True)
        down = target.copy()
        down[2, 3] = float(point[2])
        return move_linear(cell, arm, down, speed=0.06, allowed=watched)

    height = max(CLEAR_Z, float(point[2]), float(chain.tcp(cell.robot.arm_q(arm))[2, 3]))
    risen = rise_to(height)
    if risen is not None and not risen.ok:
        return risen
    if risen is not None:
        pose = chain.tcp(cell.robot.arm_q(arm))
        for turn in (0.0, math.pi, math.pi / 2, -math.pi / 2):
            level = pose.copy()
            level[:3, :3] = rot_z(turn) @ pose[:3, :3]
            level[:3, 3] = (float(point[0]), float(point[1]), height)
            path = plan_linear(cell, arm, level)
            if path is None:
                continue
            result = follow_line(cell, arm, path, speed=CARRY_SPEED, allowed=watched)
            return lower_to(level) if result.ok else result
    # no level line: a joint motion between two poses high above the table
    risen = rise_to(HIGH_Z)
    if risen is not None and not risen.ok:
        return risen
    pose = chain.tcp(cell.robot.arm_q(arm))
    for turn in (0.0, math.pi, math.pi / 2, -math.pi / 2):
        target = pose.copy()
        target[:3, :3] = rot_z(turn) @ pose[:3, :3]
        target[:3, 3] = (float(point[0]), float(point[1]), max(float(pose[2, 3]), height))
        q = solve_ik(arm, target, cell.robot.arm_q(arm), extra_seeds=ik_seeds(arm))
        if q is None:
            continue
        result = move_joints(cell, arm, q, allowed=watched)
        return lower_to(target) if result.ok else result
    return MotionResult(
        False, "unreachable", f"arm {arm} cannot carry to {np.round(point, 3).tolist()}"
    )


SET_DOWN_CLEARANCE = 0.005
"""Metres between the part's bottom and the table where a part that cannot be carried on is
let go."""


def set_down(cell: SimCell, arm: str, params: GraspParameters,
             dims: Sequence[float]) -> None:
    """Put down what the arm holds where it stopped (a carry that met something): straight
    down until the part is just above the table (or meets something on the way), open, and
    back to the ready pose. The gripper is empty afterwards, wherever the part then rests:
    a failed carry never leaves a part hanging in the fingers."""
    pose = cell.robot.chains[arm].tcp(cell.robot.arm_q(arm))
    down = pose.copy()
    down[2, 3] = max(MIN_FINGERTIP_Z, params.grasp_offset * float(dims[2])) + SET_DOWN_CLEARANCE
    held = cell.held.get(arm)
    allowed = {cell.table} | ({cell.objects[held].body} if held else set())
    if pose[2, 3] > down[2, 3]:
        move_linear(cell, arm, down, speed=0.05, allowed=allowed)  # stops at a contact
    release(cell, arm, params.opening_for(dims), params.grasp_force)
    retreat(cell, arm)


def release(cell: SimCell, arm: str, opening: float, force: float) -> None:
    """Open the fingers and forget what the arm held."""
    set_gripper(cell, arm, opening, force, timeout=0.8)
    cell.held[arm] = None
    cell.run(0.3)


def holding_arm(cell: SimCell, key: str | None = None) -> str | None:
    """The arm that holds ``key`` (anything, when None) and still feels it in its fingers."""
    for arm in ARMS:
        held = cell.held.get(arm)
        if held is None or (key is not None and held != key):
            continue
        body = cell.objects[held].body
        if held_contact(cell, arm) == body:
            return arm
        cell.held[arm] = None
    return None


def outcome_reporter(cell: SimCell) -> Callable[..., SkillOutcome]:
    """A function that reports a skill's outcome with the wall and simulated time since now."""
    started_wall, started_sim = time.perf_counter(), cell.sim_time

    def outcome(success: bool, message: str, cause: str | None = None,
                **details: object) -> SkillOutcome:
        return SkillOutcome(success=success, message=message, cause=cause,
                            sim_time=cell.sim_time - started_sim,
                            wall_time=time.perf_counter() - started_wall, details=details)

    return outcome
