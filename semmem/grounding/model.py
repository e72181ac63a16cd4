"""The records grounding produces: plans, questions and proposals."""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from semmem.records import SceneObject

ParameterValue = float | int | str

# question kinds
AMBIGUOUS = "ambiguous"          # several objects fit a reference to one
CLOSEST_MATCH = "closest_match"  # nothing fits exactly; these come close
QUANTITY = "quantity"            # fewer objects fit than were asked for
UNKNOWN_NOUN = "unknown_noun"    # a noun the memory does not know
UNKNOWN_OBJECT = "unknown_object"  # the referent is an object memory cannot type
MISSING_ACTION = "missing_action"  # no action links the robot to the object's type
LINK_ACTION = "link_action"      # which existing action applies to a newly learned type


@dataclass(frozen=True)
class Proposal:
    """One answer the memory proposes, best first.

    Attributes:
        answer: what the operator would type to choose it (``nut_1``, ``pick_nut``, ``Washer``).
        targets: the scene individuals it stands for (empty for a type or an action).
        reason: why it is proposed, in words.
        score: lower is closer.
        evidence: for a proposal that would change memory for good (a type for an unknown
            object, an action to link), how strongly what was measured supports it, 0..1
            (``semmem.grounding.evidence``); None for other proposals.
    """

    answer: str
    targets: tuple[str, ...] = ()
    reason: str = ""
    score: float = 0.0
    evidence: float | None = None

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {"answer": self.answer, "targets": list(self.targets),
                               "reason": self.reason}
        if self.evidence is not None:
            out["evidence"] = self.evidence
        return out


@dataclass(frozen=True)
class Question:
    """A question grounding cannot answer by itself.

    Attributes:
        kind: one of the kinds above.
        text: the question, in words, stating what was observed.
        proposals: the answers proposed, best first.
        step: index of the step it is about.
        subject: what it is about (a noun, an individual, a type), for the answer's handler.
        status: the run's status while it is unanswered.
    """

    kind: str
    text: str
    proposals: tuple[Proposal, ...] = ()
    step: int = 0
    subject: str | None = None
    status: str = "needs_answer"
    context: Mapping[str, Any] = field(default_factory=dict)


@dataclass(frozen=True)
class PlannedStep:
    """One grounded step: who does what with which individual, by which skill
    (``obstacles``: the other objects memory holds when it is executed)."""

    action: str
    actor: str
    target: SceneObject
    action_individual: str
    skill: str
    parameters: Mapping[str, ParameterValue] = field(default_factory=dict)
    destination: SceneObject | None = None
    relation: str | None = None
    keep_holding: bool = False
    obstacles: tuple[SceneObject, ...] = ()

    def to_json(self) -> dict[str, Any]:
        return {
            "action": self.action,
            "actor": self.actor,
            "target": self.target.name,
            "destination": self.destination.name if self.destination else None,
            "action_individual": self.action_individual,
            "skill": self.skill,
        }


@dataclass
class Grounding:
    """What grounding made of a frame: a complete plan, or a question (or a refusal)."""

    steps: list[PlannedStep] = field(default_factory=list)
    question: Question | None = None
    explanation: list[str] = field(default_factory=list)
    #: the scene individuals that fit the words of a reference, in the order found
    candidates: list[str] = field(default_factory=list)

    @property
    def complete(self) -> bool:
        return self.question is None
