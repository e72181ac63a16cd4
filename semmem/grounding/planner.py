"""From a frame to a plan: every step's objects and destination resolved, every step's action
individual chosen, later steps seeing the expected effects of earlier ones.

A reference the operator already resolved (an answer to a question) is passed in ``chosen``;
grounding never chooses by itself between objects that fit equally.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field, replace

from semmem.grounding import geometry
from semmem.grounding.actions import choose_action
from semmem.grounding.evidence import rank_types
from semmem.grounding.model import (
    AMBIGUOUS,
    UNKNOWN_OBJECT,
    Grounding,
    PlannedStep,
    Proposal,
    Question,
)
from semmem.grounding.references import (
    ReferenceResolver,
    Resolved,
    SceneView,
    describe_object,
    describe_phrase,
)
from semmem.language.checks import problems
from semmem.language.frames import Frame, NounPhrase, Relation, Step
from semmem.memory.store import KnowledgeStore
from semmem.memory.vocabulary import Vocabulary
from semmem.records import SceneObject

UNKNOWN_TYPE = "NewObject"
UNKNOWN_WORD = "unknown_word"  # a question kind: a word that is not understood
#: Relations the place skill can put a part in (docs/interfaces.md, place skill).
PLACEABLE = frozenset({"in", "on", "next_to", "to", "left_of", "right_of", "behind",
                       "in_front_of"})
_REFERENT_WORDS = {"you": "myself", "me": "you", "table": "the table"}


@dataclass
class PlanContext:
    """What the plan may refer back to, and what the operator already answered.

    Attributes:
        last_referents: the objects the previous instruction acted on ("it", "them").
        last_action: the previous instruction's action (for a correction).
        chosen_objects: step index -> the objects the operator chose for its object.
        chosen_destinations: step index -> the destination the operator chose.
    """

    last_referents: list[str] = field(default_factory=list)
    last_action: str | None = None
    chosen_objects: dict[int, list[str]] = field(default_factory=dict)
    chosen_destinations: dict[int, str] = field(default_factory=dict)


def ground(frame: Frame, store: KnowledgeStore, context: PlanContext | None = None) -> Grounding:
    """Ground a parsed instruction on the store's scene graph.

    Args:
        frame: the parsed instruction (``frame.ok`` must be True).
        store: the knowledge store.
        context: referents and answers so far.

    Returns:
        A complete plan, or the first question that stands in its way.
    """
    context = context or PlanContext()
    vocab = store.vocabulary()
    snapshot = store.scene()
    view = SceneView(objects=snapshot.objects, index=snapshot)
    resolver = ReferenceResolver(store, vocab, view)
    out = Grounding(candidates=resolver.candidates)  # filled as references are resolved
    out.explanation.extend(f"read '{w}' as '{r}' (spelling)" for w, r in frame.corrections)
    refusal = check_frame(frame, view, vocab)
    if refusal is not None:
        out.question = refusal
        return out
    robot = _robot(frame, store, vocab)
    if isinstance(robot, Question):
        out.question = robot
        return out
    robot_name, robot_type = robot
    out.explanation.append(f"actor: {robot_name} ({robot_type})")
    previous: list[str] = list(context.last_referents)
    # the objects of the steps since the verb last changed: "them" in "pick the red nut and
    # the green nut and put them in the box" is both nuts, though each nut is a step
    group: list[str] = list(context.last_referents)
    group_action: str | None = None
    resolver.mentioned = list(context.last_referents)
    for index, step in enumerate(frame.steps):
        term = step.action or context.last_action or "pick"
        if step.destination is not None and step.destination.object.pronoun == "me":
            # "bring me the nut": the cell hands parts over in its output bin, where the
            # pick skill puts them
            out.explanation.append(f"step {index + 1}: to you -> pick into the output bin, "
                                   "where the cell hands parts over")
            step = replace(step, action="pick", destination=None)
            term = "pick"
        # "them" after a step of one object: the objects of the steps before it with that
        # verb; after a step of several ("pick the screw, then the nuts and put them …"), those
        them = step.object is not None and step.object.pronoun == "them" and len(previous) < 2
        targets = _targets(step, index, frame, resolver, context, group if them else previous,
                           out)
        if targets is None:
            return out
        destination = None
        relation = None
        if step.destination is None and term in vocab.lexicon.placing and index not in \
                context.chosen_destinations:
            out.question = _where_question(targets, view, vocab, index)
            return out
        if step.destination is None and index in context.chosen_destinations:
            step = replace(step, destination=Relation("to", NounPhrase()))
        if step.destination is not None:
            # the skill places in the robot's frame: the operator's left is the robot's right
            relation = geometry.robot_relation(step.destination.relation,
                                               step.destination.frame)
            dest = _destination(step, index, resolver, context, previous, out,
                                others=[t.name for t in targets])
            if dest is None:
                return out
            destination = dest
        gone = [t.name for t in targets if term == "pick" and t.name in view.removed]
        if gone:
            out.question = Question(
                kind="ambiguous", step=index, subject=gone[0], status="no_match",
                text=f"{', '.join(gone)} will not be on the table any more: an earlier step "
                     "takes it away.")
            return out
        for target in targets:
            if target.type == UNKNOWN_TYPE:
                out.question = unknown_object_question(target, vocab, index)
                return out
            if destination is not None and destination.name == target.name:
                out.question = Question(
                    kind="ambiguous", step=index, subject=target.name, status="refused",
                    text=f"I cannot put {target.name} {relation} itself.")
                return out
            choice = choose_action(store, vocab, term=term, robot_type=robot_type,
                                   object_type=target.type,
                                   destination_type=destination.type if destination else None,
                                   step=index, subject=target.name,
                                   object_types=vocab.entailed_types(target), target=target)
            out.explanation.append(choice.explanation)
            if choice.action is None:
                out.question = choice.question
                if choice.question is not None and destination is not None:
                    out.question = replace(choice.question, context={
                        **choice.question.context, "destination": destination.name})
                return out
            out.steps.append(PlannedStep(
                action=term, actor=robot_name, target=target,
                action_individual=choice.action.name, skill=choice.action.skill,
                parameters=_parameters(store, vocab, choice.action.name, term, robot_type,
                                       target.type),
                destination=destination, relation=relation,
            ))
            _apply_effect(view, term, target, destination, relation, vocab)
        previous = [t.name for t in targets]
        group = group + previous if term == group_action else list(previous)
        group_action = term
        resolver.mentioned.extend(previous)
        if destination is not None:
            resolver.mentioned.append(destination.name)
    out.steps = _pick_before_each_place(out.steps)
    _mark_holding(out.steps)
    return out


def check_frame(frame: Frame, view: SceneView, vocab: Vocabulary) -> Question | None:
    """What makes a frame impossible to act on before any reference is resolved: a word
    that is not understood, a referent that is no object (the robot, the operator, the
    table), a quantity that makes no sense, a destination the place skill cannot reach.

    Returns:
        The refusal (a question with status ``unknown_concept`` or ``refused``), or None.
    """
    unknown = unknown_words_question(frame)
    if unknown is not None:
        return unknown
    wrong = problems(frame)  # the parser's own check, made again: a slip never reaches a skill
    if wrong:
        return Question(kind=AMBIGUOUS, status="refused", subject=frame.instruction,
                        text=f"I will not act on '{frame.instruction}': {wrong[0]}.")

    def physical() -> int:  # counted only for a number asked for: a pass over the scene
        return sum(1 for o in view.objects.values() if vocab.is_a(o.type, "PhysicalObject"))

    for index, step in enumerate(frame.steps):
        np = step.object
        if np is not None and np.pronoun in _REFERENT_WORDS:
            return Question(
                kind=AMBIGUOUS, step=index, subject=np.pronoun, status="refused",
                text=f"I cannot {step.action or 'pick'} {_REFERENT_WORDS[np.pronoun]}: "
                     "I only handle the parts and containers on the table.")
        for phrase in _phrases_of(np):
            q = phrase.quantity
            if isinstance(q, int) and q == 0:
                return Question(kind=AMBIGUOUS, step=index, status="refused",
                                subject=str(q), text="You asked for no object at all (0), "
                                "so there is nothing to do.")
            if isinstance(q, int) and q > 1 and q > max(count := physical(), 1):
                return Question(kind=AMBIGUOUS, step=index, status="refused",
                                subject=str(q), text=f"You asked for {q} objects, but the "
                                f"cell holds only {count} object{'' if count == 1 else 's'} "
                                "in all.")
        dest = step.destination
        if dest is not None and dest.object.pronoun in ("you", "table"):
            return Question(
                kind=AMBIGUOUS, step=index, subject=dest.object.pronoun, status="refused",
                text=f"I cannot put anything {dest.relation.replace('_', ' ')} "
                     f"{_REFERENT_WORDS[dest.object.pronoun]}: name a container or an object "
                     "to put it in, on or next to.")
        if dest is not None and dest.relation not in PLACEABLE:
            return Question(
                kind=AMBIGUOUS, step=index, subject=dest.relation, status="refused",
                text=f"I cannot put things {dest.relation.replace('_', ' ')} objects; I can "
                     "put them in, on, next to, left or right of, behind or in front of one.")
        if dest is not None and isinstance(dest.object.quantity, int) \
                and dest.object.quantity > 1:
            # "in the two boxes", "in both boxes": a place has one destination
            said = describe_phrase(dest.object, vocab)
            return Question(
                kind=AMBIGUOUS, step=index, subject=said, status="refused",
                text=f"I can put things {dest.relation.replace('_', ' ')} only one object at "
                     f"a time, not {dest.object.quantity}: say which {said} you mean.",
                context={"role": "destination"})
    return None


def unknown_words_question(frame: Frame) -> Question | None:
    """The question about the words of ``frame`` that are not understood (other than nouns
    its phrases rest on, which grounding asks about with the scene), or None."""
    nouns = {np.noun for np in _phrases(frame) if np.type is None and np.noun}
    words = [w for w in frame.unknown if w not in nouns]
    if not words:
        return None
    hints = [f"did you mean '{frame.suggestions[w]}'? ('{w}' is another word)"
             for w in words if w in frame.suggestions]
    said = "', '".join(words)
    return Question(
        kind=UNKNOWN_WORD, status="unknown_concept", subject=words[0],
        text=f"I do not understand '{said}' in '{frame.instruction}', so I will not act "
             "on it" + (f"; {'; '.join(hints)}" if hints else "") + ". Say it with words "
             "I know, or teach me the word first.")


def _phrases_of(np: NounPhrase | None) -> list[NounPhrase]:
    """``np`` and every phrase inside it (anchors, second anchors, negated relations)."""
    out: list[NounPhrase] = []
    stack = [np] if np is not None else []
    while stack:
        cur = stack.pop()
        out.append(cur)
        relations = list(cur.all_relations())
        negated = (cur.negated or {}).get("relation")
        if isinstance(negated, Relation):
            relations.append(negated)
        for rel in relations:
            stack.append(rel.object)
            if rel.second is not None:
                stack.append(rel.second)
        if cur.proximity is not None:
            stack.append(cur.proximity.object)
    return out


def _phrases(frame: Frame) -> list[NounPhrase]:
    out: list[NounPhrase] = []
    for step in frame.steps:
        out.extend(_phrases_of(step.object))
        if step.destination is not None:
            out.extend(_phrases_of(step.destination.object))
            if step.destination.second is not None:
                out.extend(_phrases_of(step.destination.second))
    return out


def _where_question(targets: Sequence[SceneObject], view: SceneView, vocab: Vocabulary,
                    step: int) -> Question:
    """A place step that names no destination: where to, among the containers."""
    containers = [o for o in view.visible(sorted(view.objects))
                  if vocab.is_a(o.type, "Container") and o.name not in {t.name for t in targets}]
    names = ", ".join(t.name for t in targets)
    return Question(
        kind="ambiguous", step=step, subject=names,
        text=f"Where shall I put {names}? "
             + ("Name a container: " + ", ".join(o.name for o in containers) + "."
                if containers else
                f"I see no container to put {'it' if len(targets) == 1 else 'them'} in."),
        proposals=tuple(Proposal(answer=o.name, targets=(o.name,),
                                 reason=describe_object(o, vocab)) for o in containers),
        context={"role": "destination"})


def _robot(frame: Frame, store: KnowledgeStore, vocab: Vocabulary
           ) -> tuple[str, str] | Question:
    robots = store.robots()
    if frame.actor is not None:
        fitting = {n: c for n, c in robots.items() if vocab.is_a(c, frame.actor)}
    else:
        fitting = robots
    if not fitting:
        who = frame.actor or "robot"
        return Question(kind="no_robot", status="refused",
                        text=f"There is no {who} in this cell"
                             + (f" (robots here: {', '.join(sorted(robots))})." if robots else "."))
    if len(fitting) > 1:
        return Question(kind="ambiguous", text="Which robot do you mean? "
                        + ", ".join(sorted(fitting)),
                        proposals=tuple(Proposal(answer=n, reason=c)
                                        for n, c in sorted(fitting.items())))
    name = sorted(fitting)[0]
    return name, fitting[name]


def _targets(step: Step, index: int, frame: Frame, resolver: ReferenceResolver,
             context: PlanContext, previous: Sequence[str], out: Grounding
             ) -> list[SceneObject] | None:
    chosen = context.chosen_objects.get(index)
    if chosen is not None:
        objects = resolver.view.known(chosen)
        if len(objects) < len(chosen):  # the scene changed after the answer: ask again
            out.question = _gone_since_chosen(chosen, objects, index)
            return None
        out.explanation.append(f"step {index + 1}: {', '.join(chosen)} (chosen by the operator)")
        return objects
    np = step.object or NounPhrase(pronoun="it")
    if frame.correction:
        resolved = resolver.resolve_correction(np, previous, step=index)
    else:
        resolved = resolver.resolve(np, referents=previous, step=index)
    return _take(resolved, out)


def _destination(step: Step, index: int, resolver: ReferenceResolver, context: PlanContext,
                 previous: Sequence[str], out: Grounding, others: Sequence[str] = ()
                 ) -> SceneObject | None:
    assert step.destination is not None
    chosen = context.chosen_destinations.get(index)
    if chosen is not None:
        found = resolver.view.visible([chosen])
        if not found:
            out.question = _gone_since_chosen([chosen], found, index)
            return None
        out.explanation.append(f"destination: {chosen} (chosen by the operator)")
        return found[0]
    np = replace(step.destination.object, quantity=1)
    resolved = resolver.resolve(np, referents=previous, step=index, anchor=True,
                                others=others)
    if resolved.question is not None:
        resolved.question = replace(resolved.question, context={"role": "destination"})
    objects = _take(resolved, out)
    return objects[0] if objects else None


def _gone_since_chosen(chosen: Sequence[str], found: Sequence[SceneObject], step: int
                       ) -> Question:
    """The operator chose objects that the scene no longer holds (it changed after the
    answer): nothing is acted on, neither those nor the rest of the choice."""
    names = {o.name for o in found}
    gone = [n for n in chosen if n not in names]
    return Question(kind="ambiguous", step=step, subject=gone[0], status="no_match",
                    text=f"{', '.join(gone)} {'is' if len(gone) == 1 else 'are'} no longer in "
                         "the scene (it changed after you chose); say again what you mean.")


def _take(resolved: Resolved, out: Grounding) -> list[SceneObject] | None:
    out.explanation.extend(resolved.explanation)
    if resolved.question is not None:
        out.question = resolved.question
        return None
    return resolved.objects


def _parameters(store: KnowledgeStore, vocab: Vocabulary, action: str, term: str,
                robot_type: str, object_type: str) -> dict[str, float | int | str]:
    """The parameters of a step's action individual. A place picks the object first when the
    robot does not hold it: the grasp parameters of the object's own pick action lie under
    the place action's (which win where both give one)."""
    params = store.action_parameters(action)
    if term == "pick":
        return params
    pick = choose_action(store, vocab, term="pick", robot_type=robot_type,
                         object_type=object_type).action
    if pick is None:
        return params
    base = {k: v for k, v in store.action_parameters(pick.name).items()
            if k != "demonstration"}
    return {**base, **params}


def _apply_effect(view: SceneView, term: str, target: SceneObject,
                  destination: SceneObject | None, relation: str | None,
                  vocab: Vocabulary) -> None:
    """What the plan expects a step to change, for the steps after it: a picked object is
    gone; a placed one lies in, on or beside its destination, as the relation says."""
    if term == "pick":
        view.removed.add(target.name)
    elif destination is not None:
        if relation in (None, "to"):  # as the place skill reads it: into a container, or beside
            relation = "in" if vocab.is_a(destination.type, "Container") else "next_to"
        view.removed.discard(target.name)
        view.moved[target.name] = replace(
            target, position=geometry.placed_position(target, destination, relation))


def _pick_before_each_place(steps: list[PlannedStep]) -> list[PlannedStep]:
    """Picks of several parts followed by their places ("pick the nuts and put them in the
    box") in pairs, each pick just before its part's place: a pick that is not followed by its
    place takes the part to the output bin, and the gripper holds one part at a time. Picks
    whose part is not placed next keep their order, before the pairs."""
    out: list[PlannedStep] = []
    i = 0
    while i < len(steps):
        j = i
        while j < len(steps) and steps[j].action == "pick":
            j += 1
        k = j
        while k < len(steps) and steps[k].action != "pick":
            k += 1
        picks, rest = steps[i:j], steps[j:k]
        by_target = {p.target.name: p for p in picks}
        placed = [q.target.name for q in rest if q.target.name in by_target]
        if len(by_target) == len(picks) and len(set(placed)) == len(placed):
            out += [p for p in picks if p.target.name not in placed]
            for step in rest:
                if step.target.name in by_target:
                    out.append(by_target[step.target.name])
                out.append(step)
        else:
            out += picks + rest
        i = k
    return out


def _mark_holding(steps: list[PlannedStep]) -> None:
    """A pick whose object the next step places keeps it in the gripper."""
    for i, step in enumerate(steps[:-1]):
        nxt = steps[i + 1]
        if step.action == "pick" and nxt.action != "pick" and nxt.target.name == step.target.name:
            steps[i] = replace(step, keep_holding=True)


def unknown_object_question(obj: SceneObject, vocab: Vocabulary, step: int = 0) -> Question:
    """The paper's question about a new object: what was observed, and which types come close."""
    observed = [w for w in (obj.color, obj.size, obj.shape) if w]
    if obj.dimensions:
        observed.append("{:.0f} x {:.0f} x {:.0f} mm".format(*(d * 1000 for d in obj.dimensions)))
    x, y, z = obj.position
    text = (f"I see an object I do not know ({obj.name}): {', '.join(observed) or 'no details'}, "
            f"at ({x:.2f}, {y:.2f}, {z:.2f}). What is it? Answer with a known type, or "
            "'<name> is a <type>' for a new kind of thing.")
    return Question(kind=UNKNOWN_OBJECT, text=text, step=step, subject=obj.name,
                    status="unknown_concept",
                    proposals=tuple(similar_types(obj, vocab)),
                    context={"observed": describe_object(obj, vocab)})


def similar_types(obj: SceneObject, vocab: Vocabulary, limit: int = 4) -> list[Proposal]:
    """Known types an unknown object may be, ranked by what was measured of it (dimensions,
    shape, colour) against each type's has-structure and recognition signatures, with the
    reason and the strength of the evidence (``semmem.grounding.evidence``)."""
    return [Proposal(answer=e.type, score=round(1.0 - e.score, 3), reason=e.reason,
                     evidence=e.score)
            for e in rank_types(obj, vocab)[:limit]]
