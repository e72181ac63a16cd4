"""How the command line reports errors: the one place that maps ``SemmemError`` to an exit
status (2: bad usage or bad input; 1: a valid run that did not succeed; 130: interrupted).

``SemmemGroup`` handles them once, for every subcommand, the way click's ``BaseCommand.main``
handles ``ClickException``; library code never imports this module. With ``--json`` anywhere
on the command line, an error is one JSON object on standard output (docs/cli.md):
``{"status": "error", "error": "SceneFileError", "message": …, "hint": …, "exit_code": 2}``.

No traceback reaches a user: standard output that cannot be written (a full disk, a closed
pipe) ends the command with status 2 (a closed pipe silently); a file-system error that no
layer diagnosed is diagnosed here; anything else is a bug in semmem, reported in one line as
an internal error with status 70 (``-v`` adds the traceback).
"""

from __future__ import annotations

import contextlib
import errno
import json
import logging
import os
import sqlite3
import sys
from typing import Any

import click

from semmem.errors import SemmemError, diagnose_os_error, diagnose_sqlite_error
from semmem.errors import error_json as library_error_json

INTERRUPTED = 130
INTERNAL_ERROR = 70  # EX_SOFTWARE of sysexits.h
log = logging.getLogger("semmem")


def error_json(exc: BaseException, exit_code: int) -> dict[str, Any]:
    """An error as the JSON object that ``--json`` commands print (``semmem.errors``)."""
    out = library_error_json(exc, exit_code)
    if isinstance(exc, click.ClickException) and not getattr(exc, "message", None):
        out["message"] = exc.format_message()
    return out


class SemmemGroup(click.Group):
    """A click group whose subcommands' errors become ``error: …`` (or a JSON object with
    ``--json``) and an exit status; Ctrl-C exits 130."""

    def invoke(self, ctx: click.Context) -> Any:
        as_json = "--json" in (*getattr(ctx, "_protected_args", ()), *ctx.args)
        _tolerant_output()
        try:
            result = super().invoke(ctx)
            sys.stdout.flush()
            return result
        except SemmemError as exc:
            self._report(exc, exc.exit_code, as_json)
            ctx.exit(exc.exit_code)
        except (click.exceptions.Exit, SystemExit):
            _flush_or_exit(ctx)
            raise
        except click.UsageError as exc:
            if not as_json:
                raise
            self._report(exc, exc.exit_code, as_json)
            ctx.exit(exc.exit_code)
        except (KeyboardInterrupt, click.Abort):
            click.echo("\nsemmem: interrupted", err=True)
            ctx.exit(INTERRUPTED)
        except OSError as exc:
            if _output_gone(exc):
                _quiet_exit(ctx)
            error = diagnose_os_error(exc, exc.filename or "standard output",
                                      "complete the command")
            self._report(error, error.exit_code, as_json)
            ctx.exit(error.exit_code)
        except sqlite3.Error as exc:
            error = diagnose_sqlite_error(exc, "the memory file")
            self._report(error, error.exit_code, as_json)
            ctx.exit(error.exit_code)
        except Exception as exc:
            log.debug("internal error", exc_info=True)
            click.echo(f"semmem: internal error (a bug in semmem): {type(exc).__name__}: "
                       f"{' '.join(str(exc).split())[:300]}\n  hint: run it again with -v for "
                       "the traceback, and report it with the command that caused it",
                       err=True)
            ctx.exit(INTERNAL_ERROR)

    @staticmethod
    def _report(exc: BaseException, exit_code: int, as_json: bool) -> None:
        try:
            if as_json:
                click.echo(json.dumps(error_json(exc, exit_code)))
            else:
                click.echo(f"error: {exc}", err=True)
            sys.stdout.flush()
        except OSError:
            pass  # the output is gone: the exit status says it


def _tolerant_output() -> None:
    """Never fail on printing a character the terminal's encoding lacks (a lone surrogate
    from an undecodable argument): it is shown escaped."""
    for stream in (sys.stdout, sys.stderr):
        reconfigure = getattr(stream, "reconfigure", None)
        if reconfigure is not None:
            with contextlib.suppress(ValueError, OSError):
                reconfigure(errors="backslashreplace")


def _output_gone(exc: OSError) -> bool:
    return exc.errno == errno.EPIPE or isinstance(exc, BrokenPipeError)


def _flush_or_exit(ctx: click.Context) -> None:
    """Flush standard output before the exit: a full disk or a closed pipe behind it is an
    error (status 2), not a traceback at interpreter exit."""
    try:
        sys.stdout.flush()
    except OSError as exc:
        if _output_gone(exc):
            _quiet_exit(ctx)
        error = diagnose_os_error(exc, "standard output", "write the output")
        click.echo(f"error: {error}", err=True)
        _discard_stdout()
        ctx.exit(error.exit_code)


def _quiet_exit(ctx: click.Context) -> None:
    """Standard output was closed (``semmem export | head``): stop, silently, status 2."""
    _discard_stdout()
    ctx.exit(2)


def _discard_stdout() -> None:
    try:
        devnull = os.open(os.devnull, os.O_WRONLY)
        os.dup2(devnull, sys.stdout.fileno())
    except (OSError, ValueError, AttributeError):
        pass
