"""Action classes below a grouping class: in Protégé one may gather Pick and Place under a class
of their own ("Manipulation", itself under Action). They stay actions: their verbs are words,
their individuals are chosen, and a sub-action's individuals apply to its parent's verb. The
grouping class's own verb ("handle") finds picks and places alike: it is refused, not guessed.

Found by a mutant of ``choose_action`` (an action the SPARQL rows name but the vocabulary did
not hold): the vocabulary's action and verb queries asked for *direct* subclasses of Action, so
with Pick under a grouping class every pick action was gone ("No action lets YuMi pick a nut").
"""

from __future__ import annotations

from collections.abc import Iterator
from dataclasses import replace
from pathlib import Path

import pytest

from semmem.grounding.actions import choose_action
from semmem.grounding.planner import ground
from semmem.language.parser import parse
from semmem.memory.embedded import EmbeddedStore
from semmem.memory.files import packaged_ontology, packaged_shapes
from semmem.memory.scene_update import load_scene
from semmem.memory.scenefile import read_scene_file
from semmem.memory.validation import Validator
from tests.conftest import SCENES, SKILLS, with_fragment

TOLD = '<owl:Class rdf:about="#{cls}">\n  <rdfs:subClassOf rdf:resource="#Action"/>'
GROUPED = ('<owl:Class rdf:about="#Manipulation">\n'
           '  <rdfs:subClassOf rdf:resource="#Action"/>\n'
           '  <rdfs:label xml:lang="en">handle</rdfs:label>\n'
           '</owl:Class>\n\n'
           '<owl:Class rdf:about="#{cls}">\n  <rdfs:subClassOf rdf:resource="#Manipulation"/>')
# a kind of pick with an individual of its own, for one robot and one type; a pick for a
# defined class (Nut and Washer are Fixings only by HermiT), for two robot types one step above
# YuMi each, named to sort after the place actions; and a class Protégé saved without a label;
# as Protégé writes them
GENTLE = """
<owl:Class rdf:about="https://w3id.org/semmem/base#GentlePick">
    <rdfs:subClassOf rdf:resource="https://w3id.org/semmem/base#Pick"/>
    <rdfs:label xml:lang="en">gentle pick</rdfs:label>
</owl:Class>
<owl:Class rdf:about="https://w3id.org/semmem/base#Fixing">
    <owl:equivalentClass>
        <owl:Class>
            <owl:unionOf rdf:parseType="Collection">
                <rdf:Description rdf:about="https://w3id.org/semmem/base#Nut"/>
                <rdf:Description rdf:about="https://w3id.org/semmem/base#Washer"/>
            </owl:unionOf>
        </owl:Class>
    </owl:equivalentClass>
    <rdfs:label xml:lang="en">fixing</rdfs:label>
</owl:Class>
<owl:Class rdf:about="https://w3id.org/semmem/base#DualArmRobot">
    <rdfs:subClassOf rdf:resource="https://w3id.org/semmem/base#Robot"/>
    <rdfs:label xml:lang="en">dual-arm robot</rdfs:label>
</owl:Class>
<owl:Class rdf:about="https://w3id.org/semmem/base#YuMi">
    <rdfs:subClassOf rdf:resource="https://w3id.org/semmem/base#DualArmRobot"/>
</owl:Class>
<owl:NamedIndividual rdf:about="https://w3id.org/semmem/base#reach_fixing">
    <rdf:type rdf:resource="https://w3id.org/semmem/base#Pick"/>
    <actorType rdf:resource="https://w3id.org/semmem/base#Robot"/>
    <actorType rdf:resource="https://w3id.org/semmem/base#DualArmRobot"/>
    <objectType rdf:resource="https://w3id.org/semmem/base#Fixing"/>
    <skillName rdf:datatype="http://www.w3.org/2001/XMLSchema#string">pick</skillName>
</owl:NamedIndividual>
<owl:Class rdf:about="https://w3id.org/semmem/base#Crate">
    <rdfs:subClassOf rdf:resource="https://w3id.org/semmem/base#Container"/>
</owl:Class>
<owl:NamedIndividual rdf:about="https://w3id.org/semmem/base#pick_washer_gently">
    <rdf:type rdf:resource="https://w3id.org/semmem/base#GentlePick"/>
    <actorType rdf:resource="https://w3id.org/semmem/base#YuMi"/>
    <objectType rdf:resource="https://w3id.org/semmem/base#Washer"/>
    <skillName rdf:datatype="http://www.w3.org/2001/XMLSchema#string">pick</skillName>
</owl:NamedIndividual>
"""


def grouped_ontology() -> str:
    text = packaged_ontology().read_text(encoding="utf-8")
    for cls in ("Pick", "Place"):
        told = TOLD.format(cls=cls)
        assert text.count(told) == 1, cls
        text = text.replace(told, GROUPED.format(cls=cls) if cls == "Pick" else
                            told.replace("#Action", "#Manipulation"))
    return with_fragment(GENTLE, text)


@pytest.fixture(scope="module")
def grouped(tmp_path_factory: pytest.TempPathFactory) -> Iterator[EmbeddedStore]:
    folder = Path(tmp_path_factory.mktemp("grouped"))
    (folder / "memory.owl").write_text(grouped_ontology(), encoding="utf-8")
    store = EmbeddedStore(folder / "memory.sqlite3", skill_names=SKILLS)
    load_scene(store, read_scene_file(SCENES / "experiment1.yaml"), Validator(packaged_shapes()))
    yield store
    store.close()


def test_actions_under_a_grouping_class_are_the_vocabularys(grouped: EmbeddedStore) -> None:
    vocab = grouped.vocabulary()
    assert vocab.parents["Pick"] == ("Manipulation",)
    picks = {a.name: a.action_class for a in vocab.actions if vocab.is_a(a.action_class, "Pick")}
    assert picks == {"pick_bolt": "Pick", "pick_clip": "Pick", "pick_nut": "Pick",
                     "pick_screw": "Pick", "pick_washer": "Pick",
                     "pick_washer_gently": "GentlePick", "reach_fixing": "Pick"}
    assert {a.name for a in vocab.actions if a.action_class == "Place"} >= {"place_in_container"}
    lexicon = grouped.lexicon()
    assert lexicon.actions["pick"] == "pick" and lexicon.actions["put"] == "place"
    assert "place" in lexicon.placing


def test_a_pick_under_a_grouping_class_is_planned(grouped: EmbeddedStore) -> None:
    plan = ground(parse("pick the green nut", grouped.lexicon()), grouped)
    assert plan.question is None, plan.question
    green = [o.name for o in grouped.scene_objects() if o.type == "Nut" and o.color == "green"]
    assert [(s.target.name, s.action_individual, s.skill) for s in plan.steps] == [
        (green[0], "pick_nut", "pick")]


def test_a_sub_actions_individual_applies_to_its_parents_verb(grouped: EmbeddedStore) -> None:
    vocab = grouped.vocabulary()
    choice = choose_action(grouped, vocab, term="pick", robot_type="YuMi", object_type="Washer")
    assert choice.action is not None
    # as specific as the Washer's own pick: the two tie, and the tie goes by name
    assert choice.action.name == "pick_washer"
    assert "pick_washer_gently" in choice.explanation
    nut = choose_action(grouped, vocab, term="pick", robot_type="YuMi", object_type="Nut")
    assert nut.action is not None and nut.action.name == "pick_nut"
    assert nut.explanation == "YuMi pick Nut -> pick_nut, skill pick (more specific than " \
        "reach_fixing)"


def test_an_action_for_an_inferred_superclass_and_two_robot_types_is_ranked_once(
        grouped: EmbeddedStore) -> None:
    """reach_fixing applies to a nut by the inferred hierarchy alone (no told subClassOf, so
    no SPARQL row), once, though both its actor types are one step above YuMi."""
    vocab = grouped.vocabulary()
    assert vocab.is_a("Nut", "Fixing") and vocab.is_a("YuMi", "DualArmRobot")
    clip = choose_action(grouped, vocab, term="pick", robot_type="YuMi", object_type="Clip")
    assert clip.action is not None and clip.action.name == "pick_clip"
    assert "reach_fixing" not in clip.explanation
    washer = choose_action(grouped, vocab, term="pick", robot_type="YuMi", object_type="Washer")
    assert washer.explanation == (
        "YuMi pick Washer -> pick_washer, skill pick (pick_washer: never tried; "
        "pick_washer_gently: never tried) (more specific than reach_fixing)")
    fixing = choose_action(grouped, vocab, term="pick", robot_type="YuMi", object_type="Fixing")
    assert fixing.action is not None and fixing.action.name == "reach_fixing"
    assert fixing.explanation == "YuMi pick Fixing -> reach_fixing, skill pick"


def test_a_type_without_a_label_is_named_by_its_class_in_a_question(
        grouped: EmbeddedStore) -> None:
    choice = choose_action(grouped, grouped.vocabulary(), term="pick", robot_type="YuMi",
                           object_type="Crate")
    assert choice.action is None and choice.question is not None
    assert choice.question.step == 0
    assert choice.question.text.startswith("No action lets YuMi pick a Crate. The closest is ")
    assert "Should picking a Crate use it?" in choice.question.text


def test_a_verb_whose_actions_are_of_several_kinds_is_refused_not_guessed(
        grouped: EmbeddedStore) -> None:
    assert grouped.lexicon().actions["handle"] == "manipulation"
    before = grouped.scene_snapshot()
    plan = ground(parse("handle the green nut", grouped.lexicon()), grouped)
    assert plan.steps == [] and plan.question is not None
    assert (plan.question.kind, plan.question.status) == ("ambiguous", "refused")
    assert plan.question.text == ("'handle' names several kinds of action for a nut (pick, "
                                  "place), so I will not choose one. Say which, with its own "
                                  "verb.")
    assert plan.question.context == {"object_type": "Nut", "kinds": ["Pick", "Place"]}
    assert grouped.scene_snapshot() == before
    # the refusal names the step and the phrase it is about, and says why in the explanation
    vocab = grouped.vocabulary()
    choice = choose_action(grouped, vocab, term="manipulation", robot_type="YuMi",
                           object_type="Nut", step=2, subject="the green nut")
    assert choice.action is None and choice.question is not None
    assert choice.explanation == "Manipulation Nut: actions of several kinds (Pick, Place)"
    assert (choice.question.step, choice.question.subject) == (2, "the green nut")
    unnamed = choose_action(grouped, vocab, term="manipulation", robot_type="YuMi",
                            object_type="Nut")
    assert unnamed.question is not None and unnamed.question.subject == "Nut"
    # classes saved without labels are named by their own names
    bare = replace(vocab, labels={})
    choice = choose_action(grouped, bare, term="manipulation", robot_type="YuMi",
                           object_type="Nut")
    assert choice.question is not None
    assert choice.question.text == ("'manipulation' names several kinds of action for a Nut "
                                    "(Pick, Place), so I will not choose one. Say which, with "
                                    "its own verb.")
    # a pick and a kind of pick are one line: "pick" still chooses between them
    washer = choose_action(grouped, grouped.vocabulary(), term="pick", robot_type="YuMi",
                           object_type="Washer")
    assert washer.action is not None and washer.question is None
