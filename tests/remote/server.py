"""Real SPARQL 1.1 servers for the tests, started on loopback: Oxigraph (``oxigraph serve``)
and OpenLink Virtuoso (Debian's ``virtuoso-opensource``, ``virtuoso-t``).

Each runs on 127.0.0.1 and free ports, as a child process of the test run; ``reset()`` empties
what the tests wrote between tests, so each test starts from a bare server.
"""

from __future__ import annotations

import shutil
import socket
import subprocess
import sys
import tempfile
import time
import urllib.error
import urllib.parse
import urllib.request
from pathlib import Path

STARTUP_S = 20.0
VIRTUOSO_STARTUP_S = 90.0
VIRTUOSO_USER = "semmem"
VIRTUOSO_PASSWORD = "s3cret:robot"
SEMMEM_GRAPHS = "https://w3id.org/semmem/"


def oxigraph_executable() -> str | None:
    """The ``oxigraph`` command beside this Python (the venv), else on PATH; None if absent."""
    beside = Path(sys.executable).with_name("oxigraph")
    if beside.exists():
        return str(beside)
    return shutil.which("oxigraph")


def virtuoso_executables() -> tuple[str, str] | None:
    """``virtuoso-t`` and ``isql-vt`` (Debian's virtuoso-opensource), or None if absent."""
    server, isql = shutil.which("virtuoso-t"), shutil.which("isql-vt")
    return (server, isql) if server and isql else None


def free_port() -> int:
    with socket.socket(socket.AF_INET, socket.SOCK_STREAM) as sock:
        sock.bind(("127.0.0.1", 0))
        return int(sock.getsockname()[1])


class SparqlServer:
    """What the tests need of a server: its endpoints, raw updates and queries, reset, stop."""

    name = "sparql"
    query_url: str
    update_url: str
    process: subprocess.Popen[bytes]

    def _post(self, url: str, form: dict[str, str], accept: str = "*/*") -> bytes:
        body = urllib.parse.urlencode(form).encode()
        request = urllib.request.Request(url, data=body, method="POST", headers={
            "Content-Type": "application/x-www-form-urlencoded", "Accept": accept})
        with urllib.request.urlopen(request, timeout=30) as response:
            return bytes(response.read())

    def update(self, text: str) -> None:
        """Send one SPARQL update."""
        self._post(self.update_url, {"update": text})

    def query(self, text: str, accept: str = "application/sparql-results+json") -> bytes:
        """Send one SPARQL query over the server's default dataset; returns the raw answer."""
        return self._post(self.query_url, {"query": text}, accept)

    def reset(self) -> None:
        raise NotImplementedError

    def _wait_ready(self, seconds: float, log: Path | None = None) -> None:
        deadline = time.monotonic() + seconds
        while time.monotonic() < deadline:
            if self.process.poll() is not None:
                err = log.read_text(errors="replace")[-2000:] if log and log.exists() else ""
                raise RuntimeError(f"{self.name} exited with {self.process.returncode}: {err}")
            try:
                self.query("ASK { ?s ?p ?o }")
                return
            except (urllib.error.URLError, ConnectionError):
                time.sleep(0.1)
        self.stop()
        raise RuntimeError(f"{self.name} did not answer within {seconds} s")

    def stop(self) -> None:
        if self.process.poll() is None:
            self.process.terminate()
            try:
                self.process.wait(timeout=20)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()


class OxigraphServer(SparqlServer):
    """``oxigraph serve --bind 127.0.0.1:PORT`` as a child process.

    Args:
        executable: the ``oxigraph`` command.
        location: a folder to persist the data in (None: in memory).
        port: the port to listen on (None: a free one).
    """

    name = "oxigraph"

    def __init__(self, executable: str, location: Path | None = None,
                 port: int | None = None) -> None:
        self.port = port or free_port()
        args = [executable, "serve", "--bind", f"127.0.0.1:{self.port}"]
        if location is not None:
            args += ["--location", str(location)]
        self.process = subprocess.Popen(args, stdout=subprocess.DEVNULL,
                                        stderr=subprocess.DEVNULL)
        self.query_url = f"http://127.0.0.1:{self.port}/query"
        self.update_url = f"http://127.0.0.1:{self.port}/update"
        self._wait_ready(STARTUP_S)

    def reset(self) -> None:
        """Empty the dataset (every named graph and the default graph)."""
        self.update("DROP ALL")


_VIRTUOSO_INI = """\
[Database]
DatabaseFile = {dir}/virtuoso.db
ErrorLogFile = {dir}/virtuoso.log
LockFile = {dir}/virtuoso.lck
TransactionFile = {dir}/virtuoso.trx
xa_persistent_file = {dir}/virtuoso.pxa
[TempDatabase]
DatabaseFile = {dir}/virtuoso-temp.db
TransactionFile = {dir}/virtuoso-temp.trx
[Parameters]
ServerPort = 127.0.0.1:{sql_port}
DisableUnixSocket = 1
NumberOfBuffers = 20000
MaxDirtyBuffers = 12000
CheckpointInterval = 0
DirsAllowed = .
[HTTPServer]
ServerPort = 127.0.0.1:{http_port}
ServerRoot = {dir}
ServerThreads = 10
MaxKeepAlives = 10
KeepAliveTimeout = 10
[SPARQL]
ResultSetMaxRows = 1000000
MaxQueryExecutionTime = 300
MaxQueryCostEstimationTime = 300
"""


class VirtuosoServer(SparqlServer):
    """``virtuoso-t -f`` with a database of its own in a temporary folder, on loopback.

    The anonymous endpoint ``/sparql`` is allowed updates (``GRANT SPARQL_UPDATE TO
    "SPARQL"``, as a deployment that lets cells write without credentials would); the user
    ``semmem`` (password ``VIRTUOSO_PASSWORD``) may update through ``/sparql-auth``, which
    asks for HTTP Digest authentication.
    """

    name = "virtuoso"

    def __init__(self, server: str, isql: str) -> None:
        self._dir = tempfile.TemporaryDirectory(prefix="semmem-virtuoso-")
        folder = Path(self._dir.name)
        self.sql_port, self.port = free_port(), free_port()
        ini = folder / "virtuoso.ini"
        ini.write_text(_VIRTUOSO_INI.format(dir=folder, sql_port=self.sql_port,
                                            http_port=self.port), encoding="utf-8")
        self.process = subprocess.Popen([server, "-f", "-c", str(ini)], cwd=folder,
                                        stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        self.query_url = self.update_url = f"http://127.0.0.1:{self.port}/sparql"
        self.auth_url = f"http://127.0.0.1:{self.port}/sparql-auth"
        self._isql = isql
        self._wait_ready(VIRTUOSO_STARTUP_S, folder / "virtuoso.log")
        self.sql(f'GRANT SPARQL_UPDATE TO "SPARQL"; '
                 f"DB.DBA.USER_CREATE('{VIRTUOSO_USER}', '{VIRTUOSO_PASSWORD}'); "
                 f'GRANT SPARQL_UPDATE TO "{VIRTUOSO_USER}";')

    def sql(self, statements: str) -> str:
        """Run SQL statements as ``dba`` through ``isql-vt``; returns its output."""
        done = subprocess.run([self._isql, f"127.0.0.1:{self.sql_port}", "dba", "dba",
                               f"exec={statements}"], capture_output=True, text=True,
                              timeout=60, check=False)
        if done.returncode != 0 or "*** Error" in done.stdout + done.stderr:
            raise RuntimeError(f"isql-vt failed: {done.stdout}{done.stderr}")
        return done.stdout

    def reset(self) -> None:
        """Drop the graphs the tests wrote (semmem's and ``urn:`` ones); Virtuoso's own system
        graphs stay (``DROP ALL`` would take them too)."""
        import json

        raw = self.query("SELECT DISTINCT ?g WHERE { GRAPH ?g { ?s ?p ?o } }")
        graphs = [b["g"]["value"] for b in json.loads(raw)["results"]["bindings"]]
        mine = [g for g in graphs if g.startswith((SEMMEM_GRAPHS, "urn:"))]
        if mine:
            self.update(" ; ".join(f"DROP SILENT GRAPH <{g}>" for g in mine))

    def stop(self) -> None:
        super().stop()
        self._dir.cleanup()
