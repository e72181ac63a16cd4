"""The ``replay`` skill: repeat a demonstration for an object of its type at any pose.

The demonstration comes from ``request.parameters["demonstration"]`` (JSON text, see
``semmem.actions.demonstration``): the ontology keeps it as data in a taught action
individual; no code is stored or loaded. Its gripper poses are relative to the object, so
they are turned into the robot base frame from the pose memory holds for the target
(``request.target``), the whole path is planned first (one arm, within the joint limits), and
then executed step by step with the demonstrated gripper events.

Outcome: success when every step was executed and whatever the fingers closed on was still
held when they opened again. Causes: ``unreachable`` (no arm can follow the whole path),
``collision``, ``no_grasp`` (a close event gripped nothing), ``slipped``.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, ClassVar

import numpy as np

from semmem.actions.base import SkillOutcome, SkillRequest
from semmem.actions.demonstration import Demonstration, object_frame, to_world
from semmem.actions.grasping import arm_order, held_contact, ik_seeds, outcome_reporter, retreat
from semmem.errors import SkillError
from semmem.sim.kinematics import solve_ik
from semmem.sim.motion import follow_line, grasp_pose, move_joints, plan_linear, set_gripper

if TYPE_CHECKING:
    from semmem.sim.cell import SimCell

MIN_FINGERTIP_Z = 0.0002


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

        origin, yaw = object_frame(request.target)
        poses = []
        for step in demo.steps:
            point, gripper_yaw = to_world(step.pose, origin, yaw)
            point[2] = max(point[2], MIN_FINGERTIP_Z)
            poses.append(grasp_pose(point.tolist(), gripper_yaw))
        plan = None
        for arm in arm_order(float(origin[1])):
            plan = self._plan(cell, arm, demo, poses)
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
                set_gripper(cell, arm, step.width, step.force)
                cell.held[arm] = None
                held_body = None
        if held_body is None:
            retreat(cell, arm)
        return outcome(
            True,
            f"replayed the demonstration on {request.target.name}",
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
            if segment is None:
                return None
            segments.append(segment)
            q = segment[-1]
        return arm, segments
