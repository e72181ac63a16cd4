"""A part type needs evidence: frames that cannot show a part (seen obliquely, from afar,
through heavy noise) give unrecognised objects with the reason, never invented parts."""

from __future__ import annotations

import numpy as np
import pytest

from semmem.perception.noise import CameraNoise
from semmem.perception.pipeline import Perceiver
from semmem.sim import parts
from semmem.sim.camera import CellCamera

LAYOUT = (("Nut", (0.40, 0.05)), ("Washer", (0.45, -0.06)), ("Clip", (0.50, 0.05)),
          ("Screw", (0.38, -0.08)), ("Bolt", (0.47, 0.0)))


def _spawn(client: int) -> None:
    import pybullet as p

    p.resetSimulation(physicsClientId=client)
    parts.spawn_table(client)
    for i, (name, (x, y)) in enumerate(LAYOUT):
        model = parts.part_model(name)
        parts.spawn_model(client, model, (0.1, 0.6, 0.2, 1.0), (x, y, model.extents[2] / 2),
                          (0.0, 0.0, 0.4 * i))


def test_the_cell_camera_types_every_part(perceiver: Perceiver, client: int) -> None:
    _spawn(client)
    records = perceiver.perceive_frame(perceiver.camera.render(client))
    assert sorted(str(r.type) for r in records) == sorted(name for name, _ in LAYOUT)


@pytest.mark.parametrize(("other", "reason"), [
    (CellCamera(eye=(0.42, 0.0, 1.7)), "mm per pixel"),
    (CellCamera(eye=(0.05, 0.0, 0.45), target=(0.44, 0.0, 0.0)), "deg from straight down"),
], ids=["from 1.7 m", "at 45 degrees"])
def test_a_camera_that_cannot_resolve_parts_types_none(perceiver: Perceiver, client: int,
                                                       other: CellCamera, reason: str) -> None:
    _spawn(client)
    frame = other.render(client)
    records = perceiver.perceive_frame(frame)
    assert records, "the parts are still seen, as objects"
    assert all(r.type is None for r in records), [(r.type, r.label) for r in records]
    assert any(reason in str(r.label) for r in records), [r.label for r in records]


def test_heavy_depth_noise_gives_no_flat_washer(perceiver: Perceiver, client: int) -> None:
    _spawn(client)
    rng = np.random.default_rng(5)
    frame = CameraNoise(depth_sigma=0.006, dropout=0.0).apply(perceiver.camera.render(client),
                                                              rng)
    records = perceiver.perceive_frame(frame)
    assert "Washer" not in {r.type for r in records}
    assert all(r.type is None or r.confidence is not None for r in records)
