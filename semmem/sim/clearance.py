"""Checking a planned motion for collisions before anything moves.

``Clearance`` is a second PyBullet client, never stepped, that holds the robot's own model
(the same URDF as the cell's) and solids for what the planner knows of the cell: the table,
the output bin (fixtures of the cell, whose layout is known) and the objects as memory holds
them (boxes of their extents at their poses; never the simulator's ground truth). A planned
path is checked configuration by configuration: the moving arm is put at each one and its
links, its fingers at the planned opening and a part it holds (a box carried rigidly in the
fingers) are tested for overlap with the solids and with the other arm and the robot's body.

What counts as a collision: an overlap deeper than ``PENETRATION`` (the solids are what
perception measured, to a millimetre or so). A solid can be excused for a path (``ignore``):
the fingers close on the part they grasp, a held part rests on the table when it is lifted
off it.
"""

from __future__ import annotations

import contextlib
import math
import tempfile
from collections.abc import Collection, Iterable, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from semmem.sim.geometry import matrix_to_quat, rot_z, transform
from semmem.sim.yumi_model import ARMS, write_urdf

PENETRATION = 0.0015
"""How deep two shapes may overlap before it counts as a collision, metres."""
JOINT_STEP = 0.05
"""Largest joint change between two checked configurations of a joint motion, radians."""
TABLE = "the table"
OUTPUT_BIN = "the output bin"
HELD = "the held part"


@dataclass(frozen=True)
class Solid:
    """A box the planner keeps clear of: a fixture or an object as memory holds it.

    Attributes:
        name: what it is called in a refusal (``box_1``, ``the table``).
        center: its centre, robot base frame, metres.
        yaw: its turn about the table normal, radians.
        extents: its size along its own x, y, z, metres.
    """

    name: str
    center: tuple[float, float, float]
    yaw: float
    extents: tuple[float, float, float]


def cell_fixtures() -> tuple[Solid, ...]:
    """The fixtures of the cell: the table (its top is z = 0) and the output bin (an open
    box with 3 mm walls)."""
    from semmem.sim.cell import OUTPUT_BIN_CENTER, OUTPUT_BIN_EXTENTS, OUTPUT_BIN_WALL
    from semmem.sim.parts import TABLE_CENTER_XY, TABLE_EXTENTS, TABLE_TOP_Z

    ex, ey, ez = (float(v) for v in TABLE_EXTENTS)
    table = Solid(TABLE, (float(TABLE_CENTER_XY[0]), float(TABLE_CENTER_XY[1]),
                          float(TABLE_TOP_Z) - ez / 2), 0.0, (ex, ey, ez))
    bin_center = (*OUTPUT_BIN_CENTER, OUTPUT_BIN_EXTENTS[2] / 2)
    return (table, *open_box(OUTPUT_BIN, bin_center, 0.0, OUTPUT_BIN_EXTENTS, OUTPUT_BIN_WALL))


def open_box(name: str, center: Sequence[float], yaw: float, extents: Sequence[float],
             wall: float) -> tuple[Solid, ...]:
    """An open container as solids: its floor and four walls ``wall`` thick, all named
    ``name`` (a part lowered into it is clear of it until it meets a wall or the floor)."""
    ex, ey, ez = (float(v) for v in extents)
    cx, cy, cz = (float(v) for v in center)
    turn = rot_z(yaw)

    def piece(dx: float, dy: float, dz: float, size: tuple[float, float, float]) -> Solid:
        offset = turn @ np.array([dx, dy, dz])
        return Solid(name, (cx + float(offset[0]), cy + float(offset[1]),
                            cz + float(offset[2])), yaw, size)

    wall_h = ez - wall
    wz = -ez / 2 + wall + wall_h / 2
    return (
        piece(0.0, 0.0, -ez / 2 + wall / 2, (ex, ey, wall)),
        piece(ex / 2 - wall / 2, 0.0, wz, (wall, ey, wall_h)),
        piece(-ex / 2 + wall / 2, 0.0, wz, (wall, ey, wall_h)),
        piece(0.0, ey / 2 - wall / 2, wz, (ex - 2 * wall, wall, wall_h)),
        piece(0.0, -ey / 2 + wall / 2, wz, (ex - 2 * wall, wall, wall_h)),
    )


@dataclass(frozen=True)
class Blocked:
    """What a configuration runs into: ``text`` in words; ``other_arm`` when it is the arm
    that is not moving (which could be moved out of the way)."""

    text: str
    other_arm: bool = False


@dataclass(frozen=True)
class HeldPart:
    """A part carried in the fingers: its extents and its pose in the fingertip frame."""

    extents: tuple[float, float, float]
    in_tcp: NDArray[np.float64]

    @classmethod
    def gripped(cls, extents: Sequence[float], tcp: NDArray[np.float64],
                center: Sequence[float] | NDArray[np.float64], yaw: float) -> HeldPart:
        """The part at ``center`` and ``yaw`` (base frame) as the fingers at ``tcp`` hold it."""
        part = transform(np.asarray(center, dtype=float), rot_z(yaw))
        return cls(tuple(float(v) for v in extents), np.linalg.inv(tcp) @ part)  # type: ignore[arg-type]


class Clearance:
    """The collision checker of one plan (see the module's docstring); close it after use."""

    def __init__(self, solids: Iterable[Solid], *,
                 resting: Mapping[str, Sequence[float] | NDArray[np.float64]] | None = None
                 ) -> None:
        """Build the checking world.

        Args:
            solids: what to keep clear of (``cell_fixtures()`` and the objects memory holds).
            resting: the joint angles of each arm while the other moves (default: ready).
        """
        import pybullet as p

        from semmem.sim.robot import READY, YuMi

        self._p = p
        self.client = int(p.connect(p.DIRECT))
        with tempfile.TemporaryDirectory() as tmp:
            body = p.loadURDF(str(write_urdf(Path(tmp) / "yumi.urdf")), useFixedBase=True,
                              physicsClientId=self.client)
        self.robot = YuMi(self.client, int(body))
        for arm in ARMS:
            self.rest(arm, resting[arm] if resting and arm in resting else READY[arm])
        names = {}
        for i in range(p.getNumJoints(body, physicsClientId=self.client)):
            names[i] = p.getJointInfo(body, i, physicsClientId=self.client)[12].decode()
        self._link_names = names
        self._body_links = [-1, *(i for i, n in names.items() if n == "yumi_torso")]
        self.solids: dict[int, Solid] = {}
        for solid in solids:
            self.solids[self._box(solid.extents, solid.center, solid.yaw)] = solid
        self._held_body: int | None = None
        self._held_extents: tuple[float, float, float] | None = None

    # -- building ----------------------------------------------------------------------------

    def _box(self, extents: Sequence[float], center: Sequence[float], yaw: float,
             mass: float = 0.0) -> int:
        p = self._p
        shape = p.createCollisionShape(p.GEOM_BOX, halfExtents=[max(float(e), 1e-4) / 2
                                                                 for e in extents],
                                       physicsClientId=self.client)
        return int(p.createMultiBody(baseMass=mass, baseCollisionShapeIndex=shape,
                                     basePosition=[float(v) for v in center],
                                     baseOrientation=list(matrix_to_quat(rot_z(yaw))),
                                     physicsClientId=self.client))

    def _held(self, part: HeldPart) -> int:
        if self._held_extents != part.extents:
            if self._held_body is not None:
                self._p.removeBody(self._held_body, physicsClientId=self.client)
            # a body with mass (never stepped), so that its contacts with the fixed solids
            # are computed
            self._held_body = self._box(part.extents, (0.0, 0.0, -1.0), 0.0, mass=0.01)
            self._held_extents = part.extents
        assert self._held_body is not None
        return self._held_body

    # -- checking ----------------------------------------------------------------------------

    def collision(self, arm: str, q: Sequence[float] | NDArray[np.float64], *,
                  opening: float, held: HeldPart | None = None,
                  ignore: Collection[str] = (),
                  held_ignore: Collection[str] = ()) -> Blocked | None:
        """What the arm at ``q`` (fingers at ``opening``, holding ``held``) runs into; None
        when it is clear.

        ``ignore``: solids the arm (its fingers) may touch; ``held_ignore``: solids the held
        part may touch.
        """
        p = self._p
        robot = self.robot
        robot.reset_arm(arm, tuple(float(v) for v in q))
        robot.reset_fingers(arm, opening)
        links = set(robot.arm_links[arm])
        held_body = None
        if held is not None:
            held_body = self._held(held)
            pose = robot.chains[arm].tcp(q) @ held.in_tcp
            p.resetBasePositionAndOrientation(held_body, pose[:3, 3].tolist(),
                                              list(matrix_to_quat(pose[:3, :3])),
                                              physicsClientId=self.client)
        elif self._held_body is not None:
            p.resetBasePositionAndOrientation(self._held_body, (0.0, 0.0, -1.0), (0, 0, 0, 1),
                                              physicsClientId=self.client)
        p.performCollisionDetection(physicsClientId=self.client)
        for c in p.getContactPoints(physicsClientId=self.client):
            if c[8] >= -PENETRATION:
                continue
            a, b, link_a, link_b = int(c[1]), int(c[2]), int(c[3]), int(c[4])
            if b == robot.body:
                a, b, link_a, link_b = b, a, link_b, link_a
            if a == robot.body and b == held_body:
                if link_a not in links:
                    return Blocked(f"{HELD} would run into {self._describe(link_a)}",
                                   other_arm=link_a in robot.arm_links[self._other(arm)])
                continue
            if a == robot.body and link_a in links and b in self.solids:
                if self.solids[b].name not in ignore:
                    return Blocked(f"{self._link_names[link_a]} would run into "
                                   f"{self.solids[b].name}")
                continue
            if held_body in (a, b):
                other = b if a == held_body else a
                if other in self.solids and self.solids[other].name not in held_ignore:
                    return Blocked(f"{HELD} would run into {self.solids[other].name}")
        return self._self_collision(arm)

    def _self_collision(self, arm: str) -> Blocked | None:
        """The moving arm against the other arm and the robot's body (links whose boxes
        overlap are measured)."""
        p = self._p
        robot = self.robot
        other = self._other(arm)
        mine = robot.arm_links[arm]
        others = [*robot.arm_links[other], *self._body_links]
        boxes = {link: p.getAABB(robot.body, link, physicsClientId=self.client)
                 for link in (*mine, *others)}
        for a in mine:
            lo_a, hi_a = boxes[a]
            for b in others:
                if b in self._body_links and a in mine[:2]:
                    continue  # the shoulder sits on the body
                lo_b, hi_b = boxes[b]
                if any(lo_a[k] > hi_b[k] or lo_b[k] > hi_a[k] for k in range(3)):
                    continue
                for point in p.getClosestPoints(robot.body, robot.body, 0.0, linkIndexA=a,
                                                linkIndexB=b, physicsClientId=self.client):
                    if point[8] < -PENETRATION:
                        return Blocked(f"{self._link_names[a]} would run into "
                                       f"{self._describe(b)}", other_arm=b not in
                                       self._body_links)
        return None

    @staticmethod
    def _other(arm: str) -> str:
        return next(a for a in ARMS if a != arm)

    def path_collision(self, arm: str, path: Sequence[NDArray[np.float64]], *,
                       start: NDArray[np.float64] | None = None, opening: float,
                       held: HeldPart | None = None, ignore: Collection[str] = (),
                       held_ignore: Collection[str] = ()) -> Blocked | None:
        """The first collision along joint waypoints (from ``start``: the straight joint-space
        line to the first one, checked every ``JOINT_STEP``), or None."""
        previous = start
        for q in path:
            for sample in _between(previous, q):
                problem = self.collision(arm, sample, opening=opening, held=held, ignore=ignore,
                                         held_ignore=held_ignore)
                if problem is not None:
                    return problem
            previous = q
        return None

    def rest(self, arm: str, q: Sequence[float] | NDArray[np.float64]) -> None:
        """Put the arm that does not move at ``q`` (the ready pose, or out of the way)."""
        self.robot.reset_arm(arm, tuple(float(v) for v in q))

    def _describe(self, link: int) -> str:
        name = self._link_names.get(link, "the robot")
        return "the robot's body" if link in self._body_links else name

    def close(self) -> None:
        """Disconnect the checking client."""
        with contextlib.suppress(self._p.error):  # already gone
            self._p.disconnect(physicsClientId=self.client)

    def __enter__(self) -> Clearance:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _between(start: NDArray[np.float64] | None,
             goal: NDArray[np.float64]) -> list[NDArray[np.float64]]:
    """Configurations from just after ``start`` to ``goal``, at most ``JOINT_STEP`` apart."""
    if start is None:
        return [goal]
    n = max(1, math.ceil(float(np.max(np.abs(goal - start))) / JOINT_STEP))
    return [start + (goal - start) * (k / n) for k in range(1, n + 1)]
