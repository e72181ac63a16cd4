"""Learning that lasts, end to end through the command line and the simulated cell: a type
learned once (with or without the simulator) is recognised by the camera at a new position
and picked; a taught pick really picks, and the scene graph says so; "show me" teaches a
missing action in dialogue."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest
from click.testing import CliRunner

from semmem.cli import main
from tests.conftest import SCENES

pytestmark = pytest.mark.slow

MOVED = """objects:
  - {type: Nut, color: green, position: [0.36, 0.10, 0.00325]}
  - {position: [0.45, 0.12, 0.006], color: orange, shape: irregular,
     dimensions: [0.028, 0.028, 0.012], orientation: [0, 0, 0.7]}
  - {type: Box, color: gray, position: [0.44, -0.10, 0.025]}
"""


def _run(runner: CliRunner, *args: str) -> dict[str, Any]:
    result = runner.invoke(main, ["run", *args, "--json"])
    assert result.exit_code in (0, 1), result.output
    return dict(json.loads(result.stdout.strip().splitlines()[-1]))


@pytest.fixture(scope="module")
def cli() -> CliRunner:
    pytest.importorskip("pybullet")
    pytest.importorskip("open3d")
    return CliRunner()


@pytest.mark.parametrize("simulated", [False, True], ids=["learned without sim", "with sim"])
def test_a_type_learned_once_is_recognised_elsewhere_and_picked(
        cli: CliRunner, tmp_path: Path, simulated: bool) -> None:
    memory = str(tmp_path / "m.sqlite3")
    answers = tmp_path / "answers.txt"
    answers.write_text("sprocket is a part\npick_nut\n")
    learned = _run(cli, "pick the new object", "--scene", str(SCENES / "experiment3.yaml"),
                   "--answers", str(answers), "--memory", memory,
                   *(() if simulated else ("--no-sim",)))
    assert learned["status"] == "done", learned
    assert any(("a view measured by the camera" in f) == simulated
               for f in learned["learned"] if f.startswith("what Sprocket looks like"))
    moved = tmp_path / "moved.yaml"
    moved.write_text(MOVED)
    seen = cli.invoke(main, ["perceive", "--scene", str(moved), "--json",
                             "--ontology", str(tmp_path / "m.owl")])
    assert seen.exit_code == 0, seen.output
    types = sorted(o.get("type", "-") for o in json.loads(seen.stdout)["objects"])
    assert types == ["Box", "Nut", "Sprocket"]
    named = tmp_path / "named.yaml"  # a scene file that names the learned type, no sizes
    named.write_text("objects:\n  - {type: Sprocket, color: orange, "
                     "position: [0.40, -0.05, 0.006]}\n")
    built = cli.invoke(main, ["perceive", "--scene", str(named), "--json",
                              "--ontology", str(tmp_path / "m.owl")])
    assert built.exit_code == 0, built.output
    assert [o.get("type") for o in json.loads(built.stdout)["objects"]] == ["Sprocket"]
    picked = _run(cli, "pick the sprocket", "--scene", str(moved), "--memory", memory)
    assert picked["status"] == "done", picked
    step = picked["steps"][0]
    assert (step["action_individual"], step["success"]) == ("pick_sprocket", True)
    assert step["target"] not in {o["name"] for o in picked["scene"]}  # in the output bin


def test_a_taught_pick_really_picks_and_show_me_teaches_a_missing_action(
        cli: CliRunner, tmp_path: Path) -> None:
    memory = str(tmp_path / "m.sqlite3")
    answers = tmp_path / "answers.txt"
    answers.write_text("sprocket is a part\nnone\n")
    learned = _run(cli, "pick the new object", "--scene", str(SCENES / "experiment3.yaml"),
                   "--no-sim", "--answers", str(answers), "--memory", memory)
    assert learned["status"] == "refused"  # a type now, but no action picks it
    refused = _run(cli, "pick the sprocket", "--no-input", "--memory", memory)
    assert "show me" in [p["answer"] for p in refused["proposals"]]
    show = tmp_path / "show.txt"
    show.write_text("show me\n")
    picked = _run(cli, "pick the sprocket", "--answers", str(show), "--memory", memory)
    assert picked["learned"] == ["new action pick_sprocket_taught: YuMi pick Sprocket with "
                                 "skill replay"]
    step = picked["steps"][0]
    assert (step["skill"], step["success"]) == ("replay", True), picked
    assert step["message"] == "replayed the demonstration of pick on new_obj_1"
    assert "new_obj_1" not in {o["name"] for o in picked["scene"]}  # it lies in the bin
    listed = cli.invoke(main, ["history", "--json", "--memory", memory])
    learning = [e for e in json.loads(listed.stdout)["episodes"] if e["kind"] == "learning"]
    assert learning[-1]["source"] == "show me"


def test_teach_records_the_task_it_is_asked_for(cli: CliRunner, tmp_path: Path) -> None:
    memory = str(tmp_path / "m.sqlite3")
    assert cli.invoke(main, ["scene", "load", str(SCENES / "experiment1.yaml"),
                             "--memory", memory]).exit_code == 0
    saved = tmp_path / "pick.json"
    taught = cli.invoke(main, ["teach", "Screw", "--task", "pick", "--save", str(saved),
                               "--memory", memory])
    assert taught.exit_code == 0, taught.output
    demo = json.loads(saved.read_text())
    assert demo["task"] == "pick" and any(s.get("frame") == "base" for s in demo["steps"])
    placed = cli.invoke(main, ["teach", "Nut", "--task", "place", "--to", "box_1",
                               "--memory", memory])
    assert placed.exit_code == 0, placed.output
    assert "new action place_nut_taught: YuMi place Nut with skill replay" in placed.stdout
    wrong = cli.invoke(main, ["teach", "Nut", "--task", "pick", "--demonstration", str(saved),
                              "--memory", memory])
    assert wrong.exit_code == 2 and "recorded on a Screw" in wrong.stderr
    run = _run(cli, "put the green nut in the box", "--memory", memory)
    step = run["steps"][0]
    assert (step["action_individual"], step["success"]) == ("place_nut_taught", True), run
