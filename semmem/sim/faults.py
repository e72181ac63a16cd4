"""Faults injected into the simulated cell while a skill runs, to test that it notices them.

A ``FaultPlan`` is given to a cell explicitly (``SimCell.from_scene(spec, faults=plan)``);
a cell without one (every cell ``semmem run`` builds) behaves exactly as before. A skill
tells the cell when it reaches a phase (``cell.reached(SkillPhase.CARRYING, arm)``); the
plan then makes the world misbehave the way a real cell can:

- ``slip``: the held part's friction drops to almost nothing (oil on the part): it slides
  out of the fingers while the arm lifts or carries it;
- ``missed_release``: the arm lets go ``offset`` metres beside where it was about to (a
  calibration error), so the part does not land where the skill meant;
- ``one_finger``: one finger passes through the part under it, as if its pad were missing: only
  the other finger touches it when the gripper closes;
- ``obstacle``: a fixed block (``size``, metres) appears at ``offset`` from the point halfway
  between the fingertips and the output bin (or, with ``absolute``, at ``offset`` in the robot
  base frame), standing on the table: the arm runs into it, or the fingers close on it.

Faults of what memory believes (the wrong object where memory says the part lies, a pose out
of reach) need no plan: a test or benchmark gives the skill such a target.

Each fault fires once, at the first time its phase is reached; ``fired`` says which did.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from enum import StrEnum
from typing import TYPE_CHECKING

import numpy as np

if TYPE_CHECKING:
    from semmem.sim.cell import SimCell


class SkillPhase(StrEnum):
    """Where a skill is when it tells the cell."""

    CLOSING = "closing"
    """At the grasp, fingers open, about to close."""
    LIFTING = "lifting"
    """Closed on the part and felt it with both fingers, about to lift."""
    CARRYING = "carrying"
    """Lifted and checked, about to carry the part to its destination."""
    RELEASING = "releasing"
    """Above the destination, about to let go."""


class FaultKind(StrEnum):
    """What goes wrong (see the module's docstring)."""

    SLIP = "slip"
    MISSED_RELEASE = "missed_release"
    ONE_FINGER = "one_finger"
    OBSTACLE = "obstacle"


SLIP_FRICTION = 0.0
"""The friction coefficient a slipping part is left with."""


@dataclass(frozen=True)
class Fault:
    """One fault: what, when, and where.

    Attributes:
        kind: what goes wrong.
        phase: when (the first time a skill reaches this phase).
        offset: metres in the robot base frame: for ``missed_release`` where the arm lets go,
            relative to where it meant to; for ``obstacle`` where the block stands, relative to
            the point halfway between the fingertips and the output bin.
        size: the obstacle's extents, metres.
        absolute: the obstacle's ``offset`` is its position in the robot base frame (its foot
            at the offset's height).
    """

    kind: FaultKind
    phase: SkillPhase
    offset: tuple[float, float, float] = (0.0, 0.0, 0.0)
    size: tuple[float, float, float] = (0.04, 0.04, 0.35)
    absolute: bool = False


@dataclass
class FaultPlan:
    """The faults to inject into one cell, and those that fired."""

    faults: tuple[Fault, ...]
    fired: list[Fault] = field(default_factory=list)

    @classmethod
    def single(cls, kind: FaultKind, phase: SkillPhase, **where: object) -> FaultPlan:
        """A plan of one fault (``where``: the ``Fault``'s other fields)."""
        return cls((Fault(kind, phase, **where),))  # type: ignore[arg-type]

    def at(self, phase: SkillPhase, cell: SimCell, arm: str) -> None:
        """Inject the faults of ``phase`` that have not fired yet."""
        for fault in self.faults:
            if fault.phase == phase and fault not in self.fired:
                self.fired.append(fault)
                INJECT[fault.kind](fault, cell, arm)


def _slip(fault: Fault, cell: SimCell, arm: str) -> None:
    import pybullet as p

    body = _body_at_fingers(cell, arm)
    if body is not None:
        p.changeDynamics(body, -1, lateralFriction=SLIP_FRICTION, spinningFriction=0.0,
                         rollingFriction=0.0, physicsClientId=cell.client_id)


def _missed_release(fault: Fault, cell: SimCell, arm: str) -> None:
    from semmem.sim.motion import move_linear

    pose = cell.robot.chains[arm].tcp(cell.robot.arm_q(arm))
    aside = pose.copy()
    aside[:3, 3] += np.asarray(fault.offset)
    move_linear(cell, arm, aside, speed=0.1, watch=False)


def _one_finger(fault: Fault, cell: SimCell, arm: str) -> None:
    import pybullet as p

    body = _body_at_fingers(cell, arm)
    if body is not None:
        finger = cell.robot.finger_joints[arm][1]
        p.setCollisionFilterPair(cell.robot.body, body, finger, -1, enableCollision=0,
                                 physicsClientId=cell.client_id)


def _obstacle(fault: Fault, cell: SimCell, arm: str) -> None:
    import pybullet as p

    from semmem.sim.cell import OUTPUT_BIN_CENTER

    if fault.absolute:
        x, y = fault.offset[0], fault.offset[1]
    else:
        tip = cell.robot.chains[arm].tcp(cell.robot.arm_q(arm))[:3, 3]
        x = (tip[0] + OUTPUT_BIN_CENTER[0]) / 2 + fault.offset[0]
        y = (tip[1] + OUTPUT_BIN_CENTER[1]) / 2 + fault.offset[1]
    half = [s / 2 for s in fault.size]
    shape = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=cell.client_id)
    look = p.createVisualShape(p.GEOM_BOX, halfExtents=half, rgbaColor=(0.9, 0.1, 0.1, 1),
                               physicsClientId=cell.client_id)
    p.createMultiBody(0.0, shape, look, basePosition=(x, y, half[2] + fault.offset[2]),
                      physicsClientId=cell.client_id)


def _body_at_fingers(cell: SimCell, arm: str) -> int | None:
    """The scene object nearest the arm's fingertips (what it is about to grip, or grips)."""
    held = cell.held.get(arm)
    if held is not None:
        return cell.objects[held].body
    tip = cell.robot.chains[arm].tcp(cell.robot.arm_q(arm))[:3, 3]
    nearest = min(cell.objects, default=None,
                  key=lambda k: float(np.linalg.norm(cell.object_pose(k)[0] - tip)))
    return cell.objects[nearest].body if nearest is not None else None


INJECT = {
    FaultKind.SLIP: _slip,
    FaultKind.MISSED_RELEASE: _missed_release,
    FaultKind.ONE_FINGER: _one_finger,
    FaultKind.OBSTACLE: _obstacle,
}
