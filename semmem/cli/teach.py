"""``semmem teach``: a task taught by demonstration, stored in the ontology as data."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import click

from semmem.cli.conventions import epilog
from semmem.cli.options import memory_options, memory_options_from


@click.command(epilog=epilog("semmem teach Nut --task pick",
                             "semmem teach Nut --task place --to box_1",
                             "semmem teach Nut --task shift --synonym slide",
                             "semmem teach Clip --demonstration demo.json"))
@click.argument("object_type")
@click.option("--task", default="pick", show_default=True,
              help="The task demonstrated: an existing action (pick, place) or a new verb. "
                   "The scripted demonstration is of that task: a pick takes the part to the "
                   "output bin, a place puts it in or on --to, a new verb moves it 8 cm.")
@click.option("--to", "destination", metavar="NAME",
              help="For --task place: the scene object the part is put in or on (default: "
                   "the first container of the scene).")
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
def teach(object_type: str, task: str, destination: str | None, synonyms: tuple[str, ...],
          demo_file: Path | None, save_file: Path | None, seed: int, **kw: Any) -> None:
    """Teach a task for OBJECT_TYPE by demonstration; it is stored in the ontology as data."""
    from semmem.cli.conventions import terminal_activity
    from semmem.runner import teach_by_demonstration

    how = "reading the demonstration" if demo_file else "demonstrating it in the simulated cell"
    with terminal_activity()(f"teaching {task} for {object_type}: {how}, then checking it"):
        facts = teach_by_demonstration(memory_options_from(kw), object_type=object_type,
                                       task=task, synonyms=synonyms, demo_file=demo_file,
                                       save_file=save_file, seed=seed, destination=destination)
    for fact in facts:
        click.echo(f"learned: {fact}")
