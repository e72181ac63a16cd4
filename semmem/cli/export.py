"""``semmem export`` (the knowledge as RDF) and ``semmem show`` (a picture of it)."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import click

from semmem.cli.conventions import RDF_FORMATS, epilog, quiet
from semmem.cli.options import memory_options, memory_options_from, server_option, service_client


@click.command(epilog=epilog("semmem export --graph prior --format xml -o prior.owl",
                             "semmem export --graph scene --format ttl"))
@click.option("--format", "fmt", type=RDF_FORMATS, default="turtle", show_default=True,
              help="turtle (ttl), xml (rdf, owl: RDF/XML), json-ld (jsonld), nt (ntriples).")
@click.option("--graph", type=click.Choice(["prior", "scene", "all", "history"]), default="all",
              show_default=True)
@click.option("-o", "--output", type=click.Path(dir_okay=False, path_type=Path),
              help="The file to write (mode 0644; default: standard output).")
@memory_options
@server_option
def export(fmt: str, graph: str, output: Path | None, **kw: Any) -> None:
    """Write the knowledge as RDF (--format xml --graph prior: an OWL file for Protégé)."""
    from semmem.outputs.protected import MemoryFiles

    client = service_client(kw)
    options = memory_options_from(kw) if client is None else None
    keep = [options.files() if options is not None else MemoryFiles()]
    if output is not None:  # a memory's file, a folder, a device: refused before anything
        from semmem.outputs.writing import plan_output

        plan_output(output, "export", keep)
    if client is not None:
        from semmem.cli.remote import export_on_service

        data = export_on_service(client, graph, fmt)
    else:
        from semmem.app import open_store
        from semmem.export import export_text

        assert options is not None
        with open_store(options) as store:
            data = export_text(store, graph=graph, fmt=fmt)
    if output is None:
        click.echo(data.decode("utf-8"), nl=False)
    else:
        from semmem.outputs import write_output

        write_output(output, data, what="export", keep=keep)
        if not quiet():
            click.echo(f"wrote {output}", err=True)


@click.command(epilog=epilog("semmem show -o knowledge.svg",
                             "semmem show --values color,size,shape --format png -o cell.png"))
@click.option("-o", "--output", type=click.Path(dir_okay=False, path_type=Path),
              default=Path("knowledge.svg"), show_default=True,
              help="The picture (.svg, .png or .pdf).")
@click.option("--format", "fmt", type=click.Choice(["svg", "png", "pdf"]), default=None,
              help="The picture's format (default: from the file name's suffix).")
@click.option("--values", default="color", show_default=True,
              help="Which 'has' values to draw: a comma-separated list of color, size, shape "
                   "(or 'none').")
@click.option("--no-actions", is_flag=True,
              help="Leave out the action individuals (drawn by default with their actor and "
                   "object types, as in the paper's figure).")
@memory_options
def show(output: Path, fmt: str | None, values: str, no_actions: bool, **kw: Any) -> None:
    """Draw the knowledge graph: prior types, action individuals, the scene, and the links."""
    from semmem.app import open_store
    from semmem.outputs.writing import plan_output
    from semmem.visualize import ShowOptions, draw_knowledge

    options = ShowOptions.parse(values=values, actions=not no_actions, fmt=fmt)
    memory = memory_options_from(kw)
    plan_output(output, "picture", [memory.files()])  # refused before the memory is opened
    with open_store(memory) as store:
        written = draw_knowledge(store, output, options, keep=[memory.files()])
    click.echo(f"wrote {written}")
