"""Scripted demonstrations of the tasks the cell knows how to show: pick, place and shift.

``semmem teach TYPE --task TASK`` without a recorded file, and the answer "show me" to a
missing action, run one of these in a simulated cell and record what the gripper did
(``DemonstrationRecorder``), so that the demonstration is of the task asked for:

- ``pick``: grasp the part (the grasp of the pick skill: arm, yaw, height), lift it, carry it
  above the output bin, let go and rise; the poses above the bin are in the robot base frame
  (the bin is a fixture), the others in the part's frame. The script checks that the part
  lies in the output bin afterwards.
- ``place``: the same grasp, carried above a destination (a container or another object),
  lowered to just above its top and let go; those poses are in the destination's frame. The
  script checks that the part came to rest on or in the destination.
- ``shift``: ``scripted_shift`` (moved 8 cm along the table).

Every script raises ``SkillError`` when the cell cannot do it (unreachable, nothing gripped,
the part not where the task puts it): nothing is recorded on a failed demonstration.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np

from semmem.actions.demonstration import Demonstration, DemonstrationRecorder, scripted_shift
from semmem.actions.grasping import (
    CLEAR_Z,
    GraspParameters,
    carry,
    held_contact,
    plan_grasp,
    release,
    retreat,
    target_dimensions,
)
from semmem.errors import SkillError
from semmem.records import SceneObject
from semmem.sim.motion import follow_line, move_joints, move_linear, set_gripper

if TYPE_CHECKING:
    from semmem.sim.cell import SimCell

SCRIPTED_TASKS = ("pick", "place", "shift")
BIN_CLEARANCE = 0.04
"""Fingertips above the output bin's rim when letting go, metres (plus the part's height)."""
PLACE_CLEARANCE = 0.02
"""The part's bottom above the destination's top when it is let go, metres."""
RISE = 0.06
"""How far the fingers rise after letting go, metres."""


def scripted_demonstration(task: str, cell: SimCell, target: SceneObject,
                           destination: SceneObject | None = None,
                           parameters: dict[str, float] | None = None) -> Demonstration:
    """Run the script of ``task`` on ``target`` in ``cell`` and return what was recorded.

    Args:
        task: ``pick``, ``place`` or ``shift``.
        cell: the simulated cell (it is changed: use a scratch cell).
        target: the part, as memory holds it.
        destination: where a ``place`` puts it.
        parameters: grasp parameters (``openWidth`` …) of the part's pick action, if any.

    Raises:
        SkillError: there is no script for the task, or the cell cannot do it.
    """
    if task == "pick":
        return scripted_pick(cell, target, parameters)
    if task == "place":
        if destination is None:
            raise SkillError("expected a destination to demonstrate a place on, got none")
        return scripted_place(cell, target, destination, parameters)
    if task == "shift":
        return scripted_shift(cell, target)
    raise SkillError(f"expected a task the cell can demonstrate ({', '.join(SCRIPTED_TASKS)}), "
                     f"got {task!r}", hint="record it yourself and give --demonstration FILE")


def scripted_pick(cell: SimCell, target: SceneObject,
                  parameters: dict[str, float] | None = None) -> Demonstration:
    """Demonstrate picking ``target`` into the output bin (see the module's docstring)."""
    from semmem.sim.cell import OUTPUT_BIN_CENTER, OUTPUT_BIN_EXTENTS

    dims = target_dimensions(target)
    recorder, arm, params, key = _grasped(cell, target, parameters)
    height = OUTPUT_BIN_EXTENTS[2] + BIN_CLEARANCE + dims[2]
    offset = 0.03 if arm == "l" else -0.03
    above = (OUTPUT_BIN_CENTER[0], OUTPUT_BIN_CENTER[1] + offset, max(height, CLEAR_Z))
    _carry_and_mark(cell, arm, above, recorder, frame="base", allowed={cell.output_bin})
    opening = params.opening_for(dims)
    release(cell, arm, opening, params.grasp_force)
    recorder.mark(gripper="open", width=opening, force=params.grasp_force, frame="base")
    _rise_and_mark(cell, arm, recorder, frame="base")
    retreat(cell, arm)
    cell.run(0.3)
    if not cell.in_output_bin(key):
        raise SkillError("expected the scripted pick to leave the part in the output bin; it "
                         "did not land there")
    return recorder.demonstration("pick")


def scripted_place(cell: SimCell, target: SceneObject, destination: SceneObject,
                   parameters: dict[str, float] | None = None) -> Demonstration:
    """Demonstrate putting ``target`` in or on ``destination`` (see the module's docstring)."""
    dims = target_dimensions(target)
    dest_dims = target_dimensions(destination)
    recorder, arm, params, key = _grasped(cell, target, parameters)
    tip = cell.robot.chains[arm].tcp(cell.robot.arm_q(arm))
    bottom, _ = cell.object_pose(key)
    offset_tip = float(tip[2, 3]) - (float(bottom[2]) - dims[2] / 2)  # fingertips above its bottom
    top = float(destination.position[2]) + dest_dims[2] / 2
    x, y = float(destination.position[0]), float(destination.position[1])
    above = (x, y, max(CLEAR_Z, top + dims[2] + 0.04))
    _carry_and_mark(cell, arm, above, recorder, frame="destination", reference=destination,
                    allowed={cell.table})
    low = cell.robot.chains[arm].tcp(cell.robot.arm_q(arm))
    low[2, 3] = top + PLACE_CLEARANCE + offset_tip
    moved = move_linear(cell, arm, low, speed=0.05, allowed={cell.table, cell.objects[key].body})
    if not moved.ok:
        raise SkillError(f"expected the scripted place to lower the part onto "
                         f"{destination.name}: {moved.message}")
    recorder.mark(frame="destination", reference=destination)
    opening = params.opening_for(dims)
    release(cell, arm, opening, params.grasp_force)
    recorder.mark(gripper="open", width=opening, force=params.grasp_force,
                  frame="destination", reference=destination)
    _rise_and_mark(cell, arm, recorder, frame="destination", reference=destination)
    retreat(cell, arm)
    cell.run(0.3)
    if not on_destination(cell, key, destination):
        raise SkillError(f"expected the scripted place to leave the part in or on "
                         f"{destination.name}; it came to rest elsewhere")
    return recorder.demonstration("place")


def on_destination(cell: SimCell, key: str, destination: SceneObject,
                   margin: float = 0.005) -> bool:
    """Whether the cell object ``key`` rests within ``destination``'s footprint (as memory
    holds it) and no higher than on its top."""
    position, _ = cell.object_pose(key)
    dims = target_dimensions(destination)
    dx = float(position[0]) - float(destination.position[0])
    dy = float(position[1]) - float(destination.position[1])
    yaw = float(destination.orientation[2])
    u = np.cos(yaw) * dx + np.sin(yaw) * dy
    v = -np.sin(yaw) * dx + np.cos(yaw) * dy
    top = float(destination.position[2]) + dims[2] / 2
    return bool(abs(u) <= dims[0] / 2 + margin and abs(v) <= dims[1] / 2 + margin
                and float(position[2]) <= top + 0.03)


# ---------------------------------------------------------------------- steps
def _grasped(cell: SimCell, target: SceneObject, parameters: dict[str, float] | None
             ) -> tuple[DemonstrationRecorder, str, GraspParameters, str]:
    """Grasp ``target`` the pick skill's way and lift it, marking the approach, the grasp
    and the lift in the part's frame."""
    dims = target_dimensions(target)
    params = GraspParameters.from_parameters(parameters or {}, dims)
    plan = plan_grasp(cell, target, params)
    if plan is None:
        raise SkillError("expected a part that an arm reaches for the scripted demonstration, "
                         f"got {target.name} at {np.round(target.position, 3).tolist()}")
    arm = plan.arm
    recorder = DemonstrationRecorder(cell, arm, target)
    opening = params.opening_for(dims)
    set_gripper(cell, arm, opening, params.grasp_force, timeout=1.0)
    _check(move_joints(cell, arm, plan.q_pre, allowed={cell.table}), "reach above the part")
    recorder.mark(motion="joint", gripper="open", width=opening, force=params.grasp_force)
    _check(follow_line(cell, arm, plan.down, speed=0.06, allowed={cell.table}),
           "descend to the part")
    set_gripper(cell, arm, 0.0, params.grasp_force)
    body = held_contact(cell, arm)
    held = cell.object_of_body(body) if body is not None else None
    if held is None or body is None:
        raise SkillError("expected the scripted demonstration to grip the part, the fingers "
                         "closed on nothing")
    cell.held[arm] = held.key
    recorder.mark(gripper="close", width=opening, force=params.grasp_force)
    _check(follow_line(cell, arm, plan.up, speed=0.08, allowed={cell.table, body}),
           "lift the part")
    recorder.mark()
    return recorder, arm, params, held.key


def _carry_and_mark(cell: SimCell, arm: str, point: tuple[float, float, float],
                    recorder: DemonstrationRecorder, *, frame: str,
                    reference: SceneObject | None = None, allowed: set[int]) -> None:
    """Rise to the clear height (marked in the part's frame), carry level to ``point``
    (marked in ``frame``), checking that the part is still held."""
    pose = cell.robot.chains[arm].tcp(cell.robot.arm_q(arm))
    if pose[2, 3] < CLEAR_Z - 1e-3:
        up = pose.copy()
        up[2, 3] = CLEAR_Z
        _check(move_linear(cell, arm, up, speed=0.1, allowed=allowed), "rise with the part")
        recorder.mark()
    _check(carry(cell, arm, point, allowed=allowed), "carry the part")
    held = cell.held.get(arm)
    if held is None or held_contact(cell, arm) != cell.objects[held].body:
        raise SkillError("expected the scripted demonstration to keep the part in the fingers "
                         "while carrying it; it slipped")
    recorder.mark(frame=frame, reference=reference)


def _rise_and_mark(cell: SimCell, arm: str, recorder: DemonstrationRecorder, *, frame: str,
                   reference: SceneObject | None = None) -> None:
    pose = cell.robot.chains[arm].tcp(cell.robot.arm_q(arm))
    up = pose.copy()
    up[2, 3] += RISE
    _check(move_linear(cell, arm, up, speed=0.1, watch=False), "rise after letting go")
    recorder.mark(frame=frame, reference=reference)


def _check(result: object, what: str) -> None:
    if not getattr(result, "ok", False):
        raise SkillError(f"expected the scripted demonstration to {what}: "
                         f"{getattr(result, 'message', '')}")
