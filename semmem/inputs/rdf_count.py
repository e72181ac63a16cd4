"""A lower bound on the triples an RDF file holds, counted before rdflib parses it.

rdflib reads some ten thousand triples a second, so a file past ``MAX_ONTOLOGY_TRIPLES`` took
5–10 s to be refused at the limit. These counts run at the speed of ``re`` and ``expat`` (a
few hundred milliseconds for a file at the size limit) and never count more than the
parser will add, so a file refused by them would have been refused by the parse too:

- Turtle and N-Triples: strings, IRIs, comments and escapes in names are blanked out; then
  every statement ends with a ``.`` that is followed by white space (a prefixed name or a
  number cannot end with one), and holds at least one triple; every ``,`` adds an object,
  and so does every ``;`` that a predicate follows. ``@prefix`` and ``@base`` directives end
  with a ``.`` too and are taken off.
- RDF/XML (a document whose root is ``rdf:RDF``): every property element is one triple (node
  elements and property elements alternate; ``rdf:parseType="Resource"`` holds property
  elements, ``"Collection"`` node elements, ``"Literal"`` XML that is not RDF).

A count past the limit is believed only when the file's beginning parses in that syntax
(rdflib, its first ``PREFIX_BYTES``), so that a file that is not RDF at all is still called
so, not too large.
"""

from __future__ import annotations

import contextlib
import re
import xml.parsers.expat

from semmem.errors import LimitError

RDF_NS = "http://www.w3.org/1999/02/22-rdf-syntax-ns#"
PREFIX_BYTES = 64 * 1024

# what may hold a '.', ',' or ';' that is not punctuation (the leftmost match wins, so a '#'
# or quote inside a string or an IRI stays in it)
_OPAQUE = re.compile(rb'"""(?:[^"\\]|\\.|"(?!""))*"""' rb"|'''(?:[^'\\]|\\.|'(?!''))*'''"
                     rb'|"(?:[^"\\\n\r]|\\.)*"' rb"|'(?:[^'\\\n\r]|\\.)*'"
                     rb"|<[^<>\"{}|^`\\\s]*>" rb"|#[^\n\r]*"
                     rb"|\\.", re.DOTALL)  # and an escape in a name (ex:a\, ex:b\.)
_END = re.compile(rb"\.(?=\s|\Z)")
_MORE_PREDICATES = re.compile(rb";(?=\s*[^\s;.\]])")
_DIRECTIVE = re.compile(rb"(?<![\w:-])@(?:prefix|base)\b")


def turtle_lower_bound(data: bytes) -> int:
    """At least this many triples in ``data`` if it is Turtle or N-Triples (0 or more)."""
    bare = _OPAQUE.sub(_blank, data)
    statements = len(_END.findall(bare)) - len(_DIRECTIVE.findall(bare))
    return max(statements, 0) + bare.count(b",") + len(_MORE_PREDICATES.findall(bare))


def _blank(match: re.Match[bytes]) -> bytes:
    first = match.group()[:1]
    if first == b"\\":
        return b"x"  # a name's escaped character: part of the name
    return b" " if first == b"#" else first + first  # a comment is white space; "" and <<


def turtle_prefix(data: bytes, size: int = PREFIX_BYTES) -> bytes:
    """The file's first statements, up to a statement's end within its first ``size`` bytes;
    when none ends there (one long statement), up to its last ``,`` with the statement closed
    (``s p o1, o2 .``). Empty when neither is found."""
    head = data[:size]
    end = comma = 0
    position = 0
    for match in [*_OPAQUE.finditer(head), None]:  # the punctuation between strings, IRIs
        stop = match.start() if match is not None else len(head)  # and comments
        for dot in _END.finditer(head, position, stop):
            end = dot.end()
        found = head.rfind(b",", position, stop)
        comma = found if found >= 0 else comma
        position = match.end() if match is not None else len(head)
    if end:
        return head[:end]
    return head[:comma] + b" ." if comma else b""


class _Counted(Exception):
    """Raised by the RDF/XML counter as soon as the count passes the limit."""


def rdfxml_lower_bound(data: bytes, stop_after: int) -> int | None:
    """At least this many triples in ``data`` (RDF/XML), counted up to ``stop_after`` + 1;
    None when the document is not well-formed XML or its root is not ``rdf:RDF``."""
    parser = xml.parsers.expat.ParserCreate(namespace_separator=" ")
    parser.SetParamEntityParsing(xml.parsers.expat.XML_PARAM_ENTITY_PARSING_NEVER)
    # what the children of each open element are: "node", "property" or "literal" (not RDF)
    children: list[str] = []
    count = 0

    def start(name: str, attributes: dict[str, str]) -> None:
        nonlocal count
        if not children:  # the root
            if name != f"{RDF_NS} RDF":
                raise _Counted("not rdf:RDF")
            children.append("node")
            return
        role = children[-1]
        if role == "literal":
            children.append("literal")
        elif role == "node":
            children.append("property")
        else:  # a property element: one triple
            count += 1
            if count > stop_after:
                raise _Counted("past the limit")
            kind = attributes.get(f"{RDF_NS} parseType")
            children.append({"Resource": "property", "Collection": "node"}.get(
                kind or "", "literal" if kind else "node"))

    def end(name: str) -> None:
        children.pop()

    parser.StartElementHandler = start
    parser.EndElementHandler = end
    try:
        parser.Parse(data, True)
    except _Counted as stop:
        return count if str(stop) == "past the limit" else None
    except xml.parsers.expat.ExpatError:
        return None
    return count


def check_statement_count(data: bytes, fmt: str, origin: str, limit: int) -> None:
    """Refuse ``data`` at once when it surely holds more than ``limit`` triples in ``fmt``
    (``xml``, ``turtle`` or ``nt``); otherwise the parse counts them exactly.

    Raises:
        LimitError: more than ``limit`` triples, counted before parsing.
    """
    if fmt == "xml":
        found = rdfxml_lower_bound(data, limit)
        if found is None or found <= limit or not _begins_as(data, fmt):
            return
    else:
        found = turtle_lower_bound(data)
        if found <= limit or not _begins_as(turtle_prefix(data), fmt):
            return
    raise LimitError(f"ontology file {origin!r} holds more than {limit:,} triples, the "
                     "limit for an ontology file (semmem's has about 700)")


def _begins_as(head: bytes, fmt: str) -> bool:
    """Whether ``head`` (the file's beginning) parses in ``fmt``: for RDF/XML, the first
    ``PREFIX_BYTES`` closed after the last complete node element."""
    import rdflib

    if fmt == "xml":
        head = _rdfxml_prefix(head)
    if not head.strip():
        return False
    try:
        rdflib.Graph().parse(data=head, format=fmt)
    except Exception:  # rdflib raises parser-specific exceptions
        return False
    return True


def _rdfxml_prefix(data: bytes, size: int = PREFIX_BYTES) -> bytes:
    """The document up to the end of the last top-level node element that closes within its
    first ``size`` bytes, with ``</rdf:RDF>``'s closing tag (as the root was named) added."""
    parser = xml.parsers.expat.ParserCreate()
    depth = 0
    cut = 0
    root = ""

    def start(name: str, attributes: dict[str, str]) -> None:
        nonlocal depth, root
        if depth == 0:
            root = name
        depth += 1

    def end(name: str) -> None:
        nonlocal depth, cut
        depth -= 1
        if depth == 1:
            cut = parser.CurrentByteIndex + len(f"</{name}>".encode())

    parser.StartElementHandler = start
    parser.EndElementHandler = end
    with contextlib.suppress(xml.parsers.expat.ExpatError):  # a prefix is cut mid-element
        parser.Parse(data[:size], False)
    if not cut or not root:
        return b""
    return data[:cut] + f"</{root}>".encode()
