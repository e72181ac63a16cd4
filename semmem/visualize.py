"""A picture of the knowledge graph, like the paper's figures: the prior knowledge's type tree
('is' links) at the top, the action individuals below it with their actor and object types
(the paper's pick1/pick2 figure), the scene individuals with their 'instance-of' links, the
unrecognised objects apart, and their 'has' links to colour, size and shape values. Drawn
with matplotlib to SVG, PNG or PDF.

The layout is computed first (``layout``: node positions and edges, no matplotlib), so that it
can be tested; rows wrap, so 50 objects stay readable.
"""

from __future__ import annotations

from collections import defaultdict
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from semmem.errors import BadInputError, MissingDependencyError
from semmem.memory.store import KnowledgeStore
from semmem.memory.vocabulary import Vocabulary
from semmem.records import SceneObject

if TYPE_CHECKING:
    from semmem.outputs.protected import MemoryFiles

PRIOR_COLOUR = "#dbe8f6"
ACTION_COLOUR = "#efe0f7"
SCENE_COLOUR = "#fbe3c8"
UNKNOWN_COLOUR = "#f6d0d0"
VALUE_COLOUR = "#e4f2dc"
FORMATS = ("svg", "png", "pdf")
VALUE_KINDS = ("color", "size", "shape")
ROW_MAX = 12  # nodes per row before a row wraps
ROW_GAP = 0.16
UNRECOGNISED = "NewObject"


@dataclass(frozen=True)
class ShowOptions:
    """What ``semmem show`` draws.

    Attributes:
        values: which 'has' values are drawn (``color``, ``size``, ``shape``).
        actions: whether action individuals are drawn.
        fmt: ``svg``, ``png`` or ``pdf``; None: from the output file's suffix.
    """

    values: tuple[str, ...] = ("color",)
    actions: bool = True
    fmt: str | None = None

    @classmethod
    def parse(cls, *, values: str, actions: bool, fmt: str | None) -> ShowOptions:
        """From the command line's ``--values color,size`` (or ``none``).

        Raises:
            BadInputError: a value kind other than color, size, shape or none.
        """
        kinds = tuple(v.strip().lower() for v in values.split(",") if v.strip())
        if kinds == ("none",):
            kinds = ()
        bad = [k for k in kinds if k not in VALUE_KINDS]
        if bad:
            raise BadInputError(f"expected --values from {', '.join(VALUE_KINDS)} or none; "
                                f"got {', '.join(bad)}")
        return cls(values=kinds, actions=actions, fmt=fmt)


@dataclass(frozen=True)
class Node:
    """One node of the picture: its key, label, kind and position (0..1 across)."""

    key: str
    label: str
    kind: str  # prior, action, scene, unknown, value
    x: float
    y: float


@dataclass(frozen=True)
class Picture:
    """The layout: nodes by key, edges ``(from, to, kind)``, the number of rows."""

    nodes: dict[str, Node]
    edges: list[tuple[str, str, str]]
    rows: int
    widest: int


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


class _Rows:
    """Places rows of nodes from the top down, wrapping a row longer than ``ROW_MAX``."""

    def __init__(self) -> None:
        self.y = 1.0
        self.rows = 0
        self.widest = 0
        self.nodes: dict[str, Node] = {}

    def place(self, items: list[tuple[str, str, str]], *, wrap: bool = True) -> None:
        """Place ``(key, label, kind)`` items as one row (or several, wrapped)."""
        if not items:
            return
        size = ROW_MAX if wrap else max(len(items), 1)
        for start in range(0, len(items), size):
            row = items[start:start + size]
            self.widest = max(self.widest, len(row))
            for i, (key, label, kind) in enumerate(row):
                self.nodes[key] = Node(key, label, kind, (i + 1) / (len(row) + 1), self.y)
            self.y -= ROW_GAP
            self.rows += 1


def _kept_types(vocab: Vocabulary, used: set[str]) -> set[str]:
    keep: set[str] = set()
    for cls in vocab.parents:
        if (vocab.is_a(cls, "PhysicalObject") or vocab.is_a(cls, "Robot")) and (
                not vocab.children(cls) or cls in used
                or any(vocab.is_a(u, cls) for u in used)):
            keep.update(c for c in vocab.ancestors(cls)
                        if vocab.is_a(c, "PhysicalObject") or vocab.is_a(c, "Robot"))
    return keep


def layout(vocab: Vocabulary, objects: list[SceneObject], robots: dict[str, str],
           options: ShowOptions | None = None) -> Picture:
    """Node positions and edges ``(from, to, kind)`` with kind ``is``, ``actor``, ``object``,
    ``instance-of`` or ``has``."""
    options = options or ShowOptions()
    used = {o.type for o in objects} | set(robots.values())
    keep = _kept_types(vocab, used)
    rows = _Rows()
    edges: list[tuple[str, str, str]] = []
    for level in _levels(vocab, ["PhysicalObject", "Robot"], keep):
        rows.place([(cls, cls, "prior") for cls in level], wrap=len(level) > 2 * ROW_MAX)
        edges.extend((cls, p, "is") for cls in level for p in vocab.parents.get(cls, ())
                     if p in keep)
    if options.actions:
        shown = [a for a in vocab.actions if a.object_type in keep
                 and (a.object_type in used or any(vocab.is_a(u, a.object_type) for u in used))]
        rows.place([(f"action:{a.name}", a.name, "action") for a in shown])
        for a in shown:
            edges += [(f"action:{a.name}", t, "actor") for t in a.actor_types if t in keep]
            edges.append((f"action:{a.name}", a.object_type, "object"))
    order = {key: node.x for key, node in rows.nodes.items()}
    known = [o for o in objects if o.type != UNRECOGNISED]
    unknown = [o for o in objects if o.type == UNRECOGNISED]
    typed = sorted([*robots.items(), *((o.name, o.type) for o in known)],
                   key=lambda nt: (order.get(nt[1], 0.0), nt[0]))
    rows.place([(name, name, "scene") for name, _ in typed])
    rows.place([(o.name, o.name, "unknown") for o in unknown])
    edges += [(name, cls, "instance-of") for name, cls in [*robots.items(),
                                                           *((o.name, o.type) for o in objects)]
              if cls in rows.nodes]
    values: dict[str, list[str]] = defaultdict(list)
    for o in objects:
        for kind in options.values:
            value = getattr(o, kind)
            if value:
                values[f"value:{kind}:{value}"].append(o.name)
    rows.place([(key, key.split(":", 2)[2], "value") for key in sorted(values)])
    for key, names in values.items():
        edges.extend((n, key, "has") for n in names)
    return Picture(nodes=rows.nodes, edges=edges, rows=rows.rows, widest=rows.widest)


def _format(output: Path, fmt: str | None) -> tuple[Path, str]:
    suffix = output.suffix.lower().lstrip(".")
    if fmt is None:
        if suffix not in FORMATS:
            raise BadInputError(f"cannot draw to {str(output)!r}: expected a .svg, .png or "
                                ".pdf file (or --format svg|png|pdf)")
        return output, suffix
    if fmt not in FORMATS:
        raise BadInputError(f"expected a format svg, png or pdf; got {fmt!r}")
    stream = str(output) == "-" or str(output).startswith("/dev/")  # no suffix to fix
    return (output if suffix == fmt or stream else output.with_suffix(f".{fmt}")), fmt


STYLES = {"is": ("-", "#4a6fa5"), "actor": ("-", "#8a4fb0"), "object": ("-.", "#8a4fb0"),
          "instance-of": ("--", "#c0702a"), "has": (":", "#5a8f3c")}
FACES = {"prior": PRIOR_COLOUR, "action": ACTION_COLOUR, "scene": SCENE_COLOUR,
         "unknown": UNKNOWN_COLOUR, "value": VALUE_COLOUR}


def draw_knowledge(store: KnowledgeStore, output: str | Path,
                   options: ShowOptions | None = None,
                   keep: Sequence[MemoryFiles] = ()) -> Path:
    """Draw the store's prior knowledge and this cell's scene graph to ``output`` (through
    the output layer, ``semmem.outputs``: ``keep`` names the memories whose files it
    refuses).

    Returns:
        The file written (its suffix follows ``options.fmt`` when that is given).

    Raises:
        BadInputError: the format is not svg, png or pdf.
        MissingDependencyError: matplotlib is not installed.
    """
    options = options or ShowOptions()
    output, fmt = _format(Path(output), options.fmt)
    try:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError as exc:
        raise MissingDependencyError("matplotlib", "show") from exc
    picture = layout(store.vocabulary(), store.scene_objects(), store.robots(), options)
    width = max(8.0, 1.25 * picture.widest)
    height = max(4.0, 1.1 * picture.rows + 1.0)
    fig, ax = plt.subplots(figsize=(width, height))
    ax.set_axis_off()
    nodes = picture.nodes
    label_edges = len(picture.edges) <= 40
    for a, b, kind in picture.edges:
        (x1, y1), (x2, y2) = (nodes[a].x, nodes[a].y), (nodes[b].x, nodes[b].y)
        style, colour = STYLES[kind]
        ax.annotate("", xy=(x2, y2), xytext=(x1, y1),
                    arrowprops={"arrowstyle": "->", "linestyle": style, "color": colour,
                                "shrinkA": 12, "shrinkB": 12, "alpha": 0.8})
        if label_edges:
            ax.text((x1 + x2) / 2, (y1 + y2) / 2, kind, fontsize=6, color=colour,
                    ha="center")
    font = 8 if picture.widest <= ROW_MAX else 7
    for node in nodes.values():
        ax.text(node.x, node.y, node.label, ha="center", va="center", fontsize=font,
                bbox={"boxstyle": "round,pad=0.3", "facecolor": FACES[node.kind],
                      "edgecolor": "#555555"})
    ax.set_title(f"semmem: prior types (blue), actions (violet), scene of cell '{store.cell}' "
                 "(orange; unrecognised objects red), values (green)", fontsize=9)
    ax.set_xlim(0, 1)
    ax.set_ylim(min(n.y for n in nodes.values()) - 0.08 if nodes else 0, 1.06)
    import io

    from semmem.outputs import write_output

    picture_bytes = io.BytesIO()
    fig.savefig(picture_bytes, format=fmt, bbox_inches="tight")
    plt.close(fig)
    return write_output(output, picture_bytes.getvalue(), what="picture", keep=keep)
