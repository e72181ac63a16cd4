"""The ``pick`` skill: grasp a part from above and take it to the output bin.

Steps: choose the arm that reaches the part (the one on its side first), open to
``openWidth``, move above the part (``approachHeight``), descend straight down, close with
``graspForce``, check by touch that both fingers press on one part, lift by ``liftHeight``,
check again, carry it above the cell's output bin, release, and go back to the ready pose.
With ``request.keep_holding`` the part stays in the gripper, lifted, for a following
``place``. The grasp is friction between the fingers and the part; nothing is attached or
moved by other means (see ``semmem.actions.grasping``).

The skill plans from ``request.target`` (the pose memory holds), and reports failures as
``SkillOutcome(success=False, cause=...)``: ``unreachable``, ``collision``, ``no_grasp``,
``slipped`` (lost while lifting or carrying), ``wrong_object`` or ``missed_destination`` (it
did not end up in the output bin). A part that cannot be carried on (a collision on the way)
is set down where the arm stopped, so the gripper is empty after every failure.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, ClassVar

from semmem.actions.base import SkillOutcome, SkillRequest
from semmem.actions.grasping import (
    CLEAR_Z,
    GraspParameters,
    carry,
    grasp,
    held_contact,
    outcome_reporter,
    release,
    retreat,
    set_down,
    target_dimensions,
)
from semmem.sim.faults import SkillPhase

if TYPE_CHECKING:
    from semmem.sim.cell import SimCell

BIN_RELEASE_CLEARANCE = 0.04
"""Fingertips above the output bin's rim when letting go, metres (plus the part's height)."""


class PickSkill:
    """Pick a part and put it in the output bin (or keep holding it)."""

    name: ClassVar[str] = "pick"

    def run(self, cell: SimCell, request: SkillRequest) -> SkillOutcome:
        """Execute the pick in the cell and report what happened."""

        outcome = outcome_reporter(cell)

        dims = target_dimensions(request.target)
        params = GraspParameters.from_parameters(request.parameters, dims)
        result = grasp(cell, request.target, params)
        if not result.ok or result.arm is None or result.key is None:
            return outcome(
                False,
                f"could not pick {request.target.name}: {result.message}",
                result.cause,
                **result.details,
            )
        arm, key = result.arm, result.key
        if request.keep_holding:
            return outcome(
                True, f"picked {request.target.name} and holds it", None, **result.details, held=key
            )
        cell.reached(SkillPhase.CARRYING, arm)
        carried = carry_to_output_bin(cell, arm, dims, params)
        if carried is not None:
            set_down(cell, arm, params, dims)
            return outcome(
                False,
                f"could not take {request.target.name} to the output bin: {carried[1]}; "
                "set it down",
                carried[0],
                **result.details,
            )
        if held_contact(cell, arm) != cell.objects[key].body:
            cell.held[arm] = None
            retreat(cell, arm)
            return outcome(
                False,
                f"{request.target.name} slipped out of the gripper on the way to the bin",
                "slipped",
                **result.details,
            )
        cell.reached(SkillPhase.RELEASING, arm)
        release(cell, arm, params.opening_for(dims), params.grasp_force)
        retreat(cell, arm)
        cell.run(0.3)
        if not cell.in_output_bin(key):
            return outcome(
                False,
                f"{request.target.name} did not land in the output bin",
                "missed_destination",
                **result.details,
            )
        return outcome(
            True,
            f"picked {request.target.name} and put it in the output bin",
            None,
            **result.details,
        )


def carry_to_output_bin(
    cell: SimCell, arm: str, dims: tuple[float, float, float], params: GraspParameters
) -> tuple[str, str] | None:
    """Carry what the arm holds above the output bin; ``(cause, message)`` on failure."""
    from semmem.sim.cell import OUTPUT_BIN_CENTER, OUTPUT_BIN_EXTENTS

    height = OUTPUT_BIN_EXTENTS[2] + BIN_RELEASE_CLEARANCE + dims[2]
    offset = 0.03 if arm == "l" else -0.03  # each arm drops on its own half of the bin
    point = (OUTPUT_BIN_CENTER[0], OUTPUT_BIN_CENTER[1] + offset, max(height, CLEAR_Z))
    moved = carry(cell, arm, point, allowed={cell.output_bin})
    if not moved.ok:
        return (moved.cause or "unreachable", moved.message)
    return None
