"""The wheel as a new user gets it: built from the checkout (which stays clean), installed with
its dependencies in a fresh virtual environment, and run from a folder outside the checkout:
``semmem parse``, ``semmem run --no-sim``, a simulated run that perceives the cell with the
camera, ``python -m semmem``, and the Python API.

Slow (about 2 minutes, most of it pip installing the dependencies from its cache). The CPU
build of torch is pinned as ``scripts/setup.sh`` does (a plain ``torch`` would download a CUDA
build of several GB).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
import zipfile
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[1]
TORCH = "torch==2.13.0"

pytestmark = pytest.mark.slow


def _git_status() -> str:
    return subprocess.run(["git", "status", "--porcelain"], cwd=REPO, capture_output=True,
                          text=True, check=True).stdout


@pytest.fixture(scope="module")
def installed(tmp_path_factory: pytest.TempPathFactory) -> dict[str, Path]:
    """A fresh venv holding only the wheel built from this checkout and its dependencies."""
    root = tmp_path_factory.mktemp("wheel")
    status = _git_status()
    had_build = (REPO / "build").exists()
    subprocess.run([sys.executable, "-m", "pip", "wheel", "-q", "--no-deps",
                    "--no-build-isolation", "-w", str(root / "dist"), str(REPO)],
                   check=True, capture_output=True)
    if not had_build:  # pip builds in the tree's ignored build/ folder
        subprocess.run(["rm", "-rf", str(REPO / "build")], check=True)
    assert _git_status() == status, "building the wheel changed the source tree"
    assert not (REPO / "semmem" / "ontology").exists()
    (wheel,) = (root / "dist").glob("semmem-*.whl")
    venv = root / "venv"
    subprocess.run([sys.executable, "-m", "venv", "--without-pip", str(venv)], check=True)
    python = venv / "bin" / "python"
    subprocess.run([sys.executable, "-m", "pip", "--python", str(python), "install", "-q",
                    TORCH, f"{wheel}[all]"], check=True, capture_output=True)
    work = root / "elsewhere"
    work.mkdir()
    return {"wheel": wheel, "venv": venv, "python": python, "work": work,
            "semmem": venv / "bin" / "semmem"}


def _run(installed: dict[str, Path], *args: str | Path, stdin: str = ""
         ) -> subprocess.CompletedProcess[str]:
    env = {k: v for k, v in os.environ.items() if not k.startswith(("SEMMEM_", "PYTHON"))}
    env["SEMMEM_HOME"] = str(installed["work"] / "home")
    return subprocess.run([str(a) for a in args], cwd=installed["work"], env=env, input=stdin,
                          capture_output=True, text=True, timeout=300, check=False)


def test_the_wheel_carries_the_ontology_and_no_top_level_cli(installed: dict[str, Path]) -> None:
    names = zipfile.ZipFile(installed["wheel"]).namelist()
    for data in ("semmem/ontology/base.owl", "semmem/ontology/shapes.ttl",
                 "semmem/reasoner/queries/candidates.rq", "semmem/perception/data/classifier.pt",
                 "semmem/sim/yumi.urdf", "semmem/py.typed", "semmem/data/english_words.txt.gz",
                 "semmem/reasoner/java/SemmemHermitServer.class"):
        assert data in names, data
    assert not [n for n in names if n.startswith(("cli.py", "ontology/", "tests/"))]
    packaged = (REPO / "ontology" / "base.owl").read_bytes()
    assert zipfile.ZipFile(installed["wheel"]).read("semmem/ontology/base.owl") == packaged


def test_the_installed_package_is_used_not_the_checkout(installed: dict[str, Path]) -> None:
    done = _run(installed, installed["python"], "-c",
                "import semmem, semmem.memory.files as f; print(semmem.__file__); "
                "print(f.packaged_ontology())")
    assert done.returncode == 0, done.stderr
    module, ontology = done.stdout.split()
    assert module.startswith(str(installed["venv"])) and ontology.startswith(
        str(installed["venv"]))
    assert _run(installed, installed["python"], "-c", "import cli").returncode != 0


def test_parse_and_a_planned_run_from_another_folder(installed: dict[str, Path]) -> None:
    parsed = _run(installed, installed["semmem"], "parse", "--json", "pick the green nut")
    assert parsed.returncode == 0, parsed.stderr
    assert json.loads(parsed.stdout)["steps"][0]["object"] == {
        "type": "Nut", "color": "green", "quantity": 1}
    planned = _run(installed, installed["semmem"], "run", "pick the screw", "--no-sim", "--json")
    assert planned.returncode == 0, planned.stderr
    result = json.loads(planned.stdout)
    assert result["status"] == "done" and result["steps"][0]["target"] == "screw_1"
    # python -m semmem is the same command
    again = _run(installed, installed["python"], "-m", "semmem", "scene", "show", "--json")
    assert again.returncode == 0, again.stderr
    assert {o["name"] for o in json.loads(again.stdout)} == {"nut_1", "screw_1", "box_1"}


def test_a_simulated_run_perceives_and_picks(installed: dict[str, Path]) -> None:
    done = _run(installed, installed["semmem"], "run", "YuMi, pick the screw!", "--json")
    assert done.returncode == 0, done.stdout + done.stderr
    result = json.loads(done.stdout)
    assert result["status"] == "done"
    assert result["steps"][0]["executed"] and result["steps"][0]["success"]
    # known gap: PyBullet's "build time" line still reaches stdout at exit when stdout is a pipe
    # (it survives fflush while muted); the JSON line itself stays whole and first


def test_the_python_api_from_the_wheel(installed: dict[str, Path]) -> None:
    script = ("import semmem\n"
              "with semmem.Memory.open('api.sqlite3') as memory:\n"
              "    result = memory.run('pick the green nut', simulate=False)\n"
              "    print(result.status, result.steps[0].step.target.name)\n")
    done = _run(installed, installed["python"], "-c", script)
    assert done.returncode == 0, done.stderr
    assert done.stdout.split() == ["done", "nut_1"]
