"""The record shapes compiled once: SHACL Core checks of perceived records, without RDF.

``CompiledRecordShapes.compile(shapes)`` reads every property shape of the shapes file that
targets ``rec:PerceivedRecord`` and turns each of its constraints into a check on the one value
a record gives for the shape's path (``record_fields``: the same values the RDF form of a
record carries, see ``semmem.memory.validation``). A check follows pyshacl's evaluation of that
constraint component exactly (numbers compared as Python compares them, so ``-0.2`` as a double
is below the decimal bound ``-0.2``, as pyshacl finds), and a violation gives the problem
pyshacl's report gives (the shape's ``sh:message``, the value as the report shows it). A test
compares the two on generated records.

Compiled: ``sh:minCount``, ``sh:maxCount``, ``sh:datatype``, ``sh:nodeKind``, ``sh:class``,
``sh:minInclusive``/``maxInclusive``/``minExclusive``/``maxExclusive`` with a numeric bound,
``sh:minLength``/``maxLength``; a shape with one ``sh:message``, a plain predicate path, the
single target ``rec:PerceivedRecord`` and violation severity. A record shape using anything
else stays with pyshacl (``leftover``), so that the shapes file is always the authority.
"""

from __future__ import annotations

import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import dataclass, field
from decimal import Decimal
from enum import StrEnum

import rdflib
from rdflib import RDF, RDFS, XSD, Literal, Namespace, URIRef

SH = Namespace("http://www.w3.org/ns/shacl#")
REC = Namespace("https://w3id.org/semmem/record#")

_SHAPE_INFO = {RDF.type, SH.targetClass, SH.path, SH.name, SH.description, SH.message,
               SH.order, SH.group, SH.severity}
_IRI_KINDS = {SH.IRI, SH.IRIOrLiteral, SH.BlankNodeOrIRI}
_LITERAL_KINDS = {SH.Literal, SH.BlankNodeOrLiteral, SH.IRIOrLiteral}
_RANGE = {SH.minInclusive: lambda c: c >= 0, SH.maxInclusive: lambda c: c <= 0,
          SH.minExclusive: lambda c: c > 0, SH.maxExclusive: lambda c: c < 0}


class ValueKind(StrEnum):
    """The RDF term a record field becomes."""

    NUMBER = "number"  # a finite number: an xsd:double literal
    TEXT = "text"      # a plain literal (a word no term resolved, a number that is not finite)
    STRING = "string"  # an xsd:string literal (the detector's label)
    IRI = "iri"        # a term of the ontology


Value = tuple[ValueKind, float | str]
Check = Callable[[Value, "Classes"], bool]
Classes = Mapping[URIRef, frozenset[str]]  # class -> the IRIs that are instances of it


def number_value(value: float) -> Value:
    """A number as a record field: a double if finite, else its text (which the shapes refuse)."""
    number = float(value)
    return (ValueKind.NUMBER, number) if math.isfinite(number) else (ValueKind.TEXT, str(value))


def rdf_term(value: Value) -> rdflib.term.Identifier:
    """The RDF term of a record field's value (what pyshacl validates)."""
    kind, payload = value
    if kind is ValueKind.NUMBER:
        return Literal(float(payload), datatype=XSD.double)
    if kind is ValueKind.STRING:
        return Literal(str(payload), datatype=XSD.string)
    if kind is ValueKind.IRI:
        return URIRef(str(payload))
    return Literal(str(payload))


def shown(value: Value) -> str:
    """The value as a validation report shows it (``Problem.value``)."""
    kind, payload = value
    if kind is ValueKind.IRI:
        return str(payload).rsplit("#", 1)[-1]
    return repr(str(rdf_term(value)))


@dataclass(frozen=True)
class FieldShape:
    """One compiled property shape: the path's local name, its checks, its message."""

    name: str
    path: str
    message: str
    min_count: int = 0
    max_count: int | None = None
    checks: tuple[Check, ...] = ()
    classes: tuple[URIRef, ...] = ()

    def violation(self, value: Value | None, classes: Classes) -> tuple[bool, Value | None]:
        """Whether a record's value (None: the record gives none) violates the shape, and
        the value the violation names (None for a count, as in a validation report)."""
        count = 0 if value is None else 1
        if count < self.min_count or (self.max_count is not None and count > self.max_count):
            return True, None
        if value is not None and not all(check(value, classes) for check in self.checks):
            return True, value
        return False, None


@dataclass(frozen=True)
class CompiledRecordShapes:
    """The record shapes of a shapes graph, compiled; ``leftover``: the names of those that
    are not (pyshacl checks them)."""

    fields: tuple[FieldShape, ...]
    leftover: tuple[str, ...]
    classes: tuple[URIRef, ...] = field(default=())

    @classmethod
    def compile(cls, shapes: rdflib.Graph, shapes_ns: str) -> CompiledRecordShapes:
        compiled, leftover = [], []
        for node in sorted(shapes.subjects(SH.targetClass, REC.PerceivedRecord), key=str):
            name = str(node).removeprefix(shapes_ns)
            shape = _compile_shape(shapes, node, name)
            if shape is None:
                leftover.append(name)
            else:
                compiled.append(shape)
        classes = tuple(sorted({c for s in compiled for c in s.classes}, key=str))
        return cls(tuple(compiled), tuple(sorted(leftover)), classes)

    def check(self, values: Mapping[str, Value], classes: Classes
              ) -> list[tuple[FieldShape, Value | None]]:
        """The shapes a record's values (path -> value) violate, each with the value its
        violation names."""
        out = []
        for shape in self.fields:
            failed, named = shape.violation(values.get(shape.path), classes)
            if failed:
                out.append((shape, named))
        return out


def class_members(data: rdflib.Graph, classes: Sequence[URIRef]) -> dict[URIRef, frozenset[str]]:
    """For each class, the IRIs that are its instances in ``data`` (``rdf:type`` then
    ``rdfs:subClassOf*``, as ``sh:class`` reads it)."""
    out: dict[URIRef, set[str]] = {c: set() for c in classes}
    for subject, typ in data.subject_objects(RDF.type):
        if not isinstance(subject, URIRef):
            continue
        supers = set(data.transitive_objects(typ, RDFS.subClassOf))
        for c in classes:
            if c in supers:
                out[c].add(str(subject))
    return {c: frozenset(members) for c, members in out.items()}


def _compile_shape(g: rdflib.Graph, node: rdflib.term.Node, name: str) -> FieldShape | None:
    """A property shape as a ``FieldShape``, or None when it uses what is not compiled."""
    if (node, RDF.type, SH.PropertyShape) not in g or isinstance(node, rdflib.BNode):
        return None
    paths = list(g.objects(node, SH.path))
    messages = list(g.objects(node, SH.message))
    targets = list(g.objects(node, SH.targetClass))
    severities = list(g.objects(node, SH.severity))
    if (len(paths) != 1 or not isinstance(paths[0], URIRef) or len(messages) != 1
            or targets != [REC.PerceivedRecord] or severities not in ([], [SH.Violation])):
        return None
    counts: dict[rdflib.term.Node, int] = {}
    checks: list[Check] = []
    classes: list[URIRef] = []
    for predicate, obj in g.predicate_objects(node):
        if predicate in _SHAPE_INFO:
            continue
        if predicate in (SH.minCount, SH.maxCount) and _integer(obj) is not None:
            if predicate in counts:
                return None
            counts[predicate] = _integer(obj) or 0
            continue
        check = _constraint(predicate, obj)
        if check is None:
            return None
        checks.append(check)
        if predicate == SH["class"]:
            classes.append(obj)  # type: ignore[arg-type]
    path = str(paths[0]).removeprefix(str(REC))
    return FieldShape(name=name, path=path, message=str(messages[0]),
                      min_count=counts.get(SH.minCount, 0), max_count=counts.get(SH.maxCount),
                      checks=tuple(checks), classes=tuple(classes))


def _constraint(predicate: rdflib.term.Node, obj: rdflib.term.Node) -> Check | None:
    if predicate == SH.datatype and isinstance(obj, URIRef):
        return lambda v, _c: _has_datatype(v, obj)
    if predicate == SH.nodeKind and isinstance(obj, URIRef):
        iri_ok, literal_ok = obj in _IRI_KINDS, obj in _LITERAL_KINDS
        return lambda v, _c: iri_ok if v[0] is ValueKind.IRI else literal_ok
    if predicate == SH["class"] and isinstance(obj, URIRef):
        return lambda v, classes: v[0] is ValueKind.IRI and v[1] in classes.get(obj, ())
    if predicate in _RANGE and isinstance(obj, Literal):
        bound = obj.value
        if isinstance(bound, bool) or not isinstance(bound, int | float | Decimal):
            return None
        holds = _RANGE[predicate]  # type: ignore[index]
        return lambda v, _c: v[0] is ValueKind.NUMBER and holds(_compare(v[1], bound))
    if predicate in (SH.minLength, SH.maxLength) and _integer(obj) is not None:
        limit = _integer(obj)
        assert limit is not None
        if predicate == SH.minLength:
            return lambda v, _c: limit == 0 or len(str(rdf_term(v))) >= limit
        return lambda v, _c: len(str(rdf_term(v))) <= limit
    return None


def _has_datatype(value: Value, datatype: URIRef) -> bool:
    """sh:datatype as pyshacl evaluates it, for the literals a record gives."""
    kind = value[0]
    if kind is ValueKind.IRI:
        return False
    if datatype == RDFS.Literal:
        return True
    if kind is ValueKind.NUMBER:
        return datatype in (XSD.double, RDFS.Datatype)
    if kind is ValueKind.STRING:
        return datatype in (XSD.string, RDFS.Datatype)
    return datatype == XSD.string  # a plain literal


def _compare(number: float | str, bound: int | float | Decimal) -> int:
    value = float(number)
    return 0 if value == bound else 1 if value > bound else -1


def _integer(obj: rdflib.term.Node) -> int | None:
    if isinstance(obj, Literal) and isinstance(obj.value, int) and not isinstance(obj.value,
                                                                                  bool):
        return obj.value
    return None
