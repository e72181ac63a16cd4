"""Conventions every ``semmem`` command shares (docs/cli.md): ``-`` for standard input,
``--quiet``/``--verbose`` and logging, help epilogs with an example and the exit statuses,
format aliases, progress on standard error.
"""

from __future__ import annotations

import logging
import sys
import time
from collections.abc import Callable
from typing import Any, TypeVar

import click

F = TypeVar("F", bound=Callable[..., Any])

STDIN = "-"
EXIT_STATUSES = ("Exit status: 0 done; 1 a valid run that did not end done (needs_answer, "
                 "no_match, unknown_concept, refused, failed, skipped); 2 bad usage or bad "
                 "input; 130 interrupted (Ctrl-C).")

log = logging.getLogger("semmem")


def epilog(*examples: str) -> str:
    """A help epilog: the examples, one a line as written, then the exit statuses."""
    lines = "\n".join(f"  {e}" for e in examples)
    return f"\b\nExamples:\n{lines}\n\n{EXIT_STATUSES}"


# ---------------------------------------------------------------------- logging
class _Handler(logging.StreamHandler):  # type: ignore[type-arg,unused-ignore]
    """``semmem: message`` on standard error (the stream looked up at each record, so that
    click's test runner sees it)."""

    def __init__(self) -> None:
        super().__init__()
        self.setFormatter(logging.Formatter("semmem: %(message)s"))

    def emit(self, record: logging.LogRecord) -> None:
        self.stream = sys.stderr
        super().emit(record)


def configure_logging(verbosity: int) -> None:
    """Set the ``semmem`` logger: -1 quiet (warnings and errors), 0 information (default),
    1 debug; 2 also the third-party packages' debug records."""
    from semmem.noise import NOISY_PACKAGES, silence_warnings

    root = logging.getLogger("semmem")
    if not any(isinstance(h, _Handler) for h in root.handlers):
        root.addHandler(_Handler())
    root.propagate = False
    root.setLevel({-1: logging.WARNING, 0: logging.INFO}.get(verbosity, logging.DEBUG))
    for package in NOISY_PACKAGES:
        logging.getLogger(package).setLevel(logging.DEBUG if verbosity >= 2 else logging.ERROR)
    silence_warnings()


def _verbosity(ctx: click.Context, param: click.Parameter, value: Any) -> None:
    if not value:
        return
    level = -1 if param.name == "quiet" else int(value)
    ctx.meta["semmem.verbosity"] = level
    configure_logging(level)


def verbosity_options(func: F) -> F:
    """Add ``-q/--quiet`` and ``-v/--verbose`` (repeatable) to a command or group."""
    func = click.option("-v", "--verbose", count=True, expose_value=False, callback=_verbosity,
                        help="Say more: -v semmem's debug messages, -vv the libraries' too.")(func)
    return click.option("-q", "--quiet", is_flag=True, expose_value=False,
                        callback=_verbosity,
                        help="Print only results, warnings and errors.")(func)


def quiet(ctx: click.Context | None = None) -> bool:
    """Whether ``--quiet`` was given."""
    ctx = ctx or click.get_current_context(silent=True)
    return bool(ctx and ctx.meta.get("semmem.verbosity", 0) < 0)


# ---------------------------------------------------------------------- input
def stdin_is_piped() -> bool:
    """Whether standard input is a pipe or a file (not a terminal)."""
    stream = sys.stdin
    try:
        return not stream.isatty()
    except (AttributeError, ValueError):
        return False


# ---------------------------------------------------------------------- formats
class AliasChoice(click.Choice):  # type: ignore[type-arg,unused-ignore]
    """A choice that also takes aliases (``ttl`` for ``turtle``) and gives the canonical name."""

    def __init__(self, aliases: dict[str, str]) -> None:
        self.aliases = aliases
        super().__init__(sorted(set(aliases) | set(aliases.values())), case_sensitive=False)

    def convert(self, value: Any, param: click.Parameter | None, ctx: click.Context | None
                ) -> Any:
        chosen = str(super().convert(value, param, ctx)).lower()
        return self.aliases.get(chosen, chosen)


RDF_FORMATS = AliasChoice({"ttl": "turtle", "turtle": "turtle", "rdf": "xml", "owl": "xml",
                           "rdfxml": "xml", "xml": "xml", "jsonld": "json-ld",
                           "json-ld": "json-ld", "nt": "nt", "ntriples": "nt"})


# ---------------------------------------------------------------------- progress
def progress_bar(label: str) -> Callable[[int, int], None]:
    """A progress callback ``(done, total)``: a bar on standard error when it is a terminal,
    else one line at the start and one at the end with the time taken; nothing with
    ``--quiet``."""
    started: list[float] = []
    interactive = sys.stderr.isatty()
    silent = quiet()

    def report(done: int, total: int) -> None:
        if silent:
            return
        if not started:
            started.append(time.monotonic())
            if not interactive:
                click.echo(f"semmem: {label} ({total} steps) …", err=True)
        if interactive:
            width = 30
            filled = int(width * done / max(total, 1))
            click.echo(f"\r{label} [{'#' * filled}{'.' * (width - filled)}] {done}/{total}",
                       err=True, nl=False)
        if done >= total:
            seconds = time.monotonic() - started[0]
            click.echo(("\n" if interactive else "")
                       + f"semmem: {label}: done in {seconds:.1f} s", err=True)

    return report


# ---------------------------------------------------------------------- activity
SHOW_AFTER_S = 2.0


def terminal_activity() -> Callable[[str], Any]:
    """An ``Activity`` (``semmem.activity``) for the command line: on a terminal, once the
    work has taken ``SHOW_AFTER_S`` seconds, ``semmem: LABEL … N s`` on standard error,
    counting, and the time it took at its end; elsewhere (a pipe, a file, ``--quiet``)
    nothing."""
    if quiet() or not sys.stderr.isatty():
        from semmem.activity import no_activity

        return no_activity
    return _TerminalActivity


class _TerminalActivity:
    def __init__(self, label: str) -> None:
        import threading

        self.label = label
        self.started = 0.0
        self.shown = False
        self.stop = threading.Event()
        self.ticker = threading.Thread(target=self._tick, daemon=True)

    def __enter__(self) -> None:
        self.started = time.monotonic()
        self.ticker.start()

    def _tick(self) -> None:
        if self.stop.wait(SHOW_AFTER_S):
            return
        self.shown = True
        while True:
            seconds = time.monotonic() - self.started
            click.echo(f"\rsemmem: {self.label} … {seconds:.0f} s", err=True, nl=False)
            if self.stop.wait(1.0):
                return

    def __exit__(self, *exc: object) -> None:
        self.stop.set()
        self.ticker.join()
        if self.shown:
            seconds = time.monotonic() - self.started
            click.echo(f"\rsemmem: {self.label}: {seconds:.1f} s", err=True)
