"""The whole pipeline on seeded synthetic tables: types, poses, colours, unknown objects."""

from __future__ import annotations

import math

import numpy as np
import pytest

from semmem.perception.knowledge import PerceptionKnowledge
from semmem.perception.noise import CameraNoise
from semmem.perception.pipeline import Perceiver
from semmem.perception.scoring import Tally, pair, tally
from semmem.perception.synthetic import random_layout, spawn_layout, truth_records
from semmem.sim.parts import PART_TYPES

pytestmark = pytest.mark.slow


def _run(perceiver: Perceiver, knowledge: PerceptionKnowledge, client: int, seed: int,
         scenes: int, noise: CameraNoise | None = None) -> tuple[dict[str, Tally], int]:
    import pybullet as p

    rng = np.random.default_rng(seed)
    tallies: dict[str, Tally] = {}
    false_detections = 0
    for _ in range(scenes):
        p.resetSimulation(physicsClientId=client)
        layout = random_layout(rng, knowledge.colors, 6, PART_TYPES, 2)
        spawn_layout(client, layout)
        light = noise.light_direction(rng) if noise else None
        frame = perceiver.camera.render(client, light_direction=light)
        if noise is not None:
            frame = noise.apply(frame, rng)
        pairs, extra = pair(truth_records(layout), perceiver.perceive_frame(frame))
        tally(pairs, tallies)
        false_detections += len(extra)
    return tallies, false_detections


def test_clean_tables_are_perceived_within_the_targets(
        perceiver: Perceiver, knowledge: PerceptionKnowledge, client: int) -> None:
    tallies, false_detections = _run(perceiver, knowledge, client, seed=7, scenes=6)
    assert false_detections == 0
    known = [t for k, t in tallies.items() if k != "unknown"]
    count = sum(t.count for t in known)
    assert sum(t.type_ok for t in known) / count >= 0.95
    assert sum(t.colour_ok for t in tallies.values()) / sum(t.count for t in tallies.values()) \
        >= 0.95
    position = [e for t in known for e in t.position_mm]
    assert float(np.median(position)) <= 3.0
    yaw = [e for t in known for e in t.yaw_deg]
    assert float(np.median(yaw)) <= 5.0
    unknown = tallies["unknown"]
    assert unknown.type_ok / unknown.count >= 0.9


def test_noisy_tables_keep_their_types(perceiver: Perceiver, knowledge: PerceptionKnowledge,
                                       client: int) -> None:
    tallies, _ = _run(perceiver, knowledge, client, seed=8, scenes=4, noise=CameraNoise())
    known = [t for k, t in tallies.items() if k != "unknown"]
    assert sum(t.type_ok for t in known) / sum(t.count for t in known) >= 0.9


def test_records_are_perception_records_in_ontology_terms(
        perceiver: Perceiver, knowledge: PerceptionKnowledge, client: int) -> None:
    rng = np.random.default_rng(3)
    layout = random_layout(rng, knowledge.colors, 5, PART_TYPES, 1)
    spawn_layout(client, layout)
    records = perceiver.perceive_frame(perceiver.camera.render(client))
    assert len(records) == len(layout)
    for r in records:
        assert r.source == "perception"
        assert r.type is None or r.type in knowledge.part_types
        assert r.color in knowledge.colors
        assert r.size in ("small", "big")
        assert r.dimensions is not None and all(d > 0 for d in r.dimensions)
        assert r.orientation[:2] == (0.0, 0.0)
        assert -math.pi <= r.orientation[2] <= math.pi
        assert r.confidence is not None and 0.0 < r.confidence <= 1.0
        assert r.position[2] > 0.0


def test_an_empty_table_gives_no_objects(perceiver: Perceiver, client: int) -> None:
    from semmem.sim.parts import spawn_table

    spawn_table(client)
    assert perceiver.perceive_frame(perceiver.camera.render(client)) == []


def test_regression_a_clip_is_not_turned_half_around(perceiver: Perceiver, client: int) -> None:
    """A clip's closed end is a few points of its outline; ICP alone took it for its open
    end in about one view of four (yaw p95 of 179 degrees before the half-turn check)."""
    from semmem.perception.pose import yaw_error
    from semmem.sim.parts import spawn_part, spawn_table

    spawn_table(client)
    rng = np.random.default_rng(21)
    truth = []
    for i in range(8):
        x, y = 0.33 + 0.09 * (i % 4), -0.12 + 0.24 * (i // 4)
        yaw = float(rng.uniform(-math.pi, math.pi))
        spawn_part(client, "Clip", (0.9, 0.9, 0.9, 1.0), (x, y), yaw,
                   size="big" if i % 2 else None)
        truth.append((x, y, yaw))
    records = perceiver.perceive_frame(perceiver.camera.render(client))
    assert len(records) == 8
    for r in records:
        x, y, yaw = min(truth, key=lambda t: math.hypot(t[0] - r.position[0],
                                                         t[1] - r.position[1]))
        assert math.degrees(yaw_error(r.orientation[2], yaw, 1)) < 10.0
