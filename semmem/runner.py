"""``semmem run`` and ``semmem shell`` as library calls: choose the scene, build or continue the
simulated cell, perceive it, and run the instructions in one session.

The scene used is, in this order: ``--scene FILE``; else the scene already in the memory; else
the built-in demo cell (the paper's Experiment 1 table). With simulation, the cell is built
from that scene (or continued from the state saved beside the memory), perceived, and the
perceived scene is merged into the scene graph before the first instruction is grounded.
"""

from __future__ import annotations

import logging
from collections.abc import Callable
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any

from semmem.actions.registry import SkillRegistry
from semmem.activity import Activity, no_activity
from semmem.app import (
    MemoryOptions,
    make_dialogue,
    open_store,
    require_display,
    reset_sim_state,
    validator,
)
from semmem.dialogue.channels import Dialogue
from semmem.errors import BadInputError
from semmem.inputs.limits import MAX_DEMONSTRATION_BYTES
from semmem.inputs.reading import read_input
from semmem.inputs.text import decode
from semmem.memory.files import write_output
from semmem.memory.store import KnowledgeStore
from semmem.records import SceneSpec
from semmem.session import RunResult

log = logging.getLogger("semmem")
SKIPPED = "skipped"


@dataclass
class RunOptions:
    """Everything ``semmem run`` was told."""

    memory: MemoryOptions
    instructions: list[str]
    scene: Path | SceneSpec | None = None  # a file, or a scene already read
    simulate: bool = True
    yes: bool = False
    no_input: bool = False
    answers: Path | str | None = None  # "-": standard input, line by line
    seed: int = 0
    gui: bool = False
    snapshot_dir: Path | None = None
    ground_truth: bool = False
    terminal: Dialogue | None = field(default=None, repr=False)
    progress: Callable[[int, int], None] | None = field(default=None, repr=False)
    dialogue: Dialogue | None = field(default=None, repr=False)  # overrides the four above
    activity: Activity = field(default=no_activity, repr=False)


def demo_scene() -> SceneSpec:
    """The paper's Experiment 1 table: a green nut, a blue screw, a gray box and a YuMi."""
    from semmem.sim.scenes import demo_scene as scene

    return scene()


def scene_of_memory(store: KnowledgeStore) -> SceneSpec | None:
    """The memory's scene graph as a scene, or None when the memory never had one (no object
    and no robot; ``semmem scene clear`` keeps the robot, so a cleared cell stays empty)."""
    objects = store.scene_objects()
    if not objects and not store.robots():
        return None
    robot = next(iter(store.robots().values()), "YuMi")
    return SceneSpec(objects=tuple(o.to_perceived() for o in objects), robot=robot,
                     origin="<memory>")


def has_scene(store: KnowledgeStore) -> bool:
    """Whether the memory ever had a scene (``scene_of_memory`` is not None), without
    building it."""
    return bool(store.scene_snapshot()) or bool(store.robots())


def run_instructions(options: RunOptions) -> list[RunResult]:
    """Run the instructions of ``semmem run`` on the memory the options name (opened for
    this call; ``OpenMemory.run`` runs them on a memory kept open); returns one result per
    instruction."""
    from semmem.memory.scenefile import read_scene_file
    from semmem.open_memory import OpenMemory

    # read everything that can be wrong before anything is written
    require_display(options.gui and options.simulate)
    scene = (read_scene_file(options.scene) if isinstance(options.scene, str | Path)
             else options.scene)
    dialogue = options.dialogue or make_dialogue(
        yes=options.yes, no_input=options.no_input, answers=options.answers,
        terminal=options.terminal)
    with OpenMemory(options.memory, progress=options.progress,
                    activity=options.activity) as memory:
        return memory.run(options.instructions, scene=scene, simulate=options.simulate,
                          dialogue=dialogue, cell=settings_of(options))


def settings_of(options: RunOptions) -> Any:
    """The simulated cell's settings of ``semmem run``'s options (``CellSettings``)."""
    from semmem.open_memory import CellSettings

    return CellSettings(seed=options.seed, gui=options.gui, snapshot_dir=options.snapshot_dir,
                        ground_truth=options.ground_truth)


def with_skipped(results: list[RunResult], instructions: list[str]) -> list[RunResult]:
    """The results, and for each instruction after the first that did not end ``done`` a
    result with status ``skipped`` saying why it was not run."""
    if len(results) >= len(instructions) or not results:
        return results
    last = results[-1]
    reason = (f"not run: the instruction before it, {last.instruction!r}, ended "
              f"{last.status}")
    return [*results, *(RunResult(instruction=text, status=SKIPPED, message=reason)
                        for text in instructions[len(results):])]


def cell_executor(memory: MemoryOptions, store: KnowledgeStore, registry: SkillRegistry, *,
                  fresh: bool, seed: int = 0, gui: bool = False,
                  snapshot_dir: Path | None = None, perceiver: Any = None) -> Any:
    """The memory's simulated cell (``SimExecutor``): built anew from the scene in memory when
    ``fresh``, else continued from the state saved beside the memory; observed through
    ``perceiver`` (None: the simulator's object states)."""
    from semmem.execution import SimExecutor

    memory_scene = scene_of_memory(store) or demo_scene()
    return SimExecutor(memory.sim_state_path(),
                       scene=memory_scene if fresh else None, fallback_scene=memory_scene,
                       registry=registry, seed=seed, gui=gui, snapshot_dir=snapshot_dir,
                       perceiver=perceiver, vocabulary=store.vocabulary())


def perceiver_of(store: KnowledgeStore, progress: Callable[[int, int], None] | None = None
                 ) -> Any:
    """Perception of the cell's camera, knowing what the memory knows; None (the simulator's
    object states stand in, with a warning) when the perception extra is not installed."""
    try:
        from semmem.perception.knowledge import PerceptionKnowledge
        from semmem.perception.pipeline import Perceiver
    except ImportError:
        log.warning("perception is not installed (pip install 'semmem[perception]'): the "
                    "simulator's object states stand in for the camera")
        return None
    return Perceiver.load(PerceptionKnowledge.from_vocabulary(store.vocabulary()),
                          progress=progress or _template_progress())


def _template_progress() -> Callable[[int, int], None]:
    """Log that the template database is being built (first run), and how long it took."""
    import time

    started: list[float] = []

    def report(done: int, total: int) -> None:
        if not started:
            started.append(time.monotonic())
            log.info("building the perception template database (first run only; %d views, "
                     "about 20 s)", total)
        if done >= total:
            log.info("template database built in %.1f s", time.monotonic() - started[0])

    return report


class InteractiveRunner:
    """``semmem shell``: one session, many instructions, the memory and the cell kept open
    between them (``OpenMemory.session``)."""

    def __init__(self, memory: MemoryOptions, *, simulate: bool, seed: int,
                 terminal: Dialogue | None, dialogue: Dialogue | None = None,
                 progress: Callable[[int, int], None] | None = None,
                 activity: Activity = no_activity) -> None:
        from semmem.open_memory import CellSettings, OpenMemory

        self.memory = OpenMemory(memory, progress=progress, activity=activity)
        try:
            dialogue = dialogue or make_dialogue(yes=False, no_input=terminal is None,
                                                 answers=None, terminal=terminal)
            self.session = self.memory.session(dialogue, simulate=simulate,
                                               cell=CellSettings(seed=seed))
        except BaseException:
            self.memory.close()
            raise

    def run(self, text: str) -> RunResult:
        self.memory.refresh()
        return self.session.run(text)

    def close(self) -> None:
        try:
            self.memory.save_cell()
        finally:
            self.memory.close()


def teach_by_demonstration(memory: MemoryOptions, *, object_type: str, task: str,
                           synonyms: tuple[str, ...] = (), demo_file: Path | None = None,
                           save_file: Path | None = None, seed: int = 0,
                           destination: str | None = None) -> list[str]:
    """``semmem teach``: record (or read) a demonstration of ``task`` and store it as a taught
    action.

    Without ``demo_file`` a scripted demonstration of that task (``semmem.actions.scripted``:
    a pick into the output bin, a place in or on ``destination`` — default: the first
    container of the scene —, a move along the table for any other verb) runs in a scratch
    copy of the simulated cell on the first object of the type in the scene graph.
    """
    from semmem.learning.learner import Learner
    from semmem.learning.teaching import Lesson, lesson_learning

    registry = SkillRegistry.from_entry_points()
    check = validator()
    with open_store(memory, registry) as store:
        target, place_on = _lesson_objects(store, object_type, task, destination)
        if demo_file is not None:
            text = decode(read_input(demo_file, "demonstration", MAX_DEMONSTRATION_BYTES),
                          "demonstration", str(demo_file))
        else:
            if target is None:
                raise BadInputError(f"there is no {object_type} in the scene to demonstrate "
                                    "on; load a scene with one, or give --demonstration FILE")
            text = scripted_demonstration(memory, store, registry, task, target.name,
                                          place_on.name if place_on else None, seed)
        learning = lesson_learning(store, Lesson(
            object_type=object_type, task=task, demonstration=text, synonyms=synonyms,
            destination_type=place_on.type if place_on is not None else None))
        if save_file is not None:  # what is stored (a recording as the demonstration it gave)
            stored = str(learning.actions[0].parameters["demonstration"])
            write_output(save_file, (stored + "\n").encode("utf-8"), what="demonstration")
        return Learner(store, check).commit(learning, source="teach")


def _lesson_objects(store: KnowledgeStore, object_type: str, task: str,
                    destination: str | None) -> tuple[Any, Any]:
    """The object a scripted lesson is shown on and, for a place, where it is put."""
    from semmem.memory.scene_update import load_scene

    vocab = store.vocabulary()
    wanted = vocab.resolve_type(object_type)
    if not has_scene(store):
        load_scene(store, demo_scene(), validator())
    objects = store.scene_objects()
    target = next((o for o in objects if vocab.is_a(o.type, wanted)), None)
    if " ".join(task.lower().split()) != "place":
        if destination is not None:
            raise BadInputError("--to names where a place puts the part; the task "
                                f"{task!r} puts it nowhere")
        return target, None
    if destination is not None:
        found = next((o for o in objects if o.name == destination), None)
        if found is None:
            raise BadInputError(f"there is no {destination!r} in the scene to place on",
                                hint="semmem scene show lists the scene's objects")
        return target, found
    container = next((o for o in objects if vocab.is_a(o.type, "Container")
                      and (target is None or o.name != target.name)), None)
    if container is None:
        raise BadInputError("a place needs somewhere to put the part: the scene has no "
                            "container", hint="give --to NAME, an object of the scene")
    return target, container


def scripted_demonstration(memory: MemoryOptions, store: KnowledgeStore,
                           registry: SkillRegistry, task: str, target: str,
                           destination: str | None = None, seed: int = 0,
                           live: Any = None) -> str:
    """Run the scripted demonstration of ``task`` on the scene individual ``target`` in a
    scratch copy of the cell: of ``live`` (a ``SimExecutor`` running now), else of the cell
    kept beside the memory (or built from the scene graph), seen through the simulator's
    object states. The cell itself is left as it was.

    Returns:
        The demonstration as JSON text.

    Raises:
        SemmemError: the simulator is not installed, or the cell cannot do the task.
    """
    from semmem.actions.scripted import SCRIPTED_TASKS
    from semmem.actions.scripted import scripted_demonstration as run_script
    from semmem.grounding.actions import choose_action

    vocab = store.vocabulary()
    snapshot = store.scene_snapshot()
    part = snapshot.get(target)
    if part is None:
        raise BadInputError(f"there is no {target!r} in the scene to demonstrate on")
    place_on = snapshot.get(destination) if destination is not None else None
    verb = " ".join(task.lower().split())
    script = verb if verb in SCRIPTED_TASKS else "shift"  # a new verb: a move on the table
    robot = next(iter(store.robots().values()), "YuMi")
    pick = choose_action(store, vocab, term="pick", robot_type=robot, object_type=part.type)
    parameters = {k: float(v) for k, v in store.action_parameters(pick.action.name).items()
                  if not isinstance(v, str)} if pick.action is not None else {}
    if live is not None:
        cell = _scratch_copy(live.cell)
    else:
        cell = cell_executor(memory, store, registry, fresh=False, seed=seed).cell
    try:
        demo = run_script(script, cell, part, place_on, parameters)
    finally:
        cell.close()  # the demonstration's moves are not kept: the cell is as before
    return replace(demo, task=verb).to_json()


def _scratch_copy(cell: Any) -> Any:
    """A new simulated cell in the state ``cell`` is in now."""
    import tempfile

    from semmem.sim.cell import SimCell

    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "cell.json"
        cell.save_state(path)
        return SimCell.load_state(path)


def demonstrator(memory: MemoryOptions, store: KnowledgeStore, registry: SkillRegistry,
                 seed: int, live: Any = None) -> Callable[[str, str, str | None], str]:
    """The "show me" answer's demonstrator for a session: records the scripted demonstration
    of a task on an object (``scripted_demonstration``)."""
    def show(task: str, target: str, destination: str | None) -> str:
        return scripted_demonstration(memory, store, registry, task, target, destination,
                                      seed, live=live)

    return show


def clear_scene(store: KnowledgeStore, memory: MemoryOptions) -> None:
    """Empty the cell: every object leaves the scene graph, the robot stays (so the next run
    finds an empty cell, not the demo cell), and the simulated cell is forgotten."""
    from semmem.memory.scene_update import load_scene

    robot = next(iter(store.robots().values()), "YuMi")
    load_scene(store, SceneSpec(objects=(), robot=robot, origin="<scene clear>"), validator())
    reset_sim_state(memory)
