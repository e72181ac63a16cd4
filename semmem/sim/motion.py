"""Moving a YuMi arm and gripper in the cell: planned joint and straight-line motions.

Every motion is planned first with the arm's own kinematics (``semmem.sim.kinematics``: joint
limits, reachability) and only then executed, step by step, through the joints' position
motors; nothing is teleported. While an arm moves, its links are watched: a link other than a
finger that touches anything, or a finger that pushes on something with more than
``FINGER_PUSH_LIMIT`` newtons, stops the motion with the cause ``collision``.

Gripper frames: ``grasp_pose(position, yaw)`` is a fingertip frame pointing down (z towards
the table) whose closing direction (x) is the object's own y axis turned by ``yaw``.
"""

from __future__ import annotations

import math
from collections.abc import Collection, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from semmem.sim.geometry import rot_x, rot_z, transform
from semmem.sim.kinematics import rotation_error, solve_ik

if TYPE_CHECKING:
    from semmem.sim.cell import SimCell

Pose = NDArray[np.float64]

JOINT_SPEED_SCALE = 0.5
"""Fraction of each joint's top speed used for joint motions."""
LINEAR_STEP = 0.005
"""Distance between the planned waypoints of a straight-line motion, metres."""
LINEAR_TURN = 0.05
"""Largest turn between two planned waypoints of a straight-line motion, radians."""
WATCH_EVERY = 5
"""Physics steps between two collision checks."""
FINGER_PUSH_LIMIT = 15.0
SETTLE_TOLERANCE = 2e-3
SETTLE_TIMEOUT = 0.6


@dataclass(frozen=True)
class MotionResult:
    """How a motion ended.

    Attributes:
        ok: it reached its goal.
        cause: ``unreachable`` (no solution within the joint limits) or ``collision``.
        message: one sentence on what happened.
    """

    ok: bool
    cause: str | None = None
    message: str = ""


def grasp_pose(position: Sequence[float] | NDArray[np.float64], yaw: float) -> Pose:
    """The fingertip frame pointing down at ``position``, closing along the yaw-turned y axis."""
    return transform(position, rot_z(yaw + math.pi / 2.0) @ rot_x(math.pi))


def _collision(cell: SimCell, arm: str, allowed: Collection[int]) -> str | None:
    robot = cell.robot
    for link, other, force in robot.link_contacts(arm):
        if other not in allowed:
            return f"link {link} of arm {arm} touched body {other} ({force:.1f} N)"
    for contact in robot.finger_contacts(arm):
        if contact.body in allowed:
            continue
        if max(contact.force_a, contact.force_b) > FINGER_PUSH_LIMIT:
            return f"a finger of arm {arm} pushed on body {contact.body}"
    return None


def follow(
    cell: SimCell,
    arm: str,
    waypoints: list[NDArray[np.float64]],
    durations: list[float],
    *,
    allowed: Collection[int] = (),
    watch: bool = True,
) -> MotionResult:
    """Drive the arm through joint waypoints, each reached in its duration (seconds)."""
    dt = cell.settings.time_step
    q_prev = cell.robot.arm_q(arm)
    step = 0
    for q_next, duration in zip(waypoints, durations, strict=True):
        n = max(1, round(duration / dt))
        velocity = (q_next - q_prev) / (n * dt)
        for k in range(1, n + 1):
            s = k / n
            cell.robot.command_arm(arm, q_prev + s * (q_next - q_prev), velocity)
            cell.step()
            step += 1
            if watch and step % WATCH_EVERY == 0:
                problem = _collision(cell, arm, allowed)
                if problem:
                    cell.robot.command_arm(arm, cell.robot.arm_q(arm))
                    return MotionResult(False, "collision", problem)
        q_prev = q_next
    cell.robot.command_arm(arm, q_prev)
    waited = 0.0
    while (
        np.max(np.abs(cell.robot.arm_q(arm) - q_prev)) > SETTLE_TOLERANCE
        and waited < SETTLE_TIMEOUT
    ):
        cell.step(10)
        waited += 10 * dt
    return MotionResult(True, message="reached")


def move_joints(
    cell: SimCell,
    arm: str,
    q_goal: NDArray[np.float64],
    *,
    allowed: Collection[int] = (),
    watch: bool = True,
) -> MotionResult:
    """Move the arm to joint angles, every joint at a share of its top speed, smoothly."""
    q_start = cell.robot.arm_q(arm)
    velocity = cell.robot.chains[arm].velocity * JOINT_SPEED_SCALE
    duration = max(0.3, float(np.max(np.abs(q_goal - q_start) / velocity)) * 1.5)
    n = max(2, round(duration / 0.05))
    # cosine time scaling: start and stop at rest
    shares = [(1 - math.cos(math.pi * k / n)) / 2 for k in range(1, n + 1)]
    waypoints = [q_start + s * (q_goal - q_start) for s in shares]
    return follow(cell, arm, waypoints, [duration / n] * n, allowed=allowed, watch=watch)


def _rotation(rotvec: NDArray[np.float64]) -> NDArray[np.float64]:
    """The rotation matrix of a rotation vector (Rodrigues)."""
    angle = float(np.linalg.norm(rotvec))
    if angle < 1e-12:
        return np.eye(3)
    k = rotvec / angle
    cross = np.array([[0.0, -k[2], k[1]], [k[2], 0.0, -k[0]], [-k[1], k[0], 0.0]])
    return np.eye(3) + math.sin(angle) * cross + (1.0 - math.cos(angle)) * cross @ cross


def plan_linear(
    cell: SimCell, arm: str, goal: Pose, start_q: NDArray[np.float64] | None = None
) -> list[NDArray[np.float64]] | None:
    """Joint waypoints of a straight fingertip line to ``goal`` (from now, or ``start_q``).

    The orientation turns evenly from the start's to the goal's along the way.
    """
    chain = cell.robot.chains[arm]
    q = cell.robot.arm_q(arm) if start_q is None else start_q
    start = chain.tcp(q)
    distance = float(np.linalg.norm(goal[:3, 3] - start[:3, 3]))
    turn = rotation_error(start[:3, :3], goal[:3, :3])
    n = max(
        1, math.ceil(distance / LINEAR_STEP), math.ceil(float(np.linalg.norm(turn)) / LINEAR_TURN)
    )
    waypoints = []
    for k in range(1, n + 1):
        s = k / n
        pose = goal.copy()
        pose[:3, 3] = start[:3, 3] + s * (goal[:3, 3] - start[:3, 3])
        pose[:3, :3] = _rotation(s * turn) @ start[:3, :3]
        q_next = solve_ik(arm, pose, q, iterations=60)
        if q_next is None or np.max(np.abs(q_next - q)) > 0.5:
            return None
        waypoints.append(q_next)
        q = q_next
    return waypoints


def follow_line(
    cell: SimCell,
    arm: str,
    waypoints: list[NDArray[np.float64]],
    *,
    speed: float = 0.05,
    allowed: Collection[int] = (),
    watch: bool = True,
) -> MotionResult:
    """Drive planned straight-line waypoints (``plan_linear``) at ``speed`` m/s."""
    chain = cell.robot.chains[arm]
    previous = chain.tcp(cell.robot.arm_q(arm))[:3, 3]
    durations = []
    for q in waypoints:
        point = chain.tcp(q)[:3, 3]
        durations.append(
            max(float(np.linalg.norm(point - previous)) / speed, cell.settings.time_step)
        )
        previous = point
    return follow(cell, arm, waypoints, durations, allowed=allowed, watch=watch)


def move_linear(
    cell: SimCell,
    arm: str,
    goal: Pose,
    *,
    speed: float = 0.05,
    allowed: Collection[int] = (),
    watch: bool = True,
) -> MotionResult:
    """Move the fingertips along a straight line to ``goal`` at ``speed`` m/s."""
    waypoints = plan_linear(cell, arm, goal)
    if waypoints is None:
        return MotionResult(
            False,
            "unreachable",
            f"arm {arm} cannot move straight to {np.round(goal[:3, 3], 3).tolist()}",
        )
    return follow_line(cell, arm, waypoints, speed=speed, allowed=allowed, watch=watch)


def set_gripper(
    cell: SimCell, arm: str, opening: float, force: float, *, timeout: float = 1.5
) -> float:
    """Drive the fingers to ``opening`` with ``force`` and wait until they stop; the opening."""
    robot = cell.robot
    robot.command_fingers(arm, opening, force)
    last = robot.opening(arm)
    waited = 0.0
    still = 0
    while waited < timeout:
        cell.step(10)
        waited += 10 * cell.settings.time_step
        now = robot.opening(arm)
        still = still + 1 if abs(now - last) < 2e-5 else 0
        last = now
        if still >= 5 or abs(now - opening) < 2e-4:
            break
    return last
