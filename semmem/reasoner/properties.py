"""Object property characteristics for realisation: which property values an individual has.

A scene individual's told values are its has-values (``hasColor red`` …). The ontology may say
more about properties, and then the individual has more values than it was told:

- ``rdfs:subPropertyOf`` and ``owl:equivalentProperty`` (told and HermiT's): a value of
  ``hasColor`` is a value of ``has`` (``Vocabulary.property_ancestors``);
- ``owl:inverseOf``: with ``colourOf`` inverse of ``hasColor``, ``inverse(colourOf)`` is
  ``hasColor`` (a restriction may name the inverse expression, as Protégé writes
  ``inverse (colourOf) value red``), and an assertion ``cool toneOf blue`` is ``blue hasTone
  cool``;
- ``owl:SymmetricProperty``: ``green matches red`` is also ``red matches green``;
- ``owl:TransitiveProperty``: an individual with ``hasTone red`` (through ``hasColor ⊑
  hasTone``) and the prior's ``red hasTone warm``, ``warm hasTone vivid`` has ``hasTone
  vivid``;
- ``owl:propertyChainAxiom``: ``hasColor ∘ matches ⊑ clashesWith`` with ``red matches green``
  gives a red part ``clashesWith green``.

The further steps follow the prior's own assertions between named individuals (colours, sizes,
shapes and any individuals a user adds), derived under the same rules on first use, once per
prior version.
A property expression is a local name, or ``^`` and a local name for its inverse. Assertions
of other scene individuals are not followed (an individual's entailed types come from its own
values and the prior), so a chain that would lead through another scene object is not
realised from the scene; HermiT still sees it in the checks.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from semmem.memory.terms import local_name
from semmem.reasoner.realise import property_expression

if TYPE_CHECKING:  # rdflib is imported where a graph is read, not by every command
    import rdflib

INVERSE = "^"
Edge = tuple[str, str]  # (property expression, individual's local name)


def inverse(expr: str) -> str:
    """The inverse of a property expression (``hasColor`` <-> ``^hasColor``)."""
    return expr[1:] if expr.startswith(INVERSE) else INVERSE + expr


@dataclass(frozen=True)
class PropertyAxioms:
    """The ontology's object property characteristics and assertions, by local name.

    Attributes:
        inverses: property -> the properties declared its inverse (both ways round).
        symmetric: the symmetric properties.
        transitive: the transitive properties.
        chains: (super-property, the chain's property expressions) for each chain axiom.
        assertions: (subject, property, object) between named individuals of the prior.
    """

    inverses: Mapping[str, frozenset[str]] = field(default_factory=dict)
    symmetric: frozenset[str] = frozenset()
    transitive: frozenset[str] = frozenset()
    chains: tuple[tuple[str, tuple[str, ...]], ...] = ()
    assertions: tuple[tuple[str, str, str], ...] = ()


def property_axioms(graph: rdflib.Graph) -> PropertyAxioms:
    """Read the characteristics of object properties and the assertions between named
    individuals from the prior ``graph``."""
    from rdflib import OWL, RDF, URIRef

    schema_types = (OWL.ObjectProperty, OWL.DatatypeProperty, OWL.AnnotationProperty,
                    OWL.Ontology, OWL.Restriction, RDF.Property)
    inverses: dict[str, set[str]] = {}
    for a, b in graph.subject_objects(OWL.inverseOf):
        if isinstance(a, URIRef) and isinstance(b, URIRef):
            inverses.setdefault(local_name(str(a)), set()).add(local_name(str(b)))
            inverses.setdefault(local_name(str(b)), set()).add(local_name(str(a)))
    symmetric = {local_name(str(p)) for p in graph.subjects(RDF.type, OWL.SymmetricProperty)
                 if isinstance(p, URIRef)}
    transitive = {local_name(str(p)) for p in graph.subjects(RDF.type, OWL.TransitiveProperty)
                  if isinstance(p, URIRef)}
    chains = []
    for prop, head in graph.subject_objects(OWL.propertyChainAxiom):
        members = [property_expression(graph, m) for m in _items(graph, head)]
        if isinstance(prop, URIRef) and members and all(members):
            chains.append((local_name(str(prop)), tuple(m for m in members if m)))
    object_properties = {p for p in graph.subjects(RDF.type, OWL.ObjectProperty)
                         if isinstance(p, URIRef)}
    individuals = {i for i in graph.subjects(RDF.type, OWL.NamedIndividual)
                   if isinstance(i, URIRef)}
    individuals.update(i for i in graph.subjects(RDF.type, None) if isinstance(i, URIRef)
                       and (i, RDF.type, OWL.Class) not in graph
                       and not any(graph.triples((i, RDF.type, t)) for t in schema_types))
    assertions = sorted(
        (local_name(str(s)), local_name(str(p)), local_name(str(o)))
        for p in object_properties for s, o in graph.subject_objects(p)
        if s in individuals and o in individuals)
    return PropertyAxioms(inverses={p: frozenset(q) for p, q in inverses.items()},
                          symmetric=frozenset(symmetric), transitive=frozenset(transitive),
                          chains=tuple(sorted(chains)), assertions=tuple(assertions))


def _items(graph: rdflib.Graph, head: object) -> list[object]:
    from rdflib import BNode, URIRef
    from rdflib.collection import Collection

    if not isinstance(head, (BNode, URIRef)):
        return []
    try:
        return list(Collection(graph, head))
    except Exception:  # a malformed list
        return []


class PropertyReasoner:
    """The property values an individual has, from its told values and the ontology's
    property axioms (see the module's docstring). Built once per prior version."""

    def __init__(self, axioms: PropertyAxioms,
                 property_ancestors: Callable[[str], tuple[str, ...]]) -> None:
        self.axioms = axioms
        self._ancestors = property_ancestors
        self._supers: dict[str, frozenset[str]] = {}
        out: dict[str, set[Edge]] = {}
        for s, p, o in axioms.assertions:
            out.setdefault(s, set()).update((e, o) for e in self.supers(p))
            out.setdefault(o, set()).update((e, s) for e in self.supers(inverse(p)))
        self._out: dict[str, frozenset[Edge]] = {k: frozenset(v) for k, v in out.items()}
        self._closed_edges: dict[str, frozenset[Edge]] = {}

    @property
    def trivial(self) -> bool:
        """True when nothing but the property hierarchy applies."""
        a = self.axioms
        return not (a.inverses or a.symmetric or a.transitive or a.chains)

    def supers(self, expr: str) -> frozenset[str]:
        """``expr`` and every property expression it is a sub-property of (through the
        hierarchy, inverses and symmetry)."""
        cached = self._supers.get(expr)
        if cached is not None:
            return cached
        found, todo = {expr}, [expr]
        while todo:
            e = todo.pop()
            inv = e.startswith(INVERSE)
            name = e[1:] if inv else e
            nxt = [INVERSE + a if inv else a for a in self._ancestors(name)]
            nxt.extend(q if inv else INVERSE + q
                       for q in self.axioms.inverses.get(name, ()))  # P ≡ inverse(Q)
            if name in self.axioms.symmetric:
                nxt.append(inverse(e))
            for n in nxt:
                if n not in found:
                    found.add(n)
                    todo.append(n)
        result = frozenset(found)
        self._supers[expr] = result
        return result

    def values(self, told: Iterable[Edge]) -> dict[str, set[str]]:
        """Property expression -> the individuals an individual with the ``told`` edges
        (its own has-values) is related to by it."""
        start = {(e, v) for p, v in told for e in self.supers(p)}
        out: dict[str, set[str]] = {}
        for e, v in self._derive(start):
            out.setdefault(e, set()).add(v)
        return out

    def _transitive(self, expr: str) -> bool:
        return expr.lstrip(INVERSE) in self.axioms.transitive

    def _derive(self, edges: Iterable[Edge]) -> set[Edge]:
        """The edges from one node, closed under transitivity and chains over the prior's
        (closed) assertions, and under the super-properties of what is derived."""
        found = set(edges)
        todo = list(found)
        while todo:
            e, v = todo.pop()
            new: list[Edge] = []
            if v and self._transitive(e):
                new.extend((s, w) for e2, w in self._out.get(v, ()) if e2 == e
                           for s in self.supers(e))
            for prop, chain in self.axioms.chains:
                if chain[0] == e:
                    new.extend((s, w) for w in self._follow(v, chain[1:])
                               for s in self.supers(prop))
            for edge in new:
                if edge not in found:
                    found.add(edge)
                    todo.append(edge)
        return found

    def _follow(self, start: str, steps: tuple[str, ...]) -> set[str]:
        nodes = {start}
        for step in steps:
            nodes = {w for n in nodes for e, w in self._closed(n) if e == step}
        return nodes

    def _closed(self, node: str) -> frozenset[Edge]:
        """The edges from a prior individual, derived as for an object (on first use; a
        chain that comes back to a node while it is derived sees its told edges)."""
        cached = self._closed_edges.get(node)
        if cached is not None:
            return cached
        told = self._out.get(node, frozenset())
        self._closed_edges[node] = told
        closed = frozenset(self._derive(told))
        self._closed_edges[node] = closed
        return closed


def values_by_expression(reasoner: PropertyReasoner | None,
                         told: Mapping[str, tuple[str, ...]],
                         property_ancestors: Callable[[str], tuple[str, ...]]
                         ) -> dict[str, set[str]]:
    """Property expression -> values, for told ``property -> values``: through the
    ``reasoner`` when there is one, else through the property hierarchy alone."""
    if reasoner is not None and not reasoner.trivial:
        return reasoner.values((p, v) for p, vals in told.items() for v in vals)
    out: dict[str, set[str]] = {}
    for prop, vals in told.items():
        for p in property_ancestors(prop):
            out.setdefault(p, set()).update(vals)
    return out
