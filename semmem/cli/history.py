"""``semmem history`` and ``semmem forget``: the memory's life.

``history`` lists the episodes of the memory's history (instructions with their plan and
outcome, learning steps, forgettings) with time and cell, the experience counted from them,
the learned knowledge never used, and runs SPARQL over the history graph; it also sets how
long the history is (``--keep``) and how long unseen scene individuals are kept
(``--keep-unseen``). ``forget`` undoes the learning step of a word, type or action.
"""

from __future__ import annotations

import json
import sys
from typing import Any

import click

from semmem.cli.conventions import epilog
from semmem.cli.options import memory_options, memory_options_from, server_option, service_client
from semmem.errors import BadInputError
from semmem.inputs.reading import read_input
from semmem.inputs.text import decode

KINDS = ("instruction", "learning", "forgetting")
MAX_QUERY_CHARS = 20000


@click.command("history", epilog=epilog(
    "semmem history", "semmem history --json --last 5", "semmem history --learned",
    "semmem history --unused", "semmem history --experience",
    "semmem history --sparql my-query.rq", "semmem history --keep 500 --keep-unseen 30"))
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object.")
@click.option("--kind", type=click.Choice(KINDS), help="Only episodes of this kind.")
@click.option("--from-cell", metavar="NAME", help="Only episodes of this cell.")
@click.option("--last", type=click.IntRange(min=1), metavar="N",
              help="Only the last N episodes.")
@click.option("--learned", is_flag=True,
              help="The learning steps not undone: what `semmem forget` can undo.")
@click.option("--unused", is_flag=True,
              help="Learned types, actions and words never used since they were learned.")
@click.option("--experience", "show_experience", is_flag=True,
              help="Attempts and successes per action and type (what the planner prefers "
                   "actions by).")
@click.option("--sparql", "query_file", type=click.Path(dir_okay=False, allow_dash=True),
              help="Run a SPARQL query (SELECT, ASK or CONSTRUCT; '-': standard input) over "
                   "the history graph.")
@click.option("--keep", type=click.IntRange(min=1), metavar="N",
              help="Keep N instruction and forgetting episodes (default 1000); older ones "
                   "are summarised into counts.")
@click.option("--keep-unseen", type=click.FloatRange(min=0.0), metavar="SECONDS",
              help="Keep a scene individual perception stopped seeing for SECONDS before it "
                   "is dropped (default 0: at once).")
@memory_options
@server_option
def history(as_json: bool, kind: str | None, from_cell: str | None, last: int | None,
            learned: bool, unused: bool, show_experience: bool, query_file: str | None,
            keep: int | None, keep_unseen: float | None, **kw: Any) -> None:
    """List what the memory did and learned: each instruction, its plan and outcome, each
    learning step, with time and cell."""
    from semmem.app import open_store

    chosen = [n for n, on in (("--learned", learned), ("--unused", unused),
                              ("--experience", show_experience),
                              ("--sparql", query_file is not None)) if on]
    if len(chosen) > 1:
        raise BadInputError(f"{' and '.join(chosen)} exclude each other; give at most one")
    client = service_client(kw)
    if client is not None:
        others = [*(n for n in chosen if n != "--learned"),
                  *(["--keep"] if keep is not None else []),
                  *(["--keep-unseen"] if keep_unseen is not None else [])]
        if others:
            raise BadInputError(f"{', '.join(others)} with --server is not served yet: the "
                                "service lists episodes (--kind, --from-cell, --last, "
                                "--learned)", hint="leave out --server for the others")
        from semmem.cli.remote import history_on_service

        sys.exit(history_on_service(client, as_json, kind=kind, cell=from_cell, last=last,
                                    learned=learned))
    query = _query_text(query_file) if query_file is not None else None
    with open_store(memory_options_from(kw)) as store:
        if keep is not None or keep_unseen is not None:
            _set(store, keep, keep_unseen, as_json and not chosen)
            if not chosen:
                return
        if query is not None:
            click.echo(_sparql(store, query, as_json), nl=False)
        elif unused:
            _print_unused(store, as_json)
        elif show_experience:
            _print_experience(store, as_json)
        else:
            _print_episodes(store, as_json, kind="learning" if learned else kind,
                            cell=from_cell, last=last, active_only=learned)


@click.command("forget", epilog=epilog("semmem forget sprocket", "semmem forget pick_sprocket",
                                       "semmem forget gizmo --dry-run",
                                       "semmem forget Sprocket --cascade"))
@click.argument("term")
@click.option("--cascade", is_flag=True,
              help="Also undo the later learning steps that build on it.")
@click.option("--dry-run", is_flag=True, help="Say what would be forgotten; change nothing.")
@click.option("--json", "as_json", is_flag=True, help="Print one JSON object.")
@memory_options
@server_option
def forget(term: str, cascade: bool, dry_run: bool, as_json: bool, **kw: Any) -> None:
    """Undo the learning step that taught TERM (a word, a type, an action, a signature or a
    step's id from `semmem history --learned`): memory answers as it did before it."""
    client = service_client(kw)
    if client is not None:
        from semmem.cli.remote import forget_on_service

        sys.exit(forget_on_service(client, term, cascade=cascade, dry_run=dry_run,
                                   as_json=as_json))
    from semmem.actions.registry import SkillRegistry
    from semmem.app import open_store, validator
    from semmem.learning.forgetting import forget as undo
    from semmem.learning.forgetting import plan_forgetting
    from semmem.reports import forget_json, forget_text

    registry = SkillRegistry.from_entry_points()
    with open_store(memory_options_from(kw), registry) as store:
        plan = (plan_forgetting(store, term, cascade=cascade) if dry_run
                else undo(store, validator(), term, cascade=cascade,
                          skill_names=sorted(registry.names())))
    data = forget_json(term, dry_run, plan)
    click.echo(json.dumps(data) if as_json else forget_text(data))


# ---------------------------------------------------------------------- pieces
def _query_text(path: str) -> str:
    # 4 bytes a character at most: a longer file cannot hold a query short enough
    text = decode(read_input(path, "SPARQL query", 4 * MAX_QUERY_CHARS), "SPARQL query", path)
    if len(text) > MAX_QUERY_CHARS:
        raise BadInputError(f"the SPARQL query has {len(text)} characters; at most "
                            f"{MAX_QUERY_CHARS} are read")
    return text


def _sparql(store: Any, query: str, as_json: bool) -> str:
    """Run a read-only query over a copy of the history graph."""
    from rdflib.plugins.sparql import prepareQuery

    try:
        prepared = prepareQuery(query)
    except Exception as exc:  # rdflib raises the parser's own exceptions
        raise BadInputError(f"the SPARQL query does not parse (a SELECT, ASK or CONSTRUCT "
                            f"query is expected; updates are not run): {exc}") from None
    result = _simple_strings(store.history_graph()).query(prepared)
    if result.type == "CONSTRUCT" or result.type == "DESCRIBE":
        graph = result.graph
        assert graph is not None
        out = graph.serialize(format="json-ld" if as_json else "turtle", encoding="utf-8")
        return out.decode("utf-8") if isinstance(out, bytes) else str(out)
    if as_json:
        data = result.serialize(format="json")
        return (data.decode("utf-8") if isinstance(data, bytes) else str(data)) + "\n"
    if result.type == "ASK":
        return f"{'yes' if result.askAnswer else 'no'}\n"
    names = [str(v) for v in (result.vars or [])]
    lines = ["\t".join(names)]
    lines += ["\t".join("" if row[i] is None else str(row[i]) for i in range(len(names)))
              for row in result]
    return "\n".join(lines) + "\n"


def _simple_strings(graph: Any) -> Any:
    """The graph with its xsd:string literals as simple literals, so that a query's "done"
    matches them (RDF 1.1 makes the two one; rdflib's engine does not)."""
    import rdflib

    out = rdflib.Graph()
    for prefix, namespace in graph.namespaces():
        out.bind(prefix, namespace)
    for s, p, o in graph:
        if isinstance(o, rdflib.Literal) and o.datatype == rdflib.XSD.string:
            o = rdflib.Literal(str(o))
        out.add((s, p, o))
    return out


def _set(store: Any, keep: int | None, keep_unseen: float | None, as_json: bool) -> None:
    from semmem.history import prune_change, set_settings

    new = set_settings(store, max_episodes=keep, unseen_seconds=keep_unseen)
    summarised = 0
    while (change := prune_change(store, new)) is not None:  # fits the new bound at once
        if store.update_history(change):
            summarised += len(change.require)
    if as_json:
        click.echo(json.dumps({"settings": {"max_episodes": new.max_episodes,
                                            "unseen_seconds": new.unseen_seconds},
                               "summarised": summarised}))
    else:
        click.echo(f"the history keeps {new.max_episodes} episodes; unseen objects are kept "
                   f"{new.unseen_seconds:g} s" + (f"; {summarised} old episodes summarised"
                                                   if summarised else ""))


def _print_episodes(store: Any, as_json: bool, *, kind: str | None, cell: str | None,
                    last: int | None, active_only: bool) -> None:
    from semmem.reports import history_episodes, history_json, history_text

    found = history_episodes(store, kind=kind, cell=cell, last=last, active_only=active_only)
    click.echo(json.dumps(history_json(store, found)) if as_json
               else history_text(store, found, filtered=bool(kind or cell)))


def _print_unused(store: Any, as_json: bool) -> None:
    from semmem.history import unused

    found = unused(store)
    if as_json:
        click.echo(json.dumps({"unused": [u.to_json() for u in found]}))
        return
    if not found:
        click.echo("everything learned has been used since")
    for u in found:
        click.echo(f"{u.term}  ({u.kind}, learned {u.learned.strftime('%Y-%m-%d %H:%M:%S')} in "
                   f"{u.episode}): never used")


def _print_experience(store: Any, as_json: bool) -> None:
    from semmem.memory.experience import experience

    found = sorted(experience(store).items())
    taught = {a.name for a in store.vocabulary().actions if a.learned}
    if as_json:
        click.echo(json.dumps({"experience": [
            {"action": a, "type": t, "attempts": e.attempts, "successes": e.successes,
             "causes": dict(e.causes), "taught": a in taught,
             "keeps_failing": e.keeps_failing}
            for (a, t), e in found]}))
        return
    if not found:
        click.echo("no action was executed yet")
    for (action, typ), e in found:
        advice = ""
        if e.keeps_failing and action in taught:
            advice = (" - learned here; an equally specific action that works is chosen "
                      f"before it; teach it again, or `semmem forget {action}`")
        click.echo(f"{action}  on {typ}: {e.describe()}{advice}")
