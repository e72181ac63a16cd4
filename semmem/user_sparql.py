"""Running a user's SPARQL query (``semmem history --sparql``) with limits, on every store.

The query was checked first (``semmem.inputs.sparql``: no update, no SERVICE, no FROM). It
runs on an rdflib graph that this process built (a copy of the history graph, read from the
memory or the SPARQL server), in a child process of its own, so that its limits hold whatever
the query does:

- a time limit (``QueryLimits.seconds``, ``--time-limit``, default ``DEFAULT_SECONDS``): past
  it the child is killed and the query refused, naming the limit;
- a result limit (``QueryLimits.rows``, ``--max-rows``): rows of a SELECT, triples of a
  CONSTRUCT or DESCRIBE;
- a memory limit (``MAX_QUERY_MEMORY`` more than this process has mapped);
- no connection, no file opened for writing and no process started: the child refuses them
  with an audit hook (``sys.addaudithook``) before its query runs, so that even a way of
  fetching the checks did not foresee fetches nothing;
- the child ends with this process (``PR_SET_PDEATHSIG``, and a CPU-time limit).

The child's answer is the text the command prints; an error is a ``LimitError`` or a
``BadInputError`` with the reason (exit status 2). Nothing is written by a query.
"""

from __future__ import annotations

import contextlib
import ctypes
import os
import pickle
import resource
import select
import signal
import sys
import time
from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

from semmem.errors import BadInputError, LimitError, SemmemError
from semmem.inputs.sparql import CheckedQuery

DEFAULT_SECONDS = 10.0
"""How long a user query may run (``semmem history --sparql``'s ``--time-limit``)."""
DEFAULT_ROWS = 100_000
"""How many rows (SELECT) or triples (CONSTRUCT, DESCRIBE) it may give (``--max-rows``)."""
MAX_QUERY_MEMORY = 1 << 30
"""Bytes the query's process may map beyond what this process has mapped."""
_PR_SET_PDEATHSIG = 1
_BLOCKED_EVENTS = ("socket.connect", "socket.bind", "socket.getaddrinfo", "urllib.Request",
                   "subprocess.Popen", "os.system", "os.exec", "os.posix_spawn", "os.fork")


@dataclass(frozen=True)
class QueryLimits:
    """How long a query may run (seconds) and how many results it may give."""

    seconds: float = DEFAULT_SECONDS
    rows: int = DEFAULT_ROWS

    def __post_init__(self) -> None:
        if not 0 < self.seconds <= 3600:
            raise BadInputError(f"a query's time limit is {self.seconds:g} s; expected more "
                                "than 0 and at most 3600 seconds")
        if self.rows < 1:
            raise BadInputError(f"a query's result limit is {self.rows}; expected at least 1")


Answer = Callable[[Any, CheckedQuery, int], str]
"""Runs the query on the graph and formats what the command prints; raises
``TooManyResults`` past the row limit."""


class TooManyResults(Exception):
    """More results than the limit allows (raised inside the query's process)."""


def run_query(graph: Any, query: CheckedQuery, answer: Answer,
              limits: QueryLimits = QueryLimits()) -> str:
    """Run ``answer(graph, query, rows)`` in a child process within ``limits``.

    Returns:
        The text ``answer`` made.

    Raises:
        LimitError: the query ran past its time limit, gave more results than allowed, or
            needed more memory than allowed (the message names the limit and its option).
        BadInputError: the query failed (a type error of its own, an unknown function, an
            attempt to fetch or write), with rdflib's reason.
    """
    reader, writer = os.pipe()
    started = time.monotonic()
    pid = os.fork()
    if pid == 0:  # the child: never returns
        os.close(reader)
        _child(writer, graph, query, answer, limits)
    os.close(writer)
    try:
        payload = _collect(reader, pid, started + limits.seconds)
    finally:
        os.close(reader)
    if payload is None:
        raise LimitError(f"{query.origin} ran past its time limit of {limits.seconds:g} s and "
                         "was stopped; nothing was changed",
                         hint="narrow it (fewer patterns that share no variable, a LIMIT), or "
                              "allow more with --time-limit SECONDS")
    kind, value = payload
    if kind == "ok":
        return str(value)
    if kind == "rows":
        raise LimitError(f"{query.origin} gives more than {limits.rows:,} results, its limit; "
                         "nothing was printed", hint="add a LIMIT, or allow more with "
                                                     "--max-rows N")
    if kind == "memory":
        raise LimitError(f"{query.origin} needed more than {MAX_QUERY_MEMORY >> 20} MiB of "
                         "memory and was stopped", hint="narrow it, or add a LIMIT")
    raise BadInputError(f"{query.origin} failed: {value}")


def _collect(reader: int, pid: int, deadline: float) -> tuple[str, Any] | None:
    """The child's answer, or None when it ran past ``deadline`` (it is killed)."""
    chunks: list[bytes] = []
    poller = select.poll()
    poller.register(reader, select.POLLIN | select.POLLHUP)
    try:
        while True:
            left = deadline - time.monotonic()
            if left <= 0 or not poller.poll(max(1, int(left * 1000))):
                return None
            chunk = os.read(reader, 1 << 16)
            if not chunk:
                break
            chunks.append(chunk)
    finally:
        with contextlib.suppress(ProcessLookupError):
            os.kill(pid, signal.SIGKILL)
        os.waitpid(pid, 0)
    data = b"".join(chunks)
    if not data:
        return ("error", "its process ended without an answer (killed by a limit of the "
                         "system)")
    kind, value = pickle.loads(data)
    return str(kind), value


def _child(writer: int, graph: Any, query: CheckedQuery, answer: Answer,
           limits: QueryLimits) -> None:
    status = 0
    try:
        _confine(limits)
        try:
            result: tuple[str, Any] = ("ok", answer(graph, query, limits.rows))
        except TooManyResults:
            result = ("rows", None)
        except MemoryError:
            result = ("memory", None)
        except RecursionError:
            result = ("error", "it is nested too deeply to be evaluated")
        except SemmemError as exc:
            result = ("error", exc.message)
        except Exception as exc:  # rdflib's evaluation errors, and what the hook refused
            result = ("error", f"{type(exc).__name__}: {str(exc)[:500]}")
        data = pickle.dumps(result)
        view = memoryview(data)
        while view:
            view = view[os.write(writer, view):]
    except BaseException:
        status = 1
    finally:
        os._exit(status)


def _confine(limits: QueryLimits) -> None:
    """What the query's process may do: no more than its limits, nothing but compute."""
    with contextlib.suppress(OSError, AttributeError):
        libc = ctypes.CDLL(None, use_errno=True)
        libc.prctl(_PR_SET_PDEATHSIG, signal.SIGKILL)
    if os.getppid() == 1:  # the parent is gone already
        os._exit(1)
    cpu = int(limits.seconds) + 2
    with contextlib.suppress(ValueError, OSError):
        resource.setrlimit(resource.RLIMIT_CPU, (cpu, cpu))
    mapped = _mapped_bytes()
    if mapped is not None:
        with contextlib.suppress(ValueError, OSError):
            resource.setrlimit(resource.RLIMIT_AS, (mapped + MAX_QUERY_MEMORY,) * 2)
    sys.addaudithook(_refuse_side_effects)


def _refuse_side_effects(event: str, args: tuple[Any, ...]) -> None:
    if event in _BLOCKED_EVENTS:
        raise PermissionError(f"a query may not {event.replace('.', ' ')} (it only reads "
                              "the history graph)")
    if event == "open" and len(args) >= 2:
        mode = args[1]
        flags = args[2] if len(args) > 2 else 0
        writing = (isinstance(mode, str) and any(c in mode for c in "wax+")) or (
            isinstance(flags, int) and flags & (os.O_WRONLY | os.O_RDWR | os.O_CREAT))
        if writing:
            raise PermissionError("a query may not write files (it only reads the history "
                                  "graph)")


def _mapped_bytes() -> int | None:
    try:
        with open("/proc/self/status", encoding="ascii") as handle:
            for line in handle:
                if line.startswith("VmSize:"):
                    return int(line.split()[1]) * 1024
    except (OSError, ValueError):
        return None
    return None
