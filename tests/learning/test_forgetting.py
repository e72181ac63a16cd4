"""Forgetting a learning step (``semmem forget``): what memory answered before comes back, on
the embedded store and on the SPARQL servers; bad terms change nothing."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
from click.testing import CliRunner
from rdflib.compare import isomorphic

from semmem.cli import main
from semmem.dialogue.channels import NoInput, Scripted
from semmem.errors import BadInputError
from semmem.learning.forgetting import forget, plan_forgetting, plan_undoing
from semmem.memory.embedded import EmbeddedStore
from semmem.memory.scene_update import load_scene
from semmem.memory.scenefile import read_scene_file
from semmem.memory.store import KnowledgeStore
from semmem.memory.validation import Validator
from semmem.records import PerceivedObject, SceneSpec
from semmem.session import Session
from tests.conftest import SCENES, StoreOpener

PROBES = ("pick the new object", "pick the sprocket", "pick the orange sprocket",
          "pick the gizmo", "pick the green nut")


def _answers(store: KnowledgeStore, validator: Validator) -> list[dict[str, Any]]:
    """What memory answers to the probes, asking nothing and keeping no history."""
    session = Session(store, validator, NoInput(), keep_history=False)
    return [session.run(text).to_json() for text in PROBES]


def _state(store: KnowledgeStore, validator: Validator) -> tuple[Any, ...]:
    return (store.export("prior"), store.scene_objects(), _answers(store, validator))


def _same(before: tuple[Any, ...], after: tuple[Any, ...]) -> None:
    assert isomorphic(before[0], after[0]), "the prior knowledge differs"
    assert before[1] == after[1]
    assert before[2] == after[2]


def _learn(store: KnowledgeStore, validator: Validator, text: str, *answers: str) -> Any:
    result = Session(store, validator, Scripted(answers)).run(text)
    assert result.learned, result.to_json()
    return result


def test_forgetting_a_type_restores_what_memory_answered_before(
        open_store: StoreOpener, validator: Validator) -> None:
    store = open_store()
    try:
        load_scene(store, read_scene_file(SCENES / "experiment3.yaml"), validator)
        before = _state(store, validator)
        _learn(store, validator, "pick the new object", "sprocket is a part", "pick_nut")
        assert store.scene_snapshot()["new_obj_1"].type == "Sprocket"
        assert Session(store, validator, NoInput()).run("pick the sprocket").status == "done"
        with pytest.raises(BadInputError, match="later steps build on it"):
            forget(store, validator, "sprocket")
        version = store.scene_version()
        done = forget(store, validator, "sprocket", cascade=True)
        assert len(done.steps) == 2
        assert "new_obj_1 is a NewObject again" in done.facts
        # the scene changed (new_obj_1 re-typed): a new revision, so that a change planned on
        # the old one is refused and cached snapshots are read again
        assert store.scene_version() != version
        if isinstance(store, EmbeddedStore):
            assert int(str(store.scene_version())) == int(str(version)) + 1
        _same(before, _state(store, validator))
        store.close()
        store = open_store()  # and so it stays
        _same(before, _state(store, validator))
    finally:
        store.close()


def test_forgetting_an_action_or_a_word_undoes_only_that_step(
        open_store: StoreOpener, validator: Validator) -> None:
    store = open_store()
    try:
        load_scene(store, read_scene_file(SCENES / "experiment3.yaml"), validator)
        _learn(store, validator, "pick the new object", "sprocket is a part", "none")
        learned_type = _state(store, validator)
        _learn(store, validator, "pick the sprocket", "pick_nut")
        _learn(store, validator, "pick the gizmo", "nut")
        assert Session(store, validator, NoInput()).run("pick the gizmo").status == "done"
        forget(store, validator, "gizmo")
        assert Session(store, validator, NoInput()).run("pick the gizmo").status == \
            "unknown_concept"
        forget(store, validator, "pick_sprocket")
        _same(learned_type, _state(store, validator))
        with pytest.raises(BadInputError, match="nothing this memory learned"):
            forget(store, validator, "gizmo")  # forgotten already
    finally:
        store.close()


_NOT_LEARNED = ("which this memory did not learn (or its learning is not in the history), so "
                "there is nothing to forget")


@pytest.mark.parametrize(("term", "message"), [
    ("nut", f"'nut' is a type of the prior knowledge, {_NOT_LEARNED}"),
    ("Nut", f"'Nut' is a type of the prior knowledge, {_NOT_LEARNED}"),
    ("pick_nut", f"'pick_nut' is an action of the prior knowledge, {_NOT_LEARNED}"),
    ("bucket", f"'bucket' is a type of the prior knowledge, {_NOT_LEARNED}"),  # a word only
    ("PhysicalObject", f"'PhysicalObject' is a type of the prior knowledge, {_NOT_LEARNED}"),
    ("green", f"'green' is a word of the prior knowledge, {_NOT_LEARNED}"),
    ("small", f"'small' is a word of the prior knowledge, {_NOT_LEARNED}"),
    ("blorp", "'blorp' is nothing this memory learned"),
    ("", "'' is nothing this memory learned")])
def test_prior_knowledge_and_unknown_words_cannot_be_forgotten(
        store: KnowledgeStore, validator: Validator, term: str, message: str) -> None:
    with pytest.raises(BadInputError) as refused:
        plan_forgetting(store, term)
    assert refused.value.message == message
    assert refused.value.hint == "semmem history --learned lists what can be forgotten"


def test_undoing_no_step_is_refused(store: KnowledgeStore) -> None:
    with pytest.raises(BadInputError) as refused:
        plan_undoing(store, [])
    assert refused.value.message == "no learning step to undo"


def test_objects_perception_typed_later_become_unknown_in_every_cell(
        open_store: StoreOpener, validator: Validator) -> None:
    store, other = open_store(), open_store(cell="b")
    try:
        load_scene(store, read_scene_file(SCENES / "experiment3.yaml"), validator)
        _learn(store, validator, "pick the new object", "sprocket is a part", "none")
        seen = SceneSpec(objects=(PerceivedObject(position=(0.4, 0.1, 0.006), type="Sprocket",
                                                  dimensions=(0.028, 0.028, 0.012)),))
        load_scene(other, seen, validator)
        assert [o.name for o in other.scene_objects()] == ["sprocket_1"]
        forget(store, validator, "Sprocket")
        assert other.scene_snapshot()["sprocket_1"].type == "NewObject"
        assert store.scene_snapshot()["new_obj_1"].type == "NewObject"
    finally:
        store.close()
        other.close()


def test_forget_command_says_what_and_changes_nothing_on_a_bad_term(tmp_path: Path) -> None:
    memory = tmp_path / "m.sqlite3"
    runner = CliRunner()
    answers = tmp_path / "answers.txt"
    answers.write_text("sprocket is a part\nnone\n")
    run = runner.invoke(main, ["run", "pick the new object", "--no-sim", "--scene",
                               str(SCENES / "experiment3.yaml"), "--answers", str(answers),
                               "--memory", str(memory)])
    assert run.exit_code == 1, run.output  # learned the type, refused the pick (no action)
    onto = memory.with_suffix(".owl")
    learned = onto.read_bytes()
    for term in ("nut", "blorp"):
        bad = runner.invoke(main, ["forget", term, "--memory", str(memory)])
        assert bad.exit_code == 2 and "nothing" in bad.stderr
        assert onto.read_bytes() == learned
    dry = runner.invoke(main, ["forget", "sprocket", "--dry-run", "--json",
                               "--memory", str(memory)])
    assert dry.exit_code == 0 and '"dry_run": true' in dry.stdout
    assert onto.read_bytes() == learned
    done = runner.invoke(main, ["forget", "sprocket", "--memory", str(memory)])
    assert done.exit_code == 0, done.output
    assert "forgot the type Sprocket" in done.stdout
    assert b"Sprocket" not in onto.read_bytes()
    listed = runner.invoke(main, ["history", "--memory", str(memory)])
    assert "forgetting" in listed.stdout and "undone by" in listed.stdout


def test_a_measured_view_is_kept_and_read_back_whole_on_every_store(
        open_store: StoreOpener, validator: Validator) -> None:
    from semmem.learning.learner import Learner, new_type
    from semmem.memory.changes import Learning
    from semmem.perception.knowledge import PerceptionKnowledge
    from semmem.records import Signature
    from semmem.view_format import MeasuredView

    view = MeasuredView(yaw=0.4, position=(0.33, -0.12), extents=(0.028, 0.027, 0.012),
                        histogram=tuple(round(0.001 * k, 4) for k in range(244)),
                        crh=(0.011,) * 90, points=tuple((0.0001 * k, -0.0001 * k, 0.012)
                                                        for k in range(160))).to_json()
    signature = Signature(name="signature_sprocket_1", type="Sprocket", long_side=0.028,
                          short_side=0.027, height=0.012, color="orange", shape="cylindrical",
                          view=view)
    store = open_store()
    try:
        Learner(store, validator).commit(Learning(classes=(new_type("sprocket", "Sprocket",
                                                                    "Part"),),
                                                  signatures=(signature,)))
        store.close()
        store = open_store()
        known = PerceptionKnowledge.from_vocabulary(store.vocabulary()).signatures
        assert [(s.name, s.type, s.shape, s.color) for s in known] == [
            ("signature_sprocket_1", "Sprocket", "cylindrical", "orange")]
        assert MeasuredView.from_json(known[0].view or "") == MeasuredView.from_json(view)
        assert known[0].features == pytest.approx((0.028, 0.027, 0.012))
        forget(store, validator, "signature_sprocket_1", cascade=True)
        assert store.vocabulary().signatures_of("Sprocket") == ()
    finally:
        store.close()
