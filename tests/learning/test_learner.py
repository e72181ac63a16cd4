"""The learner's steps by value: the action a link creates (its name, skill, parameters), what
is handed to the reasoner before anything is written, and what is said about it."""

from __future__ import annotations

from dataclasses import replace

import pytest
import rdflib

from semmem.errors import MemoryFileError, OntologyError, ValidationError
from semmem.learning.learner import Learner, describe, linked_action, new_type, relink
from semmem.memory.changes import Learning, NewAction
from semmem.memory.embedded import EmbeddedStore
from semmem.memory.scene_update import load_scene
from semmem.memory.validation import Validator
from semmem.reasoner.hermit import ConsistencyReport
from semmem.records import PerceivedObject, SceneSpec, Signature
from semmem.view_format import MeasuredView

BASE = "https://w3id.org/semmem/base#"


class Reasoner:
    """A stand-in for HermiT that keeps what it was asked about and answers as told."""

    def __init__(self, consistent: bool = True) -> None:
        self.consistent = consistent
        self.graphs: list[rdflib.Graph] = []

    def __call__(self, data: bytes) -> ConsistencyReport:
        graph = rdflib.Graph()
        graph.parse(data=data, format="nt")
        self.graphs.append(graph)
        return ConsistencyReport(self.consistent, "" if self.consistent else "Nut ⊓ Box ≠ ∅")


def test_a_new_type_records_what_the_operator_said() -> None:
    cls = new_type("sprocket", "Sprocket", "Part", observed="new_obj_1")
    assert (cls.name, cls.label, cls.parent) == ("Sprocket", "sprocket", "Part")
    assert cls.note.startswith("learned 20")
    assert cls.note.endswith(": the operator said a sprocket is a kind of Part "
                             "(observed: new_obj_1)")
    assert new_type("gear", "Gear", "Part").note.endswith("a gear is a kind of Part")


def test_a_linked_action_copies_the_skill_and_parameters(store: EmbeddedStore) -> None:
    action = linked_action(store, "pick_nut", "HexKey")
    assert (action.name, action.action_class, action.actor_type, action.object_type,
            action.skill, action.destination_type) == (
        "pick_hex_key", "Pick", "YuMi", "HexKey", "pick", None)
    assert action.parameters == store.action_parameters("pick_nut")
    assert action.note.endswith("the operator linked HexKey to the skill of pick_nut")
    place = linked_action(store, "place_in_container", "Sprocket")
    assert (place.name, place.destination_type) == ("place_sprocket", "Container")


def test_a_linked_action_takes_the_next_free_name(store: EmbeddedStore,
                                                  validator: Validator) -> None:
    assert linked_action(store, "pick_clip", "Nut").name == "pick_nut_2"
    learner = Learner(store, validator, consistency=Reasoner())
    learner.commit(Learning(actions=(linked_action(store, "pick_clip", "Nut"),)))
    assert linked_action(store, "pick_clip", "Nut").name == "pick_nut_3"
    learner.commit(Learning(actions=(linked_action(store, "pick_clip", "Nut"),)))
    assert linked_action(store, "pick_clip", "Nut").name == "pick_nut_4"
    with pytest.raises(OntologyError, match="no action individual 'pick_sprocket'"):
        linked_action(store, "pick_sprocket", "Nut")


def test_a_taught_demonstration_is_not_copied_into_a_linked_action(store: EmbeddedStore,
                                                                    validator: Validator) -> None:
    from semmem.learning.teaching import Lesson, lesson_learning
    from tests.learning.test_teaching import DEMO

    taught = lesson_learning(store, Lesson(object_type="Nut", task="shift", demonstration=DEMO))
    reasoner = Reasoner()
    Learner(store, validator, consistency=reasoner).commit(taught)
    shift = next(a.name for a in store.vocabulary().actions if a.skill == "replay")
    assert "demonstration" in store.action_parameters(shift)
    # the reasoner saw the action as the prior keeps it: the demonstration a string literal
    (checked,) = reasoner.graphs
    node = rdflib.URIRef(BASE + shift)
    handed = set(checked.predicate_objects(node))
    assert handed <= set(store.export("prior").predicate_objects(node))
    assert (rdflib.URIRef(BASE + "demonstration"), rdflib.Literal(
        store.action_parameters(shift)["demonstration"], datatype=rdflib.XSD.string)) in handed
    assert "demonstration" not in linked_action(store, shift, "Washer").parameters


def test_the_reasoner_sees_the_prior_and_the_new_axioms(store: EmbeddedStore,
                                                        validator: Validator) -> None:
    reasoner = Reasoner()
    learning = Learning(classes=(new_type("sprocket", "Sprocket", "Part"),),
                        actions=(linked_action(store, "pick_nut", "Sprocket"),))
    said = Learner(store, validator, consistency=reasoner).commit(learning)
    (graph,) = reasoner.graphs
    b = rdflib.Namespace(BASE)
    owl = rdflib.OWL
    assert (b.Sprocket, rdflib.RDF.type, owl.Class) in graph
    assert (b.Sprocket, rdflib.RDFS.subClassOf, b.Part) in graph
    assert (b.Sprocket, rdflib.RDFS.label, rdflib.Literal("sprocket", lang="en")) in graph
    assert (b.pick_sprocket, rdflib.RDF.type, owl.NamedIndividual) in graph
    assert (b.pick_sprocket, rdflib.RDF.type, b.Pick) in graph
    assert (b.pick_sprocket, b.actorType, b.YuMi) in graph
    assert (b.pick_sprocket, b.objectType, b.Sprocket) in graph
    assert (b.pick_sprocket, b.skillName,
            rdflib.Literal("pick", datatype=rdflib.XSD.string)) in graph
    assert (b.Nut, rdflib.RDFS.subClassOf, b.Part) in graph          # the prior is there too
    assert said == ["new type Sprocket ('sprocket'), a kind of Part",
                    "new action pick_sprocket: YuMi pick Sprocket with skill pick"]
    assert "pick_sprocket" in {a.name for a in store.vocabulary().actions}
    # the action as the prior will keep it: its skill's parameters with their datatypes
    handed = set(graph.predicate_objects(b.pick_sprocket))
    assert handed <= set(store.export("prior").predicate_objects(b.pick_sprocket))
    assert {o.datatype for _, o in handed if isinstance(o, rdflib.Literal)} == {
        rdflib.XSD.string, rdflib.XSD.double}


def test_a_relinked_object_goes_to_the_reasoner_with_its_values(store: EmbeddedStore,
                                                                 validator: Validator) -> None:
    load_scene(store, SceneSpec(objects=(PerceivedObject(position=(0.3, 0.1, 0.002),
                                                         color="orange", size="small"),)),
               validator)
    reasoner = Reasoner()
    said = Learner(store, validator, consistency=reasoner).commit(
        Learning(relinks=(relink("new_obj_1", "Washer", {"shape": "ring"}),)))
    (graph,) = reasoner.graphs
    b = rdflib.Namespace(BASE)
    (node,) = {s for s in graph.subjects(rdflib.RDF.type, b.Washer)
               if str(s).endswith("#new_obj_1")}
    assert (node, rdflib.RDF.type, rdflib.OWL.NamedIndividual) in graph
    assert {graph.value(node, b.hasColor), graph.value(node, b.hasSize),
            graph.value(node, b.hasShape)} == {b.orange, b.small, b.ring}
    assert said == ["new_obj_1 is now a Washer; its shape is now ring, as for every Washer"]
    assert {o.name: o.type for o in store.scene_objects()} == {"new_obj_1": "Washer"}


def test_an_inconsistent_step_changes_nothing(store: EmbeddedStore, validator: Validator) -> None:
    before = {a.name for a in store.vocabulary().actions}
    learner = Learner(store, validator, consistency=Reasoner(consistent=False))
    with pytest.raises(OntologyError, match="inconsistent, so nothing was learned: Nut"):
        learner.commit(Learning(actions=(linked_action(store, "pick_nut", "Box"),)))
    assert {a.name for a in store.vocabulary().actions} == before


def test_a_step_that_fails_the_shapes_never_reaches_the_reasoner(store: EmbeddedStore,
                                                                 validator: Validator) -> None:
    reasoner = Reasoner()
    bad = NewAction(name="pick_x", action_class="Pick", actor_type="YuMi", object_type="Nut",
                    skill="", parameters={"graspForce": -3.0})
    with pytest.raises(ValidationError) as refused:
        Learner(store, validator, consistency=reasoner).commit(Learning(actions=(bad,)))
    assert str(refused.value).splitlines()[0] == (
        "what I was told does not fit the ontology; nothing was learned")
    assert reasoner.graphs == []


def test_a_synonym_alone_is_checked_and_described(store: EmbeddedStore,
                                                  validator: Validator) -> None:
    reasoner = Reasoner()
    said = Learner(store, validator, consistency=reasoner).commit(
        Learning(synonyms=(("Nut", "hexagon"),)))
    assert said == ["'hexagon' now means Nut"]
    assert len(reasoner.graphs) == 1
    assert store.vocabulary().resolve_type("hexagon") == "Nut"


def test_describe_names_a_new_task_as_a_task() -> None:
    task = new_type("shift", "Shift", "Action")
    assert describe(Learning(classes=(task,))) == ["new task Shift ('shift'), a kind of Action"]
    assert describe(Learning(relinks=(relink("clip_1", "Clip"),))) == ["clip_1 is now a Clip"]
    assert relink("clip_1", "Clip").values == {}


STAMP = r"learned \d{4}-\d\d-\d\dT\d\d:\d\d:\d\d\+00:00: "


def test_notes_carry_a_stamp_to_the_second(store: EmbeddedStore) -> None:
    import re

    assert re.fullmatch(STAMP + "the operator said a gear is a kind of Part",
                        new_type("gear", "Gear", "Part").note)
    assert re.fullmatch(STAMP + "the operator linked Gear to the skill of pick_nut",
                        linked_action(store, "pick_nut", "Gear").note)


def test_a_taught_task_is_named_for_its_verb_and_type(store: EmbeddedStore) -> None:
    import re

    from semmem.learning.teaching import Lesson, lesson_learning
    from tests.learning.test_teaching import DEMO

    learning = lesson_learning(store, Lesson(object_type="Washer", task="re-stack",
                                             demonstration=DEMO.replace('"Nut"', '"Washer"'),
                                             synonyms=("Restack",)))
    (task,) = learning.classes
    assert (task.name, task.label, task.parent, task.synonyms) == (
        "ReStack", "re-stack", "Action", ("restack",))
    assert re.fullmatch(STAMP + "a task taught by demonstration", task.note)
    (action,) = learning.actions
    assert (action.name, action.action_class, action.actor_type, action.object_type,
            action.skill) == ("re_stack_washer_taught", "ReStack", "YuMi", "Washer", "replay")
    assert re.fullmatch(STAMP + r"taught by demonstration \(6 poses\)", action.note)


def test_a_signature_goes_to_the_reasoner_as_it_will_be_kept(store: EmbeddedStore,
                                                             validator: Validator) -> None:
    """What the reasoner checks is the prior as it will be: the signature's triples, its
    measured view among them, are those the ontology holds afterwards; and what is said
    names what was measured."""
    view = MeasuredView(yaw=0.3, position=(0.36, 0.10), extents=(0.015, 0.013, 0.0065),
                        histogram=(0.004,) * 244, crh=(0.011,) * 90,
                        points=((0.001, -0.001, 0.006),) * 40).to_json()
    signature = Signature(name="signature_nut_9", type="Nut", long_side=0.015,
                          short_side=0.013, height=0.0065, color="green", shape="hexagonal",
                          view=view)
    reasoner = Reasoner()
    said = Learner(store, validator, consistency=reasoner).commit(
        Learning(signatures=(signature,)))
    assert said == ["what Nut looks like: 15 x 13 x 6 mm, green, hexagonal, a view measured "
                    "by the camera (signature_nut_9)"]
    (checked,) = reasoner.graphs
    node = rdflib.URIRef(BASE + "signature_nut_9")
    handed = set(checked.predicate_objects(node))
    kept = set(store.export("prior").predicate_objects(node))
    assert (rdflib.URIRef(BASE + "viewDescriptor"),
            rdflib.Literal(view, datatype=rdflib.XSD.string)) in handed
    assert handed <= kept
    assert describe(Learning(signatures=(replace(signature, view=None, color=None),))) == [
        "what Nut looks like: 15 x 13 x 6 mm, hexagonal (signature_nut_9)"]


def test_a_step_keeps_where_it_came_from(store: EmbeddedStore, validator: Validator) -> None:
    from semmem import history

    learner = Learner(store, validator, consistency=Reasoner())
    learner.commit(Learning(synonyms=(("Nut", "hexagon"),)))
    learner.commit(Learning(synonyms=(("Screw", "bolty"),)), source="teach")
    sources = [(e.facts, e.source) for e in history.episodes(store) if e.kind == "learning"]
    assert sources == [(("'hexagon' now means Nut",), "dialogue"),
                       (("'bolty' now means Screw",), "teach")]


def test_a_relink_of_an_object_not_in_the_scene_is_refused(demo_store: EmbeddedStore,
                                                          validator: Validator) -> None:
    before = {o.name: o.type for o in demo_store.scene_objects()}
    learner = Learner(demo_store, validator, consistency=Reasoner())
    with pytest.raises(MemoryFileError) as refused:
        learner.commit(Learning(relinks=(relink("nut_9", "Washer"),)))
    assert str(refused.value).splitlines()[0] == "no scene individual 'nut_9'"
    assert {o.name: o.type for o in demo_store.scene_objects()} == before


def test_the_new_prior_is_classified_once(demo_store: EmbeddedStore, validator: Validator,
                                          monkeypatch: pytest.MonkeyPatch) -> None:
    """HermiT's check of a step classifies the new prior; the next vocabulary takes that
    classification (a second run of HermiT would cost a learning step its speed)."""
    import semmem.reasoner.classification as classification

    Learner(demo_store, validator).commit(
        Learning(classes=(new_type("sprocket", "Sprocket", "Part"),)))

    def classify_again(*args: object, **kwargs: object) -> None:
        raise AssertionError("the new prior was classified again")

    monkeypatch.setattr(classification, "classify", classify_again)
    vocab = demo_store.vocabulary()
    assert vocab.is_a("Sprocket", "Part") and vocab.is_a("Sprocket", "PhysicalObject")


def test_a_relink_with_several_values_names_each() -> None:
    said = describe(Learning(relinks=(relink("new_obj_1", "Washer",
                                             {"shape": "ring", "size": "small"}),)))
    assert said == ["new_obj_1 is now a Washer; its shape is now ring, as for every Washer; "
                    "its size is now small, as for every Washer"]
