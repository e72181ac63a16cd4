"""What a skill is: its request, its outcome and the protocol it implements.

A skill is named in the ontology by its *name* only (``skillName "pick"``); the registry maps
that name to code through the ``semmem.skills`` entry-point group. Parameters come from the
action individual of the ontology, never code.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any, ClassVar, Protocol

from semmem.records import SceneObject

if TYPE_CHECKING:  # the simulator is imported only by the skills that run in it
    from semmem.sim.cell import SimCell

ParameterValue = float | int | str


@dataclass(frozen=True)
class SkillRequest:
    """One step of a plan, as a skill receives it.

    Attributes:
        action: the action term (``pick``, ``place``).
        action_individual: the ontology's action individual (``pick_nut``).
        actor: the robot individual (``yumi_1``).
        target: the scene object acted on, with the pose memory holds for it.
        destination: the container or object it goes in, on or next to, or None.
        relation: ``in``, ``on``, ``next_to``, ``left_of``, …, ``to``, or None.
        parameters: the action individual's parameters (``openWidth``, ``approachHeight``…;
            a taught skill's ``demonstration`` as a JSON string).
        keep_holding: for a pick followed by a place of the same object ("pick the nut and
            put it in the box"): keep the object in the gripper instead of taking it to the
            output bin.
        obstacles: the other objects of the scene, with the poses memory holds for them (a
            skill that plans its whole motion before moving keeps clear of them).
    """

    action: str
    action_individual: str
    actor: str
    target: SceneObject
    destination: SceneObject | None = None
    relation: str | None = None
    parameters: Mapping[str, ParameterValue] = field(default_factory=dict)
    keep_holding: bool = False
    obstacles: tuple[SceneObject, ...] = ()


@dataclass(frozen=True)
class SkillOutcome:
    """What a skill reports after it ran.

    Attributes:
        success: whether the skill did what was asked, checked in the cell.
        message: one sentence for the operator.
        cause: for a failure, a short machine-readable cause (``unreachable``, ``slipped``,
            ``no_grasp``, ``collision``, ``missed_destination``).
        sim_time: simulated seconds the skill took.
        wall_time: wall-clock seconds the skill took.
        details: anything else worth reporting (arm used, grasp width …).
    """

    success: bool
    message: str
    cause: str | None = None
    sim_time: float = 0.0
    wall_time: float = 0.0
    details: Mapping[str, Any] = field(default_factory=dict)


class Skill(Protocol):
    """A skill executes one request in a simulated cell."""

    name: ClassVar[str]

    def run(self, cell: SimCell, request: SkillRequest) -> SkillOutcome:
        """Execute the request in the cell and report what happened."""
        ...
