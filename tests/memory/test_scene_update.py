"""Scene updates whose cost follows the change: the frame planner decides what matching every
record against every individual decides, the snapshot kept in place is what a fresh read
gives, and a store writes (and validates) only the difference."""

from __future__ import annotations

import copy
import tempfile
from collections.abc import Callable
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from semmem.errors import SceneConflictError, ValidationError
from semmem.memory.changes import SceneChange
from semmem.memory.embedded import EmbeddedStore
from semmem.memory.scene_update import load_scene, plan_on_snapshot
from semmem.memory.snapshot import SceneSnapshot
from semmem.memory.store import KnowledgeStore
from semmem.memory.terms import local_name
from semmem.memory.validation import Validator
from semmem.records import PerceivedObject, SceneSpec
from tests.conftest import SKILLS, StoreOpener
from tests.memory.pairwise import pairwise_plan

KEY = "test-key"
TYPES = ["Nut", "Screw", None]
COLOURS = ["green", "red", None]


def decisions(change: SceneChange) -> tuple[Any, ...]:
    return (change.add, change.update, change.remove, dict(change.counters),
            dict(change.robots))


def fresh_state(store: KnowledgeStore) -> tuple[Any, ...]:
    """What the store holds, read now (not from its snapshot)."""
    counters = {local_name(t): int(n) for t, n in store.select("scene_counters",
                                                                [store.scene_node])}
    return store.read_scene_objects(), counters, store._read_robots()


def held_state(store: KnowledgeStore) -> tuple[Any, ...]:
    snap = store.scene()
    return snap.sorted_objects(), snap.counters, snap.robots


# ---------------------------------------------------------------------- random frames
def random_record(rng: np.random.Generator) -> PerceivedObject:
    # positions on a 1 cm lattice in a 8 x 8 cm square: many within 3 cm, ties, duplicates
    # (in centimetres exactly, which every server answers as written: Virtuoso answers six
    # significant digits, and the planner then sees what a fresh read sees)
    x, y = (round(0.40 + 0.01 * int(rng.integers(0, 8)), 2),
            round(-0.04 + 0.01 * int(rng.integers(0, 8)), 2))
    return PerceivedObject(position=(x, y, 0.005), type=TYPES[int(rng.integers(0, 3))],
                           color=COLOURS[int(rng.integers(0, 3))])


def next_frame(frame: SceneSpec, rng: np.random.Generator) -> SceneSpec:
    """Another frame of the cell: most records again (new objects, equal), some moved,
    recoloured, unrecognised, dropped, doubled, and new ones."""
    out = []
    for r in frame.objects:
        roll = rng.random()
        if roll < 0.55:
            out.append(copy.copy(r))
        elif roll < 0.70:
            dx, dy = (0.01 * int(v) for v in rng.integers(-3, 4, size=2))
            out.append(replace(r, position=(round(r.position[0] + dx, 2),
                                            round(r.position[1] + dy, 2), r.position[2])))
        elif roll < 0.78:
            out.append(replace(r, color=COLOURS[int(rng.integers(0, 3))]))
        elif roll < 0.84:
            out.append(replace(r, type=None))
        elif roll < 0.90:
            out += [copy.copy(r), copy.copy(r)]
        # else: not seen any more
    out += [random_record(rng) for _ in range(int(rng.integers(0, 3)))]
    order = rng.permutation(len(out))
    return SceneSpec(objects=tuple(out[i] for i in order), origin="frame")


def frames(seed: int, count: int, size: int) -> list[SceneSpec]:
    rng = np.random.default_rng(seed)
    frame = SceneSpec(objects=tuple(random_record(rng) for _ in range(size)), origin="frame")
    out = [frame]
    for _ in range(count - 1):
        out.append(next_frame(out[-1], rng))
    return out


@settings(max_examples=120, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])  # read only
@given(st.integers(0, 2**32 - 1), st.integers(1, 14))
def test_the_frame_planner_decides_what_pairwise_matching_decides(
        store: EmbeddedStore, seed: int, size: int) -> None:
    vocab = store.vocabulary()
    rng = np.random.default_rng(seed + 1)
    snapshot = SceneSnapshot(0)
    for frame in frames(seed, 5, size):
        names = sorted(snapshot.objects)
        moved = frozenset(n for n in names if rng.random() < 0.2)
        expected = pairwise_plan(frame, snapshot.sorted_objects(), snapshot.counters,
                                 snapshot.robots, vocab, moved=moved)
        got = plan_on_snapshot(frame, snapshot, vocab, key=KEY, moved=moved)
        assert decisions(got) == decisions(expected)
        snapshot.apply(got, vocab)


def test_a_frame_planned_on_a_store_is_the_pairwise_plan_and_the_snapshot_a_fresh_read(
        open_store: StoreOpener, validator: Validator) -> None:
    store = open_store()
    vocab = store.vocabulary()
    rng = np.random.default_rng(7)
    load_scene(store, frames(3, 1, 10)[0], validator)
    held = store.scene()
    for frame in frames(3, 12, 10)[1:]:
        objects, counters, robots = fresh_state(store)
        moved = frozenset(o.name for o in objects if rng.random() < 0.2)
        expected = pairwise_plan(frame, objects, counters, robots, vocab, moved=moved)
        got = load_scene(store, frame, validator, moved=moved)
        assert decisions(got) == decisions(expected)
        assert store.scene() is held  # kept in place, never read again
        assert held_state(store) == fresh_state(store)
        assert [o.types for o in held.sorted_objects()] == [
            o.types for o in store.read_scene_objects()]
    store.close()


@pytest.mark.parametrize("planned", [True, False], ids=["planned", "unplanned"])
def test_changes_of_every_kind_keep_the_snapshot_equal_to_a_fresh_read(
        open_store: StoreOpener, validator: Validator, planned: bool) -> None:
    """Planned on the snapshot's revision, a store writes only what differs from it;
    unplanned (no basis), it writes the objects whole."""
    store = open_store()
    load_scene(store, frames(11, 1, 8)[0], validator)
    held = store.scene()
    first, second, third = held.sorted_objects()[:3]
    changes = [
        # several objects in one change: one re-typed, one only moved
        SceneChange(update=(replace(second, type="Clip", color="blue"),
                            replace(third, position=(0.45, 0.0, 0.0), label="moved"))),
        SceneChange(update=(replace(first, type="Clip", color="blue", dimensions=(0.01,) * 3,
                                    orientation=(0, 0, 1), confidence=0.5, label="a clip"),)),
        SceneChange(update=(replace(first, type="Clip", dimensions=None, label=None,
                                    confidence=None),)),
        SceneChange(update=(replace(first, type="Clip", dimensions=(0.02, 0.01, 0.005),
                                    position=(0.5, 0.1, 0.0), label="x", size="big"),)),
        # numbers of full precision (a server may answer with fewer digits: as read, then)
        SceneChange(update=(replace(first, type="Clip", position=(1 / 3, 0.1 + 0.2, 0.005),
                                    orientation=(0.0, 0.0, 2 / 3), confidence=1 / 7),)),
        SceneChange(last_referents=(first.name,)),
        SceneChange(remove=(first.name,)),
        SceneChange(add=(replace(first, name="washer_9", type="Washer", color=None),),
                    counters={"Washer": 9}),
        SceneChange(clear=True),
        SceneChange(add=(replace(first, name="nut_1", type="Nut"),), counters={"Nut": 1},
                    robots={"yumi_1": "YuMi"}),
    ]
    for change in changes:
        store.apply_scene_change(replace(change, basis=held.version) if planned else change)
        assert store.scene() is held
        assert held_state(store) == fresh_state(store)
    store.close()


def test_a_change_by_another_process_is_read_afresh(open_store: StoreOpener,
                                                   validator: Validator) -> None:
    a, b = open_store(), open_store()
    scenes = frames(5, 4, 10)
    load_scene(a, scenes[0], validator)
    load_scene(b, scenes[1], validator)
    objects, counters, robots = fresh_state(a)
    expected = pairwise_plan(scenes[2], objects, counters, robots, a.vocabulary())
    assert decisions(load_scene(a, scenes[2], validator)) == decisions(expected)
    assert held_state(a) == fresh_state(a)
    assert held_state(b) == held_state(a)  # b notices a's change at its next read
    a.close()
    b.close()


def test_a_change_planned_on_a_revision_gone_by_is_refused_with_a_snapshot_held(
        open_store: StoreOpener, validator: Validator) -> None:
    a, b = open_store(), open_store()
    scene = frames(8, 1, 6)[0]
    load_scene(a, scene, validator)
    stale = a.scene().version
    b.apply_scene_change(SceneChange(remove=(a.scene_objects()[0].name,)))
    with pytest.raises(SceneConflictError):
        a.apply_scene_change(SceneChange(remove=(a.scene_objects()[-1].name,), basis=stale))
    assert held_state(a) == fresh_state(a) == fresh_state(b)
    a.close()
    b.close()


# ---------------------------------------------------------------------- only the difference
class CountingValidator(Validator):
    """A validator that keeps which records it was asked about."""

    def __init__(self, shapes: Path) -> None:
        super().__init__(shapes)
        self.asked: list[list[int]] = []

    def check_records(self, records: Any, vocab: Any, origin: str = "scene",
                      indices: Any = None) -> Any:
        self.asked.append(list(indices if indices is not None else range(len(records))))
        return super().check_records(records, vocab, origin, indices)


def table(n: int) -> SceneSpec:
    return SceneSpec(objects=tuple(
        PerceivedObject(position=(0.25 + 0.04 * (i % 10), -0.3 + 0.04 * (i // 10), 0.005),
                        type=["Nut", "Screw", "Clip"][i % 3], color="green")
        for i in range(n)), origin="table.yaml")


def test_only_the_records_that_changed_are_validated(
        open_store: StoreOpener, validator: Validator) -> None:
    store = open_store()
    counting = CountingValidator(validator.shapes_path)
    scene = table(30)
    load_scene(store, scene, counting)
    again = [copy.copy(r) for r in scene.objects]
    again[4] = replace(again[4], position=(0.41, 0.0, 0.005))
    again[17] = replace(again[17], color="red")
    load_scene(store, replace(scene, objects=tuple(again)), counting)
    assert counting.asked == [list(range(30)), [4, 17]]
    before = fresh_state(store)
    again[22] = replace(again[22], color="purpel")
    with pytest.raises(ValidationError, match=r"record 23 \(objects\[22\]\).*'purple'"):
        load_scene(store, replace(scene, objects=tuple(again)), counting)
    assert counting.asked[-1] == [22]
    assert fresh_state(store) == before == held_state(store)
    store.close()


def test_an_update_writes_one_request_of_the_difference(server: Any) -> None:
    from semmem.memory.remote import RemoteStore

    validator = Validator(Path(__file__).parents[2] / "ontology" / "shapes.ttl")
    store = RemoteStore(server.query_url, update_url=server.update_url, cell="difference",
                        skill_names=SKILLS)
    scene = table(60)
    load_scene(store, scene, validator)
    sent: list[str] = []
    run_update: Callable[[str], None] = store._run_update
    store._run_update = lambda text: (sent.append(text), run_update(text))[1]  # type: ignore
    again = [copy.copy(r) for r in scene.objects]
    x, y, z = again[10].position
    again[10] = replace(again[10], position=(x + 0.01, y, z))
    change = load_scene(store, replace(scene, objects=tuple(again)), validator)
    assert len(change.update) == 1 and not change.add and not change.remove
    assert len(sent) == 1
    names = {o.name for o in store.scene_objects()}
    moved = change.update[0].name
    assert f"sc:{moved}_pose sm:x " in sent[0]  # what changed, and nothing else
    assert f"sc:{moved}_pose sm:y " not in sent[0] and f"sc:{moved} " not in sent[0]
    assert not any(f"sc:{n}" in sent[0] for n in names - {moved})
    assert len(sent[0]) < 3000
    assert held_state(store) == fresh_state(store)
    store.close()


def test_a_memory_reopened_recognises_nothing_and_plans_the_same(
        validator: Validator) -> None:
    with tempfile.TemporaryDirectory() as folder:
        memory = Path(folder) / "m.sqlite3"
        scenes = frames(21, 3, 12)
        with EmbeddedStore(memory, skill_names=SKILLS) as first:
            load_scene(first, scenes[0], validator)
            kept = load_scene(first, scenes[1], validator)
        with EmbeddedStore(memory, skill_names=SKILLS) as second:
            objects, counters, robots = fresh_state(second)
            expected = pairwise_plan(scenes[2], objects, counters, robots,
                                     second.vocabulary())
            assert decisions(load_scene(second, scenes[2], validator)) == decisions(expected)
        assert kept.seen is not None


AT = (0.3605, -0.0295, 0.0305)  # 0.5 mm from the index's cell boundaries 0.36, -0.03, 0.03


@pytest.mark.parametrize(("at", "step"), [
    (AT, (0.002, 0, 0)), (AT, (-0.002, 0, 0)), (AT, (0, 0.002, 0)), (AT, (0, -0.002, 0)),
    (AT, (0, 0, 0.002)), (AT, (0, 0, -0.002)), (AT, (0.02, -0.02, 0.002)),
    ((0.3605, -0.0295, -0.0005), (0, 0, -0.001)), ((-0.0005, -0.0295, 0.0305), (-0.001, 0, 0))],
    ids=["x+", "x-", "y+", "y-", "z+", "z-", "diagonal", "below the table top",
         "behind the robot's base"])
def test_an_object_seen_again_across_a_cell_of_the_index_is_the_same_individual(
        store: EmbeddedStore, validator: Validator, at: tuple[float, float, float],
        step: tuple[float, float, float]) -> None:
    """The spatial index's cells are 3 cm: a screw seen again 2 mm away, across a cell's
    boundary in one axis, either way (or 2.8 cm away, in all three), or in a cell below
    z = 0, is the same individual."""
    again = tuple(a + s for a, s in zip(at, step, strict=True))

    def frame(position: tuple[float, ...]) -> SceneSpec:
        return SceneSpec(objects=(PerceivedObject(position=position, type="Screw"),
                                  PerceivedObject(position=(0.30, 0.10, 0.005), type="Nut")))

    load_scene(store, frame(at), validator)
    change = load_scene(store, frame(again), validator)
    assert (change.add, change.remove) == ((), ())
    (screw,) = [o for o in store.scene_objects() if o.type == "Screw"]
    assert screw.name == "screw_1" and screw.position == pytest.approx(again)


def test_a_name_or_number_another_process_gave_meanwhile_is_refused(
        open_store: StoreOpener, validator: Validator) -> None:
    """Two processes add an object of the same name and counter number without a basis
    (planned on no revision): the second is refused whole (the embedded store names what
    was taken)."""
    a, b = open_store(), open_store()
    try:
        load_scene(a, frames(8, 1, 3)[0], validator)
        first = a.scene_objects()[0]
        new = replace(first, name="washer_9", type="Washer", color=None,
                      position=(0.55, 0.2, 0.005))
        a.apply_scene_change(SceneChange(add=(new,), counters={"Washer": 9}))
        before = fresh_state(b)
        with pytest.raises(SceneConflictError) as info:
            b.apply_scene_change(SceneChange(add=(replace(new, position=(0.5, 0.25, 0.005)),),
                                             counters={"Washer": 9}))
        assert "changed by another process while this change was planned" in str(info.value)
        if isinstance(b, EmbeddedStore):  # a server's guard says only that one was taken
            assert "(washer_9, number 9 of Washer taken)" in str(info.value)
        assert fresh_state(b) == before
    finally:
        a.close()
        b.close()
