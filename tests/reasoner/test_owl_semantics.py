"""OWL 2 semantics in grounding: defined classes, the inferred hierarchy and sub-properties,
on ontology edits written as Protégé saves them (RDF/XML and Turtle), each compared with what
HermiT entails for the same scene.

The gold sets below were written from the definitions before the code ran on them; the
HermiT comparison checks them once more (an entailment HermiT makes is what grounding must
find, no more, no less)."""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import replace
from pathlib import Path

import pytest
import rdflib
import rdflib.compare
from rdflib import OWL, RDF, URIRef

from semmem.grounding.actions import choose_action
from semmem.grounding.planner import ground
from semmem.grounding.references import ReferenceResolver, SceneView
from semmem.language.parser import parse
from semmem.memory.changes import SceneChange
from semmem.memory.embedded import EmbeddedStore
from semmem.memory.files import packaged_ontology, packaged_shapes
from semmem.memory.scene_update import load_scene
from semmem.memory.scenefile import read_scene_file
from semmem.memory.terms import BASE
from semmem.memory.validation import Validator
from semmem.reasoner.classification import classify
from semmem.records import PerceivedObject, SceneSpec
from tests.conftest import SCENES, SKILLS, with_fragment

PROTEGE = Path(__file__).parents[1] / "data" / "protege"

# Defined classes as Protégé writes them in RDF/XML (Class → Equivalent To).
DEFINED_RDFXML = """
<owl:Class rdf:about="https://w3id.org/semmem/base#Fastener">
    <owl:equivalentClass>
        <owl:Class>
            <owl:unionOf rdf:parseType="Collection">
                <rdf:Description rdf:about="https://w3id.org/semmem/base#Bolt"/>
                <rdf:Description rdf:about="https://w3id.org/semmem/base#Screw"/>
            </owl:unionOf>
        </owl:Class>
    </owl:equivalentClass>
    <rdfs:label xml:lang="en">fastener</rdfs:label>
</owl:Class>
<owl:Class rdf:about="https://w3id.org/semmem/base#WarningPart">
    <owl:equivalentClass>
        <owl:Class>
            <owl:intersectionOf rdf:parseType="Collection">
                <rdf:Description rdf:about="https://w3id.org/semmem/base#Part"/>
                <owl:Restriction>
                    <owl:onProperty rdf:resource="https://w3id.org/semmem/base#hasColor"/>
                    <owl:hasValue rdf:resource="https://w3id.org/semmem/base#red"/>
                </owl:Restriction>
            </owl:intersectionOf>
        </owl:Class>
    </owl:equivalentClass>
    <rdfs:label xml:lang="en">hazard</rdfs:label>
</owl:Class>
<owl:Class rdf:about="https://w3id.org/semmem/base#RoundPart">
    <owl:equivalentClass>
        <owl:Class>
            <owl:intersectionOf rdf:parseType="Collection">
                <rdf:Description rdf:about="https://w3id.org/semmem/base#Part"/>
                <owl:Restriction>
                    <owl:onProperty rdf:resource="https://w3id.org/semmem/base#hasShape"/>
                    <owl:hasValue rdf:resource="https://w3id.org/semmem/base#cylindrical"/>
                </owl:Restriction>
            </owl:intersectionOf>
        </owl:Class>
    </owl:equivalentClass>
    <rdfs:label xml:lang="en">roller</rdfs:label>
</owl:Class>
<owl:Class rdf:about="https://w3id.org/semmem/base#WarmPart">
    <owl:equivalentClass>
        <owl:Class>
            <owl:intersectionOf rdf:parseType="Collection">
                <rdf:Description rdf:about="https://w3id.org/semmem/base#Part"/>
                <owl:Restriction>
                    <owl:onProperty rdf:resource="https://w3id.org/semmem/base#hasColor"/>
                    <owl:someValuesFrom>
                        <owl:Class>
                            <owl:oneOf rdf:parseType="Collection">
                                <rdf:Description rdf:about="https://w3id.org/semmem/base#orange"/>
                                <rdf:Description rdf:about="https://w3id.org/semmem/base#red"/>
                                <rdf:Description rdf:about="https://w3id.org/semmem/base#yellow"/>
                            </owl:oneOf>
                        </owl:Class>
                    </owl:someValuesFrom>
                </owl:Restriction>
            </owl:intersectionOf>
        </owl:Class>
    </owl:equivalentClass>
    <rdfs:label xml:lang="en">ember</rdfs:label>
</owl:Class>
<owl:Class rdf:about="https://w3id.org/semmem/base#PaintedPart">
    <owl:equivalentClass>
        <owl:Class>
            <owl:intersectionOf rdf:parseType="Collection">
                <rdf:Description rdf:about="https://w3id.org/semmem/base#Part"/>
                <owl:Restriction>
                    <owl:onProperty rdf:resource="https://w3id.org/semmem/base#has"/>
                    <owl:minQualifiedCardinality rdf:datatype="http://www.w3.org/2001/XMLSchema#nonNegativeInteger">1</owl:minQualifiedCardinality>
                    <owl:onClass rdf:resource="https://w3id.org/semmem/base#Color"/>
                </owl:Restriction>
            </owl:intersectionOf>
        </owl:Class>
    </owl:equivalentClass>
    <rdfs:label xml:lang="en">gadget</rdfs:label>
</owl:Class>
<owl:Class rdf:about="https://w3id.org/semmem/base#HazardFastener">
    <owl:equivalentClass>
        <owl:Class>
            <owl:intersectionOf rdf:parseType="Collection">
                <rdf:Description rdf:about="https://w3id.org/semmem/base#Fastener"/>
                <rdf:Description rdf:about="https://w3id.org/semmem/base#WarningPart"/>
            </owl:intersectionOf>
        </owl:Class>
    </owl:equivalentClass>
    <rdfs:label xml:lang="en">danger</rdfs:label>
</owl:Class>
<owl:NamedIndividual rdf:about="https://w3id.org/semmem/base#pick_hazard">
    <rdf:type rdf:resource="https://w3id.org/semmem/base#Pick"/>
    <actorType rdf:resource="https://w3id.org/semmem/base#YuMi"/>
    <objectType rdf:resource="https://w3id.org/semmem/base#WarningPart"/>
    <skillName rdf:datatype="http://www.w3.org/2001/XMLSchema#string">pick</skillName>
    <rdfs:label xml:lang="en">pick hazard</rdfs:label>
</owl:NamedIndividual>
"""

# (type, colour) of the workshop scene; names are given in this order (nut_1, nut_2, …).
WORKSHOP = [("Nut", "red"), ("Nut", "green"), ("Screw", "blue"), ("Bolt", "red"),
            ("Washer", "yellow"), ("Clip", "red"), ("Part", "red"), ("Part", "green"),
            ("Box", "gray")]

# Gold, written from the definitions: the objects each word refers to.
GOLD = {
    "fastener": {"screw_1", "bolt_1"},
    "hazard": {"nut_1", "bolt_1", "clip_1", "part_1"},
    "roller": {"screw_1", "bolt_1"},                 # Screw, Bolt fix hasShape cylindrical
    "ember": {"nut_1", "bolt_1", "washer_1", "clip_1", "part_1"},
    "gadget": {"nut_1", "nut_2", "screw_1", "bolt_1", "washer_1", "clip_1", "part_1",
               "part_2"},                            # has ⊒ hasColor, min 1 Color
    "danger": {"bolt_1"},                            # a defined class of defined classes
}
CLASS_OF = {"fastener": "Fastener", "hazard": "WarningPart", "roller": "RoundPart",
            "ember": "WarmPart", "gadget": "PaintedPart", "danger": "HazardFastener"}


def workshop_scene() -> SceneSpec:
    objects = [PerceivedObject(type=t, color=c, position=(0.30 + 0.05 * (i % 4),
                                                          -0.15 + 0.1 * (i // 4), 0.01),
                               dimensions=(0.02, 0.02, 0.01) if t != "Box" else
                               (0.12, 0.09, 0.05))
               for i, (t, c) in enumerate(WORKSHOP)]
    return SceneSpec(objects=tuple(objects), robot="YuMi")


@pytest.fixture(scope="module")
def workshop(tmp_path_factory: pytest.TempPathFactory) -> Iterator[EmbeddedStore]:
    folder = Path(tmp_path_factory.mktemp("workshop"))
    (folder / "memory.owl").write_text(with_fragment(DEFINED_RDFXML), encoding="utf-8")
    store = EmbeddedStore(folder / "memory.sqlite3", skill_names=SKILLS)
    load_scene(store, workshop_scene(), Validator(packaged_shapes()))
    yield store
    store.close()


def targets(store: EmbeddedStore, instruction: str) -> set[str]:
    """The objects the instruction's first object phrase refers to (grounding's references,
    before any action is chosen for them)."""
    frame = parse(instruction, store.lexicon())
    assert frame.ok, frame
    resolver = ReferenceResolver(store, store.vocabulary(),
                                 SceneView(objects=store.scene_snapshot()))
    resolved = resolver.resolve(frame.steps[0].object)
    assert resolved.question is None, resolved.question
    return {o.name for o in resolved.objects}


def hermit_instances(store: EmbeddedStore) -> dict[str, set[str]]:
    """What HermiT entails for the same scene: class local name -> scene individuals."""
    graph = store.export("all")
    result = classify(graph)
    assert result.consistent

    def up(cls: str, seen: set[str]) -> set[str]:
        if cls in seen:
            return seen
        seen.add(cls)
        for sup in (*result.superclasses.get(cls, ()), *result.equivalents.get(cls, ())):
            up(sup, seen)
        return seen

    out: dict[str, set[str]] = {}
    names = {o.name for o in store.scene_objects()}
    for ind, types in result.instance_types.items():
        name = ind.rsplit("#", 1)[-1]
        if name not in names:
            continue
        closure: set[str] = set()
        for t in types:
            up(t, closure)
        for cls in closure:
            out.setdefault(cls.rsplit("#", 1)[-1], set()).add(name)
    return out


def test_the_scene_is_named_as_expected(workshop: EmbeddedStore) -> None:
    assert {o.name for o in workshop.scene_objects()} == {
        "box_1", "bolt_1", "clip_1", "nut_1", "nut_2", "part_1", "part_2", "screw_1",
        "washer_1"}


@pytest.mark.parametrize("word", sorted(GOLD))
def test_a_defined_class_is_a_word_and_finds_what_it_defines(workshop: EmbeddedStore,
                                                             word: str) -> None:
    frame = parse(f"pick all the {word}s", workshop.lexicon())
    assert frame.ok and not frame.unknown, frame
    assert targets(workshop, f"pick all the {word}s") == GOLD[word]


def test_grounding_is_what_hermit_entails(workshop: EmbeddedStore) -> None:
    entailed = hermit_instances(workshop)
    for word, cls in CLASS_OF.items():
        assert entailed.get(cls, set()) == GOLD[word], cls
        assert targets(workshop, f"pick all the {word}s") == entailed.get(cls, set())


def test_the_inferred_hierarchy_is_the_vocabularys(workshop: EmbeddedStore) -> None:
    vocab = workshop.vocabulary()
    assert vocab.is_a("Screw", "Fastener") and vocab.is_a("Bolt", "Fastener")
    assert vocab.is_a("Fastener", "Part") and vocab.is_physical_type("Fastener")
    assert vocab.is_a("Screw", "RoundPart") and not vocab.is_a("Nut", "RoundPart")
    assert not vocab.is_a("Nut", "Fastener")


def test_a_defined_class_in_attributes_and_negation(workshop: EmbeddedStore) -> None:
    assert targets(workshop, "pick the red fastener") == {"bolt_1"}
    assert targets(workshop, "pick the nut that is not a hazard") == {"nut_2"}


@pytest.mark.parametrize(("instruction", "gold"), [
    # gold, written from the definitions and the scene (all but the hexagonal gadgets and the
    # small hazards before the code ran on them): a defined class's members narrowed by
    # colour, size and shape (the scene's parts are all small)
    ("pick all the red gadgets", {"nut_1", "bolt_1", "clip_1", "part_1"}),
    ("pick all the green gadgets", {"nut_2", "part_2"}),
    ("pick the yellow ember", {"washer_1"}),
    ("pick all the cylindrical gadgets", {"screw_1", "bolt_1"}),
    ("pick all the hexagonal gadgets", {"nut_1", "nut_2"}),
    ("pick all the small hazards", {"nut_1", "bolt_1", "clip_1", "part_1"}),
    ("pick all the cylindrical fasteners", {"screw_1", "bolt_1"}),
    ("pick the blue fastener", {"screw_1"}),
])
def test_a_defined_class_narrowed_by_colour_size_and_shape(
        workshop: EmbeddedStore, instruction: str, gold: set[str]) -> None:
    assert targets(workshop, instruction) == gold


def test_a_defined_class_nothing_fits_is_asked_about(workshop: EmbeddedStore) -> None:
    """No gadget is big: nothing is picked, a small one is offered. No hazard is blue, and
    a hazard is red by definition: nothing is close."""
    for instruction, status, start in (
            ("pick the big gadget", "needs_answer",
             "I see no big gadget. The closest is bolt_1: bolt_1 is a red small bolt; is "
             "small, not big."),
            ("pick the blue hazard", "no_match", "I see no blue hazard, and nothing close")):
        frame = parse(instruction, workshop.lexicon())
        resolver = ReferenceResolver(workshop, workshop.vocabulary(),
                                     SceneView(objects=workshop.scene_snapshot()))
        resolved = resolver.resolve(frame.steps[0].object)
        assert resolved.objects == [] and resolved.question is not None, instruction
        assert resolved.question.status == status
        assert resolved.question.text.startswith(start), resolved.question.text


def test_an_action_for_a_defined_class_applies_to_what_it_defines(
        workshop: EmbeddedStore) -> None:
    # part_1 is a plain Part (no pick action of its own); it is red, so a WarningPart
    plan = ground(parse("pick all the hazards", workshop.lexicon()), workshop)
    assert plan.question is None, plan.question
    assert {s.target.name: s.action_individual for s in plan.steps} == {
        "nut_1": "pick_nut", "bolt_1": "pick_bolt", "clip_1": "pick_clip",
        "part_1": "pick_hazard"}
    # the green one is no WarningPart: no action applies
    vocab = workshop.vocabulary()
    green = workshop.scene_snapshot()["part_2"]
    choice = choose_action(workshop, vocab, term="pick", robot_type="YuMi", object_type="Part",
                           object_types=vocab.entailed_types(green))
    assert choice.action is None and choice.question is not None
    assert choice.question.status == "refused"


def _store_on(folder: Path, name: str, text: str) -> EmbeddedStore:
    path = folder / name
    path.write_text(text, encoding="utf-8")
    return EmbeddedStore(folder / "memory.sqlite3", path, skill_names=SKILLS)


FASTENER_TTL = """
###  https://w3id.org/semmem/base#Fastener
:Fastener rdf:type owl:Class ;
          owl:equivalentClass [ rdf:type owl:Class ;
                                owl:unionOf ( :Bolt
                                              :Screw
                                            )
                              ] ;
          rdfs:subClassOf :Part ;
          rdfs:label "fastener"@en .
"""


def test_a_protege_turtle_file_holds_base_owl() -> None:
    ours = rdflib.Graph().parse(packaged_ontology())
    theirs = rdflib.Graph().parse(PROTEGE / "base-protege.ttl", format="turtle")
    assert rdflib.compare.isomorphic(ours, theirs)


def test_a_protege_turtle_file_works_end_to_end(tmp_path: Path) -> None:
    text = (PROTEGE / "base-protege.ttl").read_text(encoding="utf-8")
    cut = text.rindex("###  Generated by the OWL API")
    store = _store_on(tmp_path, "memory.ttl", text[:cut] + FASTENER_TTL + text[cut:])
    try:
        load_scene(store, SceneSpec(objects=(
            PerceivedObject(type="Nut", color="green", position=(0.36, 0.1, 0.003)),
            PerceivedObject(type="Screw", color="blue", position=(0.36, -0.1, 0.005))),
            robot="YuMi"), Validator(packaged_shapes()))
        # an asserted superclass as well as the definition: found by the inferred hierarchy
        assert targets(store, "pick the fastener") == {"screw_1"}
    finally:
        store.close()


def test_the_same_ontology_is_classified_once(tmp_path: Path,
                                              monkeypatch: pytest.MonkeyPatch) -> None:
    import semmem.reasoner.classification as classification

    monkeypatch.setenv("SEMMEM_REASONER_CACHE", str(tmp_path / "cache"))
    runs = []
    real = classification.classify
    monkeypatch.setattr(classification, "classify",
                        lambda g, server=None: runs.append(1) or real(g, server))
    text = with_fragment(DEFINED_RDFXML)
    for i in range(2):
        folder = tmp_path / f"m{i}"
        folder.mkdir()
        store = _store_on(folder, "memory.owl", text)
        assert store.vocabulary().is_a("Screw", "Fastener")
        store.close()
    assert len(runs) == 1


def test_hermit_parse_of_individual_types() -> None:
    g = rdflib.Graph().parse(packaged_ontology())
    result = classify(g)
    assert result.consistent and not result.unsatisfiable
    assert (BASE + "Color") in result.instance_types[BASE + "red"]
    assert URIRef(BASE + "Robot") in {URIRef(s) for s in result.superclasses[BASE + "YuMi"]}
    assert (URIRef(BASE + "YuMi"), RDF.type, OWL.Class) in g


EQUIVALENT_PROPERTY = """
<owl:ObjectProperty rdf:about="https://w3id.org/semmem/base#hasColour">
    <owl:equivalentProperty rdf:resource="https://w3id.org/semmem/base#hasColor"/>
</owl:ObjectProperty>
<owl:Class rdf:about="https://w3id.org/semmem/base#Marker">
    <owl:equivalentClass>
        <owl:Class>
            <owl:intersectionOf rdf:parseType="Collection">
                <rdf:Description rdf:about="https://w3id.org/semmem/base#Part"/>
                <owl:Restriction>
                    <owl:onProperty rdf:resource="https://w3id.org/semmem/base#hasColour"/>
                    <owl:hasValue rdf:resource="https://w3id.org/semmem/base#blue"/>
                </owl:Restriction>
            </owl:intersectionOf>
        </owl:Class>
    </owl:equivalentClass>
    <rdfs:label xml:lang="en">marker</rdfs:label>
</owl:Class>
"""


def test_a_restriction_on_an_equivalent_property(tmp_path: Path) -> None:
    # gold: the blue screw of Experiment 1 (hasColour ≡ hasColor), and nothing else
    store = _store_on(tmp_path, "memory.owl", with_fragment(EQUIVALENT_PROPERTY))
    try:
        load_scene(store, read_scene_file(SCENES / "experiment1.yaml"),
                   Validator(packaged_shapes()))
        assert targets(store, "pick the marker") == {"screw_1"}
        assert hermit_instances(store).get("Marker") == {"screw_1"}
    finally:
        store.close()


def test_the_entailed_types_follow_the_snapshot_kept_in_place(tmp_path: Path) -> None:
    # gold, written before the run: nut_1 taken away, part_2 repainted red and clip_1
    # repainted green leave the red parts bolt_1, part_1 and part_2 as hazards
    # (WarningPart ≡ Part ⊓ hasColor red): an object leaves a defined class it no longer fits
    gold = {"bolt_1", "part_1", "part_2"}
    store = _store_on(tmp_path, "memory.owl", with_fragment(DEFINED_RDFXML))
    try:
        load_scene(store, workshop_scene(), Validator(packaged_shapes()))
        assert targets(store, "pick all the hazards") == GOLD["hazard"]  # index built
        snapshot = store.scene()
        repainted = (replace(snapshot.objects["part_2"], color="red"),
                     replace(snapshot.objects["clip_1"], color="green"))
        store.apply_scene_change(SceneChange(update=repainted, remove=("nut_1",),
                                             basis=snapshot.version))
        assert store.scene() is snapshot  # kept in place, not read again
        assert targets(store, "pick all the hazards") == gold
        plan = ground(parse("pick all the hazards", store.lexicon()), store)  # the planner's
        assert {s.target.name for s in plan.steps} == gold  # view: the snapshot's own dict
        assert hermit_instances(store).get("WarningPart") == gold
    finally:
        store.close()
    again = EmbeddedStore(tmp_path / "memory.sqlite3", tmp_path / "memory.owl",
                          skill_names=SKILLS)  # a fresh read of the same scene agrees
    try:
        assert targets(again, "pick all the hazards") == gold
    finally:
        again.close()
