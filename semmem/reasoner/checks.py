"""The reasoner's checks of an ontology before it becomes a memory's prior knowledge: it must
be consistent and every named class satisfiable, else it is refused with the axioms why."""

from __future__ import annotations

import hashlib

import rdflib

from semmem.errors import OntologyError
from semmem.memory.terms import local_name
from semmem.reasoner.classification import (
    Classification,
    classify_cached,
    classify_ntriples,
    content_key,
)
from semmem.reasoner.explain import explain_inconsistent, explain_unsatisfiable
from semmem.reasoner.hermit import ConsistencyReport
from semmem.reasoner.server import HermitServer

REFUSED_HINT = ("change or remove one of the axioms named (in Protégé), then try again; "
                "nothing was changed")


def problems(graph: rdflib.Graph, result: Classification) -> list[str]:
    """What makes the classified ontology unusable, each with the axioms involved."""
    if not result.consistent:
        found = explain_inconsistent(graph)
        if found is None:
            return ["HermiT finds it inconsistent (it has no model); no individual is "
                    "an instance of two disjoint classes through told axioms, so the cause "
                    "is elsewhere (cardinality, a functional property, different individuals "
                    "made the same, a data value outside its property's range)"]
        individual, axioms = found
        return [f"inconsistent: {individual} would be an instance of disjoint classes, by "
                + "; ".join(axioms)]
    out = []
    for cls in result.unsatisfiable:
        axioms = explain_unsatisfiable(graph, cls)
        why = ("by " + "; ".join(axioms)) if axioms else "(HermiT gives no told axioms why)"
        out.append(f"class {local_name(cls)} can have no instances, {why}")
    return out


def check_entailments(graph: rdflib.Graph, origin: str, key: str | None = None,
                      server: HermitServer | None = None) -> Classification:
    """Classify ``graph`` (cached under ``key``, by default its content key; on ``server``
    when one is given) and refuse it when it is inconsistent or has an unsatisfiable class.

    Raises:
        OntologyError: with the reasoner's findings and the axioms behind them.
    """
    result = classify_cached(graph, key or content_key(graph), server=server)
    found = problems(graph, result)
    if found:
        raise OntologyError(f"ontology {origin!r} is refused by the reasoner (HermiT): "
                            + "; ".join(found), hint=REFUSED_HINT)
    return result


def consistency_report(data: bytes, server: HermitServer | None = None) -> ConsistencyReport:
    """The learner's check: N-Triples of the prior plus what is to be learned, classified
    (on ``server`` when one is given).

    Cached under the hash of ``data`` itself: the same bytes are the same triples, and it
    costs nothing next to a content key (blank nodes canonicalised: ~0.3 s for the shipped
    prior), which only pays when a step is checked twice with other blank-node labels."""
    result = classify_ntriples(data, hashlib.sha256(data).hexdigest(), server=server)
    if not result.consistent or result.unsatisfiable:  # only then: which axioms, and why
        found = problems(rdflib.Graph().parse(data=data, format="nt"), result)
    else:
        found = []
    if found:
        return ConsistencyReport(False, "; ".join(found))
    return ConsistencyReport(True, "consistent, every class satisfiable (HermiT)",
                             classification=result)


def scene_consistency_report(data: bytes, server: HermitServer | None = None
                             ) -> ConsistencyReport:
    """The learner's check of the new prior with the scene individuals a step re-links:
    HermiT's consistency check (on ``server``), explained as ``consistency_report`` explains
    when it fails."""
    from semmem.reasoner.hermit import check_bytes

    if check_bytes(data, ".nt", server).consistent:
        return ConsistencyReport(True, "consistent with the scene's individuals (HermiT)")
    return consistency_report(data, server)
