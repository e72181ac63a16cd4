"""``semmem check``: the state of an ontology file (the memory's by default)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import click

from semmem.cli.conventions import epilog
from semmem.cli.options import memory_options, memory_options_from


@click.command(epilog=epilog("semmem check", "semmem check --ontology edited.owl --json"))
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object.")
@memory_options
def check(as_json: bool, **kw: Any) -> None:
    """Check an ontology file as the memory does when it reloads it: parse (RDF/XML, Turtle,
    OWL/XML), local imports only, the terms semmem relies on, IRIs, SHACL on the action
    individuals, registered skills, consistency and unsatisfiable classes (HermiT).
    Writes nothing. Exit status 0 when it passes, 2 when it does not."""
    from semmem.actions.registry import SkillRegistry
    from semmem.reasoner.report import check_ontology_file

    options = memory_options_from(kw)
    if options.store_url is not None:
        raise click.UsageError("semmem check reads an ontology file: give --ontology FILE "
                               "(a server's prior is checked when a cell opens it)")
    path: Path = (options.ontology if options.ontology is not None
                  else options.memory_path.with_suffix(".owl"))
    if options.ontology is None and not path.exists():
        from semmem.memory.files import packaged_ontology

        path = packaged_ontology()  # what a new memory starts from
    from semmem.cli.conventions import terminal_activity

    with terminal_activity()(f"checking {path} (the shapes, then HermiT)"):
        report = check_ontology_file(Path(path).expanduser(),
                                     set(SkillRegistry.from_entry_points().names()))
    if as_json:
        click.echo(json.dumps(report.to_json()))
    else:
        click.echo(f"{report.file}: {'ok' if report.ok else 'refused'}"
                   f" ({report.format or 'unread'}, {report.triples} triples)")
        if report.imports:
            click.echo(f"  imports: {', '.join(report.imports)}")
        if report.consistent is not None:
            click.echo(f"  consistent: {'yes' if report.consistent else 'no'} (HermiT)")
        if report.unsatisfiable:
            click.echo(f"  unsatisfiable classes: {', '.join(report.unsatisfiable)}")
        if report.defined_classes:
            click.echo(f"  defined classes: {', '.join(report.defined_classes)}")
        if report.checks_only:
            click.echo("  honoured only through the class hierarchy (not realised on the "
                       f"scene): {', '.join(report.checks_only)}")
        for problem in report.problems:
            click.echo(f"  problem: {problem}")
    if not report.ok:
        raise click.exceptions.Exit(2)
