"""SHACL validation of what enters memory, with violations in plain words.

Perceived records are checked against the record shapes (one per field, each targeting every
``rec:PerceivedRecord``), compiled once when the validator is made
(``semmem.memory.record_shapes``: the same checks pyshacl makes, on the record's values, at a
few microseconds a record); a record shape the compiler does not take is checked by pyshacl
on the record's RDF form. Learned types, taught tasks and action individuals are checked by
pyshacl against ``shapes:LearnedClassShape``, ``shapes:LearnedTaskShape`` and
``shapes:ActionShape``. Only the nodes being added are validated, never the whole memory.
Each problem names the record, the field and what was expected.
"""

from __future__ import annotations

import hashlib
from collections.abc import Callable, Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path

import rdflib
from rdflib import RDF, RDFS, XSD, Literal, Namespace, URIRef
from rdflib.collection import Collection

from semmem.errors import UnknownTermError
from semmem.memory.changes import Learning
from semmem.memory.record_shapes import (
    CompiledRecordShapes,
    Value,
    ValueKind,
    class_members,
    number_value,
    rdf_term,
    shown,
)
from semmem.memory.terms import BASE
from semmem.memory.vocabulary import Vocabulary
from semmem.records import PerceivedObject, Signature

SH = Namespace("http://www.w3.org/ns/shacl#")
REC = Namespace("https://w3id.org/semmem/record#")
SHAPES = Namespace("https://w3id.org/semmem/shapes#")
SEMMEM = Namespace(BASE)
OWL_CLASS = URIRef("http://www.w3.org/2002/07/owl#Class")
SKOS_ALT = URIRef("http://www.w3.org/2004/02/skos/core#altLabel")

_FIELD_PATHS = {
    "positionX": ("position", 0), "positionY": ("position", 1), "positionZ": ("position", 2),
    "orientationRoll": ("orientation", 0), "orientationPitch": ("orientation", 1),
    "orientationYaw": ("orientation", 2),
    "dimensionX": ("dimensions", 0), "dimensionY": ("dimensions", 1),
    "dimensionZ": ("dimensions", 2),
}


@dataclass(frozen=True)
class Problem:
    """One violation: where (record/term), which field, what was wrong and expected."""

    where: str
    field: str
    message: str
    value: str | None = None

    def __str__(self) -> str:
        got = f" (got {self.value})" if self.value is not None else ""
        return f"{self.where}, field '{self.field}': {self.message}{got}"


class Validator:
    """Validates records, learned knowledge and action individuals against the shapes file.

    Args:
        shapes_path: the SHACL shapes (``ontology/shapes.ttl``).
    """

    def __init__(self, shapes_path: str | Path) -> None:
        self.shapes_path = Path(shapes_path)
        graph = rdflib.Graph()
        try:
            data = self.shapes_path.read_bytes()
            graph.parse(data=data, format="turtle")
        except Exception as exc:
            from semmem.errors import OntologyError

            raise OntologyError(f"shapes file {str(shapes_path)!r} does not parse: {exc}") from None
        self.fingerprint = hashlib.sha256(data).hexdigest()[:16]
        self._shapes = graph
        self._compiled = CompiledRecordShapes.compile(graph, str(SHAPES))
        self._subsets: dict[tuple[str, ...], rdflib.Graph] = {}
        self._vocab_graphs: dict[str, rdflib.Graph] = {}
        self._members: dict[str, dict[URIRef, frozenset[str]]] = {}

    # ------------------------------------------------------------------ records
    def check_records(self, records: Sequence[PerceivedObject], vocab: Vocabulary,
                      origin: str = "scene", indices: Sequence[int] | None = None
                      ) -> list[Problem]:
        """Validate perceived records; returns the problems (empty when all conform).

        Args:
            records: the records.
            vocab: the prior knowledge (words resolve to its terms).
            origin: the file they come from (for messages).
            indices: each record's position in its file (default: 0, 1, 2 …), for messages.
        """
        if not records:
            return []
        numbers = range(len(records)) if indices is None else indices
        members = self._class_members(vocab)
        hints: dict[tuple[str, str], str] = {}
        problems: list[Problem] = []
        fields = []
        for index, record in zip(numbers, records, strict=True):
            values, record_hints = record_fields(record, vocab)
            fields.append(values)
            where = _record_label(index, origin)
            for name, hint in record_hints.items():
                hints[(where, name)] = hint
            for shape, value in self._compiled.check(values, members):
                problems.append(Problem(where, _field_name(REC[shape.path], self._shapes),
                                        shape.message, None if value is None else shown(value)))
        if self._compiled.leftover:
            problems += self._check_leftover(fields, list(numbers), vocab, origin)
        out = []
        for p in _unique(sorted(problems, key=lambda p: (p.where, p.field))):
            extra = hints.get((p.where, p.field))
            out.append(Problem(p.where, p.field, f"{p.message}; {extra}", p.value) if extra else p)
        return out

    def check_records_rdf(self, records: Sequence[PerceivedObject], vocab: Vocabulary,
                          origin: str = "scene") -> list[Problem]:
        """``check_records`` by pyshacl on the records' RDF form, every record shape included
        (the reference the compiled shapes are tested against)."""
        fields = [record_fields(r, vocab)[0] for r in records]
        problems = self._pyshacl_records(fields, list(range(len(records))), vocab, origin,
                                         self._record_shapes())
        hints = {(_record_label(i, origin), name): hint for i, r in enumerate(records)
                 for name, hint in record_fields(r, vocab)[1].items()}
        out = []
        for p in _unique(problems):
            extra = hints.get((p.where, p.field))
            out.append(Problem(p.where, p.field, f"{p.message}; {extra}", p.value) if extra else p)
        return out

    def _check_leftover(self, fields: list[dict[str, Value]], numbers: list[int],
                        vocab: Vocabulary, origin: str) -> list[Problem]:
        return self._pyshacl_records(fields, numbers, vocab, origin, self._compiled.leftover)

    def _pyshacl_records(self, fields: list[dict[str, Value]], numbers: list[int],
                         vocab: Vocabulary, origin: str, shapes: tuple[str, ...]
                         ) -> list[Problem]:
        data = _copy(self._vocabulary_graph(vocab))
        nodes: dict[URIRef, int] = {}
        for index, values in zip(numbers, fields, strict=True):
            node = REC[f"record{index + 1}"]
            nodes[node] = index
            data.add((node, RDF.type, REC.PerceivedRecord))
            for path, value in values.items():
                data.add((node, REC[path], rdf_term(value)))
        return self._run(data, shapes, lambda n: _record_where(nodes, n, origin), only=set(nodes))

    def _class_members(self, vocab: Vocabulary) -> dict[URIRef, frozenset[str]]:
        cached = self._members.get(vocab.version)
        if cached is None:
            cached = class_members(self._vocabulary_graph(vocab), self._compiled.classes)
            self._members = {vocab.version: cached}
        return cached

    # ------------------------------------------------------------------ learning
    def check_learning(self, learning: Learning, vocab: Vocabulary) -> list[Problem]:
        """Validate the new classes and action individuals of a learning step."""
        data = _copy(self._vocabulary_graph(vocab))
        for c in learning.classes:
            node = SEMMEM[c.name]
            data.add((node, RDF.type, OWL_CLASS))
            data.add((node, RDF.type, REC.LearnedTask if c.parent == "Action" else REC.LearnedType))
            data.add((node, RDFS.label, Literal(c.label)))
            data.add((node, RDFS.subClassOf, SEMMEM[c.parent]))
        for a in learning.actions:
            node = SEMMEM[a.name]
            data.add((node, RDF.type, SEMMEM[a.action_class]))
            data.add((node, SEMMEM.skillName, Literal(a.skill, datatype=XSD.string)))
            data.add((node, SEMMEM.actorType, SEMMEM[a.actor_type]))
            data.add((node, SEMMEM.objectType, SEMMEM[a.object_type]))
            for key, value in a.parameters.items():
                literal = (Literal(value, datatype=XSD.string) if isinstance(value, str)
                           else _double(value))
                data.add((node, SEMMEM[key], literal))
        for sig in learning.signatures:
            _signature_triples(data, sig)
        problems = self._run(data, ("LearnedClassShape", "LearnedTaskShape", "ActionShape",
                                    "SignatureShape"),
                             lambda n: f"learned term {str(n).rsplit('#', 1)[-1]!r}",
                             only={SEMMEM[c.name] for c in learning.classes}
                             | {SEMMEM[a.name] for a in learning.actions}
                             | {SEMMEM[s.name] for s in learning.signatures},
                             name_datatypes=True)
        return _unique(problems) + _view_problems(learning)

    def check_action_graph(self, graph: rdflib.Graph) -> list[Problem]:
        """Validate every action individual and recognition signature of an ontology graph
        (at load)."""
        signatures = set(graph.subjects(RDF.type, SEMMEM.RecognitionSignature))

        def where(node: object) -> str:
            kind = "signature" if node in signatures else "action"
            return f"{kind} {str(node).rsplit('#', 1)[-1]!r}"

        return _unique(self._run(graph, ("ActionShape", "SignatureShape"), where,
                                 name_datatypes=True))

    # ------------------------------------------------------------------ machinery
    def _vocabulary_graph(self, vocab: Vocabulary) -> rdflib.Graph:
        cached = self._vocab_graphs.get(vocab.version)
        if cached is not None:
            return cached
        g = rdflib.Graph()
        for cls, parents in vocab.parents.items():
            for p in parents:
                g.add((SEMMEM[cls], RDFS.subClassOf, SEMMEM[p]))
        for cls in vocab.physical_types():
            g.add((SEMMEM[cls], RDF.type, REC.PhysicalType))
        for term in vocab.colors:
            g.add((SEMMEM[term], RDF.type, SEMMEM.Color))
        for term in vocab.sizes:
            g.add((SEMMEM[term], RDF.type, SEMMEM.Size))
        for term in vocab.shapes:
            g.add((SEMMEM[term], RDF.type, SEMMEM.Shape))
        for action_class in {a.action_class for a in vocab.actions} | {"Pick", "Place"}:
            g.add((SEMMEM[action_class], RDFS.subClassOf, SEMMEM.Action))
        self._vocab_graphs = {vocab.version: g}
        return g

    def _record_shapes(self) -> tuple[str, ...]:
        """The shapes that target perceived records."""
        return tuple(sorted(str(s).rsplit("#", 1)[-1]
                            for s in self._shapes.subjects(SH.targetClass, REC.PerceivedRecord)))

    def _subset(self, names: tuple[str, ...]) -> rdflib.Graph:
        """The shapes graph restricted to the named shapes and what they refer to."""
        cached = self._subsets.get(names)
        if cached is not None:
            return cached
        out = rdflib.Graph()
        todo: list[rdflib.term.Node] = [SHAPES[n] for n in names]
        seen: set[object] = set()
        while todo:
            node = todo.pop()
            if node in seen:
                continue
            seen.add(node)
            for p, o in self._shapes.predicate_objects(node):
                out.add((node, p, o))
                if isinstance(o, rdflib.BNode) or (
                    isinstance(o, URIRef) and str(o).startswith(str(SHAPES))
                    and (o, RDF.type, None) in self._shapes
                ):
                    todo.append(o)
        self._subsets[names] = out
        return out

    def _run(self, data: rdflib.Graph, shape_names: tuple[str, ...],
             where: Callable[[object], str], only: set[URIRef] | None = None,
             name_datatypes: bool = False) -> list[Problem]:
        """pySHACL's results as problems; ``name_datatypes``: a datatype violation also names
        the datatype expected and the one given (ontology files: ``"10"^^xsd:integer`` where
        ``xsd:double`` is expected reads as a number out of range otherwise)."""
        import pyshacl

        conforms, report, _ = pyshacl.validate(
            data, shacl_graph=self._subset(shape_names), inference="none",
            advanced=False, allow_warnings=False, abort_on_first=False, meta_shacl=False,
        )
        if conforms:
            return []
        problems = []
        for result in report.subjects(RDF.type, SH.ValidationResult):
            focus = report.value(result, SH.focusNode)
            if only is not None and focus not in only:
                continue
            path = report.value(result, SH.resultPath)
            message = report.value(result, SH.resultMessage)
            value = report.value(result, SH.value)
            field = _field_name(path, report, _shape_name(report, result, self._shapes))
            text = str(message) if message is not None else "does not conform"
            shown = _show(value)
            datatype = (_datatype_expected(report, result, self._shapes) if name_datatypes
                        else None)
            if datatype is not None:  # the shape's own words are about the range: add the type
                kind = "a number" if datatype in NUMBER_TYPES else "a value"
                text = f"{text}, as {kind} of type {datatype}"
                shown = _typed(value)
            problems.append(Problem(where=str(where(focus)), field=field, message=text,
                                    value=shown))
        return sorted(problems, key=lambda p: (p.where, p.field))


def _signature_triples(data: rdflib.Graph, sig: Signature) -> None:
    """A learned recognition signature as the shapes see it."""
    node = SEMMEM[sig.name]
    data.add((node, RDF.type, SEMMEM.RecognitionSignature))
    data.add((node, SEMMEM.signatureOf, SEMMEM[sig.type]))
    for prop, value in zip(("longSide", "shortSide", "seenHeight"), sig.features, strict=True):
        data.add((node, SEMMEM[prop], _double(value)))
    if sig.color:
        data.add((node, SEMMEM.seenColor, SEMMEM[sig.color]))
    if sig.shape:
        data.add((node, SEMMEM.seenShape, SEMMEM[sig.shape]))
    data.add((node, SEMMEM.signatureSource, Literal(sig.source)))
    if sig.view is not None:
        data.add((node, SEMMEM.viewDescriptor, Literal(sig.view, datatype=XSD.string)))


def _view_problems(learning: Learning) -> list[Problem]:
    """Measured views that are no ``semmem-view`` data (the shapes check only their start)."""
    from semmem.errors import BadInputError
    from semmem.view_format import MeasuredView

    out = []
    for sig in learning.signatures:
        if sig.view is None:
            continue
        try:
            MeasuredView.from_json(sig.view)
        except BadInputError as exc:
            out.append(Problem(f"learned term {sig.name!r}", "viewDescriptor", str(exc)))
    return out
def record_fields(r: PerceivedObject, vocab: Vocabulary) -> tuple[dict[str, Value], dict[str, str]]:
    """A record's values as its RDF form carries them (``rec:`` path local name -> value), and
    near-miss hints per field for the words that resolve to no term."""
    values: dict[str, Value] = {}
    hints: dict[str, str] = {}
    vectors = (
        (("positionX", "positionY", "positionZ"), r.position),
        (("orientationRoll", "orientationPitch", "orientationYaw"), r.orientation),
        (("dimensionX", "dimensionY", "dimensionZ"), r.dimensions),
    )
    for names, numbers in vectors:
        if numbers is not None:
            for name, number in zip(names, numbers, strict=True):
                values[name] = number_value(number)
    if r.confidence is not None:
        values["confidence"] = number_value(r.confidence)
    if r.label is not None:
        values["label"] = (ValueKind.STRING, r.label)
    if r.type is not None:
        try:
            values["type"] = (ValueKind.IRI, str(SEMMEM[vocab.resolve_type(r.type)]))
        except UnknownTermError as exc:
            values["type"] = (ValueKind.TEXT, r.type)
            if exc.hint:
                hints["type"] = exc.hint
    for kind in ("color", "size", "shape"):
        word = getattr(r, kind)
        if word is None:
            continue
        try:
            values[kind] = (ValueKind.IRI, str(SEMMEM[vocab.resolve_quality(kind, word)]))
        except UnknownTermError as exc:
            values[kind] = (ValueKind.TEXT, word)
            if exc.hint:
                hints[kind] = exc.hint
    return values, hints


def _copy(graph: rdflib.Graph) -> rdflib.Graph:
    out = rdflib.Graph()
    for triple in graph:
        out.add(triple)
    return out


def _double(value: float) -> Literal:
    """A finite number as xsd:double; NaN and infinities as text, which the shapes refuse
    (pyshacl cannot compare NaN with a bound)."""
    term = rdf_term(number_value(value))
    assert isinstance(term, Literal)
    return term


def _record_label(index: int, origin: str) -> str:
    return f"{origin}: record {index + 1} (objects[{index}])"


def _record_where(nodes: dict[URIRef, int], node: object, origin: str) -> str:
    index = nodes.get(node)  # type: ignore[call-overload]
    return _record_label(index, origin) if index is not None else str(node)


def _field_name(path: object, report: rdflib.Graph, shape_name: str | None = None) -> str:
    """The field a result is about: a property's local name (a pose's as ``position[x]``), a
    sequence path's first property; else the shape's ``sh:name`` (a path such as
    ``subClassOf+``), else ``value`` (the node itself)."""
    if isinstance(path, URIRef):
        local = str(path).rsplit("#", 1)[-1]
        if local in _FIELD_PATHS:
            field, axis = _FIELD_PATHS[local]
            return f"{field}[{axis}]"
        return local
    if isinstance(path, rdflib.BNode):
        # a sequence path (objectType / subClassOf*): name it by its first element
        first = next(iter(Collection(report, path)), None)
        if isinstance(first, URIRef):
            return _field_name(first, report)
    return shape_name or "value"


def _shape_name(report: rdflib.Graph, result: rdflib.term.Node,
                shapes: rdflib.Graph) -> str | None:
    """The ``sh:name`` of the property shape a result comes from, if it has one."""
    name = _of_shape(report, result, shapes, SH.name)
    return str(name) if name is not None else None


def _of_shape(report: rdflib.Graph, result: rdflib.term.Node, shapes: rdflib.Graph,
              prop: URIRef) -> rdflib.term.Node | None:
    """A value of the shape a result comes from (in the report, else in the shapes)."""
    shape = report.value(result, SH.sourceShape)
    if shape is None:
        return None
    return report.value(shape, prop) or shapes.value(shape, prop)


NUMBER_TYPES = frozenset({"xsd:double", "xsd:float", "xsd:decimal", "xsd:integer"})


def _datatype_expected(report: rdflib.Graph, result: rdflib.term.Node,
                       shapes: rdflib.Graph) -> str | None:
    """The datatype a result's shape asks for, when the result is a datatype violation
    (``sh:DatatypeConstraintComponent``), as ``xsd:double``; else None."""
    if report.value(result, SH.sourceConstraintComponent) != SH.DatatypeConstraintComponent:
        return None
    expected = _of_shape(report, result, shapes, SH.datatype)
    if expected is None:
        return "the one the shapes give"
    return _xsd(expected)


def _typed(value: object) -> str | None:
    """A literal with its datatype (``'10' of type xsd:integer``), for a datatype violation."""
    if isinstance(value, Literal):
        kind = (f"of type {_xsd(value.datatype)}" if value.datatype is not None
                else "a plain string" if value.language is None
                else f"a string in language {value.language!r}")
        return f"{str(value)!r}, {kind}"
    return _show(value)


def _xsd(iri: object) -> str:
    text = str(iri)
    xsd = "http://www.w3.org/2001/XMLSchema#"
    return f"xsd:{text[len(xsd):]}" if text.startswith(xsd) else text


def _show(value: object) -> str | None:
    if value is None:
        return None
    if isinstance(value, Literal):
        return repr(str(value))
    return str(value).rsplit("#", 1)[-1]


def _unique(problems: Iterable[Problem]) -> list[Problem]:
    seen: set[tuple[str, str]] = set()
    out = []
    for p in problems:
        key = (p.where, p.field)
        if key in seen:
            continue
        seen.add(key)
        out.append(p)
    return out
