"""Teaching by demonstration: a demonstration stored as data, a new task understood at once,
and replayed in the simulated cell."""

from __future__ import annotations

import json
import math
from dataclasses import replace
from pathlib import Path

import pytest
from click.testing import CliRunner

from semmem.actions.demonstration import Demonstration
from semmem.cli import main
from semmem.dialogue.channels import NoInput
from semmem.errors import BadInputError
from semmem.learning.learner import Learner
from semmem.learning.teaching import Lesson, lesson_learning
from semmem.memory.embedded import EmbeddedStore
from semmem.memory.scene_update import load_scene
from semmem.memory.scenefile import read_scene_file
from semmem.memory.validation import Validator
from semmem.reasoner.hermit import ConsistencyReport
from semmem.session import Session
from tests.conftest import DATA, SCENES, StoreOpener

DEMO = json.dumps({"format": "semmem-demonstration", "version": 1, "object_type": "Nut",
                   "steps": [
                       {"pose": [0, 0, 0.083, 0], "motion": "joint", "gripper": "open",
                        "width": 0.03},
                       {"pose": [0, 0, 0.003, 0], "motion": "linear", "gripper": "close",
                        "force": 10.0},
                       {"pose": [0, 0, 0.063, 0], "motion": "linear"},
                       {"pose": [0, 0.08, 0.063, 0], "motion": "linear"},
                       {"pose": [0, 0.08, 0.007, 0], "motion": "linear", "gripper": "open",
                        "width": 0.03},
                       {"pose": [0, 0.08, 0.083, 0], "motion": "linear"}]})


def test_a_new_task_is_stored_as_data_and_understood_at_once(demo_store: EmbeddedStore,
                                                             validator: Validator) -> None:
    learning = lesson_learning(demo_store, Lesson(object_type="nut", task="shift",
                                                  demonstration=DEMO, synonyms=("slide",)))
    facts = Learner(demo_store, validator).commit(learning)
    assert facts == ["new task Shift ('shift'), a kind of Action",
                     "new action shift_nut_taught: YuMi shift Nut with skill replay"]
    stored = demo_store.action_parameters("shift_nut_taught")["demonstration"]
    assert (Demonstration.from_json(stored)  # what it shows, and the task it shows
            == replace(Demonstration.from_json(DEMO), task="shift"))
    result = Session(demo_store, validator, NoInput()).run("YuMi, slide the green nut!")
    assert result.status == "done", result.to_json()
    step = result.steps[0].step
    assert (step.action, step.action_individual, step.skill) == ("shift", "shift_nut_taught",
                                                                  "replay")
    assert step.parameters["demonstration"] == stored


def test_a_demonstration_for_an_existing_action(demo_store: EmbeddedStore,
                                                validator: Validator) -> None:
    learning = lesson_learning(demo_store, Lesson(object_type="Nut", task="pick",
                                                  demonstration=DEMO))
    assert learning.classes == () and learning.actions[0].action_class == "Pick"
    Learner(demo_store, validator).commit(learning)
    assert {a.name for a in demo_store.vocabulary().actions} >= {"pick_nut", "pick_nut_taught"}


@pytest.mark.parametrize(("lesson", "fragment"), [
    (Lesson("Nut", "shift", "not json"), "not JSON"),
    (Lesson("Nut", "shift", json.dumps({"steps": "x"})), '"format": "semmem-demonstration"'),
    (Lesson("Screw", "shift", DEMO), "recorded on a Nut"),
    (Lesson("Nut", "shift it", DEMO), "one verb"),
    (Lesson("Nut", "Nut", DEMO), "already a term"),
])
def test_bad_lessons_are_refused(demo_store: EmbeddedStore, lesson: Lesson,
                                 fragment: str) -> None:
    with pytest.raises(BadInputError, match=fragment):
        lesson_learning(demo_store, lesson)


def test_teach_command_refuses_a_bad_file_and_changes_nothing(tmp_path: Path) -> None:
    memory = tmp_path / "m.sqlite3"
    runner = CliRunner()
    assert runner.invoke(main, ["scene", "load", str(SCENES / "experiment1.yaml"),
                                "--memory", str(memory)]).exit_code == 0
    onto = memory.with_suffix(".owl")
    before = onto.read_bytes()
    bad = tmp_path / "bad.json"
    bad.write_text("{nope")
    result = runner.invoke(main, ["teach", "Nut", "--task", "shift", "--demonstration", str(bad),
                                  "--memory", str(memory)])
    assert result.exit_code == 2 and "not JSON" in result.stderr
    assert onto.read_bytes() == before


@pytest.mark.slow
def test_scripted_demonstration_then_replay_in_the_simulated_cell(tmp_path: Path) -> None:
    memory = tmp_path / "m.sqlite3"
    runner = CliRunner()
    assert runner.invoke(main, ["scene", "load", str(SCENES / "experiment1.yaml"),
                                "--memory", str(memory)]).exit_code == 0
    saved = tmp_path / "demo.json"
    taught = runner.invoke(main, ["teach", "Nut", "--task", "shift", "--save", str(saved),
                                  "--memory", str(memory)])
    assert taught.exit_code == 0, taught.output
    assert "new action shift_nut_taught" in taught.stdout
    assert json.loads(saved.read_text())["object_type"] == "Nut"
    run = runner.invoke(main, ["run", "YuMi, shift the green nut!", "--json", "--no-input",
                               "--memory", str(memory)])
    data = json.loads(run.stdout.strip().splitlines()[-1])
    assert data["status"] == "done", data
    assert data["steps"][0]["skill"] == "replay" and data["steps"][0]["success"] is True
    nut = next(o for o in data["scene"] if o["name"] == "nut_1")   # identity kept after moving
    # the demonstration moved the nut 8 cm in its own frame (a hexagonal nut's frame is only
    # defined up to its symmetry, so the direction may turn with it; the distance may not)
    moved = math.dist(nut["position"][:2], (0.36, 0.10))
    assert 0.06 < moved < 0.10, nut


def test_a_new_task_is_taught_on_every_store(open_store: StoreOpener,
                                             validator: Validator) -> None:
    """Regression (found by the fuzzing campaign): the remote store refused a new task whose
    action class is defined by the same learning step ("the ontology has no term 'Shift'")."""
    store = open_store()
    load_scene(store, read_scene_file(SCENES / "experiment1.yaml"), validator)
    learning = lesson_learning(store, Lesson(object_type="nut", task="shift",
                                             demonstration=DEMO, synonyms=("slide",)))
    Learner(store, validator, consistency=lambda data: ConsistencyReport(True, "")).commit(
        learning)
    vocab = store.vocabulary()
    assert "Shift" in vocab.parents
    assert {a.name: a.action_class for a in vocab.actions}["shift_nut_taught"] == "Shift"
    result = Session(store, validator, NoInput()).run("YuMi, slide the green nut!")
    assert result.status == "done", result.to_json()
    store.close()


def test_a_recording_is_taught_relative_to_the_part(demo_store: EmbeddedStore) -> None:
    """A recording in the robot's frame (millimetres, the part's pose given) becomes a
    demonstration relative to the part: the grasp 2.4 mm below the part's origin, straight
    above it."""
    recording = json.loads((DATA / "demonstrations" / "sprocket-pick.recording.json")
                           .read_text())
    recording["object_type"] = "Nut"
    learning = lesson_learning(demo_store, Lesson("nut", "pick", json.dumps(recording)))
    action = learning.actions[0]
    assert (action.name, action.action_class, action.skill) == ("pick_nut_taught", "Pick",
                                                                "replay")
    demo = Demonstration.from_json(action.parameters["demonstration"])
    assert (demo.object_type, demo.task) == ("Nut", "pick")
    grasp = next(s for s in demo.steps if s.gripper == "close")
    assert grasp.pose == pytest.approx((0.0, 0.0, -0.0024, 0.0), abs=1e-6)


def test_refusals_of_a_lesson_say_what_to_do(demo_store: EmbeddedStore) -> None:
    with pytest.raises(BadInputError) as not_a_verb:
        lesson_learning(demo_store, Lesson("Nut", "Shift It", DEMO))
    assert str(not_a_verb.value).splitlines()[0] == (
        "the task 'Shift It' must be one verb (lowercase letters), e.g. 'pick' or 'shift'")
    with pytest.raises(BadInputError) as not_a_demo:
        lesson_learning(demo_store, Lesson("Nut", "shift", json.dumps({"steps": "x"})))
    assert str(not_a_demo.value).splitlines()[0].startswith("the demonstration cannot be "
                                                            "taught: ")
    assert str(not_a_demo.value).splitlines()[0].endswith("; nothing was learned")
    assert not_a_demo.value.hint == ("record it again with semmem teach … --save FILE, or see "
                                     "docs/formats.md (Demonstrations)")
    # 'new-object' is a free word, but the action class it would name is a type already
    with pytest.raises(BadInputError) as a_type:
        lesson_learning(demo_store, Lesson("Nut", "new-object", DEMO))
    assert str(a_type.value).splitlines()[0] == (
        "'NewObject' is already a term of the ontology, not an action")
    picking = json.dumps(dict(json.loads(DEMO), task="pick"))
    with pytest.raises(BadInputError) as other_task:
        lesson_learning(demo_store, Lesson("Nut", "shift", picking))
    assert str(other_task.value).splitlines()[0] == (
        "the demonstration shows the task 'pick', not 'shift'; nothing was learned")
    assert other_task.value.hint == ("teach it with --task pick, or record a demonstration of "
                                     "'shift'")
    with pytest.raises(BadInputError) as synonym:
        lesson_learning(demo_store, Lesson("Nut", "shift", DEMO, synonyms=("slide", "red")))
    assert str(synonym.value).splitlines()[0] == (
        "'red' cannot be a new synonym: it is a colour (red); nothing was learned")
    with pytest.raises(BadInputError) as taken:
        lesson_learning(demo_store, Lesson("Nut", "grab", DEMO))
    assert str(taken.value).splitlines()[0] == (
        "'grab' cannot be a new task verb: it is a verb of the action 'pick'; nothing was "
        "learned")


def test_a_taught_actions_name_is_its_task_and_type_numbered_when_taken(
        demo_store: EmbeddedStore, validator: Validator) -> None:
    undeclared = json.loads(DEMO)
    del undeclared["object_type"]
    learning = lesson_learning(demo_store, Lesson("NewObject", "shift", json.dumps(undeclared)))
    assert learning.actions[0].name == "shift_new_object_taught"   # the type in snake case
    learner = Learner(demo_store, validator)
    names = []
    for _ in range(3):
        learning = lesson_learning(demo_store, Lesson("Nut", "shift", DEMO))
        names.append(learning.actions[0].name)
        learner.commit(learning)
    assert names == ["shift_nut_taught", "shift_nut_taught_2", "shift_nut_taught_3"]


def test_a_place_is_taught_for_the_destination_type_it_was_shown_on(
        demo_store: EmbeddedStore) -> None:
    learning = lesson_learning(demo_store, Lesson("Nut", "place", DEMO, destination_type="box"))
    action = learning.actions[0]
    assert (action.name, action.action_class, action.destination_type) == (
        "place_nut_taught", "Place", "Box")
    anywhere = lesson_learning(demo_store, Lesson("Nut", "place", DEMO)).actions[0]
    assert anywhere.destination_type is None
