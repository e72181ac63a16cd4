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
    client = service_client(kw)
    if client is not None:
        from semmem.cli.remote import export_on_service

        data = export_on_service(client, graph, fmt)
    else:
        from semmem.app import open_store
        from semmem.export import export_text

        with open_store(memory_options_from(kw)) as store:
            data = export_text(store, graph=graph, fmt=fmt)
    if output is None:
        click.echo(data.decode("utf-8"), nl=False)
    else:
        from semmem.memory.files import write_output

        write_output(output, data, what="export")
        if not quiet():
            click.echo(f"wrote {output}", err=True)


@click.command(epilog=epilog(
    "semmem show -o knowledge.svg -o knowledge.png",
    "semmem show --view prior -o prior.svg",
    "semmem show --view scene --values color,size,pose,dimensions -o scene.png",
    "semmem show --episode last -o what-changed.svg",
    "semmem show --type Part --depth 1 -o parts.pdf"))
@click.option("-o", "--output", "outputs", multiple=True,
              type=click.Path(dir_okay=False, path_type=Path),
              help="A picture to write (.svg, .png or .pdf); give it again for more formats "
                   "of the same layout (default: knowledge.svg).")
@click.option("--format", "fmt", type=click.Choice(["svg", "png", "pdf"]), default=None,
              help="The picture's format, for one -o (default: from the file name's suffix).")
@click.option("--view", type=click.Choice(["prior", "scene", "all"]), default="all",
              show_default=True,
              help="prior: the types, their has-structure, actions and skills; scene: the "
                   "scene individuals, their types and relations; all: both.")
@click.option("--type", "focus", metavar="TYPE",
              help="Only this type, its ancestors and subtypes, their actions and instances.")
@click.option("--depth", type=int, metavar="N",
              help="Levels of the type tree below its roots (or below --type).")
@click.option("--episode", metavar="ID|last",
              help="Mark what this history episode did (semmem history lists the ids).")
@click.option("--limit", type=int, default=40, show_default=True, metavar="N",
              help="Scene objects drawn one by one; beyond it they are grouped by type.")
@click.option("--values", default="color,size,pose", show_default=True,
              help="What an object's box lists: a comma-separated list of color, size, "
                   "shape, pose, dimensions (or 'none').")
@click.option("--no-actions", is_flag=True,
              help="Leave out the action individuals and skills.")
@memory_options
@server_option
def show(outputs: tuple[Path, ...], fmt: str | None, view: str, focus: str | None,
         depth: int | None, episode: str | None, limit: int, values: str, no_actions: bool,
         **kw: Any) -> None:
    """Draw the knowledge graph as the paper's figures: the prior, the scene graph, both, or
    what an episode changed (Graphviz lays it out; the SVG keeps its texts as text)."""
    from semmem.figures.files import figure_outputs
    from semmem.figures.options import FigureOptions

    options = FigureOptions.parse(view=view, focus=focus, depth=depth, episode=episode,
                                  limit=limit, values=values, actions=not no_actions)
    targets = figure_outputs(outputs or (Path("knowledge.svg"),), fmt)
    client = service_client(kw)
    if client is not None:
        from semmem.cli.remote import figure_on_service

        pictures = {f: figure_on_service(client, options, f) for _, f in targets}
    else:
        from semmem.app import open_store
        from semmem.figures.build import build_figure
        from semmem.figures.dot import render

        with open_store(memory_options_from(kw)) as store:
            figure = build_figure(store, options)
        _, pictures = render(figure, [f for _, f in targets])
    from semmem.memory.files import write_output

    for path, f in targets:
        write_output(path, pictures[f], what="picture")
        click.echo(f"wrote {path}")
