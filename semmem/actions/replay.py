"""The ``replay`` skill: repeat a demonstration for an object of its type at any pose.

The demonstration comes from ``request.parameters["demonstration"]`` (JSON text, see
``semmem.actions.demonstration``): the ontology keeps it as data in a taught action
individual; no code is stored or loaded. Its gripper poses are relative to the part, to the
destination or to the robot base; the replay is planned anew for the poses memory holds now
(``semmem.actions.replay_plan``: either arm, the grasp turned by the part's yaw and
symmetries, the joint limits and a clearance check of the whole motion against the table, the
output bin, the objects memory holds, the other arm and the robot's body; the other arm moved
aside first when it stands in the way) and only then executed, step by step, with the
demonstrated gripper events. A pose no arm can follow is refused before anything moves, with
the reason.

Outcome: success when every step was executed, whatever the fingers closed on was still held
when they opened again, and the demonstrated task's effect holds (``task`` of the
demonstration): a pick leaves the part in the output bin, a place leaves it in or on the
destination, any other task leaves it within ``PLACED_TOLERANCE`` of where the demonstration
let it go. Causes: ``unreachable`` (no arm can follow the whole path), ``collision`` (planned:
every way to follow it would run into something; or met while moving), ``no_grasp`` (a close
event gripped nothing), ``wrong_object`` (it gripped a part of another type: let go again),
``slipped``, ``missed_destination`` (the task's effect does not hold).
"""

from __future__ import annotations

from collections.abc import Callable
from typing import TYPE_CHECKING, ClassVar

import numpy as np

from semmem.actions.base import SkillOutcome, SkillRequest
from semmem.actions.demonstration import Demonstration
from semmem.actions.grasping import CARRY_SPEED, held_contact, outcome_reporter, retreat
from semmem.actions.replay_plan import Move, Refusal, ReplayPlan, known_solids, plan_replay
from semmem.errors import SkillError
from semmem.sim.clearance import Clearance
from semmem.sim.faults import SkillPhase
from semmem.sim.motion import MotionResult, follow_line, move_joints, plan_linear, set_gripper
from semmem.sim.robot import PARK, READY
from semmem.sim.yumi_model import ARMS

if TYPE_CHECKING:
    from semmem.sim.cell import SimCell

PLACED_TOLERANCE = 0.02
"""How far from where the demonstration let go a shifted part may come to rest, metres."""
APPROACH_SPEED = 0.05
"""Fingertip speed near the part and the destination, m/s."""
OFF_PATH = 0.02
"""Joint error (rad) beyond which the arm is taken to be off the planned path."""
_CARRYING = frozenset({"carry", "carry the part", "rise with the part"})


class ReplaySkill:
    """Replay a taught demonstration on the requested object."""

    name: ClassVar[str] = "replay"

    def run(self, cell: SimCell, request: SkillRequest) -> SkillOutcome:
        """Execute the demonstration on ``request.target`` and report what happened.

        Raises:
            SkillError: the request carries no valid demonstration, or a demonstration
                relative to a destination comes without one.
        """
        raw = request.parameters.get("demonstration")
        if not isinstance(raw, str):
            raise SkillError(
                "expected the parameter 'demonstration' as JSON text for "
                f"'{request.action_individual}', got {raw!r}"
            )
        demo = Demonstration.from_json(raw)

        outcome = outcome_reporter(cell)
        resting = {arm: cell.robot.arm_q(arm) for arm in ARMS}
        with Clearance(known_solids(request), resting=resting) as clearance:
            plan = plan_replay(cell, demo, request, clearance)
        if isinstance(plan, Refusal):
            return outcome(False, plan.message, plan.cause, moved=False)
        if plan.parked is not None:
            parked = move_joints(cell, plan.parked, np.asarray(PARK[plan.parked]),
                                 allowed={cell.table})
            if not parked.ok:
                move_joints(cell, plan.parked, np.asarray(READY[plan.parked]), watch=False)
                return outcome(False, f"arm {plan.parked} could not move out of the way: "
                               f"{parked.message}", parked.cause, arm=plan.arm)
        try:
            return _execute(cell, plan, demo, request, outcome)
        finally:
            if plan.parked is not None:
                move_joints(cell, plan.parked, np.asarray(READY[plan.parked]), watch=False)


def _execute(cell: SimCell, plan: ReplayPlan, demo: Demonstration, request: SkillRequest,
             outcome: Callable[..., SkillOutcome]) -> SkillOutcome:
    """Follow the planned moves with the demonstrated gripper events; check the effect."""
    arm = plan.arm
    held_body: int | None = None
    expected = cell.robot.arm_q(arm)  # where the plan has the arm
    released: set[int] = set()  # a part let go may brush the fingers as they rise
    moved_key: str | None = None
    carrying = False
    for move in plan.moves:
        if held_body is not None and not carrying and move.what != "lift":
            carrying = True
            if held_contact(cell, arm) != held_body:
                cell.held[arm] = None
                retreat(cell, arm)
                return outcome(False, "the part slipped out of the fingers while lifting",
                               "slipped", arm=arm)
            cell.reached(SkillPhase.CARRYING, arm)
        allowed = {cell.table} | released | ({held_body} if held_body is not None else set())
        if move.kind == "joint":
            result = move_joints(cell, arm, move.path[-1], allowed=allowed)
        else:
            speed = CARRY_SPEED if move.what in _CARRYING else APPROACH_SPEED
            path = _from_here(cell, arm, move, expected)
            result = (follow_line(cell, arm, path, speed=speed, allowed=allowed)
                      if path is not None else MotionResult(
                          False, "unreachable", f"the arm was moved off the planned path and "
                          f"cannot go straight on to the {move.what} pose"))
        expected = move.path[-1]
        step = demo.steps[move.step] if move.step is not None else None
        if not result.ok:
            width = step.width if step is not None else 0.03
            set_gripper(cell, arm, width, 10.0, timeout=0.5)
            cell.held[arm] = None
            retreat(cell, arm)
            return outcome(False, f"the replay stopped: {result.message}", result.cause,
                           arm=arm)
        if step is None:
            continue
        if step.gripper == "close":
            cell.reached(SkillPhase.CLOSING, arm)
            set_gripper(cell, arm, 0.0, step.force)
            held_body = held_contact(cell, arm)
            held = cell.object_of_body(held_body) if held_body is not None else None
            if held is None:
                set_gripper(cell, arm, step.width, step.force, timeout=0.5)
                retreat(cell, arm)
                return outcome(False, "the demonstrated grasp closed on nothing", "no_grasp",
                               arm=arm)
            wanted = request.target.type
            if wanted not in (None, "NewObject") and held.type_name not in ("NewObject",
                                                                             wanted):
                set_gripper(cell, arm, step.width, step.force, timeout=0.5)
                retreat(cell, arm)
                return outcome(False, f"the fingers closed on a {held.type_name}, not the "
                               f"{wanted}; let go of it", "wrong_object", arm=arm,
                               held_type=held.type_name)
            cell.held[arm] = held.key
            moved_key = held.key
            cell.reached(SkillPhase.LIFTING, arm)
        elif step.gripper == "open":
            if held_body is not None and held_contact(cell, arm) != held_body:
                cell.held[arm] = None
                retreat(cell, arm)
                return outcome(False, "the part slipped out of the fingers during the replay",
                               "slipped", arm=arm)
            if held_body is not None:
                cell.reached(SkillPhase.RELEASING, arm)
            set_gripper(cell, arm, step.width, step.force, timeout=0.8)
            cell.held[arm] = None
            if held_body is not None:
                released.add(held_body)
            held_body = None
            cell.run(0.3)  # let the part come free of the fingers before they move on
    if held_body is None:
        retreat(cell, arm)
    missed = _missed_effect(cell, demo, request, moved_key, list(plan.poses))
    if missed is not None:
        return outcome(False, missed, "missed_destination", arm=arm, steps=len(demo.steps))
    return outcome(True, f"replayed the demonstration{f' of {demo.task}' if demo.task else ''}"
                   f" on {request.target.name}", None, arm=arm, steps=len(demo.steps),
                   **({"moved_aside": plan.parked} if plan.parked else {}))


def _from_here(cell: SimCell, arm: str, move: Move, expected: np.ndarray) -> list | None:
    """The move's waypoints, or, when the arm is not where the plan has it (something moved
    it), a straight line from where it is to the same pose (None: there is none)."""
    if float(np.max(np.abs(cell.robot.arm_q(arm) - expected))) <= OFF_PATH:
        return move.path
    return plan_linear(cell, arm, cell.robot.chains[arm].tcp(move.path[-1]))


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
