"""The HermiT server (semmem.reasoner.server): one JVM per memory, answering exactly as a
process of its own would, and never outliving its owner."""

from __future__ import annotations

import contextlib
import os
import shutil
import signal
import subprocess
import sys
import textwrap
import time
from pathlib import Path

import pytest
import rdflib

from semmem.errors import OntologyError
from semmem.memory.embedded import EmbeddedStore
from semmem.memory.files import packaged_ontology
from semmem.reasoner.classification import classify, reasoner_input
from semmem.reasoner.hermit import hermit_jar
from semmem.reasoner.server import SERVER_DIR, HermitServer, run_hermit, run_process

pytestmark = pytest.mark.slow  # HermiT JVMs started, killed and timed out

ROOT = Path(__file__).resolve().parents[2]
RDF_TYPE = "<http://www.w3.org/1999/02/22-rdf-syntax-ns#type>"
OWL = "http://www.w3.org/2002/07/owl#"
INCONSISTENT = f"""\
<http://x/a> {RDF_TYPE} <http://x/A> .
<http://x/a> {RDF_TYPE} <http://x/B> .
<http://x/A> <{OWL}disjointWith> <http://x/B> .
<http://x/A> {RDF_TYPE} <{OWL}Class> .
<http://x/B> {RDF_TYPE} <{OWL}Class> .
"""


@pytest.fixture(scope="module")
def prior() -> rdflib.Graph:
    return rdflib.Graph().parse(packaged_ontology(), format="xml")


@pytest.fixture
def server():
    hermit = HermitServer()
    yield hermit
    hermit.close()


def _gone(pid: int, within_s: float) -> bool:
    deadline = time.monotonic() + within_s
    while time.monotonic() < deadline:
        try:
            os.kill(pid, 0)
        except ProcessLookupError:
            return True
        try:  # our own child: reap it, else it stays a zombie that kill(0) still finds
            if os.waitpid(pid, os.WNOHANG)[0] == pid:
                return True
        except ChildProcessError:
            pass
        time.sleep(0.1)
    return False


def test_the_server_classifies_as_a_process_of_its_own_and_is_started_once(prior, server):
    alone = classify(prior)
    assert alone.consistent and alone.superclasses  # a real classification to compare
    for _ in range(3):
        assert classify(prior, server) == alone
    assert server.started == 1 and server.alive() and server.unavailable is None


def test_an_inconsistent_or_unreadable_ontology_is_answered_as_by_a_process(tmp_path, server):
    bad = tmp_path / "bad.nt"
    bad.write_text(INCONSISTENT, encoding="utf-8")
    junk = tmp_path / "junk.nt"
    junk.write_text("garbage <<<\n", encoding="utf-8")
    for path in (bad, junk, tmp_path / "missing.nt"):
        args = ["-c", "-O", "-I", path.as_uri()]
        served, alone = server.run(args), run_process(args)
        assert served is not None
        assert served.returncode == alone.returncode
        assert served.stdout == alone.stdout
        # the first lines of what it printed (stack frames differ: the server calls main)
        assert served.stderr.splitlines()[:1] == alone.stderr.splitlines()[:1]
    assert classify(rdflib.Graph().parse(bad, format="nt"), server).consistent is False
    assert server.started == 1  # none of these stopped it


def test_a_server_that_died_between_requests_is_started_again(prior, server):
    classify(prior, server)
    assert server.pid is not None
    os.kill(server.pid, signal.SIGKILL)
    assert classify(prior, server).consistent
    assert server.started == 2


def test_a_request_past_its_time_limit_stops_the_server_and_is_an_error(tmp_path, prior, server):
    path = tmp_path / "prior.nt"
    path.write_bytes(reasoner_input(prior))
    with pytest.raises(OntologyError, match="HermiT took more than"):
        run_hermit(["-c", "-O", "-I", path.as_uri()], server, timeout_s=0.001)
    assert not server.alive()
    assert classify(prior, server).consistent  # the next request starts a fresh one
    assert server.started == 2


def test_without_its_class_every_request_runs_as_a_process_of_its_own(tmp_path, prior):
    hermit = HermitServer(class_dir=tmp_path)
    assert classify(prior, hermit) == classify(prior)
    assert hermit.started == 0
    assert "SemmemHermitServer.class is missing" in str(hermit.unavailable)


def test_the_server_ends_when_it_is_idle(prior):
    hermit = HermitServer(idle_s=1)
    try:
        classify(prior, hermit)
        pid = hermit.pid
        assert pid is not None
        assert _gone(pid, within_s=15)  # ended by itself, not by us
        assert classify(prior, hermit).consistent
        assert hermit.started == 2
    finally:
        hermit.close()


def test_the_server_ends_when_its_owner_dies_without_closing_it(tmp_path):
    script = textwrap.dedent(f"""
        import os, sys
        sys.path.insert(0, {str(ROOT)!r})
        import rdflib
        from semmem.memory.files import packaged_ontology
        from semmem.reasoner.classification import classify
        from semmem.reasoner.server import HermitServer
        hermit = HermitServer()
        classify(rdflib.Graph().parse(packaged_ontology(), format="xml"), hermit)
        print(hermit.pid, flush=True)
        os._exit(0)  # no close, no finaliser
    """)
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                          timeout=120, check=True)
    assert _gone(int(done.stdout.split()[-1]), within_s=15)


def test_a_store_stops_its_own_server_and_leaves_a_shared_one(tmp_path, monkeypatch):
    monkeypatch.setenv("SEMMEM_REASONER_CACHE", str(tmp_path / "cache"))  # so it must reason
    own = EmbeddedStore(tmp_path / "a.sqlite3")
    own.vocabulary()
    assert own.hermit.alive()
    own.close()
    assert not own.hermit.alive()
    shared = HermitServer()
    try:
        for name in ("b", "c"):
            onto = tmp_path / f"{name}.owl"
            text = packaged_ontology().read_text(encoding="utf-8")
            onto.write_text(text.replace("</rdf:RDF>", f"<!-- {name} --></rdf:RDF>"),
                            encoding="utf-8")  # another file, another key: reasoned again
            store = EmbeddedStore(tmp_path / f"{name}.sqlite3", onto, hermit=shared)
            store.vocabulary()
            store.close()
            assert shared.alive()
        assert shared.started == 1
    finally:
        shared.close()


@pytest.mark.skipif(shutil.which("javac") is None,
                    reason="needs a JDK's javac to compile the server's source (the shipped "
                           "class is what runs everywhere else)")
def test_the_shipped_source_compiles_to_a_server_that_answers(tmp_path, prior):
    subprocess.run(["javac", "--release", "17", "-implicit:none", "-sourcepath", str(SERVER_DIR),
                    "-cp", str(hermit_jar()), "-d", str(tmp_path),
                    str(SERVER_DIR / "SemmemHermitServer.java")], check=True, timeout=300)
    hermit = HermitServer(class_dir=tmp_path)
    try:
        assert classify(prior, hermit) == classify(prior)
        assert hermit.started == 1 and hermit.unavailable is None
    finally:
        hermit.close()


def _server_children() -> set[int]:
    """The HermiT server JVMs that are children of this process (from /proc)."""
    found = set()
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            status = (entry / "status").read_text()
            cmdline = (entry / "cmdline").read_bytes()
        except OSError:
            continue
        ppid = next(int(x.split()[1]) for x in status.splitlines() if x.startswith("PPid:"))
        state = next(x.split()[1] for x in status.splitlines() if x.startswith("State:"))
        if ppid == os.getpid() and state != "Z" and b"SemmemHermitServer" in cmdline:
            found.add(int(entry.name))
    return found


@pytest.mark.skipif(not Path("/proc/self/status").exists(), reason="reads /proc (Linux)")
def test_a_store_refused_at_open_stops_the_server_it_started(tmp_path, monkeypatch):
    monkeypatch.setenv("SEMMEM_REASONER_CACHE", str(tmp_path / "cache"))
    onto = tmp_path / "memory.owl"
    text = packaged_ontology().read_text(encoding="utf-8")
    # an individual of two disjoint classes: HermiT finds the ontology inconsistent
    onto.write_text(text.replace("</rdf:RDF>", """
    <owl:Class rdf:about="https://example.org/A"/>
    <owl:Class rdf:about="https://example.org/B">
        <owl:disjointWith rdf:resource="https://example.org/A"/>
    </owl:Class>
    <owl:NamedIndividual rdf:about="https://example.org/both">
        <rdf:type rdf:resource="https://example.org/A"/>
        <rdf:type rdf:resource="https://example.org/B"/>
    </owl:NamedIndividual>
</rdf:RDF>"""), encoding="utf-8")
    before = _server_children()
    with pytest.raises(OntologyError, match="inconsistent"):
        EmbeddedStore(tmp_path / "memory.sqlite3", onto)
    assert _server_children() == before


# ---------------------------------------------------------------------- killed owners
# Issue 29: one SIGKILL in 20 of a learning step left the reasoner's JVM running. A killed
# owner closes the server's input, but a JVM busy with a request reads it only afterwards,
# and a process of its own never reads it. Each test keeps HermiT busy for ever (its input is
# a FIFO nobody writes to), kills the owner with SIGKILL, and expects the JVM gone at once.
_OWNER = """
import os, signal, sys, threading, time
sys.path.insert(0, {root!r})
from semmem.reasoner.server import HermitServer, run_process
fifo = {fifo!r}
mode = {mode!r}
if mode == "server":
    hermit = HermitServer()
    assert hermit.run(["-k", "file://" + {small!r}]).returncode == 0  # answering
    print(hermit.pid, flush=True)
    if {held!r}:  # a child that keeps the server's input open after the owner is gone
        child = os.fork()
        if child == 0:
            time.sleep(60)
            os._exit(0)
        print(child, flush=True)
    threading.Thread(target=hermit.run, args=(["-k", "file://" + fifo],),
                     daemon=True).start()
else:
    threading.Thread(target=run_process, args=(["-k", "file://" + fifo],),
                     daemon=True).start()
time.sleep({busy_s!r})  # the request is under way (HermiT waits on the FIFO)
print("busy", flush=True)
time.sleep(600)
"""


def _java_children(pid: int) -> list[int]:
    out = []
    for entry in Path("/proc").iterdir():
        if not entry.name.isdigit():
            continue
        try:
            stat = (entry / "stat").read_text().rsplit(")", 1)[1].split()
            cmd = (entry / "cmdline").read_bytes()
        except OSError:
            continue
        if int(stat[1]) == pid and b"java" in cmd:
            out.append(int(entry.name))
    return out


@pytest.mark.parametrize("mode, held", [("server", False), ("server", True),
                                        ("process", False)],
                         ids=["server-busy", "server-busy-input-held-open", "process-of-its-own"])
def test_the_reasoner_ends_when_its_owner_is_killed_while_it_reasons(tmp_path, mode, held):
    fifo = tmp_path / "never-written.owl"
    os.mkfifo(fifo)
    small = tmp_path / "elsewhere" / "small.nt"  # not beside the FIFO: HermiT's OWL API
    small.parent.mkdir()                          # opens every file of an ontology's folder
    small.write_text(f"<http://x/A> {RDF_TYPE} <{OWL}Class> .\n")
    script = _OWNER.format(root=str(ROOT), fifo=str(fifo), mode=mode, held=held, small=str(small),
                           busy_s=3.0 if mode == "server" else 5.0)
    owner = subprocess.Popen([sys.executable, "-c", script], stdout=subprocess.PIPE, text=True)
    holder = None
    try:
        assert owner.stdout is not None
        lines = [owner.stdout.readline().strip()
                 for _ in range({"server": 2, "process": 1}[mode] + held)]
        assert lines[-1] == "busy", lines
        holder: int | None = int(lines[1]) if held else None
        java = [int(lines[0])] if mode == "server" else _java_children(owner.pid)
        assert java and all(not _gone(p, within_s=0.2) for p in java), "HermiT is not running"
        owner.send_signal(signal.SIGKILL)
        owner.wait(timeout=10)
        assert all(_gone(p, within_s=5) for p in java), "the reasoner outlived its owner"
        if holder is not None:
            assert not _gone(holder, within_s=0.1)  # its input was still open: the watch did it
    finally:
        owner.kill()
        for pid in [*([holder] if held and holder else []), *_java_children(owner.pid)]:
            with contextlib.suppress(ProcessLookupError):
                os.kill(pid, signal.SIGKILL)
