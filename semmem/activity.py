"""Saying what is happening while it takes long: the work that can take seconds (a learning
step's checks, a skill run in the simulated cell, perceiving, a demonstration, checking an
ontology) runs inside ``activity(label)``.

An ``Activity`` is given by the front end: the command line shows the label and the seconds
passed on a terminal once the work has taken about 2 s (``semmem.cli.conventions``); the
default, ``no_activity``, shows nothing. The library never prints.
"""

from __future__ import annotations

import contextlib
from collections.abc import Callable
from contextlib import AbstractContextManager

Activity = Callable[[str], AbstractContextManager[None]]


def no_activity(label: str) -> AbstractContextManager[None]:
    """The activity of a library caller: nothing is shown."""
    return contextlib.nullcontext()


__all__ = ["Activity", "no_activity"]
