"""``semmem scene load|show|clear`` and ``semmem validate``: the scene graph and scene files."""

from __future__ import annotations

import json
import sys
from typing import Any

import click

from semmem.cli.conventions import epilog
from semmem.cli.options import memory_options, memory_options_from, server_option, service_client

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
@click.option("--json", "as_json", is_flag=True,
              help="Print {origin, added, updated, removed, objects} as one JSON object.")
@memory_options
@server_option
def scene_load(file: str, as_json: bool, **kw: Any) -> None:
    """Validate FILE ('-': standard input) and merge it into the scene graph, keeping
    identities."""
    from semmem.reports import scene_load_json, scene_load_text

    client = service_client(kw)
    if client is not None:
        from semmem.cli.remote import scene_load_on_service

        sys.exit(scene_load_on_service(client, file, as_json))
    from semmem.open_memory import OpenMemory

    options = memory_options_from(kw)
    spec = read_scene_arg(file)
    with OpenMemory(options) as memory:
        change = memory.load_scene(spec)
        data = scene_load_json(spec.origin, change, len(memory.store.scene_snapshot()))
    click.echo(json.dumps(data) if as_json else scene_load_text(data))


@scene.command("show", epilog=epilog("semmem scene show", "semmem scene show --json"))
@click.option("--json", "as_json", is_flag=True, help="Print the objects as one JSON list.")
@memory_options
@server_option
def scene_show(as_json: bool, **kw: Any) -> None:
    """Print the scene graph."""
    from semmem.app import open_store
    from semmem.reports import scene_json, scene_text

    client = service_client(kw)
    if client is not None:
        from semmem.cli.remote import scene_show_on_service

        sys.exit(scene_show_on_service(client, as_json))
    with open_store(memory_options_from(kw)) as store:
        click.echo(json.dumps(scene_json(store)) if as_json else scene_text(store))


@scene.command("clear", epilog=epilog("semmem scene clear --memory cell.sqlite3"))
@click.option("--json", "as_json", is_flag=True, help="Print {objects: 0} as one JSON object.")
@memory_options
@server_option
def scene_clear(as_json: bool, **kw: Any) -> None:
    """Empty the cell: every object leaves the scene graph, the robot stays, and the
    simulated cell is forgotten. The next run finds an empty cell (the demo cell is used only
    by a memory that never had a scene)."""
    client = service_client(kw)
    if client is not None:
        from semmem.cli.remote import scene_clear_on_service

        sys.exit(scene_clear_on_service(client, as_json))
    from semmem.app import open_store
    from semmem.runner import clear_scene

    options = memory_options_from(kw)
    with open_store(options) as store:
        clear_scene(store, options)
        count = len(store.scene_snapshot())
    click.echo(json.dumps({"objects": count}) if as_json else "the scene graph is empty")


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
