"""Reading a figure's SVG as a person's program would: its boxes (Graphviz's node groups,
by id) with their texts, and its links (edge groups) with their labels, a label drawn in a
box of its own put back on its link."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from dataclasses import dataclass

NS = "{http://www.w3.org/2000/svg}"


@dataclass
class SvgFigure:
    boxes: dict[str, list[str]]  # node id -> its texts, in order
    links: set[tuple[str, str, str]]  # (upper or tail end, lower or head end, label)
    texts: list[str]  # every <text> of the picture

    def box_text(self, node: str) -> str:
        return " | ".join(self.boxes[node])


def read_svg(data: bytes) -> SvgFigure:
    root = ET.fromstring(data)
    boxes: dict[str, list[str]] = {}
    raw: list[tuple[str, str, str]] = []
    for group in root.iter(f"{NS}g"):
        classes = (group.get("class") or "").split()
        title = group.find(f"{NS}title")
        texts = ["".join(t.itertext()) for t in group.iter(f"{NS}text")]
        if "node" in classes and title is not None:
            boxes[title.text or ""] = texts
        elif "edge" in classes and title is not None:
            tail, head = (title.text or "").split("->", 1)
            raw.append((tail, head, " ".join(texts)))
    links: set[tuple[str, str, str]] = set()
    for tail, head, label in raw:
        if tail.startswith("label") and tail in boxes:
            continue  # the second half of a link through its label's box
        if head.startswith("label") and head in boxes:
            rest = [h for t, h, _ in raw if t == head]
            links.update((tail, h, " ".join(boxes[head])) for h in rest)
        else:
            links.add((tail, head, label))
    every = ["".join(t.itertext()) for t in root.iter(f"{NS}text")]
    return SvgFigure(boxes=boxes, links=links, texts=every)
