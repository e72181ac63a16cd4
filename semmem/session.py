"""A session: instructions in, plans grounded, questions asked, knowledge learned, skills run.

This is the library behind ``semmem run`` and ``semmem shell``: it parses an instruction with
the memory's lexicon, grounds it, asks the operator through a dialogue channel until the plan
is complete (or stops, changing nothing, when no answer can be had), executes the plan through
an executor (the simulated cell) unless planning only, and updates the scene graph from what
the executor observes afterwards.
"""

from __future__ import annotations

import re
import time
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field, replace
from typing import TYPE_CHECKING, Any, Protocol

from semmem.actions.base import SkillOutcome
from semmem.activity import Activity, no_activity
from semmem.dialogue.answers import interpret
from semmem.dialogue.channels import Dialogue
from semmem.errors import (
    BadInputError,
    InstructionError,
    MissingDependencyError,
    OntologyError,
    SemmemError,
    SimulationError,
    SkillError,
)
from semmem.grounding import model as q
from semmem.grounding.model import Grounding, PlannedStep, Proposal, Question
from semmem.grounding.planner import PlanContext, ground, unknown_words_question
from semmem.language.frames import Frame
from semmem.language.parser import parse
from semmem.learning.type_answers import parse_type_answer
from semmem.memory.changes import Learning, SceneChange
from semmem.memory.signatures import MAX_OBSERVED, observed_signature
from semmem.memory.store import KnowledgeStore
from semmem.records import PerceivedObject, SceneSpec, Signature

if TYPE_CHECKING:  # the learner and the shapes (rdflib, the reasoner): when they are used
    from semmem.learning.learner import Learner
    from semmem.memory.validation import Validator

MAX_INSTRUCTION_CHARS = 2000
SHOW_ME_ANSWER = "show me"
SHOW_ME = frozenset({"show me", "show", "i will show you", "i'll show you", "let me show you",
                     "demonstrate", "watch me"})
Demonstrator = Callable[[str, str, str | None], str]
MAX_ROUNDS = 8
# ordinary punctuation (quotes, ; : ( )) is read as punctuation: values are bound parameters
_FORBIDDEN = re.compile("[`{}<>\\[\\]\\\\$|&^~*=#@%\x00-\x08\x0b-\x1f\x7f-\x9f\ud800-\udfff"
                        "\ufffe\uffff]")


class Executor(Protocol):
    """Runs planned steps in a cell and observes the cell afterwards."""

    description: str

    def execute(self, step: PlannedStep) -> SkillOutcome:
        """Run one step's skill; report what happened."""
        ...

    def observe(self, expected: Mapping[str, PerceivedObject] | None = None) -> SceneSpec:
        """Perceive the cell as it is now; ``expected`` (by name) is what memory holds, for
        reporting what of it is not seen, and why."""
        ...


@dataclass
class StepResult:
    """One executed (or planned) step of a run."""

    step: PlannedStep
    executed: bool = False
    success: bool | None = None
    message: str | None = None
    cause: str | None = None

    def to_json(self) -> dict[str, Any]:
        out = self.step.to_json()
        out["executed"] = self.executed
        out["success"] = self.success
        if self.message is not None:
            out["message"] = self.message
        if self.cause is not None:
            out["cause"] = self.cause
        return out


@dataclass
class RunResult:
    """The outcome of one instruction (docs/interfaces.md, ``semmem run --json``)."""

    instruction: str
    status: str
    steps: list[StepResult] = field(default_factory=list)
    question: Question | None = None
    explanation: list[str] = field(default_factory=list)
    learned: list[str] = field(default_factory=list)
    scene: list[dict[str, Any]] = field(default_factory=list)
    message: str | None = None
    frame: Frame | None = None
    scene_text: str | None = field(default=None, repr=False, compare=False)
    """``json.dumps(scene)`` where it was at hand (the snapshot keeps it), for the service."""
    candidates: list[str] = field(default_factory=list, repr=False, compare=False)
    """The objects that fitted the instruction's references, over every round of questions
    (its history episode keeps them; not part of the result's JSON)."""
    exchanges: list[tuple[str, str]] = field(default_factory=list, repr=False, compare=False)
    """The questions asked and the answers given, in order (kept in its history episode)."""

    @property
    def corrected(self) -> dict[str, str]:
        """The words the reading took as others, as written -> as read: spelling corrections
        ("pikc" -> "pick") and abbreviations ("u" -> "you"); stated in every result."""
        return dict(self.frame.corrections) if self.frame is not None else {}

    @property
    def exit_code(self) -> int:
        if self.status == "done":
            return 0
        return 2 if self.status == "error" else 1

    def to_json(self, explain: bool = True) -> dict[str, Any]:
        out: dict[str, Any] = {
            "instruction": self.instruction,
            "status": self.status,
            "steps": [s.to_json() for s in self.steps],
            "question": self.question.text if self.question else None,
            "proposals": [p.to_json() for p in self.question.proposals] if self.question else [],
            "explanation": list(self.explanation) if explain else [],
            "scene": self.scene,
            "corrected": self.corrected,
        }
        if self.learned:
            out["learned"] = list(self.learned)
        if self.message is not None:
            out["message"] = self.message
        return out


def check_instruction(text: str) -> str:
    """Refuse text that cannot be an instruction, before it reaches the parser.

    Raises:
        InstructionError: empty, longer than ``MAX_INSTRUCTION_CHARS``, or containing
            characters that belong to code, not to speech (braces, brackets, ``$`` …).
    """
    if not isinstance(text, str) or not text.strip():
        raise InstructionError("the instruction is empty; expected a sentence such as "
                               "'YuMi, pick the green nut!'")
    if len(text) > MAX_INSTRUCTION_CHARS:
        raise InstructionError(f"the instruction has {len(text)} characters; at most "
                               f"{MAX_INSTRUCTION_CHARS} are accepted")
    bad = sorted(set(_FORBIDDEN.findall(text)))
    if bad:
        shown = " ".join(repr(c) for c in bad)
        raise InstructionError(
            f"the instruction contains characters that are not part of a spoken instruction: "
            f"{shown}; expected words, numbers and the punctuation , . ; : ! ? - ' \" ( )")
    return text


class Session:
    """Runs instructions on one cell's memory.

    Args:
        store: the knowledge store of the cell.
        validator: the SHACL validator.
        dialogue: where answers come from.
        executor: the cell to act in; None plans on the knowledge graph only (``--no-sim``).
        learner: applies what is learned (default: with HermiT's consistency check).
        demonstrator: records a demonstration of a task on an object (task verb, target
            individual, destination individual or None -> demonstration JSON): with it, "show
            me" answers a missing action. None: "show me" is not offered.
        keep_history: keep an episode of every instruction in the memory's history.
        activity: says what takes long (``semmem.activity``; default: nothing is shown).
    """

    def __init__(self, store: KnowledgeStore, validator: Validator, dialogue: Dialogue,
                 executor: Executor | None = None, learner: Learner | None = None,
                 demonstrator: Demonstrator | None = None, keep_history: bool = True,
                 activity: Activity = no_activity) -> None:
        self.store = store
        self.validator = validator
        self.dialogue = dialogue
        self.executor = executor
        self._learner = learner
        self.demonstrator = demonstrator
        self.keep_history = keep_history
        self.activity = activity
        self.last_action: str | None = None
        self._referents: SceneChange | None = None  # the objects the running step acted on
        self._candidates: list[str] = []  # what fitted the references, every round
        self._exchanges: list[tuple[str, str]] = []  # the questions asked and answered

    # ------------------------------------------------------------------ run
    def run(self, instruction: str) -> RunResult:
        """Run one instruction to its end: done, a question left open, a refusal, a failure;
        the memory's history keeps it (``semmem.history``), unless it was bad input."""
        self._referents = None
        self._candidates, self._exchanges = [], []
        result = self._run(instruction)
        result.candidates = list(dict.fromkeys(self._candidates))
        result.exchanges = list(self._exchanges)
        referents, self._referents = self._referents, None
        if self.keep_history and result.status != "error":  # bad input changes nothing
            from semmem.history import record_run

            record_run(self.store, result, scene_change=referents)  # in one transaction
        elif referents is not None:
            self.store.apply_scene_change(referents)
        return result

    def _run(self, instruction: str) -> RunResult:
        try:
            check_instruction(instruction)
        except InstructionError as exc:
            return self._result(instruction, "error", message=str(exc))
        frame = parse(instruction, self.store.lexicon())
        if not frame.ok:
            # words the memory does not know are an unknown concept (status 1), not bad usage
            status = "unknown_concept" if frame.unknown else "error"
            message = frame.error or "no action recognised"
            if frame.suggestions:
                message += "; " + "; ".join(f"'{w}' is not '{s}'"
                                            for w, s in frame.suggestions.items())
            return self._result(instruction, status, frame=frame, message=message,
                                question=unknown_words_question(frame))
        context = PlanContext(last_referents=self.store.last_referents(),
                              last_action=self.last_action)
        learned: list[str] = []
        grounding = Grounding()
        rejected: str | None = None
        for _ in range(MAX_ROUNDS):
            grounding = ground(frame, self.store, context)
            self._candidates.extend(grounding.candidates)
            if grounding.complete:
                break
            question = grounding.question
            assert question is not None
            if question.kind == q.MISSING_ACTION and self.demonstrator is not None:
                question = offer_demonstration(question)
            if rejected is not None:  # the previous answer was refused: asked again, with why
                question = replace(question, text=f"{rejected} {question.text}")
            raw = self.dialogue.ask(question) if _answerable(question) else None
            if raw is not None:
                self._exchanges.append((question.text, raw))
            if raw is None:
                withheld = getattr(self.dialogue, "withheld", None)
                why = withheld(question) if withheld is not None else None
                return self._result(instruction, "needs_answer" if why else question.status,
                                    question=question, explanation=grounding.explanation,
                                    learned=learned, frame=frame, message=why or rejected)
            try:
                outcome = self._apply_answer(question, raw, frame, context)
            except (BadInputError, OntologyError) as exc:
                rejected = f"Not learned: {exc}."
                continue
            rejected = None
            if outcome is None:  # declined
                status = {q.CLOSEST_MATCH: "no_match", q.AMBIGUOUS: "no_match",
                          q.QUANTITY: "no_match"}.get(question.kind, question.status)
                if status == "needs_answer":
                    status = "no_match"
                return self._result(instruction, status, question=question,
                                    explanation=[*grounding.explanation,
                                                 "the operator declined"],
                                    learned=learned, frame=frame)
            learned.extend(outcome.learned)
            if outcome.reparse:
                frame = parse(instruction, self.store.lexicon())
        else:
            return self._result(instruction, "needs_answer", question=grounding.question,
                                explanation=grounding.explanation, learned=learned,
                                frame=frame,
                                message=f"still unresolved after {MAX_ROUNDS} questions")
        return self._execute(instruction, frame, grounding, learned)

    def _execute(self, instruction: str, frame: Frame, grounding: Grounding,
                 learned: list[str]) -> RunResult:
        results = [StepResult(step=s) for s in grounding.steps]
        status = "done"
        explanation = list(grounding.explanation)
        if self.executor is not None:
            for index, result in enumerate(results):
                started = time.perf_counter()
                with self.activity(f"{result.step.skill} {result.step.target.name} in the "
                                   f"simulated cell"):
                    outcome = self.executor.execute(self._with_obstacles(result.step,
                                                                         results[:index]))
                result.executed = True
                result.success = outcome.success
                result.message = outcome.message
                result.cause = outcome.cause
                explanation.append(
                    f"{result.step.skill}({result.step.target.name}): "
                    f"{'success' if outcome.success else 'failure'} - {outcome.message} "
                    f"({time.perf_counter() - started:.1f} s)")
                if not outcome.success:
                    status = "failed"
                    break
            acted_on = frozenset(r.step.target.name for r in results if r.executed)
            expected = {o.name: o.to_perceived() for o in self.store.scene_objects()
                        if o.name not in acted_on}  # what the robot moved is no news
            with self.activity("looking at the cell again"):
                observed = self.executor.observe(expected)
            from semmem.memory.sightings import load_observation

            change = load_observation(self.store, observed, self.validator, moved=acted_on)
            explanation.append(f"re-perceived ({self.executor.description}): "
                               + _describe_change(change))
            explanation.extend(getattr(self.executor, "unseen_notes", ()))
        targets = tuple(dict.fromkeys(r.step.target.name for r in results))
        if targets and sorted(targets) != self.store.last_referents():
            # written with the run's history episode (``run``); the same ones again: no write
            self._referents = SceneChange(last_referents=targets)
        steps_actions = [r.step.action for r in results]
        if steps_actions:
            self.last_action = steps_actions[-1]
        return self._result(instruction, status, steps=results, explanation=explanation,
                            learned=learned, frame=frame)

    @property
    def learner(self) -> Learner:
        """What applies learning steps (made at the first one: HermiT's check by default)."""
        if self._learner is None:
            from semmem.learning.learner import Learner

            self._learner = Learner(self.store, self.validator)
        return self._learner

    def _commit(self, learning: Learning, source: str = "dialogue") -> list[str]:
        with self.activity("learning it: the shapes and HermiT check the step"):
            return self.learner.commit(learning, source=source)

    def _with_obstacles(self, step: PlannedStep, before: Sequence[StepResult]) -> PlannedStep:
        """The step with the other objects memory holds (not those the steps before acted
        on: they have moved), for a skill that keeps clear of them."""
        moved = {r.step.target.name for r in before if r.executed}
        keep = {step.target.name, step.destination.name if step.destination else ""}
        others = tuple(o for o in self.store.scene_objects()
                       if o.name not in moved and o.name not in keep)
        return replace(step, obstacles=others)

    # ------------------------------------------------------------------ answers
    def _apply_answer(self, question: Question, raw: str, frame: Frame,
                      context: PlanContext) -> _Outcome | None:
        from semmem.learning.learner import linked_action, new_type, relink

        answer = interpret(question, raw)
        if answer.declined:
            return None
        kind = question.kind
        if kind in (q.AMBIGUOUS, q.CLOSEST_MATCH, q.QUANTITY):
            targets = list(answer.proposal.targets) if answer.proposal else []
            if not targets:
                raise BadInputError(
                    f"{raw!r} is none of the proposals; expected one of "
                    f"{', '.join(p.answer for p in question.proposals)} (or a number, yes, no)")
            if question.context.get("role") == "destination":
                context.chosen_destinations[question.step] = targets[0]
            else:
                context.chosen_objects[question.step] = targets
            named_type = question.context.get("type")
            unknown = [t for t in targets
                       if (o := self.store.scene_snapshot().get(t)) and o.type == "NewObject"]
            if kind == q.CLOSEST_MATCH and named_type and unknown:
                # "pick the sprocket" -> "yes, new_obj_1": that object is a sprocket
                learning = Learning(
                    relinks=tuple(relink(t, str(named_type)) for t in unknown),
                    signatures=self._signatures([(t, str(named_type)) for t in unknown]))
                return _Outcome(learned=self._commit(learning))
            return _Outcome()
        vocab = self.store.vocabulary()
        if kind == q.UNKNOWN_OBJECT:
            subject = question.subject or ""
            typed = parse_type_answer(answer.proposal.answer if answer.proposal else raw, vocab)
            learning = self._type_learning(typed, subject, str(question.context.get("observed",
                                                                                      "")))
            context.chosen_objects[question.step] = [subject]
            return _Outcome(learned=self._commit(learning))
        if kind == q.UNKNOWN_NOUN:
            noun = question.subject or ""
            typed = parse_type_answer(answer.proposal.answer if answer.proposal else raw, vocab)
            if typed.existing is not None:
                learning = Learning(synonyms=((typed.existing, noun),))
            else:
                assert typed.parent is not None
                learning = Learning(classes=(new_type(noun, typed.class_name or noun.title(),
                                                      typed.parent),))
            return _Outcome(learned=self._commit(learning), reparse=True)
        if kind == q.MISSING_ACTION:
            object_type = str(question.context.get("object_type"))
            name = answer.proposal.answer if answer.proposal else answer.text
            if name.lower() in SHOW_ME:
                return _Outcome(learned=self._commit(self._shown(question),
                                                            source="show me"))
            if name.lower() not in {a.name for a in vocab.actions}:
                raise BadInputError(
                    f"{raw!r} is not an action I know; expected one of "
                    f"{', '.join(p.answer for p in question.proposals)} or 'none'")
            action = linked_action(self.store, name.lower(), object_type)
            return _Outcome(learned=self._commit(Learning(actions=(action,))))
        raise BadInputError(f"I cannot take an answer to a question of kind {kind!r}")

    def _type_learning(self, typed: Any, individual: str, observed: str) -> Learning:
        from semmem.learning.learner import new_type, relink

        if typed.existing is not None:
            # the operator's word wins over what perception made of it: take the type's values
            obj = self.store.scene_snapshot().get(individual)
            fixed = self.store.vocabulary().fixed(typed.existing)
            values = {k: v for k, v in fixed.items()
                      if obj is not None and getattr(obj, k) not in (None, v)}
            return Learning(relinks=(relink(individual, typed.existing, values),),
                            signatures=self._signatures([(individual, typed.existing)]))
        cls = new_type(typed.label, typed.class_name, typed.parent, observed)
        return Learning(classes=(cls,), relinks=(relink(individual, cls.name),),
                        signatures=self._signatures([(individual, cls.name)]))

    def _shown(self, question: Question) -> Learning:
        """ "show me": the task demonstrated on the object, kept as a taught action.

        Raises:
            BadInputError: there is no cell to demonstrate in, or the cell cannot do it.
        """
        if self.demonstrator is None:
            raise BadInputError("I cannot be shown a task without the simulated cell",
                                hint="answer with an action's name, or run without --no-sim")
        from semmem.learning.teaching import Lesson, lesson_learning

        task = str(question.context.get("action_class", "pick")).lower()
        target = question.subject or ""
        destination = question.context.get("destination")
        try:
            with self.activity(f"recording a demonstration of {task} on {target}"):
                demonstration = self.demonstrator(task, target,
                                                  str(destination) if destination else None)
        except (SkillError, SimulationError, MissingDependencyError) as exc:
            raise BadInputError(f"the demonstration of {task} on {target} did not work: "
                                f"{exc.message}", hint=exc.hint) from None
        snapshot = self.store.scene_snapshot()
        place_on = snapshot.get(str(destination)) if destination else None
        return lesson_learning(self.store, Lesson(
            object_type=str(question.context.get("object_type")), task=task,
            demonstration=demonstration,
            actor_type=str(question.context.get("robot_type", "YuMi")),
            destination_type=place_on.type if place_on is not None else None))

    def _signatures(self, named: Sequence[tuple[str, str]]) -> tuple[Signature, ...]:
        """What the objects the operator named looked like (individual, type): measured by
        the cell's camera when there is one, else read from the scene graph."""
        vocab = self.store.vocabulary()
        snapshot = self.store.scene_snapshot()
        measure = getattr(self.executor, "measure", None)
        out: list[Signature] = []
        for individual, type_name in named:
            obj = snapshot.get(individual)
            if obj is None:
                continue
            seen = measure(obj) if measure is not None else None
            sig = observed_signature(
                vocab, type_name, obj, view=seen.view.to_json() if seen else None,
                view_extents=seen.extents if seen else None,
                shape=seen.shape if seen else None, taken=frozenset(s.name for s in out))
            if sig is not None and sum(s.type == type_name for s in out) + len(
                    vocab.signatures_of(type_name, observed_only=True)) < MAX_OBSERVED:
                out.append(sig)
        return tuple(out)

    # ------------------------------------------------------------------ results
    def _result(self, instruction: str, status: str, **kw: Any) -> RunResult:
        result = RunResult(instruction=instruction, status=status, **kw)
        try:
            snapshot = self.store.scene()
            result.scene = list(snapshot.json_rows())
            result.scene_text = snapshot.json_text()
        except SemmemError:
            result.scene = []
        return result


@dataclass
class _Outcome:
    learned: list[str] = field(default_factory=list)
    reparse: bool = False


def offer_demonstration(question: Question) -> Question:
    """A missing-action question with "show me" as its last proposal."""
    if any(p.answer == SHOW_ME_ANSWER for p in question.proposals):
        return question
    show = Proposal(answer=SHOW_ME_ANSWER, reason="I record a demonstration of it in the "
                    "simulated cell and keep it as a taught action")
    return replace(question, proposals=(*question.proposals, show),
                   text=question.text + " Or say 'show me', and I will be shown how.")


def _answerable(question: Question) -> bool:
    return bool(question.proposals) or question.kind in (q.UNKNOWN_OBJECT, q.UNKNOWN_NOUN)


def _describe_change(change: SceneChange) -> str:
    parts = []
    if change.add:
        parts.append("new " + ", ".join(o.name for o in change.add))
    if change.update:
        parts.append("updated " + ", ".join(o.name for o in change.update))
    if change.remove:
        parts.append("gone " + ", ".join(change.remove))
    return "; ".join(parts) or "no change"


def run_all(session: Session, instructions: Sequence[str]) -> list[RunResult]:
    """Run several instructions in order, each on the scene the previous one left; stops at
    the first that does not end ``done``."""
    results = []
    for text in instructions:
        result = session.run(text)
        results.append(result)
        if result.status != "done":
            break
    return results


__all__ = ["Executor", "RunResult", "Session", "StepResult", "check_instruction", "run_all"]
