"""Identity across scene loads at its boundaries: the 3 cm match distance on both sides, which
pair wins when several could, what an unrecognised record keeps, and what the robot moved."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

from semmem.memory.embedded import EmbeddedStore
from semmem.memory.scene_update import MATCH_DISTANCE, plan_scene_load
from semmem.memory.vocabulary import Vocabulary
from semmem.records import PerceivedObject, SceneObject, SceneSpec
from tests.conftest import SKILLS


@pytest.fixture(scope="module")
def vocab(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Vocabulary]:
    store = EmbeddedStore(Path(tmp_path_factory.mktemp("identity")) / "m.sqlite3",
                          skill_names=SKILLS)
    yield store.vocabulary()
    store.close()


def held(name: str, type_name: str, x: float, y: float = 0.0, **values: str) -> SceneObject:
    """An individual the scene graph holds now."""
    return SceneObject(name=name, type=type_name, position=(x, y, 0.003), **values)


def seen(type_name: str | None, x: float, y: float = 0.0, **values: str) -> PerceivedObject:
    """A perceived record."""
    return PerceivedObject(position=(x, y, 0.003), type=type_name, **values)


def plan(vocab: Vocabulary, records: list[PerceivedObject], existing: list[SceneObject],
         **kwargs: object):
    counters = {"Nut": 5, "Screw": 5, "NewObject": 5}
    return plan_scene_load(SceneSpec(objects=tuple(records), origin="test"), existing, counters,
                           {"yumi_1": "YuMi"}, vocab, **kwargs)  # type: ignore[arg-type]


def test_the_match_distance_is_three_centimetres() -> None:
    assert MATCH_DISTANCE == 0.03


@pytest.mark.parametrize("offset", [0.0, 0.01, 0.029])
def test_a_record_within_3_cm_keeps_the_individual(vocab: Vocabulary, offset: float) -> None:
    change = plan(vocab, [seen("Nut", 0.40 + offset)],
                  [held("nut_1", "Nut", 0.40, shape="hexagonal")])
    assert change.add == () and change.remove == ()
    assert [(o.name, o.position[0]) for o in change.update] == (
        [] if offset == 0 else [("nut_1", 0.40 + offset)])


@pytest.mark.parametrize("offset", [0.031, 0.045, 0.059, 0.07])
def test_a_record_beyond_3_cm_is_a_new_individual(vocab: Vocabulary, offset: float) -> None:
    change = plan(vocab, [seen("Nut", 0.40, offset)], [held("nut_1", "Nut", 0.40)])
    assert [o.name for o in change.add] == ["nut_6"]
    assert change.remove == ("nut_1",)
    assert change.counters == {"Nut": 6}


def test_a_record_exactly_at_the_match_distance_is_the_same_object(vocab: Vocabulary) -> None:
    change = plan(vocab, [seen("Nut", 0.5)], [held("nut_1", "Nut", 0.0)], match_distance=0.5)
    assert change.add == () and [o.name for o in change.update] == ["nut_1"]


def test_a_record_of_another_known_type_is_never_the_same_object(vocab: Vocabulary) -> None:
    change = plan(vocab, [seen("Screw", 0.401)], [held("nut_1", "Nut", 0.40)])
    assert [o.name for o in change.add] == ["screw_6"] and change.remove == ("nut_1",)


def test_the_nearest_record_keeps_the_name_and_the_other_is_new(vocab: Vocabulary) -> None:
    change = plan(vocab, [seen("Nut", 0.42, color="red"), seen("Nut", 0.405, color="green")],
                  [held("nut_1", "Nut", 0.40, color="green")])
    assert [(o.name, o.color, o.position[0]) for o in change.update] == [
        ("nut_1", "green", 0.405)]
    assert [(o.name, o.color) for o in change.add] == [("nut_6", "red")]


def test_a_record_of_the_same_type_is_preferred_to_a_nearer_unknown(vocab: Vocabulary) -> None:
    """An unrecognised record could be nut_1 too, and lies nearer; the nut record wins."""
    change = plan(vocab, [seen(None, 0.401), seen("Nut", 0.41)], [held("nut_1", "Nut", 0.40)])
    assert [(o.name, o.type) for o in change.update] == [("nut_1", "Nut")]
    assert [(o.name, o.type) for o in change.add] == [("new_obj_6", "NewObject")]


def test_an_unknown_individual_takes_the_type_perception_now_recognises(
        vocab: Vocabulary) -> None:
    change = plan(vocab, [seen("Nut", 0.41, color="green")],
                  [held("new_obj_1", "NewObject", 0.40, color="green")])
    assert change.add == () and change.remove == ()
    assert [(o.name, o.type, o.shape) for o in change.update] == [
        ("new_obj_1", "Nut", "hexagonal")]


def test_an_unrecognised_record_keeps_the_learned_type_and_known_values(
        vocab: Vocabulary) -> None:
    change = plan(vocab, [seen(None, 0.41, color="red")],
                  [held("washer_1", "Washer", 0.40, color="gray", size="small", shape="ring")])
    (kept,) = change.update
    assert (kept.name, kept.type, kept.color, kept.size, kept.shape) == (
        "washer_1", "Washer", "red", "small", "ring")  # what perception says wins, else memory


def test_a_moved_object_is_followed_to_the_nearest_record_of_its_type(vocab: Vocabulary) -> None:
    existing = [held("nut_1", "Nut", 0.40), held("screw_1", "Screw", 0.30, 0.2)]
    records = [seen("Screw", 0.20, 0.1), seen("Nut", 0.30, -0.2), seen("Nut", 0.25, 0.0)]
    change = plan(vocab, records, existing, moved=frozenset({"nut_1"}))
    assert {o.name: o.position[:2] for o in change.update} == {"nut_1": (0.25, 0.0)}
    assert sorted(o.name for o in change.add) == ["nut_6", "screw_6"]
    assert change.remove == ("screw_1",)  # not moved by the robot: only within 3 cm


def test_a_moved_object_seen_unrecognised_keeps_its_name_and_type(vocab: Vocabulary) -> None:
    change = plan(vocab, [seen(None, 0.20, 0.1)], [held("nut_1", "Nut", 0.40)],
                  moved=frozenset({"nut_1"}))
    assert [(o.name, o.type) for o in change.update] == [("nut_1", "Nut")]
    assert change.add == () and change.remove == ()


def test_unseen_individuals_are_kept_when_asked(vocab: Vocabulary) -> None:
    change = plan(vocab, [], [held("nut_1", "Nut", 0.40)], keep_unseen=True)
    assert change.remove == () and change.add == ()
    assert plan(vocab, [], [held("nut_1", "Nut", 0.40)]).remove == ("nut_1",)
