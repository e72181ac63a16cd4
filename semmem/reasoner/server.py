"""One HermiT JVM kept running for a memory, so that a learning step pays for reasoning, not
for starting Java.

HermiT's command line started as a process of its own costs about a second before it reasons
(the JVM starts, loads the OWL API and HermiT, and runs them cold); a warm JVM classifies the
shipped prior in about 0.1 s. ``HermitServer`` starts ``SemmemHermitServer`` (Java, shipped
compiled beside its source in ``semmem/reasoner/java/``; ``make reasoner-server`` rebuilds
it) on its first request and hands it HermiT command lines one at a time; each reply is what
that command line would have printed as a process of its own, and its exit status, so
callers read it exactly as before.

Whenever the server cannot answer (its class or Java is missing, it died, it answered
something else) the request is run as a process of its own instead: the server makes things
faster, never different. A request past its time limit kills the server (the next request
starts a fresh one) and is an error, as it is for a process of its own. The server ends when
it is closed, when its owner's process ends (its input closes), or after ``IDLE_S`` seconds
without a request.
"""

from __future__ import annotations

import os
import selectors
import subprocess
import threading
import time
import weakref
from dataclasses import dataclass
from pathlib import Path

from semmem.errors import OntologyError
from semmem.reasoner.hermit import TIMEOUT_S, hermit_classpath, java_executable

PROTOCOL = "1"  # SemmemHermitServer.PROTOCOL
SERVER_CLASS = "SemmemHermitServer"
SERVER_DIR = Path(__file__).resolve().parent / "java"
IDLE_S = 300  # the server ends itself after this long without a request
REUSE_S = 240  # ... and is not reused after this long (a fresh one is started instead)
START_S = 60.0  # the longest the server may take to say it is ready


@dataclass(frozen=True)
class HermitRun:
    """What one run of HermiT's command line printed, and its exit status."""

    returncode: int
    stdout: str
    stderr: str


def run_hermit(args: list[str], server: HermitServer | None = None,
               timeout_s: float = TIMEOUT_S) -> HermitRun:
    """Run HermiT's command line with ``args``: on ``server`` when one is given (and can),
    else as a process of its own.

    Raises:
        OntologyError: HermiT took longer than ``timeout_s``.
    """
    if server is not None:
        done = server.run(args, timeout_s)
        if done is not None:
            return done
    return run_process(args, timeout_s)


def run_process(args: list[str], timeout_s: float = TIMEOUT_S) -> HermitRun:
    """HermiT's command line as a process of its own."""
    cmd = [java_executable(), "-Xmx1g", "-cp", hermit_classpath(),
           "org.semanticweb.HermiT.cli.CommandLine", *args]
    try:
        done = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout_s,
                              check=False)
    except subprocess.TimeoutExpired:
        raise OntologyError(f"HermiT took more than {timeout_s:g} s") from None
    return HermitRun(done.returncode, done.stdout, done.stderr)


class HermitServer:
    """A HermiT JVM that answers command lines one after another (started when first used).

    Args:
        idle_s: seconds without a request after which the server ends itself.
        class_dir: the folder of ``SemmemHermitServer.class`` (default: the shipped one).

    Attributes:
        started: how many JVMs this server has started (for tests and benchmarks).
        unavailable: why the server is not used (None while it is), e.g. its class is
            missing; every request then runs as a process of its own.
    """

    def __init__(self, idle_s: int = IDLE_S, class_dir: Path = SERVER_DIR) -> None:
        self.idle_s = idle_s
        self.class_dir = class_dir
        self.started = 0
        self.unavailable: str | None = None
        self._process: subprocess.Popen[bytes] | None = None
        self._last_used = 0.0
        self._lock = threading.Lock()
        self._finalizer = weakref.finalize(self, _stop, [None])

    def run(self, args: list[str], timeout_s: float = TIMEOUT_S) -> HermitRun | None:
        """The command line's output, or None when the server cannot answer (the caller
        then runs it as a process of its own).

        Raises:
            OntologyError: HermiT took longer than ``timeout_s`` (the server is stopped).
        """
        if any("\t" in a or "\n" in a for a in args):
            return None  # not expressible in the protocol
        with self._lock:
            # a server that died between requests (killed, out of memory) is seen only when
            # it does not answer: the request goes to a new one, once
            for _attempt in range(2):
                process = self._ready()
                if process is None:
                    return None
                assert process.stdin is not None and process.stdout is not None
                try:
                    process.stdin.write(("\t".join(args) + "\n").encode("utf-8"))
                    process.stdin.flush()
                    reply = _read_reply(process, time.monotonic() + timeout_s)
                except TimeoutError:
                    self._stop_locked()
                    raise OntologyError(f"HermiT took more than {timeout_s:g} s") from None
                except (OSError, EOFError):
                    self._stop_locked()  # it died: a new one is started for the request
                    continue
                except ValueError:
                    self._stop_locked()  # it said something else: a process of its own
                    return None
                self._last_used = time.monotonic()
                return reply
            return None

    def alive(self) -> bool:
        """Whether a server JVM is running now."""
        return self._process is not None and self._process.poll() is None

    @property
    def pid(self) -> int | None:
        """The process id of the server JVM (None when none was started or it was stopped)."""
        return self._process.pid if self._process is not None else None

    def close(self) -> None:
        """Stop the JVM (a later request starts a new one)."""
        with self._lock:
            self._stop_locked()

    # ------------------------------------------------------------------ inside
    def _ready(self) -> subprocess.Popen[bytes] | None:
        if self.unavailable is not None:
            return None
        stale = time.monotonic() - self._last_used > min(REUSE_S, self.idle_s * 0.8)
        if self._process is not None and (self._process.poll() is not None or stale):
            self._stop_locked()
        if self._process is None:
            self._start()
        return self._process

    def _start(self) -> None:
        if not (self.class_dir / f"{SERVER_CLASS}.class").is_file():
            self.unavailable = f"{self.class_dir / SERVER_CLASS}.class is missing"
            return
        cmd = [java_executable(), "-Xmx1g", "-cp",
               f"{hermit_classpath()}{os.pathsep}{self.class_dir}", SERVER_CLASS,
               str(self.idle_s)]
        try:
            process = subprocess.Popen(cmd, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                       stderr=subprocess.DEVNULL)
        except OSError as exc:
            self.unavailable = f"Java cannot be started: {exc}"
            return
        self.started += 1
        try:
            greeting = _read_line(process, time.monotonic() + START_S)
        except (TimeoutError, OSError, EOFError):
            greeting = b""
        if greeting.decode("utf-8", "replace").strip() != f"semmem-hermit {PROTOCOL}":
            _stop([process])
            self.unavailable = (f"the HermiT server did not start (it said "
                                f"{greeting[:80]!r}; expected protocol {PROTOCOL})")
            return
        self._process = process
        self._last_used = time.monotonic()
        self._finalizer.detach()
        self._finalizer = weakref.finalize(self, _stop, [process])

    def _stop_locked(self) -> None:
        if self._process is not None:
            _stop([self._process])
            self._process = None


def _stop(holder: list[subprocess.Popen[bytes] | None]) -> None:
    process = holder[0]
    if process is None or process.poll() is not None:
        return
    try:
        if process.stdin is not None:
            process.stdin.close()  # the server ends at the end of its input
        process.wait(timeout=2)
    except (OSError, subprocess.TimeoutExpired):
        process.kill()
        process.wait()


def _read_reply(process: subprocess.Popen[bytes], deadline: float) -> HermitRun:
    header = _read_line(process, deadline).decode("ascii").split()
    if len(header) != 4 or header[0] != "RESULT":
        raise ValueError(f"not a reply: {header!r}")
    status, out_n, err_n = (int(x) for x in header[1:])
    body = _read_exactly(process, out_n + err_n, deadline)
    return HermitRun(status, body[:out_n].decode("utf-8", "replace"),
                     body[out_n:].decode("utf-8", "replace"))


def _read_line(process: subprocess.Popen[bytes], deadline: float) -> bytes:
    data = b""
    while not data.endswith(b"\n"):
        data += _read_some(process, 1, deadline)
    return data


def _read_exactly(process: subprocess.Popen[bytes], n: int, deadline: float) -> bytes:
    chunks: list[bytes] = []
    got = 0
    while got < n:
        chunk = _read_some(process, n - got, deadline)
        chunks.append(chunk)
        got += len(chunk)
    return b"".join(chunks)


def _read_some(process: subprocess.Popen[bytes], n: int, deadline: float) -> bytes:
    """Up to ``n`` bytes of the server's output, waiting no later than ``deadline``."""
    assert process.stdout is not None
    fd = process.stdout.fileno()
    with selectors.DefaultSelector() as selector:
        selector.register(fd, selectors.EVENT_READ)
        left = deadline - time.monotonic()
        if left <= 0 or not selector.select(left):
            raise TimeoutError
    chunk = os.read(fd, n)
    if not chunk:
        raise EOFError("the HermiT server ended")
    return chunk
