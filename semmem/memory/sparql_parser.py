"""owlready2's SPARQL engine, imported with its parse table read from a cache.

owlready2 builds the LALR table of its SPARQL grammar every time ``owlready2.sparql`` is
imported: about 0.13 s of every command that runs a query (measured here), for a table that
depends on nothing but the grammar. ``import_sparql_engine`` imports the engine with
``owlready2.rply.ParserGenerator.build`` reading that table from
``~/.cache/semmem/sparql/`` (``$SEMMEM_CACHE_DIR/sparql``), keyed by owlready2's version and a
digest of the grammar itself (its tokens, precedence rules and productions); the first import
on a machine builds and keeps it. A cache file that is missing, unreadable, of another grammar
or malformed is ignored and the table built as owlready2 builds it. The table is kept as JSON
(its states' actions and gotos): reading it runs no code.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
import sys
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import Any

ENGINE = "owlready2.sparql.main"
CACHE_FORMAT = 1


def cache_dir() -> Path:
    """``$SEMMEM_CACHE_DIR/sparql`` or ``~/.cache/semmem/sparql``."""
    root = os.environ.get("SEMMEM_CACHE_DIR")
    return (Path(root) if root else Path.home() / ".cache" / "semmem") / "sparql"


def import_sparql_engine() -> None:
    """Import owlready2's SPARQL engine (once per process), its parse table from the cache."""
    if ENGINE in sys.modules:
        return
    with _cached_tables(cache_dir()):
        __import__(ENGINE)


@contextlib.contextmanager
def _cached_tables(folder: Path) -> Iterator[None]:
    """While inside, ``ParserGenerator.build`` takes its LR table from ``folder``."""
    from owlready2 import rply

    original = rply.ParserGenerator.build

    def build(generator: Any) -> Any:
        return _build_cached(rply, generator, original, folder)

    rply.ParserGenerator.build = build
    try:
        yield
    finally:
        rply.ParserGenerator.build = original


def _build_cached(rply: Any, generator: Any, original: Any, folder: Path) -> Any:
    grammar = _grammar(rply, generator)
    path = folder / f"owlready2-{_owlready_version()}-{_grammar_key(generator)}.json"
    table = _read_table(rply, grammar, path)
    if table is not None:
        return rply.LRParser(table, generator.error_handler)
    parser = original(generator)
    _write_table(parser.lr_table, path)
    return parser


def _grammar(rply: Any, generator: Any) -> Any:
    """The grammar of ``generator`` with its productions (what the parser reduces with),
    without the item sets that only building the table needs."""
    grammar = rply.Grammar(generator.tokens)
    for level, (assoc, terms) in enumerate(generator.precedence, 1):
        for term in terms:
            grammar.set_precedence(term, assoc, level)
    for name, syms, func, precedence in generator.productions:
        grammar.add_production(name, syms, func, precedence)
    grammar.set_start()
    return grammar


def _grammar_key(generator: Any) -> str:
    text = json.dumps([CACHE_FORMAT, list(generator.tokens),
                       [[a, list(t)] for a, t in generator.precedence],
                       [[n, list(s), p] for n, s, _, p in generator.productions]])
    return hashlib.sha256(text.encode("utf-8")).hexdigest()[:24]


def _owlready_version() -> str:
    from importlib.metadata import PackageNotFoundError, version

    try:
        return version("owlready2")
    except PackageNotFoundError:
        return "unknown"


def _read_table(rply: Any, grammar: Any, path: Path) -> Any:
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
        actions = [{str(k): int(v) for k, v in row.items()} for row in data["lr_action"]]
        gotos = [{str(k): int(v) for k, v in row.items()} for row in data["lr_goto"]]
        defaults = [int(v) for v in data["default_reductions"]]
    except (OSError, ValueError, KeyError, TypeError, AttributeError):
        return None
    if not (len(actions) == len(gotos) == len(defaults)) or not actions:
        return None
    return rply.LRTable(grammar, actions, gotos, defaults, [], [])


def _write_table(table: Any, path: Path) -> None:
    data = {"lr_action": table.lr_action, "lr_goto": table.lr_goto,
            "default_reductions": table.default_reductions}
    try:
        text = json.dumps(data)
        path.parent.mkdir(parents=True, exist_ok=True)
        fd, name = tempfile.mkstemp(dir=path.parent, suffix=".tmp")
    except (OSError, TypeError, ValueError):
        return  # a read-only cache costs the table's build per process, nothing else
    try:
        with os.fdopen(fd, "w", encoding="utf-8") as handle:
            handle.write(text)
        os.replace(name, path)
    except OSError:
        with contextlib.suppress(OSError):
            os.unlink(name)


__all__ = ["cache_dir", "import_sparql_engine"]
