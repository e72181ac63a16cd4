"""``semmem check``: the state of an ontology file (the memory's by default), or of the prior
knowledge of a SPARQL server's cell (``--store``): every check a memory runs when it loads
it, then a trial opening in a scratch memory (``semmem.memory.trial_open``)."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import click

from semmem.cli.conventions import epilog
from semmem.cli.options import memory_options, memory_options_from


@click.command(epilog=epilog("semmem check", "semmem check --ontology edited.owl --json",
                             "semmem check --store http://127.0.0.1:7878/query"))
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object.")
@memory_options
def check(as_json: bool, **kw: Any) -> None:
    """Check an ontology file as the memory does when it reloads it: parse (RDF/XML, Turtle,
    OWL/XML), local imports only, the terms semmem relies on, IRIs, words that name two terms,
    SHACL on the action individuals (datatypes, ranges), registered skills, consistency and
    unsatisfiable classes (HermiT), then a trial opening as a memory. With --store, the same
    for the prior knowledge of that SPARQL server. Writes nothing. Exit status 0 when it
    passes, 2 when it does not."""
    from semmem.actions.registry import SkillRegistry
    from semmem.cli.conventions import terminal_activity

    options = memory_options_from(kw)
    skills = set(SkillRegistry.from_entry_points().names())
    if options.store_url is not None:
        if options.ontology is not None:
            raise click.UsageError("--store and --ontology exclude each other: a server's "
                                   "cells share the prior knowledge it holds")
        with terminal_activity()(f"checking the prior knowledge of {options.store_url}"):
            report = _check_store(options, skills)
    else:
        path: Path = (options.ontology if options.ontology is not None
                      else options.memory_path.with_suffix(".owl"))
        if options.ontology is None and not path.exists():
            from semmem.memory.files import packaged_ontology

            path = packaged_ontology()  # what a new memory starts from
        with terminal_activity()(f"checking {path} (the shapes, HermiT, then a trial "
                                 "opening)"):
            report = _check_file(Path(path).expanduser(), skills)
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


def _check_file(path: Path, skills: set[str]) -> Any:
    from semmem.memory.trial_open import file_trial_problems
    from semmem.reasoner.report import check_ontology_file

    report = check_ontology_file(path, skills)
    if report.ok:
        report.problems.extend(file_trial_problems(path, report.imports, skills))
        report.ok = not report.problems
    return report


def _check_store(options: Any, skills: set[str]) -> Any:
    from semmem.errors import SemmemError
    from semmem.memory.remote import server_prior
    from semmem.memory.terms import BASE_ONTOLOGY
    from semmem.memory.trial_open import store_trial_problems
    from semmem.reasoner.report import OntologyReport, check_ontology_data

    origin = f"{BASE_ONTOLOGY} on {options.store_url}"
    try:
        data = server_prior(options.store_url)
    except SemmemError as exc:
        return OntologyReport(file=origin, problems=[exc.message])
    if not data:
        return OntologyReport(file=origin, problems=[
            f"the SPARQL server at {options.store_url} holds no prior knowledge yet (the "
            "first cell that opens it puts the packaged ontology there)"])
    report = check_ontology_data(data, origin, None, skills)
    if report.ok:
        report.problems.extend(store_trial_problems(options.store_url, options.update_url,
                                                    options.cell, skills))
        report.ok = not report.problems
    return report
