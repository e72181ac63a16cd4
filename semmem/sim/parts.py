"""The part models of the simulated cell and the table they lie on.

Each ontology type that the cell can build has a model here with the real dimensions of the
part it stands for (ISO/DIN sizes, steel masses from the standards' tables):

| type | default model | bounding box (x × y × z) |
| --- | --- | --- |
| ``Nut`` | M8 hex nut, ISO 4032: 13 mm across flats, 6.5 mm high | 15.0 × 13 × 6.5 mm |
| ``Screw`` | M6 × 20 socket-head cap screw, ISO 4762 (head Ø10 × 6), lying | 26.7 × 10 × 10.5 mm |
| ``Bolt`` | M8 × 30 hex bolt, ISO 4017 (head 13 AF × 5.3: a Ø14.4 disc) | 36.3 × 14.4 × 14.9 mm |
| ``Washer`` | M8 flat washer, ISO 7089: Ø8.4 / Ø16 × 1.6 mm | 16 × 16 × 1.6 mm |
| ``Clip`` | U-shaped spring clip 25 × 8 × 6 mm | 25 × 8 × 6 mm |
| ``Box`` | open plastic box 120 × 90 × 50 mm, 3 mm walls | 120 × 90 × 50 mm |
| ``Tray`` | shallow plastic tray 160 × 110 × 20 mm | 160 × 110 × 20 mm |
| ``Bin`` | open plastic bin 110 × 110 × 70 mm | 110 × 110 × 70 mm |

Size variants (``size="big"`` / ``"small"``, the ontology's bound: small = largest extent
< 0.035 m): a big screw is M6 × 40, a small bolt M8 × 16, a big washer M20 (Ø37 × 3), a big
clip 45 mm. A type without a variant of the asked size gets its default model.

Conventions every model keeps (the skills rely on them):

- The body's frame is the centre of the part's bounding box in its resting pose: a part
  spawned with roll = pitch = 0 and its frame at ``z = extents[2] / 2`` rests on the table
  (z = 0). Screws and bolts lie on their side; their geometry is tilted inside the body frame
  so that the head and the shank tip both touch the table.
- The centre of mass is the body frame's origin (a documented simplification: PyBullet then
  reports the body frame itself as the base pose).
- A part is gripped by fingers closing along its own y axis; ``grip_width`` is its width
  there.
- Collision shapes are boxes, cylinders, spheres and (nuts, hexagonal solids) one convex mesh;
  mesh shapes get a collision margin of 1e-4 m (PyBullet's default of about 1 mm makes small
  meshes act 2 mm larger; see docs/physics.md).

Public functions: ``part_model`` (the model of a type, size and — for an unknown type or a
type learned in dialogue — shape and dimensions, or the model of a stand-in type),
``has_model``, ``spawn_model`` / ``spawn_part`` (create the body in a given PyBullet client) and
``spawn_table``. Nothing here holds a client: every call takes ``client_id``.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field, replace
from typing import Any, Literal

import numpy as np

from semmem.errors import SimulationError, did_you_mean
from semmem.sim.geometry import matrix_to_rpy, rot_y, rpy_to_matrix, rpy_to_quat

PrimitiveKind = Literal["box", "cylinder", "sphere", "hexprism"]

SMALL_MAX_EXTENT = 0.035
"""The ontology's bound between ``small`` and ``big`` (largest extent, metres)."""

MESH_COLLISION_MARGIN = 1e-4
PART_FRICTION = 1.0
TABLE_FRICTION = 0.8
TABLE_TOP_Z = 0.0
TABLE_EXTENTS = (1.2, 1.6, 0.04)
TABLE_CENTER_XY = (0.35, 0.0)
TABLE_RGBA = (0.76, 0.64, 0.48, 1.0)

FASTENER_ROLLING_FRICTION = 0.0005
STEEL_DENSITY = 7850.0
PLASTIC_DENSITY = 1200.0


@dataclass(frozen=True)
class Primitive:
    """One convex piece of a part, in the part's body frame.

    Attributes:
        kind: ``box`` (size = full extents x, y, z), ``cylinder`` (size = radius, length along
            its own z), ``sphere`` (size = radius,) or ``hexprism`` (size = across flats,
            height along its own z; corners on its own x axis).
        size: the numbers of ``kind``.
        position: the piece's centre in the body frame.
        rpy: the piece's orientation in the body frame.
    """

    kind: PrimitiveKind
    size: tuple[float, ...]
    position: tuple[float, float, float] = (0.0, 0.0, 0.0)
    rpy: tuple[float, float, float] = (0.0, 0.0, 0.0)

    def local_points(self) -> np.ndarray:
        """Points on the piece's hull in its own frame (corners, rim samples)."""
        if self.kind == "box":
            hx, hy, hz = (s / 2.0 for s in self.size)
            return np.array(
                [[sx * hx, sy * hy, sz * hz] for sx in (-1, 1) for sy in (-1, 1) for sz in (-1, 1)]
            )
        if self.kind == "cylinder":
            radius, length = self.size
            angles = np.linspace(0.0, 2.0 * math.pi, 72, endpoint=False)
            ring = np.stack([radius * np.cos(angles), radius * np.sin(angles)], axis=1)
            return np.vstack(
                [np.column_stack([ring, np.full(len(ring), z)]) for z in (-length / 2, length / 2)]
            )
        if self.kind == "sphere":
            (radius,) = self.size
            axes = np.vstack([np.eye(3), -np.eye(3)])
            return radius * axes
        if self.kind == "hexprism":
            return hexprism_vertices(self.size[0], self.size[1])
        raise SimulationError(
            f"expected a primitive kind box/cylinder/sphere/hexprism, got {self.kind!r}"
        )

    def body_points(self) -> np.ndarray:
        """The hull points in the body frame."""
        rotation = rpy_to_matrix(self.rpy)
        return self.local_points() @ rotation.T + np.asarray(self.position)


@dataclass(frozen=True)
class ContainerSpec:
    """The inside of a container model.

    Attributes:
        inner_extents: free space inside, x × y × z (z from the floor's top to the rim).
        floor_top: height of the floor's top above the container's bottom.
    """

    inner_extents: tuple[float, float, float]
    floor_top: float


@dataclass(frozen=True)
class PartModel:
    """A buildable part: its pieces, mass and what the skills need to know about it.

    Attributes:
        type_name: the ontology class local name (``Nut``), or ``NewObject``.
        variant: what it stands for (``M8 hex nut``).
        primitives: the convex pieces, body frame = bounding-box centre at rest.
        mass: kilograms.
        extents: bounding-box extents along the body axes (derived from the pieces).
        grip_width: width across the body's y axis where the fingers close.
        container: the inside, for boxes, trays and bins; None for parts.
        ring_hole: inner radius of a washer's hole, for its visual shape only.
        grasp_point: where the fingers should close, x and y in the body frame (a screw's or
            a bolt's is the middle of its shank, clear of the head).
        spinning_friction: PyBullet spinning friction (small parts that turn in a grasp).
        rolling_friction: PyBullet rolling friction (fasteners that would roll away).
        shape: the ontology shape term of the model.
    """

    type_name: str
    variant: str
    primitives: tuple[Primitive, ...]
    mass: float
    grip_width: float
    shape: str
    container: ContainerSpec | None = None
    ring_hole: float | None = None
    grasp_point: tuple[float, float] = (0.0, 0.0)
    spinning_friction: float = 0.0
    rolling_friction: float = 0.0
    extents: tuple[float, float, float] = field(init=False)

    def __post_init__(self) -> None:
        points = np.vstack([p.body_points() for p in self.primitives])
        lo, hi = points.min(axis=0), points.max(axis=0)
        if np.max(np.abs(lo + hi)) > 1e-6:
            raise SimulationError(
                f"expected the pieces of {self.variant} centred on the body frame, "
                f"got a bounding-box centre of {((lo + hi) / 2).round(6).tolist()}"
            )
        object.__setattr__(self, "extents", tuple(float(v) for v in hi - lo))

    @property
    def size_term(self) -> str:
        """The ontology size term of the model's largest extent (``small`` or ``big``)."""
        return "small" if max(self.extents) < SMALL_MAX_EXTENT else "big"

    @property
    def is_container(self) -> bool:
        """Whether parts can be put in or on it."""
        return self.container is not None


def hexprism_vertices(across_flats: float, height: float) -> np.ndarray:
    """The 12 corners of a hexagonal prism centred at the origin, corners on the x axis."""
    corner = across_flats / math.sqrt(3.0)
    angles = np.arange(6) * math.pi / 3.0
    ring = np.stack([corner * np.cos(angles), corner * np.sin(angles)], axis=1)
    return np.vstack(
        [np.column_stack([ring, np.full(6, z)]) for z in (-height / 2.0, height / 2.0)]
    )


def _centred(primitives: Sequence[Primitive]) -> tuple[Primitive, ...]:
    """The pieces moved so that their bounding-box centre is the origin."""
    points = np.vstack([p.body_points() for p in primitives])
    centre = (points.min(axis=0) + points.max(axis=0)) / 2.0
    return tuple(
        Primitive(p.kind, p.size, tuple(float(v) for v in np.asarray(p.position) - centre), p.rpy)  # type: ignore[arg-type]
        for p in primitives
    )


def _lying_fastener(
    head: Primitive,
    head_radius: float,
    head_length: float,
    shank_radius: float,
    shank_length: float,
) -> tuple[Primitive, ...]:
    """A screw or bolt lying on its side, axis along body x, head at -x.

    The axis is tilted about y so that the head's rim and the shank's tip touch the table
    together, as a real fastener lies.
    """
    # it rests on the head's rim next to the shank and on the shank's tip
    tilt = math.atan2(head_radius - shank_radius, shank_length)
    axis_rpy = (0.0, math.pi / 2.0, 0.0)  # cylinder z -> body x
    shank = Primitive(
        "cylinder",
        (shank_radius, shank_length),
        (head_length + shank_length / 2.0, 0.0, 0.0),
        axis_rpy,
    )
    head = Primitive(head.kind, head.size, (head_length / 2.0, 0.0, 0.0), head.rpy)
    rotation = rot_y(tilt)
    tilted = []
    for piece in (head, shank):
        position = rotation @ np.asarray(piece.position)
        rpy = matrix_to_rpy(rotation @ rpy_to_matrix(piece.rpy))
        tilted.append(Primitive(piece.kind, piece.size, tuple(float(v) for v in position), rpy))  # type: ignore[arg-type]
    return _centred(tilted)


def _screw(length: float) -> PartModel:
    head_r, head_h, shank_r = 0.005, 0.006, 0.003
    pieces = _lying_fastener(
        Primitive("cylinder", (head_r, head_h), rpy=(0.0, math.pi / 2.0, 0.0)),
        head_r,
        head_h,
        shank_r,
        length,
    )
    volume = math.pi * (head_r**2 * head_h + shank_r**2 * length) * 0.93  # socket and thread
    return PartModel(
        "Screw",
        f"M6 x {round(length * 1000)} socket-head cap screw",
        pieces,
        mass=STEEL_DENSITY * volume,
        grip_width=2 * shank_r,
        shape="cylindrical",
        rolling_friction=FASTENER_ROLLING_FRICTION,
        grasp_point=(pieces[1].position[0], 0.0),
    )


def _bolt(length: float) -> PartModel:
    # the hexagonal head is modelled as a cylinder between its across-flats and across-corners
    head_r, head_h, shank_r = 0.0072, 0.0053, 0.004
    pieces = _lying_fastener(
        Primitive("cylinder", (head_r, head_h), rpy=(0.0, math.pi / 2.0, 0.0)),
        head_r,
        head_h,
        shank_r,
        length,
    )
    volume = math.pi * (head_r**2 * head_h + shank_r**2 * length) * 0.95
    return PartModel(
        "Bolt",
        f"M8 x {round(length * 1000)} hex bolt",
        pieces,
        mass=STEEL_DENSITY * volume,
        grip_width=2 * shank_r,
        shape="cylindrical",
        rolling_friction=FASTENER_ROLLING_FRICTION,
        grasp_point=(pieces[1].position[0], 0.0),
    )


def _nut() -> PartModel:
    across_flats, height, hole_d = 0.013, 0.0065, 0.0068
    hex_area = math.sqrt(3.0) / 2.0 * across_flats**2
    volume = (hex_area - math.pi * (hole_d / 2) ** 2) * height
    return PartModel(
        "Nut",
        "M8 hex nut",
        (Primitive("hexprism", (across_flats, height)),),
        mass=STEEL_DENSITY * volume,
        grip_width=across_flats,
        shape="hexagonal",
    )


def _washer(outer_d: float, inner_d: float, thickness: float, name: str) -> PartModel:
    volume = math.pi * ((outer_d / 2) ** 2 - (inner_d / 2) ** 2) * thickness
    return PartModel(
        "Washer",
        name,
        (Primitive("cylinder", (outer_d / 2, thickness)),),
        mass=STEEL_DENSITY * volume,
        grip_width=outer_d,
        shape="ring",
        ring_hole=inner_d / 2,
    )


def _clip(length: float) -> PartModel:
    width, height, wire = 0.008, 0.006, 0.0018
    leg_y = (width - wire) / 2.0
    pieces = (
        Primitive("box", (length, wire, height), (0.0, leg_y, 0.0)),
        Primitive("box", (length, wire, height), (0.0, -leg_y, 0.0)),
        Primitive("box", (wire, width - 2 * wire, height), (length / 2 - wire / 2, 0.0, 0.0)),
    )
    volume = (2 * length * wire + (width - 2 * wire) * wire) * height * 0.5  # spring wire
    return PartModel(
        "Clip",
        f"{round(length * 1000)} mm spring clip",
        pieces,
        mass=STEEL_DENSITY * volume,
        grip_width=width,
        shape="irregular",
        spinning_friction=0.001,
    )


def open_container(type_name: str, extents: tuple[float, float, float], wall: float) -> PartModel:
    """An open box of outer ``extents`` with walls and floor ``wall`` thick."""
    ex, ey, ez = extents
    floor = Primitive("box", (ex, ey, wall), (0.0, 0.0, -ez / 2 + wall / 2))
    wall_h = ez - wall
    wz = -ez / 2 + wall + wall_h / 2
    walls = (
        Primitive("box", (wall, ey, wall_h), (ex / 2 - wall / 2, 0.0, wz)),
        Primitive("box", (wall, ey, wall_h), (-ex / 2 + wall / 2, 0.0, wz)),
        Primitive("box", (ex - 2 * wall, wall, wall_h), (0.0, ey / 2 - wall / 2, wz)),
        Primitive("box", (ex - 2 * wall, wall, wall_h), (0.0, -ey / 2 + wall / 2, wz)),
    )
    volume = ex * ey * wall + 2 * (ex + ey) * wall * wall_h
    return PartModel(
        type_name,
        f"{round(ex * 1000)} x {round(ey * 1000)} x {round(ez * 1000)} mm {type_name.lower()}",
        (floor, *walls),
        mass=PLASTIC_DENSITY * volume,
        grip_width=ey,
        shape="rectangular",
        container=ContainerSpec((ex - 2 * wall, ey - 2 * wall, wall_h), wall),
    )


def _solid(shape: str | None, dimensions: Sequence[float] | None) -> PartModel:
    """A simple solid of the given shape term and bounding-box extents."""
    dx, dy, dz = (float(v) for v in (dimensions or (0.03, 0.03, 0.03)))
    if min(dx, dy, dz) <= 0.0:
        raise SimulationError(
            f"expected positive dimensions for an unknown object, got {[dx, dy, dz]}"
        )
    if shape in ("cylindrical", "ring"):
        piece = Primitive("cylinder", (min(dx, dy) / 2.0, dz))
        volume = math.pi * (min(dx, dy) / 2) ** 2 * dz
    elif shape == "spherical":
        radius = min(dx, dy, dz) / 2.0
        piece = Primitive("sphere", (radius,))
        volume = 4.0 / 3.0 * math.pi * radius**3
    elif shape == "hexagonal":
        piece = Primitive("hexprism", (min(dy, dx * math.sqrt(3) / 2), dz))
        volume = math.sqrt(3) / 2 * piece.size[0] ** 2 * dz
    else:
        piece = Primitive("box", (dx, dy, dz))
        volume = dx * dy * dz
    model_shape = shape or "rectangular"
    points = piece.body_points()
    return PartModel(
        "NewObject",
        f"{model_shape} solid",
        (piece,),
        mass=PLASTIC_DENSITY * volume,
        grip_width=float(points[:, 1].max() - points[:, 1].min()),
        shape=model_shape,
    )


_VARIANTS: dict[str, dict[str | None, Any]] = {
    "Nut": {None: _nut},
    "Screw": {
        None: lambda: _screw(0.020),
        "small": lambda: _screw(0.020),
        "big": lambda: _screw(0.040),
    },
    "Bolt": {
        None: lambda: _bolt(0.030),
        "big": lambda: _bolt(0.030),
        "small": lambda: _bolt(0.016),
    },
    "Washer": {
        None: lambda: _washer(0.016, 0.0084, 0.0016, "M8 flat washer"),
        "small": lambda: _washer(0.016, 0.0084, 0.0016, "M8 flat washer"),
        "big": lambda: _washer(0.037, 0.021, 0.003, "M20 flat washer"),
    },
    "Clip": {
        None: lambda: _clip(0.025),
        "small": lambda: _clip(0.025),
        "big": lambda: _clip(0.045),
    },
    "Box": {None: lambda: open_container("Box", (0.12, 0.09, 0.05), 0.003)},
    "Tray": {None: lambda: open_container("Tray", (0.16, 0.11, 0.02), 0.003)},
    "Bin": {None: lambda: open_container("Bin", (0.11, 0.11, 0.07), 0.003)},
}

PART_TYPES: tuple[str, ...] = ("Nut", "Screw", "Washer", "Bolt", "Clip")
"""The graspable part types."""

CONTAINER_TYPES: tuple[str, ...] = ("Box", "Tray", "Bin")
"""The container types (parts are put in or on them)."""

UNKNOWN_TYPES = (None, "NewObject", "unknown")


def has_model(type_name: str | None) -> bool:
    """Whether the cell has a model of its own for ``type_name`` (not a learned type)."""
    return type_name in _VARIANTS


def part_model(
    type_name: str | None,
    size: str | None = None,
    *,
    shape: str | None = None,
    dimensions: Sequence[float] | None = None,
    stand_in: str | None = None,
) -> PartModel:
    """The model the cell builds for a scene record.

    Args:
        type_name: ontology class local name (``Nut``); None, ``NewObject`` or ``unknown`` for
            an unrecognised object, which becomes a simple solid.
        size: ``big`` or ``small`` for a size variant; a type without that variant gets its
            default model.
        shape: shape term of an unrecognised object or a learned type (``cylindrical``,
            ``spherical``, …).
        dimensions: bounding-box extents of an unrecognised object or a learned type, metres.
        stand_in: for a type the cell has no model of (one learned in dialogue), the type
            whose model it takes when no ``dimensions`` are known (its nearest ancestor with
            a model, e.g. ``Nut`` for a kind of nut).

    Returns:
        The part model. A learned type is the solid of the shape and dimensions it was seen
        with, or its stand-in's model, named after the learned type.

    Raises:
        SimulationError: the type has no model here and neither dimensions nor a stand-in
            with a model are given.
    """
    if type_name in UNKNOWN_TYPES:
        return _solid(shape, dimensions)
    assert type_name is not None
    variants = _VARIANTS.get(type_name)
    if variants is not None:
        factory = variants.get(size, variants[None])
        model: PartModel = factory()
        return model
    if dimensions is not None:
        return learned_solid(type_name, shape, dimensions)
    if stand_in is not None and stand_in in _VARIANTS:
        like = part_model(stand_in, size)
        return replace(like, type_name=type_name,
                       variant=f"learned {type_name} (built as a {like.variant})")
    raise SimulationError(
        f"expected a part type the cell can build ({', '.join(sorted(_VARIANTS))} or an "
        f"unknown object), or the dimensions of a learned type, got {type_name!r}",
        hint=_type_hint(type_name),
    )


def learned_solid(type_name: str, shape: str | None, dimensions: Sequence[float]) -> PartModel:
    """The solid a learned type was seen as: its shape term and extents, named after it."""
    solid = _solid(shape, dimensions)
    return replace(solid, type_name=type_name,
                   variant=f"learned {type_name} ({solid.variant}, as seen)")


def _type_hint(type_name: str) -> str | None:
    """``did you mean 'Nut'?`` for a near miss of a type name, in the type's own spelling."""
    by_lower = {name.lower(): name for name in _VARIANTS}
    hint = did_you_mean(type_name, by_lower)
    if hint is None:
        return None
    close = hint.split("'")[1]
    return f"did you mean '{by_lower[close]}'?"


def _shape_kwargs(client_id: int, piece: Primitive) -> dict[str, Any]:
    import pybullet as p

    if piece.kind == "box":
        return {"shapeType": p.GEOM_BOX, "halfExtents": [s / 2.0 for s in piece.size]}
    if piece.kind == "cylinder":
        return {"shapeType": p.GEOM_CYLINDER, "radius": piece.size[0], "length": piece.size[1]}
    if piece.kind == "sphere":
        return {"shapeType": p.GEOM_SPHERE, "radius": piece.size[0]}
    raise SimulationError(f"expected box, cylinder or sphere in a compound part, got {piece.kind}")


def _ring_mesh(outer: float, inner: float, height: float) -> tuple[list[list[float]], list[int]]:
    """Vertices and triangle indices of an annulus (a washer's visual shape)."""
    n = 32
    vertices: list[list[float]] = []
    for radius in (outer, inner):
        for z in (-height / 2, height / 2):
            for k in range(n):
                a = 2 * math.pi * k / n
                vertices.append([radius * math.cos(a), radius * math.sin(a), z])
    ob, ot, ib, it = 0, n, 2 * n, 3 * n  # outer bottom/top, inner bottom/top ring starts
    indices: list[int] = []
    for k in range(n):
        j = (k + 1) % n
        for a, b, c, d in ((ob, ot, ob, ot), (it, ib, it, ib)):  # outer and inner walls
            indices += [a + k, a + j, b + j, c + k, d + j, d + k]
        indices += [ot + k, ot + j, it + j, ot + k, it + j, it + k]  # top
        indices += [ob + k, ib + j, ob + j, ob + k, ib + k, ib + j]  # bottom
    return vertices, indices


def _cylinder_mesh(radius: float, height: float) -> tuple[list[list[float]], list[int]]:
    """Vertices and triangle indices of a closed cylinder along z."""
    n = 32
    vertices = [
        [radius * math.cos(2 * math.pi * k / n), radius * math.sin(2 * math.pi * k / n), z]
        for z in (-height / 2, height / 2)
        for k in range(n)
    ]
    vertices += [[0.0, 0.0, -height / 2], [0.0, 0.0, height / 2]]
    indices: list[int] = []
    for k in range(n):
        j = (k + 1) % n
        indices += [k, j, n + j, k, n + j, n + k, 2 * n + 1, n + k, n + j, 2 * n, j, k]
    return vertices, indices


def _hex_mesh(across_flats: float, height: float) -> tuple[list[list[float]], list[int]]:
    """Vertices and triangle indices of a closed hexagonal prism."""
    vertices = hexprism_vertices(across_flats, height).tolist()
    vertices += [[0.0, 0.0, -height / 2], [0.0, 0.0, height / 2]]
    indices: list[int] = []
    for k in range(6):
        j = (k + 1) % 6
        indices += [k, j, 6 + j, k, 6 + j, 6 + k]  # side
        indices += [13, 6 + k, 6 + j]  # top
        indices += [12, j, k]  # bottom
    return vertices, indices


def spawn_model(
    client_id: int,
    model: PartModel,
    rgba: Sequence[float],
    position: Sequence[float],
    orientation: Sequence[float] = (0.0, 0.0, 0.0),
    *,
    fixed: bool = False,
) -> int:
    """Create a body of ``model`` in the PyBullet client.

    Args:
        client_id: the PyBullet client.
        model: the part model.
        rgba: colour, 0..1 each.
        position: the bounding-box centre, robot base frame.
        orientation: roll, pitch, yaw of the body frame.
        fixed: a fixture (mass 0, never moves).

    Returns:
        The body id.
    """
    import pybullet as p

    cid = client_id
    colour = [float(v) for v in rgba]
    single = model.primitives[0] if len(model.primitives) == 1 else None
    meshed = single is not None and single.kind in ("hexprism", "cylinder")
    if single is not None and meshed:
        # one convex mesh: Bullet's own cylinder rocks on a table when it is thin
        collision = p.createCollisionShape(
            p.GEOM_MESH, vertices=single.body_points().tolist(), physicsClientId=cid
        )
        if single.kind == "hexprism":
            verts, idx = _hex_mesh(single.size[0], single.size[1])
        elif model.ring_hole is not None:
            verts, idx = _ring_mesh(single.size[0], model.ring_hole, single.size[1])
        else:
            verts, idx = _cylinder_mesh(single.size[0], single.size[1])
        visual = p.createVisualShape(
            p.GEOM_MESH, vertices=verts, indices=idx, rgbaColor=colour, physicsClientId=cid
        )
    else:
        kinds = [_shape_kwargs(cid, piece) for piece in model.primitives]
        positions = [list(piece.position) for piece in model.primitives]
        quats = [list(rpy_to_quat(piece.rpy)) for piece in model.primitives]
        collision = p.createCollisionShapeArray(
            shapeTypes=[k["shapeType"] for k in kinds],
            radii=[k.get("radius", 0.0) for k in kinds],
            halfExtents=[k.get("halfExtents", [0.0, 0.0, 0.0]) for k in kinds],
            lengths=[k.get("length", 0.0) for k in kinds],
            collisionFramePositions=positions,
            collisionFrameOrientations=quats,
            physicsClientId=cid,
        )
        visual = p.createVisualShapeArray(
            shapeTypes=[k["shapeType"] for k in kinds],
            radii=[k.get("radius", 0.0) for k in kinds],
            halfExtents=[k.get("halfExtents", [0.0, 0.0, 0.0]) for k in kinds],
            lengths=[k.get("length", 0.0) for k in kinds],
            rgbaColors=[colour] * len(kinds),
            visualFramePositions=positions,
            visualFrameOrientations=quats,
            physicsClientId=cid,
        )
    if collision < 0 or visual < 0:
        raise SimulationError(
            f"expected PyBullet to create the shapes of {model.variant}, it refused"
        )
    body = p.createMultiBody(
        baseMass=0.0 if fixed else model.mass,
        baseCollisionShapeIndex=collision,
        baseVisualShapeIndex=visual,
        basePosition=[float(v) for v in position],
        baseOrientation=list(rpy_to_quat(orientation)),
        physicsClientId=cid,
    )
    dynamics: dict[str, float] = {
        "lateralFriction": PART_FRICTION,
        "spinningFriction": model.spinning_friction,
    }
    if model.rolling_friction:
        dynamics["rollingFriction"] = model.rolling_friction
    if meshed:
        dynamics["collisionMargin"] = MESH_COLLISION_MARGIN
    p.changeDynamics(body, -1, physicsClientId=cid, **dynamics)
    return int(body)


def spawn_part(
    client_id: int,
    type_name: str | None,
    rgba: Sequence[float],
    position: Sequence[float],
    yaw: float = 0.0,
    *,
    size: str | None = None,
    shape: str | None = None,
    dimensions: Sequence[float] | None = None,
) -> int:
    """Create a part of a type resting on the table.

    Args:
        client_id: the PyBullet client.
        type_name: ontology class local name, or None / ``NewObject`` for a simple solid.
        rgba: colour, 0..1 each.
        position: x, y of the part's bounding-box centre (a third value, z, is ignored: the
            part is put down resting on the table top, z = 0).
        yaw: rotation about the table's normal, radians.
        size: size variant (``big`` / ``small``).
        shape: shape term of an unknown object.
        dimensions: extents of an unknown object.

    Returns:
        The body id.
    """
    model = part_model(type_name, size, shape=shape, dimensions=dimensions)
    x, y = float(position[0]), float(position[1])
    return spawn_model(
        client_id, model, rgba, (x, y, TABLE_TOP_Z + model.extents[2] / 2), (0.0, 0.0, yaw)
    )


def spawn_table(client_id: int) -> int:
    """Create the table, a fixed slab whose top is z = 0 of the robot base frame.

    The table is 1.2 m (x) × 1.6 m (y), centred at x = 0.35 m, y = 0: it reaches from behind
    the robot's body to 0.95 m in front of it.

    Returns:
        The body id.
    """
    import pybullet as p

    half = [e / 2.0 for e in TABLE_EXTENTS]
    collision = p.createCollisionShape(p.GEOM_BOX, halfExtents=half, physicsClientId=client_id)
    visual = p.createVisualShape(
        p.GEOM_BOX, halfExtents=half, rgbaColor=list(TABLE_RGBA), physicsClientId=client_id
    )
    body = p.createMultiBody(
        baseMass=0.0,
        baseCollisionShapeIndex=collision,
        baseVisualShapeIndex=visual,
        basePosition=[TABLE_CENTER_XY[0], TABLE_CENTER_XY[1], TABLE_TOP_Z - half[2]],
        physicsClientId=client_id,
    )
    p.changeDynamics(body, -1, lateralFriction=TABLE_FRICTION, physicsClientId=client_id)
    return int(body)
