"""What a frame must say before anything may act on it: the check that both the parser (on its
own output) and grounding (on every frame it is given) make, so that a slip of one cannot
reach the robot.

A step of an action has an object; a destination names a thing by a type, a word, an
attribute or a referent; every phrase inside a frame (anchors of relations, of proximities,
the second anchor of "between") names something, and ranks its objects at most once (a row, a
size or a distance: grounding applies one); relations and proximities are ones grounding
evaluates. ``problems`` lists what is wrong, in words the operator can act on.
"""

from __future__ import annotations

from collections.abc import Iterator

from semmem.language.frames import Frame, NounPhrase, Relation

#: Relations a frame may hold (docs/interfaces.md).
RELATIONS = frozenset({"in", "on", "next_to", "left_of", "right_of", "behind", "in_front_of",
                       "above", "under", "between", "to"})
PROXIMITIES = frozenset({"nearest", "furthest"})
PRONOUNS = frozenset({"it", "them", "that one", "same", "you", "me", "table"})
_ATTRIBUTES = ("color", "colors", "size", "shape")


def problems(frame: Frame) -> list[str]:
    """What makes ``frame`` unfit to act on (empty: nothing); a frame that is not ok has
    nothing to check."""
    if not frame.ok:
        return []
    out: list[str] = []
    for index, step in enumerate(frame.steps, start=1):
        where = f"step {index}" if len(frame.steps) > 1 else "the instruction"
        if step.object is None and step.action is None:
            out.append(f"the correction in {where} says nothing about what is meant")
        elif step.object is None:
            out.append(f"'{step.action}' in {where} has no object: say what to "
                       f"{step.action} ('{step.action} the nut')")
        else:
            out.extend(_phrase_problems(step.object, where, role="object"))
        if step.destination is not None:
            out.extend(_relation_problems(step.destination, where))
            if not _names_something(step.destination.object, strict=True):
                out.append(f"the destination in {where} names no object: say where it goes "
                           "('in the box', 'next to the tray')")
    return out


def _relation_problems(relation: Relation, where: str) -> Iterator[str]:
    if relation.relation not in RELATIONS:
        yield f"'{relation.relation}' in {where} is no relation I can evaluate"
    yield from _phrase_problems(relation.object, where, role="anchor")
    if relation.second is not None:
        yield from _phrase_problems(relation.second, where, role="anchor")


def _phrase_problems(np: NounPhrase, where: str, role: str) -> Iterator[str]:
    if not _names_something(np, strict=False):
        yield f"a phrase in {where} names no object (the {role} of nothing): name it"
    if np.pronoun is not None and np.pronoun not in PRONOUNS:
        yield f"'{np.pronoun}' in {where} refers to nothing I know"
    if sum(x is not None for x in (np.ordinal, np.superlative, np.proximity)) > 1:
        yield f"a phrase in {where} ranks its object twice (by row, size or distance): say one"
    for relation in np.all_relations():
        yield from _relation_problems(relation, where)
    negated = (np.negated or {}).get("relation")
    if isinstance(negated, Relation):
        yield from _relation_problems(negated, where)
    if np.proximity is not None:
        if np.proximity.relation not in PROXIMITIES or np.proximity.rank < 1:
            yield f"'{np.proximity.relation}' in {where} is no distance I can evaluate"
        yield from _phrase_problems(np.proximity.object, where, role="anchor")


def _names_something(np: NounPhrase, strict: bool) -> bool:
    """Whether ``np`` says what it refers to: a type, a pronoun, an unknown noun (asked about)
    or an attribute; unless ``strict`` (a destination), also a rank ("the leftmost", "the
    biggest", "the closest"), a relation ("the one next to the box") or "other"."""
    if np.type is not None or np.pronoun is not None or np.noun is not None:
        return True
    if any(getattr(np, a) for a in _ATTRIBUTES):
        return True
    if strict:
        return False
    return (np.superlative is not None or np.ordinal is not None or np.proximity is not None
            or np.relation is not None  # "the one next to the box"
            or bool(np.negated))  # "the other" (one)
