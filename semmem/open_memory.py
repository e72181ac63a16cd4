"""One memory kept open in a process: the path that ``semmem.Memory``, ``semmem run``,
``semmem shell`` and ``semmem serve`` share.

``OpenMemory`` holds what opening a memory costs: the store (with its vocabulary, lexicon and
scene snapshot, which the store keeps current from its own changes), the skill registry, the
SHACL validator, and, once a simulated run asked for it, the simulated cell and its
perception. Instructions run on it one after another, and nothing is read again unless it
changed:

- the ontology file: before every operation the store looks at it (size, modification time,
  and the content hash when those changed) and reloads it only when it changed — an edit in
  Protégé is picked up by the next instruction, with the checks an opening runs;
- the scene graph: by its revision (``KnowledgeStore.scene``), so that another process's
  change is read and this process's own are applied in place;
- the simulated cell: kept between simulated runs with the same settings, and built again
  when another process changed the cell's state file beside the memory (or removed it by
  loading a scene).

An ``OpenMemory`` is used by one thread at a time (the service serialises its requests).
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any, cast

from semmem.actions.registry import SkillRegistry
from semmem.activity import Activity, no_activity
from semmem.app import MemoryOptions, open_store, require_display, reset_sim_state
from semmem.app import validator as shapes_validator
from semmem.dialogue.channels import Dialogue, NoInput
from semmem.memory.changes import SceneChange
from semmem.memory.files import file_state
from semmem.memory.store import KnowledgeStore

if TYPE_CHECKING:
    from semmem.memory.validation import Validator
from semmem.records import SceneSpec
from semmem.session import RunResult, Session, run_all

Progress = Callable[[int, int], None]


@dataclass(frozen=True)
class CellSettings:
    """How the simulated cell of a run is built and observed (``semmem run``'s options)."""

    seed: int = 0
    gui: bool = False
    snapshot_dir: Path | None = None
    ground_truth: bool = False


@dataclass
class _KeptCell:
    executor: Any  # semmem.execution.SimExecutor
    settings: CellSettings
    state: tuple[int, int, int] | None  # the state file as this process last saved it
    perception_version: str | None


class OpenMemory:
    """A memory opened once and used for many operations.

    Args:
        options: where the memory is (``--memory``/``--ontology`` or ``--store``, cell).
        registry: the skills (default: the installed ``semmem.skills`` entry points).
        validator: the SHACL validator (default: the packaged shapes).
        progress: called with (done, total) while perception builds its template database.
        activity: says what takes long (``semmem.activity``; default: nothing is shown).

    Raises:
        SemmemError: the memory cannot be opened (corrupt file, bad ontology, server down …).
    """

    def __init__(self, options: MemoryOptions, *, registry: SkillRegistry | None = None,
                 validator: Validator | None = None, progress: Progress | None = None,
                 activity: Activity = no_activity) -> None:
        self.options = options
        self.registry = registry or SkillRegistry.from_entry_points()
        self._validator = validator
        self.progress = progress
        self.activity = activity
        self.store: KnowledgeStore = open_store(options, self.registry)
        self.last_action: str | None = None  # the previous instruction's action
        self._cell: _KeptCell | None = None

    @property
    def validator(self) -> Validator:
        """The SHACL validator (of the packaged shapes unless one was given), made when a
        record is first to be checked."""
        if self._validator is None:
            self._validator = shapes_validator()
        return self._validator

    def _lazy_validator(self) -> Validator:
        """The validator for a session, made only if the session checks a record or learns
        (an instruction planned on the scene in memory checks nothing)."""
        return cast("Validator", _ValidatorOnUse(self))

    # ------------------------------------------------------------------ instructions
    def run(self, instructions: Sequence[str], *, scene: str | Path | SceneSpec | None = None,
            simulate: bool = True, dialogue: Dialogue | None = None,
            cell: CellSettings | None = None) -> list[RunResult]:
        """Run instructions in order, each on the scene the previous one left, as ``semmem
        run`` does: the scene given (else the memory's, else the demo cell), the simulated
        cell built or continued and perceived when ``simulate``; instructions after one that
        did not end ``done`` come back ``skipped``.

        Raises:
            SemmemError: bad input (an unreadable scene, ``--gui`` without a display …).
        """
        from semmem.memory.scenefile import read_scene_file
        from semmem.runner import demo_scene, demonstrator, has_scene, with_skipped

        settings = cell or CellSettings()
        require_display(settings.gui and simulate)
        spec = read_scene_file(scene) if isinstance(scene, str | Path) else scene
        self.refresh()
        if spec is not None:
            self.load_scene(spec)
        elif not has_scene(self.store):
            self.load_scene(demo_scene())
        executor = None
        if simulate:
            from semmem.memory.sightings import load_observation

            with self.activity("building and perceiving the simulated cell"):
                executor = self._executor(settings, fresh=spec is not None)
                load_observation(self.store, executor.observe(), self.validator)
        session = Session(self.store, self._lazy_validator(), dialogue or NoInput(),
                          executor=executor,
                          demonstrator=demonstrator(self.options, self.store, self.registry,
                                                    settings.seed, executor),
                          activity=self.activity)
        session.last_action = self.last_action
        try:
            return with_skipped(run_all(session, instructions), list(instructions))
        finally:
            self.last_action = session.last_action
            if executor is not None:
                self._end_cell_run()

    def session(self, dialogue: Dialogue, *, simulate: bool,
                cell: CellSettings | None = None) -> Session:
        """A session on this memory for instructions one at a time (``semmem shell``): the
        scene is the memory's (else the demo cell), the simulated cell is kept open and
        perceived first when ``simulate``."""
        from semmem.runner import demo_scene, demonstrator, has_scene

        settings = cell or CellSettings()
        self.refresh()
        if not has_scene(self.store):
            self.load_scene(demo_scene())
        executor = None
        if simulate:
            from semmem.memory.sightings import load_observation

            with self.activity("building and perceiving the simulated cell"):
                executor = self._executor(settings, fresh=False)
                load_observation(self.store, executor.observe(), self.validator)
        return Session(self.store, self._lazy_validator(), dialogue, executor=executor,
                       demonstrator=demonstrator(self.options, self.store, self.registry,
                                                 settings.seed, executor),
                       activity=self.activity)

    def save_cell(self) -> None:
        """Keep the simulated cell's state beside the memory (after a shell's instructions)."""
        if self._cell is not None:
            self._end_cell_run(snapshot=False)

    # ------------------------------------------------------------------ scene
    def load_scene(self, spec: SceneSpec) -> SceneChange:
        """Validate a scene and merge it into the scene graph; the simulated cell starts
        afresh from it at the next simulated run; returns the change applied."""
        from semmem.memory.scene_update import load_scene

        self.refresh()
        report = load_scene(self.store, spec, self.validator)
        self.forget_cell()
        return report

    def clear_scene(self) -> None:
        """Empty the cell (the robot stays), as ``semmem scene clear``."""
        from semmem.runner import clear_scene

        self.refresh()
        clear_scene(self.store, self.options)
        self.forget_cell()

    def release_cell(self) -> None:
        """Close the simulated cell kept open (its state is saved beside the memory after
        every run), so that another user of the cell — ``watch`` — continues it from there."""
        self._close_cell()

    def forget_cell(self) -> None:
        """Drop the simulated cell (kept or saved): the next simulated run builds it from the
        scene graph."""
        self._close_cell()
        reset_sim_state(self.options)

    # ------------------------------------------------------------------ freshness
    def refresh(self) -> None:
        """Take what changed outside this process since the last operation: an edited
        ontology file is checked and reloaded (``OntologyError`` when it no longer passes;
        the memory keeps the knowledge it had)."""
        sync = getattr(self.store, "sync_prior", None)
        if sync is not None:
            sync()

    # ------------------------------------------------------------------ the simulated cell
    def _executor(self, settings: CellSettings, *, fresh: bool) -> Any:
        from semmem.runner import cell_executor

        kept = self._cell
        if kept is not None and (fresh or kept.settings != settings
                                 or kept.state != file_state(self._state_path())):
            self._close_cell()
            kept = None
        if kept is None:
            executor = cell_executor(self.options, self.store, self.registry, fresh=fresh,
                                     seed=settings.seed, gui=settings.gui,
                                     snapshot_dir=settings.snapshot_dir,
                                     perceiver=self._perceiver(settings))
            kept = self._cell = _KeptCell(executor, settings, None,
                                          self.store.prior_version())
        else:
            kept.executor.begin_run()
            if kept.perception_version != self.store.prior_version():
                kept.executor.perceiver = self._perceiver(settings)  # what was learned since
                kept.perception_version = self.store.prior_version()
        return kept.executor

    def _perceiver(self, settings: CellSettings) -> Any:
        from semmem.runner import perceiver_of

        return None if settings.ground_truth else perceiver_of(self.store, self.progress)

    def _end_cell_run(self, snapshot: bool = True) -> None:
        kept = self._cell
        if kept is None:
            return
        try:
            if snapshot:
                kept.executor.snapshot("after")
            kept.executor.save()
            kept.state = file_state(self._state_path())
        except BaseException:
            self._close_cell()
            raise

    def _state_path(self) -> Path:
        return self.options.sim_state_path()

    def _close_cell(self) -> None:
        kept, self._cell = self._cell, None
        if kept is not None:
            kept.executor.close()

    # ------------------------------------------------------------------ lifetime
    def close(self) -> None:
        """Close the simulated cell (its state is saved after every run) and the store."""
        try:
            self._close_cell()
        finally:
            self.store.close()

    def __enter__(self) -> OpenMemory:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()


class _ValidatorOnUse:
    """Stands for an ``OpenMemory``'s validator, which it makes at the first use."""

    def __init__(self, memory: OpenMemory) -> None:
        self._memory = memory

    def __getattr__(self, name: str) -> Any:
        return getattr(self._memory.validator, name)


__all__ = ["CellSettings", "OpenMemory"]
