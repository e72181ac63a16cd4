"""The simulated YuMi cell: a table, the output bin, one YuMi and the parts of a scene.

``SimCell.from_scene(spec)`` builds the cell headless (PyBullet DIRECT; ``gui=True`` opens a
window where a display exists): each record of the scene becomes a part of its type (the
models of ``semmem.sim.parts``, with the record's colour from the ontology's ``srgb`` values
and its size variant) resting on the table at the record's x, y and yaw; a record with no known
type becomes a simple solid of its shape and dimensions, and a record of a type learned in
dialogue the solid it was seen as (its dimensions), else the model of its stand-in type.

The **output bin** is a fixture of the cell, not a scene object: an open box of
``OUTPUT_BIN_EXTENTS`` whose centre is at ``OUTPUT_BIN_CENTER`` (x = 0.20 m, y = 0, in front of
the robot's body, where both arms reach). ``pick`` takes parts there. What lies in it is not
observed.

``observe_ground_truth()`` stands in for perception until the camera pipeline is used: the
simulator's objects as ``PerceivedObject`` records (``source="sim_ground_truth"``). A part held
in a gripper is still reported (a camera sees it), with the label ``held by gripper r``.

``save_state(path)`` / ``SimCell.load_state(path)`` keep the world between processes (see
``semmem.sim.state``); ``snapshot(path)`` writes a small PNG (``semmem.sim.snapshot``).
"""

from __future__ import annotations

import contextlib
from collections.abc import Mapping
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from semmem.records import PerceivedObject, SceneSpec
from semmem.sim.colors import RGBA, ontology_colors, rgba_of
from semmem.sim.faults import FaultPlan, SkillPhase
from semmem.sim.geometry import quat_to_rpy, rpy_to_quat
from semmem.sim.parts import (
    UNKNOWN_TYPES,
    PartModel,
    has_model,
    open_container,
    part_model,
    spawn_model,
    spawn_table,
)
from semmem.sim.physics import PhysicsSettings, configure, connect
from semmem.sim.robot import YuMi
from semmem.sim.yumi_model import ARMS

OUTPUT_BIN_CENTER = (0.20, 0.0)
OUTPUT_BIN_EXTENTS = (0.12, 0.16, 0.05)
OUTPUT_BIN_WALL = 0.003
OUTPUT_BIN_RGBA = (0.25, 0.25, 0.28, 1.0)
DEFAULT_PART_COLOR = "gray"
SETTLE_TIME = 0.2
"""Simulated seconds the parts are left to settle when a cell is built."""


@dataclass
class CellObject:
    """One object of the scene as the cell built it.

    Attributes:
        key: the cell's own name for it (``obj_1``…; not a scene individual name).
        body: the PyBullet body id.
        model: the part model it was built from.
        type_name: the record's type (class local name), ``NewObject`` for an unknown one.
        color: the colour term it was built with.
        size: the record's size term, or None.
        shape: the record's shape term, or None.
        rgba: the colour it has.
        built_as: for a learned type built as its stand-in's model, that type; else None.
    """

    key: str
    body: int
    model: PartModel
    type_name: str
    color: str | None
    size: str | None
    shape: str | None
    rgba: RGBA
    built_as: str | None = None


@dataclass
class SimCell:
    """A PyBullet client holding the cell; build it with ``from_scene`` or ``load_state``."""

    client_id: int
    robot: YuMi
    table: int
    output_bin: int
    settings: PhysicsSettings
    seed: int = 0
    sim_time: float = 0.0
    objects: dict[str, CellObject] = field(default_factory=dict)
    held: dict[str, str | None] = field(default_factory=lambda: {arm: None for arm in ARMS})
    colors: Mapping[str, RGBA] = field(default_factory=dict)
    rng: np.random.Generator = field(default_factory=lambda: np.random.default_rng(0))
    stand_ins: dict[str, str] = field(default_factory=dict)
    faults: FaultPlan | None = None
    """Faults to inject while skills run (tests and benchmarks only; None: none)."""
    _next_key: int = 1

    # -- building ----------------------------------------------------------------------------

    @classmethod
    def empty(
        cls,
        *,
        seed: int = 0,
        gui: bool = False,
        colors: Mapping[str, RGBA] | None = None,
        settings: PhysicsSettings | None = None,
        faults: FaultPlan | None = None,
    ) -> SimCell:
        """A cell with its table, output bin and robot, and no parts."""
        settings = settings or PhysicsSettings()
        client = connect(gui)
        configure(client, settings)
        table = spawn_table(client)
        bin_model = _output_bin_model()
        output_bin = spawn_model(
            client,
            bin_model,
            OUTPUT_BIN_RGBA,
            (*OUTPUT_BIN_CENTER, OUTPUT_BIN_EXTENTS[2] / 2),
            fixed=True,
        )
        robot = YuMi.load(client)
        return cls(
            client_id=client,
            robot=robot,
            table=table,
            output_bin=output_bin,
            settings=settings,
            seed=seed,
            colors=dict(colors) if colors is not None else ontology_colors(),
            rng=np.random.default_rng(seed),
            faults=faults,
        )

    @classmethod
    def from_scene(
        cls,
        spec: SceneSpec,
        *,
        seed: int = 0,
        gui: bool = False,
        colors: Mapping[str, RGBA] | None = None,
        settings: PhysicsSettings | None = None,
        stand_ins: Mapping[str, str] | None = None,
        faults: FaultPlan | None = None,
    ) -> SimCell:
        """Build the cell of a scene: table, output bin, robot and one part per record.

        Args:
            spec: the scene; its records' positions are in the robot base frame.
            seed: seeds the cell's random generator (``cell.rng``).
            gui: open a PyBullet window instead of running headless.
            colors: colour term → RGBA; the ontology's ``srgb`` values by default.
            settings: physics settings; those measured in docs/physics.md by default.
            stand_ins: for types learned in dialogue (which have no model of their own), the
                type whose model a record without dimensions is built as (``part_model``).
            faults: faults to inject while skills run (``semmem.sim.faults``); None: none.

        Raises:
            SimulationError: a record's type or colour is not one the cell knows.
        """
        cell = cls.empty(seed=seed, gui=gui, colors=colors, settings=settings, faults=faults)
        cell.stand_ins = dict(stand_ins or {})
        try:
            for record in spec.objects:
                cell.add_record(record)
            cell.run(SETTLE_TIME)
        except BaseException:
            cell.close()
            raise
        return cell

    def add_record(self, record: PerceivedObject) -> CellObject:
        """Build one scene record as a part resting on the table."""
        type_name = "NewObject" if record.type in UNKNOWN_TYPES else str(record.type)
        stand_in = self.stand_ins.get(type_name)
        model = part_model(
            record.type, record.size, shape=record.shape, dimensions=record.dimensions,
            stand_in=stand_in,
        )
        built_as = stand_in if not has_model(type_name) and record.dimensions is None else None
        color = record.color or (None if type_name == "NewObject" else DEFAULT_PART_COLOR)
        rgba = rgba_of(color, self.colors) if color else (0.6, 0.6, 0.6, 1.0)
        x, y = float(record.position[0]), float(record.position[1])
        position = (x, y, model.extents[2] / 2)
        return self.add_object(
            model,
            type_name=type_name,
            color=color,
            size=record.size,
            shape=record.shape,
            rgba=rgba,
            position=position,
            quaternion=rpy_to_quat((0.0, 0.0, float(record.orientation[2]))),
            built_as=built_as,
        )

    def add_object(
        self,
        model: PartModel,
        *,
        type_name: str,
        color: str | None,
        size: str | None,
        shape: str | None,
        rgba: RGBA,
        position: tuple[float, float, float],
        quaternion: tuple[float, float, float, float],
        key: str | None = None,
        built_as: str | None = None,
    ) -> CellObject:
        """Create a body of ``model`` at an exact pose and keep it as a scene object."""
        import pybullet as p

        body = spawn_model(self.client_id, model, rgba, position)
        p.resetBasePositionAndOrientation(
            body, position, quaternion, physicsClientId=self.client_id
        )
        if key is None:
            key = f"obj_{self._next_key}"
        self._next_key = max(self._next_key, int(key.rsplit("_", 1)[-1]) + 1)
        obj = CellObject(key, body, model, type_name, color, size, shape, rgba, built_as)
        self.objects[key] = obj
        return obj

    # -- stepping ----------------------------------------------------------------------------

    def step(self, n: int = 1) -> None:
        """Advance the physics by ``n`` steps."""
        import pybullet as p

        for _ in range(n):
            p.stepSimulation(physicsClientId=self.client_id)
        self.sim_time += n * self.settings.time_step

    def reached(self, phase: SkillPhase, arm: str) -> None:
        """A skill says where it is; the cell's fault plan, if it has one, may strike now."""
        if self.faults is not None:
            self.faults.at(phase, self, arm)

    def run(self, seconds: float) -> None:
        """Advance the physics by ``seconds`` of simulated time (motors keep their targets)."""
        self.step(max(1, round(seconds / self.settings.time_step)))

    # -- what is where -----------------------------------------------------------------------

    def object_pose(self, key: str) -> tuple[np.ndarray, tuple[float, float, float, float]]:
        """The ground-truth pose of a scene object: bounding-box centre and quaternion."""
        import pybullet as p

        position, quat = p.getBasePositionAndOrientation(
            self.objects[key].body, physicsClientId=self.client_id
        )
        return np.asarray(position), tuple(quat)

    def lowest_point(self, key: str) -> float:
        """The height of a scene object's lowest point (its axis-aligned bounding box)."""
        import pybullet as p

        low, _ = p.getAABB(self.objects[key].body, physicsClientId=self.client_id)
        return float(low[2])

    def object_of_body(self, body: int) -> CellObject | None:
        """The scene object of a body id, or None (table, bin, robot)."""
        return next((o for o in self.objects.values() if o.body == body), None)

    def in_output_bin(self, key: str) -> bool:
        """Whether a scene object lies inside the output bin."""
        position, _ = self.object_pose(key)
        (cx, cy), (ex, ey, ez) = OUTPUT_BIN_CENTER, OUTPUT_BIN_EXTENTS
        return bool(
            abs(position[0] - cx) < ex / 2
            and abs(position[1] - cy) < ey / 2
            and position[2] < ez + 0.01
        )

    def holder_of(self, key: str) -> str | None:
        """The arm whose gripper holds the object, or None."""
        return next((arm for arm, held in self.held.items() if held == key), None)

    def observe_ground_truth(self) -> list[PerceivedObject]:
        """The scene objects as the simulator has them, as perceived records.

        Leaves out the robot, the table, the output bin and what lies in the output bin. The
        position is the bounding-box centre (robot base frame), the orientation roll, pitch,
        yaw, the dimensions the model's extents; colour and size are the terms the object was
        built with.
        """
        out = []
        for key, obj in self.objects.items():
            if self.in_output_bin(key):
                continue
            position, quat = self.object_pose(key)
            holder = self.holder_of(key)
            out.append(
                PerceivedObject(
                    position=tuple(round(float(v), 5) for v in position),  # type: ignore[arg-type]
                    type=obj.type_name,
                    color=obj.color,
                    size=obj.size,
                    shape=obj.shape,
                    orientation=tuple(round(v, 4) for v in quat_to_rpy(quat)),  # type: ignore[arg-type]
                    dimensions=tuple(round(v, 5) for v in obj.model.extents),  # type: ignore[arg-type]
                    confidence=1.0,
                    label=f"held by gripper {holder}" if holder else None,
                    source="sim_ground_truth",
                )
            )
        return out

    # -- persistence, images, closing ---------------------------------------------------------

    def save_state(self, path: Path) -> None:
        """Write the world's state (objects, poses, robot joints, what is held) to ``path``."""
        from semmem.sim.state import save_cell

        save_cell(self, path)

    @classmethod
    def load_state(cls, path: Path, *, gui: bool = False) -> SimCell:
        """Rebuild a cell saved by ``save_state``.

        Raises:
            SimulationError: the file is missing or not a saved cell.
        """
        from semmem.sim.state import load_cell

        return load_cell(cls, path, gui=gui)

    def snapshot(self, path: Path, *, width: int = 320, height: int = 240) -> None:
        """Write a PNG image of the cell (rendered now, small)."""
        from semmem.sim.snapshot import write_snapshot

        write_snapshot(self.client_id, path, width=width, height=height)

    def close(self) -> None:
        """Disconnect the PyBullet client (idempotent)."""
        import pybullet as p

        if self.client_id >= 0:
            with contextlib.suppress(p.error):
                p.disconnect(physicsClientId=self.client_id)
            self.client_id = -1

    def __enter__(self) -> SimCell:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


def _output_bin_model() -> PartModel:
    """The output bin: an open box, 3 mm walls."""
    return open_container("OutputBin", OUTPUT_BIN_EXTENTS, OUTPUT_BIN_WALL)
