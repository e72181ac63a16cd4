"""Noun phrases: the reading of one reference to objects, from tags to a ``NounPhrase``.

Owns the grammar of a noun phrase (module docstring of ``parser`` gives the whole
instruction grammar):

``[det | number | all/every/each] {colour | size | shape | superlative | other} head
{relation | relative clause}``

- head: a type noun (singular or plural), "one"/"ones", or an unknown word (``type`` null,
  ``noun`` set, listed in ``unknown`` in its singular form); a plural head without a number
  means ``quantity: "all"``; "the biggest of the clips" takes its head from the "of" phrase;
- pronouns ("it", "them", "that one") and demonstratives ("that red one", "those screws");
- relations nest to the right ("the screw next to the nut in the tray"); a relative clause
  ("that is not blue", "which is in the box") gives attributes, ``negated`` or a relation;
- "other"/"another" give ``negated: {"pronoun": "that one"}``;
- ``negate`` folds a second phrase ("not the blue one") into a phrase's ``negated``.

``Cursor`` is the reading position over one instruction's tags, shared with the clause
grammar of ``parser``.
"""

from __future__ import annotations

import copy
from typing import Any

from semmem.language import morphology
from semmem.language.frames import NounPhrase, Ordinal, Proximity, Relation
from semmem.language.tagger import Tag

ATTRS = ("color", "size", "shape")
#: The type of "everything": every object ("everything on the tray").
EVERYTHING = "PhysicalObject"
#: Words that may stand inside a noun phrase without a role ("the only nut", "the very top").
_INSIDE_FILLERS = frozenset({("only",), ("very",)})
#: Comparatives of distance: "the nut closer to you" is the nearest (and "move the nut closer
#: to the box" says where it goes, refused).
_COMPARATIVES = frozenset({"closer", "nearer", "further", "farther"})
#: Possessives, fillers of the grammar: "my box" is the box (as "the box").
POSSESSIVES = frozenset({"my", "your", "our", "his", "her", "their", "its"})
VIEW_RELATIONS = frozenset({"left_of", "right_of", "behind", "in_front_of"})
#: What a relative clause can say of its phrase.
_CLAUSE_FIELDS = ("color", "size", "shape", "colors", "relation", "relations", "negated",
                  "superlative", "ordinal", "proximity")

NP_START = frozenset(
    {
        "det",
        "quant",
        "num",
        "one",
        "ones",
        "pron",
        "dem",
        "type",
        "color",
        "size",
        "shape",
        "super",
        "unknown",
        "me",
        "other",
        "table",
        "unknown_robot",
        "ordnum",
        "extreme",
        "held",
        "vague",
        "everything",
        "same",
    }
)
#: The words that name a side a row may be counted from.
_OPPOSITE = {"left": "right", "right": "left", "top": "bottom", "bottom": "top",
             "front": "back", "back": "front"}


class Cursor:
    """Reads one instruction's tags; collects the unknown words in order."""

    def __init__(self, tags: list[Tag]) -> None:
        self.tags = tags
        self.i = 0
        self.unknown: dict[int, str] = {}
        #: ids of the relations that certainly belong to their noun phrase, never a
        #: destination: read from "from"/"out of"/"off" (where an object comes from) or from
        #: a relative clause ("the nut that is in the box")
        self.fixed: set[int] = set()
        #: how deep the reader is in anchors: a "from X" phrase is never read into an anchor
        #: ("the object left of the nut from the tray": from the tray is where the object is)
        self.depth = 0
        #: positions of tags no reading could place (a bare "the", words after a clause):
        #: the instruction is not fully understood
        self.unread: list[int] = []
        #: why the instruction cannot be carried out as said, in words ("'some' is no
        #: number"): the frame is not ok and the first note is its error
        self.notes: list[str] = []
        #: ids of the proximities whose anchor was not said ("the furthest clip"): the
        #: robot's, unless "from you" / "to me" follows the head
        self.defaulted: set[int] = set()
        #: ids of the proximities said by a comparative ("closer to the box"): after a
        #: placing verb with no destination they say where it goes, which no relation says
        self.comparative: set[int] = set()
        #: what a plural relative clause ("… that are red") said of a singular phrase, by the
        #: phrase's id: after "the nut and the screw" it is said of both
        self.plural_clause: dict[int, dict[str, Any]] = {}

    def peek(self, ahead: int = 0) -> Tag | None:
        """The tag ``ahead`` places after the cursor, or None past the end."""
        j = self.i + ahead
        return self.tags[j] if j < len(self.tags) else None

    def kind(self, ahead: int = 0) -> str | None:
        """The kind of the tag ``ahead`` places after the cursor, or None past the end."""
        tag = self.peek(ahead)
        return tag.kind if tag is not None else None

    def take(self) -> Tag:
        """The tag at the cursor; the cursor moves past it."""
        tag = self.tags[self.i]
        self.i += 1
        return tag

    def skip(self, kinds: frozenset[str]) -> None:
        """Move the cursor past every tag whose kind is in ``kinds``."""
        while self.kind() in kinds:
            self.i += 1


class NounPhraseReader:
    """Reads noun phrases at a cursor (stateless: one reader serves every instruction)."""

    def read(self, cur: Cursor) -> NounPhrase | None:
        """Read one noun phrase at the cursor.

        Args:
            cur: the reading position; moved past the phrase.

        Returns:
            The phrase, or None (cursor unmoved) when no noun phrase starts here.
        """
        start = cur.i
        tag = cur.peek()
        if tag is None:
            return None
        if (tag.kind == "filler" and tag.words[0] in POSSESSIVES and len(tag.words) == 1
                and cur.kind(1) in NP_START and cur.kind(1) != "me"):
            cur.i += 1  # "to my box": the box
            found = self.read(cur)
            if found is None:
                cur.i = start
            return found
        if tag.kind == "pron":
            cur.i += 1
            np = NounPhrase(pronoun=tag.value, quantity=None)
            if tag.value == "them" and cur.kind() in ("quant", "num"):
                cur.i += 1  # "them all", "them both"
            return self.postmodifiers(cur, np)
        if tag.kind == "me":
            cur.i += 1
            return NounPhrase(pronoun="me", quantity=None)
        if tag.kind == "you":
            cur.i += 1
            return NounPhrase(pronoun="you", quantity=None)
        if tag.kind == "table":
            cur.i += 1
            return self.postmodifiers(cur, NounPhrase(pronoun="table", quantity=None))
        if tag.kind == "unknown_robot":
            cur.i += 1
            return self.postmodifiers(cur, NounPhrase(pronoun="you", quantity=None))
        if tag.kind == "everything":
            cur.i += 1
            return self.postmodifiers(cur, NounPhrase(type=EVERYTHING, quantity="all"))
        if tag.kind in ("dem", "same"):
            cur.i += 1
            plural = tag.value == "pl"
            if tag.kind == "same":  # "the same box": the box mentioned last
                np = NounPhrase(pronoun="same", quantity=None)
            else:
                np = NounPhrase(pronoun="them" if plural else "that one", quantity=None)
            if plural and cur.kind() == "num":  # "these three nuts"
                np.quantity = cur.take().value
            self.modifiers(cur, np)
            head = cur.peek()
            if head is not None and head.kind == "type":
                np.type = head.value[0]
                cur.i += 1
            elif head is not None and head.kind in ("one", "ones"):
                cur.i += 1
            return self.postmodifiers(cur, np)
        quantity: Any = None
        seen_det = False
        the = False  # "the" before a number: those objects ("the two nuts")
        definite = False
        both = False  # "both the nut and the washer": "both" opens a coordination
        while True:
            tag = cur.peek()
            if tag is None:
                break
            if tag.kind == "vague":
                cur.notes.append(f"'{tag.text}' says no number: say how many (or 'all')")
                seen_det = True
                cur.i += 1
            elif tag.kind == "det":
                seen_det = True
                the = the or tag.value == "def"
                if tag.value == "indef" and quantity is None:
                    quantity = 1
                cur.i += 1
            elif tag.kind == "quant":
                quantity = "all"
                cur.i += 1
            elif tag.kind == "num" or (
                tag.kind == "one"
                and cur.kind(1) in ("type", "color", "size", "shape", "unknown", "of", "super")
            ):
                if isinstance(quantity, int):
                    # "5 20 nuts", "two of the three nuts": which number, is not said
                    cur.notes.append(f"'{_said(cur, start)} {tag.text}': two numbers for one "
                                     "object; say one ('two nuts', 'all three nuts')")
                definite = the or quantity == "all" or tag.words == ("both",)  # "all three"
                quantity = tag.value
                both = tag.words == ("both",)
                cur.i += 1
            elif tag.kind == "of" and (seen_det or quantity is not None):
                cur.i += 1
                if cur.kind() == "pron":
                    pron = cur.take()
                    if quantity != "all":  # "one of them": not all, and not which ones
                        cur.notes.append(_PART_OF_REFERENTS.format(_said(cur, start)))
                    return self.postmodifiers(cur, NounPhrase(pronoun=pron.value, quantity=None))
            elif tag.kind in ("table", "unknown_robot", "me", "you") and seen_det:
                return self.read(cur)
            else:
                break
        np = NounPhrase(quantity=None)
        modifiers = self.modifiers(cur, np)
        if (modifiers and cur.kind() == "one" and cur.kind(1) == "of"
                and cur.kind(2) in NP_START):
            cur.i += 1  # "the biggest one of the clips": as "the biggest of the clips"
        # "the biggest of the clips": the phrase after "of" gives the head
        if cur.kind() == "of" and (modifiers or seen_det) and cur.kind(1) in NP_START:
            cur.i += 1
            inner = self.read(cur)
            if inner is not None and inner.pronoun in ("it", "them", "that one"):
                # "the biggest of them": ranked among what was mentioned, which a frame
                # cannot say (a pronoun phrase has no rank)
                cur.notes.append(_PART_OF_REFERENTS.format(_said(cur, start)))
            if inner is not None:
                for key in ("type", *ATTRS, "superlative", "relation", "noun"):
                    if getattr(np, key) is None:
                        setattr(np, key, getattr(inner, key))
                np.quantity = quantity if quantity is not None else 1
                return np
        plural = False
        head_tag = cur.peek()
        if head_tag is not None and head_tag.kind == "type":
            cur.i += 1
            np.type, plural = head_tag.value
        elif head_tag is not None and head_tag.kind in ("one", "ones"):
            cur.i += 1
            plural = head_tag.kind == "ones"
        elif modifiers and modifiers[-1].kind == "unknown":
            noun_index = cur.i - 1
            word = modifiers[-1].value
            single = morphology.singular(word)
            if single is not None:
                plural = True
                word = single
            np.noun = word
            cur.unknown[noun_index] = word
        elif not modifiers and not seen_det and quantity is None:
            cur.i = start
            return None
        elif not modifiers and quantity is None and cur.kind() != "prox":
            # "the" and nothing a phrase can rest on: not a reference to anything
            cur.unread.append(cur.i - 1)
        else:
            _headless(cur, modifiers)
        if quantity is None:
            quantity = "all" if plural else 1
        np.quantity = quantity
        if any(t.kind == "held" for t in modifiers):  # "the grasped object": the one held
            np.pronoun, np.quantity = "it", None
        np = self.postmodifiers(cur, np)
        if (np.ordinal is not None or np.superlative is not None) and np.quantity not in (1, None):
            cur.notes.append("I pick out one object by rank or size ('the leftmost nut', 'the "
                             "biggest screw'), not several: name them one by one")
        if np.ordinal is not None and np.ordinal.frame == "last":
            cur.notes.append("'last' of which row? say from which side ('the last nut from "
                             "the left')")
        if both and not plural and np.pronoun is None and _is_and_tag(cur.peek()):
            np.quantity = 1  # "both the nut and the washer": one of each
        np.definite = definite and isinstance(np.quantity, int) and np.quantity > 1
        if (np.ordinal is not None and np.ordinal.side is None and np.ordinal.frame is None
                and np.proximity is not None and np.proximity.rank == 1):
            # "the second nut closest to you": the second closest, one rank, not two
            np.proximity.rank = np.ordinal.rank
            np.ordinal = None
        if sum(x is not None for x in (np.ordinal, np.superlative, np.proximity)) > 1:
            cur.notes.append("two ranks for one object ('the leftmost nut closest to you'): say "
                             "one, and the other as a place ('the nut closest to you on the "
                             "left')")
        if (np.proximity is not None and np.quantity not in (1, None)
                and np.ordinal is None and np.superlative is None):  # else said just above
            cur.notes.append("I pick out one object by distance ('the nut closest to you'), not "
                             "several: name them one by one")
        if (any(t.kind == "other" and "different" in t.words for t in modifiers)
                and (plural or np.quantity not in (1, None))):
            cur.notes.append("'different' parts: different in what? name them ('a red nut and a "
                             "blue nut')")
        return np

    def modifiers(self, cur: Cursor, np: NounPhrase) -> list[Tag]:
        """Read the adjectives before the head into ``np``; return the tags read.

        Unknown words are read too: the last one is the noun when no type noun follows.
        """
        seen: list[Tag] = []
        while True:
            tag = cur.peek()
            if tag is None:
                break
            if tag.kind == "color" and (np.color not in (None, tag.value) or np.colors):
                colors = np.colors or [c for c in (np.color,) if c is not None]
                if tag.value not in colors:
                    colors.append(tag.value)
                np.colors, np.color = colors, None
            elif tag.kind in ATTRS:
                setattr(np, tag.kind, tag.value)
            elif tag.kind == "ordnum":
                rank = tag.value
                np.ordinal = Ordinal(1, None) if rank == "last" else Ordinal(int(rank))
                if rank == "last":
                    np.ordinal.frame = "last"
            elif tag.kind == "extreme":
                if np.ordinal is not None and np.ordinal.side is None:
                    np.ordinal.side = tag.value
                else:
                    if np.ordinal is not None and np.ordinal.side != tag.value:
                        cur.notes.append(
                            f"'{seen[-1].text} {tag.text}': two directions at once; say one "
                            "('the leftmost nut', 'the nut at the back')")
                    np.ordinal = Ordinal(1, tag.value)
            elif tag.kind == "prox" and tag.value[1] is None and cur.kind(1) not in (
                    "you", "me"):
                # "the nearest nut", "the second closest clip", "the furthest away washer"
                rank = 1
                if np.ordinal is not None and np.ordinal.side is None and seen \
                        and seen[-1].kind == "ordnum":
                    rank, np.ordinal = np.ordinal.rank, None
                np.proximity = Proximity(tag.value[0], _robot(), rank)
                cur.defaulted.add(id(np.proximity))
            elif tag.kind == "held":
                pass
            elif tag.kind == "paren":  # "the (green) nut"
                cur.i += 1
                continue
            elif tag.kind == "filler" and tag.words in _INSIDE_FILLERS:
                cur.i += 1  # "the only green nut"
                continue
            elif tag.kind == "other":
                np.negated = {**(np.negated or {}), "pronoun": "that one"}
            elif tag.kind == "super":
                np.superlative = tag.value
            elif tag.kind == "unknown":
                pass
            elif (
                (tag.kind == "comma" or (tag.kind == "conj" and tag.value == "and"))
                and seen
                and seen[-1].kind in ATTRS
                and cur.kind(1) in ATTRS
            ) or (
                tag.kind == "comma"
                and seen
                and seen[-1].kind == "color"
                and cur.kind(1) == "conj"
                and cur.kind(2) == "color"
            ):
                cur.i += 1
                continue
            else:
                break
            seen.append(tag)
            cur.i += 1
        return seen

    def postmodifiers(self, cur: Cursor, np: NounPhrase) -> NounPhrase:
        """Read relations and relative clauses after the head into ``np``; return it.

        A relation after a participle ("lying", "found", "placed") belongs to the phrase
        like one of a relative clause: never a destination.
        """
        participle = False
        while True:
            tag = cur.peek()
            if tag is None:
                break
            if (tag.kind == "rel" and np.proximity is not None
                    and id(np.proximity) in cur.defaulted
                    and tag.words in (("from",), ("to",))):
                # "the farthest clip from you": the anchor after the head
                if not self.late_anchor(cur, np):
                    break
            elif (
                tag.kind == "rel"
                and tag.value[1] == "src"
                and np.relation is not None
                and cur.depth == 0
            ):
                # "the object left of the nut from the tray": the object is in the tray too
                save = cur.i
                cur.i += 1
                further = self.read_relation(cur, tag.value[0])
                if further is None:
                    cur.i = save
                    break
                cur.fixed.add(id(further))
                np.relations = [*(np.relations or []), further]
            elif tag.kind == "rel" and tag.value[1] == "src" and cur.depth > 0:
                break
            elif tag.kind == "rel" and tag.value[1] in ("at", "src") and np.relation is None:
                save = cur.i
                cur.i += 1
                relation = self.read_relation(cur, tag.value[0])
                if relation is None:
                    cur.i = save
                    break
                np.relation = relation
                if tag.value[1] == "src" or participle:
                    cur.fixed.add(id(np.relation))
            elif tag.kind == "neg" and cur.depth > 0 and tag.words[0] in ("and", "but") \
                    and cur.kind(1) in ("rel", "side"):
                # "the nut left of the red nut and not left of the green nut": a relation
                # joined after an anchor is said of the phrase the anchor belongs to
                break
            elif tag.kind == "neg" and cur.kind(1) in ("rel", "side") and (
                cur.kind(1) == "side" or cur.peek(1).value[1] in ("at", "src")  # type: ignore[union-attr]
            ):
                # "the nuts not in the box"
                save = cur.i
                cur.i += 1
                rel_tag = cur.take()
                relation = (self.side(rel_tag) if rel_tag.kind == "side"
                            else self.read_relation(cur, rel_tag.value[0]))
                if relation is None:
                    cur.i = save
                    break
                negate_relation(cur, np, relation)
                if (cur.kind() == "but" and cur.kind(1) == "rel" and np.relation is None
                        and cur.peek(1).value[1] in ("at", "src")):  # type: ignore[union-attr]
                    # "the nut not in the box but in the tray": where it is, after all
                    save = cur.i
                    cur.i += 1
                    rel_tag = cur.take()
                    np.relation = self.read_relation(cur, rel_tag.value[0])
                    if np.relation is None:
                        cur.i = save
                        break
            elif tag.kind == "rowend" and np.ordinal is None and np.pronoun is None:
                cur.i += 1  # "the washer at the back": the first counted from the back
                np.ordinal = Ordinal(1, tag.value)
            elif tag.kind == "fromside" and np.ordinal is not None:
                cur.i += 1
                self._count_from(np.ordinal, tag.value)
            elif tag.kind == "fromside" and np.pronoun is None and np.ordinal is None:
                cur.i += 1  # "the nut from the left": the first from the left
                np.ordinal = Ordinal(1, None)
                self._count_from(np.ordinal, tag.value)
            elif tag.kind == "paren" and tag.value == "(":
                if not self.apposition(cur, np):
                    break
            elif tag.kind in ("prox", "ordnum", "extreme") and np.pronoun is None:
                if not self.ranked(cur, np):
                    break
            elif tag.kind == "side" and np.relation is None:
                cur.i += 1
                np.relation = self.side(tag)
            elif tag.kind == "participle" and cur.kind(1) in ("rel", "side"):
                cur.i += 1
                participle = True  # "the washers found inside the box": where they are
            elif tag.kind in ("relpron", "dem") and (tag.kind == "relpron" or cur.kind(1) == "cop"):
                save = cur.i
                cur.i += 1
                verb = cur.peek()  # "which are", "that are": said of several
                plural = "are" in tag.words or (verb is not None and verb.kind == "cop"
                                                and verb.words[0] == "are")
                if tag.kind == "dem" or cur.kind() == "cop":
                    cur.skip(frozenset({"cop"}))
                shared = plural and np.quantity == 1 and np.pronoun is None
                before = ({f: copy.deepcopy(getattr(np, f)) for f in _CLAUSE_FIELDS}
                          if shared else {})
                if not self.predicate(cur, np):
                    cur.i = save
                    break
                if shared:
                    cur.plural_clause[id(np)] = {
                        f: getattr(np, f) for f in _CLAUSE_FIELDS if getattr(np, f) != before[f]}
            else:
                break
        return np

    def read_relation(self, cur: Cursor, relation: str) -> Relation | None:
        """The anchor (and, for ``between``, the second anchor) of a relation whose word was
        just read; None (cursor where it was) when no anchor follows."""
        save = cur.i
        cur.depth += 1
        try:
            anchor = self.read(cur)
            if anchor is None:
                cur.i = save
                return None
            second = None
            comma = cur.kind() == "comma" and _is_and_tag(cur.peek(1))  # "the box, and …"
            if relation == "between" and (comma or _is_and_tag(cur.peek())):
                keep = cur.i
                cur.i += 2 if comma else 1
                second = self.read(cur)
                if second is None:
                    cur.i = keep
            if relation == "between":
                anchor, second = _two_anchors(anchor, second)
        finally:
            cur.depth -= 1
        if anchor.pronoun == "table" and relation == "in":
            relation = "on"  # "from the table", "in the table": on its surface
        out = self.relation(relation, anchor)
        out.second = second
        return out

    def ranked(self, cur: Cursor, np: NounPhrase) -> bool:
        """A rank said after the head or in a relative clause, with its optional ordinal:
        "closest to you", "the second furthest from you", "second from your left",
        "furthest to the right". Returns False (cursor unmoved) when none is said here."""
        save = cur.i
        rank: int | None = None
        tag = cur.peek()
        if tag is not None and tag.kind == "ordnum" and isinstance(tag.value, int):
            rank = tag.value
            cur.i += 1
            tag = cur.peek()
        if tag is None:
            cur.i = save
            return False
        if tag.kind == "prox":
            return self.proximity(cur, np, rank or 1)
        if tag.kind == "fromside" and rank is not None:
            cur.i += 1  # "second from your left"
            ordinal = Ordinal(rank)
            self._count_from(ordinal, tag.value)
            return self._set_ordinal(cur, np, ordinal)
        if tag.kind == "extreme" and (rank is not None or _is_extreme_after_head(tag)):
            cur.i += 1  # "furthest to your right", "the second leftmost"
            if rank is None and np.ordinal is not None and np.ordinal.side is None:
                if np.ordinal.frame == "last":  # "the last nut furthest to the left"
                    cur.notes.append("'last' and '" + tag.text + "': two ranks for one "
                                     "object; say one ('the nut furthest to the left')")
                rank = np.ordinal.rank  # "the second nut furthest to the left"
            return self._set_ordinal(cur, np, Ordinal(rank or 1, tag.value))
        cur.i = save
        return False

    @staticmethod
    def _set_ordinal(cur: Cursor, np: NounPhrase, ordinal: Ordinal) -> bool:
        if np.ordinal is not None and np.ordinal.side not in (None, ordinal.side):
            cur.notes.append("two ranks for one object ('the leftmost … second from the "
                             "right'): say one")
        np.ordinal = ordinal
        return True

    def proximity(self, cur: Cursor, np: NounPhrase, rank: int = 1) -> bool:
        """ "closest to you", "nearest the tray", "furthest away": the proximity tag at the
        cursor and its anchor (the robot when none is said) into ``np``."""
        tag = cur.take()
        relation, preposition = tag.value
        anchor: NounPhrase | None = None
        defaulted = False
        if preposition is not None or cur.kind() in ("you", "me") or (
                relation == "nearest" and cur.kind() in NP_START):
            anchor = self._anchor(cur)
            if anchor is None:
                cur.notes.append(f"'{tag.text}' what? say 'closest to you', 'furthest from the "
                                 "box'")
                return True
        else:
            anchor, defaulted = _robot(), True
        if np.proximity is not None and id(np.proximity) not in cur.defaulted:
            cur.notes.append("two distances for one object ('closest to you … furthest from "
                             "the box'): say one")
        np.proximity = Proximity(relation, anchor, rank)
        if defaulted:
            cur.defaulted.add(id(np.proximity))
        if tag.words[0] in _COMPARATIVES:
            cur.comparative.add(id(np.proximity))
        return True

    def late_anchor(self, cur: Cursor, np: NounPhrase) -> bool:
        """ "the farthest clip from you", "the nearest nut to me": the anchor of a proximity
        said before the head. Only a participant is taken: "the closest nut to the box" may
        be a destination ("take … to the box") or the anchor, and is refused."""
        assert np.proximity is not None
        tag = cur.peek()
        assert tag is not None
        wanted = ("from",) if np.proximity.relation == "furthest" else ("to",)
        if tag.words != wanted:
            return False
        if cur.kind(1) in ("you", "me"):
            cur.i += 1
            anchor = self._anchor(cur)
            assert anchor is not None
            cur.defaulted.discard(id(np.proximity))
            np.proximity.object = anchor
            return True
        if cur.kind(1) in NP_START:
            said = "closest to" if wanted == ("to",) else "furthest from"
            cur.notes.append(f"'{np.proximity.relation} … {tag.text} …': the anchor, or where "
                             f"it goes? say 'the nut {said} the box'")
        return False

    def _anchor(self, cur: Cursor) -> NounPhrase | None:
        cur.depth += 1
        try:
            return self.read(cur)
        finally:
            cur.depth -= 1

    def apposition(self, cur: Cursor, np: NounPhrase) -> bool:
        """ "the nut (the green one)": what the parentheses say about ``np``. Reads up to the
        closing parenthesis; returns False (cursor unmoved) when it is not a phrase about
        ``np`` whose words agree with it."""
        save = cur.i
        cur.i += 1
        cur.skip(frozenset({"filler", "comma"}))
        inner = self.read(cur) if cur.kind() in NP_START else None
        cur.skip(frozenset({"filler", "comma"}))
        if cur.kind() != "paren" or cur.peek().value != ")":  # type: ignore[union-attr]
            cur.i = save
            return False
        cur.i += 1
        if inner is None:
            return True  # "(please)", "(carefully)"
        if inner.type not in (None, np.type) or inner.pronoun not in (None, "that one", "it"):
            cur.i = save
            return False
        for key in (*ATTRS, "superlative", "ordinal", "relation"):
            mine, theirs = getattr(np, key), getattr(inner, key)
            if theirs is None:
                continue
            if mine is not None and mine != theirs:
                cur.i = save
                return False
            setattr(np, key, theirs)
        return True

    @staticmethod
    def _count_from(ordinal: Ordinal, value: tuple[str, str | None]) -> None:
        side, frame = value
        if ordinal.frame == "last":  # "the last nut from the left" is the first from the right
            side = _OPPOSITE.get(side, side)
            ordinal.frame = None
        ordinal.side = side
        if frame is not None:
            ordinal.frame = frame

    def predicate(self, cur: Cursor, np: NounPhrase) -> bool:
        """Read what a relative clause says after "that is": "[not] blue [and small]",
        "the smallest", "in the box". Returns whether it said anything."""
        said = False
        negate = False
        fresh = False  # a negation that has not yet applied to anything
        joined = False  # "… and": a further relation may follow
        placed = False  # the last thing negated was a place
        while True:
            tag = cur.peek()
            if tag is None:
                break
            if tag.kind in ("neg", "neither"):
                negate = fresh = True
            elif tag.kind in ("nor", "or") and negate and placed and cur.kind(1) == "det" \
                    and cur.peek(1).words == ("the",):  # type: ignore[union-attr]
                # "that is not next to the box or the tray": a second place left out ("or
                # a screw" is a type left out, as after any negation)
                not_negated(cur, ["two places"])
                break
            elif tag.kind in ("nor", "or") and negate:
                fresh = True
            elif tag.kind in ATTRS:
                if negate:
                    add_negated(np, tag.kind, tag.value)
                else:
                    setattr(np, tag.kind, tag.value)
                said = True
                fresh = placed = False
            elif tag.kind == "type" and negate and fresh:
                add_negated(np, "type", tag.value[0])
                said = True
                fresh = placed = False
            elif tag.kind == "super" and not negate:
                np.superlative = tag.value
                said = True
            elif tag.kind in ("prox", "ordnum", "extreme") and negate and fresh:
                # "that is red and not closest to you": read on, it was the nut closest
                # to you; a frame's negation holds no rank and no distance
                not_negated(cur, ["a distance" if tag.kind == "prox" else "a rank"])
                break
            elif tag.kind in ("prox", "ordnum", "extreme") and not negate:
                # "that is closest to you", "that is the second furthest from you", "that
                # is second from the right", "that is the furthest to the right"
                if not self.ranked(cur, np):
                    break
                said = True
                continue
            elif tag.kind == "det" and cur.kind(1) in ("rel", "side"):
                cur.unread.append(cur.i)  # "that is the to the right of …": a stray "the"
            elif tag.kind in ("det", "one", "filler"):
                pass
            elif (
                tag.kind in ("rel", "side")
                and (fresh or (not negate and (np.relation is None or joined)))
                and (tag.kind == "side" or tag.value[1] in ("at", "src"))
            ):
                cur.i += 1
                if tag.kind == "side":
                    relation: Relation | None = self.side(tag)
                else:
                    relation = self.read_relation(cur, tag.value[0])
                if relation is None:
                    return said
                cur.fixed.add(id(relation))
                placed = fresh
                if fresh:
                    negate_relation(cur, np, relation)
                elif np.relation is None:
                    np.relation = relation
                else:  # "that is behind the clip and next to the washer"
                    np.relations = [*(np.relations or []), relation]
                said = True
                fresh = joined = False
                continue
            elif tag.kind == "participle" and cur.kind(1) in ("rel", "side", "prox"):
                pass  # "that is located on your left and positioned closest to me"
            elif (
                tag.kind in ("comma", "conj", "except")
                and tag.value in (None, "and")
                and said
                and cur.kind(1) in ("neg", "cop", "rel", "side", "prox", "participle", *ATTRS)
            ):
                # "that is red except big": what follows "except" is left out
                negate = fresh = tag.kind == "except"
                joined = True
            elif tag.kind == "cop" and said:
                pass
            else:
                break
            cur.i += 1
        return said

    @staticmethod
    def relation(relation: str, anchor: NounPhrase) -> Relation:
        """A relation to ``anchor``; in the operator's frame when the anchor is "me"."""
        frame = "operator" if (anchor.pronoun == "me" and relation in VIEW_RELATIONS) else None
        return Relation(relation, anchor, frame=frame)

    @staticmethod
    def side(tag: Tag) -> Relation:
        """The relation of a ``side`` tag ("on my left", "on the right")."""
        relation, anchor, frame = tag.value
        return Relation(relation, NounPhrase(pronoun=anchor, quantity=None), frame=frame)


def add_negated(np: NounPhrase, key: str, value: str) -> None:
    """Add one value that must not hold; a second colour or type makes a list under
    ``colors`` / ``types`` ("neither red nor blue")."""
    negated = dict(np.negated or {})
    plural = {"color": "colors", "type": "types"}.get(key)
    if plural is not None and (key in negated or plural in negated):
        values = list(negated.pop(plural, None) or [negated.pop(key)])
        if value not in values:
            values.append(value)
        if len(values) > 1:
            negated[plural] = values
        else:  # the same value said twice ("not the red nut or the red screw")
            negated[key] = values[0]
    else:
        negated[key] = value
    np.negated = negated


_PART_OF_REFERENTS = ("'{}': I cannot pick out part of what was mentioned before; name the "
                      "ones you mean ('the red nut', 'the two nuts on the left'), or say 'all "
                      "of them'")


def _said(cur: Cursor, start: int) -> str:
    """The words read from ``start`` up to the cursor, as written."""
    return " ".join(w for t in cur.tags[start:cur.i] for w in t.words)


def _attribute_word(key: str) -> str:
    """The word of a phrase's attribute key: ``colour`` for ``color``/``colors``."""
    return "colour" if key in ("color", "colors") else key


def negate(target: NounPhrase, other: NounPhrase) -> list[str]:
    """Put what ``other`` says into ``target.negated``.

    Returns what of ``other`` a negation cannot say ("a rank": "except the leftmost one", "a
    distance": "not the one closest to the box", "a second place"), for the caller to refuse:
    leaving it out would leave out too little.
    """
    lost = []
    said = [a for a in ATTRS if getattr(other, a) is not None] + (["colors"] if other.colors
                                                                  else [])
    if isinstance(other.quantity, int) and other.quantity > 1:
        lost.append("a number")  # "except two nuts": which two is not said
    elif (other.type is None and other.pronoun is None and other.noun is None and not said
          and other.relation is None and other.superlative is None and other.ordinal is None
          and other.proximity is None and not other.negated):
        lost.append("a number")  # "except one": which one is not said
    if other.negated:
        # "not red and not in the box" read as one phrase, or "except the red one not in the
        # box": which of the two is meant is not said
        lost.append("a second 'not' inside the first")
    if said and other.relation is not None and other.pronoun is None:
        # "except the red one in the box": not red and not in the box would leave out more
        lost.append(f"its {_attribute_word(said[0])} and a place together")
    if other.type is not None and other.type != target.type and said:
        # "everything but the red nut": not red and not a nut would leave out every red
        # object and every nut; the negation cannot say "not a red nut"
        lost.append(f"a type and its {_attribute_word(said[0])} together")
    if other.pronoun is not None and other.type is None and not any(
            getattr(other, a) for a in ATTRS):
        if other.relation is not None and other.pronoun in ("them", "that one"):
            # "except those in the box": what is in the box
            _leave_out_place(target, other.relation, lost)
        else:
            target.negated = {**(target.negated or {}), "pronoun": other.pronoun}
    for key in ATTRS:
        value = getattr(other, key)
        if value is not None:
            add_negated(target, key, value)
    for color in other.colors or []:
        add_negated(target, "color", color)
    if other.type is not None and other.type != target.type:
        add_negated(target, "type", other.type)
    if other.superlative is not None:
        target.negated = {**(target.negated or {}), "superlative": other.superlative}
    if other.relation is not None and other.pronoun is None:
        if other.type in (None, target.type) or (target.negated or {}).get("relation"):
            _leave_out_place(target, other.relation, lost)  # "except the nut in the box"
        else:
            lost.append("a type and a place together")
    if other.ordinal is not None:
        lost.append("a rank")
    if other.proximity is not None:
        lost.append("a distance")
    if other.relations:
        lost.append("a second place")
    return lost


def not_negated(cur: Cursor, lost: list[str]) -> None:
    """The note for what ``negate`` could not leave out."""
    if lost:
        cur.notes.append(f"I cannot leave out an object by {lost[0]}: say which ones to take "
                         "instead ('the nuts on the tray')")


def negate_relation(cur: Cursor, np: NounPhrase, relation: Relation) -> None:
    """Leave out what stands in ``relation``; a second negated relation is refused."""
    lost: list[str] = []
    _leave_out_place(np, relation, lost)
    not_negated(cur, lost)


def _leave_out_place(np: NounPhrase, relation: Relation, lost: list[str]) -> None:
    """``relation`` as what ``np`` must not stand in, or "two places" in ``lost`` when it has
    one already (a frame's negation holds one: "not in the box and not next to the screw"
    cannot be said)."""
    if (np.negated or {}).get("relation") is not None:
        lost.append("two places")
    else:
        np.negated = {**(np.negated or {}), "relation": relation}


def pronoun_with_relation(np: NounPhrase | None, fixed: set[int]) -> bool:
    """True when a pronoun phrase somewhere in ``np`` (itself or an anchor) still has a
    relation that is not only where it comes from: "them in the box", "the table to the
    right". The frame cannot say it (a pronoun phrase has no relation), so the instruction
    is not understood as said. "pick it from the box" only repeats where "it" is."""
    if np is None:
        return False
    if np.pronoun is not None and any(id(r) not in fixed for r in np.all_relations()):
        return True
    return any(pronoun_with_relation(r.object, fixed) or pronoun_with_relation(r.second, fixed)
               for r in np.all_relations())


def _robot() -> NounPhrase:
    """The robot as an anchor: the participant a proximity is measured from when none is
    said ("the nearest nut")."""
    return NounPhrase(pronoun="you", quantity=None)


def _is_extreme_after_head(tag: Tag) -> bool:
    """ "the screw furthest to your right", "the nut far left": extremes that may follow
    their head (one-word ones, "top", "left", only stand before it)."""
    return len(tag.words) > 1 and tag.words[0] in ("furthest", "farthest", "far", "most")


def _headless(cur: Cursor, modifiers: list[Tag]) -> None:
    """A phrase without a head may rest on an adjective ("the red", "the biggest", "the
    leftmost"); a word that also names a part of something ("the top", "the upper", "the
    left", "the first") is no object."""
    if any(t.kind in ("color", "size", "shape", "super", "prox", "unknown") for t in modifiers):
        return
    loose = [t for t in modifiers if t.kind in ("extreme", "ordnum")
             and not t.words[-1].endswith("most") and not _is_extreme_after_head(t)]
    if loose:
        cur.notes.append(f"'the {' '.join(w for t in modifiers for w in t.words)}' names no "
                         "object: say which one ('the top nut', 'the leftmost one')")


def _two_anchors(first: NounPhrase, second: NounPhrase | None
                 ) -> tuple[NounPhrase, NounPhrase | None]:
    """The anchors of "between": "between the green and blue screws" is a green screw and a
    blue one; "between a yellow and an orange clip" gives the first the second's head."""
    if second is None and first.colors and len(first.colors) == 2 and first.pronoun is None:
        one, two = copy.deepcopy(first), copy.deepcopy(first)
        one.colors = two.colors = None
        one.color, two.color = first.colors
        one.quantity = two.quantity = 1
        return one, two
    if second is not None:
        for a, b in ((first, second), (second, first)):
            if a.type is None and a.noun is None and a.pronoun is None and b.type is not None:
                a.type = b.type
    return first, second


def _is_and_tag(tag: Tag | None) -> bool:
    return tag is not None and tag.kind == "conj" and tag.value == "and"


def operator_frame(relation: Relation | None) -> None:
    """Mark every view-dependent relation of a chain as seen from the operator."""
    while relation is not None:
        if relation.relation in VIEW_RELATIONS:
            relation.frame = "operator"
        relation = relation.object.relation


_VIEW_SIDES = ("left", "right", "front", "back")


def operator_view(np: NounPhrase) -> None:
    """What "from my point of view" turns round in a phrase: its view-dependent relations,
    those it negates ("the nut not left of the box") and a row counted from a side ("the
    leftmost nut")."""
    for relation in np.all_relations():
        operator_frame(relation)
    negated = (np.negated or {}).get("relation")
    if isinstance(negated, Relation):
        operator_frame(negated)
    if np.ordinal is not None and np.ordinal.frame is None and np.ordinal.side in _VIEW_SIDES:
        np.ordinal.frame = "operator"
