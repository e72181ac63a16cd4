"""Learning: answers become knowledge only when they pass the shapes and the reasoner, are
saved atomically to the ontology file, and are used at once and after a restart."""

from __future__ import annotations

from pathlib import Path

import owlready2
import pytest

from semmem.errors import BadInputError, OntologyError, ValidationError
from semmem.learning.learner import Learner, linked_action, new_type, relink
from semmem.learning.type_answers import parse_type_answer
from semmem.memory.changes import Learning, NewClass
from semmem.memory.embedded import EmbeddedStore
from semmem.memory.scene_update import load_scene
from semmem.memory.scenefile import read_scene_file
from semmem.memory.validation import Validator
from semmem.reasoner.hermit import ConsistencyReport, check_file
from tests.conftest import SCENES, SKILLS


@pytest.fixture
def exp3(store: EmbeddedStore, validator: Validator) -> EmbeddedStore:
    load_scene(store, read_scene_file(SCENES / "experiment3.yaml"), validator)
    return store


@pytest.mark.parametrize(("answer", "expected"), [
    ("washer", ("Washer", None, None)),
    ("It is a flat washer.", ("Washer", None, None)),
    ("sprocket is a part", (None, "sprocket", "Part")),
    ("it is a sprocket, a kind of part", (None, "sprocket", "Part")),
    ("a hex key, a type of parts", (None, "hex key", "Part")),
    ("new gear wheel under container", (None, "gear wheel", "Container")),
])
def test_type_answers(store: EmbeddedStore, answer: str,
                      expected: tuple[str | None, str | None, str | None]) -> None:
    typed = parse_type_answer(answer, store.vocabulary())
    assert (typed.existing, typed.label, typed.parent) == expected


def test_type_answers_that_are_not_understood(store: EmbeddedStore) -> None:
    with pytest.raises(BadInputError, match="did not understand"):
        parse_type_answer("banana banana", store.vocabulary())
    with pytest.raises(BadInputError, match="not a type I know"):
        parse_type_answer("sprocket is a gadget", store.vocabulary())


def test_learning_is_saved_atomically_and_survives_a_restart(exp3: EmbeddedStore,
                                                             validator: Validator,
                                                             memory_path: Path) -> None:
    learner = Learner(exp3, validator)
    cls = new_type("sprocket", "Sprocket", "Part", "orange irregular")
    facts = learner.commit(Learning(classes=(cls,), relinks=(relink("new_obj_1", "Sprocket"),)))
    assert facts == ["new type Sprocket ('sprocket'), a kind of Part",
                     "new_obj_1 is now a Sprocket"]
    learner.commit(Learning(actions=(linked_action(exp3, "pick_nut", "Sprocket"),)))
    assert exp3.lexicon().types["sprocket"] == "Sprocket"     # understood at once
    onto = memory_path.with_suffix(".owl")
    assert check_file(onto).consistent                        # the written file: OWL API + HermiT
    assert not list(onto.parent.glob(f".{onto.name}.*.tmp"))   # no temporary file left behind
    exp3.close()
    again = EmbeddedStore(memory_path, skill_names=SKILLS)
    try:
        vocab = again.vocabulary()
        assert vocab.parents["Sprocket"] == ("Part",)
        assert {a.name for a in vocab.actions} >= {"pick_sprocket"}
        assert again.action_parameters("pick_sprocket") == again.action_parameters("pick_nut")
        assert {o.name: o.type for o in again.scene_objects()}["new_obj_1"] == "Sprocket"
    finally:
        again.close()
    world = owlready2.World()                                 # Protégé's view: a plain OWL file
    loaded = world.get_ontology(onto.as_uri()).load()
    assert loaded.Sprocket is not None and loaded.Part in loaded.Sprocket.is_a
    world.close()


@pytest.mark.parametrize(("cls", "fragment"), [
    (NewClass(name="sprocket", label="sprocket", parent="Part"), "capital letter"),
    (NewClass(name="Sprocket", label="Sprocket!", parent="Part"), "label"),
    (NewClass(name="Sprocket", label="sprocket", parent="Color"), "kind of PhysicalObject"),
])
def test_learning_that_fails_the_shapes_changes_nothing(exp3: EmbeddedStore,
                                                        validator: Validator,
                                                        memory_path: Path, cls: NewClass,
                                                        fragment: str) -> None:
    onto = memory_path.with_suffix(".owl")
    before = onto.read_bytes()
    with pytest.raises(ValidationError, match=fragment):
        Learner(exp3, validator).commit(Learning(classes=(cls,)))
    assert onto.read_bytes() == before
    assert "sprocket" not in exp3.lexicon().types


def test_learning_the_reasoner_rejects_changes_nothing(exp3: EmbeddedStore,
                                                       validator: Validator,
                                                       memory_path: Path) -> None:
    seen: list[bytes] = []

    def inconsistent(data: bytes) -> ConsistencyReport:
        seen.append(data)
        return ConsistencyReport(False, "Nut and Sprocket are disjoint")

    onto = memory_path.with_suffix(".owl")
    before = onto.read_bytes()
    learning = Learning(classes=(new_type("sprocket", "Sprocket", "Part"),),
                        relinks=(relink("new_obj_1", "Sprocket"),))
    with pytest.raises(OntologyError, match="inconsistent"):
        Learner(exp3, validator, consistency=inconsistent).commit(learning)
    assert b"Sprocket" in seen[0]   # the new prior was checked first, and refused
    assert onto.read_bytes() == before
    assert {o.name: o.type for o in exp3.scene_objects()}["new_obj_1"] == "NewObject"


def test_the_relinked_individual_is_checked_beside_the_new_prior(exp3: EmbeddedStore,
                                                                 validator: Validator,
                                                                 memory_path: Path) -> None:
    seen: list[bytes] = []

    def prior_only(data: bytes) -> ConsistencyReport:  # refuses what holds the individual
        seen.append(data)
        inconsistent = b"new_obj_1" in data
        return ConsistencyReport(not inconsistent, "new_obj_1 cannot be a Sprocket")

    onto = memory_path.with_suffix(".owl")
    before = onto.read_bytes()
    learning = Learning(classes=(new_type("sprocket", "Sprocket", "Part"),),
                        relinks=(relink("new_obj_1", "Sprocket"),))
    with pytest.raises(OntologyError, match="new_obj_1 cannot be a Sprocket"):
        Learner(exp3, validator, consistency=prior_only).commit(learning)
    assert [b"Sprocket" in d for d in seen] == [True, True]
    assert [b"new_obj_1" in d for d in seen] == [False, True]   # the prior, then beside it
    assert onto.read_bytes() == before
    assert {o.name: o.type for o in exp3.scene_objects()}["new_obj_1"] == "NewObject"
