"""Property characteristics in grounding: inverse, symmetric and transitive object properties
and property chains declared in the ontology, as a Protégé user writes them (RDF/XML), each
compared with HermiT's realisation of the same scene.

Realisation follows an object's has-values into the prior's own assertions between named
individuals (colours, and individuals a user adds, here tones): ``hasColor ⊑ hasTone`` with
``hasTone`` transitive and ``red hasTone warm``, ``warm hasTone vivid`` makes every red part
``hasTone value vivid``.

The gold sets were written from the definitions and the workshop scene (red nut, green nut,
blue screw, red bolt, yellow washer, red clip, red part, green part, grey box) before the code
ran on them.
"""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

from semmem.grounding.references import ReferenceResolver, SceneView
from semmem.language.parser import parse
from semmem.memory.embedded import EmbeddedStore
from semmem.memory.files import packaged_shapes
from semmem.memory.scene_update import load_scene
from semmem.memory.validation import Validator
from semmem.reasoner.properties import PropertyAxioms, PropertyReasoner, property_axioms
from semmem.reasoner.realise import HasValue, Intersection, Named, definitions
from tests.conftest import SKILLS
from tests.reasoner.test_owl_semantics import (
    PROTEGE,
    hermit_instances,
    targets,
    with_fragment,
    workshop_scene,
)

B = "https://w3id.org/semmem/base#"


def _defined(name: str, label: str, restriction: str) -> str:
    return f"""
<owl:Class rdf:about="{B}{name}">
    <owl:equivalentClass>
        <owl:Class>
            <owl:intersectionOf rdf:parseType="Collection">
                <rdf:Description rdf:about="{B}Part"/>
                <owl:Restriction>
{restriction}
                </owl:Restriction>
            </owl:intersectionOf>
        </owl:Class>
    </owl:equivalentClass>
    <rdfs:label xml:lang="en">{label}</rdfs:label>
</owl:Class>"""


def _tone(name: str, *assertions: str) -> str:
    body = "".join(f"\n    {a}" for a in assertions)
    return f"""
<owl:NamedIndividual rdf:about="{B}{name}">
    <rdf:type rdf:resource="{B}Tone"/>{body}
</owl:NamedIndividual>"""


CHARACTERISTICS = "".join([
    # the properties, as Protégé writes them (Object properties tab)
    f"""
<owl:Class rdf:about="{B}Tone"/>
<owl:ObjectProperty rdf:about="{B}hasTone">
    <rdf:type rdf:resource="http://www.w3.org/2002/07/owl#TransitiveProperty"/>
</owl:ObjectProperty>
<owl:ObjectProperty rdf:about="{B}toneOf">
    <owl:inverseOf rdf:resource="{B}hasTone"/>
</owl:ObjectProperty>
<rdf:Description rdf:about="{B}hasColor">
    <rdfs:subPropertyOf rdf:resource="{B}hasTone"/>
</rdf:Description>
<owl:ObjectProperty rdf:about="{B}colourOf">
    <owl:inverseOf rdf:resource="{B}hasColor"/>
</owl:ObjectProperty>
<owl:ObjectProperty rdf:about="{B}matches">
    <rdf:type rdf:resource="http://www.w3.org/2002/07/owl#SymmetricProperty"/>
</owl:ObjectProperty>
<owl:ObjectProperty rdf:about="{B}clashesWith">
    <owl:propertyChainAxiom rdf:parseType="Collection">
        <rdf:Description rdf:about="{B}hasColor"/>
        <rdf:Description rdf:about="{B}matches"/>
    </owl:propertyChainAxiom>
</owl:ObjectProperty>
""",
    # the prior's own assertions between individuals (some written the inverse way round)
    _tone("warm", f'<hasTone rdf:resource="{B}vivid"/>'),
    _tone("vivid"),
    _tone("cool", f'<toneOf rdf:resource="{B}blue"/>'),   # blue hasTone cool
    _tone("calm", f'<toneOf rdf:resource="{B}cool"/>'),   # cool hasTone calm
    f"""
<rdf:Description rdf:about="{B}red"><hasTone rdf:resource="{B}warm"/></rdf:Description>
<rdf:Description rdf:about="{B}orange"><hasTone rdf:resource="{B}warm"/></rdf:Description>
<rdf:Description rdf:about="{B}yellow"><hasTone rdf:resource="{B}warm"/></rdf:Description>
<rdf:Description rdf:about="{B}green"><matches rdf:resource="{B}red"/></rdf:Description>
""",
    # transitive: hasColor ⊑ hasTone, red hasTone warm, warm hasTone vivid
    _defined("VividPart", "flare", f"""
                    <owl:onProperty rdf:resource="{B}hasTone"/>
                    <owl:hasValue rdf:resource="{B}vivid"/>"""),
    # transitive through assertions written with the inverse property toneOf
    _defined("CalmPart", "pebble", f"""
                    <owl:onProperty rdf:resource="{B}hasTone"/>
                    <owl:hasValue rdf:resource="{B}calm"/>"""),
    # an inverse property expression (Protégé: inverse (colourOf) value green)
    _defined("GreenPart", "sprout", f"""
                    <owl:onProperty>
                        <rdf:Description>
                            <owl:inverseOf rdf:resource="{B}colourOf"/>
                        </rdf:Description>
                    </owl:onProperty>
                    <owl:hasValue rdf:resource="{B}green"/>"""),
    # the inverse of an inverse of a transitive property, with a class as filler
    _defined("WarmToned", "glow", f"""
                    <owl:onProperty>
                        <rdf:Description>
                            <owl:inverseOf rdf:resource="{B}toneOf"/>
                        </rdf:Description>
                    </owl:onProperty>
                    <owl:someValuesFrom>
                        <owl:Class>
                            <owl:oneOf rdf:parseType="Collection">
                                <rdf:Description rdf:about="{B}warm"/>
                            </owl:oneOf>
                        </owl:Class>
                    </owl:someValuesFrom>"""),
    # a chain over a symmetric property: hasColor ∘ matches ⊑ clashesWith, green matches red
    _defined("Clashing", "spark", f"""
                    <owl:onProperty rdf:resource="{B}clashesWith"/>
                    <owl:hasValue rdf:resource="{B}green"/>"""),
])

GOLD = {
    "flare": {"nut_1", "bolt_1", "washer_1", "clip_1", "part_1"},   # red and yellow parts
    "pebble": {"screw_1"},                                           # blue → cool → calm
    "sprout": {"nut_2", "part_2"},                                   # the green parts
    "glow": {"nut_1", "bolt_1", "washer_1", "clip_1", "part_1"},     # hasTone warm
    "spark": {"nut_1", "bolt_1", "clip_1", "part_1"},               # red matches green
}
CLASS_OF = {"flare": "VividPart", "pebble": "CalmPart", "sprout": "GreenPart",
            "glow": "WarmToned", "spark": "Clashing"}


@pytest.fixture(scope="module")
def toned(tmp_path_factory: pytest.TempPathFactory) -> Iterator[EmbeddedStore]:
    folder = Path(tmp_path_factory.mktemp("toned"))
    (folder / "memory.owl").write_text(with_fragment(CHARACTERISTICS), encoding="utf-8")
    store = EmbeddedStore(folder / "memory.sqlite3", skill_names=SKILLS)
    load_scene(store, workshop_scene(), Validator(packaged_shapes()))
    yield store
    store.close()


@pytest.mark.parametrize("word", sorted(GOLD))
def test_a_property_characteristic_in_a_defined_class_is_honoured(toned: EmbeddedStore,
                                                                  word: str) -> None:
    assert targets(toned, f"pick all the {word}s") == GOLD[word]


def test_grounding_is_what_hermit_entails(toned: EmbeddedStore) -> None:
    entailed = hermit_instances(toned)
    for word, cls in CLASS_OF.items():
        assert entailed.get(cls, set()) == GOLD[word], cls
        assert targets(toned, f"pick all the {word}s") == entailed.get(cls, set()), cls


def test_an_inverse_property_expression_is_parsed() -> None:
    import rdflib

    graph = rdflib.Graph().parse(data=with_fragment(CHARACTERISTICS), format="xml")
    (green,) = definitions(graph)["GreenPart"]
    assert green == Intersection((Named("Part"), HasValue("^colourOf", "green")))


def found(store: EmbeddedStore, instruction: str) -> set[str]:
    """The objects an instruction's first phrase refers to; none when grounding asks."""
    frame = parse(instruction, store.lexicon())
    assert frame.ok, frame
    resolved = ReferenceResolver(store, store.vocabulary(),
                                 SceneView(objects=store.scene_snapshot())).resolve(
        frame.steps[0].object)
    return {o.name for o in resolved.objects} if resolved.question is None else set()


def test_without_transitivity_the_chain_of_tones_stops(tmp_path: Path) -> None:
    # the same ontology without TransitiveProperty (gold: hasTone vivid, calm and warm need
    # two steps, so no part has them; the inverse and the chain do not depend on it)
    text = CHARACTERISTICS.replace(
        '<rdf:type rdf:resource="http://www.w3.org/2002/07/owl#TransitiveProperty"/>', "")
    (tmp_path / "memory.owl").write_text(with_fragment(text), encoding="utf-8")
    store = EmbeddedStore(tmp_path / "memory.sqlite3", skill_names=SKILLS)
    try:
        load_scene(store, workshop_scene(), Validator(packaged_shapes()))
        gold = {"flare": set(), "pebble": set(), "glow": set(),
                "sprout": GOLD["sprout"], "spark": GOLD["spark"]}
        entailed = hermit_instances(store)
        for word, cls in CLASS_OF.items():
            assert entailed.get(cls, set()) == gold[word], cls
            assert found(store, f"pick all the {word}s") == gold[word], word
    finally:
        store.close()


def _reasoner(axioms: PropertyAxioms,
              parents: dict[str, tuple[str, ...]] | None = None) -> PropertyReasoner:
    table = parents or {}

    def ancestors(p: str) -> tuple[str, ...]:
        out, todo = [p], [p]
        while todo:
            for q in table.get(todo.pop(), ()):
                if q not in out:
                    out.append(q)
                    todo.append(q)
        return tuple(out)

    return PropertyReasoner(axioms, ancestors)


def test_the_property_reasoner_on_its_own() -> None:
    # gold written first: inverse of an inverse, symmetry, a chain of three, a transitive
    # property reached through a sub-property and assertions written inverse-way round
    axioms = PropertyAxioms(
        inverses={"partOf": frozenset({"hasPart"}), "hasPart": frozenset({"partOf"})},
        symmetric=frozenset({"near"}),
        transitive=frozenset({"hasPart"}),
        chains=(("reaches", ("hasColor", "near", "near")),),
        assertions=(("wheel", "partOf", "cart"), ("hub", "partOf", "wheel"),
                    ("red", "near", "orange"), ("yellow", "near", "orange")))
    reasoner = _reasoner(axioms, {"holds": ("hasPart",)})
    assert reasoner.supers("^partOf") >= {"^partOf", "hasPart"}
    assert reasoner.supers("near") == {"near", "^near"}
    got = reasoner.values([("holds", "cart"), ("hasColor", "red")])
    assert got["hasPart"] == {"cart", "wheel", "hub"}      # holds ⊑ hasPart, transitive
    assert got["^partOf"] == {"cart", "wheel", "hub"}      # hasPart ≡ inverse(partOf)
    assert got["reaches"] == {"red", "yellow"}             # red near orange near {red, yellow}
    assert "partOf" not in got                             # nothing is told partOf anything
    # a chain whose second step is derived in the prior (transitivity of hasTone there);
    # gold: red → warm → vivid, so the chain reaches both
    toned = _reasoner(PropertyAxioms(
        transitive=frozenset({"hasTone"}), chains=(("reach", ("hasColor", "hasTone")),),
        assertions=(("red", "hasTone", "warm"), ("warm", "hasTone", "vivid"))))
    assert toned.values([("hasColor", "red")])["reach"] == {"warm", "vivid"}
    # without a characteristic, nothing beyond the hierarchy
    plain = _reasoner(PropertyAxioms(assertions=axioms.assertions), {"holds": ("hasPart",)})
    assert plain.trivial
    assert plain.values([("holds", "cart")]) == {"holds": {"cart"}, "hasPart": {"cart"}}


def test_the_axioms_are_read_from_the_ontology() -> None:
    import rdflib

    axioms = property_axioms(rdflib.Graph().parse(data=with_fragment(CHARACTERISTICS),
                                                  format="xml"))
    assert axioms.transitive == {"hasTone"} and axioms.symmetric == {"matches"}
    assert axioms.inverses["hasColor"] == {"colourOf"} and axioms.inverses["toneOf"] == {
        "hasTone"}
    assert axioms.chains == (("clashesWith", ("hasColor", "matches")),)
    assert ("cool", "toneOf", "blue") in axioms.assertions
    assert ("green", "matches", "red") in axioms.assertions
    # a class named as an action's object type is no individual here (YuMi is punned as one
    # in base.owl, so its actorType assertions are kept: HermiT sees them as such too)
    assert ("pick_nut", "objectType", "Nut") not in axioms.assertions


# The same kind of edit in Protégé's Turtle layout: a part-whole pair (partOf the inverse of a
# transitive hasPart) over the has-structure: palettes have colours as parts
# (warm_palette hasPart red, house_palette hasPart warm_palette), and hasColor ⊑ partOf.
PART_WHOLE_TTL = """
###  https://w3id.org/semmem/base#hasPart
:hasPart rdf:type owl:ObjectProperty ,
                  owl:TransitiveProperty ;
         owl:inverseOf :partOf .


###  https://w3id.org/semmem/base#partOf
:partOf rdf:type owl:ObjectProperty .


###  https://w3id.org/semmem/base#hasColor
:hasColor rdfs:subPropertyOf :partOf .


###  https://w3id.org/semmem/base#Palette
:Palette rdf:type owl:Class .


###  https://w3id.org/semmem/base#warm_palette
:warm_palette rdf:type owl:NamedIndividual ,
                       :Palette ;
              :hasPart :orange ,
                       :red .


###  https://w3id.org/semmem/base#house_palette
:house_palette rdf:type owl:NamedIndividual ,
                        :Palette ;
               :hasPart :warm_palette .


###  https://w3id.org/semmem/base#HousePart
:HousePart rdf:type owl:Class ;
           owl:equivalentClass [ owl:intersectionOf ( :Part
                                                      [ rdf:type owl:Restriction ;
                                                        owl:onProperty :partOf ;
                                                        owl:hasValue :house_palette
                                                      ]
                                                    ) ;
                                 rdf:type owl:Class
                               ] ;
           rdfs:label "livery"@en .
"""


def test_a_part_whole_pair_in_protege_turtle(tmp_path: Path) -> None:
    # gold, written first: hasColor ⊑ partOf, partOf ≡ inverse(hasPart), hasPart transitive:
    # a red or orange part is partOf warm_palette, so partOf house_palette
    gold = {"nut_1", "bolt_1", "clip_1", "part_1"}  # the workshop has no orange part
    text = (PROTEGE / "base-protege.ttl").read_text(encoding="utf-8")
    cut = text.rindex("###  Generated by the OWL API")
    path = tmp_path / "memory.ttl"
    path.write_text(text[:cut] + PART_WHOLE_TTL + text[cut:], encoding="utf-8")
    store = EmbeddedStore(tmp_path / "memory.sqlite3", path, skill_names=SKILLS)
    try:
        load_scene(store, workshop_scene(), Validator(packaged_shapes()))
        assert targets(store, "pick all the liveries") == gold
        assert hermit_instances(store).get("HousePart") == gold
    finally:
        store.close()
