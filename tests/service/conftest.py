"""A real ``semmem serve`` on loopback (any free port) for the service tests, and helpers to
talk to it as a client would (the standard library's HTTP client, no framework)."""

from __future__ import annotations

import http.client
import json
import os
import signal
import subprocess
import sys
import time
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pytest

pytest.importorskip("fastapi", reason="the service needs the 'serve' extra "
                                      "(pip install -e '.[serve]')")
pytest.importorskip("uvicorn", reason="the service needs the 'serve' extra")

ROOT = Path(__file__).resolve().parents[2]


@dataclass
class Service:
    process: subprocess.Popen[bytes]
    url: str
    memory: Path
    log: Path

    @property
    def port(self) -> int:
        return int(self.url.rsplit(":", 1)[1])

    def request(self, method: str, path: str, body: Any = None,
                headers: dict[str, str] | None = None, raw: bytes | None = None,
                timeout: float = 60.0) -> tuple[int, dict[str, str], bytes]:
        connection = http.client.HTTPConnection("127.0.0.1", self.port, timeout=timeout)
        try:
            data = raw if raw is not None else (None if body is None
                                                else json.dumps(body).encode("utf-8"))
            sent = dict(headers or {})
            if data is not None and raw is None:
                sent.setdefault("Content-Type", "application/json")
            connection.request(method, path, data, sent)
            response = connection.getresponse()
            return response.status, dict(response.getheaders()), response.read()
        finally:
            connection.close()

    def json(self, method: str, path: str, body: Any = None, **kw: Any) -> Any:
        status, _, data = self.request(method, path, body, **kw)
        assert status == 200, (status, data)
        return json.loads(data)

    def stop(self, sig: int = signal.SIGTERM, timeout: float = 30.0) -> int:
        if self.process.poll() is None:
            self.process.send_signal(sig)
        return self.process.wait(timeout=timeout)


def start_service(folder: Path, *args: str, memory: Path | None = None,
                  env: dict[str, str] | None = None, embedded: bool = True) -> Service:
    """Start ``semmem serve`` on a memory in ``folder`` (``embedded=False``: on the store that
    ``args`` name, ``--store URL``) and wait for it to listen."""
    memory = memory or folder / "memory.sqlite3"
    url_file = folder / f"serve-{time.monotonic_ns()}.url"
    log = folder / f"serve-{time.monotonic_ns()}.log"
    where = ["--memory", str(memory)] if embedded else []
    command = [sys.executable, "-m", "semmem", "serve", *where, "--port", "0",
               "--url-file", str(url_file), "--poll", "0.1", *args]
    with open(log, "wb") as out:
        process = subprocess.Popen(command, stdout=out, stderr=subprocess.STDOUT, cwd=ROOT,
                                   env={**os.environ, **(env or {})})
    deadline = time.monotonic() + 120
    while not url_file.exists():
        if process.poll() is not None or time.monotonic() > deadline:
            process.kill()
            raise AssertionError(f"semmem serve did not start: {log.read_text()}")
        time.sleep(0.05)
    return Service(process, url_file.read_text().strip(), memory, log)


@pytest.fixture
def service(tmp_path: Path) -> Iterator[Service]:
    srv = start_service(tmp_path)
    yield srv
    srv.stop()
