"""The memory's history: instructions, plans, outcomes and learning steps kept as RDF with time
and cell, queryable with SPARQL; experience that the planner prefers actions by; the history
bounded by summaries; unused learned knowledge; unseen scene individuals dropped after a
while. On the embedded store and on the SPARQL servers."""

from __future__ import annotations

import datetime as dt
import json
from collections.abc import Mapping
from pathlib import Path

import pytest
from click.testing import CliRunner

from semmem import history
from semmem.actions.base import SkillOutcome
from semmem.cli import main
from semmem.dialogue.channels import NoInput, Scripted
from semmem.errors import BadInputError
from semmem.grounding.model import PlannedStep
from semmem.learning.learner import Learner
from semmem.learning.teaching import Lesson, lesson_learning
from semmem.memory.experience import experience
from semmem.memory.history_changes import HistoryChange
from semmem.memory.scene_update import load_scene
from semmem.memory.scenefile import read_scene_file
from semmem.memory.sightings import load_observation, unseen_marks
from semmem.memory.store import KnowledgeStore
from semmem.memory.validation import Validator
from semmem.records import PerceivedObject, SceneSpec
from semmem.session import Session
from tests.conftest import SCENES, StoreOpener
from tests.learning.test_teaching import DEMO


class FakeCell:
    """An executor that succeeds or fails as told, per action individual, and sees the
    scene as memory holds it (no simulator)."""

    description = "a fake cell"

    def __init__(self, store: KnowledgeStore, fails: frozenset[str] = frozenset(),
                 cause: str | None = "slipped") -> None:
        self.store = store
        self.fails = fails
        self.cause = cause

    def execute(self, step: PlannedStep) -> SkillOutcome:
        ok = step.action_individual not in self.fails
        return SkillOutcome(success=ok, message="fake", cause=None if ok else self.cause)

    def observe(self, expected: Mapping[str, PerceivedObject] | None = None) -> SceneSpec:
        return SceneSpec(objects=tuple(o.to_perceived() for o in self.store.scene_objects()))


def test_each_instruction_and_learning_step_is_kept_with_time_and_cell(
        open_store: StoreOpener, validator: Validator) -> None:
    store = open_store(cell="cell_a")
    try:
        load_scene(store, read_scene_file(SCENES / "experiment3.yaml"), validator)
        started = dt.datetime.now(dt.UTC) - dt.timedelta(seconds=1)
        Session(store, validator, Scripted(["sprocket is a part", "pick_nut"])).run(
            "pick the new object")
        Session(store, validator, NoInput(), executor=FakeCell(store)).run("pick the green nut")
        found = history.episodes(store)
        kinds = [e.kind for e in found]
        assert kinds.count("learning") == 2 and kinds.count("instruction") == 2
        assert all(e.cell == "cell_a" and e.time >= started for e in found)
        first, last = [e for e in found if e.kind == "instruction"]
        assert first.instruction == "pick the new object" and first.status == "done"
        assert [(s.action, s.target, s.type, s.executed) for s in first.steps] == [
            ("pick_sprocket", "new_obj_1", "Sprocket", False)]
        assert any("new type Sprocket" in f for f in first.facts)
        assert [(s.action, s.executed, s.success) for s in last.steps] == [
            ("pick_nut", True, True)]
        assert {"green", "nut", "pick"} <= set(last.words) and "Nut" in last.types
        learned = [e for e in found if e.kind == "learning"]
        assert learned[0].terms == ("Sprocket", "signature_sprocket_1")
        assert json.loads(learned[0].undo or "")["relinks"][0]["from"] == "NewObject"
        assert experience(store) == {("pick_nut", "Nut"): history.Experience(1, 1)}
    finally:
        store.close()


def test_the_planner_prefers_the_equally_specific_action_that_worked(
        open_store: StoreOpener, validator: Validator) -> None:
    store = open_store()
    try:
        load_scene(store, read_scene_file(SCENES / "experiment1.yaml"), validator)
        taught = lesson_learning(store, Lesson(object_type="Nut", task="pick",
                                               demonstration=DEMO))
        Learner(store, validator).commit(taught, source="teach")
        cell = FakeCell(store, fails=frozenset({"pick_nut_taught"}))
        chosen = []
        for _ in range(3):
            result = Session(store, validator, NoInput(), executor=cell).run(
                "pick the green nut")
            chosen.append(result.steps[0].step.action_individual)
        # taught first (the operator's); it failed; then the one that never failed
        assert chosen == ["pick_nut_taught", "pick_nut", "pick_nut"]
        assert experience(store)[("pick_nut_taught", "Nut")] == history.Experience(1, 0)
        assert experience(store)[("pick_nut", "Nut")] == history.Experience(2, 2)
        result = Session(store, validator, NoInput()).run("pick the green nut")
        assert "pick_nut_taught (taught or linked): worked 0 of 1 times" in \
            " ".join(result.explanation)
    finally:
        store.close()


def test_the_history_is_bounded_and_its_oldest_episodes_become_counts(
        open_store: StoreOpener, validator: Validator) -> None:
    store = open_store()
    try:
        load_scene(store, read_scene_file(SCENES / "experiment1.yaml"), validator)
        history.set_settings(store, max_episodes=10)
        started = history.now()
        _learn_gizmo(store, validator)
        cell = FakeCell(store)
        for k in range(24):
            Session(store, validator, NoInput(), executor=cell).run(
                "pick the green nut" if k % 2 else "pick the box")
        kept = history.episodes(store)
        instructions = [e for e in kept if e.kind == "instruction"]
        assert len(instructions) <= 10
        assert any(e.kind == "learning" for e in kept)  # learning steps are never summarised
        held = history.summarised(store)
        start, until = (dt.datetime.fromisoformat(held[k]) for k in ("from", "until"))
        # the summaries reach from the first instruction to just before the oldest kept
        assert started <= start < until < min(e.time for e in instructions)
        total = held["episodes"] + len(instructions)
        assert total == 25  # nothing lost: the one of the learning and 24 more
        assert held["by_kind_and_status"]["instruction|refused"] + sum(
            e.status == "refused" for e in instructions) == 12
        assert experience(store)[("pick_nut", "Nut")] == history.Experience(12, 12)
        assert history.unused(store) == []  # 'gizmo' was said, and counted in a summary
    finally:
        store.close()


def test_the_history_settings_are_refused_one_past_their_documented_limits(
        open_store: StoreOpener) -> None:
    """10 to 1,000,000 episodes and 0 to 10,000,000 s of keeping unseen objects
    (docs/interfaces.md), each accepted at the limit and refused one past it, with nothing
    changed."""
    store = open_store()
    try:
        assert history.set_settings(store, max_episodes=10).max_episodes == 10
        assert history.set_settings(store, max_episodes=1_000_000).max_episodes == 1_000_000
        assert history.set_settings(store, unseen_seconds=10_000_000.0).unseen_seconds == \
            10_000_000.0
        assert history.set_settings(store, unseen_seconds=0.0).unseen_seconds == 0.0
        for kwargs, message in (
                ({"max_episodes": 9}, "the history keeps 10 to 1,000,000 episodes; got 9"),
                ({"max_episodes": 1_000_001},
                 "the history keeps 10 to 1,000,000 episodes; got 1000001"),
                ({"unseen_seconds": 10_000_001.0}, "expected 0 to 10,000,000 seconds for "
                 "keeping unseen objects; got 10000001.0"),
                ({"unseen_seconds": -1.0}, "expected 0 to 10,000,000 seconds for keeping "
                 "unseen objects; got -1.0")):
            with pytest.raises(BadInputError) as err:
                history.set_settings(store, **kwargs)
            assert str(err.value).splitlines()[0] == message
        assert history.settings(store) == history.HistorySettings(max_episodes=1_000_000,
                                                                  unseen_seconds=0.0)
    finally:
        store.close()


def test_an_instruction_keeps_the_questions_asked_and_the_answers_given(
        open_store: StoreOpener, validator: Validator) -> None:
    store = open_store()
    try:
        load_scene(store, read_scene_file(SCENES / "experiment1.yaml"), validator)
        _learn_gizmo(store, validator)
        episode = next(e for e in history.episodes(store) if e.kind == "instruction")
        assert episode.instruction == "pick the gizmo"
        pairs = episode.to_json()["exchanges"]
        assert [p["answer"] for p in pairs] == ["nut"]
        assert pairs[0]["question"].startswith("I do not know what a 'gizmo' is. ")
    finally:
        store.close()


def _learn_gizmo(store: KnowledgeStore, validator: Validator) -> None:
    result = Session(store, validator, Scripted(["nut"])).run("pick the gizmo")
    assert result.status == "done", result.to_json()


def test_unused_learned_knowledge_is_listed_until_it_is_used(
        open_store: StoreOpener, validator: Validator) -> None:
    store = open_store()
    try:
        load_scene(store, read_scene_file(SCENES / "experiment3.yaml"), validator)
        Session(store, validator, Scripted(["sprocket is a part", "none"])).run(
            "pick the new object")
        Session(store, validator, Scripted(["nut"])).run("pick the doodad")
        taught = lesson_learning(store, Lesson(object_type="Nut", task="shift",
                                               demonstration=DEMO, synonyms=("slide",)))
        Learner(store, validator).commit(taught)
        unused = {(u.term, u.kind) for u in history.unused(store)}
        # the sprocket was learned, but no instruction named one or acted on one since;
        # 'doodad' was said by the instruction it was learned in
        assert unused == {("Shift", "task"), ("shift_nut_taught", "action"),
                          ("slide", "word for Shift"), ("Sprocket", "type")}
        for term in history.unused(store):  # each says when it was learned
            assert dt.datetime.fromisoformat(term.to_json()["learned"]) == term.learned
        sprocket = next(u for u in history.unused(store) if u.term == "Sprocket")
        assert sprocket.to_json() == {"term": "Sprocket", "kind": "type",
                                      "learned": sprocket.learned.isoformat(),
                                      "episode": sprocket.episode}
        Session(store, validator, NoInput()).run("pick the sprocket")  # refused: named
        Session(store, validator, NoInput()).run("shift the green nut")
        assert {(u.term, u.kind) for u in history.unused(store)} == {("slide", "word for Shift")}
    finally:
        store.close()


def test_unseen_individuals_are_kept_for_the_set_time_then_dropped(
        open_store: StoreOpener, validator: Validator) -> None:
    store = open_store()
    try:
        load_scene(store, read_scene_file(SCENES / "experiment1.yaml"), validator)
        history.set_settings(store, unseen_seconds=60.0)
        t0 = dt.datetime(2026, 1, 1, tzinfo=dt.UTC)
        everything = [o.to_perceived() for o in store.scene_objects()]
        without_screw = SceneSpec(objects=tuple(r for r in everything if r.type != "Screw"))
        load_observation(store, without_screw, validator, when=t0)
        assert "screw_1" in store.scene_snapshot() and "screw_1" in unseen_marks(store)
        load_observation(store, without_screw, validator,
                         when=t0 + dt.timedelta(seconds=59, milliseconds=500))
        assert "screw_1" in store.scene_snapshot()
        load_observation(store, without_screw, validator, when=t0 + dt.timedelta(seconds=60))
        assert "screw_1" not in store.scene_snapshot() and unseen_marks(store) == {}
        # two unseen at once: both kept, both marked
        load_scene(store, SceneSpec(objects=tuple(everything)), validator)
        only_box = SceneSpec(objects=tuple(r for r in everything if r.type == "Box"))
        parts = {o.name for o in store.scene_objects() if o.type != "Box"}
        assert len(parts) == 2
        load_observation(store, only_box, validator, when=t0)
        assert set(unseen_marks(store)) == parts and parts <= set(store.scene_snapshot())
        load_scene(store, SceneSpec(objects=tuple(everything)), validator)
        # seen again: the mark goes; what the robot moved away goes at once
        without_nut = SceneSpec(objects=tuple(r for r in everything if r.type not in (
            "Nut", "Screw")))
        load_observation(store, without_nut, validator, moved=frozenset({"nut_1"}), when=t0)
        assert "nut_1" not in store.scene_snapshot()
    finally:
        store.close()


def test_history_command_lists_prints_json_and_answers_sparql(tmp_path: Path) -> None:
    memory = tmp_path / "m.sqlite3"
    runner = CliRunner()
    run = runner.invoke(main, ["run", "pick the green nut", "pick the blue screw", "--no-sim",
                               "--scene", str(SCENES / "experiment1.yaml"), "--memory",
                               str(memory)])
    assert run.exit_code == 0, run.output
    listed = runner.invoke(main, ["history", "--memory", str(memory)])
    assert listed.exit_code == 0 and "'pick the green nut'  pick_nut(nut_1)" in listed.stdout
    data = json.loads(runner.invoke(main, ["history", "--json", "--memory",
                                           str(memory)]).stdout)
    assert [e["instruction"] for e in data["episodes"]] == ["pick the green nut",
                                                            "pick the blue screw"]
    first = data["episodes"][0]
    assert {k: first[k] for k in ("kind", "cell", "status", "steps", "candidates")} == {
        "kind": "instruction", "cell": "default", "status": "done", "candidates": ["nut_1"],
        "steps": [{"action": "pick_nut", "target": "nut_1", "type": "Nut",
                   "destination": None, "executed": False, "success": None, "cause": None}]}
    assert data["episodes"][1]["steps"][0]["type"] == "Screw"
    assert data["settings"] == {"max_episodes": 1000, "unseen_seconds": 0.0}
    query = tmp_path / "q.rq"
    query.write_text("PREFIX sm: <https://w3id.org/semmem/base#>\n"
                     "SELECT ?text WHERE { ?e sm:instruction ?text ; sm:status 'done' } "
                     "ORDER BY ?text")
    answered = runner.invoke(main, ["history", "--sparql", str(query), "--memory", str(memory)])
    assert answered.stdout.splitlines() == ["text", "pick the blue screw", "pick the green nut"]
    as_json = json.loads(runner.invoke(main, ["history", "--sparql", str(query), "--json",
                                              "--memory", str(memory)]).stdout)
    assert len(as_json["results"]["bindings"]) == 2
    update = tmp_path / "u.rq"
    update.write_text("DELETE WHERE { ?s ?p ?o }")
    refused = runner.invoke(main, ["history", "--sparql", str(update), "--memory", str(memory)])
    assert refused.exit_code == 2 and "is an update (DELETE WHERE)" in refused.stderr
    bad = runner.invoke(main, ["history", "--keep", "3", "--memory", str(memory)])
    assert bad.exit_code == 2 and "keeps 10 to" in bad.stderr
    assert json.loads(runner.invoke(main, ["history", "--json", "--memory", str(memory)]
                                    ).stdout)["settings"]["max_episodes"] == 1000


def test_a_summary_counts_every_episode_it_replaces() -> None:
    """Three refused instructions and a learning step in one summary: the counts are 3 and 1
    (with summaries of one episode each, as a small limit made them before they were merged,
    a count that was set instead of added would still read right)."""
    when = dt.datetime(2026, 12, 25, 10, 0, tzinfo=dt.UTC)
    old = [history.Episode(id=f"e{k}", kind="instruction", time=when + dt.timedelta(minutes=k),
                           cell="cell_1", instruction="pick the gizmo", status="refused",
                           words=("pick",))
           for k in range(3)]
    old.append(history.Episode(id="e3", kind="learning", time=when + dt.timedelta(minutes=3),
                               cell="cell_1"))
    change = history.summary_change(old)
    by_node: dict[object, dict[str, object]] = {}
    for subject, prop, value in change.add:
        if getattr(prop, "local", "") in ("countKey", "count"):
            by_node.setdefault(subject, {})[prop.local] = value
    counts = {str(d["countKey"]): int(str(d["count"])) for d in by_node.values()}
    assert counts == {"episodes|instruction|refused": 3, "episodes|learning|-": 1,
                      "word|pick": 3}


def test_experience_is_described_with_every_cause_and_keeps_failing_at_two_failures() -> None:
    """What ``semmem history --experience`` says of one action: each cause of its failures
    with its count, most frequent first, and "keeps failing" from the second failure that
    outnumbers its successes (not at one, not when it worked as often)."""
    assert history.Experience().describe() == "never tried"
    several = history.Experience(5, 1, causes=(("slipped", 3), ("no_grasp", 1)))
    assert several.describe() == ("worked 1 of 5 times (slipped 3, no_grasp 1); "
                                  "it keeps failing")
    assert history.Experience(1, 0, causes=(("slipped", 1),)).describe() == \
        "worked 0 of 1 times (slipped 1)"
    assert history.Experience(4, 2).describe() == "worked 2 of 4 times"
    assert history.Experience(5, 2).describe() == "worked 2 of 5 times; it keeps failing"


def test_experience_counts_each_cause_per_action_and_type(
        open_store: StoreOpener, validator: Validator) -> None:
    """Two failed picks of the nut and one of the screw: the causes are counted per action
    and type, 2 and 1, not set or shared."""
    store = open_store()
    try:
        load_scene(store, read_scene_file(SCENES / "experiment1.yaml"), validator)
        cell = FakeCell(store, fails=frozenset({"pick_nut", "pick_screw"}))
        for instruction in ("pick the green nut", "pick the blue screw", "pick the green nut"):
            result = Session(store, validator, NoInput(), executor=cell).run(instruction)
            assert result.steps[0].step.action_individual in ("pick_nut", "pick_screw")
        # a failure no cause was found for: counted as an attempt, with no cause
        Session(store, validator, NoInput(), executor=FakeCell(
            store, fails=frozenset({"pick_screw"}), cause=None)).run("pick the blue screw")
        found = experience(store)
        nut, screw = found[("pick_nut", "Nut")], found[("pick_screw", "Screw")]
        assert (nut.attempts, nut.successes, nut.causes) == (2, 0, (("slipped", 2),))
        assert (screw.attempts, screw.successes, screw.causes) == (2, 0, (("slipped", 1),))
        assert nut.describe() == "worked 0 of 2 times (slipped 2); it keeps failing"
        kept = [s for e in history.episodes(store) for s in e.steps]
        assert [(s.action, s.success, s.cause) for s in kept] == [
            (a, False, "slipped") for a in ("pick_nut", "pick_screw", "pick_nut")] + [
            ("pick_screw", False, None)]
        # another cause: the most frequent first, then by name
        other = FakeCell(store, fails=frozenset({"pick_nut", "pick_screw"}), cause="no_grasp")
        for instruction in ("pick the green nut", "pick the blue screw"):
            Session(store, validator, NoInput(), executor=other).run(instruction)
        found = experience(store)
        assert found[("pick_nut", "Nut")].causes == (("slipped", 2), ("no_grasp", 1))
        assert found[("pick_screw", "Screw")].causes == (("no_grasp", 1), ("slipped", 1))
        result = Session(store, validator, NoInput(), executor=FakeCell(store)).run(
            "put the blue screw in the box")
        assert result.status == "done", result.to_json()
        last = history.episodes(store)[-1]
        assert [(s.action, s.target, s.destination, s.success, s.cause)
                for s in last.steps] == [("place_in_container", "screw_1", "box_1", True, None)]
    finally:
        store.close()


def test_an_object_the_robot_moved_far_is_the_same_individual_with_unseen_kept(
        open_store: StoreOpener, validator: Validator) -> None:
    """With unseen individuals kept, the nut the robot put 10 cm away is seen there as
    nut_1 (moved), not as a new nut with nut_1 kept as unseen."""
    from dataclasses import replace

    store = open_store()
    try:
        load_scene(store, read_scene_file(SCENES / "experiment1.yaml"), validator)
        history.set_settings(store, unseen_seconds=60.0)
        records = []
        for o in store.scene_objects():
            record = o.to_perceived()
            if o.name == "nut_1":
                x, y, z = record.position
                record = replace(record, position=(x, y - 0.10, z))
            records.append(record)
        load_observation(store, SceneSpec(objects=tuple(records)), validator,
                         moved=frozenset({"nut_1"}))
        nuts = [o for o in store.scene_objects() if o.type == "Nut"]
        assert [o.name for o in nuts] == ["nut_1"] and unseen_marks(store) == {}
        assert nuts[0].position[1] == pytest.approx(0.0)
    finally:
        store.close()


def test_use_is_counted_per_word_type_and_action(
        open_store: StoreOpener, validator: Validator) -> None:
    """``history.usage``: how often each word, type and action was used (not only whether),
    counted from instruction episodes alone."""
    store = open_store()
    try:
        load_scene(store, read_scene_file(SCENES / "experiment1.yaml"), validator)
        for instruction in ("pick the green nut", "pick the green nut", "pick the blue screw"):
            Session(store, validator, NoInput(), executor=FakeCell(store)).run(instruction)
        used = history.usage(history.episodes(store))
        assert {k: used[k] for k in ("action|pick_nut", "action|pick_screw", "type|Nut",
                                     "type|Screw", "word|nut", "word|screw")} == {
            "action|pick_nut": 2, "action|pick_screw": 1, "type|Nut": 2, "type|Screw": 1,
            "word|nut": 2, "word|screw": 1}
    finally:
        store.close()


def test_an_unused_word_of_either_kind_is_listed_and_a_forgotten_one_is_not(
        open_store: StoreOpener, validator: Validator) -> None:
    """A learning step with a new type and its word and a new word for a known type, and a
    second step with a word for the nut: every word is unused until said; once the first
    step is forgotten, nothing of it is listed (its words neither)."""
    from semmem.learning.forgetting import forget
    from semmem.memory.changes import Learning, NewClass

    store = open_store()
    try:
        load_scene(store, read_scene_file(SCENES / "experiment1.yaml"), validator)
        learner = Learner(store, validator)
        learner.commit(Learning(
            classes=(NewClass(name="Sprocket", label="sprocket", parent="Part",
                              synonyms=("sprock",)),),
            synonyms=(("Screw", "thingamajig"),)))
        learner.commit(Learning(synonyms=(("Nut", "doohickey"),)))
        assert {(u.term, u.kind) for u in history.unused(store)} == {
            ("Sprocket", "type"), ("sprock", "word for Sprocket"),
            ("thingamajig", "word for Screw"), ("doohickey", "word for Nut")}
        Session(store, validator, NoInput(), executor=FakeCell(store)).run(
            "pick the doohickey")
        assert {(u.term, u.kind) for u in history.unused(store)} == {
            ("Sprocket", "type"), ("sprock", "word for Sprocket"),
            ("thingamajig", "word for Screw")}
        forget(store, validator, "sprocket")
        assert history.unused(store) == []
    finally:
        store.close()


def test_the_oldest_summaries_are_merged_into_one_with_their_counts_added(
        store: KnowledgeStore) -> None:
    """Ten summaries held, one more to come: the two oldest are chosen (no more), read with
    their times, and merged into one whose counts, successes and episodes are the sums,
    from the first start to the last end; the merge requires both (another process that
    merged them first makes it write nothing)."""
    when = dt.datetime(2026, 12, 25, 10, 0, tzinfo=dt.UTC)
    for k in range(history.MAX_SUMMARIES):
        step = history.StepRecord(index=0, action="pick_nut", target="nut_1", type="Nut",
                                  executed=True, success=k % 2 == 0)
        episodes = [history.Episode(id=f"e{k}_{j}", kind="instruction",
                                    time=when + dt.timedelta(minutes=10 * k + j),
                                    cell="default", instruction="pick the nut",
                                    status="done", words=("pick", "nut"), steps=(step,))
                    for j in range(2)]
        for episode in episodes:  # kept, then summarised as a full history would
            assert store.update_history(HistoryChange(add=tuple(episode.triples())))
        assert history._summaries_to_merge(store) == []  # room for one more
        assert store.update_history(history.summary_change(episodes))
    chosen = history._summaries_to_merge(store)
    assert [(m.episodes, m.start, m.until) for m in chosen] == [
        (2, when, when + dt.timedelta(minutes=1)),
        (2, when + dt.timedelta(minutes=10), when + dt.timedelta(minutes=11))]
    assert sorted(m.counts for m in chosen)[0] == (
        ("action|pick_nut", 2, 0), ("episodes|instruction|done", 2, 0),
        ("experience|pick_nut|Nut", 2, 0), ("type|Nut", 2, 0), ("word|nut", 2, 0),
        ("word|pick", 2, 0))
    change = history.merge_change(chosen)
    assert set(change.require) == {m.node for m in chosen}
    assert {m.node for m in chosen} <= set(change.drop)
    values: dict[str, object] = {}
    counted: dict[object, dict[str, object]] = {}
    for subject, prop, value in change.add:
        name = getattr(prop, "local", str(prop))
        if name in ("countKey", "count", "successes"):
            counted.setdefault(subject, {})[name] = value
        else:
            values[name] = value
    assert (values["summarisedEpisodes"], values["fromTime"], values["untilTime"]) == (
        4, when, when + dt.timedelta(minutes=11))
    experience = next(d for d in counted.values()
                      if d["countKey"] == "experience|pick_nut|Nut")
    assert (experience["count"], experience["successes"]) == (4, 2)
    assert store.update_history(change)
    assert not store.update_history(history.merge_change(chosen))  # merged already
    # the merged summary is the newest node but the oldest summary: it is merged first
    late = history.Episode(id="late", kind="instruction", time=when + dt.timedelta(hours=5),
                           cell="default", instruction="pick the nut", status="done")
    assert store.update_history(HistoryChange(add=tuple(late.triples())))
    assert store.update_history(history.summary_change([late]))
    assert [(m.episodes, m.start) for m in history._summaries_to_merge(store)] == [
        (4, when), (2, when + dt.timedelta(minutes=20))]


def test_learning_and_forgetting_episodes_print_as_documented(
        open_store: StoreOpener, validator: Validator) -> None:
    """``semmem history --json`` (docs/interfaces.md): a learning step with its facts, terms,
    source and the forgetting that undid it; the forgetting with what it undid; an
    instruction with neither."""
    from semmem.learning.forgetting import forget

    store = open_store()
    try:
        load_scene(store, read_scene_file(SCENES / "experiment1.yaml"), validator)
        _learn_gizmo(store, validator)
        forget(store, validator, "gizmo")
        printed = {e["kind"]: e for e in (x.to_json() for x in history.episodes(store))}
        learning, forgetting = printed["learning"], printed["forgetting"]
        assert set(learning) == {"id", "kind", "time", "cell", "facts", "terms", "undone_by",
                                 "source"}
        assert (learning["facts"], learning["source"], learning["undone_by"]) == (
            ["'gizmo' now means Nut"], "dialogue", forgetting["id"])
        assert set(forgetting) == {"id", "kind", "time", "cell", "facts", "terms", "undoes"}
        assert (forgetting["facts"], forgetting["undoes"]) == (
            ["'gizmo' no longer means Nut"], [learning["id"]])
        assert "undone_by" not in printed["instruction"] and printed["instruction"][
            "instruction"] == "pick the gizmo"
        assert learning["cell"] == "default" and dt.datetime.fromisoformat(learning["time"])
    finally:
        store.close()
