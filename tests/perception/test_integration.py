"""Perception of the real simulated cell, and its records passing memory's SHACL shapes."""

from __future__ import annotations

import pytest

from semmem.memory.embedded import EmbeddedStore
from semmem.memory.scene_update import load_scene
from semmem.memory.validation import Validator
from semmem.perception.pipeline import Perceiver
from semmem.records import SceneSpec
from semmem.sim.cell import SimCell
from semmem.sim.scenes import demo_scene, random_scene

pytestmark = pytest.mark.slow


def test_the_demo_cell_is_perceived_as_the_papers_table(perceiver: Perceiver) -> None:
    with SimCell.from_scene(demo_scene()) as cell:
        records = perceiver.perceive_cell(cell)
        truth = cell.observe_ground_truth()
    got = sorted((r.type, r.color) for r in records)
    assert got == sorted((t.type, t.color) for t in truth)
    for t in truth:
        r = next(r for r in records if r.type == t.type)
        assert abs(r.position[0] - t.position[0]) < 0.004
        assert abs(r.position[1] - t.position[1]) < 0.004


def test_a_random_cell_is_perceived_without_the_robot_or_the_output_bin(
        perceiver: Perceiver) -> None:
    import numpy as np

    spec = random_scene(np.random.default_rng(11), 6)
    with SimCell.from_scene(spec, seed=11) as cell:
        records = perceiver.perceive_cell(cell)
        truth = cell.observe_ground_truth()
    assert len(records) == len(truth)
    assert sorted(str(r.type) for r in records) == sorted(str(t.type) for t in truth)


def test_perceived_records_pass_the_shapes_and_reach_the_scene_graph(
        perceiver: Perceiver, store: EmbeddedStore, validator: Validator) -> None:
    with SimCell.from_scene(demo_scene()) as cell:
        records = perceiver.perceive_cell(cell)
    spec = SceneSpec(objects=tuple(records), robot="YuMi", origin="perception")
    assert validator.check_records(spec.objects, store.vocabulary()) == []
    load_scene(store, spec, validator)
    names = {o.type for o in store.scene_objects()}
    assert {"Nut", "Screw", "Box"} <= names
