"""Realisation of defined classes over scene individuals.

A defined class is a named class with an ``owl:equivalentClass`` class expression, as Protégé
writes it: ``Fastener ≡ Screw ⊔ Bolt``, ``WarningPart ≡ Part ⊓ (hasColor value red)``. The
class hierarchy between named classes comes from HermiT (``classification.py``); this module
decides, for one scene individual, which defined classes the ontology entails for it from its
types and its has-values (colour, size, shape, pose, dimensions). It evaluates, per class,
the expression parsed once per prior version: union, intersection, hasValue, someValuesFrom
(a class, a nominal ``{red, orange}`` or owl:Thing as filler) and min cardinality 0 or 1 (an
individual of the scene graph has at most one value per has-property), each on a property or
any of its inferred sub-properties; the property may be an inverse expression
(``inverse (colourOf)``), and inverse, symmetric and transitive properties and property
chains add values (``semmem/reasoner/properties.py``). Everything else (complement,
allValuesFrom, max and exact cardinality, nested restrictions on the value) needs a closed
world to hold for an individual, so under OWL's open world it is never entailed from the
scene alone, and is never taken as holding here: those classes are honoured only through the
hierarchy HermiT entails.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import TYPE_CHECKING

from semmem.memory.terms import local_name

if TYPE_CHECKING:
    import rdflib

    from semmem.reasoner.properties import PropertyReasoner


@dataclass(frozen=True)
class Named:
    cls: str


@dataclass(frozen=True)
class Union:
    items: tuple[ClassExpr, ...]


@dataclass(frozen=True)
class Intersection:
    items: tuple[ClassExpr, ...]


@dataclass(frozen=True)
class OneOf:
    individuals: frozenset[str]


@dataclass(frozen=True)
class HasValue:
    prop: str
    value: str


@dataclass(frozen=True)
class Some:
    prop: str
    filler: ClassExpr


@dataclass(frozen=True)
class MinCount:
    prop: str
    count: int
    filler: ClassExpr


@dataclass(frozen=True)
class Unsupported:
    """A construct never entailed for a scene individual by its own values (see above)."""

    construct: str


ClassExpr = Named | Union | Intersection | OneOf | HasValue | Some | MinCount | Unsupported
THING = Named("Thing")


def _items(graph: rdflib.Graph, head: object) -> list[object]:
    from rdflib.collection import Collection

    try:
        return list(Collection(graph, head))  # type: ignore[arg-type]
    except Exception:  # a malformed list
        return []


def property_expression(graph: rdflib.Graph, node: object, depth: int = 0) -> str | None:
    """A property expression: a property's local name, or ``^`` and it for its inverse
    (``[ owl:inverseOf :colourOf ]``, as Protégé writes ``inverse (colourOf)``); None when
    ``node`` is neither."""
    from rdflib import OWL, BNode, URIRef

    if isinstance(node, URIRef):
        return local_name(str(node))
    if isinstance(node, BNode) and depth < 10:
        inner = property_expression(graph, graph.value(node, OWL.inverseOf), depth + 1)
        if inner is not None:
            return inner[1:] if inner.startswith("^") else "^" + inner
    return None


def parse_expression(graph: rdflib.Graph, node: object, depth: int = 0) -> ClassExpr:
    """The class expression at ``node`` (an IRI or the blank node Protégé writes)."""
    from rdflib import OWL, BNode, Literal, URIRef

    if isinstance(node, URIRef):
        return Named(local_name(str(node)))
    if not isinstance(node, BNode) or depth > 20:
        return Unsupported("a literal as a class")
    g = graph
    for pred, kind in ((OWL.unionOf, Union), (OWL.intersectionOf, Intersection)):
        head = g.value(node, pred)
        if head is not None:
            return kind(tuple(parse_expression(g, m, depth + 1) for m in _items(g, head)))
    head = g.value(node, OWL.oneOf)
    if head is not None:
        return OneOf(frozenset(local_name(str(m)) for m in _items(g, head)
                               if isinstance(m, URIRef)))
    if g.value(node, OWL.complementOf) is not None:
        return Unsupported("complementOf")
    p = property_expression(g, g.value(node, OWL.onProperty))
    if p is None:
        return Unsupported("an expression without a property")
    value = g.value(node, OWL.hasValue)
    if isinstance(value, URIRef):
        return HasValue(p, local_name(str(value)))
    some = g.value(node, OWL.someValuesFrom)
    if some is not None:
        return Some(p, parse_expression(g, some, depth + 1))
    filler_node = g.value(node, OWL.onClass)
    filler = THING if filler_node is None else parse_expression(g, filler_node, depth + 1)
    for pred in (OWL.minCardinality, OWL.minQualifiedCardinality):
        count = g.value(node, pred)
        if isinstance(count, Literal):
            try:
                return MinCount(p, int(count), filler)
            except ValueError:
                return Unsupported("a cardinality that is no number")
    for pred, name in ((OWL.allValuesFrom, "allValuesFrom"), (OWL.maxCardinality, "max"),
                       (OWL.maxQualifiedCardinality, "max"), (OWL.cardinality, "exactly"),
                       (OWL.qualifiedCardinality, "exactly"), (OWL.hasSelf, "hasSelf")):
        if g.value(node, pred) is not None:
            return Unsupported(name)
    return Unsupported("an unknown restriction")


def definitions(graph: rdflib.Graph) -> dict[str, tuple[ClassExpr, ...]]:
    """Named class -> the class expressions it is equivalent to (named equivalents are the
    classification's business and left out)."""
    from rdflib import OWL, BNode, URIRef

    out: dict[str, list[ClassExpr]] = {}
    pairs = [*graph.subject_objects(OWL.equivalentClass),
             *((b, a) for a, b in graph.subject_objects(OWL.equivalentClass))]
    for cls, expr in pairs:
        if isinstance(cls, URIRef) and isinstance(expr, BNode):
            out.setdefault(local_name(str(cls)), []).append(parse_expression(graph, expr))
    return {k: tuple(dict.fromkeys(v)) for k, v in out.items()}


Value = tuple[str, frozenset[str]]  # an individual's local name (or "" when anonymous), types


@dataclass(frozen=True)
class Realiser:
    """Entailed types of individuals from their told types and has-values.

    Args:
        defined: defined class -> its expressions.
        ancestors: a class -> the class and every class it is subsumed by (inferred).
        property_ancestors: a property -> the property and its inferred super-properties.
        properties: inverse, symmetric, transitive properties and chains (None: the
            property hierarchy only).
        individual_types: a prior individual's local name -> its types (for the values
            that ``properties`` adds).
    """

    defined: Mapping[str, tuple[ClassExpr, ...]]
    ancestors: Callable[[str], tuple[str, ...]]
    property_ancestors: Callable[[str], tuple[str, ...]]
    properties: PropertyReasoner | None = None
    individual_types: Callable[[str], frozenset[str]] | None = None

    def types(self, told: frozenset[str] | set[str],
              values: Mapping[str, tuple[Value, ...]]) -> frozenset[str]:
        """Every named class entailed for an individual of the ``told`` types with ``values``
        (property local name -> values)."""
        from semmem.reasoner.properties import values_by_expression

        known = {name: types for vals in values.values() for name, types in vals}
        names = values_by_expression(self.properties,
                                     {p: tuple(n for n, _ in vals) for p, vals in values.items()},
                                     self.property_ancestors)
        lookup = self.individual_types
        by_property: dict[str, list[Value]] = {
            p: [(n, known[n] if n in known else
                 (lookup(n) if lookup is not None else frozenset())) for n in sorted(ns)]
            for p, ns in names.items()}
        found = {a for t in told for a in self.ancestors(t)}
        changed = True
        while changed:
            changed = False
            for cls, exprs in self.defined.items():
                if cls not in found and any(self._holds(e, found, by_property) for e in exprs):
                    found.update(self.ancestors(cls))
                    found.add(cls)
                    changed = True
        return frozenset(found)

    def _holds(self, expr: ClassExpr, types: set[str],
               values: Mapping[str, list[Value]]) -> bool:
        if isinstance(expr, Named):
            return expr.cls == "Thing" or expr.cls in types
        if isinstance(expr, Union):
            return any(self._holds(e, types, values) for e in expr.items)
        if isinstance(expr, Intersection):
            return all(self._holds(e, types, values) for e in expr.items)
        if isinstance(expr, HasValue):
            return any(name == expr.value for name, _ in values.get(expr.prop, ()))
        if isinstance(expr, Some):
            return any(self._value_fits(v, expr.filler) for v in values.get(expr.prop, ()))
        if isinstance(expr, MinCount):
            if expr.count <= 0:
                return True
            fitting = {v for v in values.get(expr.prop, ()) if self._value_fits(v, expr.filler)}
            return expr.count == 1 and bool(fitting)
        return False  # OneOf of the individual itself, Unsupported

    def _value_fits(self, value: Value, filler: ClassExpr) -> bool:
        name, types = value
        if isinstance(filler, OneOf):
            return name in filler.individuals
        closure = {a for t in types for a in self.ancestors(t)}
        return self._holds(filler, closure, {})
