"""Clauses: one action verb with its objects and destination, from tags to ``Step`` records.

Owns the grammar of one clause (the module docstring of ``parser`` gives the whole
instruction):

``VERB [me] NP {("," | "and") NP} [particle] [where] [destination] [negation]``

- coordinated objects give one step each; each object of a placing verb may carry its own
  destination ("put the screw in the box and the clip in the tray"), and one without goes
  where the next one goes ("put the nut and the screw in the box");
- a colon list spells out a plural phrase ("put these parts in the box: a nut, a washer");
  an apposition after a comma only adds attributes ("the clip: the yellow one"); a phrase
  without a head noun takes its neighbour's ("the red and the blue nut");
- after the objects: where they are ("pick the bolt up from the crate"), the destination
  ("into"/"onto"/"to" always; "in"/"on"/"next to" … after a placing verb), a negation ("not
  the blue one", "except …", "not from the tray but from the box"), "from my point of view";
- "give me X" is the destination ``to me``; "me" and another destination are refused.

``ClauseReader`` is stateless: one reader serves every instruction of a lexicon.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass
from typing import Any

from semmem.language.frames import NounPhrase, Relation, Step
from semmem.language.nounphrase import (
    NP_START,
    POSSESSIVES,
    Cursor,
    NounPhraseReader,
    negate,
    negate_relation,
    not_negated,
    operator_frame,
    operator_view,
)
from semmem.language.tagger import Tag

SKIP_IN_CLAUSE = frozenset({"filler", "particle", "you", "participle", "paren"})
PLAIN_PRONOUNS = frozenset({"it", "them"})
PRONOUN_RELATION = (
    "I cannot attach a place to 'it', 'them', 'me', 'you' or 'the table' ('them in the box', "
    "'the table to the right'): name the objects instead, e.g. 'the nuts in the box'"
)


@dataclass
class _Tail:
    """What a clause says after its objects, while it is read."""

    destination: Relation | None = None
    explicit: bool = False  # a destination was said after the objects
    used_context: bool = False  # the motion clause's phrase has been given a role
    negated_before: bool = False  # "not from the tray but from the box": "but" turns back


class ClauseReader:
    """Reads the clauses of an instruction at a cursor.

    Args:
        nps: the noun phrase reader.
        placing: the action terms that place (``Lexicon.placing``).
    """

    def __init__(self, nps: NounPhraseReader, placing: frozenset[str]) -> None:
        self._nps = nps
        self._placing = placing
        self._only_placing = next(iter(placing)) if len(placing) == 1 else None

    def read(
        self,
        cur: Cursor,
        action: str,
        context: NounPhrase | None = None,
        locative: Relation | None = None,
    ) -> list[Step]:
        """The steps of one clause whose verb (``action``) was just read.

        Args:
            cur: the reading position, after the verb.
            action: the action term.
            context: the phrase of a motion clause before ("go to the tray and …").
            locative: a fronted "in the tray, …" that says where the objects are.
        """
        recipient = self._opening(cur)
        objects, listed_at = self._objects(cur)
        tail = _Tail(used_context=context is not None
                     and any(is_plain_pronoun(obj) for obj in objects))
        self._tail(cur, action, objects, context, tail)
        return self._steps(cur, action, objects, listed_at, recipient, context, locative, tail)

    def _opening(self, cur: Cursor) -> bool:
        """Skip particles after the verb; return whether "me" is the recipient ("give me
        the nut", "give me: one nut, one screw")."""
        cur.skip(frozenset({"particle", "comma", "filler"}))
        if (
            cur.kind() == "rel"
            and cur.peek().words == ("off",)  # type: ignore[union-attr]
            and cur.kind(1) in NP_START
        ):
            cur.i += 1  # "take off the top clip"
        if cur.kind() == "me" and cur.kind(1) in NP_START:
            cur.i += 1
            return True
        if (cur.kind() == "me" and cur.kind(1) == "filler"
                and cur.peek(1).words[0] in POSSESSIVES  # type: ignore[union-attr]
                and cur.kind(2) in NP_START):
            cur.i += 2  # "bring me my clip"
            return True
        if cur.kind() == "me" and _is_colon(cur.peek(1)) and cur.kind(2) in NP_START:
            cur.i += 2
            return True
        return False

    def _tail(self, cur: Cursor, action: str, objects: list[NounPhrase],
              context: NounPhrase | None, tail: _Tail) -> None:
        """Read what follows the objects: where they are, the destination, a negation."""
        while True:
            kind = cur.kind()
            tag = cur.peek()
            if tag is None:
                break
            if kind in SKIP_IN_CLAUSE:
                cur.i += 1
            elif kind == "deictic" and action in self._placing and tail.destination is None:
                cur.i += 1  # "put it there": a place only the operator sees, so none is said
            elif (
                kind == "rel"
                and objects
                and (tag.value[1] == "src" or (tag.value[1] == "at"
                                               and action not in self._placing))
            ):
                # "pick the bolt up from the crate": where the object is, after a particle
                cur.i += 1
                where = self._nps.read_relation(cur, tag.value[0])
                if where is None:
                    cur.unread.append(cur.i - 1)
                    break
                if objects[-1].pronoun is not None and tag.value[1] != "src":
                    cur.notes.append(PRONOUN_RELATION)
                _locate(objects[-1], where, cur.fixed)
            elif kind == "rel" and tag.value[1] == "dest" and tail.destination is None:
                tail.explicit = True
                cur.i += 1
                tail.destination = self._nps.read_relation(cur, tag.value[0])
                if tail.destination is None:
                    break
            elif (
                kind in ("rel", "side")
                and tail.destination is None
                and action in self._placing
                and (kind == "side" or tag.value[1] == "at")
            ):
                cur.i += 1
                if kind == "side":
                    tail.destination = self._nps.side(tag)
                    continue
                tail.destination = self._nps.read_relation(cur, tag.value[0])
                if tail.destination is None:
                    if context is None or tail.used_context:
                        cur.unread.append(cur.i - 1)
                        break
                    tail.destination = self._nps.relation(tag.value[0], copy.deepcopy(context))
                    tail.used_context = True
            elif kind in ("neg", "except", "but") and objects:
                # "not X but Y": Y is what it is; X may be the phrase's own ("the nut not
                # in the box but the red one")
                turned = kind == "but" and (tail.negated_before or _negation_before(cur))
                cur.i += 1
                read, moved = self._negation(cur, objects[-1], positive=turned,
                                             placing=action in self._placing
                                             and tail.destination is None)
                if not read:
                    break
                tail.negated_before = not turned
                if moved is not None:
                    tail.destination, tail.explicit = moved, True
            elif kind == "comma" and cur.kind(1) in ("neg", "except", "but", "opframe"):
                cur.i += 1
            elif kind == "opframe":
                cur.i += 1
                for obj in objects:
                    operator_view(obj)
                operator_frame(tail.destination)
            else:
                break

    def _steps(self, cur: Cursor, action: str, objects: list[NounPhrase],
               listed_at: Relation | None, recipient: bool, context: NounPhrase | None,
               locative: Relation | None, tail: _Tail) -> list[Step]:
        """The steps of the clause: each object with its destination."""
        destination, explicit, used_context = tail.destination, tail.explicit, tail.used_context
        if destination is not None:
            explicit = True
        if destination is None and listed_at is not None and action in self._placing:
            destination = listed_at  # "put these parts in the box: a nut, a washer"
        if (recipient and explicit and destination is not None
                and destination.object.pronoun != "me"):
            cur.notes.append(
                "two destinations for the same objects ('me' and another place): say where "
                "they go"
            )
        if destination is None and action in self._placing and any(
                obj.proximity is not None and id(obj.proximity) in cur.comparative
                for obj in objects):
            cur.notes.append("'closer to …' / 'further from …' says which way, not where: name "
                             "the place it goes ('next to the box', 'in the tray')")
        if (locative is not None and destination is None and not recipient
                and action in self._placing
                and not any(_destination_in(obj, cur.fixed) for obj in objects)):
            # "underneath the clip, place the nut": a placing verb that names no destination
            destination, locative = locative, None
        if locative is not None:
            for obj in objects:
                _locate(obj, copy.deepcopy(locative), cur.fixed)
        if destination is None and recipient:
            destination = Relation("to", NounPhrase(pronoun="me", quantity=None))
        destinations: list[Relation | None] = [destination] * len(objects)
        if destination is None and action in self._placing and objects:
            destinations = _detach_destinations(objects, cur.fixed)
            destination = destinations[-1]
        if context is not None:  # keeps a destination it is given ("me" among them)
            destination = self._with_context(action, objects, destination, context,
                                             used_context)
        if (
            destination is not None
            and action not in self._placing
            and self._only_placing is not None
        ):
            action = self._only_placing
        if not objects:
            return [Step(action=action, object=None, destination=destination)]
        destinations[-1] = destination
        for index, own in enumerate(destinations):
            if own is None:
                destinations[index] = destination
        return [Step(action=action, object=obj, destination=dest)
                for obj, dest in zip(objects, destinations, strict=True)]

    def _with_context(self, action: str, objects: list[NounPhrase],
                      destination: Relation | None, context: NounPhrase,
                      used_context: bool) -> Relation | None:
        """Give the phrase of the motion clause before its role: what "it" means ("go
        towards the nut and pick it up"), the anchor "it" ("go to the tray, put the nut on
        it"), or the destination of a placing verb that names none ("move to the box and
        place the nut"). Returns the destination."""
        for index, obj in enumerate(objects):
            if is_plain_pronoun(obj):
                objects[index] = _with_relations_of(copy.deepcopy(context), obj)
            else:  # "find the box and pick the nut in it": the box, not what came before
                for anchor in _anchors_of(obj):
                    if is_plain_pronoun(anchor.object):
                        anchor.object = copy.deepcopy(context)
        if (destination is not None and not used_context
                and is_plain_pronoun(destination.object)):
            destination.object = copy.deepcopy(context)
            return destination
        if destination is None and not used_context and action in self._placing:
            return Relation("to", copy.deepcopy(context))
        return destination

    def _negation(self, cur: Cursor, target: NounPhrase, positive: bool, placing: bool
                  ) -> tuple[bool, Relation | None]:
        """What follows "not", "except" or "but" after an object ("pick a nut, not the blue
        one", "… not in the box"), folded into ``target``: into its ``negated``, or, after
        "not X but", into what it is ("not from the tray but from the box").

        Returns whether a phrase was read, and a destination that came with it: "put all
        the nuts except the red one in the box" puts them into the box.
        """
        cur.skip(frozenset({"comma", "filler"}))
        tag = cur.peek()
        if tag is not None and tag.kind == "rel" and tag.value[1] in ("at", "src"):
            cur.i += 1
            relation = self._nps.read_relation(cur, tag.value[0])
            if relation is None:
                return False, None
            if positive:
                _locate(target, relation, cur.fixed)
            else:
                negate_relation(cur, target, relation)
            return True, None
        counted = _counted(cur)
        other = self._nps.read(cur)
        if other is None:
            return False, None
        moved = _detach_destination(other, cur.fixed) if placing else None
        if positive:
            if not _apposition(target, other):
                cur.notes.append("I cannot tell what 'but …' says about the object after "
                                 "'not …': say it again as one phrase")
        else:
            not_negated(cur, ["a number"] if counted and other.pronoun is None
                        else negate(target, other))
            self._more_negated(cur, target)
        return True, moved

    def _more_negated(self, cur: Cursor, target: NounPhrase) -> None:
        """ "except the red one and the blue one": a phrase with no head of its own after
        "and" is left out too (one with a head is the next object: "… and the screw")."""
        while _is_and(cur.peek()) or (cur.kind() == "comma" and _is_and(cur.peek(1))):
            save = cur.i
            cur.i += 2 if cur.kind() == "comma" else 1  # "except the red one, and the blue one"
            other = self._nps.read(cur) if cur.kind() in NP_START else None
            if other is not None and other.pronoun == "it" and other.type is None:
                # "except the red one and it": left out too, or taken after all?
                cur.notes.append("'… and it' after 'except' or 'not': left out too, or "
                                 "taken? name what to leave out ('except the red one and the "
                                 "blue one')")
                return
            if other is None or other.type is not None or other.noun is not None or (
                    other.pronoun is not None and other.pronoun not in ("that one", "them")):
                cur.i = save
                return
            not_negated(cur, negate(target, other))

    def _objects(self, cur: Cursor) -> tuple[list[NounPhrase], Relation | None]:
        """The objects of a clause: ``NP {("," | "and") NP}``.

        Also read: a list after a colon that spells out a plural phrase ("put these parts in
        the box: a nut, a washer and a bolt", "put the parts …", "put two parts …"; the
        relation of the plural phrase is returned, as a destination for a placing verb; a
        listed "one" takes the plural's head); an apposition after a comma that only adds
        attributes ("the clip: the yellow one"); noun phrases in a row without commas when
        the list ends with "and" ("pick up the nut the screw and the washer").
        """
        objects: list[NounPhrase] = []
        first = self._nps.read(cur)
        if first is None:
            return objects, None
        listed_at: Relation | None = None
        if _is_plural(first) and _is_colon(cur.peek()) and cur.kind(1) in NP_START:
            cur.i += 1
            listed_at = first.relation if id(first.relation) not in cur.fixed else None
            head = first.type
            first = self._nps.read(cur)
            if first is None:
                return objects, None
        else:
            head = None
        objects.append(first)
        while True:
            save = cur.i
            comma = cur.kind() == "comma"
            if comma or _is_and(cur.peek()):
                cur.i += 1
                if _is_and(cur.peek()):
                    cur.i += 1
                    comma = False
                cur.skip(frozenset({"filler"}))
                if cur.kind() in NP_START:
                    nxt = self._nps.read(cur)
                    if nxt is not None:
                        if not (comma and _apposition(objects[-1], nxt)):
                            objects.append(nxt)
                        continue
            elif cur.kind() == "det" and objects[-1].type is not None:
                nxt = self._nps.read(cur)
                if (nxt is not None and nxt.type is not None and nxt.pronoun is None
                        and (cur.kind() == "comma" or _is_and(cur.peek()))
                        and cur.kind(1) in NP_START):
                    objects.append(nxt)
                    continue
            cur.i = save
            break
        if head is not None:  # "the nuts: the red one and the blue one" are nuts
            for obj in objects:
                if obj.type is None and obj.noun is None and obj.pronoun is None:
                    obj.type = head
        _share_plural_clause(cur, objects)
        _share_heads(objects)
        return objects, listed_at



def is_plain_pronoun(np: NounPhrase) -> bool:
    """ "it" or "them" with nothing else said about it."""
    return (
        np.pronoun in PLAIN_PRONOUNS
        and np.type is None
        and not any(getattr(np, a) for a in ("color", "size", "shape"))
        and not np.negated
    )



def _anchors_of(np: NounPhrase) -> list[Relation]:
    """The relations whose anchor a motion's "it" may be: the phrase's own and the one it
    negates."""
    negated = (np.negated or {}).get("relation")
    return [*np.all_relations(), *([negated] if isinstance(negated, Relation) else [])]


def _with_relations_of(context: NounPhrase, pronoun: NounPhrase) -> NounPhrase:
    """The context phrase standing for "it", with what was said about "it" too."""
    for relation in pronoun.all_relations():
        if context.relation is None:
            context.relation = relation
        else:
            context.relations = [*(context.relations or []), relation]
    return context



def _locate(np: NounPhrase, relation: Relation, fixed: set[int]) -> None:
    """Say where ``np`` is (a fronted "in the tray, …"), as its relation or a further one."""
    if np.pronoun is not None:
        return
    fixed.add(id(relation))
    if np.relation is None:
        np.relation = relation
    else:
        np.relations = [*(np.relations or []), relation]



def _share_heads(objects: list[NounPhrase]) -> None:
    """Give a phrase without a head noun the type of its neighbour in the list: "the red nut
    and the blue one", "the red and the blue nut" are two nuts."""
    typed = [obj.type for obj in objects]
    for index, obj in enumerate(objects):
        if obj.type is not None or obj.noun is not None or obj.pronoun is not None:
            continue
        before = [t for t in typed[:index] if t is not None]
        after = [t for t in typed[index + 1:] if t is not None]
        if before:
            obj.type = before[-1]
        elif after:
            obj.type = after[0]



def _share_plural_clause(cur: Cursor, objects: list[NounPhrase]) -> None:
    """ "the nut and the screw that are red": a plural relative clause after singular phrases
    is said of each (it was the red screw and any nut); refused when one of them says
    otherwise ("the blue nut and the screw that are red")."""
    said = cur.plural_clause.get(id(objects[-1])) if len(objects) > 1 else None
    if not said or any(o.quantity != 1 or o.pronoun is not None for o in objects):
        return
    for obj in objects[:-1]:
        for field, value in said.items():
            mine = getattr(obj, field)
            if mine is None or mine == [] or mine == {}:
                setattr(obj, field, _copy_marked(cur, value))
            elif mine != value:
                cur.notes.append("'that are …' after two objects, one of which says otherwise: "
                                 "say it of each ('the red nut and the red screw')")
                return


def _copy_marked(cur: Cursor, value: Any) -> Any:
    """A deep copy of ``value`` whose relations keep the marks the cursor holds by id: fixed
    to their phrase (a relative clause's "in the box" is no destination), said by a
    comparative, or a defaulted anchor."""
    memo: dict[int, Any] = {}
    out = copy.deepcopy(value, memo)
    for marks in (cur.fixed, cur.comparative, cur.defaulted):
        marks.update(id(memo[i]) for i in list(memo) if i in marks)
    return out


def _counted(cur: Cursor) -> bool:
    """ "one nut", "1 nut", "one of the nuts" at the cursor: a number, which leaves out one
    object without saying which ("all but one nut" left out every nut)."""
    tag = cur.peek()
    return tag is not None and (tag.kind == "num" or (
        tag.kind == "one" and cur.kind(1) in ("type", "of", "color", "size", "shape")))


def _is_plural(np: NounPhrase) -> bool:
    """ "them", "these parts", "the parts", "two parts": a phrase a colon list can spell out."""
    return (np.pronoun == "them"
            or (np.pronoun is None and (np.quantity == "all"
                                        or (isinstance(np.quantity, int) and np.quantity > 1))))


def _is_colon(tag: Tag | None) -> bool:
    return tag is not None and tag.kind == "comma" and tag.words == (":",)



def _negation_before(cur: Cursor) -> bool:
    """Whether a "not" was said in this clause, after its verb, before the cursor."""
    for tag in reversed(cur.tags[:cur.i]):
        if tag.kind == "neg":
            return True
        if tag.kind in ("action", "conj", "end"):
            return False
    return False


def _apposition(np: NounPhrase, other: NounPhrase) -> bool:
    """Fold ``other`` into ``np`` when it is "the yellow one" said of ``np`` (no head of its
    own, nothing that contradicts ``np``); return whether it was folded."""
    if other.type is not None or other.noun is not None or other.pronoun is not None:
        return False
    if np.pronoun is not None or other.negated or other.colors:
        return False
    keys = ("color", "size", "shape", "superlative", "ordinal", "relation")
    said = [k for k in keys if getattr(other, k) is not None]
    if not said or any(getattr(np, k) not in (None, getattr(other, k)) for k in said):
        return False
    if other.quantity not in (1, np.quantity):
        return False
    for key in said:
        setattr(np, key, getattr(other, key))
    return True



def _is_and(tag: Tag | None) -> bool:
    """True for the conjunction "and" (not for the sequencers "then", "after that")."""
    return tag is not None and tag.kind == "conj" and tag.value == "and"



def _detach_destinations(objects: list[NounPhrase], fixed: set[int]) -> list[Relation | None]:
    """The destinations of coordinated objects of a placing verb, read from their relations.

    Each object whose phrase has a relation that can be a destination gets it ("put the
    screw in the box and the clip in the tray"); an object without one goes where the next
    object with one goes ("put the nut and the screw in the box"), or nowhere when none
    follows ("put the nut in the box and the screw": the screw's destination is asked).
    """
    own = [_detach_destination(obj, fixed) for obj in objects]
    carry: Relation | None = None
    out: list[Relation | None] = []
    for relation in reversed(own):
        if relation is not None:
            carry = relation
            out.append(relation)
        else:
            out.append(copy.deepcopy(carry) if carry is not None else None)
    out.reverse()
    return out



def _destination_in(np: NounPhrase, fixed: set[int]) -> bool:
    """Whether a placing verb would take a destination from ``np``'s relations (the test of
    ``_detach_destination``, changing nothing)."""
    holder: NounPhrase | None = np
    while holder is not None and holder.relation is not None:
        if id(holder.relation) not in fixed:
            return True
        holder = holder.relation.object
    return False


def _detach_destination(np: NounPhrase, fixed: set[int]) -> Relation | None:
    """The destination of a placing verb read as a relation of its object.

    The first relation down the object's chain that is not fixed to its phrase (by "from"
    or a relative clause) is taken off its phrase and returned: "put the nut in the box"
    puts into the box; "put the nut that is in the box on the tray" onto the tray.
    """
    for further in reversed(np.relations or []):
        # "put the object left of the nut from the tray in the box": said after "from the
        # tray", "in the box" is where it goes, not "left of the nut"
        found = _detach_from_chain(further.object, fixed)
        if found is not None:
            return found
    return _detach_from_chain(np, fixed)


def _detach_from_chain(np: NounPhrase, fixed: set[int]) -> Relation | None:
    holder: NounPhrase | None = np
    while holder is not None and holder.relation is not None:
        relation = holder.relation
        if id(relation) not in fixed:
            holder.relation = None
            if holder.relations:  # a further relation is now the phrase's relation
                holder.relation, *rest = holder.relations
                holder.relations = rest or None
            return relation
        holder = relation.object
    return None
