"""Bad scene input is refused with plain words, and nothing is written."""

from __future__ import annotations

from pathlib import Path

import pytest

from semmem.errors import SceneFileError, ValidationError
from semmem.memory.embedded import EmbeddedStore
from semmem.memory.scene_update import load_scene
from semmem.memory.scenefile import parse_scene_text, read_scene_file
from semmem.memory.validation import Validator


def load_text(store: EmbeddedStore, validator: Validator, text: str) -> None:
    load_scene(store, parse_scene_text(text, origin="bad.yaml"), validator)


@pytest.mark.parametrize(("text", "fragments"), [
    ("objects:\n  - {type: Nut, color: purpel, position: [0.4, 0, 0]}",
     ["record 1", "'color'", "colour terms", "did you mean 'purple'"]),
    ("objects:\n  - {type: Nut, position: [0.4, .nan, 0]}",
     ["record 1", "position[1]", "finite number"]),
    ("objects:\n  - {type: Nut, position: [0.4, 0, 0]}\n  - {type: Nut, position: [3.0, 0, 0]}",
     ["record 2", "position[0]", "inside the workspace"]),
    ("objects:\n  - {type: Sprokett, position: [0.4, 0, 0]}",
     ["record 1", "'type'", "type of physical object"]),
    ("objects:\n  - {type: Scerw, position: [0.4, 0, 0]}",
     ["record 1", "'type'", "type of physical object", "; did you mean 'screw'? (got 'Scerw')"]),
    ("objects:\n  - {type: Color, position: [0.4, 0, 0]}", ["'type'"]),
    ("objects:\n  - {type: Nut, position: [0.4, 0, 0], confidence: 1.5}",
     ["'confidence'", "from 0 to 1"]),
    ("objects:\n  - {type: Nut, position: [0.4, 0, 0], dimensions: [0.01, -0.01, 0.01]}",
     ["dimensions[1]"]),
    ("objects:\n  - {type: Nut, position: [0.4, 0, 0], size: enormous}", ["'size'"]),
])
def test_invalid_records_are_reported_and_nothing_is_written(
        demo_store: EmbeddedStore, validator: Validator, text: str, fragments: list[str]) -> None:
    before = demo_store.scene_objects()
    with pytest.raises(ValidationError) as info:
        load_text(demo_store, validator, text)
    message = str(info.value)
    for fragment in fragments:
        assert fragment in message
    assert "nothing was written" in message
    assert demo_store.scene_objects() == before


@pytest.mark.parametrize(("text", "fragment"), [
    ("objects: [{type: Nut}]", "'position' is missing"),
    ("objects: [{type: Nut, position: [0.4, 0]}]", "list of 3 numbers"),
    ("objects: [{type: Nut, position: ['a', 0, 0]}]", "must be a number"),
    ("objects: {type: Nut}", "'objects' must be a list"),
    # loading a scene removes what is not in it: an empty scene must be written as one
    ("objects:\n", "'objects' is empty; expected a list of records"),
    ('{"robot": "YuMi", "objects": null}', "'objects' is empty"),
    ("robot: YuMi\n", "'objects' is missing"),
    ("objects: [{type: Nut, position: [0.4, 0, 0], colour: red}]", "unknown fields"),
    ("- just a list", "expected a mapping"),
    ("objects: [ {type: Nut, position: [0.4, 0, 0]", "not valid YAML"),
])
def test_malformed_scene_files_are_refused(text: str, fragment: str) -> None:
    with pytest.raises(SceneFileError, match=fragment.replace("[", r"\[")):
        parse_scene_text(text)


def test_unreadable_scene_file(tmp_path: Path) -> None:
    with pytest.raises(SceneFileError, match="does not exist"):
        read_scene_file(tmp_path / "missing.yaml")
    binary = tmp_path / "binary.yaml"
    binary.write_bytes(b"\xff\xfe\x00garbage")
    with pytest.raises(SceneFileError, match="cannot read"):
        read_scene_file(binary)


def test_a_valid_file_conforms(validator: Validator, store: EmbeddedStore) -> None:
    from tests.conftest import SCENES

    spec = read_scene_file(SCENES / "workbench.yaml")
    assert validator.check_records(spec.objects, store.vocabulary()) == []


def test_a_problem_without_a_hint_is_the_shapes_message_alone(validator: Validator,
                                                             store: EmbeddedStore) -> None:
    from semmem.records import PerceivedObject

    (problem,) = validator.check_records(
        [PerceivedObject(position=(0.4, 0, 0), type="Nut", confidence=1.5)], store.vocabulary(),
        origin="x.yaml")
    assert str(problem) == ("x.yaml: record 1 (objects[0]), field 'confidence': confidence "
                            "must be a number from 0 to 1 (got '1.5')")


def test_a_record_that_contradicts_its_type_names_its_file(validator: Validator,
                                                           store: EmbeddedStore) -> None:
    from semmem.memory.scene_update import validate_scene

    spec = parse_scene_text("objects: [{type: Nut, shape: cylindrical, position: [0.4, 0, 0]}]",
                            origin="cell.yaml")
    with pytest.raises(ValidationError, match=r"^cell.yaml: record 1 \(objects\[0\]\) "):
        validate_scene(spec, store.vocabulary(), validator)


def test_an_action_naming_code_is_refused_at_load(validator: Validator) -> None:
    import rdflib

    from semmem.memory.files import packaged_ontology

    graph = rdflib.Graph()
    graph.parse(str(packaged_ontology()), format="xml")
    base = rdflib.Namespace("https://w3id.org/semmem/base#")
    assert validator.check_action_graph(graph) == []
    graph.set((base.pick_nut, base.skillName, rdflib.Literal("semmem.actions:run")))
    (problem,) = validator.check_action_graph(graph)
    assert (problem.where, problem.field, problem.value) == (
        "action 'pick_nut'", "skillName", "'semmem.actions:run'")
    assert problem.message.endswith("never a code path")


def test_a_signature_with_a_bad_size_is_refused_at_load_and_named_as_such(
        validator: Validator) -> None:
    import rdflib

    from semmem.memory.files import packaged_ontology

    graph = rdflib.Graph()
    graph.parse(str(packaged_ontology()), format="xml")
    base = rdflib.Namespace("https://w3id.org/semmem/base#")
    graph.set((base.signature_nut, base.longSide, rdflib.Literal(3.0)))  # 3 m
    (problem,) = validator.check_action_graph(graph)
    assert (problem.where, problem.field) == ("signature 'signature_nut'", "longSide")


def test_a_shapes_file_that_does_not_parse_is_named(tmp_path: Path) -> None:
    from semmem.errors import OntologyError

    bad = tmp_path / "shapes.ttl"
    bad.write_text("@prefix sh: <http://www.w3.org/ns/shacl#> .\nthis is not turtle\n")
    with pytest.raises(OntologyError, match=f"shapes file '{bad}' does not parse"):
        Validator(bad)


def test_a_load_time_datatype_violation_names_the_type_expected_and_an_iri_without_a_hash(
        validator: Validator) -> None:
    """A signature's size written as text is refused with the datatype its shape asks for;
    an action individual of another namespace, with a slash and no ``#`` (as Protégé names
    individuals of an ontology IRI without a fragment), is named by its whole IRI."""
    import rdflib

    from semmem.memory.files import packaged_ontology

    graph = rdflib.Graph()
    graph.parse(str(packaged_ontology()), format="xml")
    base = rdflib.Namespace("https://w3id.org/semmem/base#")
    graph.set((base.signature_nut, base.longSide, rdflib.Literal("0.02")))
    problems = validator.check_action_graph(graph)
    (problem,) = [p for p in problems if p.field == "longSide"]
    assert problem.where == "signature 'signature_nut'"
    assert problem.message.endswith(", as a number of type xsd:double"), problem.message
    assert problem.value == "'0.02', a plain string", problem.value
    graph.set((base.signature_nut, base.longSide, rdflib.Literal(0.02)))
    graph.set((base.pick_nut, base.skillName, rdflib.Literal(7)))  # no number is asked for
    (problem,) = validator.check_action_graph(graph)
    assert problem.message.endswith("never a code path, as a value of type xsd:string")
    assert problem.value == "'7', of type xsd:integer"
    graph.set((base.pick_nut, base.skillName, rdflib.Literal("pick")))
    other = rdflib.URIRef("http://example.org/cell/pick_bolt")
    for p, o in graph.predicate_objects(base.pick_nut):
        graph.add((other, p, o))
    graph.set((other, base.skillName, rdflib.Literal("semmem.actions:run")))
    (problem,) = validator.check_action_graph(graph)
    assert problem.where == "action 'http://example.org/cell/pick_bolt'"


def test_load_time_problems_name_the_field_of_a_path_and_show_the_value_by_its_local_name(
        validator: Validator) -> None:
    """The field of a sequence path (``objectType / subClassOf*``) is its first property; an
    IRI value is shown by its local name, or whole when it has no ``#``; a problem of the
    node itself (a signature's name) is of the field ``value``."""
    import rdflib

    from semmem.memory.files import packaged_ontology

    graph = rdflib.Graph()
    graph.parse(str(packaged_ontology()), format="xml")
    base = rdflib.Namespace("https://w3id.org/semmem/base#")
    graph.set((base.pick_nut, base.objectType, base.Green))
    graph.set((base.signature_nut, base.seenColor, base.Nut))
    graph.set((base.signature_nut, base.seenShape,
               rdflib.URIRef("http://example.org/shapes/round")))
    bad = base["Signature-Of-Bolt"]
    for p, o in list(graph.predicate_objects(base.signature_screw)):
        graph.add((bad, p, o))
    found = {(p.where, p.field): (p.message, p.value)
             for p in validator.check_action_graph(graph)}
    assert found == {
        ("action 'pick_nut'", "objectType"): (
            "an action's object type must be a kind of PhysicalObject", None),
        ("signature 'signature_nut'", "seenColor"): (
            "seenColor must be one of the ontology's colours", "Nut"),
        ("signature 'signature_nut'", "seenShape"): (
            "seenShape must be one of the ontology's shapes", "http://example.org/shapes/round"),
        ("signature 'Signature-Of-Bolt'", "value"): (
            "a recognition signature's name is 'signature_' and lowercase letters, digits or "
            "'_'", "Signature-Of-Bolt")}


def test_a_learning_step_is_checked_and_each_problem_names_its_field(
        validator: Validator, store: EmbeddedStore) -> None:
    """What a dialogue or lesson would learn is refused with the field each shape is about:
    a type whose parent is no kind of PhysicalObject (a path ``subClassOf+``, named by its
    shape: ``parent``), a bad name and label, an action whose opening is out of range (a
    number: its datatype named)."""
    from semmem.memory.changes import Learning, NewAction, NewClass

    vocab = store.vocabulary()
    assert validator.check_learning(Learning(classes=(
        NewClass(name="Sprocket", label="sprocket", parent="Part"),)), vocab) == []
    (robot,) = validator.check_learning(Learning(classes=(
        NewClass(name="Sprocket", label="sprocket", parent="Robot"),)), vocab)
    assert (robot.where, robot.field, robot.message) == (
        "learned term 'Sprocket'", "parent", "a learned type must be a kind of PhysicalObject")
    assert str(robot) == ("learned term 'Sprocket', field 'parent': a learned type must be a "
                          "kind of PhysicalObject")  # no value: none said
    named = {(p.field, p.value) for p in validator.check_learning(Learning(classes=(
        NewClass(name="sprocket", label="Sprocket", parent="Part"),)), vocab)}
    assert named == {("label", "'Sprocket'"), ("value", "sprocket")}
    def action(width: float | str) -> Learning:
        return Learning(actions=(NewAction(
            name="pick_nut_wide", action_class="Pick", actor_type="YuMi", object_type="Nut",
            skill="pick", parameters={"openWidth": width}),))

    assert validator.check_learning(action(0.05), vocab) == []
    (wide,) = validator.check_learning(action(0.2), vocab)
    assert (wide.where, wide.field, wide.message, wide.value) == (
        "learned term 'pick_nut_wide'", "openWidth",
        "openWidth is the gripper opening in metres, 0 to 0.05", "'0.2'")
    (text,) = validator.check_learning(action("wide"), vocab)
    assert (text.message, text.value) == (
        "openWidth is the gripper opening in metres, 0 to 0.05, as a number of type "
        "xsd:double", "'wide', of type xsd:string")
