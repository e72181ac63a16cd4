"""Benchmark helper: seeded cells of random parts (the simulator's random_scene) plus unknown
solids, and their ground truth from the simulator (for scoring only)."""

from __future__ import annotations

import math
from collections.abc import Sequence

import numpy as np

from semmem.perception.synthetic import model_features, random_unknown
from semmem.records import PerceivedObject, SceneSpec
from semmem.sim.parts import PART_TYPES, part_model
from semmem.sim.scenes import SCENE_COLORS, WORK_AREA_X, WORK_AREA_Y, random_scene


def benchmark_scene(rng: np.random.Generator, n_parts: int, n_unknown: int,
                    types: Sequence[str] = PART_TYPES) -> SceneSpec:
    """``random_scene`` of ``n_parts`` (sizes varied) plus ``n_unknown`` unknown solids.

    The solids are put where they touch no part (1.5 cm clearance); one that finds no place
    in 200 tries is left out.
    """
    spec = random_scene(rng, n_parts, types, size_probability=0.3)
    placed = []
    for r in spec.objects:
        ext = part_model(r.type, r.size).extents
        placed.append((r.position[0], r.position[1], 0.5 * math.hypot(ext[0], ext[1])))
    known = model_features(types)
    extra = []
    for _ in range(n_unknown):
        shape, dims = random_unknown(rng, known)
        radius = 0.5 * math.hypot(dims[0], dims[1])
        for _attempt in range(200):
            x = float(rng.uniform(WORK_AREA_X[0] - 0.02 + radius, WORK_AREA_X[1] + 0.1 - radius))
            y = float(rng.uniform(WORK_AREA_Y[0] + radius, WORK_AREA_Y[1] - radius))
            if all(math.hypot(x - px, y - py) > radius + pr + 0.015 for px, py, pr in placed):
                placed.append((x, y, radius))
                extra.append(PerceivedObject(
                    position=(x, y, dims[2] / 2), type=None, shape=shape, dimensions=dims,
                    color=str(SCENE_COLORS[int(rng.integers(len(SCENE_COLORS)))]),
                    orientation=(0.0, 0.0, float(rng.uniform(-math.pi, math.pi)))))
                break
    return SceneSpec(objects=spec.objects + tuple(extra), robot="YuMi", origin="<bench>")


def truth_of(cell: object) -> list[PerceivedObject]:
    """The cell's ground truth (``observe_ground_truth``), unknown solids typed None."""
    out = []
    for r in cell.observe_ground_truth():  # type: ignore[attr-defined]
        if r.type in ("NewObject", "unknown"):
            r = PerceivedObject(position=r.position, type=None, color=r.color, size=r.size,
                                orientation=r.orientation, dimensions=r.dimensions,
                                source=r.source)
        out.append(r)
    return out
