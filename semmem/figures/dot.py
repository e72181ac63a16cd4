"""A figure laid out by Graphviz's ``dot`` and rendered by it to SVG, PNG or PDF.

``dot_source`` writes the figure as DOT (every text escaped for DOT's HTML-like labels);
``render`` runs ``dot`` once for the layout (its JSON, with every text's position and width)
and every format asked for, so the pictures and the layout agree. ``Layout`` holds the boxes
of the nodes and of every text drawn; ``Layout.overlaps`` lists texts that cover each other
or a box they do not belong to (the tests check that it is empty).

In the SVG the texts stay ``<text>`` elements: searchable, selectable, readable by a program.
"""

from __future__ import annotations

import html
import json
import re
import shutil
import subprocess
import tempfile
from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from semmem.errors import BadInputError, MissingProgramError, SemmemError
from semmem.figures.model import Edge, Figure, Node

FORMATS = ("svg", "png", "pdf")
FONT = "DejaVu Sans"
FONT_SIZE = 12
TITLE_SIZE = 13
EDGE_FONT_SIZE = 11
MAX_ROW_CHARS = 90
DOT_TIMEOUT_S = 120.0
#: fill colours by node kind
FILLS = {"type": "#dbe8f6", "quality": "#e4f2dc", "action": "#efe0f7", "skill": "#f7f1c9",
         "individual": "#fbe3c8", "unknown": "#f6d0d0", "group": "#fbe3c8",
         "episode": "#ffffff"}
#: edge colours by kind
EDGE_COLOURS = {"is": "#3b5f96", "has": "#4c7d33", "actor": "#7a3fa0", "object": "#7a3fa0",
                "destination": "#7a3fa0", "skill": "#8a6d00", "instance-of": "#b0601c",
                "relation": "#555555"}
MARK_COLOUR = "#c0392b"
#: kinds whose target is drawn above their source (the paper's figures: types above their
#: subtypes, their actions and their instances)
UPWARD = frozenset({"is", "instance-of", "actor", "object", "destination"})
#: kinds that do not decide ranks (links within the scene's row)
LOOSE = frozenset({"relation"})
MAX_TRIES = 3  # layouts tried; each moves the labels that overlapped into boxes of their own
CLUSTERS = {"quality": ("cluster_qualities", "qualities (the has-properties' values)"),
            "action": ("cluster_actions", "action individuals and their skills"),
            "skill": ("cluster_actions", "action individuals and their skills")}


# ---------------------------------------------------------------------- DOT
def _text(value: str) -> str:
    """A text for an HTML-like label: one line, at most ``MAX_ROW_CHARS``, escaped."""
    line = " ".join(str(value).split())
    if len(line) > MAX_ROW_CHARS:
        line = line[:MAX_ROW_CHARS - 1] + "\u2026"
    return html.escape(line, quote=True)


def _quoted(value: str) -> str:
    return '"' + str(value).replace("\\", "\\\\").replace('"', '\\"').replace("\n", " ") + '"'


def node_label(node: Node) -> str:
    """The node's HTML-like label: a table of its title and rows."""
    border = MARK_COLOUR if node.mark else "#555555"
    width = "3" if node.mark else "1"
    cells = [f'<TR><TD COLSPAN="2" ALIGN="CENTER"><B>{_text(node.title)}</B></TD></TR>']
    if node.mark:
        cells.append(f'<TR><TD COLSPAN="2" ALIGN="CENTER"><FONT COLOR="{MARK_COLOUR}">'
                     f'{_text(node.mark)}</FONT></TD></TR>')
    for row in node.rows:
        if row.swatch:
            cells.append(f'<TR><TD BGCOLOR="{_text(row.swatch)}" WIDTH="12" FIXEDSIZE="TRUE" '
                         f'HEIGHT="12"></TD><TD ALIGN="LEFT">{_text(row.text)}</TD></TR>')
        else:
            cells.append(f'<TR><TD COLSPAN="2" ALIGN="LEFT">{_text(row.text)}</TD></TR>')
    style = ' STYLE="ROUNDED"' if node.kind in ("action", "skill") else ""
    return (f'<<TABLE BORDER="{width}" CELLBORDER="0" CELLSPACING="1" CELLPADDING="3" '
            f'COLOR="{border}" BGCOLOR="{FILLS.get(node.kind, "#ffffff")}"{style}>'
            + "".join(cells) + "</TABLE>>")


def _edge_lines(edge: Edge, index: int, own_label: bool) -> list[str]:
    """The DOT lines of one edge: one edge with its label, or (``own_label``) two edges
    through a box that holds the label, which ``dot`` never lets another box cover."""
    colour = MARK_COLOUR if edge.mark else EDGE_COLOURS.get(edge.kind, "#333333")
    attrs = {"color": _quoted(colour), "fontcolor": _quoted(colour),
             "id": _quoted(f"edge{index}:{edge.kind}"), "class": _quoted(f"edge-{edge.kind}")}
    if edge.mark:
        attrs["penwidth"] = "2.5"
    if edge.kind in ("instance-of", "relation"):
        attrs["style"] = '"dashed"'
    if edge.kind in LOOSE:
        attrs["constraint"] = "false"
    upward = edge.kind in UPWARD  # drawn target above source: laid out target -> source
    top, bottom = (edge.target, edge.source) if upward else (edge.source, edge.target)
    arrow = "back" if upward else "forward"
    if edge.kind == "relation" and edge.label == "next to":
        arrow = "none"
    if not own_label:
        body = _attrs({**attrs, "label": _quoted(edge.label), "dir": arrow})
        return [f"  {_quoted(top)} -> {_quoted(bottom)} [{body}];"]
    box = _quoted(f"label{index}")
    text = f'<<FONT COLOR="{colour}" POINT-SIZE="{EDGE_FONT_SIZE}">{_text(edge.label)}</FONT>>'
    first = "back" if arrow == "back" else "none"
    second = "forward" if arrow == "forward" else "none"
    return [f"  {box} [label={text}, id={box}, class=\"edge-label\"];",
            f"  {_quoted(top)} -> {box} [{_attrs({**attrs, 'dir': first})}];",
            f"  {box} -> {_quoted(bottom)} [{_attrs({**attrs, 'dir': second})}];"]


def _attrs(attrs: dict[str, str]) -> str:
    return ", ".join(f"{k}={v}" for k, v in attrs.items())


def dot_source(figure: Figure, own_labels: frozenset[int] = frozenset()) -> str:
    """The figure as a DOT graph; the edges (by index in ``figure.linked_edges()``) in
    ``own_labels`` get their label in a box of its own."""
    title = "<BR/>".join(f"<B>{_text(figure.title)}</B>" if i == 0 else _text(line)
                         for i, line in enumerate([figure.title, *figure.notes]))
    lines = ["digraph semmem {",
             f'  graph [rankdir=TB, newrank=true, nodesep=0.3, ranksep=0.55, '
             f'fontname={_quoted(FONT)}, fontsize={TITLE_SIZE}, labelloc=t, '
             f'label=<{title}>, outputorder=edgesfirst, pad=0.2];',
             f'  node [shape=plain, fontname={_quoted(FONT)}, fontsize={FONT_SIZE}];',
             f'  edge [fontname={_quoted(FONT)}, fontsize={EDGE_FONT_SIZE}, arrowsize=0.7];']
    clusters: dict[str, list[Node]] = {}
    for node in figure.nodes.values():
        line = (f"  {_quoted(node.id)} [label={node_label(node)}, id={_quoted(node.id)}, "
                f'class={_quoted("node-" + node.kind)}];')
        cluster = CLUSTERS.get(node.kind)
        if cluster is None and node.kind in ("individual", "unknown", "group"):
            cluster = ("cluster_scene", "the scene graph")
        if node.kind == "episode":
            lines.append(f"  {{ rank=min; {line.strip()} }}")
        elif cluster is None:
            lines.append(line)
        else:
            clusters.setdefault(cluster[0], []).append(node)
    labels = {name: label for name, label in CLUSTERS.values()}
    labels["cluster_scene"] = "the scene graph"
    for name, members in clusters.items():
        lines.append(f"  subgraph {name} {{")
        lines.append(f'    graph [label={_quoted(labels[name])}, style="rounded,dashed", '
                     f'color="#999999", fontsize={FONT_SIZE}, labeljust=l];')
        for node in members:
            lines.append(f"    {_quoted(node.id)} [label={node_label(node)}, "
                         f'id={_quoted(node.id)}, class={_quoted("node-" + node.kind)}];')
        lines.append("  }")
    for i, edge in enumerate(figure.linked_edges()):
        lines.extend(_edge_lines(edge, i, i in own_labels))
    lines.append("}")
    return "\n".join(lines) + "\n"


# ---------------------------------------------------------------------- layout
@dataclass(frozen=True)
class Box:
    """A rectangle in the layout's points (y up): ``x0 <= x1``, ``y0 <= y1``."""

    x0: float
    y0: float
    x1: float
    y1: float

    def covers(self, other: Box, slack: float = 0.5) -> bool:
        return (self.x0 < other.x1 - slack and other.x0 < self.x1 - slack
                and self.y0 < other.y1 - slack and other.y0 < self.y1 - slack)


@dataclass(frozen=True)
class Text:
    """One text drawn: its owner (a node's or an edge's id, or ``graph``), the words, its box."""

    owner: str
    text: str
    box: Box


@dataclass
class Layout:
    """Where ``dot`` put everything: node boxes by id, every text, the bounding box."""

    nodes: dict[str, Box]
    texts: list[Text]
    size: tuple[float, float]
    positions: dict[str, tuple[float, float]]
    edge_labels: dict[int, tuple[float, float]]

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> Layout:
        nodes: dict[str, Box] = {}
        positions: dict[str, tuple[float, float]] = {}
        texts: list[Text] = list(_texts("graph", data.get("_ldraw_", ())))
        for obj in data.get("objects", ()):
            if "pos" not in obj:  # a cluster: its label only
                texts.extend(_texts(obj.get("name", "cluster"), obj.get("_ldraw_", ())))
                continue
            x, y = (float(v) for v in obj["pos"].split(","))
            w, h = float(obj["width"]) * 72, float(obj["height"]) * 72
            nodes[obj["name"]] = Box(x - w / 2, y - h / 2, x + w / 2, y + h / 2)
            positions[obj["name"]] = (x, y)
            texts.extend(_texts(obj["name"], obj.get("_ldraw_", ())))
        labels: dict[int, tuple[float, float]] = {}
        for edge in data.get("edges", ()):
            texts.extend(_texts(f"edge:{edge.get('id', edge['_gvid'])}",
                                edge.get("_ldraw_", ())))
            if "lp" in edge:
                lx, ly = (float(v) for v in edge["lp"].split(","))
                labels[int(edge["_gvid"])] = (lx, ly)
        x0, y0, x1, y1 = (float(v) for v in data.get("bb", "0,0,0,0").split(","))
        return cls(nodes=nodes, texts=texts, size=(x1 - x0, y1 - y0), positions=positions,
                   edge_labels=labels)

    def overlaps(self) -> list[str]:
        """Texts that cover one another, and edge labels that cover a node: each as words
        (an empty list for a readable figure)."""
        found = []
        ordered = sorted(self.texts, key=lambda t: t.box.x0)
        for i, a in enumerate(ordered):
            for b in ordered[i + 1:]:
                if b.box.x0 >= a.box.x1:
                    break
                if a.box.covers(b.box):
                    found.append(f"{a.text!r} ({a.owner}) covers {b.text!r} ({b.owner})")
        for t in self.texts:
            if not t.owner.startswith("edge:"):
                continue
            for name, box in self.nodes.items():
                if box.covers(t.box):
                    found.append(f"edge label {t.text!r} ({t.owner}) covers node {name}")
        return found


    def crowded_edges(self) -> set[int]:
        """The edges (by index) whose labels take part in an overlap."""
        found: set[int] = set()
        for line in self.overlaps():
            found.update(int(m) for m in re.findall(r"\(edge:edge(\d+):", line))
        return found


def _texts(owner: str, ops: Sequence[dict[str, Any]]) -> list[Text]:
    out = []
    size = float(FONT_SIZE)
    for op in ops:
        if op.get("op") == "F":
            size = float(op.get("size", size))
        elif op.get("op") == "T":
            x, y = (float(v) for v in op["pt"])
            width = float(op.get("width", 0))
            left = {"l": x, "c": x - width / 2, "r": x - width}[op.get("align", "c")]
            out.append(Text(owner, str(op.get("text", "")),
                            Box(left, y - 0.22 * size, left + width, y + 0.78 * size)))
    return out


# ---------------------------------------------------------------------- running dot
def dot_program() -> str:
    """The path of Graphviz's ``dot``.

    Raises:
        MissingProgramError: it is not installed.
    """
    found = shutil.which("dot")
    if found is None:
        raise MissingProgramError("dot", "graphviz", "drawing the knowledge graph")
    return found


EdgeKey = tuple[str, str, str]  # (source, target, kind): an edge, across layouts


def edge_key(edge: Edge) -> EdgeKey:
    return (edge.source, edge.target, edge.kind)


def lay_out(figure: Figure, own_labels: frozenset[EdgeKey] = frozenset()
            ) -> tuple[Layout, frozenset[EdgeKey]]:
    """Lay ``figure`` out with ``dot``: a layout where edge labels overlap is made again with
    those labels in boxes of their own (``MAX_TRIES`` times, the last with every label in its
    own box).

    Args:
        figure: what to lay out.
        own_labels: edges to give their label a box of its own from the start (what the
            layout of the figure before a change needed: usually one run of ``dot`` then).

    Returns:
        The layout, and the edges whose label got a box of its own.

    Raises:
        MissingProgramError: ``dot`` is not installed.
        SemmemError: ``dot`` failed (its message is given).
    """
    program = dot_program()
    edges = figure.linked_edges()
    own = frozenset(i for i, e in enumerate(edges) if edge_key(e) in own_labels)
    layout = _run_dot(program, dot_source(figure, own), ())
    for attempt in range(1, MAX_TRIES):
        crowded = layout.crowded_edges()
        if not crowded:
            break
        own = frozenset(range(len(edges))) if attempt == MAX_TRIES - 1 else own | crowded
        layout = _run_dot(program, dot_source(figure, own), ())
    return layout, frozenset(edge_key(edges[i]) for i in own)


def render(figure: Figure, formats: Sequence[str] = (),
           own_labels: frozenset[EdgeKey] = frozenset()) -> tuple[Layout, dict[str, bytes]]:
    """Lay ``figure`` out (``lay_out``) and render that layout to ``formats``.

    Returns:
        The layout, and each format's bytes.

    Raises:
        BadInputError: a format other than svg, png or pdf.
        MissingProgramError: ``dot`` is not installed.
        SemmemError: ``dot`` failed (its message is given).
    """
    bad = [f for f in formats if f not in FORMATS]
    if bad:
        raise BadInputError(f"expected a format svg, png or pdf; got {', '.join(bad)}")
    layout, keys = lay_out(figure, own_labels)
    if not formats:
        return layout, {}
    edges = figure.linked_edges()
    source = dot_source(figure, frozenset(i for i, e in enumerate(edges) if edge_key(e) in keys))
    with tempfile.TemporaryDirectory(prefix="semmem-dot-") as tmp:
        folder = Path(tmp)
        layout = _run_dot(dot_program(), source, formats, folder)
        files = {fmt: (folder / f"figure.{fmt}").read_bytes() for fmt in dict.fromkeys(formats)}
    if "svg" in files:
        files["svg"] = plain_hyphens(files["svg"])
    return layout, files


_TEXT_ELEMENT = re.compile(rb"(<(text|title)\b[^>]*>)([^<]*)(</\2>)")


def plain_hyphens(svg: bytes) -> bytes:
    """Graphviz writes every hyphen of a text as ``&#45;`` (for the XML comments it adds);
    in ``<text>`` and ``<title>`` a hyphen is written as itself, so that a search of the file
    for ``instance-of`` finds it (comments keep theirs: ``--`` may not stand in one)."""
    return _TEXT_ELEMENT.sub(lambda m: m.group(1) + m.group(3).replace(b"&#45;", b"-")
                             + m.group(4), svg)


def _run_dot(program: str, source: str, formats: Sequence[str],
             folder: Path | None = None) -> Layout:
    """One run of ``dot``: the layout (its JSON read back), and ``formats`` in ``folder``."""
    with tempfile.TemporaryDirectory(prefix="semmem-dot-") as tmp:
        out = folder or Path(tmp)
        command = [program, "-Tjson", "-o", str(Path(tmp) / "layout.json")]
        for fmt in dict.fromkeys(formats):
            command += [f"-T{fmt}", "-o", str(out / f"figure.{fmt}")]
        try:
            done = subprocess.run(command, input=source.encode("utf-8"), capture_output=True,
                                  timeout=DOT_TIMEOUT_S, check=False)
        except subprocess.TimeoutExpired:
            raise SemmemError(f"dot did not lay the figure out within {DOT_TIMEOUT_S:.0f} s",
                              hint="draw less: --type, --depth or a lower --limit") from None
        if done.returncode != 0:
            message = done.stderr.decode("utf-8", "replace").strip()[:2000]
            raise SemmemError(f"dot failed (exit status {done.returncode}): {message}")
        return Layout.from_json(json.loads((Path(tmp) / "layout.json").read_text("utf-8")))
