"""The ``replay`` skill: repeat a demonstration for an object of its type at any pose.

The demonstration comes from ``request.parameters["demonstration"]`` (JSON text, see
``semmem.actions.demonstration``): the ontology keeps it as data in a taught action
individual; no code is stored or loaded. Its gripper poses are relative to the object, so
they are turned into the robot base frame from the pose memory holds for the target
(``request.target``), the whole path is planned first (one arm, within the joint limits), and
then executed step by step with the demonstrated gripper events.

Steps in the ``base`` frame are where the demonstration had them in the cell (the output bin);
steps in the ``destination`` frame are turned into the base frame from the pose memory holds
for ``request.destination``. A linear step that no straight line reaches is reached by a joint
motion.

Outcome: success when every step was executed, whatever the fingers closed on was still held
when they opened again, and the demonstrated task's effect holds (``task`` of the
demonstration): a pick leaves the part in the output bin, a place leaves it in or on the
destination, any other task leaves it within ``PLACED_TOLERANCE`` of where the demonstration
let it go. Causes: ``unreachable`` (no arm can follow the whole path), ``collision``,
``no_grasp`` (a close event gripped nothing), ``slipped``, ``missed_destination`` (the task's
effect does not hold).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, ClassVar

import numpy as np

from semmem.actions.base import SkillOutcome, SkillRequest
from semmem.actions.demonstration import Demonstration, DemoStep, object_frame, to_world
from semmem.actions.grasping import (
    arm_order,
    grasp_yaws,
    held_contact,
    ik_seeds,
    outcome_reporter,
    retreat,
)
from semmem.errors import SkillError
from semmem.sim.geometry import wrap_angle
from semmem.sim.kinematics import solve_ik
from semmem.sim.motion import follow_line, grasp_pose, move_joints, plan_linear, set_gripper

if TYPE_CHECKING:
    from semmem.sim.cell import SimCell

MIN_FINGERTIP_Z = 0.0002
PLACED_TOLERANCE = 0.02
"""How far from where the demonstration let go a shifted part may come to rest, metres."""


class ReplaySkill:
    """Replay a taught demonstration on the requested object."""

    name: ClassVar[str] = "replay"

    def run(self, cell: SimCell, request: SkillRequest) -> SkillOutcome:
        """Execute the demonstration on ``request.target`` and report what happened.

        Raises:
            SkillError: the request carries no valid demonstration.
        """
        raw = request.parameters.get("demonstration")
        if not isinstance(raw, str):
            raise SkillError(
                "expected the parameter 'demonstration' as JSON text for "
                f"'{request.action_individual}', got {raw!r}"
            )
        demo = Demonstration.from_json(raw)

        outcome = outcome_reporter(cell)

        origin, _ = object_frame(request.target)
        plan = None
        poses: list[np.ndarray] = []
        # the gripper's two fingers are alike, and a symmetric part looks the same turned:
        # the demonstrated grasp turned by those symmetries grips the part the same way
        for turn in grasp_yaws(request.target, 0.0):
            poses = _poses(demo, request, turn)
            for arm in arm_order(float(origin[1])):
                plan = self._plan(cell, arm, demo, poses)
                if plan is not None:
                    break
            if plan is not None:
                break
        if plan is None:
            return outcome(
                False,
                f"no arm can follow the demonstration at {request.target.name}",
                "unreachable",
            )
        arm, segments = plan
        held_body: int | None = None
        moved_key: str | None = None
        for step, segment in zip(demo.steps, segments, strict=True):
            allowed = {cell.table} | ({held_body} if held_body is not None else set())
            if step.motion == "joint":
                result = move_joints(cell, arm, segment[-1], allowed=allowed)
            else:
                result = follow_line(cell, arm, segment, speed=0.05, allowed=allowed)
            if not result.ok:
                set_gripper(cell, arm, step.width, step.force, timeout=0.5)
                cell.held[arm] = None
                retreat(cell, arm)
                return outcome(
                    False, f"the replay stopped: {result.message}", result.cause, arm=arm
                )
            if step.gripper == "close":
                set_gripper(cell, arm, 0.0, step.force)
                held_body = held_contact(cell, arm)
                held = cell.object_of_body(held_body) if held_body is not None else None
                if held is None:
                    set_gripper(cell, arm, step.width, step.force, timeout=0.5)
                    retreat(cell, arm)
                    return outcome(
                        False, "the demonstrated grasp closed on nothing", "no_grasp", arm=arm
                    )
                cell.held[arm] = held.key
                moved_key = held.key
            elif step.gripper == "open":
                if held_body is not None and held_contact(cell, arm) != held_body:
                    cell.held[arm] = None
                    retreat(cell, arm)
                    return outcome(
                        False,
                        "the part slipped out of the fingers during the replay",
                        "slipped",
                        arm=arm,
                    )
                set_gripper(cell, arm, step.width, step.force, timeout=0.8)
                cell.held[arm] = None
                held_body = None
                cell.run(0.3)  # let the part come free of the fingers before they move on
        if held_body is None:
            retreat(cell, arm)
        missed = _missed_effect(cell, demo, request, moved_key, poses)
        if missed is not None:
            return outcome(False, missed, "missed_destination", arm=arm, steps=len(demo.steps))
        return outcome(
            True,
            f"replayed the demonstration{f' of {demo.task}' if demo.task else ''} on "
            f"{request.target.name}",
            None,
            arm=arm,
            steps=len(demo.steps),
        )

    @staticmethod
    def _plan(
        cell: SimCell, arm: str, demo: Demonstration, poses: list[np.ndarray]
    ) -> tuple[str, list[list[np.ndarray]]] | None:
        """Joint waypoints of every step for one arm, or None when it cannot follow them."""
        q = cell.robot.arm_q(arm)
        segments: list[list[np.ndarray]] = []
        for step, pose in zip(demo.steps, poses, strict=True):
            if step.motion == "joint" or not segments:
                q_next = solve_ik(arm, pose, q, extra_seeds=ik_seeds(arm))
                if q_next is None:
                    return None
                segment = (
                    [q_next] if step.motion == "joint" else plan_linear(cell, arm, pose, start_q=q)
                )
            else:
                segment = plan_linear(cell, arm, pose, start_q=q)
            if segment is None and step.motion == "linear" and step.frame != "object":
                # a carry between frames that no straight line makes: a joint motion
                q_next = solve_ik(arm, pose, q, extra_seeds=ik_seeds(arm))
                segment = None if q_next is None else [q, q_next]
            if segment is None:
                return None
            segments.append(segment)
            q = segment[-1]
        return arm, segments


def _poses(demo: Demonstration, request: SkillRequest, turn: float) -> list[np.ndarray]:
    """The fingertip poses of every step in the base frame, the gripper turned by ``turn``
    in the object's frame; in the other frames, of two yaws half a turn apart the one nearer
    the step before."""
    poses = []
    previous: float | None = None
    for step in demo.steps:
        point, gripper_yaw = step_in_base(step, request)
        point[2] = max(point[2], MIN_FINGERTIP_Z)
        if step.frame == "object":
            gripper_yaw += turn
        elif previous is not None:
            gripper_yaw = previous + wrap_angle(gripper_yaw - previous + math.pi / 2) \
                - math.pi / 2
        previous = gripper_yaw
        poses.append(grasp_pose(point.tolist(), gripper_yaw))
    return poses


def step_in_base(step: DemoStep, request: SkillRequest) -> tuple[np.ndarray, float]:
    """A step's fingertip position and gripper yaw in the robot base frame.

    Raises:
        SkillError: the step is relative to a destination and the request names none.
    """
    if step.frame == "base":
        return np.asarray(step.pose[:3], dtype=float), float(step.pose[3])
    if step.frame == "destination":
        if request.destination is None:
            raise SkillError(f"expected a destination for '{request.action_individual}': its "
                             "demonstration puts the part somewhere")
        origin, yaw = object_frame(request.destination)
    else:
        origin, yaw = object_frame(request.target)
    return to_world(step.pose, origin, yaw)


def _missed_effect(cell: SimCell, demo: Demonstration, request: SkillRequest,
                   key: str | None, poses: list[np.ndarray]) -> str | None:
    """Why the demonstrated task's effect does not hold in the cell (None: it holds, or the
    demonstration names no task)."""
    if demo.task is None or key is None:
        return None
    cell.run(0.3)
    name = request.target.name
    if demo.task == "pick":
        if not cell.in_output_bin(key):
            return f"the replayed pick did not leave {name} in the output bin"
        return None
    if demo.task == "place" and request.destination is not None:
        from semmem.actions.scripted import on_destination

        if not on_destination(cell, key, request.destination):
            return f"the replayed place did not leave {name} on {request.destination.name}"
        return None
    closes = [i for i, s in enumerate(demo.steps) if s.gripper == "close"]
    opens = [i for i, s in enumerate(demo.steps) if s.gripper == "open" and closes
             and i > closes[0]]
    if not closes or not opens:
        return None
    moved_by = poses[opens[0]][:2, 3] - poses[closes[0]][:2, 3]
    expected = np.asarray(request.target.position[:2], dtype=float) + moved_by
    position, _ = cell.object_pose(key)
    off = float(np.hypot(*(np.asarray(position[:2]) - expected)))
    if off > PLACED_TOLERANCE:
        return (f"after the replayed {demo.task}, {name} lies {off * 1000:.0f} mm from where "
                "the demonstration put it")
    return None
