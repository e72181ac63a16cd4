"""What a figure shows, before any layout: boxes with a title and rows of text, and labelled
links between them. The builders (``prior``, ``scene``, ``episode``) make one; ``dot`` lays it
out with Graphviz and renders it; ``web`` hands it to the operator's page.

Every text of a figure is plain text here (names, labels, values); the renderers escape it
for their own syntax, so a label that holds markup is shown as the characters it is.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

#: node kinds, and what each stands for
NODE_KINDS = {
    "type": "a class of the prior (the 'is' tree), with its has-structure",
    "quality": "a quality class (colour, size, shape, pose, dimensions) and its values",
    "action": "an action individual: a robot type and an object type linked to a skill",
    "skill": "a skill that action individuals name",
    "individual": "a scene individual (an object or a robot of the cell)",
    "unknown": "a scene individual of no known type (NewObject)",
    "group": "scene individuals of one type, drawn as one box beyond the figure's limit",
    "episode": "an episode of the history: the instruction, its frame, what it chose",
}
#: edge kinds; the label drawn is the edge's own (``has colour``, ``next to``) or the kind
EDGE_KINDS = ("is", "has", "actor", "object", "destination", "skill", "instance-of",
              "relation")
#: how a node or an edge takes part in an episode (figure (c)), strongest first
MARKS = ("learned", "chosen", "candidate", "used")


@dataclass(frozen=True)
class Row:
    """One line of a box: its text, and a colour swatch beside it (``#RRGGBB``) or None."""

    text: str
    swatch: str | None = None


@dataclass
class Node:
    """One box of a figure.

    Attributes:
        id: unique within the figure (``type:Nut``, ``action:pick_nut``, ``obj:nut_1``).
        kind: one of ``NODE_KINDS``.
        title: the first line, in bold.
        rows: the lines below it.
        mark: how it takes part in the episode shown (one of ``MARKS``), or None.
        data: what the page shows when the box is clicked (plain JSON values).
    """

    id: str
    kind: str
    title: str
    rows: list[Row] = field(default_factory=list)
    mark: str | None = None
    data: dict[str, Any] = field(default_factory=dict)


@dataclass
class Edge:
    """A link ``source -> target`` of kind ``kind`` with the text ``label``."""

    source: str
    target: str
    kind: str
    label: str
    mark: str | None = None


@dataclass
class Figure:
    """Boxes, links, a title and notes (what was left out or grouped, and why).

    ``add_node`` keeps the first node of an id (and the strongest mark given to it);
    ``add_edge`` drops a link whose ends are not both in the figure when it is laid out.
    """

    title: str
    nodes: dict[str, Node] = field(default_factory=dict)
    edges: list[Edge] = field(default_factory=list)
    notes: list[str] = field(default_factory=list)

    def add_node(self, node: Node) -> Node:
        held = self.nodes.setdefault(node.id, node)
        if node.mark is not None:
            mark(held, node.mark)
        return held

    def add_edge(self, source: str, target: str, kind: str, label: str | None = None,
                 mark: str | None = None) -> Edge:
        for edge in self.edges:
            if (edge.source, edge.target, edge.kind) == (source, target, kind):
                if mark is not None and _stronger(mark, edge.mark):
                    edge.mark = mark
                return edge
        edge = Edge(source, target, kind, label or kind, mark)
        self.edges.append(edge)
        return edge

    def linked_edges(self) -> list[Edge]:
        """The edges whose both ends are in the figure."""
        return [e for e in self.edges if e.source in self.nodes and e.target in self.nodes]

    def texts(self) -> list[str]:
        """Every text the figure draws (titles, rows, edge labels, notes)."""
        out = [self.title, *self.notes]
        for node in self.nodes.values():
            out.append(node.title)
            out.extend(r.text for r in node.rows)
        out.extend(e.label for e in self.linked_edges())
        return out


def mark(node: Node, how: str) -> None:
    """Give ``node`` the mark ``how`` unless it holds a stronger one."""
    if _stronger(how, node.mark):
        node.mark = how


def _stronger(new: str, old: str | None) -> bool:
    return old is None or MARKS.index(new) < MARKS.index(old)


def type_id(name: str) -> str:
    return f"type:{name}"


def action_id(name: str) -> str:
    return f"action:{name}"


def skill_id(name: str) -> str:
    return f"skill:{name}"


def object_id(name: str) -> str:
    return f"obj:{name}"


def quality_id(name: str) -> str:
    return f"quality:{name}"


def group_id(type_name: str) -> str:
    return f"group:{type_name}"
