"""Why an ontology is inconsistent or a class unsatisfiable, in axioms a Protégé user can find.

HermiT's command line says *that* an ontology has no model, not *why*. This module finds the
axioms behind the common causes: a class or an individual that is, through told subclass,
equivalence, intersection and property-domain/range axioms, an instance of two disjoint
classes (``DisjointClasses``, ``owl:disjointWith``, ``owl:AllDisjointClasses``). Each finding
is the chain of axioms, written as Protégé shows them (functional syntax, local names).
"""

from __future__ import annotations

from collections import deque
from collections.abc import Iterable, Iterator

import rdflib
from rdflib import OWL, RDF, RDFS, BNode, URIRef
from rdflib.collection import Collection
from rdflib.term import Node

from semmem.memory.terms import local_name

Edge = tuple[str, str]  # (superclass IRI, the axiom that makes it one)


def _name(node: Node) -> str:
    return local_name(str(node)) if isinstance(node, URIRef) else "_"


def _items(graph: rdflib.Graph, head: Node | None) -> list[Node]:
    if head is None:
        return []
    try:
        return list(Collection(graph, head))
    except Exception:  # a malformed list: no members
        return []


def _restriction_property(graph: rdflib.Graph, node: Node) -> URIRef | None:
    prop = graph.value(node, OWL.onProperty)
    return prop if isinstance(prop, URIRef) else None


def _restriction_text(graph: rdflib.Graph, node: Node, prop: URIRef) -> str:
    """A restriction as Protégé shows it: ``hasPose some Pose``, ``hasColor value red``."""
    for pred, word in ((OWL.someValuesFrom, "some"), (OWL.hasValue, "value"),
                       (OWL.allValuesFrom, "only"), (OWL.minCardinality, "min"),
                       (OWL.minQualifiedCardinality, "min"), (OWL.cardinality, "exactly"),
                       (OWL.qualifiedCardinality, "exactly")):
        value = graph.value(node, pred)
        if value is not None:
            return f"{_name(prop)} {word} {_name(value) if isinstance(value, URIRef) else value}"
    return f"a restriction on {_name(prop)}"


class TheoryView:
    """The told axioms of a graph as edges 'x is a y, because AXIOM'."""

    def __init__(self, graph: rdflib.Graph) -> None:
        self.graph = graph
        self.domains = {p: d for p, d in graph.subject_objects(RDFS.domain)
                        if isinstance(d, URIRef)}
        self.ranges = {p: r for p, r in graph.subject_objects(RDFS.range)
                       if isinstance(r, URIRef)}

    def class_edges(self, cls: Node) -> Iterator[Edge]:
        g = self.graph
        name = _name(cls)
        for sup in g.objects(cls, RDFS.subClassOf):
            yield from self._expression_edges(sup, f"SubClassOf({name} {{}})")
        for eq in [*g.objects(cls, OWL.equivalentClass),
                   *g.subjects(OWL.equivalentClass, cls)]:
            yield from self._expression_edges(eq, f"EquivalentClasses({name} {{}})")

    def _expression_edges(self, expr: Node, template: str) -> Iterator[Edge]:
        g = self.graph
        if isinstance(expr, URIRef):
            yield str(expr), template.format(_name(expr))
            return
        members = g.value(expr, OWL.intersectionOf)
        if members is not None:
            for m in _items(g, members):
                if isinstance(m, URIRef):
                    yield str(m), template.format(f"ObjectIntersectionOf(... {_name(m)} ...)")
                else:
                    yield from self._expression_edges(m, template)
            return
        prop = _restriction_property(g, expr)
        if prop is not None and prop in self.domains:
            yield (str(self.domains[prop]),
                   template.format(_restriction_text(g, expr, prop)) + " and "
                   f"ObjectPropertyDomain({_name(prop)} {_name(self.domains[prop])})")

    def individual_edges(self, ind: Node) -> Iterator[Edge]:
        g = self.graph
        name = _name(ind)
        for typ in g.objects(ind, RDF.type):
            if typ in (OWL.NamedIndividual, OWL.Thing):
                continue
            yield from self._expression_edges(typ, f"ClassAssertion({{}} {name})")
        for prop, value in g.predicate_objects(ind):
            if prop in self.domains:
                yield (str(self.domains[prop]), f"ObjectPropertyAssertion({_name(prop)} {name} "
                       f"{_name(value)}) and ObjectPropertyDomain({_name(prop)} "
                       f"{_name(self.domains[prop])})")
        for subject, prop in g.subject_predicates(ind):
            if prop in self.ranges and prop != RDF.type:
                yield (str(self.ranges[prop]), f"ObjectPropertyAssertion({_name(prop)} "
                       f"{_name(subject)} {name}) and ObjectPropertyRange({_name(prop)} "
                       f"{_name(self.ranges[prop])})")

    def closure(self, start: Iterable[Edge]) -> dict[str, list[str]]:
        """Every class reached, with the chain of axioms that reaches it."""
        reached: dict[str, list[str]] = {}
        queue: deque[tuple[str, list[str]]] = deque((c, [why]) for c, why in start)
        while queue:
            cls, why = queue.popleft()
            if cls in reached:
                continue
            reached[cls] = why
            for sup, axiom in self.class_edges(URIRef(cls)):
                if sup not in reached:
                    queue.append((sup, [*why, axiom]))
        return reached

    def disjoint_pairs(self) -> Iterator[tuple[str, str, str]]:
        """(class, class, the disjointness axiom)."""
        g = self.graph
        for a, b in g.subject_objects(OWL.disjointWith):
            yield str(a), str(b), f"DisjointClasses({_name(a)} {_name(b)})"
        for node in g.subjects(RDF.type, OWL.AllDisjointClasses):
            members = [m for m in _items(g, g.value(node, OWL.members)) if isinstance(m, URIRef)]
            axiom = f"DisjointClasses({' '.join(_name(m) for m in members)})"
            for i, a in enumerate(members):
                for b in members[i + 1:]:
                    yield str(a), str(b), axiom
        for cls, head in g.subject_objects(OWL.disjointUnionOf):
            members = [m for m in _items(g, head) if isinstance(m, URIRef)]
            axiom = f"DisjointUnion({_name(cls)} {' '.join(_name(m) for m in members)})"
            for i, a in enumerate(members):
                for b in members[i + 1:]:
                    yield str(a), str(b), axiom


def _clash(view: TheoryView, reached: dict[str, list[str]]) -> list[str] | None:
    for a, b, axiom in view.disjoint_pairs():
        if a in reached and b in reached:
            chain = [*reached[a], *reached[b], axiom]
            return list(dict.fromkeys(x for x in chain if x))
    return None


def explain_unsatisfiable(graph: rdflib.Graph, cls: str) -> list[str]:
    """The axioms that make ``cls`` (an IRI) a subclass of two disjoint classes, or []."""
    view = TheoryView(graph)
    return _clash(view, view.closure([(cls, "")])) or []


def explain_inconsistent(graph: rdflib.Graph) -> tuple[str, list[str]] | None:
    """An individual that is an instance of two disjoint classes and the axioms why, or None.

    Its classes are those its told types and property values give, and the defined classes
    (``WarningPart ≡ Part ⊓ (hasColor value red)``) its told values satisfy."""
    view = TheoryView(graph)
    defined = DefinedClasses(graph)
    individuals = {s for s in graph.subjects(RDF.type, None) if not isinstance(s, BNode)}
    for ind in sorted(individuals, key=str):
        reached = view.closure(view.individual_edges(ind))
        found = _clash(view, reached)
        if found is None and defined.classes:
            extra = defined.satisfied(ind, reached)
            if extra:
                reached = view.closure([*view.individual_edges(ind), *extra])
                found = _clash(view, reached)
        if found:
            return _name(ind), found
    return None


class DefinedClasses:
    """The defined classes of a graph, evaluated on its individuals' told values."""

    def __init__(self, graph: rdflib.Graph) -> None:
        from semmem.reasoner.realise import definitions

        self.graph = graph
        self.classes = definitions(graph)
        self.iris = {_name(c): str(c) for c in graph.subjects(RDF.type, OWL.Class)
                     if isinstance(c, URIRef)}
        self.view = TheoryView(graph)

    def satisfied(self, ind: Node, reached: dict[str, list[str]]) -> list[Edge]:
        """(defined class, why) for the defined classes ``ind`` is an instance of."""
        from semmem.reasoner.realise import Realiser

        values: dict[str, tuple[tuple[str, frozenset[str]], ...]] = {}
        said = []
        for prop, value in self.graph.predicate_objects(ind):
            if prop == RDF.type or not isinstance(value, URIRef):
                continue
            types = frozenset(_name(t) for t in self.graph.objects(value, RDF.type))
            values[_name(prop)] = (*values.get(_name(prop), ()), (_name(value), types))
            said.append(f"{_name(prop)} {_name(value)}")
        realiser = Realiser(self.classes, self._ancestors, self._property_ancestors)
        told = {local_name(c) for c in reached}
        found = realiser.types(told, values) - told
        return [(self.iris[c], f"EquivalentClasses({c} …) holds for {_name(ind)} "
                 f"({', '.join(sorted(said))})")
                for c in sorted(found) if c in self.classes and c in self.iris]

    def _ancestors(self, cls: str) -> tuple[str, ...]:
        iri = self.iris.get(cls)
        if iri is None:
            return (cls,)
        return tuple(dict.fromkeys([cls, *(_name(URIRef(c)) for c in
                                            self.view.closure([(iri, "")]))]))

    def _property_ancestors(self, prop: str) -> tuple[str, ...]:
        out = [prop]
        for p in out:
            for sub in self.graph.subjects(RDF.type, OWL.ObjectProperty):
                if _name(sub) == p:
                    out.extend(_name(q) for q in self.graph.objects(sub, RDFS.subPropertyOf)
                               if _name(q) not in out)
        return tuple(out)
