"""The command line's conventions (docs/cli.md): ``-`` for standard input, piped answers,
``skipped`` instructions, an empty cell after ``scene clear``, format aliases, JSON errors,
``validate --json``, ``--quiet``/``--verbose``, exit 130, 0644 exports, help epilogs, ``--gui``
without a display, and ``shell`` with piped input."""

from __future__ import annotations

import json
import os
import signal
import stat
import subprocess
import sys
from pathlib import Path

import pytest
import rdflib
from click.testing import CliRunner

from semmem.cli import main
from tests.conftest import SCENES

REPO = Path(__file__).resolve().parents[2]


def invoke(*args: str, input: str | None = None, env: dict[str, str] | None = None
           ) -> tuple[int, str, str]:
    result = CliRunner().invoke(main, list(args), input=input, env=env,
                                catch_exceptions=False)
    return result.exit_code, result.stdout, result.stderr


@pytest.fixture
def memory(tmp_path: Path) -> Path:
    return tmp_path / "mem.sqlite3"


def _run_json(*args: str, input: str | None = None) -> tuple[int, list[dict[str, object]]]:
    code, out, _ = invoke("run", *args, "--no-sim", "--json", input=input)
    return code, [json.loads(line) for line in out.splitlines()]


@pytest.mark.parametrize("how", ["pipe", "answers-dash"])
def test_piped_answers_are_read(memory: Path, how: str) -> None:
    extra = ["--answers", "-"] if how == "answers-dash" else []
    code, results = _run_json("YuMi, pick the new object!", "--scene",
                              str(SCENES / "experiment3.yaml"), "--memory", str(memory),
                              *extra, input="sprocket is a part\npick_nut\n")
    assert code == 0, results
    assert results[0]["status"] == "done"
    assert results[0]["steps"][0]["action_individual"] == "pick_sprocket"  # type: ignore[index]


def test_no_input_ignores_a_pipe(memory: Path) -> None:
    code, results = _run_json("YuMi, pick the new object!", "--scene",
                              str(SCENES / "experiment3.yaml"), "--memory", str(memory),
                              "--no-input", input="sprocket is a part\npick_nut\n")
    assert code == 1 and results[0]["status"] == "unknown_concept"


def test_instructions_after_one_not_done_are_reported_skipped(memory: Path) -> None:
    code, results = _run_json("pick the screw", "pick the sprocket", "pick the nut",
                              "pick the box", "--memory", str(memory), "--no-input")
    assert code == 1
    assert [r["status"] for r in results] == ["done", "unknown_concept", "skipped", "skipped"]
    assert [r["instruction"] for r in results][2:] == ["pick the nut", "pick the box"]
    assert "pick the sprocket" in str(results[2]["message"])


def test_scene_clear_leaves_an_empty_cell_not_the_demo_cell(memory: Path) -> None:
    # a memory that never had a scene gets the demo cell
    code, results = _run_json("pick the screw", "--memory", str(memory))
    assert code == 0
    code, _, err = invoke("scene", "clear", "--memory", str(memory))
    assert code == 0, err
    code, results = _run_json("pick the screw", "--memory", str(memory))
    assert code == 1 and results[0]["status"] in ("no_match", "unknown_concept")
    assert results[0]["scene"] == []
    code, out, _ = invoke("scene", "show", "--memory", str(memory))
    assert "yumi_1: YuMi" in out and "the scene graph is empty" in out


def test_scene_load_and_validate_read_standard_input(memory: Path) -> None:
    text = (SCENES / "experiment2.yaml").read_text(encoding="utf-8")
    code, out, err = invoke("scene", "load", "-", "--memory", str(memory), input=text)
    assert code == 0, err
    assert "<stdin>" in out
    code, out, _ = invoke("validate", "-", "--json", "--memory", str(memory), input=text)
    assert code == 0
    assert json.loads(out) == {"file": "-", "ok": True, "records": text.count("type:"),
                               "problems": []}


@pytest.mark.parametrize("args", [(), ("-",)])
def test_parse_reads_standard_input_without_an_instruction_or_with_a_dash(
        memory: Path, args: tuple[str, ...]) -> None:
    code, out, err = invoke("parse", *args, "--json", "--memory", str(memory),
                            input="pick the green nut\nplace it in the box\n")
    assert code == 0, err
    frames = [json.loads(line) for line in out.splitlines()]
    assert [f["steps"][0]["action"] for f in frames] == ["pick", "place"]


def test_validate_json_reports_each_problem(memory: Path) -> None:
    bad = "objects:\n  - {type: Nut, color: plaid, position: [0.3, 0.0, 0.0]}\n"
    code, out, err = invoke("validate", "-", "--json", "--memory", str(memory), input=bad)
    assert code == 2 and err == ""
    report = json.loads(out)
    assert report["ok"] is False and report["problems"]
    assert any("plaid" in p for p in report["problems"])


def test_json_errors_are_json_on_stdout(memory: Path, tmp_path: Path) -> None:
    code, out, err = invoke("run", "pick the nut", "--no-sim", "--json", "--memory", str(memory),
                            "--scene", str(tmp_path / "missing.yaml"))
    assert code == 2 and err == ""
    data = json.loads(out)
    assert data["status"] == "error" and data["error"] == "SceneFileError"
    assert "missing.yaml" in data["message"] and data["exit_code"] == 2
    # a usage error too
    code, out, _ = invoke("run", "--json", "--no-such-option", "x")
    assert code == 2 and json.loads(out)["error"] == "NoSuchOption"


@pytest.mark.parametrize(("alias", "parser"), [("ttl", "turtle"), ("rdf", "xml"),
                                               ("jsonld", "json-ld"), ("ntriples", "nt")])
def test_format_aliases_and_exported_files_are_0644(memory: Path, tmp_path: Path, alias: str,
                                                    parser: str) -> None:
    out = tmp_path / f"k.{alias}"
    code, _, err = invoke("export", "--graph", "prior", "--format", alias, "-o", str(out),
                          "--memory", str(memory))
    assert code == 0, err
    assert len(rdflib.Graph().parse(out, format=parser)) > 100
    assert stat.S_IMODE(out.stat().st_mode) == 0o644


def test_quiet_and_verbose(memory: Path, tmp_path: Path) -> None:
    out = tmp_path / "k.ttl"
    code, _, err = invoke("export", "-o", str(out), "--memory", str(memory))
    assert code == 0 and "wrote" in err
    code, _, err = invoke("export", "-o", str(out), "--memory", str(memory), "--quiet")
    assert code == 0 and err == ""
    code, _, err = invoke("-q", "export", "-o", str(out), "--memory", str(memory))
    assert code == 0 and err == ""
    code, _, err = invoke("run", "pick the new object", "--scene",
                          str(SCENES / "experiment3.yaml"), "--no-sim", "--memory", str(memory),
                          "-v", input="washer\n")
    assert code == 0 and "What is it?" in err and "-> washer" in err


def test_every_command_has_an_example_and_the_exit_statuses() -> None:
    for command in (["run"], ["shell"], ["parse"], ["scene", "load"], ["scene", "clear"],
                    ["validate"], ["export"], ["show"], ["teach"], []):
        code, out, _ = invoke(*command, "--help")
        assert code == 0
        assert "Examples:" in out and "semmem " in out.split("Examples:")[1], command
        assert "Exit status: 0 done" in out and "130 interrupted" in out, command
    assert "_SEMMEM_COMPLETE=bash_source" in invoke("--help")[1]


def test_gui_without_a_display_exits_2_at_once(memory: Path) -> None:
    env = {"DISPLAY": "", "WAYLAND_DISPLAY": ""}
    code, _, err = invoke("run", "pick the screw", "--gui", "--memory", str(memory), env=env)
    assert code == 2 and "--gui needs a display" in err
    assert not memory.exists()  # nothing was written


def test_ctrl_c_exits_130(memory: Path) -> None:
    # a real process, a real SIGINT, while the command waits for an answer on a pipe
    env = dict(os.environ, PYTHONPATH=str(REPO), SEMMEM_HOME=str(memory.parent))
    # Ctrl-C as a terminal's foreground process gets it: a test run started in the background
    # (`pytest &` from a script) ignores SIGINT, its children inherit that, and Python then
    # keeps ignoring it, as a program should
    proc = subprocess.Popen([sys.executable, "-m", "semmem", "shell", "--no-sim", "--memory",
                             str(memory)], stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, env=env, text=True,
                            preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
    assert proc.stdin is not None and proc.stdout is not None
    proc.stdin.write("pick the screw\n")
    proc.stdin.flush()
    assert "pick the screw: done" in proc.stdout.readline()
    proc.send_signal(2)
    # wait with standard input still open: closing it first would let an EOF end the shell
    # before the signal is handled, and the exit status would then say nothing about Ctrl-C
    proc.wait(timeout=60)
    _, err = proc.communicate()
    assert proc.returncode == 130 and "interrupted" in err


def test_shell_with_piped_input_asks_and_exits_non_zero_after_a_failure(memory: Path) -> None:
    code, out, _ = invoke("shell", "--no-sim", "--json", "--memory", str(memory),
                          input="pick the unicorn\nno\npick the screw\n")
    assert code == 1  # "unicorn" is unknown, its question declined; the shell goes on
    results = [json.loads(line) for line in out.splitlines()]
    assert [r["status"] for r in results] == ["unknown_concept", "done"]
    code, out, _ = invoke("scene", "load", str(SCENES / "experiment3.yaml"), "--memory",
                          str(memory))
    code, out, _ = invoke("shell", "--no-sim", "--json", "--memory", str(memory),
                          input="pick the new object\nsprocket is a part\npick_nut\n")
    assert code == 0
    (result,) = [json.loads(line) for line in out.splitlines()]
    assert result["status"] == "done" and result["steps"][0]["target"] == "new_obj_1"


def test_an_invalid_answer_is_asked_again_on_a_terminal(memory: Path) -> None:
    from semmem.app import MemoryOptions, open_store, validator
    from semmem.dialogue.channels import Terminal
    from semmem.memory.scene_update import load_scene
    from semmem.memory.scenefile import read_scene_file
    from semmem.session import Session

    said: list[str] = []
    typed = iter(["7", "clip_9", "clip_2"])
    terminal = Terminal(prompt=lambda _: next(typed), echo=said.append)
    with open_store(MemoryOptions(memory=memory)) as store:
        load_scene(store, read_scene_file(SCENES / "experiment2.yaml"), validator())
        result = Session(store, validator(), terminal).run("pick the clip")
    assert result.status == "done", result.to_json()
    assert [s.step.target.name for s in result.steps] == ["clip_2"]
    assert sum("is none of the proposals" in s for s in said) == 2
