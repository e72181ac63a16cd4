"""The ``semmem`` command: its outputs, its exit statuses, and bad input that changes nothing."""

from __future__ import annotations

import hashlib
import json
import shutil
import sqlite3
import subprocess
from pathlib import Path

import pytest
from click.testing import CliRunner

from semmem.cli import main
from tests.conftest import SCENES


def invoke(*args: str, input: str | None = None) -> tuple[int, str, str]:
    result = CliRunner().invoke(main, list(args), input=input, catch_exceptions=False)
    return result.exit_code, result.stdout, result.stderr


def digest(*paths: Path) -> list[str | None]:
    """What each file holds: a memory file's knowledge (its triples, whatever SQLite keeps
    beside them, such as planner statistics), any other file's bytes."""
    return [_content(p) if p.exists() else None for p in paths]


def _content(path: Path) -> str:
    """(The memory's history, which records every valid run, is left out.)"""
    if path.suffix == ".sqlite3" and path.read_bytes()[:6] == b"SQLite":
        con = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
        try:
            rows = sorted(map(repr, con.execute(
                "SELECT * FROM quads WHERE c NOT IN (SELECT c FROM ontologies WHERE iri "
                "LIKE 'https://w3id.org/semmem/history%')")))
            rows += sorted(map(repr, con.execute("SELECT * FROM semmem_meta")))
        finally:
            con.close()
        return hashlib.sha256("\n".join(rows).encode()).hexdigest()
    return hashlib.sha256(path.read_bytes()).hexdigest()


@pytest.fixture
def memory(tmp_path: Path) -> Path:
    path = tmp_path / "mem.sqlite3"
    code, _, err = invoke("scene", "load", str(SCENES / "experiment1.yaml"), "--memory", str(path))
    assert code == 0, err
    return path


def test_run_no_sim_json(memory: Path) -> None:
    code, out, _ = invoke("run", "YuMi, pick the green nut!", "--no-sim", "--json",
                          "--memory", str(memory))
    assert code == 0
    data = json.loads(out)
    assert data["status"] == "done"
    assert data["steps"] == [{"action": "pick", "actor": "yumi_1", "target": "nut_1",
                              "destination": None, "action_individual": "pick_nut",
                              "skill": "pick", "executed": False, "success": None}]
    assert {o["name"] for o in data["scene"]} == {"nut_1", "screw_1", "box_1"}


def test_several_instructions_give_one_json_line_each(memory: Path) -> None:
    code, out, _ = invoke("run", "pick the screw", "pick the big box", "--no-sim", "--json",
                          "--no-input", "--memory", str(memory))
    lines = [json.loads(line) for line in out.splitlines()]
    assert [d["status"] for d in lines] == ["done", "refused"]
    assert code == 1


def test_no_input_stops_and_changes_nothing(memory: Path) -> None:
    before = digest(memory, memory.with_suffix(".owl"))
    code, out, _ = invoke("run", "pick the gizmo", "--no-sim", "--json", "--no-input",
                          "--memory", str(memory))
    assert code == 1
    assert json.loads(out)["status"] == "unknown_concept"
    assert digest(memory, memory.with_suffix(".owl")) == before


def test_yes_accepts_the_first_proposal(memory: Path) -> None:
    code, out, _ = invoke("run", "pick the green screw", "--no-sim", "--json", "--yes",
                          "--memory", str(memory))
    assert code == 0
    assert json.loads(out)["steps"][0]["target"] == "screw_1"


def test_answers_file(memory: Path, tmp_path: Path) -> None:
    answers = tmp_path / "answers.txt"
    answers.write_text("# the closest match is fine\nyes\n")
    code, out, _ = invoke("run", "pick the green screw", "--no-sim", "--json",
                          "--answers", str(answers), "--memory", str(memory))
    assert code == 0 and json.loads(out)["steps"][0]["target"] == "screw_1"


def test_explain_and_text_output(memory: Path) -> None:
    code, out, _ = invoke("run", "pick the screw", "--no-sim", "--explain", "--memory",
                          str(memory))
    assert code == 0
    assert "pick screw_1 by yumi_1 [pick_screw, skill pick]" in out
    assert "because: 'screw' -> Screw: candidates screw_1" in out


def test_parse_reads_standard_input_line_by_line(tmp_path: Path) -> None:
    code, out, _ = invoke("parse", "--json", "--memory", str(tmp_path / "m.sqlite3"),
                          input="YuMi, pick the green nut!\n\npick the sprocket\n")
    assert code == 0
    frames = [json.loads(line) for line in out.splitlines()]
    assert [f["ok"] for f in frames] == [True, False, True]
    assert frames[0]["steps"][0]["object"] == {"type": "Nut", "color": "green", "quantity": 1}
    assert frames[2]["unknown"] == ["sprocket"]


def test_scene_show_and_clear(memory: Path) -> None:
    code, out, _ = invoke("scene", "show", "--json", "--memory", str(memory))
    assert code == 0 and len(json.loads(out)) == 3
    assert invoke("scene", "clear", "--memory", str(memory))[0] == 0
    assert json.loads(invoke("scene", "show", "--json", "--memory", str(memory))[1]) == []


def test_validate(tmp_path: Path) -> None:
    code, out, _ = invoke("validate", str(SCENES / "workbench.yaml"),
                          "--memory", str(tmp_path / "m.sqlite3"))
    assert code == 0 and "8 records conform" in out


# ------------------------------------------------------------------------- bad input
BAD_SCENES = {
    "malformed.yaml": "objects: [ {type: Nut, position: [0.4, 0, 0]",
    "no_position.yaml": "objects: [{type: Nut, color: green}]",
    "no_colour.yaml": "objects: [{type: Nut, color: sparkly, position: [0.4, 0, 0]}]",
    "nan.yaml": "objects: [{type: Nut, position: [.nan, 0, 0]}]",
    "outside.yaml": "objects: [{type: Nut, position: [0.4, 2.0, 0]}]",
    "unknown_type.yaml": "objects: [{type: Sprocket, position: [0.4, 0, 0]}]",
}


@pytest.mark.parametrize("name", sorted(BAD_SCENES))
def test_bad_scene_files_exit_2_and_change_nothing(memory: Path, tmp_path: Path,
                                                   name: str) -> None:
    path = tmp_path / name
    path.write_text(BAD_SCENES[name])
    before = digest(memory, memory.with_suffix(".owl"))
    for args in (("scene", "load", str(path)), ("validate", str(path)),
                 ("run", "pick the nut", "--no-sim", "--scene", str(path))):
        code, _, err = invoke(*args, "--memory", str(memory))
        assert code == 2, (args, err)
        assert err.startswith("error: ")
    assert digest(memory, memory.with_suffix(".owl")) == before


def test_unreadable_scene_file(memory: Path, tmp_path: Path) -> None:
    code, _, err = invoke("scene", "load", str(tmp_path / "nope.yaml"), "--memory", str(memory))
    assert code == 2 and "does not exist" in err


@pytest.mark.parametrize("instruction", [
    "", "   ", "pick the nut" + " and the nut" * 1000,
    "pick the nut'; DROP GRAPH <x> ; '",
    "pick ?x WHERE { ?x a :Nut }", "pick the nut $(rm -rf /)", "pick the nut `ls`",
    "hello there",
])
def test_bad_instructions_exit_2_and_change_nothing(memory: Path, instruction: str) -> None:
    before = digest(memory, memory.with_suffix(".owl"))
    code, out, _ = invoke("run", instruction, "--no-sim", "--json", "--memory", str(memory))
    assert code == 2
    data = json.loads(out)
    assert data["status"] == "error" and data["steps"] == []
    assert data["message"]
    assert digest(memory, memory.with_suffix(".owl")) == before


def test_corrupt_memory_file(tmp_path: Path) -> None:
    path = tmp_path / "corrupt.sqlite3"
    path.write_bytes(b"this is not a database" * 100)
    before = digest(path)
    code, _, err = invoke("scene", "show", "--memory", str(path))
    assert code == 2 and "not a semmem memory" in err
    assert digest(path) == before


def test_truncated_memory_file(memory: Path) -> None:
    data = memory.read_bytes()
    memory.write_bytes(data[: len(data) // 3])
    code, _, err = invoke("scene", "show", "--memory", str(memory))
    assert code == 2 and "memory" in err


def test_ontology_that_does_not_parse(memory: Path) -> None:
    onto = memory.with_suffix(".owl")
    onto.write_text("<rdf:RDF this is broken")
    before = digest(memory, onto)
    code, _, err = invoke("run", "pick the nut", "--no-sim", "--memory", str(memory))
    assert code == 2 and "does not parse" in err
    assert digest(memory, onto) == before


@pytest.mark.parametrize(("skill", "fragment"), [
    ("teleport", "not registered"),
    ("os.system", "never a code path"),
])
def test_ontology_naming_an_unregistered_skill(memory: Path, skill: str, fragment: str) -> None:
    onto = memory.with_suffix(".owl")
    text = onto.read_text()
    marker = '<skillName rdf:datatype="http://www.w3.org/2001/XMLSchema#string">pick</skillName>'
    assert marker in text
    onto.write_text(text.replace(marker, marker.replace(">pick<", f">{skill}<"), 1))
    before = digest(memory, onto)
    code, _, err = invoke("run", "pick the nut", "--no-sim", "--memory", str(memory))
    assert code == 2 and fragment in err
    assert digest(memory, onto) == before


def test_options_that_exclude_each_other(memory: Path) -> None:
    code, _, err = invoke("run", "pick the nut", "--no-sim", "--yes", "--no-input",
                          "--memory", str(memory))
    assert code == 2 and "exclude each other" in err


# ------------------------------------------------------------------------- export / show
@pytest.mark.parametrize(("fmt", "rapper_syntax"), [
    ("turtle", "turtle"), ("xml", "rdfxml"), ("nt", "ntriples"), ("json-ld", None)])
@pytest.mark.parametrize("graph", ["prior", "scene", "all"])
def test_export_parses_with_an_independent_parser(memory: Path, tmp_path: Path, fmt: str,
                                                  rapper_syntax: str | None, graph: str) -> None:
    out = tmp_path / f"export.{fmt}"
    code, _, err = invoke("export", "--format", fmt, "--graph", graph, "-o", str(out),
                          "--memory", str(memory))
    assert code == 0, err
    import rdflib

    parsed = rdflib.Graph().parse(out, format={"xml": "xml", "nt": "nt", "json-ld": "json-ld",
                                               "turtle": "turtle"}[fmt])
    assert len(parsed) > (100 if graph != "scene" else 20)
    if rapper_syntax is None:
        return
    rapper = shutil.which("rapper")
    if rapper is None:
        pytest.skip("Debian's raptor2-utils (rapper) is not installed; .ci/run installs it")
    done = subprocess.run([rapper, "-i", rapper_syntax, "-c", str(out)], capture_output=True,
                          text=True, check=False)
    assert done.returncode == 0, done.stderr
    assert f"returned {len(parsed)} triples" in done.stderr


@pytest.mark.parametrize("suffix", [".svg", ".png"])
def test_show_draws_the_knowledge_graph(memory: Path, tmp_path: Path, suffix: str) -> None:
    out = tmp_path / f"graph{suffix}"
    code, _, err = invoke("show", "-o", str(out), "--memory", str(memory))
    assert code == 0, err
    data = out.read_bytes()
    if suffix == ".svg":
        text = data.decode()
        assert "<svg" in text and "nut_1" in text and "instance-of" in text
    else:
        assert data.startswith(b"\x89PNG")


def test_show_refuses_other_formats(memory: Path, tmp_path: Path) -> None:
    code, _, err = invoke("show", "-o", str(tmp_path / "g.gif"), "--memory", str(memory))
    assert code == 2 and ".svg, .png or .pdf" in err


# ---------------------------------------------- bad input to teach, forget and history
_STEP = {"pose": [0, 0, 0.08, 0], "motion": "joint", "gripper": "open", "width": 0.03}
BAD_LESSONS: dict[str, tuple[tuple[str, ...], str | None, str]] = {
    # name: (arguments after the command, a demonstration file's text or None, in stderr)
    "not json": (("teach", "Nut", "--task", "pick"), "{steps: [", "not JSON"),
    "a pose of text": (("teach", "Nut", "--task", "pick"), json.dumps(
        {"format": "semmem-demonstration", "version": 1, "task": "pick",
         "steps": [{**_STEP, "pose": [0, 0, "x", 0]}]}), "[dx, dy, dz, dyaw] (finite numbers)"),
    "a pose 3 m away": (("teach", "Nut", "--task", "pick"), json.dumps(
        {"format": "semmem-demonstration", "version": 1,
         "steps": [{**_STEP, "pose": [3.0, 0, 0.08, 0]}]}), "within 1 m"),
    "an unknown gripper event": (("teach", "Nut", "--task", "pick"), json.dumps(
        {"format": "semmem-demonstration", "version": 1,
         "steps": [{**_STEP, "gripper": "wiggle"}]}), "open, close or null"),
    "another task": (("teach", "Nut", "--task", "place"), json.dumps(
        {"format": "semmem-demonstration", "version": 1, "task": "pick",
         "steps": [_STEP]}), "shows the task 'pick'"),
    "another type": (("teach", "Nut", "--task", "pick"), json.dumps(
        {"format": "semmem-demonstration", "version": 1, "object_type": "Screw",
         "steps": [_STEP]}), "recorded on a Screw"),
    "an unknown type": (("teach", "Gizmo", "--task", "pick"), None, "unknown type 'Gizmo'"),
    "nowhere to place": (("teach", "Nut", "--task", "place", "--to", "tray_9"), None,
                         "no 'tray_9' in the scene"),
    "prior knowledge": (("forget", "Nut"), None, "prior knowledge"),
    "a word nothing learned": (("forget", "gizmo"), None, "gizmo"),
    "an update as a query": (("history", "--sparql", "QUERY"), "DELETE WHERE { ?s ?p ?o }",
                             "is an update (DELETE WHERE)"),
    "a query that does not parse": (("history", "--sparql", "QUERY"), "SELECT ?x WHERE {",
                                    "does not parse"),
    "a history too short": (("history", "--keep", "3"), None, "keeps 10 to"),
}


def _everything(path: Path) -> list[str]:
    """Every row of a memory file, its history included."""
    con = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
    try:
        return sorted(map(repr, con.execute("SELECT * FROM quads")))
    finally:
        con.close()


@pytest.mark.parametrize("case", sorted(BAD_LESSONS))
def test_bad_lessons_forgettings_and_queries_exit_2_and_change_nothing(
        memory: Path, tmp_path: Path, case: str) -> None:
    args, text, fragment = BAD_LESSONS[case]
    if text is not None:
        path = tmp_path / "input.txt"
        path.write_text(text)
        args = tuple(str(path) if a == "QUERY" else a for a in args)
        if args[0] == "teach":
            args = (*args, "--demonstration", str(path))
    before = (digest(memory, memory.with_suffix(".owl")), _everything(memory))
    code, out, err = invoke(*args, "--memory", str(memory))
    assert code == 2, (out, err)
    assert fragment in err
    assert (digest(memory, memory.with_suffix(".owl")), _everything(memory)) == before
