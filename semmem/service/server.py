"""Running the service: ``semmem serve`` (uvicorn on a socket of its own).

The memory is opened before the socket listens (a memory that cannot be opened is an error
at once, exit status 2), and closed after the last request: on SIGTERM or Ctrl-C uvicorn stops
taking connections, lets the requests in flight end (a run that waits for an answer gives up
its question), ends the event streams, and the memory is closed — its last transaction
committed, the simulated cell's state saved, the reasoner stopped. A client that goes away in
the middle of a run loses nothing: the run goes on to its end and is kept in the history.
"""

from __future__ import annotations

import contextlib
import logging
import os
import signal
import socket
import stat
import threading
from collections.abc import Callable, Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

from semmem.errors import BadInputError
from semmem.service.access import AccessPolicy
from semmem.service.core import MemoryService

log = logging.getLogger("semmem")
DEFAULT_PORT = 8765
POLL_S = 1.0  # how often a change by another process is looked for
GRACEFUL_S = 10.0  # how long requests in flight may take to end at shutdown


@dataclass(frozen=True)
class ServeOptions:
    host: str = "127.0.0.1"
    port: int = DEFAULT_PORT
    token: str | None = None
    poll_s: float = POLL_S
    url_file: Path | None = None  # written with the URL once the service listens


def listen(host: str, port: int) -> socket.socket:
    """A listening socket (port 0: any free port).

    Raises:
        BadInputError: the address cannot be bound (in use, not this machine's …).
    """
    family = socket.AF_INET6 if ":" in host.strip("[]") else socket.AF_INET
    sock = socket.socket(family, socket.SOCK_STREAM)
    try:
        sock.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        # answers go out at once (inherited by each connection): without it, an answer's
        # second write waits for the client's delayed acknowledgement, 40 ms a request
        sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        sock.bind((host.strip("[]"), port))
        sock.listen(128)
    except OSError as exc:
        sock.close()
        raise BadInputError(f"cannot listen on {host}:{port}: {exc.strerror or exc}",
                            hint="choose another --port (0: any free one)") from None
    sock.set_inheritable(True)
    return sock


def url_of(sock: socket.socket) -> str:
    host, port = sock.getsockname()[:2]
    shown = f"[{host}]" if ":" in host else host
    return f"http://{shown}:{port}"


def serve(service: MemoryService, options: ServeOptions,
          ready: Callable[[str], None] | None = None) -> int | None:
    """Serve ``service`` until SIGTERM or SIGINT; then close it. Returns the signal that
    stopped it.

    Raises:
        BadInputError: another address than loopback without a token, or the port is taken.
    """
    import uvicorn

    from semmem.service.http import create_app

    policy = AccessPolicy.for_binding(options.host, options.token)
    sock = listen(options.host, options.port)
    url = url_of(sock)
    config = uvicorn.Config(create_app(service, policy), log_level="warning", lifespan="off",
                            timeout_graceful_shutdown=int(GRACEFUL_S), access_log=False,
                            server_header=False)
    server = _Server(config, on_exit=lambda: _stopping(service))
    stop_polling = threading.Event()
    poller = threading.Thread(target=_poll, args=(service, options.poll_s, stop_polling),
                              name="semmem-poll", daemon=True)
    poller.start()
    written: tuple[Path, tuple[int, int, int] | None] | None = None
    try:
        if options.url_file is not None:
            written = _write_url(options.url_file, url, service)
        if ready is not None:
            ready(url)
        server.run(sockets=[sock])
        stopped_by = server.stopped_by
    finally:
        stop_polling.set()
        service.events.close()
        poller.join(timeout=5)
        service.close()
        sock.close()
        if written is not None:
            _remove_url(*written)
    return stopped_by


class _Server:
    """uvicorn's server, which also ends waiting questions and event streams when told to
    stop (else a stream open in a browser would hold the shutdown for its whole grace), and
    which does not raise the signal again once it has stopped (uvicorn does, and the process
    would die of it before the memory is closed): ``stopped_by`` says which signal it was."""

    def __new__(cls, config: Any, on_exit: Callable[[], None]) -> Any:
        import uvicorn

        class Server(uvicorn.Server):
            stopped_by: int | None = None

            def handle_exit(self, sig: int, frame: Any) -> None:
                if self.stopped_by is None:
                    self.stopped_by = sig
                on_exit()
                super().handle_exit(sig, frame)

            @contextlib.contextmanager
            def capture_signals(self) -> Iterator[None]:
                if threading.current_thread() is not threading.main_thread():
                    yield
                    return
                handled = (signal.SIGINT, signal.SIGTERM)
                before = {sig: signal.signal(sig, self.handle_exit) for sig in handled}
                try:
                    yield
                finally:
                    for sig, handler in before.items():
                        signal.signal(sig, handler)

        return Server(config)


def _stopping(service: MemoryService) -> None:
    """Told to stop: waiting questions give up, event streams end."""
    service.questions.stop()
    service.events.close()


def _poll(service: MemoryService, every: float, stop: threading.Event) -> None:
    while not stop.wait(every):
        service.poll()


def _write_url(path: Path, url: str, service: MemoryService
               ) -> tuple[Path, tuple[int, int, int] | None]:
    """Write the URL file (through the output layer: never over the memory's files); the
    file written and its state, so that only that file is removed at exit."""
    from semmem.memory.files import file_state
    from semmem.outputs import write_output

    keep = [service.memory.options.files()]
    written = write_output(path, (url + "\n").encode("utf-8"), what="service's URL file",
                           keep=keep)
    try:
        regular = stat.S_ISREG(os.stat(written).st_mode)
    except OSError:
        regular = False
    return written, file_state(written) if regular else None  # a stream is never removed


def _remove_url(path: Path, state: tuple[int, int, int] | None) -> None:
    """Remove the URL file written, if it is still that file (a regular file no one has
    replaced since): a refused or streamed URL file removes nothing."""
    from semmem.memory.files import file_state

    if state is None or file_state(path) != state:
        return
    with contextlib.suppress(OSError):
        path.unlink()


__all__ = ["DEFAULT_PORT", "ServeOptions", "listen", "serve", "url_of"]
