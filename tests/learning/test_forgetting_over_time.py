"""Forgetting that holds over time: what a forget undid stays undone whatever the history keeps
(its summaries drop the forgetting episode), a word learned again is forgotten alone, a cascade
follows dependants transitively, and a history limit bounds episodes and summaries both. On the
embedded store and on the SPARQL servers."""

from __future__ import annotations

from pathlib import Path

import pytest

from semmem import history
from semmem.dialogue.channels import NoInput, Scripted
from semmem.errors import BadInputError
from semmem.learning.forgetting import forget, plan_forgetting
from semmem.learning.learner import Learner, new_type
from semmem.memory.changes import Learning, NewAction, NewClass, Relink
from semmem.memory.files import packaged_shapes
from semmem.memory.scene_update import load_scene
from semmem.memory.scenefile import read_scene_file
from semmem.memory.store import KnowledgeStore
from semmem.memory.validation import Validator
from semmem.reasoner.hermit import ConsistencyReport
from semmem.records import PerceivedObject, SceneSpec, Signature
from semmem.session import Session
from tests.conftest import SCENES, StoreOpener
from tests.test_history import FakeCell


def _instructions(store: KnowledgeStore, validator: Validator, n: int) -> None:
    cell = FakeCell(store)
    for k in range(n):
        result = Session(store, validator, NoInput(), executor=cell).run(
            "pick the green nut" if k % 2 else "pick the screw")
        assert result.status == "done", result.to_json()


def _learn_capscrew(store: KnowledgeStore, validator: Validator) -> None:
    result = Session(store, validator, Scripted(["screw"])).run("pick the capscrew")
    assert result.learned == ["'capscrew' now means Screw"], result.to_json()


def _active(store: KnowledgeStore) -> list[history.Episode]:
    return [e for e in history.episodes(store)
            if e.kind == "learning" and e.undone_by is None]


def _signature_names(store: KnowledgeStore) -> set[str]:
    return {s.name for sigs in store.vocabulary().signatures.values() for s in sigs}


def _small_memory(open_store: StoreOpener, validator: Validator) -> KnowledgeStore:
    store = open_store()
    load_scene(store, read_scene_file(SCENES / "experiment1.yaml"), validator)
    history.set_settings(store, max_episodes=10)
    return store


def test_a_forget_stays_undone_when_the_history_summarises_its_episode(
        open_store: StoreOpener, validator: Validator) -> None:
    store = _small_memory(open_store, validator)
    try:
        _learn_capscrew(store, validator)
        assert forget(store, validator, "capscrew").facts == ("'capscrew' no longer means Screw",)
        _instructions(store, validator, 12)   # the forgetting episode is summarised away
        kinds = [e.kind for e in history.episodes(store)]
        assert "forgetting" not in kinds and "learning" not in kinds  # both in a summary
        assert _active(store) == []
        with pytest.raises(BadInputError, match="'capscrew' is nothing this memory learned"):
            forget(store, validator, "capscrew")
        assert Session(store, validator, NoInput()).run(
            "pick the capscrew").status == "unknown_concept"
    finally:
        store.close()


def test_a_forgotten_step_stays_beside_its_forgetting_while_the_history_keeps_that(
        open_store: StoreOpener, validator: Validator) -> None:
    """The history summarises its oldest instructions while the forgetting is still kept:
    the step it undid stays too (undone, by that forgetting), not summarised apart from it."""
    store = _small_memory(open_store, validator)
    try:
        _learn_capscrew(store, validator)
        _instructions(store, validator, 9)
        forget(store, validator, "capscrew")
        _instructions(store, validator, 1)  # one past the limit: the oldest are summarised
        assert history.summarised(store)["episodes"] > 0
        kept = history.episodes(store)
        (forgetting,) = [e for e in kept if e.kind == "forgetting"]
        (learning,) = [e for e in kept if e.kind == "learning"]
        assert learning.undone_by == forgetting.id
        with pytest.raises(BadInputError, match="'capscrew' is nothing this memory learned"):
            forget(store, validator, "capscrew")
    finally:
        store.close()


def test_a_word_learned_again_after_a_forget_is_forgotten_alone(
        open_store: StoreOpener, validator: Validator) -> None:
    store = _small_memory(open_store, validator)
    try:
        _learn_capscrew(store, validator)
        forget(store, validator, "capscrew")
        _learn_capscrew(store, validator)
        _instructions(store, validator, 12)
        (again,) = _active(store)          # the first step stays undone
        done = forget(store, validator, "capscrew")
        assert [e.id for e in done.steps] == [again.id]
        assert Session(store, validator, NoInput()).run(
            "pick the capscrew").status == "unknown_concept"
    finally:
        store.close()


def test_a_forget_marks_the_step_it_undid_itself(
        open_store: StoreOpener, validator: Validator) -> None:
    """The mark is on the learning step, so that no summary of the forgetting can lose it."""
    store = _small_memory(open_store, validator)
    try:
        _learn_capscrew(store, validator)
        done = forget(store, validator, "capscrew")
        (step,) = done.steps
        graph = store.history_graph()
        marks = [(str(s), str(o)) for s, p, o in graph
                 if str(p) == "https://w3id.org/semmem/base#undoneBy"]
        assert len(marks) == 1 and marks[0][0].endswith("#" + step.id)
        (forgetting,) = [e for e in history.episodes(store) if e.kind == "forgetting"]
        assert marks[0][1].endswith("#" + forgetting.id)
        assert forgetting.undoes == (step.id,) and forgetting.terms == ("Screw",)
        assert forgetting.facts == ("'capscrew' no longer means Screw",)
    finally:
        store.close()


def test_a_cascade_follows_dependants_transitively(
        open_store: StoreOpener, validator: Validator) -> None:
    """Sprocket <- Cog <- Flange, learned in three steps: forgetting Sprocket names both later
    steps, and with --cascade removes all three types (no Flange is left without a parent)."""
    store = open_store()
    try:
        load_scene(store, read_scene_file(SCENES / "experiment1.yaml"), validator)
        learner = Learner(store, validator)
        for label, name, parent in (("sprocket", "Sprocket", "Part"), ("cog", "Cog", "Sprocket"),
                                    ("flange", "Flange", "Cog")):
            learner.commit(Learning(classes=(new_type(label, name, parent),)))
        steps = {e.terms[0]: e.id for e in _active(store)}
        with pytest.raises(BadInputError) as refused:
            forget(store, validator, "sprocket")
        assert refused.value.message == (
            f"'sprocket' was learned in step {steps['Sprocket']}, and later steps build on it: "
            f"{steps['Cog']} (new type Cog ('cog'), a kind of Sprocket); "
            f"{steps['Flange']} (new type Flange ('flange'), a kind of Cog); "
            "nothing was forgotten")
        assert refused.value.hint == "forget those first, or give --cascade to forget them too"
        with pytest.raises(BadInputError) as planned:  # planning alone does not cascade either
            plan_forgetting(store, "sprocket")
        assert planned.value.message == refused.value.message
        done = forget(store, validator, "sprocket", cascade=True)
        assert [e.id for e in done.steps] == [steps["Flange"], steps["Cog"], steps["Sprocket"]]
        assert done.unlearning.classes == ("Flange", "Cog", "Sprocket")
        parents = store.vocabulary().parents
        assert not {"Sprocket", "Cog", "Flange"} & set(parents)
        assert _active(store) == []
    finally:
        store.close()


def test_a_cascade_follows_a_word_and_a_destination_type(open_store: StoreOpener,
                                                         validator: Validator) -> None:
    """A later word for a learned type, and a later action whose destination is that type,
    build on it: forgetting the type names both and, with --cascade, undoes both."""
    store = open_store()
    try:
        learner = Learner(store, validator)
        learner.commit(Learning(classes=(new_type("sprocket", "Sprocket", "Part"),)))
        learner.commit(Learning(synonyms=(("Sprocket", "sprock"),)))
        learner.commit(Learning(actions=(NewAction(
            name="place_nut_on_sprocket", action_class="Place", actor_type="YuMi",
            object_type="Nut", skill="place", destination_type="Sprocket"),)))
        first, word, action = (e.id for e in _active(store))
        with pytest.raises(BadInputError, match="later steps build on it") as refused:
            forget(store, validator, "sprocket")
        assert word in str(refused.value) and action in str(refused.value)
        assert first not in refused.value.message.split("build on it", 1)[1]
        done = forget(store, validator, "sprocket", cascade=True)
        assert [e.id for e in done.steps] == [action, word, first]
        assert done.unlearning.synonyms == (("Sprocket", "sprock"),)
        assert done.unlearning.actions == ("place_nut_on_sprocket",)
        assert "sprock" not in store.lexicon().types
        assert "place_nut_on_sprocket" not in {a.name for a in store.vocabulary().actions}
        assert _active(store) == []
    finally:
        store.close()


def test_a_cascade_follows_a_signature_and_a_relink(open_store: StoreOpener,
                                                    validator: Validator) -> None:
    """A later signature of a learned type, and a later re-link of an individual to it, build
    on it: forgetting the type names both and, with --cascade, undoes both."""
    store = open_store()
    try:
        load_scene(store, read_scene_file(SCENES / "experiment3.yaml"), validator)
        learner = Learner(store, validator)
        learner.commit(Learning(classes=(new_type("sprocket", "Sprocket", "Part"),)))
        learner.commit(Learning(signatures=(Signature(
            name="signature_sprocket_1", type="Sprocket", long_side=0.028, short_side=0.028,
            height=0.012, source="observed"),)))
        learner.commit(Learning(relinks=(Relink(individual="new_obj_1", new_type="Sprocket"),)))
        first, signature, relink = (e.id for e in _active(store))
        with pytest.raises(BadInputError, match="later steps build on it") as refused:
            forget(store, validator, "sprocket")
        assert signature in str(refused.value) and relink in str(refused.value)
        done = forget(store, validator, "sprocket", cascade=True)
        assert [e.id for e in done.steps] == [relink, signature, first]
        assert done.unlearning.signatures == ("signature_sprocket_1",)
        assert store.scene_snapshot()["new_obj_1"].type == "NewObject"
        assert _active(store) == []
    finally:
        store.close()


def test_a_cascade_follows_an_action_of_a_learned_action_class(open_store: StoreOpener,
                                                              validator: Validator) -> None:
    """A task verb learned with its first action (as teaching a new task does), and a later
    action of that class for another type (the same task taught again): forgetting the verb
    names the later step and, with --cascade, undoes both, so no action is left whose class
    is gone."""
    store = open_store()
    try:
        learner = Learner(store, validator)
        learner.commit(Learning(
            classes=(NewClass(name="Polish", label="polish", parent="Action"),),
            actions=(NewAction(name="polish_nut", action_class="Polish", actor_type="YuMi",
                               object_type="Nut", skill="pick"),)))
        learner.commit(Learning(actions=tuple(NewAction(
            name=f"polish_{t.lower()}", action_class="Polish", actor_type="YuMi",
            object_type=t, skill="pick") for t in ("Screw", "Box"))))
        (first, _), (later, facts) = ((e.id, e.facts) for e in _active(store))
        assert len(facts) == 2 and all(f.startswith("new action polish_") for f in facts)
        with pytest.raises(BadInputError, match="later steps build on it") as refused:
            forget(store, validator, "polish")
        assert refused.value.message == (
            f"'polish' was learned in step {first}, and later steps build on it: "
            f"{later} ({facts[0]}, {facts[1]}); nothing was forgotten")
        assert {"polish_nut", "polish_screw"} <= {a.name for a in store.vocabulary().actions}
        done = forget(store, validator, "polish", cascade=True)
        assert [e.id for e in done.steps] == [later, first]
        assert done.unlearning.classes == ("Polish",)
        assert done.unlearning.actions == ("polish_screw", "polish_box", "polish_nut")
        vocab = store.vocabulary()
        assert "Polish" not in vocab.parents
        assert not {"polish_nut", "polish_screw", "polish_box"} & {a.name for a in vocab.actions}
        assert _active(store) == []
    finally:
        store.close()


def test_a_step_learned_in_the_same_millisecond_still_builds_on_the_first(
        open_store: StoreOpener, validator: Validator, monkeypatch: pytest.MonkeyPatch) -> None:
    """Episodes keep their time to the millisecond, so two steps (two cells, a quick script)
    can share it: Cog, learned as a kind of Sprocket at the same instant, still stops a
    forget of Sprocket that does not cascade."""
    instant = history.now()
    monkeypatch.setattr(history, "now", lambda: instant)
    store = open_store()
    try:
        learner = Learner(store, validator)
        learner.commit(Learning(classes=(new_type("sprocket", "Sprocket", "Part"),)))
        learner.commit(Learning(classes=(new_type("cog", "Cog", "Sprocket"),)))
        first, later = sorted(_active(store), key=lambda e: e.terms != ("Sprocket",))
        assert first.time == later.time
        with pytest.raises(BadInputError, match="later steps build on it") as refused:
            forget(store, validator, "sprocket")
        assert later.id in refused.value.message
        assert {"Sprocket", "Cog"} <= set(store.vocabulary().parents)
    finally:
        store.close()


@pytest.mark.parametrize("term", ["gear wheel", "  Gear   WHEEL ", "cogwheel"])
def test_a_type_is_forgotten_by_its_label_or_a_word_learned_with_it(
        open_store: StoreOpener, validator: Validator, term: str) -> None:
    """A type is named by its label (spaces and case as the operator types them) or by a
    word learned with it, not only by its class name."""
    store = open_store()
    try:
        learner = Learner(store, validator)
        learner.commit(Learning(classes=(new_type("sprocket", "Sprocket", "Part"),)))
        learner.commit(Learning(classes=(NewClass(name="GearWheel", label="gear wheel",
                                                  parent="Part", synonyms=("cogwheel",)),)))
        sprocket, gear = (e.id for e in _active(store))
        done = forget(store, validator, term)
        assert [e.id for e in done.steps] == [gear]
        assert done.unlearning.classes == ("GearWheel",)
        assert [e.id for e in _active(store)] == [sprocket]
        assert "GearWheel" not in store.vocabulary().parents
    finally:
        store.close()


def test_an_individual_put_back_into_a_type_forgotten_with_it_is_a_new_object(
        open_store: StoreOpener, validator: Validator) -> None:
    """sprocket_1, perceived as a Sprocket, re-linked to Cog (a kind of Sprocket): forgetting
    Sprocket with --cascade would put it back into Sprocket, which goes too, so it becomes a
    NewObject again, with its colour, size and shape kept."""
    store = open_store()
    try:
        load_scene(store, read_scene_file(SCENES / "experiment1.yaml"), validator)
        learner = Learner(store, validator)
        learner.commit(Learning(classes=(new_type("sprocket", "Sprocket", "Part"),)))
        load_scene(store, SceneSpec(objects=(PerceivedObject(
            position=(0.4, 0.1, 0.006), type="Sprocket", color="red",
            dimensions=(0.028, 0.028, 0.012)),)), validator)
        before = store.scene_snapshot()["sprocket_1"]
        assert before.shape != "ring"
        learner.commit(Learning(classes=(new_type("cog", "Cog", "Sprocket"),)))
        learner.commit(Learning(relinks=(Relink(individual="sprocket_1", new_type="Cog",
                                                values={"shape": "ring"}),)))
        relinked = store.scene_snapshot()["sprocket_1"]
        assert (relinked.type, relinked.shape) == ("Cog", "ring")
        done = forget(store, validator, "sprocket", cascade=True)
        assert [(r.individual, r.type) for r in done.unlearning.restores] == [
            ("sprocket_1", "NewObject")]
        after = store.scene_snapshot()["sprocket_1"]
        assert after.type == "NewObject"
        assert (after.color, after.size, after.shape) == (before.color, before.size,
                                                          before.shape)
        assert "sprocket_1 is a NewObject again" in done.facts
    finally:
        store.close()


def test_an_individual_put_back_into_a_prior_type_is_of_that_type_again(
        open_store: StoreOpener, validator: Validator) -> None:
    """nut_1 (a Nut of Experiment 1) re-linked to a learned Locknut: forgetting Locknut puts
    it back into Nut, not among the new objects."""
    store = _small_memory(open_store, validator)
    try:
        learner = Learner(store, validator)
        learner.commit(Learning(classes=(new_type("locknut", "Locknut", "Nut"),)))
        learner.commit(Learning(relinks=(Relink(individual="nut_1", new_type="Locknut"),)))
        assert store.scene_snapshot()["nut_1"].type == "Locknut"
        done = forget(store, validator, "locknut", cascade=True)
        assert [(r.individual, r.type) for r in done.unlearning.restores] == [("nut_1", "Nut")]
        assert store.scene_snapshot()["nut_1"].type == "Nut"
    finally:
        store.close()


def test_a_cascade_forgets_every_signature_of_the_steps_it_undoes(
        open_store: StoreOpener, validator: Validator) -> None:
    """A later step that builds on Sprocket (a word for it) and also learned what a Nut looks
    like: forgetting Sprocket with --cascade forgets that signature too, though Nut stays."""
    store = open_store()
    try:
        learner = Learner(store, validator)
        learner.commit(Learning(classes=(new_type("sprocket", "Sprocket", "Part"),)))
        learner.commit(Learning(synonyms=(("Sprocket", "sprock"),), signatures=(Signature(
            name="signature_nut_9", type="Nut", long_side=0.02, short_side=0.02,
            height=0.008, source="observed"),)))
        done = forget(store, validator, "sprocket", cascade=True)
        assert done.unlearning.signatures == ("signature_nut_9",)
        assert "signature_nut_9" not in _signature_names(store)
        assert _active(store) == []
    finally:
        store.close()


def test_a_signature_learned_for_a_prior_type_is_forgotten_by_its_name(
        open_store: StoreOpener, validator: Validator) -> None:
    store = open_store()
    try:
        learner = Learner(store, validator)
        learner.commit(Learning(signatures=(Signature(
            name="signature_nut_9", type="Nut", long_side=0.02, short_side=0.02,
            height=0.008, source="observed"),)))
        assert "signature_nut_9" in {s.name for s in store.vocabulary().signatures["Nut"]}
        done = forget(store, validator, "signature_nut_9")
        assert done.unlearning.signatures == ("signature_nut_9",)
        assert done.unlearning.classes == ()
        assert "signature_nut_9" not in _signature_names(store)
        assert "Nut" in store.vocabulary().parents
    finally:
        store.close()


def test_forgetting_the_middle_of_a_chain_takes_only_what_builds_on_it(
        open_store: StoreOpener, validator: Validator) -> None:
    store = open_store()
    try:
        load_scene(store, read_scene_file(SCENES / "experiment1.yaml"), validator)
        learner = Learner(store, validator)
        for label, name, parent in (("sprocket", "Sprocket", "Part"), ("cog", "Cog", "Sprocket"),
                                    ("flange", "Flange", "Cog"), ("gear", "Gear", "Part")):
            learner.commit(Learning(classes=(new_type(label, name, parent),)))
        done = forget(store, validator, "cog", cascade=True)
        assert done.unlearning.classes == ("Flange", "Cog")
        assert {"Sprocket", "Gear"} <= set(store.vocabulary().parents)
    finally:
        store.close()


def test_a_word_two_steps_learned_is_not_forgotten_on_a_guess(
        open_store: StoreOpener, validator: Validator) -> None:
    """'capscrew' learned for Screw in two steps (the learner takes the same word twice):
    forgetting the word names both steps and forgets nothing; naming a step forgets that one
    only, and then the word means the other step's."""
    store = open_store()
    try:
        learner = Learner(store, validator)
        for _ in range(2):
            learner.commit(Learning(synonyms=(("Screw", "capscrew"),)))
        first, second = (e.id for e in _active(store))
        with pytest.raises(BadInputError, match="learned in several steps") as refused:
            forget(store, validator, "capscrew")
        assert refused.value.message == (
            f"'capscrew' was learned in several steps: {first}, {second}")
        assert refused.value.hint == ("name the step: semmem forget STEP_ID (semmem history "
                                      "lists them)")
        assert len(_active(store)) == 2 and store.lexicon().types["capscrew"] == "Screw"
        done = forget(store, validator, second)
        assert [e.id for e in done.steps] == [second]
        assert [e.id for e in _active(store)] == [first]
        assert [e.id for e in forget(store, validator, "capscrew").steps] == [first]
        assert "capscrew" not in store.lexicon().types
    finally:
        store.close()


def test_a_term_that_names_two_learned_types_is_not_forgotten_on_a_guess(
        open_store: StoreOpener, validator: Validator) -> None:
    """Types are told apart by case (Gear and GEAR, 'gear wheel'), forgetting is not: 'gear'
    names both steps, so nothing is forgotten until the step is named."""
    store = open_store()
    try:
        learner = Learner(store, validator)
        learner.commit(Learning(classes=(new_type("gear", "Gear", "Part"),)))
        learner.commit(Learning(classes=(new_type("gear wheel", "GEAR", "Part"),)))
        steps = {e.terms[0]: e.id for e in _active(store)}
        with pytest.raises(BadInputError, match="learned in several steps") as refused:
            forget(store, validator, "gear")
        assert steps["Gear"] in str(refused.value) and steps["GEAR"] in str(refused.value)
        assert {"Gear", "GEAR"} <= set(store.vocabulary().parents)
        assert forget(store, validator, steps["GEAR"]).unlearning.classes == ("GEAR",)
        assert "Gear" in store.vocabulary().parents
    finally:
        store.close()


def test_a_term_one_step_learned_and_another_only_used_is_the_first_steps(
        open_store: StoreOpener, validator: Validator) -> None:
    """'gear' names the type Gear (learned as 'cog') and is, in a later step, a word for
    Sprocket: forgetting 'gear' undoes the step that learned Gear itself, not the word's."""
    store = open_store()
    try:
        learner = Learner(store, validator)
        learner.commit(Learning(classes=(new_type("sprocket", "Sprocket", "Part"),)))
        learner.commit(Learning(classes=(new_type("cog", "Gear", "Part"),)))
        learner.commit(Learning(synonyms=(("Sprocket", "gear"),)))
        sprocket, gear, word = (e.id for e in _active(store))
        done = forget(store, validator, "gear")
        assert [e.id for e in done.steps] == [gear]
        assert done.unlearning.classes == ("Gear",) and done.unlearning.synonyms == ()
        assert [e.id for e in _active(store)] == [sprocket, word]
        assert store.lexicon().types["gear"] == "Sprocket"
        assert "Gear" not in store.vocabulary().parents
    finally:
        store.close()


def test_a_forget_that_would_leave_the_prior_malformed_forgets_nothing(
        open_store: StoreOpener, validator: Validator) -> None:
    """The cell's skills are checked against what remains: where an action of the prior uses
    a skill the cell no longer has, the forget is refused, saying why, and nothing changes."""
    store = _small_memory(open_store, validator)
    try:
        _learn_capscrew(store, validator)
        with pytest.raises(BadInputError) as refused:
            forget(store, validator, "capscrew", skill_names=["pick"])
        assert refused.value.message == (
            "forgetting 'capscrew' would leave memory malformed, so nothing was forgotten: "
            "ontology file 'the prior knowledge after forgetting': action 'place_in_container' "
            "names the skill 'place', which is not registered (registered: pick)")
        assert store.lexicon().types["capscrew"] == "Screw" and len(_active(store)) == 1
        assert [e.kind for e in history.episodes(store)].count("forgetting") == 0
    finally:
        store.close()


def test_a_forget_is_checked_with_the_shapes_it_is_given(
        open_store: StoreOpener, validator: Validator, tmp_path: Path) -> None:
    """The checks of what remains use the memory's shapes, not the shipped ones: a cell whose
    shapes ask every action for an approval refuses a forget that leaves actions without."""
    store = _small_memory(open_store, validator)
    try:
        _learn_capscrew(store, validator)
        strict = tmp_path / "strict.ttl"
        strict.write_text(packaged_shapes().read_text(encoding="utf-8") + (
            "\nshapes:ActionShape sh:property [ sh:path semmem:approvedBy ; "
            'sh:name "approvedBy" ; sh:minCount 1 ] .\n'), encoding="utf-8")
        with pytest.raises(BadInputError) as refused:
            forget(store, Validator(strict), "capscrew")
        assert refused.value.message.startswith(
            "forgetting 'capscrew' would leave memory malformed, so nothing was forgotten: "
            "ontology file 'the prior knowledge after forgetting' has malformed action "
            "individuals: ")
        assert "approvedBy" in refused.value.message
        assert store.lexicon().types["capscrew"] == "Screw" and len(_active(store)) == 1
        assert forget(store, validator, "capscrew").facts == (
            "'capscrew' no longer means Screw",)
    finally:
        store.close()


def test_a_forget_that_would_make_memory_inconsistent_forgets_nothing(
        open_store: StoreOpener, validator: Validator) -> None:
    """The individuals a forget puts back are checked beside what remains, with their
    colour, size and shape; where the reasoner finds that inconsistent, the forget is refused
    with its words and nothing changes (the check is the reasoner's, stood in for here)."""
    store = open_store()
    try:
        load_scene(store, read_scene_file(SCENES / "experiment3.yaml"), validator)
        learner = Learner(store, validator)
        learner.commit(Learning(classes=(new_type("sprocket", "Sprocket", "Part"),)))
        learner.commit(Learning(relinks=(Relink(individual="new_obj_1", new_type="Sprocket"),)))
        seen: list[bytes] = []

        def inconsistent(data: bytes) -> ConsistencyReport:
            seen.append(data)
            return ConsistencyReport(consistent=False, message="new_obj_1 cannot be a NewObject")

        with pytest.raises(BadInputError) as refused:
            forget(store, validator, "sprocket", cascade=True, consistency=inconsistent)
        assert refused.value.message == (
            "forgetting 'sprocket' would make memory inconsistent, so nothing was forgotten: "
            "new_obj_1 cannot be a NewObject")
        (data,) = seen
        restored = [line for line in data.decode().splitlines() if "new_obj_1" in line]
        record = store.scene_snapshot()["new_obj_1"]
        assert any(line.endswith("#NewObject> .") for line in restored)
        assert any(line.endswith("<http://www.w3.org/2002/07/owl#NamedIndividual> .")
                   for line in restored)
        for value in (record.color, record.size, record.shape):
            assert any(line.endswith(f"#{value}> .") for line in restored), (value, restored)
        assert record.type == "Sprocket" and len(_active(store)) == 2
        assert "Sprocket" in store.vocabulary().parents
    finally:
        store.close()


def test_a_forget_into_a_full_history_keeps_it_full_not_past_it(
        open_store: StoreOpener, validator: Validator) -> None:
    """Limit 10, ten instructions held: the forgetting episode counts as an instruction does,
    so the oldest instruction goes into a summary in the same change, and ten are held."""
    store = _small_memory(open_store, validator)
    try:
        _learn_capscrew(store, validator)
        _instructions(store, validator, 10)
        assert sum(e.kind != "learning" for e in history.episodes(store)) == 10
        summaries = history.summarised(store)["summaries"]
        forget(store, validator, "capscrew")
        counted = [e.kind for e in history.episodes(store) if e.kind != "learning"]
        assert counted.count("forgetting") == 1 and len(counted) == 10
        assert history.summarised(store)["summaries"] == summaries + 1
    finally:
        store.close()


def test_a_small_history_limit_bounds_episodes_and_summaries(
        open_store: StoreOpener, validator: Validator) -> None:
    """Limit 10 and 150 instructions, a word learned and forgotten every 15: the history holds
    at most 10 instruction and forgetting episodes, the steps they still need, and at most 10
    summaries; the summaries and the episodes together count every instruction once."""
    store = _small_memory(open_store, validator)
    try:
        for _ in range(10):
            _learn_capscrew(store, validator)
            _instructions(store, validator, 7)
            forget(store, validator, "capscrew")
            _instructions(store, validator, 8)
            held = history.episodes(store)
            counted = [e for e in held if e.kind != "learning"]
            assert len(counted) <= 10
            assert history.summarised(store)["summaries"] <= 10  # docs/interfaces.md
            undone = [e for e in held if e.kind == "learning"]
            assert all(e.undone_by in {f.id for f in counted} for e in undone)
        held = history.episodes(store)
        summed = history.summarised(store)
        by_kind = summed["by_kind_and_status"]
        instructions = sum(n for k, n in by_kind.items() if k.startswith("instruction|"))
        assert instructions + sum(e.kind == "instruction" for e in held) == 160
        forgettings = by_kind.get("forgetting|-", 0) + sum(e.kind == "forgetting" for e in held)
        assert forgettings == 10
        assert history.experience(store)[("pick_nut", "Nut")].attempts == 70
    finally:
        store.close()
