"""Saying what is happening: work that takes more than about 2 s is shown on a terminal
(the label and the seconds), nothing is shown off a terminal, and the simulator's import-time
banner never reaches the terminal."""

from __future__ import annotations

import subprocess
import sys
import time
from pathlib import Path

import pytest

from semmem.cli import conventions

ROOT = Path(__file__).resolve().parents[2]


def test_long_work_is_shown_with_its_label_and_time_on_a_terminal(
        monkeypatch: pytest.MonkeyPatch, capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.setattr(sys.stderr, "isatty", lambda: True)
    monkeypatch.setattr(conventions, "SHOW_AFTER_S", 0.1)
    activity = conventions.terminal_activity()
    with activity("learning it: the shapes and HermiT check the step"):
        time.sleep(0.5)
    shown = capsys.readouterr().err
    assert "semmem: learning it: the shapes and HermiT check the step … 0 s" in shown
    assert shown.rstrip().endswith(" s") and "check the step: 0." in shown
    with activity("quick"):
        pass
    assert capsys.readouterr().err == ""   # work shorter than the threshold: nothing


def test_off_a_terminal_nothing_is_shown(capsys: pytest.CaptureFixture[str]) -> None:
    with conventions.terminal_activity()("long work"):
        time.sleep(0.05)
    assert capsys.readouterr().err == ""


def test_the_simulators_banner_never_reaches_the_terminal() -> None:
    pytest.importorskip("pybullet")
    code = ("from semmem.sim.physics import connect\nclient = connect()\nimport pybullet\n"
            "pybullet.disconnect(client)\nprint('done')")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True,
                         cwd=ROOT, timeout=120)
    assert out.returncode == 0, out.stderr
    assert "build time" not in out.stdout + out.stderr
    assert out.stdout == "done\n"
