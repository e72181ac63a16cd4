"""Changes sent to a SPARQL server whose outcome is unknown, and how they are settled.

Every change the remote store sends carries a marker (``<client> sm:appliedChange "token"`` in
the meta graph, written by the same request, so present exactly when the change was applied).
When the connection breaks or times out before the server answers, the store cannot know: it
raises ``OutcomeUnknownError`` and writes the marker's client and token to a small journal
beside the user's memory (``$SEMMEM_HOME/remote-outcomes.jsonl``). The next store opened on
that server (the next command, or the next call of the same store) asks the server for the
marker, says whether that change was applied or not, removes the marker and the journal entry.
"""

from __future__ import annotations

import contextlib
import datetime as dt
import json
import logging
import os
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path

from semmem.memory.files import atomic_write_bytes

log = logging.getLogger("semmem")

JOURNAL_NAME = "remote-outcomes.jsonl"


@dataclass(frozen=True)
class Pending:
    """A change whose outcome is unknown."""

    server: str  # the update endpoint
    cell: str
    client: str  # the marker's subject
    token: str  # the marker's value
    what: str  # the change, in words
    sent: str  # when, ISO 8601 (UTC)


@dataclass(frozen=True)
class Settled:
    """What the server says of a change whose outcome was unknown."""

    change: Pending
    applied: bool

    def __str__(self) -> str:
        state = "was applied" if self.applied else "was NOT applied"
        return (f"the {self.change.what} sent to {self.change.server} at {self.change.sent}, "
                f"whose outcome was unknown (the connection broke), {state}")


class OutcomeJournal:
    """The journal of changes with an unknown outcome.

    Args:
        path: the journal file (JSON lines); None keeps it in memory only.
    """

    def __init__(self, path: Path | None) -> None:
        self.path = path
        self._kept: list[Pending] = []

    def record(self, change: Pending) -> None:
        """Remember a change whose outcome is unknown (in the file, if it can be written)."""
        self._kept.append(change)
        if self.path is None:
            return
        try:
            self._write([*self._read(), change])
        except OSError as exc:
            log.warning("could not note the unknown outcome in %s (%s): %s", self.path, exc,
                        Settled(change, applied=False).change)

    def pending(self, server: str) -> list[Pending]:
        """The changes sent to ``server`` whose outcome is still unknown."""
        seen = {(p.client, p.token) for p in self._kept}
        found = [p for p in self._kept if p.server == server]
        found += [p for p in self._read() if p.server == server
                  and (p.client, p.token) not in seen]
        return found

    def settle(self, server: str, applied: Callable[[Pending], bool]) -> list[Settled]:
        """Ask ``applied`` about each pending change of ``server``; forget those answered.

        ``applied`` may raise (the server is down): the change then stays pending.
        """
        settled: list[Settled] = []
        for change in self.pending(server):
            settled.append(Settled(change, applied(change)))
            log.warning("%s", settled[-1])
        if settled:
            done = {(s.change.client, s.change.token) for s in settled}
            self._kept = [p for p in self._kept if (p.client, p.token) not in done]
            if self.path is not None:
                with contextlib.suppress(OSError):
                    self._write([p for p in self._read() if (p.client, p.token) not in done])
        return settled

    def _read(self) -> list[Pending]:
        if self.path is None:
            return []
        try:
            lines = self.path.read_text(encoding="utf-8").splitlines()
        except (OSError, UnicodeDecodeError):
            return []
        out = []
        for line in lines:
            with contextlib.suppress(ValueError, TypeError, RecursionError):
                out.append(Pending(**json.loads(line)))
        return out

    def _write(self, changes: list[Pending]) -> None:
        assert self.path is not None
        if not changes:
            with contextlib.suppress(FileNotFoundError):
                os.unlink(self.path)
            return
        text = "".join(json.dumps(asdict(c)) + "\n" for c in changes)
        atomic_write_bytes(self.path, text.encode("utf-8"))


def now() -> str:
    """The time, as ``Pending.sent`` records it."""
    return dt.datetime.now(dt.UTC).replace(microsecond=0).isoformat()
