"""Frames: what an instruction says, as roles (docs/interfaces.md, ``semmem parse``).

A ``Frame`` holds the addressee and one ``Step`` per action; each step has an object noun
phrase and an optional destination. All values are the ontology's own terms.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any, Literal

Quantity = int | Literal["all"]


@dataclass
class Relation:
    """A spatial relation to an anchor: ``{"relation": "left_of", "object": NP}``.

    Attributes:
        relation: ``in``, ``on``, ``next_to``, ``left_of``, ``right_of``, ``behind``,
            ``in_front_of``, or ``to`` for a bare destination.
        object: the anchor noun phrase.
        frame: whose point of view the relation is seen from: None for the robot's (the
            default of docs/interfaces.md), ``"operator"`` for the operator's, who faces the robot
            ("on my left", "left of the box from my point of view"). Written to JSON only
            when set.
    """

    relation: str
    object: NounPhrase
    frame: str | None = None
    second: NounPhrase | None = None

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {"relation": self.relation, "object": self.object.to_json()}
        if self.second is not None:
            out["second"] = self.second.to_json()
        if self.frame is not None:
            out["frame"] = self.frame
        return out


@dataclass
class Ordinal:
    """A position in a row: "the second nut from the left" is ``Ordinal(2, "left")``.

    Attributes:
        rank: 1 for the first ("leftmost", "the top clip"), 2 for the second …
        side: where counting starts: ``left``, ``right``, ``front`` (nearest the robot),
            ``back``, ``top`` (highest), ``bottom``; None when not said ("the second nut").
        frame: ``"operator"`` when left/right are the operator's ("from my left").
    """

    rank: int
    side: str | None = None
    frame: str | None = None

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {"rank": self.rank}
        if self.side is not None:
            out["from"] = self.side
        if self.frame is not None:
            out["frame"] = self.frame
        return out


@dataclass
class Proximity:
    """A superlative over distance: "the bolt nearest you", "the clip furthest from the box".

    Attributes:
        relation: ``nearest`` or ``furthest``.
        object: the anchor: a phrase, or a participant (``{"pronoun": "you"}``: the robot, the
            anchor when none is said; ``{"pronoun": "me"}``: the operator).
        rank: 1 for the nearest (furthest), 2 for the second nearest …
    """

    relation: str
    object: NounPhrase
    rank: int = 1

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {"relation": self.relation, "object": self.object.to_json()}
        if self.rank != 1:
            out["rank"] = self.rank
        return out


@dataclass
class NounPhrase:
    """A reference to objects: every field optional, None when not said.

    Attributes:
        type: ontology class local name, or None when the noun is unknown or absent.
        color: colour term.
        size: size term.
        shape: shape term.
        quantity: 1, an integer, or ``"all"``; None for a pronoun.
        superlative: ``"biggest"`` or ``"smallest"``.
        relation: a relation to an anchor noun phrase.
        pronoun: ``"it"``, ``"them"`` when the phrase refers back; ``"that one"`` (a
            demonstrative: "this nut", "that one"; ``"them"`` with a type or attributes:
            "those screws"), ``"same"`` ("the same box"); ``"you"`` (the robot), ``"me"``
            (the operator) and ``"table"`` (the work table) for the known referents that are
            no scene objects.
        negated: what must not hold, e.g. ``{"color": "blue"}``; also ``relation`` (a
            ``Relation``), ``colors`` and ``types`` (lists: "neither red nor blue").
        noun: the noun as written (lowercased), kept for questions about unknown nouns.
        colors: two or more colour terms, any of which fits ("the red and blue nuts");
            ``color`` is then None.
        ordinal: a position in a row ("the second nut from the left", "the leftmost clip").
        relations: further relations that must hold too ("the object left of the nut from
            the tray": ``relation`` left of the nut, ``relations`` in the tray).
        proximity: the nearest or furthest of what fits, from an anchor ("the nut closest to
            you").
        definite: a number said of particular objects ("the two nuts", "both nuts", "all
            three nuts"): exactly those are meant, so grounding asks which when more fit (for
            "two nuts" any two do). Not part of the JSON frame, whose ``quantity`` is the
            same either way.
    """

    type: str | None = None
    color: str | None = None
    size: str | None = None
    shape: str | None = None
    quantity: Quantity | None = 1
    superlative: str | None = None
    relation: Relation | None = None
    pronoun: str | None = None
    negated: dict[str, Any] | None = None
    noun: str | None = None
    colors: list[str] | None = None
    ordinal: Ordinal | None = None
    relations: list[Relation] | None = None
    proximity: Proximity | None = None
    definite: bool = False

    def to_json(self) -> dict[str, Any]:
        """The JSON form of docs/interfaces.md: a pronoun phrase is ``{"pronoun": …}`` with
        what was said about it (attributes, a type, a number: "these three nuts")."""
        if self.pronoun is not None:
            out: dict[str, Any] = {"pronoun": self.pronoun}
            if self.negated:
                out["negated"] = _negated_json(self.negated)
            for key in ("color", "size", "shape", "type"):
                value = getattr(self, key)
                if value is not None:
                    out[key] = value
            if isinstance(self.quantity, int) and self.quantity > 1:
                out["quantity"] = self.quantity  # "these three nuts"
            return out
        out = {"type": self.type}
        if self.color is not None:
            out["color"] = self.color
        if self.colors:
            out["colors"] = list(self.colors)
        for key in ("size", "shape"):
            value = getattr(self, key)
            if value is not None:
                out[key] = value
        out["quantity"] = self.quantity
        if self.superlative is not None:
            out["superlative"] = self.superlative
        if self.ordinal is not None:
            out["ordinal"] = self.ordinal.to_json()
        if self.relation is not None:
            out["relation"] = self.relation.to_json()
        if self.relations:
            out["relations"] = [r.to_json() for r in self.relations]
        if self.proximity is not None:
            out["proximity"] = self.proximity.to_json()
        if self.negated:
            out["negated"] = _negated_json(self.negated)
        return out

    def all_relations(self) -> list[Relation]:
        """``relation`` and ``relations``, in order."""
        return ([self.relation] if self.relation is not None else []) + list(self.relations or [])


def _negated_json(negated: dict[str, Any]) -> dict[str, Any]:
    return {k: (v.to_json() if isinstance(v, Relation) else list(v) if isinstance(v, list) else v)
            for k, v in negated.items()}


@dataclass
class Step:
    """One action of an instruction.

    Attributes:
        action: the action term (``pick``, ``place``); None only in a correction ("not that
            one, the red one"), whose action is the one of the instruction it corrects.
        object: what is acted on.
        destination: where it goes, for placing.
    """

    action: str | None
    object: NounPhrase | None
    destination: Relation | None = None

    def to_json(self) -> dict[str, Any]:
        return {
            "action": self.action,
            "object": self.object.to_json() if self.object is not None else None,
            "destination": self.destination.to_json() if self.destination else None,
        }


@dataclass
class Frame:
    """A parsed instruction.

    Attributes:
        instruction: the text as given.
        ok: False when no action could be recognised.
        actor: the addressed robot type (``YuMi``), or None when nobody was addressed.
        steps: the actions, in order.
        unknown: content words the memory does not know, lowercased.
        error: why ``ok`` is False, in words, or None.
        correction: True when the instruction corrects the previous one ("no, the red one",
            "not that one, the red one"); written to JSON only when True.
        corrections: spelling corrections applied, ``(as written, read as)``; written to JSON
            (``[{"word": …, "read": …}]``) only when there are some.
        suggestions: unknown words that are close to a known word whose meaning differs
            ("slide" is not "side"): ``{word: known word}``, for the question; written to
            JSON only when there are some.
    """

    instruction: str
    ok: bool
    actor: str | None = None
    steps: list[Step] = field(default_factory=list)
    unknown: list[str] = field(default_factory=list)
    error: str | None = None
    correction: bool = False
    corrections: list[tuple[str, str]] = field(default_factory=list)
    suggestions: dict[str, str] = field(default_factory=dict)

    def to_json(self) -> dict[str, Any]:
        out: dict[str, Any] = {
            "instruction": self.instruction,
            "ok": self.ok,
            "actor": self.actor,
            "steps": [s.to_json() for s in self.steps],
            "unknown": list(self.unknown),
        }
        if self.correction:
            out["correction"] = True
        if self.corrections:
            out["corrections"] = [{"word": w, "read": r} for w, r in self.corrections]
        if self.suggestions:
            out["suggestions"] = dict(self.suggestions)
        if self.error is not None:
            out["error"] = self.error
        return out
