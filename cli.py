"""The ``semmem`` command: a semantic memory for industrial robots.

Each subcommand is a thin shell over the library (``semmem.session``, ``semmem.memory``,
``semmem.export`` …); errors of the one hierarchy ``SemmemError`` are mapped to exit statuses
here, in one place (2: bad usage or bad input; 1: a valid run that did not succeed).
"""

from __future__ import annotations

import json
import sys
from collections.abc import Callable
from pathlib import Path
from typing import Any, TypeVar

import click

from semmem import __version__
from semmem.clierrors import handle_errors

F = TypeVar("F", bound=Callable[..., Any])


def memory_options(func: F) -> F:
    """``--memory``, ``--ontology``, ``--store``, ``--update-url`` and ``--cell``."""
    options = [
        click.option("--memory", type=click.Path(dir_okay=False, path_type=Path),
                     envvar="SEMMEM_MEMORY",
                     help="The memory file (embedded store). Default: "
                          "$SEMMEM_HOME/memory.sqlite3, SEMMEM_HOME=~/.local/share/semmem."),
        click.option("--ontology", type=click.Path(dir_okay=False, path_type=Path),
                     envvar="SEMMEM_ONTOLOGY",
                     help="The ontology file of the memory's prior knowledge (RDF/XML; "
                          "Protégé opens it). Default: the memory file with suffix .owl."),
        click.option("--store", "store_url", metavar="URL", envvar="SEMMEM_STORE",
                     help="Query endpoint of a SPARQL 1.1 server shared by several cells."),
        click.option("--update-url", metavar="URL", envvar="SEMMEM_UPDATE_URL",
                     help="Update endpoint (default: the --store URL with /query -> /update)."),
        click.option("--cell", default="default", show_default=True, envvar="SEMMEM_CELL",
                     help="The cell whose scene graph is used."),
    ]
    for option in reversed(options):
        func = option(func)
    return func


def _options(kw: dict[str, Any]) -> Any:
    from semmem.app import MemoryOptions

    return MemoryOptions(memory=kw.pop("memory"), ontology=kw.pop("ontology"),
                         store_url=kw.pop("store_url"), update_url=kw.pop("update_url"),
                         cell=kw.pop("cell"))


@click.group(context_settings={"help_option_names": ["-h", "--help"]})
@click.version_option(__version__, prog_name="semmem")
def main() -> None:
    """A semantic memory for industrial robots: understand "YuMi, pick the green nut!" in the
    context of what the robot sees and knows, and learn what it does not know."""


# ---------------------------------------------------------------------- run
@main.command()
@click.argument("instructions", nargs=-1, required=True)
@click.option("--scene", type=click.Path(dir_okay=False, path_type=Path),
              help="Scene file (YAML/JSON) to load first; resets the simulated cell.")
@memory_options
@click.option("--no-sim", is_flag=True, help="Plan on the knowledge graph only; execute nothing.")
@click.option("--yes", is_flag=True, help="Accept the first proposal of every question.")
@click.option("--no-input", is_flag=True, help="Ask nothing; stop where an answer is needed.")
@click.option("--answers", type=click.Path(exists=True, dir_okay=False, path_type=Path),
              help="Answers to the questions, in order, one per line.")
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object per instruction.")
@click.option("--explain", is_flag=True, help="Say how each decision was made.")
@click.option("--seed", type=int, default=0, show_default=True, help="Simulator seed.")
@click.option("--gui", is_flag=True, help="Show the simulated cell (needs a display).")
@click.option("--snapshot", type=click.Path(file_okay=False, path_type=Path),
              help="Write before/after PNG images of the cell to this folder.")
@click.option("--ground-truth", is_flag=True,
              help="Observe the cell through the simulator's object states, not perception.")
@handle_errors
def run(instructions: tuple[str, ...], scene: Path | None, no_sim: bool, yes: bool,
        no_input: bool, answers: Path | None, as_json: bool, explain: bool, seed: int,
        gui: bool, snapshot: Path | None, ground_truth: bool, **kw: Any) -> None:
    """Run INSTRUCTIONS in order, in one cell, each on the scene the previous one left."""
    from semmem.runner import RunOptions, run_instructions

    options = _options(kw)
    results = run_instructions(RunOptions(
        memory=options, instructions=list(instructions), scene=scene, simulate=not no_sim,
        yes=yes, no_input=no_input, answers=answers, seed=seed, gui=gui,
        snapshot_dir=snapshot, ground_truth=ground_truth,
        terminal=None if (as_json or yes or no_input or answers) else _terminal(),
    ))
    for result in results:
        if as_json:
            click.echo(json.dumps(result.to_json(explain=True)))
        else:
            click.echo(_describe_result(result, explain))
    sys.exit(max((r.exit_code for r in results), default=0))


def _terminal() -> Any:
    from semmem.dialogue.channels import Terminal

    if not sys.stdin.isatty():
        return None
    return Terminal(prompt=lambda text: click.prompt(text, default="", show_default=False),
                    echo=click.echo)


def _describe_result(result: Any, explain: bool) -> str:
    lines = [f"{result.instruction}: {result.status}"]
    for s in result.steps:
        step = s.step
        where = f" -> {step.relation} {step.destination.name}" if step.destination else ""
        run_state = ("executed, " + ("success" if s.success else f"failed ({s.cause})")
                     if s.executed else "planned, not executed")
        lines.append(f"  {step.action} {step.target.name}{where} by {step.actor} "
                     f"[{step.action_individual}, skill {step.skill}]: {run_state}")
    if result.question is not None:
        lines.append(f"  {result.question.text}")
        for p in result.question.proposals:
            lines.append(f"    - {p.answer}: {p.reason}")
    if result.message:
        lines.append(f"  {result.message}")
    for fact in result.learned:
        lines.append(f"  learned: {fact}")
    if explain:
        lines.extend(f"  because: {e}" for e in result.explanation)
    return "\n".join(lines)


# ---------------------------------------------------------------------- parse
@main.command("parse")
@click.argument("instruction", required=False)
@click.option("--json", "as_json", is_flag=True, help="Print the frame as one JSON line.")
@memory_options
@handle_errors
def parse_cmd(instruction: str | None, as_json: bool, **kw: Any) -> None:
    """Parse INSTRUCTION into roles (or each line of standard input)."""
    from semmem.app import open_store
    from semmem.language.parser import parse

    with open_store(_options(kw)) as store:
        lexicon = store.lexicon()
    lines = [instruction] if instruction is not None else sys.stdin.read().splitlines()
    for text in lines:
        frame = parse(text, lexicon)
        data = frame.to_json()
        click.echo(json.dumps(data) if as_json else _describe_frame(data))


def _describe_frame(data: dict[str, Any]) -> str:
    if not data["ok"]:
        return f"not understood: {data.get('error', 'no action recognised')}"
    return json.dumps(data, indent=2)


# ---------------------------------------------------------------------- scene
@main.group()
def scene() -> None:
    """Load, show and clear the scene graph."""


@scene.command("load")
@click.argument("file", type=click.Path(dir_okay=False, path_type=Path))
@memory_options
@handle_errors
def scene_load(file: Path, **kw: Any) -> None:
    """Validate FILE and merge it into the scene graph, keeping identities."""
    from semmem.app import open_store, reset_sim_state, validator
    from semmem.memory.scene_update import load_scene
    from semmem.memory.scenefile import read_scene_file

    options = _options(kw)
    spec = read_scene_file(file)
    with open_store(options) as store:
        change = load_scene(store, spec, validator())
        reset_sim_state(options)
        click.echo(f"loaded {file}: {len(change.add)} new, {len(change.update)} updated, "
                   f"{len(change.remove)} removed; {len(store.scene_objects())} objects")


@scene.command("show")
@click.option("--json", "as_json", is_flag=True)
@memory_options
@handle_errors
def scene_show(as_json: bool, **kw: Any) -> None:
    """Print the scene graph."""
    from semmem.app import open_store

    with open_store(_options(kw)) as store:
        objects = [o.to_json() for o in store.scene_objects()]
        robots = store.robots()
    if as_json:
        click.echo(json.dumps(objects))
        return
    for name, cls in sorted(robots.items()):
        click.echo(f"{name}: {cls}")
    for o in objects:
        attrs = ", ".join(f"{k} {o[k]}" for k in ("color", "size", "shape") if o.get(k))
        x, y, z = o["position"]
        click.echo(f"{o['name']}: {o['type']}" + (f" ({attrs})" if attrs else "")
                   + f" at ({x:.3f}, {y:.3f}, {z:.3f})")
    if not objects:
        click.echo("the scene graph is empty")


@scene.command("clear")
@memory_options
@handle_errors
def scene_clear(**kw: Any) -> None:
    """Empty the scene graph (and forget the simulated cell)."""
    from semmem.app import open_store, reset_sim_state
    from semmem.memory.changes import SceneChange

    options = _options(kw)
    with open_store(options) as store:
        store.apply_scene_change(SceneChange(clear=True))
    reset_sim_state(options)
    click.echo("the scene graph is empty")


# ---------------------------------------------------------------------- validate
@main.command()
@click.argument("file", type=click.Path(dir_okay=False, path_type=Path))
@memory_options
@handle_errors
def validate(file: Path, **kw: Any) -> None:
    """Check a scene file against the SHACL shapes (writes nothing)."""
    from semmem.app import open_store, validator
    from semmem.memory.scene_update import validate_scene
    from semmem.memory.scenefile import read_scene_file

    spec = read_scene_file(file)
    with open_store(_options(kw)) as store:
        validate_scene(spec, store.vocabulary(), validator())
    click.echo(f"{file}: {len(spec.objects)} records conform to the shapes")


# ---------------------------------------------------------------------- export / show
@main.command()
@click.option("--format", "fmt", type=click.Choice(["turtle", "xml", "json-ld", "nt"]),
              default="turtle", show_default=True)
@click.option("--graph", type=click.Choice(["prior", "scene", "all"]), default="all",
              show_default=True)
@click.option("-o", "--output", type=click.Path(dir_okay=False, path_type=Path))
@memory_options
@handle_errors
def export(fmt: str, graph: str, output: Path | None, **kw: Any) -> None:
    """Write the knowledge as RDF (--format xml --graph prior: an OWL file for Protégé)."""
    from semmem.app import open_store
    from semmem.export import export_text

    with open_store(_options(kw)) as store:
        data = export_text(store, graph=graph, fmt=fmt)
    if output is None:
        click.echo(data.decode("utf-8"), nl=False)
    else:
        from semmem.memory.files import atomic_write_bytes

        atomic_write_bytes(output, data)
        click.echo(f"wrote {output}", err=True)


@main.command()
@click.option("-o", "--output", type=click.Path(dir_okay=False, path_type=Path),
              default=Path("knowledge.svg"), show_default=True,
              help="The picture: .svg or .png.")
@memory_options
@handle_errors
def show(output: Path, **kw: Any) -> None:
    """Draw the knowledge graph: prior types, the scene, and the instance-of links."""
    from semmem.app import open_store
    from semmem.visualize import draw_knowledge

    with open_store(_options(kw)) as store:
        draw_knowledge(store, output)
    click.echo(f"wrote {output}")


# ---------------------------------------------------------------------- teach
@main.command()
@click.argument("object_type")
@click.option("--task", default="pick", show_default=True,
              help="The task demonstrated: an existing action (pick, place) or a new verb.")
@click.option("--synonym", "synonyms", multiple=True,
              help="Another verb for a new task (repeatable).")
@click.option("--demonstration", "demo_file",
              type=click.Path(exists=True, dir_okay=False, path_type=Path),
              help="A recorded demonstration (JSON). Without it, a scripted demonstration is "
                   "run in the simulated cell on an object of OBJECT_TYPE.")
@click.option("--save", "save_file", type=click.Path(dir_okay=False, path_type=Path),
              help="Also write the demonstration to this JSON file.")
@memory_options
@click.option("--seed", type=int, default=0, show_default=True)
@handle_errors
def teach(object_type: str, task: str, synonyms: tuple[str, ...], demo_file: Path | None,
          save_file: Path | None, seed: int, **kw: Any) -> None:
    """Teach a task for OBJECT_TYPE by demonstration; it is stored in the ontology as data."""
    from semmem.runner import teach_by_demonstration

    facts = teach_by_demonstration(_options(kw), object_type=object_type, task=task,
                                   synonyms=synonyms, demo_file=demo_file,
                                   save_file=save_file, seed=seed)
    for fact in facts:
        click.echo(f"learned: {fact}")


# ---------------------------------------------------------------------- shell
@main.command()
@memory_options
@click.option("--no-sim", is_flag=True, help="Plan only; execute nothing.")
@click.option("--seed", type=int, default=0, show_default=True)
@handle_errors
def shell(no_sim: bool, seed: int, **kw: Any) -> None:
    """Type instructions one after another; questions are asked as they come."""
    from semmem.runner import InteractiveRunner

    runner = InteractiveRunner(_options(kw), simulate=not no_sim, seed=seed,
                               terminal=_terminal())
    click.echo("semmem shell — type an instruction, or 'quit'.")
    try:
        while True:
            try:
                text = click.prompt("semmem", prompt_suffix="> ")
            except (EOFError, click.Abort):
                break
            if text.strip().lower() in ("quit", "exit", "bye"):
                break
            click.echo(_describe_result(runner.run(text), explain=False))
    finally:
        runner.close()


def _register_optional_commands() -> None:
    """Commands whose modules live with their feature (perception, teaching)."""
    import importlib

    for module, names in (("semmem.perception.commands", ("perceive", "perception")),):
        try:
            mod = importlib.import_module(module)
        except ImportError:
            continue
        for name in names:
            command = getattr(mod, name, None)
            if isinstance(command, click.Command):
                main.add_command(command, name)


_register_optional_commands()

if __name__ == "__main__":
    main()
