"""The paper's add-object procedure and identity keeping across scene loads."""

from __future__ import annotations

import math

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from semmem.errors import ValidationError
from semmem.memory.add_object import Namer, add_object, resolve_record
from semmem.memory.changes import SceneChange
from semmem.memory.embedded import EmbeddedStore
from semmem.memory.scene_update import load_scene, plan_scene_load
from semmem.memory.validation import Validator
from semmem.records import PerceivedObject, SceneSpec


def spec(*records: PerceivedObject) -> SceneSpec:
    return SceneSpec(objects=tuple(records), origin="test")


def test_add_object_names_types_and_copies_the_has_structure(store: EmbeddedStore) -> None:
    vocab = store.vocabulary()
    namer = Namer(vocab, {})
    nut = add_object(PerceivedObject(position=(0.4, 0.0, 0.003), type="hex nut", color="Grey",
                                     dimensions=(0.015, 0.013, 0.0065)), vocab, namer)
    assert nut.name == "nut_1"
    assert nut.type == "Nut"            # type lookup through a synonym
    assert nut.color == "gray"          # colour synonym normalised
    assert nut.shape == "hexagonal"     # copied from the type's hasValue restriction
    assert nut.size == "small"          # derived from the dimensions and the size bounds
    unknown = add_object(PerceivedObject(position=(0.3, 0.1, 0.01)), vocab, namer)
    assert unknown.name == "new_obj_1" and unknown.type == "NewObject"
    assert add_object(PerceivedObject(position=(0.3, 0.2, 0.003), type="Nut"), vocab,
                      namer).name == "nut_2"


def test_a_record_that_contradicts_its_type_is_refused(store: EmbeddedStore) -> None:
    with pytest.raises(ValidationError, match="a Nut is hexagonal"):
        resolve_record(PerceivedObject(position=(0.4, 0, 0), type="Nut", shape="cylindrical"),
                       store.vocabulary())


def test_identity_is_kept_and_numbers_never_reused(store: EmbeddedStore,
                                                   validator: Validator) -> None:
    load_scene(store, spec(PerceivedObject(position=(0.40, 0.00, 0.003), type="Nut", color="green"),
                           PerceivedObject(position=(0.30, 0.10, 0.003), type="Nut", color="red"),
                           PerceivedObject(position=(0.35, -0.1, 0.005), type="Screw")), validator)
    assert [o.name for o in store.scene_objects()] == ["nut_1", "nut_2", "screw_1"]
    # the green nut moved 1 cm, the red nut is gone, a new nut appeared
    load_scene(store, spec(PerceivedObject(position=(0.41, 0.00, 0.003), type="Nut", color="green"),
                           PerceivedObject(position=(0.20, -0.2, 0.003), type="Nut", color="blue"),
                           PerceivedObject(position=(0.35, -0.1, 0.005), type="Screw")), validator)
    objects = {o.name: o for o in store.scene_objects()}
    assert sorted(objects) == ["nut_1", "nut_3", "screw_1"]   # nut_2 is not reused
    assert objects["nut_1"].position == (0.41, 0.0, 0.003)
    assert objects["nut_3"].color == "blue"
    assert store.counters()["Nut"] == 3
    assert store.robots() == {"yumi_1": "YuMi"}


def test_an_unrecognised_record_keeps_what_memory_learned(store: EmbeddedStore,
                                                          validator: Validator) -> None:
    load_scene(store, spec(PerceivedObject(position=(0.3, 0.1, 0.01), color="orange")), validator)
    vocab = store.vocabulary()
    change = plan_scene_load(spec(PerceivedObject(position=(0.305, 0.1, 0.01))),
                             store.scene_objects(), store.counters(), store.robots(), vocab)
    assert change.add == () and change.remove == ()
    assert [o.name for o in change.update] == ["new_obj_1"]
    assert change.update[0].color == "orange"  # perception said less; memory keeps what it knew


@settings(max_examples=25, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])  # store is read only
@given(st.lists(st.tuples(st.sampled_from(["Nut", "Screw", "Clip", None]),
                          st.floats(0.2, 0.6), st.floats(-0.3, 0.3)), min_size=0, max_size=12))
def test_naming_is_unique_and_counts_per_type(store: EmbeddedStore,
                                              records: list[tuple[str | None, float, float]]
                                              ) -> None:
    vocab = store.vocabulary()
    namer = Namer(vocab, {})
    names = [add_object(PerceivedObject(position=(x, y, 0.005), type=t), vocab, namer).name
             for t, x, y in records]
    assert len(set(names)) == len(names)
    for t in ("Nut", "Screw", "Clip", None):
        prefix = {"Nut": "nut", "Screw": "screw", "Clip": "clip", None: "new_obj"}[t]
        mine = [n for n in names if n.rsplit("_", 1)[0] == prefix]
        assert sorted(int(n.rsplit("_", 1)[1]) for n in mine) == list(range(1, len(mine) + 1))


@settings(max_examples=15, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])  # cleared per example
@given(st.lists(st.tuples(st.floats(0.2, 0.6), st.floats(-0.3, 0.3)), min_size=1, max_size=8,
                unique_by=lambda p: (round(p[0], 1), round(p[1], 1))))
def test_loading_the_same_scene_twice_changes_no_name(store: EmbeddedStore,
                                                      validator: Validator,
                                                      points: list[tuple[float, float]]) -> None:
    points = [p for i, p in enumerate(points)
              if all(math.dist(p, q) > 0.07 for q in points[:i])]
    scene = spec(*(PerceivedObject(position=(x, y, 0.003), type="Nut") for x, y in points))
    store.apply_scene_change(SceneChange(clear=True))
    load_scene(store, scene, validator)
    first = [o.name for o in store.scene_objects()]
    change = load_scene(store, scene, validator)
    assert [o.name for o in store.scene_objects()] == first
    assert change.add == () and change.remove == ()


def test_an_object_the_robot_moved_keeps_its_name(store: EmbeddedStore,
                                                  validator: Validator) -> None:
    load_scene(store, spec(PerceivedObject(position=(0.40, 0.00, 0.003), type="Nut"),
                           PerceivedObject(position=(0.30, 0.20, 0.003), type="Nut")), validator)
    moved_away = spec(PerceivedObject(position=(0.40, 0.12, 0.003), type="Nut"),
                      PerceivedObject(position=(0.30, 0.20, 0.003), type="Nut"))
    plain = plan_scene_load(moved_away, store.scene_objects(), store.counters(), store.robots(),
                            store.vocabulary())
    assert [o.name for o in plain.add] == ["nut_3"] and plain.remove == ("nut_1",)
    load_scene(store, moved_away, validator, moved=frozenset({"nut_1"}))
    assert {o.name: o.position[1] for o in store.scene_objects()} == {"nut_1": 0.12,
                                                                      "nut_2": 0.20}


def test_a_contradiction_names_the_record_and_its_file(store: EmbeddedStore) -> None:
    vocab = store.vocabulary()
    wrong = PerceivedObject(position=(0.4, 0, 0), type="Nut", shape="cylindrical")
    with pytest.raises(ValidationError) as caught:
        add_object(wrong, vocab, Namer(vocab, {}), 2, "cell.yaml")
    assert str(caught.value).splitlines()[0] == (
        "cell.yaml: record 3 (objects[2]) contradicts the ontology")
    assert caught.value.problems == [  # type: ignore[attr-defined]
        "cell.yaml: record 3 (objects[2]), field 'shape': a Nut is hexagonal in the ontology, "
        "the record says cylindrical"]
    with pytest.raises(ValidationError, match=r"^scene: record 1 \(objects\[0\]\) contradicts"):
        add_object(wrong, vocab, Namer(vocab, {}))
