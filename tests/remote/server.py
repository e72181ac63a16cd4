"""A real SPARQL 1.1 server for the tests: Oxigraph (``oxigraph serve``) on loopback.

The server runs in memory on 127.0.0.1 and a free port; ``reset()`` empties its dataset
between tests (SPARQL Update ``DROP ALL``), so each test starts from a bare server.
"""

from __future__ import annotations

import shutil
import socket
import subprocess
import sys
import time
import urllib.error
import urllib.parse
import urllib.request
from pathlib import Path

STARTUP_S = 20.0


def oxigraph_executable() -> str | None:
    """The ``oxigraph`` command beside this Python (the venv), else on PATH; None if absent."""
    beside = Path(sys.executable).with_name("oxigraph")
    if beside.exists():
        return str(beside)
    return shutil.which("oxigraph")


def free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as sock:
        sock.bind(("127.0.0.1", 0))
        return int(sock.getsockname()[1])


class OxigraphServer:
    """``oxigraph serve --bind 127.0.0.1:PORT`` as a child process.

    Args:
        executable: the ``oxigraph`` command.
        location: a folder to persist the data in (None: in memory).
    """

    def __init__(self, executable: str, location: Path | None = None) -> None:
        self.port = free_port()
        args = [executable, "serve", "--bind", f"127.0.0.1:{self.port}"]
        if location is not None:
            args += ["--location", str(location)]
        self.process = subprocess.Popen(args, stdout=subprocess.DEVNULL,
                                        stderr=subprocess.PIPE)
        self.query_url = f"http://127.0.0.1:{self.port}/query"
        self.update_url = f"http://127.0.0.1:{self.port}/update"
        self._wait_ready()

    def _wait_ready(self) -> None:
        deadline = time.monotonic() + STARTUP_S
        while time.monotonic() < deadline:
            if self.process.poll() is not None:
                err = self.process.stderr.read().decode() if self.process.stderr else ""
                raise RuntimeError(f"oxigraph serve exited with {self.process.returncode}: {err}")
            try:
                self.update("INSERT DATA { }")
                return
            except (urllib.error.URLError, ConnectionError):
                time.sleep(0.05)
        self.stop()
        raise RuntimeError(f"oxigraph serve did not answer on port {self.port} "
                           f"within {STARTUP_S} s")

    def update(self, text: str) -> None:
        """Send one SPARQL update."""
        body = urllib.parse.urlencode({"update": text}).encode()
        request = urllib.request.Request(self.update_url, data=body, method="POST", headers={
            "Content-Type": "application/x-www-form-urlencoded"})
        with urllib.request.urlopen(request, timeout=10) as response:
            response.read()

    def query(self, text: str, accept: str = "application/sparql-results+json") -> bytes:
        """Send one SPARQL query over the whole dataset; returns the raw answer."""
        body = urllib.parse.urlencode({"query": text}).encode()
        request = urllib.request.Request(self.query_url, data=body, method="POST", headers={
            "Content-Type": "application/x-www-form-urlencoded", "Accept": accept})
        with urllib.request.urlopen(request, timeout=10) as response:
            return bytes(response.read())

    def reset(self) -> None:
        """Empty the dataset (every named graph and the default graph)."""
        self.update("DROP ALL")

    def stop(self) -> None:
        if self.process.poll() is None:
            self.process.terminate()
            try:
                self.process.wait(timeout=5)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()
        if self.process.stderr is not None:
            self.process.stderr.close()
