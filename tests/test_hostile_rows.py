"""The rows of issue 29's table, one test each (two rows, the killed reasoner and the killed
dialogue, are tested where they live: tests/reasoner/test_server.py and
tests/learning/test_dialogue_whole.py). Each case broke the contract in the held-out round
that filed the issue; each is now refused (exit 2, the reason said) or written through, and
the memory is never lost."""

from __future__ import annotations

import http.server
import os
import shutil
import stat
import threading
from pathlib import Path
from typing import Any

import pytest
from click.testing import CliRunner

from semmem.cli import main
from semmem.errors import BadInputError
from semmem.inputs.sparql import check_query
from semmem.outputs.writing import OutputKind, plan_output, write_output
from semmem.user_sparql import QueryLimits, run_query
from tests.cli.test_cli import digest
from tests.conftest import DATA, SCENES

DEMO = DATA / "fuzz" / "demonstration" / "valid.json"


def _run(*args: str, stdin: str | None = None) -> tuple[int, str]:
    result = CliRunner().invoke(main, list(args), input=stdin)
    said = result.stdout + result.stderr
    assert not isinstance(result.exception, Exception) or isinstance(
        result.exception, SystemExit), f"{type(result.exception).__name__}: {result.exception}"
    assert "internal error" not in said and "Traceback" not in said, said
    return result.exit_code, said


@pytest.fixture(scope="module")
def template(tmp_path_factory: pytest.TempPathFactory) -> Path:
    path = tmp_path_factory.mktemp("rows") / "m.sqlite3"
    code, said = _run("scene", "load", str(SCENES / "experiment1.yaml"), "--memory", str(path))
    assert code == 0, said
    code, said = _run("run", "--no-sim", "YuMi, pick the green nut!", "--memory", str(path))
    assert code == 0, said
    return path


@pytest.fixture
def memory(template: Path, tmp_path: Path) -> Path:
    path = tmp_path / "m.sqlite3"
    shutil.copy(template, path)
    shutil.copy(template.with_suffix(".owl"), path.with_suffix(".owl"))
    (tmp_path / "m.sqlite3.lock").touch()
    return path


def _files(memory: Path) -> list[Path]:
    return [memory, memory.with_suffix(".owl"), memory.with_name(memory.name + ".lock")]


# ---------------------------------------------------------------------- 1, 2: -o a memory's file
TARGETS = {
    "the memory file": lambda m: str(m),
    "its ontology file": lambda m: str(m.with_suffix(".owl")),
    "its lock": lambda m: str(m.with_name(m.name + ".lock")),
    "its write-ahead log": lambda m: str(m.with_name(m.name + "-wal")),
    "a folder": lambda m: str(m.parent),
    "./ and ..": lambda m: str(m.parent / "." / "sub" / ".." / m.name),
    "a symbolic link to it": lambda m: _link(m.parent / "link.ttl", m),
    "a link to the ontology file": lambda m: _link(m.parent / "onto.ttl", m.with_suffix(".owl")),
    "a hard link to it": lambda m: _hard(m.parent / "hard.ttl", m),
    "a hard link to the ontology file": lambda m: _hard(m.parent / "hard.owl",
                                                        m.with_suffix(".owl")),
}
COMMANDS = {
    "export": lambda m, out: ["export", "--memory", str(m), "-o", out],
    "export --graph all --format xml": lambda m, out: ["export", "--memory", str(m), "--graph",
                                                      "all", "--format", "xml", "-o", out],
    "export --graph history": lambda m, out: ["export", "--memory", str(m), "--graph",
                                              "history", "-o", out],
    "show": lambda m, out: ["show", "--memory", str(m), "--format", "svg", "-o", out],
    "teach --save": lambda m, out: ["teach", "Nut", "--task", "pick", "--demonstration",
                                    str(DEMO), "--memory", str(m), "--save", out],
    "perceive -o": lambda m, out: ["perceive", str(SCENES / "missing.pcd"), "-o", out],
    "perception train -o": lambda m, out: ["perception", "train", "--scenes", "1",
                                           "--epochs", "1", "-o", out],
}


def _link(link: Path, target: Path) -> str:
    link.symlink_to(target)
    return str(link)


def _hard(link: Path, target: Path) -> str:
    os.link(target, link)
    return str(link)


@pytest.mark.parametrize("command", COMMANDS)
@pytest.mark.parametrize("target", TARGETS)
def test_no_output_option_replaces_a_memorys_file(memory: Path, command: str,
                                                  target: str) -> None:
    (memory.parent / "sub").mkdir()
    out = TARGETS[target](memory)
    if command in ("perceive -o", "perception train -o") and target == (
            "a hard link to the ontology file"):
        # these commands have no --memory: they know a memory's ontology file by its place
        # (m.owl beside the memory m.sqlite3, or SEMMEM_ONTOLOGY), and a hard link to it
        # elsewhere is an ordinary RDF/XML file to them (a memory file is known by content)
        pytest.skip("a hard link to an ontology file is protected for commands that know "
                    "the memory (--memory)")
    before = digest(*_files(memory))
    code, said = _run(*COMMANDS[command](memory, out))
    assert code == 2, said
    assert digest(*_files(memory)) == before
    assert "cannot write" in said or "folder" in said or "directory" in said, said


def test_an_export_of_all_as_the_ontology_file_is_refused_at_opening_and_by_check(
        memory: Path, tmp_path: Path) -> None:
    exported = tmp_path / "all.owl"
    code, said = _run("export", "--memory", str(memory), "--graph", "all", "--format", "xml",
                      "-o", str(exported))
    assert code == 0, said
    original = memory.with_suffix(".owl").read_bytes()
    code, said = _run("check", "--ontology", str(exported))
    assert code == 2 and "holds more than the prior knowledge" in said, said
    shutil.copy(exported, memory.with_suffix(".owl"))  # a user puts it there by hand
    before = digest(memory)
    for _ in range(2):
        code, said = _run("scene", "show", "--memory", str(memory))
        assert code == 2 and "holds more than the prior knowledge" in said, said
    assert digest(memory) == before
    memory.with_suffix(".owl").write_bytes(original)  # put back: the memory works again
    code, said = _run("scene", "show", "--memory", str(memory))
    assert code == 0 and "nut_1" in said, said


# ---------------------------------------------------------------------- 3, 4: devices
def test_a_device_fifo_or_link_as_output_is_written_through_never_replaced(
        tmp_path: Path) -> None:
    assert plan_output("/dev/null", "export").kind is OutputKind.DEVICE
    assert plan_output("/dev/stdout", "export").kind is OutputKind.DESCRIPTOR
    node = tmp_path / "null"
    try:
        os.mknod(node, stat.S_IFCHR | 0o666, os.makedev(1, 3))
    except PermissionError:
        pytest.skip("this user may not make a device node")
    write_output(node, b"some scene\n", what="scene file")
    assert stat.S_ISCHR(os.stat(node).st_mode)
    real = tmp_path / "real.yaml"
    real.write_text("old")
    link = tmp_path / "link.yaml"
    link.symlink_to(real)
    write_output(link, b"new\n", what="scene file")
    assert link.is_symlink() and real.read_text() == "new\n"
    with pytest.raises(BadInputError, match="holds devices"):
        plan_output("/dev/semmem-test-new-file", "export")
    assert not os.path.lexists("/dev/semmem-test-new-file")


@pytest.mark.slow
def test_perceive_o_a_device_leaves_the_device(tmp_path: Path) -> None:
    node = tmp_path / "null"
    try:
        os.mknod(node, stat.S_IFCHR | 0o666, os.makedev(1, 3))
    except PermissionError:
        pytest.skip("this user may not make a device node")
    code, said = _run("perceive", "--scene", str(SCENES / "experiment1.yaml"), "-o", str(node))
    assert code == 0, said
    assert stat.S_ISCHR(os.stat(node).st_mode)
    assert not [p for p in tmp_path.iterdir() if p.name.endswith(".tmp")]


def test_no_lock_or_memory_is_made_in_dev() -> None:
    made = [Path("/dev/full.lock"), Path("/dev/semmem-rows.sqlite3"),
            Path("/dev/semmem-rows.sqlite3.lock")]
    existed = {p for p in made if os.path.lexists(p)}
    try:
        code, said = _run("scene", "show", "--memory", "/dev/full")
        assert code == 2 and "not a file" in said, said
        code, said = _run("scene", "show", "--memory", "/dev/semmem-rows.sqlite3")
        assert code == 2 and "holds devices" in said, said
        assert [p for p in made if os.path.lexists(p)] == sorted(existed)
    finally:
        for p in made:
            if p not in existed and os.path.lexists(p) and not p.is_char_device():
                p.unlink()


# ---------------------------------------------------------------------- 5, 6: user SPARQL
class _Counting(http.server.BaseHTTPRequestHandler):
    count = 0

    def _answer(self) -> None:
        type(self).count += 1
        self.send_response(200)
        self.end_headers()

    do_GET = do_POST = _answer

    def log_message(self, *args: Any) -> None:
        pass


def test_a_query_never_fetches(memory: Path, tmp_path: Path) -> None:
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), _Counting)
    threading.Thread(target=server.serve_forever, daemon=True).start()
    url = f"http://127.0.0.1:{server.server_address[1]}/sparql"
    try:
        for text in (f"SELECT * WHERE {{ SERVICE <{url}> {{ ?s ?p ?o }} }}",
                     f"SELECT * FROM <{url}> WHERE {{ ?s ?p ?o }}",
                     f"LOAD <{url}>"):
            query = tmp_path / "q.rq"
            query.write_text(text)
            code, said = _run("history", "--memory", str(memory), "--sparql", str(query))
            assert code == 2, said
        assert _Counting.count == 0
    finally:
        server.shutdown()


def test_a_query_that_would_fetch_past_the_checks_is_stopped_in_its_process() -> None:
    import rdflib

    def fetching(graph: Any, query: Any, rows: int) -> str:
        import urllib.request

        urllib.request.urlopen("http://127.0.0.1:9/", timeout=1)
        return "fetched"

    with pytest.raises(BadInputError, match="may not urllib Request"):
        run_query(rdflib.Graph(), check_query("ASK { }"), fetching)


def test_a_query_past_its_time_limit_is_stopped_and_says_the_limit(memory: Path,
                                                                   tmp_path: Path) -> None:
    query = tmp_path / "q.rq"
    query.write_text("SELECT (COUNT(*) AS ?n) WHERE { ?a ?b ?c . ?d ?e ?f . ?g ?h ?i . "
                     "?j ?k ?l . ?m ?n2 ?o . ?p ?q ?r }")
    code, said = _run("history", "--memory", str(memory), "--sparql", str(query),
                      "--time-limit", "1")
    assert code == 2 and "time limit of 1 s" in said and "--time-limit" in said, said
    assert QueryLimits().seconds == 10.0  # the documented default


# ---------------------------------------------------------------------- 7, 8: clouds
def test_a_cloud_header_claiming_more_than_the_file_holds_is_refused(tmp_path: Path) -> None:
    pcd = tmp_path / "huge.pcd"
    pcd.write_bytes(b"VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                    b"WIDTH 3500000000\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\n"
                    b"POINTS 3500000000\nDATA binary\n" + bytes(1000))
    ply = tmp_path / "huge.ply"
    ply.write_bytes(b"ply\nformat ascii 1.0\nelement vertex 4294967295\nproperty float x\n"
                    b"property float y\nproperty float z\nend_header\n0 0 0\n")
    for cloud in (pcd, ply):
        code, said = _run("perceive", str(cloud))
        assert code == 2 and "claims" in said, said


def test_a_cloud_that_is_a_device_or_a_fifo_is_refused(tmp_path: Path, monkeypatch) -> None:
    from semmem.inputs import reading

    monkeypatch.setattr(reading, "FIFO_WRITER_WAIT_S", 0.5)
    zero = tmp_path / "zero.pcd"
    zero.symlink_to("/dev/zero")
    fifo = tmp_path / "fifo.ply"
    os.mkfifo(fifo)
    code, said = _run("perceive", str(zero))
    assert code == 2 and "device" in said, said
    code, said = _run("perceive", str(fifo))
    assert code == 2 and "FIFO" in said, said


# ---------------------------------------------------------------------- 11-14: ontology, input
def _edited(memory: Path, old: str, new: str) -> None:
    path = memory.with_suffix(".owl")
    text = path.read_text(encoding="utf-8")
    assert old in text
    path.write_text(text.replace(old, new, 1), encoding="utf-8")


def test_a_verb_as_a_types_label_is_refused_by_check_and_at_opening(memory: Path) -> None:
    _edited(memory, '<owl:Class rdf:about="#Nut">',
            '<owl:Class rdf:about="#Nut">\n  <rdfs:label xml:lang="en">pick</rdfs:label>')
    code, said = _run("check", "--memory", str(memory))
    assert code == 2 and "'pick' is the word of the action Pick and of the type Nut" in said
    code, said = _run("run", "--no-sim", "YuMi, pick the green nut!", "--memory", str(memory))
    assert code == 2 and "one word to several terms" in said, said


def test_a_number_of_the_wrong_datatype_is_named_with_the_datatype(memory: Path) -> None:
    _edited(memory, '<graspForce rdf:datatype="http://www.w3.org/2001/XMLSchema#double">10.0',
            '<graspForce rdf:datatype="http://www.w3.org/2001/XMLSchema#integer">10')
    code, said = _run("check", "--memory", str(memory))
    assert code == 2, said
    assert "of type xsd:double (got '10', of type xsd:integer)" in said, said


def test_nul_is_refused_on_every_input_path(memory: Path, tmp_path: Path) -> None:
    code, said = _run("parse", "--json", "-", "--memory", str(memory),
                      stdin="pick the nut\0 now\n")
    assert code == 0 and '"ok": false' in said and "\\\\x00" in said, said
    code, said = _run("run", "--no-sim", "pick the nut\0 now", "--memory", str(memory))
    assert code == 2 and "'\\x00'" in said, said
    answers = tmp_path / "answers.txt"
    answers.write_bytes(b"sprocket\0 is a part\n")
    code, said = _run("run", "--no-sim", "YuMi, pick the new object!", "--answers",
                      str(answers), "--memory", str(memory))
    assert code == 2 and "NUL" in said, said


def test_a_libraries_printed_warning_stays_off_the_terminal(memory: Path) -> None:
    classes = ('<owl:Class rdf:about="#Foo"><rdfs:subClassOf rdf:resource="#Bar"/>'
               '<rdfs:subClassOf rdf:resource="#Part"/></owl:Class>'
               '<owl:Class rdf:about="#Bar"><rdfs:subClassOf rdf:resource="#Foo"/>'
               '</owl:Class></rdf:RDF>')
    _edited(memory, "</rdf:RDF>", classes)
    code, said = _run("scene", "show", "--memory", str(memory))
    assert code == 0, said
    assert "Owlready2" not in said, said
