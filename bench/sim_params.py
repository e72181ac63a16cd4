"""Skill parameters of the ontology's action individuals, for the simulation benchmarks.

The benchmark runs skills the way the lead's orchestration does: with the parameters of the
action individual (``pick_nut``, ``place_in_container`` …) read from ``ontology/base.owl``.
"""

from __future__ import annotations

from pathlib import Path

BASE = "https://w3id.org/semmem/base#"
PARAMETERS = (
    "openWidth",
    "graspForce",
    "approachHeight",
    "graspOffset",
    "liftHeight",
    "releaseHeight",
)


def action_parameters(individual: str, path: Path | None = None) -> dict[str, float]:
    """The numeric skill parameters of one action individual (``pick_nut``)."""
    import rdflib

    graph = rdflib.Graph()
    graph.parse(path or Path(__file__).resolve().parents[1] / "ontology" / "base.owl", format="xml")
    subject = rdflib.URIRef(BASE + individual)
    out = {}
    for name in PARAMETERS:
        value = graph.value(subject, rdflib.URIRef(BASE + name))
        if value is not None:
            out[name] = float(value)
    if not out:
        raise SystemExit(f"the ontology has no parameters for the action individual {individual!r}")
    return out
