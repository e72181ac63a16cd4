"""Keeping memory current from a camera: perceive the cell at a rate, merge every frame.

``SceneWatcher`` runs the perception-to-memory loop. Every period it takes a frame from its
source (any callable that returns a ``SceneSpec``: the simulated cell's camera through
perception, the simulator's object states, a real camera's pipeline), merges it into the
store with ``load_scene`` (only what changed is validated and written, see
``semmem.memory.scene_update``), and records what each frame cost. It keeps to the rate when
the work allows and reports the rate it held: a frame that takes longer than the period starts
the next one at once, late; frames are never queued up. A frame that fails the shapes (or
loses the race with another process three times) changes nothing and is reported; the loop
goes on.

``watch_cell`` wires the loop to a simulated cell, ``watch_store`` to the simulated cell of a
memory (``semmem.Memory.watch``), ``watch_memory`` opens the memory first (``semmem watch``).
"""

from __future__ import annotations

import statistics
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from enum import StrEnum
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from semmem.errors import BadInputError, SceneConflictError, ValidationError
from semmem.memory.scene_update import load_scene
from semmem.memory.store import KnowledgeStore
from semmem.memory.validation import Validator
from semmem.records import SceneSpec

if TYPE_CHECKING:
    from semmem.app import MemoryOptions


class FrameOutcome(StrEnum):
    """What became of one frame."""

    MERGED = "merged"      # the memory holds what the frame saw
    REFUSED = "refused"    # a record failed the shapes: nothing was written
    CONFLICT = "conflict"  # another process kept changing the scene: nothing was written


@dataclass(frozen=True)
class FrameReport:
    """One frame of the loop.

    Attributes:
        index: 0 for the first frame.
        at_s: when it started, seconds after the loop began.
        late_s: how much later than its slot it started.
        observe_s: the time to take the frame (render and perceive, or read the states).
        update_s: the time to merge it into memory.
        outcome: merged, refused or conflict.
        added, updated, removed: the individuals the frame added, changed and removed.
        objects: the objects in the scene graph after it.
        message: why it was refused, or empty.
    """

    index: int
    at_s: float
    late_s: float
    observe_s: float
    update_s: float
    outcome: FrameOutcome
    added: int = 0
    updated: int = 0
    removed: int = 0
    objects: int = 0
    message: str = ""

    def to_json(self) -> dict[str, Any]:
        return {"kind": "frame", "index": self.index, "at_s": round(self.at_s, 4),
                "late_s": round(self.late_s, 4), "observe_ms": round(self.observe_s * 1e3, 3),
                "update_ms": round(self.update_s * 1e3, 3), "outcome": str(self.outcome),
                "added": self.added, "updated": self.updated, "removed": self.removed,
                "objects": self.objects, "message": self.message}

    def describe(self) -> str:
        what = (f"{self.updated} changed, {self.added} new, {self.removed} gone; "
                f"{self.objects} objects" if self.outcome is FrameOutcome.MERGED
                else f"{self.outcome}: {self.message}")
        return (f"frame {self.index + 1} at {self.at_s:.2f} s: {what}; observe "
                f"{self.observe_s * 1e3:.1f} ms, update {self.update_s * 1e3:.1f} ms")


@dataclass
class WatchReport:
    """What the loop did: the rate asked, the rate held, and every frame (``interrupted``:
    stopped by Ctrl-C)."""

    rate_hz: float
    frames: list[FrameReport] = field(default_factory=list)
    elapsed_s: float = 0.0
    interrupted: bool = False

    @property
    def held_hz(self) -> float:
        """Frames per second over the whole run (from the first frame's start to the end of
        the last period)."""
        return len(self.frames) / self.elapsed_s if self.elapsed_s > 0 else 0.0

    @property
    def late_frames(self) -> int:
        """Frames that started more than half a period after their slot."""
        return sum(f.late_s > 0.5 / self.rate_hz for f in self.frames)

    @property
    def possible_hz(self) -> float:
        """The rate the work of a median frame would allow."""
        work = [f.observe_s + f.update_s for f in self.frames]
        return 1.0 / statistics.median(work) if work and statistics.median(work) > 0 else 0.0

    def to_json(self) -> dict[str, Any]:
        def stats(values: list[float]) -> dict[str, float]:
            if not values:
                return {"median_ms": 0.0, "p95_ms": 0.0}
            return {"median_ms": round(statistics.median(values) * 1e3, 3),
                    "p95_ms": round(float(np.percentile(values, 95)) * 1e3, 3)}

        counts = {o: sum(f.outcome is o for f in self.frames) for o in FrameOutcome}
        return {"kind": "summary", "frames": len(self.frames), "rate_hz": self.rate_hz,
                "held_hz": round(self.held_hz, 3), "possible_hz": round(self.possible_hz, 1),
                "late_frames": self.late_frames, "elapsed_s": round(self.elapsed_s, 3),
                "interrupted": self.interrupted,
                "merged": counts[FrameOutcome.MERGED], "refused": counts[FrameOutcome.REFUSED],
                "conflicts": counts[FrameOutcome.CONFLICT],
                "observe": stats([f.observe_s for f in self.frames]),
                "update": stats([f.update_s for f in self.frames]),
                "changes": sum(f.added + f.updated + f.removed for f in self.frames)}

    def describe(self) -> str:
        doc = self.to_json()
        return (f"held {doc['held_hz']:.2f} Hz of {self.rate_hz:g} Hz asked over "
                f"{doc['frames']} frames ({doc['late_frames']} late, {doc['refused']} refused, "
                f"{doc['conflicts']} conflicts); observe median {doc['observe']['median_ms']:.1f}"
                f" ms, update median {doc['update']['median_ms']:.1f} ms (p95 "
                f"{doc['update']['p95_ms']:.1f}); the work allows about "
                f"{doc['possible_hz']:.0f} Hz")


class SceneWatcher:
    """The perception-to-memory loop.

    Args:
        store: the memory to keep current.
        validator: the shapes the frames' records are checked against.
        observe: takes one frame.
        rate_hz: frames per second wanted.
        keep_unseen: keep individuals a frame does not show (a camera that sees part of the
            cell); default: a frame is the whole cell, what it does not show is gone.
        clock: seconds, monotonic (for tests).
        sleep: waits (for tests).

    Raises:
        BadInputError: the rate is not a positive number.
    """

    def __init__(self, store: KnowledgeStore, validator: Validator,
                 observe: Callable[[], SceneSpec], *, rate_hz: float,
                 keep_unseen: bool = False, clock: Callable[[], float] = time.perf_counter,
                 sleep: Callable[[float], None] = time.sleep) -> None:
        if not rate_hz > 0 or rate_hz == float("inf"):
            raise BadInputError(f"expected a rate above 0 frames per second; got {rate_hz!r}")
        self.store = store
        self.validator = validator
        self.observe = observe
        self.rate_hz = float(rate_hz)
        self.keep_unseen = keep_unseen
        self.clock = clock
        self.sleep = sleep

    def frame(self, index: int = 0, at_s: float = 0.0, late_s: float = 0.0) -> FrameReport:
        """Take one frame and merge it."""
        started = self.clock()
        spec = self.observe()
        observed = self.clock()
        try:
            change = load_scene(self.store, spec, self.validator, keep_unseen=self.keep_unseen)
        except (ValidationError, SceneConflictError) as exc:
            outcome = (FrameOutcome.REFUSED if isinstance(exc, ValidationError)
                       else FrameOutcome.CONFLICT)
            return FrameReport(index, at_s, late_s, observed - started, self.clock() - observed,
                               outcome, message=_first_problem(exc))
        updated = self.clock()
        return FrameReport(index, at_s, late_s, observed - started, updated - observed,
                           FrameOutcome.MERGED, added=len(change.add),
                           updated=len(change.update), removed=len(change.remove),
                           objects=len(self.store.scene().objects))

    def run(self, *, frames: int | None = None, duration_s: float | None = None,
            on_frame: Callable[[FrameReport], None] | None = None) -> WatchReport:
        """Watch until ``frames`` were taken or ``duration_s`` passed (neither: until
        interrupted, Ctrl-C); returns the report.

        Raises:
            BadInputError: ``frames`` below 1 or ``duration_s`` not above 0.
        """
        if frames is not None and frames < 1:
            raise BadInputError(f"expected at least 1 frame; got {frames}")
        if duration_s is not None and not duration_s > 0:
            raise BadInputError(f"expected a duration above 0 s; got {duration_s}")
        period = 1.0 / self.rate_hz
        report = WatchReport(self.rate_hz)
        begin = self.clock()
        due = 0.0  # when the next frame is due, seconds after begin
        try:
            while frames is None or len(report.frames) < frames:
                now = self.clock() - begin
                if duration_s is not None and now >= duration_s:
                    break
                if now < due:
                    self.sleep(due - now)
                    now = self.clock() - begin
                late = max(0.0, now - due)
                if late > period:  # fallen behind: keep the rate from here, do not catch up
                    due = now
                frame = self.frame(len(report.frames), now, late)
                report.frames.append(frame)
                if on_frame is not None:
                    on_frame(frame)
                due += period
        except KeyboardInterrupt:
            report.interrupted = True
        end = self.clock() - begin
        report.elapsed_s = max(end, due) if report.frames else end
        return report


def _first_problem(exc: ValidationError | SceneConflictError) -> str:
    problems = getattr(exc, "problems", None) or []
    return f"{exc.message}: {problems[0]}" if problems else exc.message


@dataclass(frozen=True)
class CellWatch:
    """What ``semmem watch`` was told: the rate, how long, and how the cell is seen."""

    rate_hz: float = 10.0
    frames: int | None = None
    duration_s: float | None = None
    ground_truth: bool = False
    seed: int = 0
    disturb: int = 0
    step_m: float = 0.01


def watch_cell(store: KnowledgeStore, validator: Validator, executor: Any, watch: CellWatch,
               on_frame: Callable[[FrameReport], None] | None = None) -> WatchReport:
    """Watch a simulated cell (``semmem.execution.SimExecutor``) and keep ``store`` current.

    With ``watch.disturb`` > 0, that many parts of the cell are moved by up to ``step_m`` in
    the table plane before each frame (a stand-in for a person or a conveyor moving parts;
    seeded by ``watch.seed``), so that the memory has something to follow.
    """
    from semmem.sim.disturb import nudge_parts

    rng = np.random.default_rng(watch.seed)

    def observe() -> SceneSpec:
        if watch.disturb:
            nudge_parts(executor.cell, rng, watch.disturb, watch.step_m)
        return executor.observe()

    watcher = SceneWatcher(store, validator, observe, rate_hz=watch.rate_hz)
    return watcher.run(frames=watch.frames, duration_s=watch.duration_s, on_frame=on_frame)


def watch_memory(memory: MemoryOptions, watch: CellWatch, *, scene: Path | None = None,
                 on_frame: Callable[[FrameReport], None] | None = None) -> WatchReport:
    """``semmem watch``: open the memory (``OpenMemory``, as the API and the shell do), watch
    its simulated cell (``watch_store``)."""
    from semmem.open_memory import OpenMemory

    with OpenMemory(memory) as opened:
        return watch_store(opened.store, memory, watch, scene=scene, on_frame=on_frame)


def watch_store(store: KnowledgeStore, memory: MemoryOptions, watch: CellWatch, *,
                scene: Path | SceneSpec | None = None,
                on_frame: Callable[[FrameReport], None] | None = None) -> WatchReport:
    """Watch the simulated cell of a memory and keep the memory (``store``) current.

    The cell is the one ``semmem run`` uses: built from ``scene`` (which is loaded into the
    memory first), else continued from the state saved beside the memory, else built from the
    scene in memory or the demo cell. It is looked at once before the loop starts (what a
    first frame costs, perception's start-up included, is not part of the rate), and its state
    is saved again at the end, so that the memory and the cell agree for the next command.
    """
    from semmem.actions.registry import SkillRegistry
    from semmem.app import reset_sim_state, validator
    from semmem.memory.scenefile import read_scene_file
    from semmem.runner import cell_executor, demo_scene, has_scene, perceiver_of

    spec = read_scene_file(scene) if isinstance(scene, Path) else scene
    check = validator()
    if spec is not None or not has_scene(store):
        load_scene(store, spec or demo_scene(), check)
        reset_sim_state(memory)
    executor = cell_executor(memory, store, SkillRegistry.from_entry_points(),
                             fresh=spec is not None, seed=watch.seed,
                             perceiver=None if watch.ground_truth else perceiver_of(store))
    try:
        load_scene(store, executor.observe(), check)  # the first look, before the clock
        return watch_cell(store, check, executor, watch, on_frame)
    finally:
        executor.save()
        executor.close()
