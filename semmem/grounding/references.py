"""Resolving noun phrases to scene individuals.

The type closure and the attribute filters are one SPARQL query (``candidates.rq``) with bound
parameters; negation, spatial relations, superlatives and quantities then narrow the
candidates on the scene snapshot. When nothing fits, the closest objects are ranked with
reasons ("no green nut; nut_1 is a blue nut"); when a reference to one object fits several,
the question lists them and how they differ. Nothing is chosen on a guess.
"""

from __future__ import annotations

from collections.abc import Collection, Mapping, Sequence
from dataclasses import dataclass, field, replace
from operator import attrgetter
from typing import Any

from semmem.grounding import geometry
from semmem.grounding.evidence import type_evidence
from semmem.grounding.model import (
    AMBIGUOUS,
    CLOSEST_MATCH,
    QUANTITY,
    UNKNOWN_NOUN,
    Proposal,
    Question,
)
from semmem.language.frames import NounPhrase, Proximity, Relation
from semmem.language.morphology import plural as plural_of
from semmem.memory.snapshot import SceneSnapshot
from semmem.memory.store import KnowledgeStore
from semmem.memory.vocabulary import Vocabulary
from semmem.records import SceneObject

ATTRIBUTES = ("color", "size", "shape")
_SPEAKER = {"you": "me", "me": "you", "table": "the table"}
MAX_PROPOSAL_COST = 2.0
MAX_LISTED = 10  # candidates a question lists by name
ROW_GAP = 0.005  # metres: two objects closer than this along a row are level: asked about
_ORDINAL_WORDS = ("first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth",
                  "ninth", "tenth")


@dataclass
class SceneView:
    """The scene as grounding sees it: the snapshot, with the expected effects of the plan's
    earlier steps (objects taken away, objects moved). ``index``: the snapshot the objects
    come from, whose indexes answer candidate queries (None: the store's current one)."""

    objects: Mapping[str, SceneObject]
    removed: set[str] = field(default_factory=set)
    moved: dict[str, SceneObject] = field(default_factory=dict)
    index: SceneSnapshot | None = None

    def get(self, name: str) -> SceneObject | None:
        if name in self.removed:
            return None
        return self.moved.get(name) or self.objects.get(name)

    def known(self, names: Sequence[str]) -> list[SceneObject]:
        """The named objects, also those the plan took away (held, or in the bin)."""
        out = []
        for n in names:
            obj = self.moved.get(n) or self.objects.get(n)
            if obj is not None:
                out.append(obj)
        return out

    def visible(self, names: Sequence[str]) -> list[SceneObject]:
        if not self.removed and not self.moved:  # the plan changed nothing yet
            objects = self.objects
            return [objects[n] for n in names if n in objects]
        out = []
        for n in names:
            obj = self.get(n)
            if obj is not None:
                out.append(obj)
        return out


@dataclass
class Resolved:
    """The outcome of resolving one noun phrase: objects, or a question."""

    objects: list[SceneObject] = field(default_factory=list)
    question: Question | None = None
    explanation: list[str] = field(default_factory=list)


class ReferenceResolver:
    """Resolves noun phrases against one cell's scene graph.

    Args:
        store: the knowledge store (queries run there).
        vocab: the prior knowledge.
        view: the scene snapshot with the plan's expected effects.
    """

    def __init__(self, store: KnowledgeStore, vocab: Vocabulary, view: SceneView) -> None:
        self.store = store
        self.vocab = vocab
        self.view = view
        #: the objects mentioned so far, oldest first: the previous instruction's, then this
        #: plan's objects and destinations ("the same box" is the last box among them)
        self.mentioned: list[str] = []
        #: the objects that fitted a reference's type and attributes, in the order found
        self.candidates: list[str] = []

    def _containers(self) -> list[SceneObject]:
        """The containers of the scene as the plan has it (a part in one is not on the
        table)."""
        objects = self.view.visible(list(self.view.objects))
        kinds = {o.type for o in objects}
        boxes = {k for k in kinds if self.vocab.is_a(k, "Container")}
        return [o for o in objects if o.type in boxes]

    # ------------------------------------------------------------------ public
    def resolve(self, np: NounPhrase, *, referents: Sequence[str] = (), step: int = 0,
                want_one: bool | None = None, anchor: bool = False,
                others: Sequence[str] = ()) -> Resolved:
        """Resolve ``np`` to scene objects.

        Args:
            np: the noun phrase.
            referents: what a pronoun refers to (the previous step's or instruction's objects).
            step: the step index, for questions.
            want_one: force a reference to exactly one object (destinations, anchors: False
                lets an anchor match several).
            anchor: ``np`` is what a relation or a destination is said of: "another nut"
                there is another than the object placed or related, which the relation
                ensures, so it needs nothing referred to before.
            others: the objects an "other" of ``np`` excludes when nothing was referred to
                before (a destination's: the objects placed).
        """
        phrase = describe_phrase(np, self.vocab)
        if is_demonstrative(np):
            return self._resolve_demonstrative(np, phrase, step)
        if np.pronoun == "same":
            return self._resolve_same(np, phrase, step)
        if np.pronoun is not None:
            return self._resolve_pronoun(np, referents, phrase, step)
        if (np.negated or {}).get("pronoun") and not referents and not anchor:
            return Resolved(question=Question(
                kind=AMBIGUOUS, step=step, subject=phrase, status="refused",
                text=f"'{phrase}': other than which? Nothing was mentioned before; name the one "
                     "you mean ('the red nut', 'the nut on the left')."))
        if np.type is None and np.noun:
            unknown = self._query("NewObject", NounPhrase())
            seen = (" I also see objects I do not know: " + "; ".join(
                f"{o.name} ({describe_object(o, self.vocab)})" for o in unknown) + "."
                    if unknown else "")
            return Resolved(question=Question(
                kind=UNKNOWN_NOUN, step=step, subject=np.noun, status="unknown_concept",
                text=f"I do not know what a '{np.noun}' is. Answer with the type it is another "
                     f"word for (e.g. 'nut'), or say what kind of thing it is: "
                     f"'a {np.noun} is a part'.{seen}",
            ))
        type_name, found, explanation = self._words(np, phrase)
        found = self._apply_negation(np, found, explanation, referents or others)
        negated_relation = (np.negated or {}).get("relation")
        anchored: set[str] = set()  # the anchors of the phrase's relations: never its object
        if isinstance(negated_relation, Relation):
            related = self._related(negated_relation, found, referents, step, explanation)
            if isinstance(related, Resolved):
                return related
            # an anchor is not in relation to itself, and is not what "not next to it" means
            fitting, anchors = related
            anchored.update(a.name for a in anchors)
            found = [o for o in found if o not in fitting and o not in anchors]
            explanation.append(f"not {negated_relation.relation.replace('_', ' ')}: "
                               f"{_names(found) or 'none'}")
        for relation in np.all_relations():
            related = self._related(relation, found, referents, step, explanation)
            if isinstance(related, Resolved):
                return related
            found, anchors = related
            anchored.update(a.name for a in anchors)
        if found and np.proximity is not None:
            return self._proximity(np, np.proximity, found, referents, phrase, step,
                                   explanation)
        if not found:
            return self._closest(np, type_name, phrase, step, explanation, leave_out=anchored)
        if np.ordinal is not None:
            return self._ordinal(np, found, phrase, step, explanation)
        return self._choose(np, found, phrase, step, explanation, want_one)

    def _related(self, relation: Relation, found: list[SceneObject], referents: Sequence[str],
                 step: int, explanation: list[str]
                 ) -> tuple[list[SceneObject], list[SceneObject]] | Resolved:
        """The objects of ``found`` that stand in ``relation``, and the anchor objects it was
        taken to (none for the table, the robot and the operator); or a question/refusal
        when its anchor cannot be resolved."""
        words = relation.relation.replace("_", " ")
        anchor_np = relation.object
        if anchor_np.pronoun == "table":
            if relation.relation not in ("on", "in"):
                return Resolved(question=Question(
                    kind=AMBIGUOUS, step=step, subject="table", status="refused",
                    text=f"Nothing I can reach is {words} the table: the table is the work "
                         "surface everything lies on."), explanation=explanation)
            boxes = self._containers() if found else []
            kept = [o for o in found if geometry.on_table(o, boxes)]
            explanation.append(f"on the table: {_names(kept) or 'none'}")
            return kept, []
        if anchor_np.pronoun in ("me", "you") and relation.relation == "next_to":
            who = "me" if anchor_np.pronoun == "you" else "you"
            return Resolved(question=Question(
                kind=AMBIGUOUS, step=step, subject=anchor_np.pronoun, status="refused",
                text=f"I cannot tell what is near {who}: everything on the table is within "
                     f"reach. Say 'the nut closest to {who}' or name an object it is next to."),
                explanation=explanation)
        if anchor_np.pronoun in ("me", "you") and relation.relation not in (
                "between", "above", "under"):
            kept = [o for o in found if geometry.side_of_table(
                relation.relation, o, anchor_np.pronoun)]
            explanation.append(f"{words} {anchor_np.pronoun}: {_names(kept) or 'none'}")
            return kept, []
        if anchor_np.pronoun in ("me", "you"):
            return Resolved(question=Question(
                kind=AMBIGUOUS, step=step, subject=anchor_np.pronoun, status="refused",
                text=f"I cannot tell what is {self._relation_words(relation)}: name "
                     + ("two objects." if relation.relation == "between" else "an object.")),
                explanation=explanation)
        anchor = self.resolve(anchor_np, referents=referents, step=step, want_one=False,
                              anchor=True)
        if anchor.question is not None:
            return _about_anchor(anchor)
        explanation.extend(anchor.explanation)
        if relation.relation == "between":
            return self._between(relation, found, anchor.objects, referents, step, explanation)
        kept = [o for o in found if any(
            geometry.holds(relation.relation, o, a, relation.frame) for a in anchor.objects)]
        explanation.append(f"{words} {_names(anchor.objects)}: {_names(kept) or 'none'} of "
                           f"{_names(found) or 'none'}")
        return kept, list(anchor.objects)

    def _between(self, relation: Relation, found: list[SceneObject],
                 first: list[SceneObject], referents: Sequence[str], step: int,
                 explanation: list[str]
                 ) -> tuple[list[SceneObject], list[SceneObject]] | Resolved:
        anchors = list(first)
        if relation.second is not None:
            other = self.resolve(relation.second, referents=referents, step=step,
                                 want_one=False, anchor=True)
            if other.question is not None:
                return _about_anchor(other)
            explanation.extend(other.explanation)
            pairs = [(b, c) for b in first for c in other.objects]
            anchors += other.objects
        else:  # "between the two nuts"
            pairs = [(b, c) for i, b in enumerate(first) for c in first[i + 1:]]
        kept = [o for o in found if any(geometry.between(o, b, c) for b, c in pairs)]
        explanation.append(f"between {', '.join(f'{b.name} and {c.name}' for b, c in pairs)}: "
                           f"{_names(kept) or 'none'}")
        return kept, anchors

    def _words(self, np: NounPhrase, phrase: str
               ) -> tuple[str, list[SceneObject], list[str]]:
        """What fits the type and attributes of ``np`` (its colours among them): the type
        asked for, the candidates, and the explanation's first line."""
        type_name = np.type or "PhysicalObject"
        found = self._query(type_name, np)
        if np.colors:
            found = [o for o in found if o.color in np.colors]
        self.candidates.extend(o.name for o in found)
        return type_name, found, [f"'{phrase}' -> {type_name}{_attribute_words(np)}: "
                                  f"candidates {_names(found) or 'none'}"]

    def _proximity(self, np: NounPhrase, proximity: Proximity, found: list[SceneObject],
                   referents: Sequence[str], phrase: str, step: int,
                   explanation: list[str]) -> Resolved:
        """ "the nut closest to you", "the second furthest from the box": what fits, ranked by
        distance in the table plane from the anchor (the robot's base, the operator across the
        table, or the nearest of the anchor's objects); asked when two are level there."""
        target = proximity.object
        points: list[tuple[float, float]]
        if target.pronoun == "you":
            points, where = [geometry.ROBOT_XY], "me (the robot)"
        elif target.pronoun == "me":
            points, where = [geometry.OPERATOR_XY], "you (across the table)"
        elif target.pronoun == "table":
            return Resolved(question=Question(
                kind=AMBIGUOUS, step=step, subject="table", status="refused",
                text="Everything lies on the table: closest to which part of it? Name an object "
                     "or say 'closest to you'."), explanation=explanation)
        else:
            anchors = self.resolve(target, referents=referents, step=step, want_one=False,
                                   anchor=True)
            if anchors.question is not None:
                return _about_anchor(anchors)
            explanation.extend(anchors.explanation)
            taken = {a.name for a in anchors.objects}
            found = [o for o in found if o.name not in taken]
            points = [(a.position[0], a.position[1]) for a in anchors.objects]
            where = _names(anchors.objects)
            if not found:
                return self._closest(np, np.type or "PhysicalObject", phrase, step,
                                     explanation)
        nearest = proximity.relation == "nearest"

        def distance(obj: SceneObject) -> float:
            return min(geometry.plane_distance(obj, xy) for xy in points)

        row = sorted(found, key=lambda o: (distance(o) if nearest else -distance(o),
                                           _natural(o.name)))
        words = "closest to" if nearest else "furthest from"
        rank = proximity.rank
        if rank > len(row):
            return Resolved(question=Question(
                kind=CLOSEST_MATCH, step=step, subject=phrase, status="no_match",
                text=f"There is no {_ordinal_word(rank)} {self._noun(np)} {words} {where}: only "
                     f"{len(row)} fit ({_names(row)})."), explanation=explanation)
        chosen = row[rank - 1]
        level = [o for o in row if o is not chosen
                 and abs(distance(o) - distance(chosen)) < ROW_GAP]
        explanation.append(f"{'' if rank == 1 else _ordinal_word(rank) + ' '}{words} {where}: "
                           + ", ".join(f"{o.name} {distance(o):.2f} m" for o in row[:MAX_LISTED])
                           + f" -> {chosen.name}")
        if level:
            return self._ambiguous(np, [chosen, *level], phrase, step, explanation)
        return Resolved(objects=[chosen], explanation=explanation)

    def _resolve_demonstrative(self, np: NounPhrase, phrase: str, step: int) -> Resolved:
        """ "this nut", "that one", "these three screws": semmem sees no pointing gesture, so
        a demonstrative is taken only when exactly the objects it asks for fit its words (a
        single salient object); otherwise the question lists what fits. It never refers to
        an earlier instruction."""
        words = replace(np, pronoun=None, quantity=1)
        type_name, found, explanation = self._words(words, phrase)
        explanation[-1] += " (I cannot see where you point)"
        if not found:
            return self._closest(words, type_name, describe_phrase(words, self.vocab), step,
                                 explanation)
        wanted = (np.quantity if isinstance(np.quantity, int)
                  else 1 if np.pronoun == "that one" else None)
        if wanted is not None and len(found) == wanted:
            explanation.append(f"'{phrase}': {_names(found)}, the only "
                               f"{self._noun(np, plural=wanted > 1)} that fit")
            return Resolved(objects=found, explanation=explanation)
        shown = found[:MAX_LISTED]
        differing = _differing(found)
        proposals = [self._proposal(o, differing) for o in shown] if wanted == 1 else []
        if wanted is None:
            proposals.insert(0, Proposal(answer="all", targets=tuple(o.name for o in found),
                                         reason=f"all {len(found)} that fit"))
        count = "which one" if wanted == 1 else (
            f"which {wanted}" if wanted is not None else "which ones")
        return Resolved(question=Question(
            kind=AMBIGUOUS, step=step, subject=phrase,
            text=f"I cannot see where you point: {count} do you mean by '{phrase}'? "
                 f"{len(found)} fit: {_names(shown)}"
                 + (f" and {len(found) - len(shown)} more" if len(found) > len(shown) else "")
                 + ".",
            proposals=tuple(proposals)), explanation=explanation)

    def _resolve_same(self, np: NounPhrase, phrase: str, step: int) -> Resolved:
        """ "the same box": the last object mentioned (this instruction's, then the previous
        one's) that fits the phrase's words."""
        words = replace(np, pronoun=None, quantity=1)
        type_name = np.type or "PhysicalObject"
        fitting = {o.name for o in self._query(type_name, words)}
        for name in reversed(self.mentioned):
            if name in fitting:
                return Resolved(objects=self.view.known([name]),
                                explanation=[f"'{phrase}' -> {name} (mentioned before)"])
        return Resolved(question=Question(
            kind=AMBIGUOUS, step=step, subject=phrase, status="no_match",
            text=f"The same {self._noun(np)} as what? No {self._noun(np)} was mentioned before; "
                 "name the one you mean."))

    def _ordinal(self, np: NounPhrase, found: list[SceneObject], phrase: str, step: int,
                 explanation: list[str]) -> Resolved:
        """ "the second nut from the left": the row of what fits, counted from one side;
        asked when the side is not said or two objects are level at that place."""
        ordinal = np.ordinal
        assert ordinal is not None
        if ordinal.side is None:
            return Resolved(question=Question(
                kind=AMBIGUOUS, step=step, subject=phrase,
                text=f"Counted from where? Say 'the {_ordinal_word(ordinal.rank)} "
                     f"{self._noun(np)} from the left' (or right, front, back, top, bottom).",
                proposals=tuple(self._proposal(o, _differing(found))
                                for o in found[:MAX_LISTED])), explanation=explanation)
        row = sorted(found, key=lambda o: -geometry.row_key(o, ordinal.side or "", ordinal.frame))
        if ordinal.rank > len(row):
            return Resolved(question=Question(
                kind=CLOSEST_MATCH, step=step, subject=phrase, status="no_match",
                text=f"There is no {_ordinal_word(ordinal.rank)} {self._noun(np)} from the "
                     f"{ordinal.side}: only {len(row)} fit ({_names(row)})."),
                explanation=explanation)
        chosen = row[ordinal.rank - 1]
        value = geometry.row_key(chosen, ordinal.side, ordinal.frame)
        level = [o for o in row if o is not chosen
                 and abs(geometry.row_key(o, ordinal.side, ordinal.frame) - value) < ROW_GAP]
        explanation.append(f"{_ordinal_word(ordinal.rank)} from the {ordinal.side}: "
                           f"{_names(row)} -> {chosen.name}")
        if level:
            return self._ambiguous(np, [chosen, *level], phrase, step, explanation)
        return Resolved(objects=[chosen], explanation=explanation)

    # ------------------------------------------------------------------ steps
    def _query(self, type_name: str, np: NounPhrase) -> list[SceneObject]:
        # the answer of candidates.rq, from the snapshot's indexes, in natural order; with
        # the objects only the reasoner entails to be of the type (inferred subclasses,
        # defined classes) from the snapshot's index of entailed types
        index = self.view.index or self.store.scene()
        if self.vocab.hides_members(type_name):
            names = index.entailed_candidates(self.vocab, type_name, np.color, np.size,
                                              np.shape)
        else:
            names = index.candidates(self.vocab, type_name, np.color, np.size, np.shape)
        objects = self.view.visible(names)
        if type_name == "PhysicalObject":  # "the green one": parts and containers, not robots
            objects = [o for o in objects if self.vocab.is_a(o.type, "PhysicalObject")]
        return objects

    def _apply_negation(self, np: NounPhrase, found: list[SceneObject],
                        explanation: list[str], referents: Sequence[str] = ()
                        ) -> list[SceneObject]:
        """Drop what "not blue", "not a nut", "the other one", "not the biggest" exclude."""
        if not np.negated:
            return found
        kept = list(found)
        for key, value in np.negated.items():
            if key == "pronoun":  # "the other nut", "another screw": not the one meant before
                kept = [o for o in kept if o.name not in referents]
            elif key == "type":
                kept = [o for o in kept if value not in self.vocab.entailed_types(o)]
            elif key == "types":
                kept = [o for o in kept
                        if not any(t in self.vocab.entailed_types(o) for t in value)]
            elif key == "colors":
                kept = [o for o in kept if o.color not in value]
            elif key == "relation":
                continue  # resolved with its anchor, in resolve
            elif key == "superlative":
                volumes = list(map(geometry.volume, kept))  # numbers: no tuple per object
                sizes = [m for m in volumes if m is not None]
                if sizes:
                    best = max(sizes) if value == "biggest" else min(sizes)
                    kept = [o for m, o in zip(volumes, kept, strict=True)
                            if m is None or abs(m - best) > 0.05 * best]
            else:
                kept = [o for o in kept if getattr(o, key, None) != value]
        words = self._negation_words(np.negated)
        if words:  # a negated relation alone is explained where it is resolved
            explanation.append(f"{words}: {_names(kept) or 'none'}")
        return kept

    def _negated_held(self, np: NounPhrase, obj: SceneObject) -> list[str]:
        """What ``obj`` is of what ``np`` says it must not be: "is red", "is a nut"."""
        held = []
        for key, value in (np.negated or {}).items():
            if key in ATTRIBUTES and getattr(obj, key) == value:
                held.append(f"is {value}")
            elif key == "colors" and obj.color in value:
                held.append(f"is {obj.color}")
            elif key in ("type", "types"):
                types = [value] if isinstance(value, str) else value
                entailed = self.vocab.entailed_types(obj)
                held.extend(f"is a {self.vocab.labels.get(k, k)}" for k in types
                            if k in entailed)
        return held

    def _negation_words(self, negated: Mapping[str, Any]) -> str:
        """ "not red or blue, not a nut, not that one" (a negated relation left out)."""
        words = []
        for key, value in negated.items():
            if key == "relation":
                continue
            values = [value] if isinstance(value, str) else list(value)
            if key in ("type", "types"):
                values = [f"a {self.vocab.labels.get(v, v)}" for v in values]
            words.append("not " + " or ".join(values))
        return ", ".join(words)

    def _relation_words(self, relation: Relation) -> str:
        """ "next to the box", "between the red screw and the tray", "left of me"."""
        anchor = self._anchor_words(relation.object)
        if relation.second is not None:
            return f"between {anchor} and {self._anchor_words(relation.second)}"
        return f"{relation.relation.replace('_', ' ')} {anchor}"

    def _anchor_words(self, np: NounPhrase) -> str:
        # the robot speaks: the operator's "you" is "me", their "me" is "you"
        if np.pronoun in _SPEAKER:
            return _SPEAKER[np.pronoun]
        phrase = describe_phrase(np, self.vocab)
        return phrase if np.pronoun is not None else f"the {phrase}"

    def _in_full(self, np: NounPhrase, phrase: str) -> str:
        """The phrase with what it says of relations and negations, for "I see no …":
        "nut next to the box", "screw that is not red", "nut not in the box"."""
        parts = [phrase, *map(self._relation_words, np.all_relations())]
        negated = np.negated or {}
        relation = negated.get("relation")
        if isinstance(relation, Relation):
            parts.append("not " + self._relation_words(relation))
        said = self._negation_words({k: v for k, v in negated.items() if k != "pronoun"})
        if said:
            parts.append("that is " + said)
        return " ".join(parts)

    def _resolve_pronoun(self, np: NounPhrase, referents: Sequence[str], phrase: str,
                         step: int) -> Resolved:
        referred = self.view.known(referents)
        if not referred:
            return Resolved(question=Question(
                kind=AMBIGUOUS, step=step, subject=np.pronoun, status="no_match",
                text=f"What does '{np.pronoun}' refer to? Nothing I can see was mentioned "
                     "before."))
        return Resolved(objects=referred,
                        explanation=[f"'{phrase}' -> {_names(referred)} (mentioned before)"])

    def resolve_correction(self, np: NounPhrase, referents: Sequence[str], step: int = 0
                           ) -> Resolved:
        """"not that one, the red one": another object like the one referred to before.

        The phrase keeps the type of the previous referent unless it names one; "not that
        one" excludes the previous referent before anything is chosen or asked, so that a
        question never offers it again.
        """
        referred = self.view.visible(referents)
        type_name = np.type or (referred[0].type if referred else None)
        return self.resolve(replace(np, type=type_name, pronoun=None), referents=referents,
                            step=step)

    def _choose(self, np: NounPhrase, found: list[SceneObject], phrase: str, step: int,
                explanation: list[str], want_one: bool | None) -> Resolved:
        if np.superlative is not None:
            volumes = list(map(geometry.volume, found))  # numbers: no tuple per object
            if None in volumes:
                unknown = [o for m, o in zip(volumes, found, strict=True) if m is None]
                return Resolved(question=Question(
                    kind=AMBIGUOUS, step=step, subject=phrase,
                    text=f"Which is the {np.superlative} {self._noun(np)}? I do not know the "
                         f"size of {_names(unknown)}.",
                    proposals=tuple(self._proposal(o, _differing(found))
                                    for o in found[:MAX_LISTED])),
                    explanation=explanation)
            known = [m for m in volumes if m is not None]
            best = max(known) if np.superlative == "biggest" else min(known)
            top = [o for m, o in zip(volumes, found, strict=True)
                   if m is not None and abs(m - best) <= 0.05 * best]
            explanation.append(f"{np.superlative}: {_names(top)}")
            found = top
            if len(found) > 1:
                return self._ambiguous(np, found, phrase, step, explanation)
        quantity = np.quantity
        if want_one is False:  # an anchor: any of what fits, but as many as a number says
            if isinstance(quantity, int) and quantity > 1 and len(found) != quantity:
                return self._anchor_count(np, quantity, found, phrase, step, explanation)
            return Resolved(objects=found, explanation=explanation)
        if quantity == "all":
            explanation.append(f"all: {_names(found)}")
            return Resolved(objects=found, explanation=explanation)
        wanted = 1 if quantity is None else int(quantity)
        if len(found) == wanted:
            return Resolved(objects=found, explanation=explanation)
        if wanted == 1:
            return self._ambiguous(np, found, phrase, step, explanation)
        if len(found) > wanted and np.definite:
            # "the two nuts", "both nuts", "all three nuts": particular ones, not any
            return Resolved(question=Question(
                kind=QUANTITY, step=step, subject=phrase,
                text=f"Which {wanted} {self._noun(np, plural=True)} do you mean? {len(found)} "
                     f"fit: {_listed(found)}. Say the instruction again naming the ones you "
                     "mean."),
                explanation=explanation)
        if len(found) > wanted:
            chosen = sorted(found, key=_distance_to_robot)[:wanted]
            explanation.append(
                f"{wanted} of {len(found)}: {_names(chosen)} (nearest the robot first)")
            return Resolved(objects=chosen, explanation=explanation)
        return Resolved(question=Question(
            kind=QUANTITY, step=step, subject=phrase,
            text=f"You asked for {wanted} {self._noun(np, plural=True)}, but I see only "
                 f"{len(found)}: {_names(found)}. Shall I take "
                 f"{'it' if len(found) == 1 else 'them'}?",
            proposals=(Proposal(answer="yes", targets=tuple(o.name for o in found),
                                reason=f"the {len(found)} that fit"),)),
            explanation=explanation)

    def _anchor_count(self, np: NounPhrase, quantity: int, found: list[SceneObject],
                      phrase: str, step: int, explanation: list[str]) -> Resolved:
        """ "between the two boxes" with three boxes (or one): which are meant is a guess, so
        it is asked (the caller makes it a question about the anchor)."""
        seen = "only " if len(found) < quantity else ""
        explanation.append(f"'{phrase}': {len(found)} fit, not {quantity}")
        return Resolved(question=Question(
            kind=QUANTITY, step=step, subject=phrase,
            text=f"You said {quantity} {self._noun(np, plural=True)}, but I see {seen}"
                 f"{len(found)}: {_listed(found)}."), explanation=explanation)

    def _ambiguous(self, np: NounPhrase, found: list[SceneObject], phrase: str, step: int,
                   explanation: list[str]) -> Resolved:
        differing = _differing(found)
        shown = found[:MAX_LISTED]
        proposals = tuple(self._proposal(o, differing) for o in shown)
        listing = "; ".join(f"{p.answer} ({p.reason})" for p in proposals)
        more = f"; and {len(found) - len(shown)} more" if len(found) > len(shown) else ""
        return Resolved(question=Question(
            kind=AMBIGUOUS, step=step, subject=phrase,
            text=f"Which {self._noun(np)} do you mean? {len(found)} fit '{phrase}': "
                 f"{listing}{more}.",
            proposals=proposals), explanation=explanation)

    def _closest(self, np: NounPhrase, type_name: str, phrase: str, step: int,
                 explanation: list[str], leave_out: Collection[str] = ()) -> Resolved:
        ranked = self.closest(np, type_name, leave_out=leave_out)
        in_full = self._in_full(np, phrase)
        if not ranked:
            explanation.append(f"nothing fits '{phrase}' and nothing comes close")
            return Resolved(question=Question(
                kind=CLOSEST_MATCH, step=step, subject=phrase, status="no_match",
                text=f"I see no {in_full}, and nothing close to it."), explanation=explanation)
        best = ranked[0]
        explanation.append(f"no {in_full}; closest: "
                           + "; ".join(f"{p.answer} ({p.reason})" for p in ranked))
        return Resolved(question=Question(
            kind=CLOSEST_MATCH, step=step, subject=phrase,
            text=f"I see no {in_full}. The closest is {best.answer}: {best.reason}. "
                 "Do you mean it?",
            proposals=tuple(ranked), context={"type": type_name}), explanation=explanation)

    def closest(self, np: NounPhrase, type_name: str,
                leave_out: Collection[str] = ()) -> list[Proposal]:
        """Objects that come close to ``np``, ranked: each attribute that differs costs 1,
        each step through the type tree costs 1; at most ``MAX_PROPOSAL_COST``. The objects
        named in ``leave_out`` (the anchors of the phrase's relations: "the nut next to the
        green nut" is not the green nut) are never proposed."""
        pool = [o for o in self._query(_widest_below_root(self.vocab, type_name), NounPhrase())
                if o.name not in leave_out]
        ranked = []
        if type_name not in ("PhysicalObject", "NewObject"):
            # an object memory could not type may be what a (newly learned) word names
            for obj in self._query("NewObject", NounPhrase()):
                if obj.name in leave_out:
                    continue
                clash = [a for a in ATTRIBUTES
                         if getattr(np, a) is not None and getattr(obj, a) not in (None,
                                                                                getattr(np, a))]
                if not clash:
                    seen = type_evidence(obj, type_name, self.vocab)
                    ranked.append(Proposal(
                        answer=obj.name, targets=(obj.name,), score=0.5, evidence=seen.score,
                        reason=f"{obj.name} is an object I do not know "
                               f"({describe_object(obj, self.vocab)}); it may be a "
                               f"{self.vocab.labels.get(type_name, type_name)}: "
                               f"{seen.reason}"))
        for obj in pool:
            cost = 0.0
            diffs = []
            if not self.vocab.is_a(obj.type, type_name):
                shared = [a for a in ATTRIBUTES
                          if getattr(np, a) is not None and getattr(obj, a) == getattr(np, a)]
                if not shared:
                    continue  # another type is close only if it has what was asked for
                distance = self.vocab.tree_distance(obj.type, type_name)
                cost += distance
                diffs.append(f"is a {self.vocab.labels.get(obj.type, obj.type)}, "
                             f"not a {self.vocab.labels.get(type_name, type_name)}")
            for attr in ATTRIBUTES:
                wanted = getattr(np, attr)
                have = getattr(obj, attr)
                if wanted is not None and have != wanted:
                    cost += 1
                    diffs.append(f"is {have or f'of unknown {attr}'}, not {wanted}")
            for said in self._negated_held(np, obj):
                cost += 1
                diffs.append(said)
            if np.relation is not None:
                cost += 0.5
                diffs.append("not " + self._relation_words(np.relation))
            if 0 < cost <= MAX_PROPOSAL_COST:
                ranked.append(Proposal(
                    answer=obj.name, targets=(obj.name,), score=cost,
                    reason=f"{obj.name} is a {describe_object(obj, self.vocab)}; "
                           + "; ".join(diffs)))
        ranked.sort(key=lambda p: (p.score, _natural(p.answer)))
        return ranked[:5]

    # ------------------------------------------------------------------ words
    def _proposal(self, obj: SceneObject, differing: Sequence[str]) -> Proposal:
        words = [str(getattr(obj, a)) for a in differing if getattr(obj, a)]
        words.append(geometry.place_words(obj))
        return Proposal(answer=obj.name, targets=(obj.name,), reason=", ".join(words))

    def _noun(self, np: NounPhrase, plural: bool = False) -> str:
        noun = self.vocab.labels.get(np.type or "PhysicalObject", "object")
        return plural_of(noun) if plural else noun


def is_demonstrative(np: NounPhrase) -> bool:
    """ "this nut", "that one", "those screws", "these three nuts": a demonstrative, not the
    plain back-reference "it" / "them"."""
    if np.pronoun == "that one":
        return True
    return np.pronoun == "them" and (
        np.type is not None or isinstance(np.quantity, int)
        or any(getattr(np, a) for a in ATTRIBUTES))


def _about_anchor(resolved: Resolved) -> Resolved:
    """A question about the anchor of a relation: the answer cannot be taken as the step's
    object, so the question has no proposals and asks for the instruction again."""
    assert resolved.question is not None
    if resolved.question.kind not in (AMBIGUOUS, CLOSEST_MATCH, QUANTITY):
        return resolved  # an unknown word of the anchor is taught as any other
    which = "ones" if resolved.question.kind == QUANTITY else "one"
    question = replace(resolved.question, proposals=(),
                       text=resolved.question.text + " Say the instruction again naming the "
                       f"{which} you mean.", context={"role": "anchor"})
    return Resolved(question=question, explanation=resolved.explanation)


def _listed(objects: Sequence[SceneObject]) -> str:
    """ "nut_1, nut_2" — at most ``MAX_LISTED`` names, then how many more ("… and 2 more")."""
    more = len(objects) - MAX_LISTED
    return _names(objects[:MAX_LISTED]) + (f" and {more} more" if more > 0 else "")


def _ordinal_word(rank: int) -> str:
    """ "third", "tenth", "11th", "22nd": words up to ten, then digits as people write them."""
    if 0 < rank <= len(_ORDINAL_WORDS):
        return _ORDINAL_WORDS[rank - 1]
    if rank % 100 in (11, 12, 13):
        return f"{rank}th"
    return f"{rank}" + {1: "st", 2: "nd", 3: "rd"}.get(rank % 10, "th")


def _differing(objects: Sequence[SceneObject]) -> list[str]:
    """The attributes whose values differ among ``objects`` (how the candidates differ)."""
    return [a for a in ATTRIBUTES if len(set(map(attrgetter(a), objects))) > 1]


def _widest_below_root(vocab: Vocabulary, type_name: str) -> str:
    """The ancestor of ``type_name`` just below PhysicalObject (Part for Nut)."""
    chain = [c for c in vocab.ancestors(type_name) if vocab.is_a(c, "PhysicalObject")]
    below = [c for c in chain if c != "PhysicalObject"]
    return below[-1] if below else "PhysicalObject"


def describe_object(obj: SceneObject, vocab: Vocabulary) -> str:
    """``blue big clip`` — an object's attributes and type label."""
    words = [w for w in (obj.color, obj.size) if w]
    words.append(vocab.labels.get(obj.type, obj.type))
    return " ".join(words)


def describe_phrase(np: NounPhrase, vocab: Vocabulary) -> str:
    """The noun phrase in words: ``green nut``, ``biggest clip``, ``it``, ``that nut``,
    ``those 3 screws``, ``the same box``."""
    said = [w for w in (np.color, " or ".join(np.colors or []), np.size, np.shape) if w]
    if np.pronoun in ("that one", "them", "same") and (
            np.type is not None or said or isinstance(np.quantity, int)):
        noun = vocab.labels.get(np.type, np.type) if np.type else "one"
        if np.pronoun == "them":
            count = [str(np.quantity)] if isinstance(np.quantity, int) else []
            return " ".join(["those", *count, *said, noun + "s"])
        return " ".join(["the same" if np.pronoun == "same" else "that", *said, noun])
    if np.pronoun is not None:
        return np.pronoun
    words = []
    if np.superlative:
        words.append(np.superlative)
    words.extend(w for w in (np.color, " or ".join(np.colors or []), np.size, np.shape) if w)
    words.append(np.noun or vocab.labels.get(np.type or "PhysicalObject", "object"))
    return " ".join(words)


def _attribute_words(np: NounPhrase) -> str:
    parts = [f"{a} {getattr(np, a)}" for a in ATTRIBUTES if getattr(np, a)]
    return (" with " + ", ".join(parts)) if parts else ""


def _names(objects: Sequence[SceneObject]) -> str:
    return ", ".join([o.name for o in objects])


def _natural(name: str) -> tuple[str, int]:
    prefix, _, number = name.rpartition("_")
    return (prefix, int(number)) if number.isdigit() else (name, 0)


def _distance_to_robot(obj: SceneObject) -> tuple[float, tuple[str, int]]:
    x, y, _ = obj.position
    return ((x * x + y * y) ** 0.5, _natural(obj.name))
