"""The triple count made before parsing: never above what rdflib adds, and a file past the
limit refused by it alone, while a file that is not RDF is still called so."""

from __future__ import annotations

from pathlib import Path

import pytest
import rdflib
from hypothesis import given, settings
from hypothesis import strategies as st

from semmem.errors import BadInputError, LimitError
from semmem.inputs import rdf
from semmem.inputs.rdf_count import (
    check_statement_count,
    rdfxml_lower_bound,
    turtle_lower_bound,
    turtle_prefix,
)

REPO = Path(__file__).resolve().parents[2]
EX = "http://e.org/"


def _added(data: bytes, fmt: str) -> int:
    """How many triples rdflib's parser adds (the number the limit counts)."""
    store = rdf._counting_store_class()("f")
    store.limit = None
    rdflib.Graph(store=store).parse(data=data, format=fmt)
    return int(store.added)


def _bound(data: bytes, fmt: str) -> int:
    if fmt == "xml":
        found = rdfxml_lower_bound(data, 10**9)
        assert found is not None
        return found
    return turtle_lower_bound(data)


# text that holds what the counter must not take for punctuation
_tricky = st.text(st.sampled_from(list("ab .,;#\"'<>\\\n@:")), max_size=12)
_node = st.one_of(st.integers(0, 5).map(lambda i: rdflib.URIRef(f"{EX}n{i}")),
                  st.integers(0, 3).map(lambda i: rdflib.BNode(f"b{i}")))
_object = st.one_of(_node, _tricky.map(rdflib.Literal),
                    st.floats(allow_nan=False, allow_infinity=False).map(rdflib.Literal),
                    st.integers().map(rdflib.Literal),
                    st.tuples(_tricky, st.sampled_from(["en", "de-CH"])).map(
                        lambda t: rdflib.Literal(t[0], lang=t[1])))
_triples = st.lists(st.tuples(_node, st.integers(0, 4).map(lambda i: rdflib.URIRef(f"{EX}p{i}")),
                              _object), max_size=25)


@pytest.mark.filterwarnings("ignore::UserWarning")  # rdflib's pretty-xml on lists with more
@settings(max_examples=300, deadline=None)
@given(_triples, st.sampled_from(["turtle", "nt", "xml", "pretty-xml"]),
       st.booleans())
def test_the_count_is_never_above_what_the_parser_adds(triples: list[tuple[object, ...]],
                                                        fmt: str, with_list: bool) -> None:
    graph = rdflib.Graph()
    graph.bind("ex", EX)
    for triple in triples:
        graph.add(triple)  # type: ignore[arg-type]
    if with_list and triples:
        items: list[rdflib.term.Node] = [rdflib.Literal("x. y"), rdflib.URIRef(EX + "n1")]
        head = rdflib.BNode()
        rdflib.collection.Collection(graph, head, items)
        graph.add((rdflib.URIRef(EX + "n0"), rdflib.URIRef(EX + "list"), head))
    data = graph.serialize(format=fmt, encoding="utf-8")
    parse_fmt = "xml" if "xml" in fmt else fmt
    assert _bound(data, parse_fmt) <= _added(data, parse_fmt)


@pytest.mark.parametrize("path", sorted([*REPO.glob("ontology/*.owl"), *REPO.glob("ontology/*.ttl"),
                                         *REPO.glob("tests/data/protege/*.ttl")]),
                         ids=lambda p: p.name)
def test_the_count_is_never_above_what_the_parser_adds_on_real_files(path: Path) -> None:
    fmt = "xml" if path.suffix == ".owl" else "turtle"
    data = path.read_bytes()
    assert 0 < _bound(data, fmt) <= _added(data, fmt)


def test_rdfxml_parse_types_are_counted_as_rdf_reads_them() -> None:
    data = b"""<?xml version="1.0"?>
<rdf:RDF xmlns:rdf="http://www.w3.org/1999/02/22-rdf-syntax-ns#" xmlns:ex="http://e.org/">
  <ex:Thing rdf:about="http://e.org/a">
    <ex:note rdf:parseType="Literal"><ex:b>not</ex:b><ex:c>triples</ex:c></ex:note>
    <ex:part rdf:parseType="Resource"><ex:p>1</ex:p><ex:q>2</ex:q></ex:part>
    <ex:items rdf:parseType="Collection"><ex:I rdf:about="http://e.org/i"/></ex:items>
    <ex:next><rdf:Description rdf:about="http://e.org/b"><ex:p>3</ex:p></rdf:Description></ex:next>
  </ex:Thing>
</rdf:RDF>"""
    # note, part, p, q, items, next, p: seven property elements
    assert rdfxml_lower_bound(data, 100) == 7
    assert _added(data, "xml") >= 7


def _statements(n: int, fmt: str) -> bytes:
    graph = rdflib.Graph()
    for i in range(n):
        graph.add((rdflib.URIRef(f"{EX}s{i}"), rdflib.URIRef(f"{EX}p"), rdflib.Literal(f"v. {i},")))
    return graph.serialize(format=fmt, encoding="utf-8")


@pytest.mark.parametrize("fmt", ["nt", "turtle", "xml"])
def test_a_file_past_the_limit_is_refused_before_it_is_parsed(fmt: str) -> None:
    data = _statements(1001, fmt)
    with pytest.raises(LimitError, match="more than 1,000 triples"):
        check_statement_count(data, fmt, "f", 1000)
    check_statement_count(_statements(1000, fmt), fmt, "f", 1000)  # the edge is accepted


def test_text_that_is_not_rdf_is_not_called_too_large(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setattr(rdf, "MAX_ONTOLOGY_TRIPLES", 100)
    prose = b"This is a sentence, and another; it ends. " * 500
    assert turtle_lower_bound(prose) > 100
    check_statement_count(prose, "turtle", "f", 100)  # not believed: it does not parse
    with pytest.raises(BadInputError, match="does not parse as Turtle") as info:
        rdf.parse_rdf_syntax(prose, "f", ("turtle",))
    assert not isinstance(info.value, LimitError)
    xhtml = b"<html><body>" + b"<p><b>x</b></p>" * 500 + b"</body></html>"
    assert rdfxml_lower_bound(xhtml, 100) is None  # the root is not rdf:RDF


def test_escaped_punctuation_in_names_is_not_counted() -> None:
    data = b"@prefix ex: <http://e.org/> .\nex:a\\, ex:p ex:b\\. .\nex:c ex:q ex:d\\;e, ex:f .\n"
    assert turtle_lower_bound(data) == 3  # one triple, then two objects


def test_the_prefix_ends_after_a_statement_not_inside_a_string() -> None:
    data = (b'<http://e.org/a> <http://e.org/p> """one.\n two. """ .\n'
            b'<http://e.org/b> <http://e.org/p> 1 .\n')
    assert turtle_prefix(data, size=60) == data[:data.index(b'""" .') + 5]
    assert turtle_prefix(data) == data.rstrip()
    assert turtle_prefix(b"no statement ends here") == b""
    # one long statement: cut after an object, closed
    long = b'<http://e.org/a> <http://e.org/p> "x, y", ' + b'"z", ' * 100 + b'"end" .\n'
    cut = turtle_prefix(long, size=80)
    assert cut.endswith(b'"z" .') and len(rdflib.Graph().parse(data=cut, format="turtle")) > 1
