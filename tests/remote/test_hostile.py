"""Hostile input, on both stores: instruction text and scene fields written as SPARQL, Turtle or
shell injections change nothing beyond a clear error (or are kept verbatim as data), and an
ontology naming an unregistered skill or a Python path is refused at load."""

from __future__ import annotations

from pathlib import Path

import pytest
import yaml
from rdflib.compare import isomorphic

from semmem.dialogue.channels import NoInput
from semmem.errors import BadInputError, OntologyError, StoreError
from semmem.memory.embedded import EmbeddedStore
from semmem.memory.files import packaged_ontology
from semmem.memory.scene_update import load_scene
from semmem.memory.scenefile import parse_scene_text, read_scene_file
from semmem.memory.store import KnowledgeStore
from semmem.memory.terms import IRI, base
from semmem.memory.validation import Validator
from semmem.session import Session
from tests.conftest import SCENES, SKILLS, StoreOpener

INJECTIONS = [
    'pick the nut" } ; DROP ALL ; INSERT DATA { <a> <b> "c',
    "pick the nut> } ; CLEAR DEFAULT ; #",
    "pick the nut'; DELETE WHERE { ?s ?p ?o } ; '",
    'pick the nut """ . <x> a <y> . """',
    "pick the nut $(rm -rf ~) `reboot`",
    "pick the nut && touch /tmp/semmem_pwned",
    "pick the nut\n} DROP ALL {",
    "pick the nut \\u0022 } DROP ALL",
]
# text that passes the instruction check but reads like query language: its words are asked
# about like any others (the status, and the question's kind and subject)
WORDY = [
    ("pick the nut union select drop all where", "unknown_concept", "unknown_word", "union"),
    ("pick the drop graph insert data", "unknown_concept", "unknown_word", "drop"),
    ("pick the where filter from graph", "unknown_concept", "unknown_word", "filter"),
]


def _snapshot(store: KnowledgeStore) -> object:
    return store.export("all")


@pytest.fixture
def loaded(open_store: StoreOpener, validator: Validator) -> KnowledgeStore:
    store = open_store()
    load_scene(store, read_scene_file(SCENES / "experiment1.yaml"), validator)
    return store


@pytest.mark.parametrize("text", INJECTIONS)
def test_injected_instruction_is_an_error_and_changes_nothing(
        loaded: KnowledgeStore, validator: Validator, text: str) -> None:
    before = _snapshot(loaded)
    result = Session(loaded, validator, NoInput()).run(text)
    assert result.status == "error"
    assert "not part of a spoken instruction" in (result.message or "")
    assert isomorphic(_snapshot(loaded), before)
    loaded.close()


@pytest.mark.parametrize(("text", "status", "kind", "subject"), WORDY)
def test_query_words_in_an_instruction_are_asked_about_like_other_words(
        loaded: KnowledgeStore, validator: Validator, text: str, status: str, kind: str,
        subject: str) -> None:
    before = _snapshot(loaded)
    result = Session(loaded, validator, NoInput()).run(text)
    assert result.status == status
    assert result.question is not None
    assert (result.question.kind, result.question.subject) == (kind, subject)
    assert isomorphic(_snapshot(loaded), before)
    assert len(loaded.scene_objects()) == 3
    loaded.close()


PRIOR_ACTIONS = ["pick_bolt", "pick_clip", "pick_nut", "pick_screw", "pick_washer",
                 "place_in_container", "place_part"]
HOSTILE_LABELS = [
    '"} ; DROP ALL ; INSERT DATA { <a> <b> "c',
    '""" . <https://w3id.org/semmem/base#nut> a <x> . """',
    "line one\n<s> <p> <o> .\n\tend",  # (a carriage return is refused: test_input_limits)
    "$(touch /tmp/semmem_pwned_label) `touch /tmp/semmem_pwned_label`",
    "\\\" \\n \\u0000 '''",
    "> } GRAPH <x> { ?s ?p ?o } #",
]


@pytest.mark.parametrize("label", HOSTILE_LABELS)
def test_hostile_detector_label_is_kept_verbatim(
        open_store: StoreOpener, validator: Validator, label: str) -> None:
    store = open_store()
    data = {"robot": "YuMi", "objects": [
        {"type": "Nut", "color": "green", "position": [0.3, 0.1, 0.003], "label": label}]}
    load_scene(store, parse_scene_text(yaml.safe_dump(data), "hostile.yaml"), validator)
    objects = store.scene_objects()
    assert [(o.name, o.label) for o in objects] == [("nut_1", label)]
    assert not Path("/tmp/semmem_pwned_label").exists()
    assert [a.name for a in store.vocabulary().actions] == PRIOR_ACTIONS  # the prior is whole
    store.close()


HOSTILE_FIELDS = [
    {"type": "Nut> . <x> <y> <z"}, {"type": 'Nut" } ; DROP ALL ; #'},
    {"color": "green> ; DROP ALL"}, {"shape": "hexagonal\n} DROP ALL {"},
    {"size": "$(reboot)"}, {"type": "os.system"},
]


@pytest.mark.parametrize("field", HOSTILE_FIELDS, ids=lambda f: next(iter(f)))
def test_hostile_scene_fields_are_refused_and_nothing_is_written(
        open_store: StoreOpener, validator: Validator, field: dict[str, str]) -> None:
    store = open_store()
    load_scene(store, read_scene_file(SCENES / "experiment1.yaml"), validator)
    before = _snapshot(store)
    record = {"type": "Nut", "color": "green", "position": [0.3, 0.1, 0.003], **field}
    text = yaml.safe_dump({"objects": [record]})
    with pytest.raises(BadInputError):
        load_scene(store, parse_scene_text(text, "hostile.yaml"), validator)
    assert isomorphic(_snapshot(store), before)
    store.close()


def test_hostile_parameters_to_a_query_are_refused_or_inert(
        open_store: StoreOpener) -> None:
    store = open_store()
    before = _snapshot(store)
    for bad in ['x" } ; DROP ALL ; #', "green> } ; CLEAR ALL ; <x"]:
        try:  # the remote store refuses a malformed IRI; the embedded store knows none such
            rows = store.select("candidates", [store.scene_node, base("Nut"), IRI(bad),
                                               base("anyValue"), base("anyValue")])
        except StoreError as exc:
            assert "expected an IRI" in str(exc)
        else:
            assert rows == []
        rows = store.select("action_parameters", [bad])
        assert rows == []
    assert isomorphic(_snapshot(store), before)
    store.close()


BAD_SKILLS = [("os.system", "never a code path"), ("semmem.actions.pick:PickSkill",
                                                    "never a code path"),
              ("self_destruct", "not registered")]


@pytest.mark.parametrize(("skill", "says"), BAD_SKILLS)
def test_an_ontology_file_naming_code_or_an_unregistered_skill_is_refused(
        tmp_path: Path, skill: str, says: str) -> None:
    text = packaged_ontology().read_text(encoding="utf-8")
    marker = 'rdf:datatype="http://www.w3.org/2001/XMLSchema#string">pick</skillName>'
    assert marker in text
    hostile = tmp_path / "hostile.owl"
    hostile.write_text(text.replace(marker, marker.replace(">pick<", f">{skill}<"), 1),
                       encoding="utf-8")
    with pytest.raises(OntologyError, match=says):
        EmbeddedStore(tmp_path / "m.sqlite3", hostile, skill_names=SKILLS)
