"""Checks at every entry of an ontology: an inconsistent or unsatisfiable edit, a network
import, an imported action naming code, a syntax semmem does not read, an invalid IRI are
refused before anything runs (exit 2, nothing changed), with the axioms or the format named;
local imports (Protégé's catalog) and Protégé's save formats work. Gold outcomes were
written before the code ran on these files."""

from __future__ import annotations

import json
import socket
from pathlib import Path

import pytest
from click.testing import CliRunner

from semmem.cli import main
from semmem.errors import OntologyError
from semmem.learning.learner import Learner, relink
from semmem.memory.changes import Learning
from semmem.memory.embedded import EmbeddedStore
from semmem.memory.files import packaged_ontology, packaged_shapes
from semmem.memory.scene_update import load_scene
from semmem.memory.scenefile import read_scene_file
from semmem.memory.validation import Validator
from semmem.reasoner.owl_files import OntologyFormat, detect_format, parse_bytes
from tests.conftest import SCENES, SKILLS, with_fragment

S = "https://w3id.org/semmem/base#"

ODD_INDIVIDUAL = f"""
<owl:NamedIndividual rdf:about="{S}odd_part">
    <rdf:type rdf:resource="{S}Nut"/>
    <rdf:type rdf:resource="{S}Screw"/>
</owl:NamedIndividual>
"""
GIZMO = f"""
<owl:Class rdf:about="{S}Gizmo">
    <rdfs:subClassOf rdf:resource="{S}Nut"/>
    <rdfs:subClassOf rdf:resource="{S}Screw"/>
    <rdfs:label xml:lang="en">gizmo</rdfs:label>
</owl:Class>
"""
PARTS_RDFXML = """<?xml version="1.0"?>
<rdf:RDF xmlns="http://example.org/parts#"
     xml:base="http://example.org/parts"
     xmlns:owl="http://www.w3.org/2002/07/owl#"
     xmlns:rdf="http://www.w3.org/1999/02/22-rdf-syntax-ns#"
     xmlns:xml="http://www.w3.org/XML/1998/namespace"
     xmlns:xsd="http://www.w3.org/2001/XMLSchema#"
     xmlns:rdfs="http://www.w3.org/2000/01/rdf-schema#"
     xmlns:semmem="https://w3id.org/semmem/base#">
    <owl:Ontology rdf:about="http://example.org/parts"/>
    <owl:Class rdf:about="https://w3id.org/semmem/base#Sprocket">
        <rdfs:subClassOf rdf:resource="https://w3id.org/semmem/base#Part"/>
        <rdfs:label xml:lang="en">sprocket</rdfs:label>
    </owl:Class>
%s</rdf:RDF>
"""
EVIL_ACTION = """    <owl:NamedIndividual rdf:about="https://w3id.org/semmem/base#pick_sprocket">
        <rdf:type rdf:resource="https://w3id.org/semmem/base#Pick"/>
        <semmem:actorType rdf:resource="https://w3id.org/semmem/base#YuMi"/>
        <semmem:objectType rdf:resource="https://w3id.org/semmem/base#Sprocket"/>
        <semmem:skillName rdf:datatype="http://www.w3.org/2001/XMLSchema#string">os.system</semmem:skillName>
    </owl:NamedIndividual>
"""
CATALOG = """<?xml version="1.0" encoding="UTF-8" standalone="no"?>
<catalog prefer="public" xmlns="urn:oasis:names:tc:entity:xmlns:xml:catalog">
    <group id="Folder Repository, directory=, recursive=false, Auto-Update=false, version=2"
           prefer="public" xml:base="">
        <uri id="User Entered Import Resolution" name="http://example.org/parts" uri="parts.owl"/>
    </group>
</catalog>
"""


def base_text() -> str:
    return packaged_ontology().read_text(encoding="utf-8")


def with_import(iri: str) -> str:
    text = base_text()
    head = '<owl:Ontology rdf:about="https://w3id.org/semmem/base">'
    return text.replace(head, head + f'\n  <owl:imports rdf:resource="{iri}"/>', 1)


def open_memory(folder: Path) -> EmbeddedStore:
    return EmbeddedStore(folder / "memory.sqlite3", skill_names=SKILLS)


@pytest.fixture
def no_network(monkeypatch: pytest.MonkeyPatch) -> list[object]:
    """Every attempt to open a connection, recorded (and refused)."""
    attempts: list[object] = []

    def refuse(self: socket.socket, address: object) -> None:
        attempts.append(address)
        raise OSError("the tests have no network")

    monkeypatch.setattr(socket.socket, "connect", refuse)
    return attempts


def test_an_inconsistent_edit_is_refused_with_its_axioms_and_changes_nothing(
        tmp_path: Path) -> None:
    store = open_memory(tmp_path)
    load_scene(store, read_scene_file(SCENES / "experiment1.yaml"), Validator(packaged_shapes()))
    version = store.prior_version()
    store.close()
    good = (tmp_path / "memory.owl").read_bytes()
    (tmp_path / "memory.owl").write_text(with_fragment(ODD_INDIVIDUAL), encoding="utf-8")
    with pytest.raises(OntologyError) as caught:
        open_memory(tmp_path)
    message = str(caught.value)
    assert caught.value.exit_code == 2
    assert "odd_part" in message and "inconsistent" in message
    assert "DisjointClasses(Nut Screw Bolt Washer Clip)" in message
    assert "ClassAssertion(Nut odd_part)" in message
    assert "ClassAssertion(Screw odd_part)" in message
    (tmp_path / "memory.owl").write_bytes(good)
    store = open_memory(tmp_path)
    try:
        assert store.prior_version() == version
        assert [o.name for o in store.scene_objects()] == ["box_1", "nut_1", "screw_1"]
    finally:
        store.close()


def test_an_unsatisfiable_class_is_refused_with_its_axioms(tmp_path: Path) -> None:
    (tmp_path / "memory.owl").write_text(with_fragment(GIZMO), encoding="utf-8")
    with pytest.raises(OntologyError) as caught:
        open_memory(tmp_path)
    message = str(caught.value)
    assert "class Gizmo can have no instances" in message
    assert "SubClassOf(Gizmo Nut)" in message and "SubClassOf(Gizmo Screw)" in message


def test_the_command_line_refuses_an_inconsistent_edit_with_exit_2(tmp_path: Path) -> None:
    (tmp_path / "memory.owl").write_text(with_fragment(ODD_INDIVIDUAL), encoding="utf-8")
    result = CliRunner().invoke(main, ["run", "pick the screw", "--no-sim", "--json",
                                       "--memory", str(tmp_path / "memory.sqlite3")])
    assert result.exit_code == 2
    out = json.loads(result.stdout.strip().splitlines()[-1])
    assert out["status"] == "error" and out["error"] == "OntologyError"
    assert "ClassAssertion(Screw odd_part)" in out["message"]
    assert "Traceback" not in result.stdout + result.stderr


def test_an_http_import_is_never_fetched(tmp_path: Path, no_network: list[object]) -> None:
    (tmp_path / "memory.owl").write_text(with_import("http://example.org/parts"),
                                         encoding="utf-8")
    with pytest.raises(OntologyError, match="does not fetch"):
        open_memory(tmp_path)
    assert no_network == []


def test_an_import_mapped_by_protege_catalog_is_merged(tmp_path: Path,
                                                       no_network: list[object]) -> None:
    (tmp_path / "parts.owl").write_text(PARTS_RDFXML % "", encoding="utf-8")
    (tmp_path / "catalog-v001.xml").write_text(CATALOG, encoding="utf-8")
    (tmp_path / "memory.owl").write_text(with_import("http://example.org/parts"),
                                         encoding="utf-8")
    store = open_memory(tmp_path)
    try:
        assert store.lexicon().types.get("sprocket") == "Sprocket"
        assert store.vocabulary().is_a("Sprocket", "Part")
    finally:
        store.close()
    assert no_network == []


def test_an_imported_action_passes_the_same_skill_check(tmp_path: Path) -> None:
    (tmp_path / "parts.owl").write_text(PARTS_RDFXML % EVIL_ACTION, encoding="utf-8")
    (tmp_path / "memory.owl").write_text(with_import((tmp_path / "parts.owl").as_uri()),
                                         encoding="utf-8")
    with pytest.raises(OntologyError, match=r"os\.system"):
        open_memory(tmp_path)


def test_an_import_declared_by_a_file_beside_it_is_found_without_a_catalog(
        tmp_path: Path, no_network: list[object]) -> None:
    (tmp_path / "parts.owl").write_text(PARTS_RDFXML % "", encoding="utf-8")
    (tmp_path / "memory.owl").write_text(with_import("http://example.org/parts"),
                                         encoding="utf-8")
    store = open_memory(tmp_path)
    try:
        assert store.vocabulary().is_a("Sprocket", "Part")
    finally:
        store.close()
    assert no_network == []


def test_an_import_outside_the_ontologys_folder_is_refused(tmp_path: Path) -> None:
    outside = tmp_path / "elsewhere.owl"
    outside.write_text(PARTS_RDFXML % "", encoding="utf-8")
    (tmp_path / "mem").mkdir()
    (tmp_path / "mem" / "memory.owl").write_text(with_import(outside.as_uri()),
                                                 encoding="utf-8")
    with pytest.raises(OntologyError, match="outside its folder"):
        open_memory(tmp_path / "mem")


MANCHESTER = b"""Prefix: : <https://w3id.org/semmem/base#>
Ontology: <https://w3id.org/semmem/base>
Class: Fastener
    EquivalentTo: Bolt or Screw
"""
FUNCTIONAL = b"""Prefix(:=<https://w3id.org/semmem/base#>)
Ontology(<https://w3id.org/semmem/base>
Declaration(Class(:Fastener))
)
"""
OWLXML = b"""<?xml version="1.0"?>
<!DOCTYPE Ontology [
    <!ENTITY xsd "http://www.w3.org/2001/XMLSchema#" >
]>
<Ontology xmlns="http://www.w3.org/2002/07/owl#"
     xml:base="http://example.org/parts"
     ontologyIRI="http://example.org/parts">
    <Prefix name="" IRI="http://example.org/parts#"/>
    <Declaration>
        <Class IRI="#Sprocket"/>
    </Declaration>
    <SubClassOf>
        <Class IRI="#Sprocket"/>
        <Class IRI="https://w3id.org/semmem/base#Part"/>
    </SubClassOf>
</Ontology>
"""


@pytest.mark.parametrize(("data", "fmt"), [
    (MANCHESTER, "Manchester syntax"), (FUNCTIONAL, "OWL functional syntax"),
    (b"format-version: 1.2\nontology: x\n", "OBO")])
def test_a_format_semmem_does_not_read_is_named(tmp_path: Path, data: bytes, fmt: str) -> None:
    (tmp_path / "memory.owl").write_bytes(data)
    with pytest.raises(OntologyError) as caught:
        open_memory(tmp_path)
    assert f"is in {fmt}" in str(caught.value)
    assert "RDF/XML" in (caught.value.hint or "")


def test_protege_formats_are_told_apart() -> None:
    assert detect_format(base_text().encode()) is OntologyFormat.RDFXML
    assert detect_format(OWLXML) is OntologyFormat.OWLXML
    ttl = (Path(__file__).parents[1] / "data" / "protege" / "base-protege.ttl").read_bytes()
    assert detect_format(ttl) is OntologyFormat.TURTLE
    nt = b"<https://w3id.org/semmem/base> <http://www.w3.org/1999/02/22-rdf-syntax-ns#type> " \
         b"<http://www.w3.org/2002/07/owl#Ontology> .\n"
    assert detect_format(nt) is OntologyFormat.TURTLE  # N-Triples, as a SPARQL server sends


def test_owlxml_is_read() -> None:
    graph, fmt = parse_bytes(OWLXML, "parts.owx")
    assert fmt is OntologyFormat.OWLXML
    triples = {(str(s), str(p), str(o)) for s, p, o in graph}
    assert ("http://example.org/parts#Sprocket",
            "http://www.w3.org/2000/01/rdf-schema#subClassOf", S + "Part") in triples


def test_an_invalid_iri_is_refused(tmp_path: Path) -> None:
    bad = f'<owl:Class rdf:about="{S}Bad{{Class}}"><rdfs:subClassOf rdf:resource="{S}Part"/>' \
          "</owl:Class>\n"
    (tmp_path / "memory.owl").write_text(with_fragment(bad), encoding="utf-8")
    with pytest.raises(OntologyError, match=r"Bad\{Class\}.*not a valid IRI"):
        open_memory(tmp_path)


LAUGHS = """<?xml version="1.0"?>
<!DOCTYPE rdf:RDF [
    <!ENTITY lol "lol">
    <!ENTITY lol2 "&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;&lol;">
]>
"""


def test_an_imported_file_is_read_with_the_input_layers_entity_guard(
        tmp_path: Path, no_network: list[object]) -> None:
    # issue 14's guard holds for the files the reasoner's reader imports, not only for the
    # ontology file itself: nested entities ("billion laughs") are refused, named
    parts = PARTS_RDFXML.replace('<?xml version="1.0"?>\n', LAUGHS, 1) % ""
    (tmp_path / "parts.owl").write_text(parts, encoding="utf-8")
    (tmp_path / "catalog-v001.xml").write_text(CATALOG, encoding="utf-8")
    (tmp_path / "memory.owl").write_text(with_import("http://example.org/parts"),
                                         encoding="utf-8")
    with pytest.raises(OntologyError, match=r"parts\.owl.*&lol2; refers to other entities"):
        open_memory(tmp_path)
    assert no_network == []


def test_an_imported_file_holding_an_invalid_iri_or_no_utf8_is_refused(
        tmp_path: Path) -> None:
    bad = f'    <owl:Class rdf:about="{S}Big Nut"/>\n'
    (tmp_path / "parts.owl").write_text(PARTS_RDFXML % bad, encoding="utf-8")
    (tmp_path / "catalog-v001.xml").write_text(CATALOG, encoding="utf-8")
    (tmp_path / "memory.owl").write_text(with_import("http://example.org/parts"),
                                         encoding="utf-8")
    with pytest.raises(OntologyError, match="not a valid IRI: it holds a space"):
        open_memory(tmp_path)
    (tmp_path / "parts.owl").write_bytes((PARTS_RDFXML % "").encode("utf-16"))
    with pytest.raises(OntologyError, match="UTF-8"):
        open_memory(tmp_path)


RED_IS_NO_WASHER = f"""
<owl:Class rdf:about="{S}WarningPart">
    <owl:equivalentClass>
        <owl:Class>
            <owl:intersectionOf rdf:parseType="Collection">
                <rdf:Description rdf:about="{S}Part"/>
                <owl:Restriction>
                    <owl:onProperty rdf:resource="{S}hasColor"/>
                    <owl:hasValue rdf:resource="{S}green"/>
                </owl:Restriction>
            </owl:intersectionOf>
        </owl:Class>
    </owl:equivalentClass>
    <owl:disjointWith rdf:resource="{S}Washer"/>
    <rdfs:label xml:lang="en">hazard</rdfs:label>
</owl:Class>
"""


def test_learning_that_hermit_finds_inconsistent_changes_nothing(tmp_path: Path) -> None:
    (tmp_path / "memory.owl").write_text(with_fragment(RED_IS_NO_WASHER), encoding="utf-8")
    store = open_memory(tmp_path)
    validator = Validator(packaged_shapes())
    try:
        load_scene(store, read_scene_file(SCENES / "experiment1.yaml"), validator)
        before = (tmp_path / "memory.owl").read_bytes()
        # nut_1 is green, so a WarningPart, which no Washer is
        with pytest.raises(OntologyError, match="inconsistent") as caught:
            Learner(store, validator).commit(Learning(relinks=(relink("nut_1", "Washer"),)))
        message = str(caught.value)
        assert "ClassAssertion(Washer nut_1)" in message
        assert "EquivalentClasses(WarningPart …) holds for nut_1" in message
        assert "DisjointClasses(WarningPart Washer)" in message
        assert store.scene_snapshot()["nut_1"].type == "Nut"
        assert (tmp_path / "memory.owl").read_bytes() == before
    finally:
        store.close()


def _check(*args: str) -> tuple[int, dict[str, object]]:
    result = CliRunner().invoke(main, ["check", "--json", *args])
    return result.exit_code, json.loads(result.stdout)


def test_semmem_check_reports_the_state(tmp_path: Path) -> None:
    code, report = _check("--ontology", str(packaged_ontology()))
    assert code == 0 and report["ok"] is True and report["consistent"] is True
    assert report["format"] == "RDF/XML" and report["unsatisfiable"] == []
    odd = tmp_path / "odd.owl"
    odd.write_text(with_fragment(ODD_INDIVIDUAL + GIZMO), encoding="utf-8")
    code, report = _check("--ontology", str(odd))
    assert code == 2 and report["ok"] is False and report["consistent"] is False
    assert any("odd_part" in str(p) for p in report["problems"])  # type: ignore[attr-defined]
    gizmo = tmp_path / "gizmo.owl"
    gizmo.write_text(with_fragment(GIZMO), encoding="utf-8")
    code, report = _check("--ontology", str(gizmo))
    assert code == 2 and report["consistent"] is True and report["unsatisfiable"] == ["Gizmo"]
    manchester = tmp_path / "m.omn"
    manchester.write_bytes(MANCHESTER)
    code, report = _check("--ontology", str(manchester))
    assert code == 2 and "Manchester syntax" in str(report["problems"])


def test_learning_keeps_a_turtle_ontology_file_turtle(tmp_path: Path) -> None:
    path = tmp_path / "memory.ttl"
    path.write_bytes((Path(__file__).parents[1] / "data" / "protege" /
                      "base-protege.ttl").read_bytes())
    store = EmbeddedStore(tmp_path / "memory.sqlite3", path, skill_names=SKILLS)
    try:
        Learner(store, Validator(packaged_shapes())).commit(
            Learning(synonyms=(("Screw", "fixing"),)))
    finally:
        store.close()
    assert detect_format(path.read_bytes()) is OntologyFormat.TURTLE
    store = EmbeddedStore(tmp_path / "memory.sqlite3", path, skill_names=SKILLS)
    try:
        assert store.lexicon().types.get("fixing") == "Screw"
    finally:
        store.close()
