"""A picture of the knowledge graph, like the paper's figures: the prior knowledge's type tree
('is' links) above, the scene individuals below, their 'instance-of' links to the types, and
their 'has' links to colour values. Drawn with matplotlib to SVG or PNG."""

from __future__ import annotations

from collections import defaultdict
from pathlib import Path

from semmem.errors import BadInputError, MissingDependencyError
from semmem.memory.store import KnowledgeStore
from semmem.memory.vocabulary import Vocabulary
from semmem.records import SceneObject

PRIOR_COLOUR = "#dbe8f6"
SCENE_COLOUR = "#fbe3c8"
VALUE_COLOUR = "#e4f2dc"


def _levels(vocab: Vocabulary, roots: list[str], keep: set[str]) -> list[list[str]]:
    levels: list[list[str]] = []
    frontier = [r for r in roots if r in keep]
    seen: set[str] = set()
    while frontier:
        levels.append(frontier)
        seen.update(frontier)
        nxt: list[str] = []
        for f in frontier:  # children in their parent's order: fewer crossing lines
            nxt.extend(c for c in vocab.children(f) if c in keep and c not in seen
                       and c not in nxt)
        frontier = nxt
    return levels


def layout(vocab: Vocabulary, objects: list[SceneObject], robots: dict[str, str]
           ) -> tuple[dict[str, tuple[float, float]], list[tuple[str, str, str]]]:
    """Node positions and edges ``(from, to, kind)`` with kind ``is``, ``instance-of``, ``has``."""
    used = {o.type for o in objects} | set(robots.values())
    keep: set[str] = set()
    for cls in vocab.parents:
        if (vocab.is_a(cls, "PhysicalObject") or vocab.is_a(cls, "Robot")) and (
                not vocab.children(cls) or cls in used
                or any(vocab.is_a(u, cls) for u in used)):
            keep.update(c for c in vocab.ancestors(cls)
                        if vocab.is_a(c, "PhysicalObject") or vocab.is_a(c, "Robot"))
    levels = _levels(vocab, ["PhysicalObject", "Robot"], keep)
    pos: dict[str, tuple[float, float]] = {}
    edges: list[tuple[str, str, str]] = []
    for depth, level in enumerate(levels):
        for i, cls in enumerate(level):
            pos[cls] = ((i + 1) / (len(level) + 1), 1.0 - depth * 0.16)
            for p in vocab.parents.get(cls, ()):
                if p in keep:
                    edges.append((cls, p, "is"))
    order = {cls: pos[cls][0] for cls in pos}
    typed = [*robots.items(), *((o.name, o.type) for o in objects)]
    individuals = [n for n, t in sorted(typed, key=lambda nt: (order.get(nt[1], 0.0), nt[0]))]
    bottom = 1.0 - len(levels) * 0.16 - 0.08
    for i, name in enumerate(individuals):
        pos[name] = ((i + 1) / (len(individuals) + 1), bottom)
    for name, cls in robots.items():
        edges.append((name, cls, "instance-of"))
    values: dict[str, list[str]] = defaultdict(list)
    for o in objects:
        edges.append((o.name, o.type, "instance-of"))
        if o.color:
            values[o.color].append(o.name)
    for i, value in enumerate(sorted(values)):
        key = f"value:{value}"
        pos[key] = ((i + 1) / (len(values) + 1), bottom - 0.16)
        edges.extend((n, key, "has") for n in values[value])
    return pos, edges


def draw_knowledge(store: KnowledgeStore, output: str | Path) -> None:
    """Draw the store's prior knowledge and this cell's scene graph to ``output``.

    Raises:
        BadInputError: the file name ends neither in ``.svg`` nor ``.png``.
        MissingDependencyError: matplotlib is not installed.
    """
    output = Path(output)
    if output.suffix.lower() not in (".svg", ".png"):
        raise BadInputError(f"cannot draw to {str(output)!r}: expected a .svg or .png file")
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as exc:
        raise MissingDependencyError("matplotlib", "show") from exc
    vocab = store.vocabulary()
    objects = store.scene_objects()
    robots = store.robots()
    pos, edges = layout(vocab, objects, robots)
    width = max(8.0, 1.3 * max(sum(1 for p in pos.values() if abs(p[1] - y) < 1e-9)
                               for y in {p[1] for p in pos.values()}))
    fig, ax = plt.subplots(figsize=(width, 7))
    ax.set_axis_off()
    styles = {"is": ("-", "#4a6fa5"), "instance-of": ("--", "#c0702a"), "has": (":", "#5a8f3c")}
    for a, b, kind in edges:
        (x1, y1), (x2, y2) = pos[a], pos[b]
        style, colour = styles[kind]
        ax.annotate("", xy=(x2, y2), xytext=(x1, y1),
                    arrowprops={"arrowstyle": "->", "linestyle": style, "color": colour,
                                "shrinkA": 14, "shrinkB": 14})
        ax.text((x1 + x2) / 2, (y1 + y2) / 2, kind, fontsize=6, color=colour, ha="center")
    for node, (x, y) in pos.items():
        if node.startswith("value:"):
            label, face = node[6:], VALUE_COLOUR
        elif node in vocab.parents:
            label, face = node, PRIOR_COLOUR
        else:
            label, face = node, SCENE_COLOUR
        ax.text(x, y, label, ha="center", va="center", fontsize=8,
                bbox={"boxstyle": "round,pad=0.3", "facecolor": face, "edgecolor": "#555555"})
    ax.set_title(f"semmem: prior knowledge (blue), scene graph of cell '{store.cell}' (orange), "
                 "values (green)", fontsize=9)
    ax.set_xlim(0, 1)
    ax.set_ylim(min(p[1] for p in pos.values()) - 0.08, 1.06)
    output.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(output, format=output.suffix.lower()[1:], bbox_inches="tight")
    plt.close(fig)
