"""How the command line reports errors: the one place that maps ``SemmemError`` to an exit
status (2: bad usage or bad input; 1: a valid run that did not succeed). Used by ``cli.py`` and
by the commands that live with their feature (``semmem.perception.commands``)."""

from __future__ import annotations

import functools
import sys
from collections.abc import Callable
from typing import Any, TypeVar

import click

from semmem.errors import SemmemError

F = TypeVar("F", bound=Callable[..., Any])


def handle_errors(func: F) -> F:
    """Print a ``SemmemError`` as ``error: …`` on standard error and exit with its status."""

    @functools.wraps(func)
    def wrapper(*args: Any, **kwargs: Any) -> Any:
        try:
            return func(*args, **kwargs)
        except SemmemError as exc:
            click.echo(f"error: {exc}", err=True)
            sys.exit(exc.exit_code)

    return wrapper  # type: ignore[return-value]
