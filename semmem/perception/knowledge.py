"""What perception takes from the ontology: reference colours, size bounds, known types.

Read once with rdflib from an ontology file (RDF/XML or Turtle) or from an rdflib graph the
memory already holds. Perception never writes to the ontology.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from semmem.errors import OntologyError
from semmem.records import Signature

SEMMEM = "https://w3id.org/semmem/base#"
_SKIP_TYPES = frozenset({"Part", "Container", "NewObject", "PhysicalObject"})


@dataclass(frozen=True)
class SizeBound:
    """One size term and the largest-extent range it covers, ``[min_extent, max_extent)``."""

    term: str
    min_extent: float
    max_extent: float


@dataclass(frozen=True)
class PerceptionKnowledge:
    """The prior knowledge perception needs.

    Attributes:
        colors: colour term (lowercase local name) to reference sRGB ``(r, g, b)`` in 0..255.
        sizes: size bounds, ordered by ``min_extent``.
        part_types: class local names of the leaf types below ``Part`` and ``Container``.
        signatures: the recognition signatures learned from objects the operator named
            (``signatureSource "observed"``): perception adds them to its template database.
    """

    colors: Mapping[str, tuple[int, int, int]]
    sizes: tuple[SizeBound, ...]
    part_types: tuple[str, ...]
    extra: Mapping[str, Any] = field(default_factory=dict)
    signatures: tuple[Signature, ...] = ()

    @classmethod
    def from_ontology_file(cls, path: str | Path) -> PerceptionKnowledge:
        """Read the knowledge from an ontology file.

        Args:
            path: an RDF/XML (``.owl``, ``.rdf``) or Turtle (``.ttl``) file.

        Returns:
            The knowledge.

        Raises:
            OntologyError: the file does not parse or defines no colours.
        """
        from semmem.errors import BadInputError, FileSystemError
        from semmem.inputs.rdf import read_rdf_file
        from semmem.memory.terms import BASE

        try:  # read safely: entities bounded, terms checked (semmem.inputs.rdf)
            graph = read_rdf_file(str(path), BASE)
        except FileSystemError:
            raise
        except BadInputError as exc:
            raise OntologyError(f"expected an ontology file that parses, got {path}: "
                                f"{exc.message}", hint=exc.hint) from None
        return cls.from_graph(graph)

    @classmethod
    def from_graph(cls, graph: Any) -> PerceptionKnowledge:
        """Read the knowledge from an rdflib graph holding the prior knowledge.

        Raises:
            OntologyError: no colour individual with a valid ``semmem:srgb`` is defined.
        """
        prefix = f"PREFIX : <{SEMMEM}>\nPREFIX rdfs: <http://www.w3.org/2000/01/rdf-schema#>\n"
        colors: dict[str, tuple[int, int, int]] = {}
        for row in graph.query(prefix + "SELECT ?c ?hex WHERE { ?c a :Color ; :srgb ?hex }"):
            term = _local(row[0]).lower()
            colors[term] = parse_hex(str(row[1]))
        if not colors:
            raise OntologyError(
                "expected colour individuals with semmem:srgb \"#RRGGBB\" in the ontology, "
                "found none")
        sizes = []
        for row in graph.query(prefix + "SELECT ?s ?lo ?hi WHERE { ?s a :Size ; "
                                        ":minExtent ?lo ; :maxExtent ?hi }"):
            sizes.append(SizeBound(_local(row[0]).lower(), float(row[1]), float(row[2])))
        sizes.sort(key=lambda b: b.min_extent)
        types = set()
        query = ("SELECT ?c WHERE { ?c rdfs:subClassOf+ ?top . VALUES ?top { :Part :Container } "
                 "FILTER NOT EXISTS { ?sub rdfs:subClassOf ?c } }")
        for row in graph.query(prefix + query):
            name = _local(row[0])
            if name and name not in _SKIP_TYPES:
                types.add(name)
        return cls(colors=colors, sizes=tuple(sizes), part_types=tuple(sorted(types)),
                   signatures=_graph_signatures(graph, prefix))

    @classmethod
    def from_vocabulary(cls, vocab: Any) -> PerceptionKnowledge:
        """Read the knowledge from memory's vocabulary (``KnowledgeStore.vocabulary()``), so
        that colours and sizes learned in dialogue are used.

        Args:
            vocab: an object with ``colors`` (term -> ``"#RRGGBB"`` or ``""``), ``sizes``
                (term -> ``(min, max)``) and ``parents`` (class -> direct superclasses).

        Raises:
            OntologyError: no colour has a reference sRGB value.
        """
        colors = {str(t).lower(): parse_hex(h) for t, h in vocab.colors.items() if h}
        if not colors:
            raise OntologyError(
                "expected colour terms with a reference sRGB value in memory, found none")
        sizes = sorted((SizeBound(str(t).lower(), float(lo), float(hi))
                        for t, (lo, hi) in vocab.sizes.items()), key=lambda b: b.min_extent)
        parents: dict[str, tuple[str, ...]] = {k: tuple(v) for k, v in vocab.parents.items()}
        has_child = {p for ps in parents.values() for p in ps}

        def under(name: str) -> bool:
            seen, todo = set(), [name]
            while todo:
                c = todo.pop()
                if c in ("Part", "Container"):
                    return True
                if c not in seen:
                    seen.add(c)
                    todo.extend(parents.get(c, ()))
            return False

        types = sorted(c for c in parents
                       if c not in has_child and c not in _SKIP_TYPES and under(c))
        learned = getattr(vocab, "observed_signatures", None)
        return cls(colors=colors, sizes=tuple(sizes), part_types=tuple(types),
                   signatures=tuple(learned()) if learned is not None else ())

    def size_term(self, largest_extent: float) -> str | None:
        """The size term whose bounds hold ``largest_extent`` (metres), or None."""
        for bound in self.sizes:
            if bound.min_extent <= largest_extent < bound.max_extent:
                return bound.term
        return None


def _graph_signatures(graph: Any, prefix: str) -> tuple[Signature, ...]:
    """The observed recognition signatures of an ontology graph, by name."""
    query = ("SELECT ?s ?t ?l ?w ?h ?c ?sh ?v WHERE { ?s :signatureOf ?t ; :longSide ?l ; "
             ":shortSide ?w ; :seenHeight ?h ; :signatureSource ?src . "
             "FILTER(STR(?src) = \"observed\") OPTIONAL { ?s :seenColor ?c } "
             "OPTIONAL { ?s :seenShape ?sh } OPTIONAL { ?s :viewDescriptor ?v } }")
    found: dict[str, Signature] = {}
    for row in graph.query(prefix + query):
        name = _local(row[0])
        found.setdefault(name, Signature(
            name=name, type=_local(row[1]), long_side=float(row[2]), short_side=float(row[3]),
            height=float(row[4]), color=_local(row[5]).lower() if row[5] is not None else None,
            shape=_local(row[6]).lower() if row[6] is not None else None,
            view=str(row[7]) if row[7] is not None else None))
    return tuple(found[n] for n in sorted(found))


def parse_hex(text: str) -> tuple[int, int, int]:
    """``"#RRGGBB"`` to ``(r, g, b)``.

    Raises:
        OntologyError: the text is not of that form.
    """
    value = text.strip()
    if len(value) != 7 or not value.startswith("#"):
        raise OntologyError(f"expected a colour as \"#RRGGBB\", got {text!r}")
    try:
        return int(value[1:3], 16), int(value[3:5], 16), int(value[5:7], 16)
    except ValueError as exc:
        raise OntologyError(f"expected a colour as \"#RRGGBB\", got {text!r}") from exc


def _local(term: Any) -> str:
    text = str(term)
    return text.rsplit("#", 1)[-1] if "#" in text else text.rsplit("/", 1)[-1]
