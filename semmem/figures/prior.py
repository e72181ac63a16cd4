"""Figure (a), the prior knowledge: the is-tree of object and robot types, each type's
has-structure as the ontology states it (``some`` restrictions as has-links to the quality
they range over, ``value`` restrictions and the dimensions of its recognition signatures as
rows of its box), and the action individuals that link a robot type and an object type
(and a destination type) to a skill.
"""

from __future__ import annotations

import re
from collections import defaultdict
from collections.abc import Iterable, Sequence
from dataclasses import dataclass

from semmem.figures.model import (
    Figure,
    Node,
    Row,
    action_id,
    quality_id,
    skill_id,
    type_id,
)
from semmem.figures.options import FigureOptions
from semmem.memory.terms import local_name
from semmem.memory.vocabulary import ActionInfo, Vocabulary
from semmem.records import Signature

ROOTS = ("PhysicalObject", "Robot")
PROPERTY_WORDS = {"hasColor": "has colour", "hasSize": "has size", "hasShape": "has shape",
                  "hasPose": "has pose", "hasDimensions": "has dimensions"}
QUALITY_ROWS = {"Pose": ["position x, y, z (m)", "roll, pitch, yaw (rad)"],
                "Dimensions": ["extents x, y, z (m)"]}


@dataclass(frozen=True)
class Restriction:
    """One has-restriction stated on a type: ``Nut hasShape value hexagonal``."""

    type: str
    prop: str
    kind: str  # "some" | "value"
    value: str


def restrictions(rows: Iterable[Sequence[object]]) -> list[Restriction]:
    """The rows of the ``type_values`` query as restrictions, sorted."""
    found = {Restriction(local_name(str(c)), local_name(str(p)), str(k), local_name(str(v)))
             for c, p, k, v in rows}
    return sorted(found, key=lambda r: (r.type, r.prop, r.kind, r.value))


def property_words(prop: str) -> str:
    """``hasColor`` -> ``has colour``; another has-property by its camel-case words."""
    if prop in PROPERTY_WORDS:
        return PROPERTY_WORDS[prop]
    return re.sub(r"(?<!^)(?=[A-Z])", " ", prop).lower()


def shown_types(vocab: Vocabulary, options: FigureOptions) -> list[str]:
    """The types figure (a) draws: the object and robot types with their ancestors, cut to
    ``options.depth`` levels, or around ``options.focus`` (its ancestors, and its subtypes to
    ``depth`` levels below it); parents before children."""
    every = [c for c in vocab.parents if any(vocab.is_a(c, r) for r in ROOTS)]
    keep = {a for c in every for a in vocab.ancestors(c)}
    depth = levels(vocab, keep)
    if options.focus is not None:
        focus = options.focus
        below = {c for c in keep if vocab.is_a(c, focus)
                 and (options.depth is None or (vocab.distance(c, focus) or 0) <= options.depth)}
        keep = set(vocab.ancestors(focus)) | below
    elif options.depth is not None:
        keep = {c for c in keep if depth[c] <= options.depth}
    return sorted(keep, key=lambda c: (depth.get(c, 0), c))


def levels(vocab: Vocabulary, classes: set[str]) -> dict[str, int]:
    """Each class's level in the tree of ``classes``: 0 for a root (no parent among them),
    else one more than its nearest parent's. Classes that are each other's parents (named
    equivalents) take the level of the first reached; a ring of them with no root, 0."""
    depth = {c: 0 for c in classes if not any(p in classes for p in vocab.parents.get(c, ()))}
    frontier = sorted(depth)
    while frontier:
        reached = []
        for cls in frontier:
            for child in vocab.children(cls):
                if child in classes and child not in depth:
                    depth[child] = depth[cls] + 1
                    reached.append(child)
        frontier = reached
    return {c: depth.get(c, 0) for c in classes}


def dimension_row(signatures: Sequence[Signature]) -> Row | None:
    """``dimensions 15 x 13 x 7 mm`` (ranges over several signatures), or None."""
    if not signatures:
        return None
    axes = list(zip(*((s.long_side, s.short_side, s.height) for s in signatures), strict=True))
    parts = []
    for values in axes:
        low, high = min(values) * 1000, max(values) * 1000
        parts.append(f"{low:.0f}" if round(low) == round(high) else f"{low:.0f}-{high:.0f}")
    seen = "" if any(s.source == "model" for s in signatures) else " (seen)"
    return Row(f"dimensions {' x '.join(parts)} mm{seen}")


def applicable_actions(vocab: Vocabulary, cls: str) -> list[str]:
    """The action individuals whose object type ``cls`` is (or is a kind of)."""
    return [a.name for a in vocab.actions if vocab.is_a(cls, a.object_type)]


def add_prior(figure: Figure, vocab: Vocabulary, rows: Iterable[Sequence[object]],
              options: FigureOptions, learned: frozenset[str] = frozenset()) -> list[str]:
    """Add figure (a)'s boxes and links to ``figure``; returns the types drawn.

    Args:
        figure: what it is added to.
        vocab: the prior knowledge.
        rows: the rows of the ``type_values`` query (the has-restrictions).
        options: what to draw.
        learned: the classes learned in dialogue or by demonstration.
    """
    types = shown_types(vocab, options)
    kept = set(types)
    stated = defaultdict(list)
    for r in restrictions(rows):
        if r.type in kept:
            stated[r.type].append(r)
    for cls in types:
        figure.add_node(type_node(vocab, cls, stated[cls], cls in learned))
        for parent in vocab.parents.get(cls, ()):
            if parent in kept:
                figure.add_edge(type_id(cls), type_id(parent), "is")
        for r in stated[cls]:
            if r.kind == "some":
                figure.add_node(quality_node(vocab, r.value))
                figure.add_edge(type_id(cls), quality_id(r.value), "has",
                                property_words(r.prop))
    if options.actions:
        for action in shown_actions(vocab, kept, options):
            add_action(figure, action, kept)
    return types


def type_node(vocab: Vocabulary, cls: str, stated: Sequence[Restriction],
              learned: bool = False) -> Node:
    """A type's box: its name, its label where it differs, its value restrictions and its
    dimensions."""
    rows: list[Row] = []
    label = vocab.labels.get(cls)
    if label and label.lower() != cls.lower():
        rows.append(Row(f"\u201c{label}\u201d"))
    for r in stated:
        if r.kind == "value":
            rows.append(Row(f"{property_words(r.prop)} = {r.value}",
                            vocab.colors.get(r.value)))
    dims = dimension_row(vocab.signatures_of(cls))
    if dims is not None:
        rows.append(dims)
    if learned:
        rows.append(Row("learned"))
    data = {"type": cls, "label": label or cls, "parents": list(vocab.parents.get(cls, ())),
            "children": vocab.children(cls), "actions": applicable_actions(vocab, cls),
            "has": [f"{property_words(r.prop)} {r.kind} {r.value}" for r in stated],
            "learned": learned, "instances": []}
    return Node(type_id(cls), "type", cls, rows, data=data)


def quality_node(vocab: Vocabulary, quality: str) -> Node:
    """A quality's box with its values: colours with their swatches, sizes with their
    bounds, the shape terms."""
    rows: list[Row]
    if quality == "Color":
        rows = [Row(f"{term}  {srgb.lower()}", srgb) for term, srgb in sorted(vocab.colors.items())]
    elif quality == "Size":
        rows = [Row(f"{term}: {_bounds(low, high)}")
                for term, (low, high) in sorted(vocab.sizes.items(), key=lambda kv: kv[1])]
    elif quality == "Shape":
        rows = [Row(term) for term in sorted(vocab.shapes)]
    else:
        rows = [Row(t) for t in QUALITY_ROWS.get(quality, [])]
    return Node(quality_id(quality), "quality", quality, rows,
                data={"quality": quality, "values": [r.text for r in rows]})


def _bounds(low: float, high: float) -> str:
    if low <= 0:
        return f"largest extent under {high * 1000:.0f} mm"
    return f"largest extent {low * 1000:.0f} mm to {high * 1000:.0f} mm"


def shown_actions(vocab: Vocabulary, kept: set[str], options: FigureOptions
                  ) -> list[ActionInfo]:
    """The action individuals whose object type is drawn (with a focus: those that apply to
    the focus or its subtypes; with a robot type as the focus, those it can perform)."""
    focus = options.focus
    if focus is not None and vocab.is_a(focus, "Robot"):
        return [a for a in vocab.actions
                if any(vocab.is_a(t, focus) or vocab.is_a(focus, t) for t in a.actor_types)]
    return [a for a in vocab.actions if a.object_type in kept and (
        focus is None or vocab.is_a(focus, a.object_type) or vocab.is_a(a.object_type, focus))]


def add_action(figure: Figure, action: ActionInfo, kept: set[str]) -> None:
    """An action individual's box, its links to its actor, object and destination types and
    to its skill."""
    rows = [Row(f"a {action.action_class}")]
    rows.extend(Row(f"{role} type {t} (not drawn)") for role, types in (
        ("robot", action.actor_types), ("object", (action.object_type,)),
        ("destination", action.destination_types)) for t in types if t not in kept)
    if action.learned:
        rows.append(Row("learned"))
    figure.add_node(Node(action_id(action.name), "action", action.name, rows, data={
        "action": action.name, "class": action.action_class, "skill": action.skill,
        "actor_types": list(action.actor_types), "object_type": action.object_type,
        "destination_types": list(action.destination_types), "learned": action.learned}))
    for actor in action.actor_types:
        if actor in kept:
            figure.add_edge(action_id(action.name), type_id(actor), "actor")
    figure.add_edge(action_id(action.name), type_id(action.object_type), "object")
    for destination in action.destination_types:
        if destination in kept:
            figure.add_edge(action_id(action.name), type_id(destination), "destination")
    figure.add_node(Node(skill_id(action.skill), "skill", action.skill, [Row("skill")],
                         data={"skill": action.skill}))
    figure.add_edge(action_id(action.name), skill_id(action.skill), "skill")
