"""The input layer (semmem.inputs): limits accept their edges and refuse one past them, JSON
is read as JSON and YAML with YAML 1.2's scalars, and whatever text the checks let through
survives every RDF serialisation unchanged (a property, checked with hypothesis)."""

from __future__ import annotations

import io
import json
import math
import os
import re

import pytest
import rdflib
from hypothesis import given, settings
from hypothesis import strategies as st

from semmem.errors import BadInputError, LimitError
from semmem.inputs import limits
from semmem.inputs.rdf import check_xml_entities
from semmem.inputs.reading import read_input, read_line
from semmem.inputs.structured import load_json, load_yaml
from semmem.inputs.text import bad_iri_reason, check_name, check_text, decode


# ---------------------------------------------------------------------- limits at their edges
def test_depth_limit_accepts_its_edge_and_refuses_one_more() -> None:
    edge = "[" * limits.MAX_DEPTH + "]" * limits.MAX_DEPTH
    assert load_json(edge, "f") is not None
    assert load_yaml(edge, "f") is not None
    beyond = "[" * (limits.MAX_DEPTH + 1) + "]" * (limits.MAX_DEPTH + 1)
    for load in (load_json, load_yaml):
        with pytest.raises(LimitError, match=f"deeper than {limits.MAX_DEPTH}"):
            load(beyond, "f")


def test_number_length_limit() -> None:
    edge = "0." + "1" * (limits.MAX_NUMBER_CHARS - 2)
    assert load_json(f"[{edge}]", "f")[0] == pytest.approx(1 / 9)
    assert load_yaml(f"[{edge}]", "f")[0] == pytest.approx(1 / 9)
    for load in (load_json, load_yaml):
        with pytest.raises(LimitError, match="characters"):
            load(f"[{edge}1]", "f")


def test_text_and_name_limits() -> None:
    assert check_text("x" * limits.MAX_LABEL_CHARS, "label")
    with pytest.raises(LimitError):
        check_text("x" * (limits.MAX_LABEL_CHARS + 1), "label")
    assert check_name("x" * limits.MAX_NAME_CHARS, "type")
    with pytest.raises(LimitError):
        check_name("x" * (limits.MAX_NAME_CHARS + 1), "type")


def test_size_limit_of_a_file_and_of_a_stream(tmp_path: pytest.TempPathFactory) -> None:
    path = tmp_path / "f.txt"  # type: ignore[operator]
    path.write_bytes(b"a" * 100)
    assert read_input(path, "f", 100) == b"a" * 100
    with pytest.raises(LimitError, match="larger than 99 bytes"):
        read_input(path, "f", 99)
    with pytest.raises(LimitError):
        read_input("-", "f", 99, stdin=io.BytesIO(b"a" * 100))
    assert read_input("-", "f", 100, stdin=io.BytesIO(b"a" * 100)) == b"a" * 100


def test_aliases_are_counted_with_what_they_repeat() -> None:
    ok = "a: &a [1, 2]\nb: [*a, *a]\n"
    assert load_yaml(ok, "f") == {"a": [1, 2], "b": [[1, 2], [1, 2]]}
    many = "a: &a x\nb: [" + ", ".join(["*a"] * (limits.MAX_ALIASES + 1)) + "]\n"
    with pytest.raises(LimitError, match="aliases"):
        load_yaml(many, "f")


# ---------------------------------------------------------------------- JSON and YAML
def test_json_is_read_as_json() -> None:
    data = load_json('{"a": [1e-2, -0.0, 3E2], "b": "\\ud83e\\udd5c"}', "f")
    assert data == {"a": [0.01, 0.0, 300.0], "b": "\U0001F95C"}
    assert math.copysign(1.0, data["a"][1]) == -1.0  # kept as JSON said; the fields make it 0


def test_yaml_reads_yaml_1_2_scalars() -> None:
    data = load_yaml("a: [1e-2, 0x1f, 0o17, .5, -.inf]\nb: yes\nc: on\nd: 2001-12-14\n"
                     "e: true\nf: ~\ng: '\\ud83e\\udd5c'\nh: \"\\ud83e\\udd5c\"\n", "f")
    assert data["a"][:4] == [0.01, 31, 15, 0.5] and data["a"][4] == -math.inf
    assert (data["b"], data["c"], data["d"], data["e"], data["f"]) == (
        "yes", "on", "2001-12-14", True, None)
    assert data["h"] == "\U0001F95C"  # the two escaped halves of a pair are one character


@pytest.mark.parametrize("text", ['{"a": 1, "a": 2}', "a: 1\na: 2\n", "{a: 1, a: 2}"])
def test_duplicate_keys_are_refused(text: str) -> None:
    load = load_json if text.startswith('{"') else load_yaml
    with pytest.raises(BadInputError, match="appears twice"):
        load(text, "f")


def test_yaml_refuses_recursive_aliases_and_code_tags() -> None:
    with pytest.raises(BadInputError, match="recursive"):
        load_yaml("a: &a [*a]\n", "f")
    with pytest.raises(BadInputError, match="not plain data"):
        load_yaml("!!python/object/apply:os.system ['true']\n", "f")
    with pytest.raises(BadInputError, match="not plain data"):
        load_yaml("a: !!binary aGk=\n", "f")


# ---------------------------------------------------------------------- decoding, lines
def test_decoding() -> None:
    assert decode(b"\xef\xbb\xbfabc", "f", "f") == "abc"
    with pytest.raises(BadInputError, match="UTF-16"):
        decode("abc".encode("utf-16"), "f", "f")
    with pytest.raises(BadInputError, match=r"offset 3 .line 1. is not valid UTF-8"):
        decode(b"caf\xe9", "f", "f")
    with pytest.raises(BadInputError, match="binary"):
        decode(b"ab\x00cd", "f", "f")


def test_lines_of_a_stream() -> None:
    stream = io.StringIO("one\r\ntwo\n" + "x" * (limits.MAX_LINE_CHARS + 1) + "\n")
    assert read_line(stream, "stdin") == "one"
    assert read_line(stream, "stdin") == "two"
    with pytest.raises(LimitError):
        read_line(stream, "stdin")


def test_a_stream_that_is_not_utf8() -> None:
    raw = io.TextIOWrapper(io.BytesIO(b"caf\xe9\n"), encoding="utf-8", errors="strict")
    with pytest.raises(BadInputError, match="not UTF-8"):
        read_line(raw, "standard input")
    escaped = io.TextIOWrapper(io.BytesIO(b"caf\xe9\n"), encoding="utf-8",
                               errors="surrogateescape")  # Python's stdin in a C locale
    with pytest.raises(BadInputError, match="not UTF-8"):
        read_line(escaped, "standard input")


# ---------------------------------------------------------------------- characters and IRIs
@pytest.mark.parametrize(("value", "fragment"), [
    ("a\x00b", "U+0000"), ("a\x01", "U+0001"), ("a\rb", "U+000D"), ("\x7f", "U+007F"),
    ("\x85", "U+0085"), ("\ud83e", "lone surrogate"), ("\uffff", "non-character"),
])
def test_characters_no_serialisation_carries_are_refused(value: str, fragment: str) -> None:
    with pytest.raises(BadInputError, match=re.escape(fragment)):
        check_text(value, "label")


def test_labels_may_hold_tabs_and_line_feeds_names_may_not() -> None:
    assert check_text("a\tb\nc", "label") == "a\tb\nc"
    with pytest.raises(BadInputError):
        check_name("a\tb", "type")


@pytest.mark.parametrize(("iri", "ok"), [
    ("https://w3id.org/semmem/base#Nut", True), ("urn:uuid:1234", True),
    ("https://example.org/a%20b", True), ("https://example.org/é", True),
    ("https://w3id.org/semmem/base#Big Nut", False), ("https://x/<a>", False),
    ("https://x/a%zz", False), ("no-scheme", False), ('https://x/"q"', False),
    ("https://x/{a}", False), ("https://x/a\\b", False), ("https://x/\x01", False),
])
def test_iri_syntax(iri: str, ok: bool) -> None:
    assert (bad_iri_reason(iri) is None) is ok


# ---------------------------------------------------------------------- XML entities
def test_protege_entities_pass_and_expansion_is_bounded() -> None:
    head = b'<?xml version="1.0"?>\n<!DOCTYPE rdf:RDF [\n <!ENTITY owl "http://www.w3.org/2002/07/owl#">\n'
    body = b']>\n<rdf:RDF xmlns:rdf="http://www.w3.org/1999/02/22-rdf-syntax-ns#"/>\n'
    check_xml_entities(head + body, "f")
    big = (b'<?xml version="1.0"?>\n<!DOCTYPE r [ <!ENTITY x "' + b"x" * 4000 + b'"> ]>\n<r>'
           + b"&x;" * (limits.MAX_ENTITY_EXPANSION // 4000 + 1) + b"</r>")
    with pytest.raises(LimitError, match="expand"):
        check_xml_entities(big, "f")
    fits = (b'<?xml version="1.0"?>\n<!DOCTYPE r [ <!ENTITY x "' + b"x" * 4000 + b'"> ]>\n<r>'
            + b"&x;" * (limits.MAX_ENTITY_EXPANSION // 4000) + b"</r>")
    check_xml_entities(fits, "f")


@pytest.mark.parametrize("fmt", ["nt", "xml"])
def test_triples_of_an_ontology_file_are_counted_while_it_is_parsed(
        monkeypatch: pytest.MonkeyPatch, fmt: str) -> None:
    from semmem.inputs import rdf

    monkeypatch.setattr(rdf, "MAX_ONTOLOGY_TRIPLES", 100)

    def document(n: int) -> bytes:
        graph = rdflib.Graph()
        for i in range(n):
            graph.add((rdflib.URIRef(f"http://e.org/s{i}"), rdflib.URIRef("http://e.org/p"),
                       rdflib.Literal(i)))
        return graph.serialize(format=fmt, encoding="utf-8")

    assert len(rdf.parse_rdf(document(100), "f", "http://e.org/")) == 100
    with pytest.raises(LimitError, match="more than 100 triples"):
        rdf.parse_rdf(document(101), "f", "http://e.org/")


# ---------------------------------------------------------------------- the property
@settings(max_examples=300, deadline=None)
@given(st.text(max_size=60))
def test_text_that_passes_the_check_survives_every_serialisation(value: str) -> None:
    try:
        check_text(value, "label")
    except BadInputError:
        return
    subject = rdflib.URIRef("https://w3id.org/semmem/scene/default#nut_1")
    predicate = rdflib.URIRef("https://w3id.org/semmem/base#detectorLabel")
    literal = rdflib.Literal(value, datatype=rdflib.XSD.string)
    graph = rdflib.Graph()
    graph.add((subject, predicate, literal))
    for fmt in ("xml", "turtle", "nt", "json-ld"):
        data = graph.serialize(format=fmt)
        back = rdflib.Graph().parse(data=data, format=fmt)
        assert [str(o) for o in back.objects(subject, predicate)] == [value], fmt


@settings(max_examples=300, deadline=None)
@given(st.text(alphabet=st.characters(codec="utf-8"), max_size=30))
def test_iris_that_pass_the_check_survive_every_serialisation(tail: str) -> None:
    iri = "https://w3id.org/semmem/scene/default#" + tail
    if bad_iri_reason(iri) is not None:
        return
    graph = rdflib.Graph()
    graph.add((rdflib.URIRef(iri), rdflib.RDF.type, rdflib.OWL.NamedIndividual))
    for fmt in ("xml", "turtle", "nt", "json-ld"):
        if fmt == "xml" and not tail:
            continue
        data = graph.serialize(format=fmt)
        back = rdflib.Graph().parse(data=data, format=fmt)
        assert {str(s) for s in back.subjects()} == {iri}, (fmt, data)


def test_json_reports_say_where() -> None:
    with pytest.raises(BadInputError, match="line 2, column 10"):
        load_json('{\n    "a": }', "f")
    assert json.loads("[1]") == load_json("[1]", "f")


# ---------------------------------------------------------------------- diagnoses
def test_os_errors_are_diagnosed_as_what_they_are(tmp_path: pytest.TempPathFactory) -> None:
    import errno

    from semmem.errors import (
        AccessDeniedError,
        FileSystemError,
        NoSpaceError,
        ReadOnlyError,
        diagnose_os_error,
    )

    path = str(tmp_path)
    cases = [(errno.ENOSPC, NoSpaceError, "no space"), (errno.EROFS, ReadOnlyError, "read-only"),
             (errno.EACCES, AccessDeniedError, "permission"),
             (errno.EISDIR, FileSystemError, "folder"), (errno.EIO, FileSystemError, "I/O")]
    for code, cls, fragment in cases:
        error = diagnose_os_error(OSError(code, os.strerror(code)), path + "/f", "write it")
        assert type(error) is cls and fragment in str(error), (code, str(error))
        assert "corrupt" not in str(error) and error.exit_code == 2


def test_an_unreadable_input_is_access_denied(monkeypatch: pytest.MonkeyPatch,
                                              tmp_path: pytest.TempPathFactory) -> None:
    import builtins

    from semmem.errors import AccessDeniedError

    path = tmp_path / "scene.yaml"  # type: ignore[operator]
    path.write_text("objects: []\n")
    real_open = builtins.open

    def refuse(file: object, *args: object, **kwargs: object) -> object:
        if str(file) == str(path):
            raise PermissionError(13, "Permission denied", str(file))
        return real_open(file, *args, **kwargs)  # type: ignore[call-overload]

    monkeypatch.setattr(builtins, "open", refuse)  # (root reads any file: as a user would)
    with pytest.raises(AccessDeniedError, match="permission denied"):
        read_input(path, "scene file", 100)


@pytest.mark.parametrize(("encoding", "says"), [("utf-16", "byte order mark of UTF-16"),
                                                ("latin-1", "not valid UTF-8")])
def test_an_ontology_file_that_is_not_utf8_is_refused_as_such(encoding: str, says: str) -> None:
    from semmem.inputs.rdf import parse_rdf

    doc = (f'<?xml version="1.0" encoding="{encoding}"?>\n<rdf:RDF xmlns:rdf='
           '"http://www.w3.org/1999/02/22-rdf-syntax-ns#" xmlns:rdfs='
           '"http://www.w3.org/2000/01/rdf-schema#"><rdf:Description rdf:about="http://e.org/#x">'
           "<rdfs:label>caf\xe9</rdfs:label></rdf:Description></rdf:RDF>")
    with pytest.raises(BadInputError, match=says):
        parse_rdf(doc.encode(encoding), "f.owl", "http://e.org/")
