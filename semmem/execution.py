"""Executing plans in the simulated cell, and observing it afterwards.

``SimExecutor`` owns one ``SimCell``: built from a scene, or continued from the state saved
beside the memory by the previous run. Skills come from the registry by the name the ontology
gives; they act on the pose the scene graph holds. Observation goes through perception when
it is available (``perceiver``), else through the simulator's object states, named as such.
"""

from __future__ import annotations

import logging
import sys
import time
from collections.abc import Mapping
from dataclasses import replace
from pathlib import Path
from typing import Any

from semmem.actions.base import SkillOutcome, SkillRequest
from semmem.actions.registry import SkillRegistry
from semmem.errors import MissingDependencyError, SemmemError, SimulationError
from semmem.grounding.model import PlannedStep
from semmem.memory.vocabulary import Vocabulary
from semmem.noise import quiet_import
from semmem.records import PerceivedObject, SceneObject, SceneSpec

log = logging.getLogger("semmem")
DEFAULT_SOLID = 0.03
"""Edge of the solid a learned type with no known geometry is built as, metres."""


class SimExecutor:
    """Runs planned steps in a simulated YuMi cell.

    Args:
        state_path: where the cell's state is kept between runs.
        scene: build a new cell from this scene (None: continue the saved cell, or build one
            from ``fallback_scene``).
        fallback_scene: the scene to build from when there is no saved state.
        registry: the skills.
        seed: the simulator's random seed.
        gui: open a PyBullet window (needs a display).
        snapshot_dir: write before/after PNG images of the cell there.
        perceiver: perception to observe with (None: the simulator's object states).
        vocabulary: the memory's prior knowledge: types learned in dialogue are built as the
            solids they were seen as, or as their nearest ancestor with a model
            (``buildable_scene``).
        faults: faults to inject while skills run (``semmem.sim.faults.FaultPlan``; tests and
            benchmarks only); None: none.
    """

    def __init__(self, state_path: Path, *, scene: SceneSpec | None, fallback_scene: SceneSpec,
                 registry: SkillRegistry, seed: int = 0, gui: bool = False,
                 snapshot_dir: Path | None = None, perceiver: Any = None,
                 vocabulary: Vocabulary | None = None, faults: Any = None) -> None:
        try:
            quiet_import("pybullet")  # it prints its build time on stdout at import
            from semmem.sim.cell import SimCell
        except ImportError as exc:
            raise MissingDependencyError("pybullet", "sim") from exc
        self.state_path = state_path
        self.registry = registry
        self.snapshot_dir = snapshot_dir
        self.perceiver = perceiver
        self.description = "perception" if perceiver is not None else (
            "simulator object states, standing in for perception")
        built_from = scene or fallback_scene
        self._first_expected: list[PerceivedObject] | None = list(built_from.objects)
        self.unseen_notes: list[str] = []
        cell = None
        if scene is None and state_path.exists():
            try:
                cell = SimCell.load_state(state_path, gui=gui)
            except SimulationError as exc:  # a damaged state file: memory is the truth
                log.warning("the saved simulated cell %s cannot be used (%s); the cell is "
                            "built again from the scene graph", state_path, exc.message)
        if cell is None:
            buildable, stand_ins = (buildable_scene(built_from, vocabulary)
                                    if vocabulary is not None else (built_from, {}))
            cell = SimCell.from_scene(buildable, seed=seed, gui=gui, stand_ins=stand_ins)
        self.cell = cell
        self.cell.faults = faults
        self._shots = 0
        self._run: int | None = None
        self.snapshot("before")

    def begin_run(self) -> None:
        """Another run on this cell (kept open between runs): its snapshots take the next
        run number, starting with the cell as it is now."""
        self._run = None
        self._shots = 0
        self.unseen_notes = []
        self.snapshot("before")

    def execute(self, step: PlannedStep) -> SkillOutcome:
        request = SkillRequest(
            action=step.action, action_individual=step.action_individual, actor=step.actor,
            target=step.target, destination=step.destination, relation=step.relation,
            parameters=dict(step.parameters), keep_holding=step.keep_holding,
            obstacles=step.obstacles,
        )
        started = time.perf_counter()
        try:
            skill = self.registry.get(step.skill)
            return skill.run(self.cell, request)
        except SemmemError as exc:
            return SkillOutcome(success=False, message=str(exc), cause="error",
                                wall_time=time.perf_counter() - started)

    def observe(self, expected: Mapping[str, PerceivedObject] | None = None) -> SceneSpec:
        """Perceive the cell; what of ``expected`` (by name; the scene the cell was built
        from at the first call) the camera does not see is in ``unseen_notes`` with the
        reason (on standard error too at the first call, before any instruction)."""
        if self.perceiver is None:
            records = self.cell.observe_ground_truth()
            return SceneSpec(objects=tuple(records), robot="YuMi", origin=self.description)
        first = expected is None
        names: list[str | None] = list(expected) if expected is not None else []
        stated = list(expected.values()) if expected is not None else (self._first_expected or [])
        names += [None] * (len(stated) - len(names))
        self._first_expected = None
        result = self.perceiver.perceive(self.perceiver.camera.render(self.cell.client_id))
        self.unseen_notes = ["not seen by the camera: " + u.describe(names[u.index])
                             for u in self.perceiver.unseen(stated, result)]
        if first:
            for note in self.unseen_notes:
                print(f"semmem: {note}", file=sys.stderr)
        return SceneSpec(objects=tuple(result.objects), robot="YuMi", origin=self.description)

    def measure(self, obj: SceneObject) -> Any:
        """What the camera measures of a scene object now (``perception.learned.measure``:
        its view, estimated shape and extents), or None without perception or when the
        camera sees nothing there."""
        if self.perceiver is None:
            return None
        from semmem.perception.learned import measure

        result = self.perceiver.perceive(self.perceiver.camera.render(self.cell.client_id))
        dims = obj.dimensions or (0.0, 0.0, 0.0)
        return measure(self.perceiver, result, obj.position,
                       radius=max(0.02, 0.5 * min(dims[0], dims[1])))

    def snapshot(self, label: str) -> None:
        """Keep a PNG of the cell, at the perception camera's resolution, named
        ``<run>-<n>-<label>.png``: every run gets the next run number, so a later run never
        overwrites an earlier one's pictures."""
        if self.snapshot_dir is None:
            return
        from semmem.sim.camera import CellCamera

        self.snapshot_dir.mkdir(parents=True, exist_ok=True)
        if self._run is None:
            taken = [int(p.name.split("-", 1)[0]) for p in self.snapshot_dir.glob("*-*.png")
                     if p.name.split("-", 1)[0].isdigit()]
            self._run = max(taken, default=0) + 1
        self._shots += 1
        camera = CellCamera()
        self.cell.snapshot(self.snapshot_dir / f"{self._run:03d}-{self._shots:02d}-{label}.png",
                           width=camera.width, height=camera.height)

    def save(self) -> None:
        self.cell.save_state(self.state_path)

    def close(self) -> None:
        self.cell.close()


def buildable_scene(spec: SceneSpec, vocab: Vocabulary) -> tuple[SceneSpec, dict[str, str]]:
    """The scene as the simulated cell can build it, whatever the memory learned.

    A record of a type the cell has no model of (one learned in dialogue) keeps its
    dimensions and shape (what perception saw); without dimensions it takes the geometry its
    type (or an ancestor) was seen with (its observed recognition signatures); else it is
    built as its nearest ancestor that has a model (the stand-in: ``Nut`` for a kind of
    nut); else as a 30 mm solid. Nothing learned makes the cell refuse to start.

    Returns:
        The records to build and the stand-in of each learned type.
    """
    from semmem.sim.parts import UNKNOWN_TYPES, has_model

    records = []
    stand_ins: dict[str, str] = {}
    for record in spec.objects:
        name = record.type
        if name in UNKNOWN_TYPES or has_model(name) or name not in vocab.parents:
            records.append(record)
            continue
        assert name is not None
        stand_in = next((c for c in vocab.ancestors(name) if has_model(c)), None)
        if stand_in is not None:
            stand_ins[name] = stand_in
        if record.dimensions is None:
            seen = _seen_geometry(name, vocab)
            if seen is not None:
                shape, dims = seen
                record = replace(record, dimensions=dims, shape=record.shape or shape)
            elif stand_in is None:
                log.warning("%s has neither dimensions nor a type with a model: the cell "
                            "builds it as a %d mm solid", name, round(DEFAULT_SOLID * 1000))
                record = replace(record, dimensions=(DEFAULT_SOLID,) * 3)
        records.append(record)
    return replace(spec, objects=tuple(records)), stand_ins


def _seen_geometry(type_name: str, vocab: Vocabulary
                   ) -> tuple[str | None, tuple[float, float, float]] | None:
    """The shape and extents (long, short, height) a type, or its nearest ancestor, was seen
    with (``seen_geometry`` of its observed signatures)."""
    from semmem.memory.signatures import seen_geometry

    for cls in vocab.ancestors(type_name):
        seen = vocab.signatures_of(cls, observed_only=True)
        if seen:
            return seen_geometry(seen)
    return None
