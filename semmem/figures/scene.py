"""Figure (b), the scene graph: each scene individual with its type (instance-of), colour,
size and pose, and the relations grounding computes between them (in, on, next to:
``semmem.grounding.geometry.holds``, the same test an instruction's "in the box" uses).

Beyond ``limit`` individuals the figure stays readable by grouping: the individuals that the
episode shown involves are still drawn one by one, every other one is counted in one box per
type (how many, by colour and size), and the figure's notes say how many were grouped.
"""

from __future__ import annotations

import math
from collections import Counter, defaultdict
from collections.abc import Mapping, Sequence

from semmem.figures.model import Figure, Node, Row, group_id, object_id, type_id
from semmem.figures.options import FigureOptions
from semmem.grounding import geometry
from semmem.memory.vocabulary import Vocabulary
from semmem.records import SceneObject

UNKNOWN_TYPE = "NewObject"
RELATIONS = ("in", "on", "next_to")
RELATION_WORDS = {"in": "in", "on": "on", "next_to": "next to"}
MAX_RELATIONS = 60  # relation links drawn; "next to" ones are left out first
MAX_GROUP_NAMES = 200  # names a group's data lists for the page


def pose_row(obj: SceneObject) -> Row:
    """``at (0.36, 0.10, 0.00) m, yaw 17°``."""
    x, y, z = obj.position
    yaw = math.degrees(obj.orientation[2])
    turn = f", yaw {yaw:.0f}\u00b0" if abs(yaw) >= 0.5 else ""
    return Row(f"at ({x:.2f}, {y:.2f}, {z:.2f}) m{turn}")


def value_rows(obj: SceneObject, vocab: Vocabulary, values: Sequence[str]) -> list[Row]:
    """The rows of an individual's box, in the order ``values`` names them."""
    rows: list[Row] = []
    for kind in values:
        if kind == "color" and obj.color:
            rows.append(Row(obj.color, vocab.colors.get(obj.color)))
        elif kind == "size" and obj.size:
            rows.append(Row(obj.size))
        elif kind == "shape" and obj.shape:
            rows.append(Row(obj.shape))
        elif kind == "pose":
            rows.append(pose_row(obj))
        elif kind == "dimensions" and obj.dimensions:
            rows.append(Row(" x ".join(f"{v * 1000:.0f}" for v in obj.dimensions) + " mm"))
    if obj.label:
        rows.append(Row(f"\u201c{obj.label}\u201d"))
    return rows


def scene_types(vocab: Vocabulary, objects: Sequence[SceneObject],
                robots: Mapping[str, str]) -> list[str]:
    """The types of the individuals with all their ancestors."""
    used = {o.type for o in objects} | set(robots.values())
    return sorted({a for t in used if t in vocab.parents for a in vocab.ancestors(t)})


def add_scene(figure: Figure, vocab: Vocabulary, objects: Sequence[SceneObject],
              robots: Mapping[str, str], options: FigureOptions, *,
              keep: frozenset[str] = frozenset()) -> None:
    """Add figure (b)'s boxes and links to ``figure`` (whose type boxes are there already,
    or are added here as plain boxes).

    Args:
        figure: what it is added to.
        vocab: the prior knowledge.
        objects: the scene's objects.
        robots: the scene's robots, name -> type.
        options: what to draw (``limit``, ``values``, ``focus``).
        keep: individuals drawn one by one whatever the limit (an episode's).
    """
    if options.focus is not None:
        objects = [o for o in objects if vocab.is_a(o.type, options.focus)]
        robots = {n: t for n, t in robots.items() if vocab.is_a(t, options.focus)}
    for cls in scene_types(vocab, objects, robots):
        if type_id(cls) not in figure.nodes:
            figure.add_node(Node(type_id(cls), "type", cls, data={
                "type": cls, "label": vocab.labels.get(cls, cls),
                "parents": list(vocab.parents.get(cls, ())), "instances": []}))
    for cls in scene_types(vocab, objects, robots):
        for parent in vocab.parents.get(cls, ()):
            if type_id(parent) in figure.nodes:
                figure.add_edge(type_id(cls), type_id(parent), "is")
    for name, cls in sorted(robots.items()):
        figure.add_node(Node(object_id(name), "individual", name, [Row(f"a {cls}")],
                             data={"name": name, "type": cls, "robot": True}))
        figure.add_edge(object_id(name), type_id(cls), "instance-of")
        _note_instance(figure, vocab, cls, name)
    drawn, grouped = split(objects, options.limit, keep)
    for obj in drawn:
        kind = "unknown" if obj.type == UNKNOWN_TYPE else "individual"
        figure.add_node(Node(object_id(obj.name), kind, obj.name,
                             value_rows(obj, vocab, options.values), data=obj.to_json()))
        figure.add_edge(object_id(obj.name), type_id(obj.type), "instance-of")
        _note_instance(figure, vocab, obj.type, obj.name)
    for cls, members in sorted(grouped.items()):
        figure.add_node(group_node(cls, members))
        figure.add_edge(group_id(cls), type_id(cls), "instance-of",
                        f"instance-of \u00d7{len(members)}")
        for o in members:
            _note_instance(figure, vocab, cls, o.name)
    if grouped:
        count = sum(len(m) for m in grouped.values())
        figure.notes.append(
            f"{len(objects):,} scene objects: {len(drawn):,} drawn one by one, {count:,} "
            f"grouped by type into {len(grouped)} boxes (limit {options.limit}); relations "
            "are drawn between the objects drawn one by one")
    add_relations(figure, drawn)


def split(objects: Sequence[SceneObject], limit: int, keep: frozenset[str]
          ) -> tuple[list[SceneObject], dict[str, list[SceneObject]]]:
    """The objects drawn one by one, and the others by type (all drawn when they are at most
    ``limit``; else only those in ``keep``)."""
    if len(objects) <= limit:
        return list(objects), {}
    drawn = [o for o in objects if o.name in keep]
    grouped: dict[str, list[SceneObject]] = defaultdict(list)
    for o in objects:
        if o.name not in keep:
            grouped[o.type].append(o)
    return drawn, dict(grouped)


def group_node(cls: str, members: Sequence[SceneObject]) -> Node:
    """One box for ``members``, all of type ``cls``: how many, by colour and by size."""
    rows = [Row(f"{len(members):,} individuals")]
    for what, values in (("colours", [o.color for o in members]),
                         ("sizes", [o.size for o in members])):
        counts = Counter(v for v in values if v)
        if counts:
            shown = ", ".join(f"{v} {n:,}" for v, n in counts.most_common(4))
            more = f", {len(counts) - 4} more" if len(counts) > 4 else ""
            rows.append(Row(f"{what}: {shown}{more}"))
    names = sorted(o.name for o in members)
    return Node(group_id(cls), "group", f"{cls} \u00d7{len(members):,}", rows, data={
        "type": cls, "count": len(members), "names": names[:MAX_GROUP_NAMES]})


def add_relations(figure: Figure, objects: Sequence[SceneObject]) -> None:
    """The in / on / next-to links between ``objects`` (one next-to link per pair; none where
    one is in or on the other), at most ``MAX_RELATIONS``, next-to ones left out first."""
    strong: list[tuple[str, str, str]] = []
    near: list[tuple[str, str, str]] = []
    for i, a in enumerate(objects):
        for b in objects[i + 1:]:
            found = [(x, y, rel) for rel in ("in", "on") for x, y in ((a, b), (b, a))
                     if geometry.holds(rel, x, y)]
            if found:
                strong.extend((x.name, y.name, rel) for x, y, rel in found)
            elif geometry.holds("next_to", a, b):
                near.append((a.name, b.name, "next_to"))
    room = max(0, MAX_RELATIONS - len(strong))
    kept = strong[:MAX_RELATIONS] + near[:room]
    left = len(strong) + len(near) - len(kept)
    for x, y, rel in kept:
        figure.add_edge(object_id(x), object_id(y), "relation", RELATION_WORDS[rel])
    if left:
        figure.notes.append(f"{left} of {len(strong) + len(near)} relations between the "
                            f"objects are not drawn (at most {MAX_RELATIONS}; next-to first)")


def _note_instance(figure: Figure, vocab: Vocabulary, cls: str, name: str) -> None:
    """List ``name`` among the instances of ``cls`` and of its ancestors (the page shows
    them when a type is clicked)."""
    for ancestor in vocab.ancestors(cls) if cls in vocab.parents else (cls,):
        node = figure.nodes.get(type_id(ancestor))
        if node is not None and len(node.data.setdefault("instances", [])) < MAX_GROUP_NAMES:
            node.data["instances"].append(name)
