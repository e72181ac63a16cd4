"""``semmem scene load|show|clear`` and ``semmem validate``: the scene graph and scene files."""

from __future__ import annotations

import json
import sys
from typing import Any

import click

from semmem.cli.conventions import epilog
from semmem.cli.options import memory_options, memory_options_from

SCENE_FILE = click.Path(dir_okay=False, allow_dash=True)


def read_scene_arg(file: str) -> Any:
    """The scene of a file argument, or of standard input for ``-``."""
    from semmem.memory.scenefile import read_scene_file

    return read_scene_file(file)


@click.group(epilog=epilog("semmem scene load my-scene.yaml", "semmem scene show --json",
                           "semmem scene clear"))
def scene() -> None:
    """Load, show and clear the scene graph."""


@scene.command("load", epilog=epilog("semmem scene load tests/data/scenes/experiment2.yaml",
                                     "semmem perceive | semmem scene load -"))
@click.argument("file", type=SCENE_FILE)
@memory_options
def scene_load(file: str, **kw: Any) -> None:
    """Validate FILE ('-': standard input) and merge it into the scene graph, keeping
    identities."""
    from semmem.app import open_store, reset_sim_state, validator
    from semmem.memory.scene_update import load_scene

    options = memory_options_from(kw)
    spec = read_scene_arg(file)
    with open_store(options) as store:
        change = load_scene(store, spec, validator())
        reset_sim_state(options)
        click.echo(f"loaded {spec.origin}: {len(change.add)} new, {len(change.update)} "
                   f"updated, {len(change.remove)} removed; {len(store.scene_objects())} "
                   "objects")


@scene.command("show", epilog=epilog("semmem scene show", "semmem scene show --json"))
@click.option("--json", "as_json", is_flag=True, help="Print the objects as one JSON list.")
@memory_options
def scene_show(as_json: bool, **kw: Any) -> None:
    """Print the scene graph."""
    from semmem.app import open_store

    with open_store(memory_options_from(kw)) as store:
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


@scene.command("clear", epilog=epilog("semmem scene clear --memory cell.sqlite3"))
@memory_options
def scene_clear(**kw: Any) -> None:
    """Empty the cell: every object leaves the scene graph, the robot stays, and the
    simulated cell is forgotten. The next run finds an empty cell (the demo cell is used only
    by a memory that never had a scene)."""
    from semmem.app import open_store
    from semmem.runner import clear_scene

    options = memory_options_from(kw)
    with open_store(options) as store:
        clear_scene(store, options)
    click.echo("the scene graph is empty")


@click.command(epilog=epilog("semmem validate my-scene.yaml",
                             "semmem perceive | semmem validate - --json"))
@click.argument("file", type=SCENE_FILE)
@click.option("--json", "as_json", is_flag=True,
              help="Print a report: {file, ok, records, problems}.")
@memory_options
def validate(file: str, as_json: bool, **kw: Any) -> None:
    """Check a scene file ('-': standard input) against the SHACL shapes (writes nothing).

    Exit status 0 when every record conforms, 2 when any does not or the file is unreadable.
    """
    from semmem.app import open_store, validator
    from semmem.errors import SemmemError, ValidationError
    from semmem.memory.scene_update import validate_scene

    try:
        spec = read_scene_arg(file)
        with open_store(memory_options_from(kw)) as store:
            validate_scene(spec, store.vocabulary(), validator())
    except SemmemError as exc:
        if not as_json:
            raise
        problems = exc.problems if isinstance(exc, ValidationError) else [exc.message]
        click.echo(json.dumps({"file": file, "ok": False, "records": None,
                               "problems": problems, "error": type(exc).__name__,
                               "message": exc.message}))
        sys.exit(exc.exit_code)
    if as_json:
        click.echo(json.dumps({"file": file, "ok": True, "records": len(spec.objects),
                               "problems": []}))
    else:
        click.echo(f"{spec.origin}: {len(spec.objects)} records conform to the shapes")
