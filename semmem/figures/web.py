"""A figure as the operator's page draws it (``GET /figure``, JSON): every box with its
texts, kind, mark and what a click shows, placed where Graphviz put it (screen coordinates,
y down), and every link. Without Graphviz the boxes come without positions and the page lays
them out itself (``"laid_out": false``).
"""

from __future__ import annotations

from typing import Any

from semmem.figures.dot import Layout
from semmem.figures.model import Figure


def figure_json(figure: Figure, layout: Layout | None, colors: dict[str, str]) -> dict[str, Any]:
    """The figure and its layout as the page takes it.

    Args:
        figure: what is drawn.
        layout: where ``dot`` put it, or None (not laid out).
        colors: colour term -> ``#RRGGBB`` (the page's scene view paints objects with them).
    """
    height = layout.size[1] if layout is not None else 0.0
    nodes = []
    for node in figure.nodes.values():
        item: dict[str, Any] = {
            "id": node.id, "kind": node.kind, "title": node.title,
            "rows": [{"text": r.text, "swatch": r.swatch} for r in node.rows],
            "mark": node.mark, "data": node.data}
        if layout is not None and node.id in layout.nodes:
            box = layout.nodes[node.id]
            item.update(x=round((box.x0 + box.x1) / 2, 1),
                        y=round(height - (box.y0 + box.y1) / 2, 1),
                        width=round(box.x1 - box.x0, 1), height=round(box.y1 - box.y0, 1))
        nodes.append(item)
    edges = [{"id": f"e{i}", "source": e.source, "target": e.target, "kind": e.kind,
              "label": e.label, "mark": e.mark} for i, e in enumerate(figure.linked_edges())]
    return {"title": figure.title, "notes": list(figure.notes), "nodes": nodes,
            "edges": edges, "laid_out": layout is not None, "colors": dict(colors),
            "size": list(layout.size) if layout is not None else None}
