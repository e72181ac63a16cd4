"""Ontology files (RDF/XML or Turtle), read safely, and the terms of an RDF graph checked.

Before any XML parser sees an ontology file, its DOCTYPE is read on its own (``expat``, which
stops at the first element): Protégé's entity declarations (``<!ENTITY owl "http://…#">``)
are allowed; an entity whose text refers to another entity (the nesting of "billion laughs"),
a parameter entity, an external entity or DTD (XXE: ``SYSTEM "file:///etc/passwd"``), more
than ``MAX_ENTITIES`` declarations, one longer than ``MAX_ENTITY_CHARS``, or references that
would expand to more than ``MAX_ENTITY_EXPANSION`` characters are refused. rdflib's and
owlready2's parsers then read a document whose expansion is bounded.

The parsed graph is then checked term by term (``check_graph_terms``), so that nothing enters
memory that an export could not write or a reader could not read back: every IRI by RFC
3987's grammar, the semmem terms' local names, language tags, literals' characters and
lengths, numbers (well formed for their datatype, finite, not absurdly long), and no
``owl:imports`` (semmem reads one file; it never fetches another from the network or the
disk).
"""

from __future__ import annotations

import functools
import math
import re
import xml.parsers.expat
from typing import TYPE_CHECKING, Any

from semmem.errors import BadInputError, LimitError
from semmem.inputs.limits import (
    MAX_ENTITIES,
    MAX_ENTITY_CHARS,
    MAX_ENTITY_EXPANSION,
    MAX_LITERAL_CHARS,
    MAX_NUMBER_CHARS,
    MAX_ONTOLOGY_TRIPLES,
)
from semmem.inputs.rdf_count import check_statement_count
from semmem.inputs.text import bad_iri_reason, check_text, decode, shorten

if TYPE_CHECKING:
    import rdflib

XSD = "http://www.w3.org/2001/XMLSchema#"
OWL_IMPORTS = "http://www.w3.org/2002/07/owl#imports"
NUMERIC_TYPES = {XSD + t for t in (
    "double", "float", "decimal", "integer", "int", "long", "short", "byte",
    "nonNegativeInteger", "positiveInteger", "negativeInteger", "nonPositiveInteger",
    "unsignedInt", "unsignedLong", "unsignedShort", "unsignedByte")}
_LANG = re.compile(r"[A-Za-z]{1,8}(?:-[A-Za-z0-9]{1,8})*")
_LOCAL = re.compile(r"[A-Za-z_][A-Za-z0-9_-]{0,99}")


class _Prolog(Exception):
    """Raised by the DOCTYPE reader at the first element: the prolog has been read."""


def check_xml_entities(data: bytes, origin: str) -> None:
    """Refuse an XML document whose entity declarations could expand without bound or read
    something outside the file.

    Args:
        data: the document's bytes (any encoding its XML declaration names).
        origin: the file's name, for messages.

    Raises:
        LimitError: too many entities, one too long, or references expanding beyond the limit.
        BadInputError: a nested, parameter or external entity, or an external DTD.
    """
    if b"<!" not in data[:1 << 20] and b"<!" not in data:
        return
    entities: dict[str, str] = {}
    parser = xml.parsers.expat.ParserCreate()
    parser.SetParamEntityParsing(xml.parsers.expat.XML_PARAM_ENTITY_PARSING_NEVER)

    def doctype(name: str, system_id: str | None, public_id: str | None,
                has_internal_subset: int) -> None:
        if system_id or public_id:
            raise BadInputError(f"ontology file {origin!r} names an external DTD "
                                f"({shorten(system_id or public_id)}); semmem reads nothing "
                                "outside the file", hint=_HINT)

    def entity(name: str, is_parameter: int, value: str | None, base: str | None,
               system_id: str | None, public_id: str | None, notation: str | None) -> None:
        if is_parameter:
            raise BadInputError(f"ontology file {origin!r} declares the parameter entity "
                                f"%{name}; expected only plain text entities", hint=_HINT)
        if value is None:
            raise BadInputError(f"ontology file {origin!r} declares the external entity "
                                f"&{name}; ({shorten(system_id or public_id or notation)}); "
                                "semmem reads nothing outside the file", hint=_HINT)
        if len(entities) >= MAX_ENTITIES:
            raise LimitError(f"ontology file {origin!r} declares more than {MAX_ENTITIES} XML "
                             "entities")
        if len(value) > MAX_ENTITY_CHARS:
            raise LimitError(f"ontology file {origin!r}: the XML entity &{name}; is "
                             f"{len(value):,} characters long; at most {MAX_ENTITY_CHARS:,}")
        if "&" in value or "%" in value or "<" in value:
            raise BadInputError(f"ontology file {origin!r}: the XML entity &{name}; refers to "
                                "other entities or holds markup (nested entities expand "
                                "without bound); expected plain text such as a namespace IRI",
                                hint=_HINT)
        entities[name] = value

    def first_element(*_: object) -> None:
        raise _Prolog

    parser.StartDoctypeDeclHandler = doctype
    parser.EntityDeclHandler = entity
    parser.StartElementHandler = first_element
    try:
        parser.Parse(data, True)
    except _Prolog:
        pass
    except xml.parsers.expat.ExpatError:
        return  # not well-formed: the parser that reads it says where
    if entities:
        _check_expansion(data, entities, origin)


def _check_expansion(data: bytes, entities: dict[str, str], origin: str) -> None:
    text = data.decode("utf-8", "replace")
    total = 0
    for name, value in entities.items():
        total += text.count(f"&{name};") * len(value)
        if total > MAX_ENTITY_EXPANSION:
            raise LimitError(f"ontology file {origin!r}: its XML entity references expand to "
                             f"more than {MAX_ENTITY_EXPANSION:,} characters")


_HINT = ("save the file again from Protégé (it writes only namespace entities), or write the "
         "IRIs out in full")


def check_graph_terms(graph: rdflib.Graph, origin: str, local_namespace: str) -> None:
    """Refuse a graph holding a term that memory could not keep or export.

    Args:
        graph: the parsed ontology.
        origin: the file's name, for messages.
        local_namespace: the namespace whose terms the code names (``…/base#``): their local
            names must be letters, digits, ``_`` and ``-``.

    Raises:
        BadInputError: an IRI that is not one, a semmem term with an odd local name, a bad
            language tag, a literal with characters no serialisation carries, a number that
            is not well formed or not finite, an ``owl:imports``.
        LimitError: a literal or a number too long.
    """
    import rdflib

    seen: set[object] = set()
    for triple in graph:
        for term in triple:
            if term in seen:
                continue
            seen.add(term)
            if isinstance(term, rdflib.URIRef):
                _check_iri(str(term), origin, local_namespace)
            elif isinstance(term, rdflib.Literal):
                _check_literal(term, origin, local_namespace)
    for _, target in graph.subject_objects(rdflib.URIRef(OWL_IMPORTS)):
        raise BadInputError(f"ontology file {origin!r} imports {shorten(str(target))}; semmem "
                            "reads one ontology file and fetches nothing else",
                            hint="merge the imported ontology into this one (Protégé: "
                                 "Refactor > Merge ontologies) and remove the import")


def _check_iri(iri: str, origin: str, local_namespace: str) -> None:
    reason = bad_iri_reason(iri)
    if reason is not None:
        raise BadInputError(f"ontology file {origin!r} holds the IRI {shorten(iri)}, which is "
                            f"not a valid IRI: {reason}",
                            hint="IRIs hold no spaces, quotes, '<', '>', braces or control "
                                 "characters (write a space as %20, or use a name like BigNut)")
    if iri.startswith(local_namespace) and iri != local_namespace:
        local = iri[len(local_namespace):]
        if not _LOCAL.fullmatch(local):
            raise BadInputError(f"ontology file {origin!r} names the term {shorten(local)} in "
                                f"<{local_namespace}>; expected a name of letters, digits, "
                                "'_' and '-' (at most 100, starting with a letter or '_')",
                                hint="rename it in Protégé, e.g. 'Big Nut' as BigNut")


def _check_literal(literal: rdflib.Literal, origin: str, local_namespace: str) -> None:
    text = str(literal)
    where = f"ontology file {origin!r}: the literal {shorten(text, 40)}"
    check_text(text, where, limit=MAX_LITERAL_CHARS)
    if literal.language is not None and not _LANG.fullmatch(literal.language):
        raise BadInputError(f"{where} has the language tag {shorten(literal.language)}; "
                            "expected one like 'en' or 'en-GB'")
    datatype = literal.datatype
    if datatype is None:
        return
    _check_iri(str(datatype), origin, local_namespace)
    if str(datatype) not in NUMERIC_TYPES:
        return
    if len(text) > MAX_NUMBER_CHARS:
        raise LimitError(f"{where} is a number of {len(text):,} characters; at most "
                         f"{MAX_NUMBER_CHARS}")
    name = str(datatype).rsplit("#", 1)[-1]
    value = literal.toPython()
    if getattr(literal, "ill_typed", False) or isinstance(value, str):
        raise BadInputError(f"{where} is not a valid xsd:{name}")
    if isinstance(value, float) and not math.isfinite(value):
        raise BadInputError(f"{where} (xsd:{name}) is not a finite number; semmem's numbers "
                            "(grasp forces, widths, size bounds …) must be finite")
    try:
        if not math.isfinite(float(value)):
            raise BadInputError(f"{where} (xsd:{name}) is not a finite number")
    except (OverflowError, TypeError, ValueError):
        raise BadInputError(f"{where} (xsd:{name}) is out of range") from None


def parse_rdf(data: bytes, origin: str, local_namespace: str) -> rdflib.Graph:
    """Parse an RDF file's bytes safely: RDF/XML (entities checked first) or Turtle (guessed
    from the first character, the other tried next), then every term checked.

    Args:
        data: the file's bytes.
        origin: the file's name, for messages.
        local_namespace: see ``check_graph_terms``.

    Raises:
        BadInputError: it is not UTF-8 text, does not parse, or holds what
            ``check_xml_entities`` or ``check_graph_terms`` refuse.
    """
    graph = parse_rdf_syntax(data, origin)
    check_graph_terms(graph, origin, local_namespace)
    return graph


_SYNTAX_NAMES = {"xml": "RDF/XML", "turtle": "Turtle", "nt": "N-Triples"}


def parse_rdf_syntax(data: bytes, origin: str,
                     formats: tuple[str, ...] | None = None) -> rdflib.Graph:
    """Parse an RDF file's bytes with the reading limits (UTF-8 only, XML entities checked,
    at most ``MAX_ONTOLOGY_TRIPLES``), its terms not yet checked: the reasoner's reader
    (``semmem.reasoner.owl_files``) merges local imports first and checks the merged graph
    with ``check_graph_terms``.

    Args:
        data: the file's bytes.
        origin: the file's name, for messages.
        formats: rdflib format names tried in order (``xml``, ``turtle``, ``nt``); default:
            RDF/XML and Turtle, the one the first character suggests first.

    Raises:
        BadInputError: it is not UTF-8 text, its XML entities are refused, or it parses in
            none of ``formats``.
        LimitError: more than ``MAX_ONTOLOGY_TRIPLES`` triples.
    """
    import rdflib

    decode(data, "ontology file", origin)  # rdflib reads bytes as UTF-8, whatever the XML
    if formats is None:  # declaration says: anything else is refused here, clearly
        head = data.lstrip()[:200]
        xml_first = head.startswith((b"<", b"\xef\xbb\xbf<", b"\xff\xfe<", b"\xfe\xff\x00<"))
        formats = ("xml", "turtle") if xml_first else ("turtle", "xml")
    if "xml" in formats:
        check_xml_entities(data, origin)
    errors = []
    for fmt in formats:
        check_statement_count(data, fmt, origin, MAX_ONTOLOGY_TRIPLES)  # at once, if surely
        store = _counting_store_class()(origin)
        graph = rdflib.Graph(store=store)
        try:
            graph.parse(data=data, format=fmt)
            store.limit = None  # the file is read: the graph is the caller's
            return graph
        except LimitError:
            raise
        except Exception as exc:  # rdflib raises parser-specific exceptions
            if isinstance(exc.__context__, LimitError):  # wrapped by the parser
                raise exc.__context__ from None
            errors.append(f"{fmt}: {' '.join(str(exc).split())[:300]}")
    names = " or ".join(_SYNTAX_NAMES.get(f, f) for f in formats)
    raise BadInputError(f"ontology file {origin!r} does not parse as {names} ({errors[0]})",
                        hint="open it in Protégé or check it with `rapper -c`")


@functools.cache  # made on first use: rdflib is imported only when a file is parsed
def _counting_store_class() -> Any:
    from rdflib.plugins.stores.memory import Memory

    class CountingStore(Memory):
        """rdflib's in-memory store, refusing more than ``limit`` additions while a file is
        parsed into it (so that a huge file is refused after ``MAX_ONTOLOGY_TRIPLES``
        triples, not after all of them)."""

        def __init__(self, origin: str) -> None:
            super().__init__()
            self.origin = origin
            self.limit: int | None = MAX_ONTOLOGY_TRIPLES
            self.added = 0

        def add(self, triple: Any, context: Any, quoted: bool = False) -> None:
            self.added += 1
            if self.limit is not None and self.added > self.limit:
                raise LimitError(f"ontology file {self.origin!r} holds more than "
                                 f"{self.limit:,} triples, the limit for an ontology file "
                                 "(semmem's has about 700)")
            super().add(triple, context, quoted)

    return CountingStore


def read_rdf_file(path: str, local_namespace: str) -> rdflib.Graph:
    """``parse_rdf`` of a file (size bounded, FIFOs and folders handled: ``semmem.inputs``).

    Raises:
        BadInputError: see ``parse_rdf``; or the file cannot be read.
    """
    from semmem.inputs.limits import MAX_ONTOLOGY_BYTES
    from semmem.inputs.reading import read_input

    return parse_rdf(read_input(path, "ontology file", MAX_ONTOLOGY_BYTES), str(path),
                     local_namespace)
