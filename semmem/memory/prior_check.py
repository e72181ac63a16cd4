"""Checks of an ontology file before it becomes the prior knowledge of a memory.

The file must parse safely (RDF/XML, Turtle or OWL/XML, read with ``semmem.inputs``' limits:
XML entities bounded, nothing external read; its imports local files only, merged in), hold
only terms that memory can keep and export (IRIs, literals, finite numbers), declare the
semmem base ontology, keep the terms the code relies on, its action individuals (imported
ones too) must conform to ``shapes:ActionShape`` and name only registered skills (an ontology
names skills; it never names code to import), and HermiT must find it consistent with every
named class satisfiable.
"""

from __future__ import annotations

from collections.abc import Collection
from dataclasses import dataclass
from pathlib import Path

import rdflib
from rdflib import OWL, RDF, URIRef

from semmem.errors import OntologyError, did_you_mean
from semmem.memory.files import packaged_shapes
from semmem.memory.terms import BASE, BASE_ONTOLOGY, SCENE_ROOT
from semmem.memory.validation import Validator
from semmem.reasoner.checks import check_entailments
from semmem.reasoner.classification import Classification, with_inferred_hierarchy
from semmem.reasoner.owl_files import OntologySource, invalid_iris, read_ontology
from semmem.reasoner.server import HermitServer

REQUIRED_TERMS = ("PhysicalObject", "Part", "Container", "Robot", "Action", "Pick", "Place",
                  "Color", "Size", "Shape", "Pose", "Dimensions", "NewObject", "Scene",
                  "NameCounter", "hasColor", "hasSize", "hasShape", "hasPose", "hasDimensions",
                  "inScene", "actorType", "objectType", "skillName", "anyValue")


def check_prior_graph(data: bytes, origin: str, skill_names: Collection[str] | None,
                      validator: Validator | None = None, folder: Path | None = None,
                      server: HermitServer | None = None) -> rdflib.Graph:
    """Parse and check an ontology file; returns its graph, merged with its imports.

    Args:
        data: the file's bytes.
        origin: the file's name, for messages.
        skill_names: the registered skills (None: do not check skill names).
        validator: the SHACL validator (default: the packaged shapes).
        folder: the folder that imported files may come from (None: no imports).
        server: the HermiT JVM to reason with (None: a Java process of its own).

    Raises:
        OntologyError: the file does not parse, imports what is not a local file, is not a
            semmem ontology, an action individual is malformed or names an unregistered
            skill, or the reasoner finds it inconsistent or a class unsatisfiable.
    """
    source = read_ontology(data, origin, folder)
    check_prior_source(source, origin, skill_names, validator, server=server)
    return source.graph


def check_prior_source(source: OntologySource, origin: str,
                       skill_names: Collection[str] | None,
                       validator: Validator | None = None, key: str | None = None,
                       server: HermitServer | None = None) -> Classification:
    """The checks of ``check_prior_graph`` on a file already read; returns what the reasoner
    entails (cached under ``key``, by default the graph's content key).

    Raises:
        OntologyError: the first problem found (the reasoner runs only on a file that
            passes the other checks).
    """
    found = structural_problems(source.graph, origin, skill_names, validator, shapes=False)
    if found:
        raise OntologyError(found[0].message, hint=found[0].hint)
    result = check_entailments(source.graph, origin, key, server)
    # the shapes see the hierarchy HermiT entails: an action for a defined class
    # (WarningPart ≡ Part ⊓ …) is an action for a kind of PhysicalObject
    found = structural_problems(with_inferred_hierarchy(source.graph, result), origin,
                                skill_names, validator, header=False)
    if found:
        raise OntologyError(found[0].message, hint=found[0].hint)
    return result


@dataclass(frozen=True)
class PriorProblem:
    """One reason an ontology file cannot be a memory's prior knowledge."""

    kind: str  # not-semmem | not-prior | missing-terms | invalid-iri | word-clash | shapes
    #            | unknown-skill
    message: str
    hint: str = ""


def structural_problems(graph: rdflib.Graph, origin: str, skill_names: Collection[str] | None,
                        validator: Validator | None = None, *, header: bool = True,
                        shapes: bool = True) -> list[PriorProblem]:
    """Every problem of the file but the reasoner's: ontology IRI, required terms, IRIs
    (``header``), SHACL on the action individuals and skill names (``shapes``)."""
    out: list[PriorProblem] = []
    if header:
        out.extend(_header_problems(graph, origin))
    if out or not shapes:
        return out
    return _action_problems(graph, origin, skill_names, validator)


def _header_problems(graph: rdflib.Graph, origin: str) -> list[PriorProblem]:
    out = []
    if (URIRef(BASE_ONTOLOGY), RDF.type, OWL.Ontology) not in graph:
        out.append(PriorProblem(
            "not-semmem", f"ontology file {origin!r} is not the semmem prior knowledge: it "
            f"does not declare the ontology <{BASE_ONTOLOGY}>"))
        return out
    others = sorted(str(s) for s in graph.subjects(RDF.type, OWL.Ontology)
                    if s != URIRef(BASE_ONTOLOGY))
    subjects = {s for s in graph.subjects() if isinstance(s, URIRef)}
    kept = sorted(g for g in {_memory_graph(str(s)) for s in subjects} if g is not None)
    if others or kept:
        named = others or [str(k) for k in kept]
        out.append(PriorProblem(
            "not-prior", f"ontology file {origin!r} holds more than the prior knowledge: "
            f"{'the ontologies' if others else 'terms of'} {', '.join(named[:4])}"
            + (" beside it" if others else "") + " (an export of --graph all, scene or "
            "history is no ontology file of a memory)",
            "export the prior alone: semmem export --graph prior --format xml -o FILE"))
        return out
    missing = [t for t in REQUIRED_TERMS if URIRef(BASE + t) not in subjects]
    if missing:
        out.append(PriorProblem(
            "missing-terms",
            f"ontology file {origin!r} lacks terms semmem relies on: {', '.join(missing)}"))
    bad = invalid_iris(graph)
    if bad:
        out.append(PriorProblem(
            "invalid-iri",
            f"ontology file {origin!r} has invalid IRIs: {', '.join(repr(b) for b in bad[:5])}",
            "an IRI has a scheme (https:) and no spaces, quotes, <, >, {, }, | or ^"))
    if not out:
        out.extend(_word_problems(graph, origin))
    return out


def _memory_graph(iri: str) -> str | None:
    """The scene or history graph of the memory that ``iri`` belongs to, or None."""
    from semmem.memory.episodes import HISTORY_GRAPH

    if iri.startswith(SCENE_ROOT):
        return SCENE_ROOT + iri[len(SCENE_ROOT):].split("#", 1)[0]
    if iri == HISTORY_GRAPH or iri.startswith(HISTORY_GRAPH + "#"):
        return HISTORY_GRAPH
    return None


def _word_problems(graph: rdflib.Graph, origin: str) -> list[PriorProblem]:
    """Labels and synonyms that name two terms (a verb given to a type as its label): the
    lexicon keeps one, and instructions would be misread."""
    from semmem.language.lexicon import describe_clash, word_clashes
    from semmem.reasoner.queries import prepared_query

    rows = [(str(row[0]), str(row[1]), str(row[2]))  # type: ignore[index]
            for query in ("lexicon", "lexicon_extra")
            for row in graph.query(prepared_query(query))]
    clashes = word_clashes(rows)
    if not clashes:
        return []
    return [PriorProblem(
        "word-clash", f"ontology file {origin!r} gives one word to several terms: "
        + "; ".join(describe_clash(w, named) for w, named in list(clashes.items())[:5]),
        "give each term its own label and synonyms (rdfs:label, skos:altLabel): an "
        "instruction's word must name one thing")]


def _action_problems(graph: rdflib.Graph, origin: str, skill_names: Collection[str] | None,
                     validator: Validator | None) -> list[PriorProblem]:
    out = []
    validator = validator or Validator(packaged_shapes())
    shapes = validator.check_action_graph(graph)
    if shapes:
        out.append(PriorProblem(
            "shapes", f"ontology file {origin!r} has malformed action individuals: "
            + "; ".join(str(p) for p in shapes)))
    if skill_names is not None:
        for action, skill in sorted(graph.subject_objects(URIRef(BASE + "skillName"))):
            if str(skill) not in skill_names:
                hint = did_you_mean(str(skill), skill_names)
                out.append(PriorProblem(
                    "unknown-skill",
                    f"ontology file {origin!r}: action {str(action).rsplit('#', 1)[-1]!r} "
                    f"names the skill {str(skill)!r}, which is not registered "
                    f"(registered: {', '.join(sorted(skill_names))})",
                    hint or "register it under the entry-point group semmem.skills"))
    return out
