"""Choosing the action individual for a step: the most specific one that links the robot's
type to the object's (and destination's) type, found by SPARQL over the 'is' closure; when
none does, the closest actions of that kind, with reasons."""

from __future__ import annotations

from dataclasses import dataclass

from semmem.grounding.evidence import type_evidence
from semmem.grounding.model import AMBIGUOUS, MISSING_ACTION, Proposal, Question
from semmem.memory.experience import Experience, experience
from semmem.memory.store import KnowledgeStore
from semmem.memory.terms import base, local_name
from semmem.memory.vocabulary import ActionInfo, Vocabulary
from semmem.records import SceneObject


@dataclass(frozen=True)
class ActionChoice:
    """The chosen action individual, or the question why there is none."""

    action: ActionInfo | None
    explanation: str
    question: Question | None = None


def action_class_for(term: str, vocab: Vocabulary) -> str:
    """The action class of an action term: ``pick`` -> ``Pick``."""
    for cls in vocab.parents:
        if cls.lower() == term and vocab.is_a(cls, "Action"):
            return cls
    return term.capitalize()


def choose_action(store: KnowledgeStore, vocab: Vocabulary, *, term: str, robot_type: str,
                  object_type: str, destination_type: str | None = None, step: int = 0,
                  subject: str = "", object_types: frozenset[str] | None = None,
                  target: SceneObject | None = None) -> ActionChoice:
    """The most specific action individual of kind ``term`` for robot, object and destination.

    An action applies when the robot's type and the object's type are (told or inferred)
    subclasses of its actor and object types, or the object is entailed to be an instance of
    its object type (``object_types``: the object's entailed types, a defined class among
    them).

    Specificity: an action for the object's type before one for a defined class the object
    is an instance of, then fewest 'is' steps from the object's type to the action's object
    type, then from the destination's type to the action's destination type (an action that
    names none fits any destination, after every one that names a superclass of it), then
    from the robot's type to the action's actor type. Between equally specific actions, the one that
    worked best on this type (``semmem.memory.experience``: successes and attempts, one of
    each assumed beforehand), then one the operator taught or linked over prior knowledge,
    then by name.
    """
    action_class = action_class_for(term, vocab)
    rows = store.select("applicable_actions",
                        [base(action_class), base(robot_type), base(object_type)])
    by_name = {a.name: a for a in vocab.actions}
    told = {(local_name(a), local_name(actor), local_name(obj)) for a, actor, obj, *_ in rows}
    rows_named = sorted(told | _entailed_rows(vocab, action_class, robot_type, object_type,
                                               object_types or frozenset()))
    ranked: list[tuple[tuple[int, int, int, int, str], ActionInfo]] = []
    for action_name, actor, obj in rows_named:
        info = by_name.get(action_name)
        if info is None:
            continue
        dest_cost = 0
        if destination_type is not None and info.destination_types:
            costs = [vocab.distance(destination_type, d) for d in info.destination_types]
            fitting = [c for c in costs if c is not None]
            if not fitting:
                continue
            dest_cost = min(fitting)
        elif destination_type is not None:
            # no destination type: it fits any destination, so it is the least specific
            # there, after an action for any of the destination type's superclasses
            dest_cost = len(vocab.ancestors(destination_type))
        # an action for the object's type (or a superclass) before one that applies only
        # because the object is an instance of a defined class (a red part: WarningPart)
        by_realisation = 0 if vocab.is_a(object_type, obj) else 1
        ranked.append(((by_realisation, vocab.distance(object_type, obj) or 0, dest_cost,
                        vocab.distance(robot_type, actor) or 0, info.name), info))
    if ranked:
        # an action with two actor (or object) types the robot's fit comes as several rows:
        # each action once, by its most specific row
        ranked.sort(key=lambda r: r[0])
        best_row: dict[str, tuple[tuple[int, int, int, int, str], ActionInfo]] = {}
        for row in ranked:
            best_row.setdefault(row[1].name, row)
        ranked = list(best_row.values())
        kinds = _kinds_apart(vocab, [info.action_class for _, info in ranked])
        if kinds:
            return _several_kinds(action_class, object_type, kinds, vocab, step, subject)
        tied = [info for key, info in ranked if key[:4] == ranked[0][0][:4]]  # all but the name
        why = ""
        if len(tied) > 1:
            tried = experience(store)
            tied.sort(key=lambda a: (-tried.get((a.name, object_type), Experience()).preference,
                                     0 if a.learned else 1, a.name))
            why = " (" + "; ".join(
                f"{a.name}{' (taught or linked)' if a.learned else ''}: "
                + tried.get((a.name, object_type), Experience()).describe() for a in tied) + ")"
        best = tied[0]
        others = [info.name for _, info in ranked if info.name not in {a.name for a in tied}]
        more = f" (more specific than {', '.join(others)})" if others else ""
        return ActionChoice(best, f"{robot_type} {term} {object_type} -> {best.name}, "
                                  f"skill {best.skill}{why}{more}")
    proposals = closest_actions(vocab, action_class, object_type, robot_type, target=target)
    label = vocab.labels.get(object_type, object_type)
    text = (f"No action lets {robot_type} {term} a {label}. "
            + (f"The closest is {proposals[0].answer} ({proposals[0].reason}). "
               f"Should {term}ing a {label} use it? Answer with an action's name, or 'none'."
               if proposals else "I know no action of that kind."))
    return ActionChoice(None, f"no {action_class} action links {robot_type} to {object_type}",
                        Question(kind=MISSING_ACTION, text=text, proposals=tuple(proposals),
                                 step=step, subject=subject or object_type, status="refused",
                                 context={"object_type": object_type,
                                          "action_class": action_class,
                                          "robot_type": robot_type}))


def _kinds_apart(vocab: Vocabulary, classes: list[str]) -> list[str]:
    """Two or more of the action classes neither of which is a kind of the other (a verb of a
    class that groups Pick and Place finds picks and places), sorted; empty when they form
    one line (Pick and a GentlePick under it)."""
    distinct = sorted(set(classes))
    apart = {c for c in distinct for d in distinct
             if not vocab.is_a(c, d) and not vocab.is_a(d, c)}
    return sorted(apart)


def _several_kinds(action_class: str, object_type: str, kinds: list[str], vocab: Vocabulary,
                   step: int, subject: str) -> ActionChoice:
    """The refusal of a verb whose actions for the object are of several kinds: choosing one
    would be a guess."""
    verb = vocab.labels.get(action_class, action_class.lower())
    label = vocab.labels.get(object_type, object_type)
    names = ", ".join(vocab.labels.get(k, k) for k in kinds)
    text = (f"'{verb}' names several kinds of action for a {label} ({names}), so I will not "
            f"choose one. Say which, with its own verb.")
    why = f"{action_class} {object_type}: actions of several kinds ({', '.join(kinds)})"
    return ActionChoice(None, why,
                        Question(kind=AMBIGUOUS, text=text, step=step,
                                 subject=subject or object_type, status="refused",
                                 context={"object_type": object_type, "kinds": kinds}))


def _entailed_rows(vocab: Vocabulary, action_class: str, robot_type: str, object_type: str,
                   object_types: frozenset[str]) -> set[tuple[str, str, str]]:
    """(action, actor type, object type) of the actions that apply by the inferred
    hierarchy or the object's entailed types, beyond the told 'is' closure of SPARQL."""
    out = set()
    for info in vocab.actions:
        if not vocab.is_a(info.action_class, action_class):
            continue
        if not (vocab.is_a(object_type, info.object_type) or info.object_type in object_types):
            continue
        for actor in info.actor_types:
            if vocab.is_a(robot_type, actor):
                out.add((info.name, actor, info.object_type))
    return out


def closest_actions(vocab: Vocabulary, action_class: str, object_type: str, robot_type: str,
                    limit: int = 5, *, target: SceneObject | None = None) -> list[Proposal]:
    """Actions of ``action_class`` for other object types: those whose object type the target
    most resembles by what was measured of it (``evidence``) first, then the nearest in the
    type tree; without a target, by the type tree alone (and without evidence, so ``--yes``
    links none of them)."""
    ranked = []
    for info in vocab.actions:
        if not vocab.is_a(info.action_class, action_class):
            continue
        if not any(vocab.is_a(robot_type, a) for a in info.actor_types):
            continue
        distance = vocab.tree_distance(object_type, info.object_type)
        tree = f"{distance} step{'' if distance == 1 else 's'} from {object_type} in the type tree"
        if target is not None and target.dimensions is not None:
            seen = type_evidence(target, info.object_type, vocab)
            ranked.append(((-seen.rank, distance, info.name), Proposal(
                answer=info.name, score=round(1.0 - seen.score, 3), evidence=seen.score,
                reason=f"skill {info.skill} for {info.object_type}: {seen.reason}; {tree}")))
        else:
            ranked.append(((0.0, distance, info.name), Proposal(
                answer=info.name, score=float(distance),
                reason=f"skill {info.skill} for {info.object_type}, {tree}")))
    ranked.sort(key=lambda r: r[0])
    return [p for _, p in ranked[:limit]]
