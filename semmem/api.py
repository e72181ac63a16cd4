"""The Python API for integrators: ``semmem.Memory``.

One object per memory (an embedded memory file, or a cell on a SPARQL server) that runs
instructions, perceives, learns, exports and keeps a history, with typed results
(``RunResult``, ``SceneSpec``) — the same behaviour as the command line (docs/api.md)::

    import semmem

    with semmem.Memory.open("cell.sqlite3") as memory:
        result = memory.run("YuMi, pick the green nut!", simulate=False)
        assert result.status == "done"
        print(result.steps[0].target)          # nut_1
        memory.learn("pick the new object", answers=["sprocket is a part", "pick_nut"])
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from types import TracebackType
from typing import TYPE_CHECKING, Any

from semmem.app import MemoryOptions
from semmem.dialogue.channels import AcceptFirst, Dialogue, NoInput, Scripted
from semmem.errors import BadInputError
from semmem.memory.scenefile import parse_scene_text, read_scene_file
from semmem.memory.sightings import load_observation
from semmem.memory.store import KnowledgeStore
from semmem.open_memory import CellSettings, OpenMemory
from semmem.records import SceneObject, SceneSpec
from semmem.session import RunResult

if TYPE_CHECKING:
    from semmem.history import HistorySettings, UnusedTerm
    from semmem.memory.episodes import Episode
    from semmem.memory.experience import Experience
    from semmem.watch import FrameReport, WatchReport


@dataclass(frozen=True)
class HistoryEntry:
    """One instruction this ``Memory`` ran: what was said and how it ended."""

    instruction: str
    status: str
    targets: tuple[str, ...]
    learned: tuple[str, ...]


@dataclass
class Memory:
    """A semantic memory, opened for one cell. Use ``Memory.open``; close it (or use ``with``).

    The memory stays open between calls (``semmem.open_memory.OpenMemory``): its store,
    vocabulary, scene snapshot, validator and, after a simulated run, the simulated cell; an
    ontology file edited meanwhile (Protégé) is checked and reloaded by the next call.

    Attributes:
        options: where the memory is (file or server, cell).
        history: the instructions run through this object, in order.
    """

    options: MemoryOptions
    history: list[HistoryEntry] = field(default_factory=list)
    _open: OpenMemory | None = field(default=None, repr=False)

    @classmethod
    def open(cls, path: str | Path | None = None, *, store_url: str | None = None,
             update_url: str | None = None, cell: str = "default",
             ontology: str | Path | None = None) -> Memory:
        """Open (or create) a memory.

        Args:
            path: the memory file of the embedded store (default:
                ``$SEMMEM_HOME/memory.sqlite3``); not with ``store_url``.
            store_url: the query endpoint of a SPARQL 1.1 server instead.
            update_url: its update endpoint (default: ``/query`` -> ``/update``).
            cell: the cell whose scene graph is used.
            ontology: the memory's ontology file (default: beside the memory file).

        Raises:
            BadInputError: both ``path`` and ``store_url`` are given.
            SemmemError: the memory cannot be opened (corrupt file, server down …).
        """
        if path is not None and store_url is not None:
            raise BadInputError("expected a memory file or a store URL, not both")
        options = MemoryOptions(memory=Path(path) if path is not None else None,
                                ontology=Path(ontology) if ontology is not None else None,
                                store_url=store_url, update_url=update_url, cell=cell)
        return cls(options, _open=OpenMemory(options))

    @property
    def opened(self) -> OpenMemory:
        """The open memory behind this object (store, skills, validator, cell)."""
        if self._open is None:
            raise BadInputError("this Memory is closed; open it again with Memory.open")
        return self._open

    @property
    def store(self) -> KnowledgeStore:
        """The knowledge store (embedded or remote) behind this memory."""
        return self.opened.store

    # ------------------------------------------------------------------ instructions
    def run(self, *instructions: str, scene: str | Path | SceneSpec | None = None,
            simulate: bool = True, answers: Iterable[str] | None = None, yes: bool = False,
            seed: int = 0, dialogue: Dialogue | None = None) -> RunResult:
        """Run one instruction (or several, in order) and return the last result.

        See ``run_all`` for the arguments; ``run_all`` returns every result.
        """
        return self.run_all(instructions, scene=scene, simulate=simulate, answers=answers,
                            yes=yes, seed=seed, dialogue=dialogue)[-1]

    def run_all(self, instructions: Sequence[str], *, scene: str | Path | SceneSpec | None = None,
                simulate: bool = True, answers: Iterable[str] | None = None,
                yes: bool = False, seed: int = 0, dialogue: Dialogue | None = None
                ) -> list[RunResult]:
        """Run instructions in order, each on the scene the previous one left, as
        ``semmem run`` does (instructions after one that did not end ``done`` come back with
        status ``skipped``).

        Args:
            instructions: what the operator says.
            scene: a scene file, or a scene, to load first (default: the memory's scene, else
                the demo cell).
            simulate: run the skills in the simulated cell (False: plan only, like
                ``--no-sim``).
            answers: answers to the questions, in order (default: none; a question ends the
                run with ``needs_answer``).
            yes: accept the first proposal of every question.
            seed: the simulator's seed.
            dialogue: any answer channel (overrides ``answers`` and ``yes``).

        Raises:
            SemmemError: bad input (unreadable scene, --gui without display …).
        """
        if not instructions:
            raise BadInputError("expected at least one instruction")
        results = self.opened.run(list(instructions), scene=scene, simulate=simulate,
                                  dialogue=dialogue or _dialogue(answers, yes),
                                  cell=CellSettings(seed=seed))
        for r in results:
            self.history.append(HistoryEntry(
                instruction=r.instruction, status=r.status,
                targets=tuple(s.step.target.name for s in r.steps), learned=tuple(r.learned)))
        return results

    def learn(self, instruction: str, answers: Iterable[str], *, simulate: bool = False
              ) -> list[str]:
        """Run an instruction whose questions are answered by ``answers`` (an unknown object's
        type, an action's name …); returns what was learned (new types, synonyms, actions).

        Raises:
            BadInputError: the answers did not lead to anything learned (the result's
                message says why).
        """
        result = self.run(instruction, answers=list(answers), simulate=simulate)
        if not result.learned:
            raise BadInputError(f"nothing was learned from {instruction!r} "
                                f"(status {result.status}): {result.message or result.question}")
        return list(result.learned)

    # ------------------------------------------------------------------ scene
    def perceive(self, scene: str | Path | SceneSpec | None = None, *, seed: int = 0
                 ) -> SceneSpec:
        """Perceive the simulated cell with its camera (built from ``scene``, else the
        memory's scene, else the demo cell) and merge what was seen into the scene graph.

        Returns:
            What perception saw, as a scene.

        Raises:
            MissingDependencyError: the ``sim`` or ``perception`` extra is not installed.
        """
        from semmem.execution import SimExecutor
        from semmem.runner import demo_scene, perceiver_of, scene_of_memory

        memory = self.opened
        memory.refresh()
        spec = read_scene_file(scene) if isinstance(scene, str | Path) else scene
        built = spec or scene_of_memory(self.store) or demo_scene()
        perceiver = perceiver_of(self.store)
        if perceiver is None:
            from semmem.errors import MissingDependencyError

            raise MissingDependencyError("open3d", "perception")
        executor = SimExecutor(self.options.sim_state_path(), scene=built,
                               fallback_scene=built, registry=memory.registry,
                               seed=seed, perceiver=perceiver, vocabulary=self.store.vocabulary())
        try:
            seen = executor.observe()
        finally:
            executor.close()
        load_observation(self.store, seen, memory.validator)
        return seen

    def watch(self, rate_hz: float = 10.0, *, frames: int | None = None,
              duration_s: float | None = None, scene: str | Path | SceneSpec | None = None,
              ground_truth: bool = False, seed: int = 0, disturb: int = 0, step_m: float = 0.01,
              on_frame: Callable[[FrameReport], None] | None = None) -> WatchReport:
        """Perceive the simulated cell at ``rate_hz`` and keep the memory current, as
        ``semmem watch`` (``semmem.watch``): for ``frames`` frames or ``duration_s`` seconds
        (neither: until interrupted); ``on_frame`` is called after each frame.

        Returns:
            The rate asked and held, and what each frame cost and changed.

        Raises:
            MissingDependencyError: the ``sim`` extra (or, without ``ground_truth``, the
                ``perception`` extra) is not installed.
        """
        from semmem.watch import CellWatch, watch_store

        spec = read_scene_file(scene) if isinstance(scene, str | Path) else scene
        self.opened.release_cell()  # the watch continues the saved cell and moves it on
        return watch_store(self.store, self.options, CellWatch(
            rate_hz=rate_hz, frames=frames, duration_s=duration_s, ground_truth=ground_truth,
            seed=seed, disturb=disturb, step_m=step_m), scene=spec, on_frame=on_frame)

    def load_scene(self, scene: str | Path | SceneSpec) -> list[SceneObject]:
        """Validate a scene (file, YAML/JSON text in a ``str`` that holds a newline, or a
        ``SceneSpec``) and merge it into the scene graph; returns the scene objects."""
        if isinstance(scene, str) and "\n" in scene:
            spec = parse_scene_text(scene, origin="<text>")
        elif isinstance(scene, str | Path):
            spec = read_scene_file(scene)
        else:
            spec = scene
        self.opened.load_scene(spec)
        return self.objects()

    def objects(self) -> list[SceneObject]:
        """The scene graph's objects."""
        self.opened.refresh()
        return list(self.store.scene_objects())

    def clear_scene(self) -> None:
        """Empty the cell (the robot stays), as ``semmem scene clear``."""
        self.opened.clear_scene()

    # ------------------------------------------------------------------ knowledge
    def export(self, graph: str = "all", fmt: str = "turtle", path: str | Path | None = None
               ) -> bytes:
        """The knowledge as RDF (``graph`` prior, scene or all; ``fmt`` turtle, xml, json-ld,
        nt); written to ``path`` (mode 0644) too when given."""
        from semmem.export import export_text

        data = export_text(self.store, graph=graph, fmt=fmt)
        if path is not None:
            from semmem.memory.files import write_output

            write_output(path, data, what="export")
        return data

    def parse(self, instruction: str) -> dict[str, Any]:
        """The frame of an instruction, as ``semmem parse --json`` prints it."""
        from semmem.language.parser import parse

        self.opened.refresh()
        return parse(instruction, self.store.lexicon()).to_json()

    # ------------------------------------------------------------------ the memory's life
    def episodes(self, kind: str | None = None, cell: str | None = None) -> list[Episode]:
        """The memory's history, oldest first (every cell's, or ``cell``'s): instructions
        with their plan and outcome, learning steps, forgettings (``semmem history``)."""
        from semmem.history import episodes

        return [e for e in episodes(self.store) if (kind is None or e.kind == kind)
                and (cell is None or e.cell == cell)]

    def experience(self) -> dict[tuple[str, str], Experience]:
        """Attempts and successes per (action individual, type)."""
        from semmem.memory.experience import experience

        return experience(self.store)

    def unused(self) -> list[UnusedTerm]:
        """Learned types, actions and words never used since (``history --unused``)."""
        from semmem.history import unused

        return unused(self.store)

    def forget(self, term: str, *, cascade: bool = False) -> list[str]:
        """Undo the learning step of ``term`` (``semmem forget``); returns what was forgotten.

        Raises:
            BadInputError: nothing learned is called so, or later steps build on it (give
                ``cascade``); nothing is changed.
        """
        from semmem.learning.forgetting import forget

        memory = self.opened
        memory.refresh()
        return list(forget(self.store, memory.validator, term, cascade=cascade,
                           skill_names=memory.registry.names()).facts)

    def keep_history(self, *, max_episodes: int | None = None,
                     unseen_seconds: float | None = None) -> HistorySettings:
        """Set how many episodes the history keeps and how long an unseen scene individual is
        kept (``history --keep``, ``--keep-unseen``); returns the settings."""
        from semmem.history import set_settings

        return set_settings(self.store, max_episodes=max_episodes,
                            unseen_seconds=unseen_seconds)

    # ------------------------------------------------------------------ lifetime
    def close(self) -> None:
        """Close the memory (its store and simulated cell); a closed ``Memory`` refuses
        further calls."""
        if self._open is not None:
            self._open.close()
            self._open = None

    def __enter__(self) -> Memory:
        return self

    def __exit__(self, kind: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        self.close()

    def __iter__(self) -> Iterator[HistoryEntry]:
        return iter(self.history)


def _dialogue(answers: Iterable[str] | None, yes: bool) -> Dialogue:
    if yes:
        return AcceptFirst()
    if answers is not None:
        return Scripted(answers)
    return NoInput()
