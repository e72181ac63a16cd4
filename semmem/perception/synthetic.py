"""Seeded synthetic table layouts for training and scoring perception in the simulator.

A layout is a list of objects — parts of the known types (the simulator's own models) and
unknown solids (boxes, cylinders, spheres, hexagonal prisms whose size differs clearly from
every part model, since a solid of a part's very shape and size *is* that part to any camera)
— at random, non-touching positions and yaws inside the camera's view of the table, with
random colours of the ontology. Used by the classifier's training command, by the benchmark and
by the tests; perception itself never sees a layout.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from semmem.perception.frame import FloatArray
from semmem.records import PerceivedObject

if TYPE_CHECKING:
    from semmem.sim.parts import PartModel

VIEW_X = (0.29, 0.63)
VIEW_Y = (-0.26, 0.26)
UNKNOWN_SHAPES = ("rectangular", "cylindrical", "spherical", "hexagonal")


@dataclass(frozen=True)
class LayoutObject:
    """One object of a layout.

    Attributes:
        type: ontology class local name, or None for an unknown solid.
        x: bounding-box centre x, base frame.
        y: bounding-box centre y.
        yaw: rotation about z, radians.
        color: ontology colour term.
        rgba: its reference colour, 0..1.
        size: size variant of a part (``small`` / ``big``), or None.
        shape: shape term of an unknown solid.
        dimensions: extents of an unknown solid.
    """

    type: str | None
    x: float
    y: float
    yaw: float
    color: str
    rgba: tuple[float, float, float, float]
    size: str | None = None
    shape: str | None = None
    dimensions: tuple[float, float, float] | None = None

    def model(self) -> PartModel:
        """The simulator's part model of the object."""
        from semmem.sim import parts

        return parts.part_model(self.type, self.size, shape=self.shape,
                                dimensions=self.dimensions)


def model_features(types: Sequence[str]) -> list[FloatArray]:
    """``[long side, short side, height]`` of every model (all size variants) of the types."""
    from semmem.perception.templates import template_models

    out = []
    for model in template_models(tuple(types)):
        ex = sorted(model.extents[:2], reverse=True)
        out.append(np.array([ex[0], ex[1], model.extents[2]]))
    return out


def random_unknown(rng: np.random.Generator, known: Sequence[FloatArray],
                   margin: float = 0.3) -> tuple[str, tuple[float, float, float]]:
    """A random solid whose footprint and height differ from every known model's.

    Args:
        rng: random generator.
        known: ``[long, short, height]`` of every known model.
        margin: smallest relative difference, in at least one of the three numbers.

    Returns:
        ``(shape, dimensions)``.
    """
    while True:
        shape = UNKNOWN_SHAPES[int(rng.integers(len(UNKNOWN_SHAPES)))]
        if shape == "spherical":
            d = float(rng.uniform(0.018, 0.045))
            dims = (d, d, d)
        elif shape == "cylindrical":
            d = float(rng.uniform(0.018, 0.05))
            dims = (d, d, float(rng.uniform(0.01, 0.05)))
        elif shape == "hexagonal":
            af = float(rng.uniform(0.018, 0.04))
            dims = (af * 2 / math.sqrt(3), af, float(rng.uniform(0.01, 0.04)))
        else:
            dims = (float(rng.uniform(0.015, 0.06)), float(rng.uniform(0.015, 0.06)),
                    float(rng.uniform(0.008, 0.05)))
        feat = np.array([max(dims[:2]), min(dims[:2]), dims[2]])
        if all(np.max(np.abs(feat - k) / k) > margin for k in known):
            return shape, dims


def random_layout(rng: np.random.Generator, colours: Mapping[str, tuple[int, int, int]],
                  n_parts: int, types: Sequence[str], n_unknown: int = 0, *,
                  sizes: Sequence[str | None] = (None, "big")) -> list[LayoutObject]:
    """Random non-touching objects in the camera's view of the table.

    Args:
        rng: random generator.
        colours: colour term to sRGB 0..255 (from ``PerceptionKnowledge.colors``).
        n_parts: parts of the given types.
        types: the part types to draw from.
        n_unknown: unknown solids added.
        sizes: size variants drawn for the parts.

    Returns:
        The layout (fewer objects when no free place is found after many tries).
    """
    known = model_features(types)
    names = sorted(colours)
    wanted: list[tuple[str | None, str | None, str | None, tuple[float, float, float] | None]] = []
    for _ in range(n_parts):
        wanted.append((types[int(rng.integers(len(types)))],
                       sizes[int(rng.integers(len(sizes)))], None, None))
    for _ in range(n_unknown):
        shape_u, dims_u = random_unknown(rng, known)
        wanted.append((None, None, shape_u, dims_u))
    placed: list[tuple[LayoutObject, float]] = []
    for type_name, size, shape, dims in wanted:
        colour = names[int(rng.integers(len(names)))]
        r, g, b = (c / 255.0 for c in colours[colour])
        rgba = (r, g, b, 1.0)
        obj0 = LayoutObject(type_name, 0.0, 0.0, 0.0, colour, rgba, size, shape, dims)
        ext = obj0.model().extents
        radius = 0.5 * math.hypot(ext[0], ext[1])
        for _ in range(200):
            x = float(rng.uniform(VIEW_X[0] + radius, VIEW_X[1] - radius))
            y = float(rng.uniform(VIEW_Y[0] + radius, VIEW_Y[1] - radius))
            if all(math.hypot(x - o.x, y - o.y) > radius + r + 0.012 for o, r in placed):
                yaw = float(rng.uniform(-math.pi, math.pi))
                placed.append((LayoutObject(type_name, x, y, yaw, colour, rgba, size, shape,
                                            dims), radius))
                break
    return [o for o, _ in placed]


def spawn_layout(client_id: int, layout: Sequence[LayoutObject]) -> list[int]:
    """Create the table and every object of a layout in a PyBullet client.

    Returns:
        The objects' body ids, in layout order.
    """
    from semmem.sim import parts

    parts.spawn_table(client_id)
    bodies = []
    for obj in layout:
        model = obj.model()
        bodies.append(parts.spawn_model(client_id, model, obj.rgba,
                                        (obj.x, obj.y, model.extents[2] / 2),
                                        (0.0, 0.0, obj.yaw)))
    return bodies


def truth_records(layout: Sequence[LayoutObject]) -> list[PerceivedObject]:
    """The layout as ground-truth records (``source="sim_ground_truth"``), for scoring."""
    out = []
    for obj in layout:
        ext = obj.model().extents
        out.append(PerceivedObject(position=(obj.x, obj.y, ext[2] / 2), type=obj.type,
                                   color=obj.color, size=obj.size,
                                   orientation=(0.0, 0.0, obj.yaw),
                                   dimensions=(float(ext[0]), float(ext[1]), float(ext[2])),
                                   source="sim_ground_truth"))
    return out
