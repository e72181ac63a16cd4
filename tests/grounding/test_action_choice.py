"""Choosing the action individual when several apply, on an ontology whose action names sort
against their specificity, and the closest actions when none applies, checked by value."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

from semmem.grounding.actions import action_class_for, choose_action, closest_actions
from semmem.memory.embedded import EmbeddedStore
from tests.conftest import SKILLS, with_fragment


def action_xml(name: str, action_class: str, actor: str, object_type: str,
               destination: str | None = None) -> str:
    skill = action_class.lower()
    dest = f'  <destinationType rdf:resource="#{destination}"/>\n' if destination else ""
    return (f'<owl:NamedIndividual rdf:about="#{name}">\n'
            f'  <rdf:type rdf:resource="#{action_class}"/>\n'
            f'  <actorType rdf:resource="#{actor}"/>\n'
            f'  <objectType rdf:resource="#{object_type}"/>\n{dest}'
            f'  <skillName rdf:datatype="http://www.w3.org/2001/XMLSchema#string">{skill}'
            f'</skillName>\n'
            f'  <rdfs:label xml:lang="en">{name.replace("_", " ")}</rdfs:label>\n'
            f'</owl:NamedIndividual>\n')


# names chosen so that alphabetical order is the opposite of specificity
EXTRA_ACTIONS = [
    action_xml("a_pick_part", "Pick", "YuMi", "Part"),          # object one step more general
    action_xml("pick_any_nut", "Pick", "Robot", "Nut"),         # actor one step more general
    action_xml("a_pick_washer", "Pick", "YuMi", "Washer"),      # as specific as pick_washer
    action_xml("z_place_in_box", "Place", "YuMi", "Part", "Box"),  # destination most specific
    action_xml("a_place_anywhere", "Place", "YuMi", "Part"),    # no destination type at all
    # an action class whose name is not its term capitalised
    '<owl:Class rdf:about="#PutAway">\n  <rdfs:subClassOf rdf:resource="#Action"/>\n'
    '  <rdfs:label xml:lang="en">putaway</rdfs:label>\n</owl:Class>\n',
]


@pytest.fixture(scope="module")
def store(tmp_path_factory: pytest.TempPathFactory) -> Iterator[EmbeddedStore]:
    folder = Path(tmp_path_factory.mktemp("actions"))
    (folder / "m.owl").write_text(with_fragment("\n".join(EXTRA_ACTIONS)), encoding="utf-8")
    s = EmbeddedStore(folder / "m.sqlite3", folder / "m.owl", skill_names=SKILLS)
    yield s
    s.close()


def choose(store: EmbeddedStore, term: str, object_type: str, destination: str | None = None):
    return choose_action(store, store.vocabulary(), term=term, robot_type="YuMi",
                         object_type=object_type, destination_type=destination)


def test_the_extra_actions_are_loaded(store: EmbeddedStore) -> None:
    names = {a.name for a in store.vocabulary().actions}
    assert {"a_pick_part", "pick_any_nut", "a_pick_washer", "z_place_in_box"} <= names


def test_the_object_type_decides_before_the_actor_type_and_the_name(store: EmbeddedStore) -> None:
    choice = choose(store, "pick", "Nut")
    assert choice.action is not None and choice.action.name == "pick_nut"
    assert choice.explanation == ("YuMi pick Nut -> pick_nut, skill pick "
                                  "(more specific than pick_any_nut, a_pick_part)")


def test_a_more_general_object_type_loses_to_a_more_general_actor(store: EmbeddedStore) -> None:
    """For a screw only a_pick_part (Part) and pick_screw apply; for a clip the same."""
    assert choose(store, "pick", "Screw").action.name == "pick_screw"  # type: ignore[union-attr]
    clip = choose(store, "pick", "Clip")
    assert clip.action is not None and clip.action.name == "pick_clip"
    assert clip.explanation.endswith("(more specific than a_pick_part)")


def test_equally_specific_actions_are_ordered_by_name(store: EmbeddedStore) -> None:
    choice = choose(store, "pick", "Washer")
    assert choice.action is not None and choice.action.name == "a_pick_washer"
    # experience first (neither was tried), then taught or linked (neither), then the name
    assert choice.explanation == ("YuMi pick Washer -> a_pick_washer, skill pick "
                                  "(a_pick_washer: never tried; pick_washer: never tried) "
                                  "(more specific than a_pick_part)")


def test_the_destination_type_decides_among_place_actions(store: EmbeddedStore) -> None:
    into_box = choose(store, "place", "Nut", "Box")
    assert into_box.action is not None and into_box.action.name == "z_place_in_box"
    assert into_box.explanation.endswith(
        "(more specific than place_in_container, place_part, a_place_anywhere)")
    into_tray = choose(store, "place", "Nut", "Tray")   # z_place_in_box does not fit a tray
    assert into_tray.action is not None and into_tray.action.name == "place_in_container"
    assert into_tray.explanation.endswith("(more specific than place_part, a_place_anywhere)")
    beside = choose(store, "place", "Nut", "Screw")
    assert beside.action is not None and beside.action.name == "place_part"
    assert beside.explanation.endswith("(more specific than a_place_anywhere)")


def test_an_action_that_names_no_destination_type_is_the_least_specific_there(
        store: EmbeddedStore) -> None:
    """a_place_anywhere fits every destination; it sorts first by name, and ranked as specific
    as an action for the destination's own type it would be chosen over place_in_container."""
    into_container = choose(store, "place", "Nut", "Container")
    assert into_container.action is not None
    assert into_container.action.name == "place_in_container"
    assert into_container.explanation == (
        "YuMi place Nut -> place_in_container, skill place "
        "(more specific than place_part, a_place_anywhere)")
    # without a destination (a pick's term, an API call) the destination decides nothing
    anywhere = choose(store, "place", "Nut")
    assert anywhere.action is not None and anywhere.action.name == "a_place_anywhere"
    assert anywhere.explanation.startswith("YuMi place Nut -> a_place_anywhere, skill place (")


def test_an_action_that_does_not_fit_the_object_is_not_chosen(store: EmbeddedStore) -> None:
    choice = choose(store, "pick", "Box")
    assert choice.action is None and choice.question is not None
    assert choice.explanation == "no Pick action links YuMi to Box"
    assert choice.question.kind == "missing_action" and choice.question.status == "refused"
    assert choice.question.context == {"object_type": "Box", "action_class": "Pick",
                                       "robot_type": "YuMi"}
    assert choice.question.subject == "Box"
    assert choice.question.text == (
        "No action lets YuMi pick a box. The closest is a_pick_part (skill pick for Part, "
        "3 steps from Box in the type tree). Should picking a box use it? Answer with an "
        "action's name, or 'none'.")


def test_the_closest_actions_are_ranked_by_tree_distance_then_name(store: EmbeddedStore) -> None:
    vocab = store.vocabulary()
    ranked = closest_actions(vocab, "Pick", "Box", "YuMi")
    assert [(p.answer, p.score) for p in ranked] == [
        ("a_pick_part", 3.0), ("a_pick_washer", 4.0), ("pick_any_nut", 4.0),
        ("pick_bolt", 4.0), ("pick_clip", 4.0)]
    assert ranked[0].reason == "skill pick for Part, 3 steps from Box in the type tree"
    assert ranked[1].reason == "skill pick for Washer, 4 steps from Box in the type tree"
    everything = closest_actions(vocab, "Pick", "Box", "YuMi", limit=20)
    assert [p.answer for p in everything][5:] == ["pick_nut", "pick_screw", "pick_washer"]
    places = closest_actions(vocab, "Place", "Nut", "YuMi", limit=20)
    assert [(p.answer, p.score) for p in places] == [
        ("a_place_anywhere", 1.0), ("place_in_container", 1.0), ("place_part", 1.0),
        ("z_place_in_box", 1.0)]
    assert closest_actions(vocab, "Pick", "Nut", "YuMi", limit=2) == [
        p for p in closest_actions(vocab, "Pick", "Nut", "YuMi") if p.score == 0.0][:2]


def test_closest_actions_are_those_the_robot_can_do(store: EmbeddedStore) -> None:
    vocab = store.vocabulary()
    assert closest_actions(vocab, "Pick", "Box", "Robot") == [
        p for p in closest_actions(vocab, "Pick", "Box", "YuMi", limit=20)
        if p.answer == "pick_any_nut"]
    assert closest_actions(vocab, "Action", "Nut", "YuMi", limit=20)[0].answer == "pick_any_nut"


def test_an_action_term_names_its_class(store: EmbeddedStore) -> None:
    vocab = store.vocabulary()
    assert action_class_for("pick", vocab) == "Pick"
    assert action_class_for("place", vocab) == "Place"
    assert action_class_for("shift", vocab) == "Shift"    # not (yet) a class: capitalised
    assert action_class_for("putaway", vocab) == "PutAway"  # the class, not "Putaway"
    assert action_class_for("yumi", vocab) == "Yumi"      # YuMi is a class, not an action


def test_a_kind_of_action_nobody_knows_is_said_so(store: EmbeddedStore) -> None:
    choice = choose(store, "shift", "Nut")
    assert choice.action is None and choice.question is not None
    assert choice.question.text == "No action lets YuMi shift a nut. I know no action of that kind."
    assert choice.question.proposals == ()
