"""Exporting knowledge as standard RDF: Turtle, RDF/XML, JSON-LD or N-Triples.

``--graph prior --format xml`` is the memory's OWL ontology, which Protégé opens.
"""

from __future__ import annotations

from semmem.errors import BadInputError
from semmem.memory.store import KnowledgeStore

FORMATS = {"turtle": "turtle", "xml": "xml", "json-ld": "json-ld", "nt": "nt"}


def export_text(store: KnowledgeStore, *, graph: str = "all", fmt: str = "turtle") -> bytes:
    """The knowledge of ``graph`` (prior, scene, all, or the memory's history) serialised
    in ``fmt``."""
    if fmt not in FORMATS:
        raise BadInputError(f"unknown format {fmt!r}; expected one of {', '.join(FORMATS)}")
    if graph not in ("prior", "scene", "all", "history"):
        raise BadInputError(f"unknown graph {graph!r}; expected prior, scene, all or history")
    data = store.history_graph() if graph == "history" else store.export(graph)
    if fmt == "xml" and graph == "prior" and hasattr(store, "ontology_path"):
        # the memory's own ontology file: RDF/XML as Protégé writes and reads it
        return bytes(store.ontology_path.read_bytes())
    out = data.serialize(format=FORMATS[fmt], encoding="utf-8")
    return out if isinstance(out, bytes) else out.encode("utf-8")
