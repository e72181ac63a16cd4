"""Checks of an ontology file before it becomes the prior knowledge of a memory.

The file must parse (RDF/XML or Turtle) safely (``semmem.inputs.rdf``: XML entities bounded,
nothing external read), hold only terms that memory can keep and export (IRIs, literals,
finite numbers; no ``owl:imports``), declare the semmem base ontology, keep the terms the code
relies on, and its action individuals must conform to ``shapes:ActionShape`` and name only
registered skills (an ontology names skills; it never names code to import).
"""

from __future__ import annotations

from collections.abc import Collection

import rdflib
from rdflib import OWL, RDF, URIRef

from semmem.errors import BadInputError, OntologyError, did_you_mean
from semmem.inputs.rdf import parse_rdf
from semmem.memory.files import packaged_shapes
from semmem.memory.terms import BASE, BASE_ONTOLOGY
from semmem.memory.validation import Validator

REQUIRED_TERMS = ("PhysicalObject", "Part", "Container", "Robot", "Action", "Pick", "Place",
                  "Color", "Size", "Shape", "Pose", "Dimensions", "NewObject", "Scene",
                  "NameCounter", "hasColor", "hasSize", "hasShape", "hasPose", "hasDimensions",
                  "inScene", "actorType", "objectType", "skillName", "anyValue")


def parse_ontology(data: bytes, origin: str) -> rdflib.Graph:
    """Parse an ontology file's bytes (RDF/XML, else Turtle) safely (``semmem.inputs.rdf``).

    Raises:
        OntologyError: it parses as neither, or holds what memory cannot keep or export.
    """
    try:
        return parse_rdf(data, origin, BASE)
    except BadInputError as exc:
        raise OntologyError(exc.message, hint=exc.hint) from None


def check_prior_graph(data: bytes, origin: str, skill_names: Collection[str] | None,
                      validator: Validator | None = None) -> rdflib.Graph:
    """Parse and check an ontology file; returns its graph.

    Args:
        data: the file's bytes.
        origin: the file's name, for messages.
        skill_names: the registered skills (None: do not check skill names).
        validator: the SHACL validator (default: the packaged shapes).

    Raises:
        OntologyError: the file does not parse, is not a semmem ontology, or an action
            individual is malformed or names an unregistered skill.
    """
    graph = parse_ontology(data, origin)
    if (URIRef(BASE_ONTOLOGY), RDF.type, OWL.Ontology) not in graph:
        raise OntologyError(
            f"ontology file {origin!r} is not the semmem prior knowledge: it does not declare "
            f"the ontology <{BASE_ONTOLOGY}>"
        )
    subjects = {s for s in graph.subjects() if isinstance(s, URIRef)}
    missing = [t for t in REQUIRED_TERMS if URIRef(BASE + t) not in subjects]
    if missing:
        raise OntologyError(
            f"ontology file {origin!r} lacks terms semmem relies on: {', '.join(missing)}"
        )
    validator = validator or Validator(packaged_shapes())
    problems = validator.check_action_graph(graph)
    if problems:
        raise OntologyError(
            f"ontology file {origin!r} has malformed action individuals: "
            + "; ".join(str(p) for p in problems)
        )
    if skill_names is not None:
        for action, skill in graph.subject_objects(URIRef(BASE + "skillName")):
            if str(skill) not in skill_names:
                hint = did_you_mean(str(skill), skill_names)
                raise OntologyError(
                    f"ontology file {origin!r}: action {str(action).rsplit('#', 1)[-1]!r} "
                    f"names the skill {str(skill)!r}, which is not registered "
                    f"(registered: {', '.join(sorted(skill_names))})",
                    hint=hint or "register it under the entry-point group semmem.skills",
                )
    return graph
