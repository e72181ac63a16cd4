"""Taught tasks through the command line (issue 27): a pick taught where the part lay works
where it lies later; "show me" and `semmem teach` store the same action; a recording written
by hand from docs/formats.md is learned and replayed; a taught action that keeps failing is
reported, and the planner takes a working one of equal specificity."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest
from click.testing import CliRunner

from semmem.cli import main

pytestmark = pytest.mark.slow

DATA = Path(__file__).resolve().parent / "data"
ISSUE_SCENE = """robot: YuMi
objects:
  - {type: Nut, color: green, position: [0.36, 0.12, 0.00325], dimensions: [0.015, 0.013, 0.0065]}
  - {color: orange, position: [0.38, -0.10, 0.006], dimensions: [0.028, 0.028, 0.012]}
"""
ELSEWHERE = """robot: YuMi
objects:
  - {type: Sprocket, color: orange, position: [0.44, 0.15, 0.006], orientation: [0, 0, 2.2],
     dimensions: [0.028, 0.028, 0.012]}
"""


@pytest.fixture(scope="module")
def cli() -> CliRunner:
    pytest.importorskip("pybullet")
    pytest.importorskip("open3d")
    return CliRunner()


def _run(cli: CliRunner, *args: str) -> dict[str, Any]:
    result = cli.invoke(main, ["run", *args, "--json"])
    assert result.exit_code in (0, 1), result.output
    return dict(json.loads(result.stdout.strip().splitlines()[-1]))


def _learn_the_sprocket(cli: CliRunner, tmp_path: Path, answer: str) -> tuple[str, dict]:
    tmp_path.mkdir(parents=True, exist_ok=True)
    memory = str(tmp_path / "m.sqlite3")
    scene = tmp_path / "s1.yaml"
    scene.write_text(ISSUE_SCENE)
    answers = tmp_path / "a.txt"
    answers.write_text(f"sprocket is a part\n{answer}\n")
    first = _run(cli, "YuMi, pick the new object!", "--scene", str(scene), "--answers",
                 str(answers), "--memory", memory)
    return memory, first


def _stored(memory: str, action: str) -> dict[str, Any]:
    from semmem import Memory

    with Memory.open(memory) as opened:
        return dict(json.loads(str(opened.store.action_parameters(action)["demonstration"])))


def test_the_issues_commands_end_done_with_the_sprocket_in_the_output_bin(
        cli: CliRunner, tmp_path: Path) -> None:
    from semmem.sim.cell import SimCell

    memory, first = _learn_the_sprocket(cli, tmp_path, "none")
    assert first["status"] == "refused"
    taught = cli.invoke(main, ["teach", "Sprocket", "--task", "pick", "--memory", memory])
    assert taught.exit_code == 0, taught.output
    picked = _run(cli, "YuMi, pick the sprocket!", "--no-input", "--memory", memory)
    assert picked["status"] == "done", picked
    step = picked["steps"][0]
    assert (step["action_individual"], step["skill"], step["success"]) == (
        "pick_sprocket_taught", "replay", True)
    assert "new_obj_1" not in {o["name"] for o in picked["scene"]}
    with SimCell.load_state(tmp_path / "m.sqlite3.default.simstate") as cell:  # as left
        sprockets = [k for k, o in cell.objects.items() if o.type_name != "Nut"]
        assert len(sprockets) == 1 and cell.in_output_bin(sprockets[0])


def test_show_me_and_teach_store_the_same_action(cli: CliRunner, tmp_path: Path) -> None:
    taught_at, _ = _learn_the_sprocket(cli, tmp_path / "teach", "none")
    assert cli.invoke(main, ["teach", "Sprocket", "--task", "pick",
                             "--memory", taught_at]).exit_code == 0
    shown_at, shown = _learn_the_sprocket(cli, tmp_path / "show", "show me")
    assert shown["status"] == "done", shown
    assert "new action pick_sprocket_taught: YuMi pick Sprocket with skill replay" in \
        shown["learned"]
    taught, by_show = _stored(taught_at, "pick_sprocket_taught"), _stored(shown_at,
                                                                          "pick_sprocket_taught")
    assert taught["task"] == by_show["task"] == "pick"
    assert len(taught["steps"]) == len(by_show["steps"])
    for a, b in zip(taught["steps"], by_show["steps"], strict=True):
        assert (a.get("frame"), a["gripper"], a["motion"]) == (b.get("frame"), b["gripper"],
                                                                b["motion"])
        assert a["pose"] == pytest.approx(b["pose"], abs=1e-3)
    # and either replays where the part lies now
    moved = tmp_path / "elsewhere.yaml"
    moved.write_text(ELSEWHERE)
    for memory in (taught_at, shown_at):
        again = _run(cli, "pick the sprocket", "--scene", str(moved), "--no-input",
                     "--memory", memory)
        assert again["status"] == "done", again
        assert again["steps"][0]["action_individual"] == "pick_sprocket_taught"


def test_a_hand_written_recording_is_learned_and_replayed(cli: CliRunner,
                                                          tmp_path: Path) -> None:
    memory, _ = _learn_the_sprocket(cli, tmp_path, "none")
    saved = tmp_path / "stored.json"
    taught = cli.invoke(main, ["teach", "Sprocket", "--task", "pick", "--demonstration",
                               str(DATA / "demonstrations" / "sprocket-pick.recording.json"),
                               "--save", str(saved), "--memory", memory])
    assert taught.exit_code == 0, taught.output
    assert "new action pick_sprocket_taught" in taught.stdout
    stored = json.loads(saved.read_text())
    assert stored["format"] == "semmem-demonstration" and stored["task"] == "pick"
    assert stored == _stored(memory, "pick_sprocket_taught")
    moved = tmp_path / "elsewhere.yaml"
    moved.write_text(ELSEWHERE)
    picked = _run(cli, "pick the sprocket", "--scene", str(moved), "--no-input",
                  "--memory", memory)
    assert picked["status"] == "done", picked
    assert picked["steps"][0]["message"] == "replayed the demonstration of pick on sprocket_1"


def test_a_recording_without_the_parts_pose_takes_it_from_the_scene(
        cli: CliRunner, tmp_path: Path) -> None:
    memory, _ = _learn_the_sprocket(cli, tmp_path, "none")
    recording = json.loads((DATA / "demonstrations" / "sprocket-pick.recording.json")
                           .read_text())
    del recording["object"]
    for sample in recording["samples"]:  # recorded 2 cm off the middle of the part
        sample["position"][1] += 20
    recorded = tmp_path / "off-centre.json"
    recorded.write_text(json.dumps(recording))
    saved = tmp_path / "stored.json"
    taught = cli.invoke(main, ["teach", "Sprocket", "--task", "pick", "--demonstration",
                               str(recorded), "--save", str(saved), "--memory", memory])
    assert taught.exit_code == 0, taught.output
    grasp = next(s for s in json.loads(saved.read_text())["steps"] if s["gripper"] == "close")
    # new_obj_1, perceived at about (0.381, -0.100), is the part: the grasp 2 cm along its y
    assert grasp["pose"][1] == pytest.approx(0.02, abs=0.003)
    bad = dict(recording, samples=recording["samples"][:5])  # no grasp
    recorded.write_text(json.dumps(bad))
    refused = cli.invoke(main, ["teach", "Sprocket", "--task", "pick", "--demonstration",
                                str(recorded), "--memory", memory])
    assert refused.exit_code == 2
    assert "the recording cannot be taught" in refused.stderr and "never closes" in \
        refused.stderr


def test_a_taught_action_that_keeps_failing_is_reported_and_not_chosen(
        cli: CliRunner, tmp_path: Path) -> None:
    """A pick taught with its grasp 25 mm beside the part fails each time; the history says
    it keeps failing, and once a working pick of equal specificity is taught, that one is
    chosen."""
    memory, _ = _learn_the_sprocket(cli, tmp_path, "none")
    saved = tmp_path / "good.json"
    assert cli.invoke(main, ["teach", "Sprocket", "--task", "pick", "--save", str(saved),
                             "--memory", memory]).exit_code == 0
    assert cli.invoke(main, ["forget", "pick_sprocket_taught", "--memory",
                             memory]).exit_code == 0
    demo = json.loads(saved.read_text())
    for step in demo["steps"]:
        if step.get("frame", "object") == "object":
            step["pose"][0] += 0.025
    broken = tmp_path / "beside.json"
    broken.write_text(json.dumps(demo))
    assert cli.invoke(main, ["teach", "Sprocket", "--task", "pick", "--demonstration",
                             str(broken), "--memory", memory]).exit_code == 0
    for _ in range(2):
        failed = _run(cli, "pick the sprocket", "--no-input", "--memory", memory)
        assert failed["status"] == "failed"
        assert failed["steps"][0]["cause"] == "no_grasp", failed
    shown = cli.invoke(main, ["history", "--experience", "--json", "--memory", memory])
    row = {(r["action"], r["type"]): r for r in json.loads(shown.stdout)["experience"]}[
        ("pick_sprocket_taught", "Sprocket")]
    assert (row["attempts"], row["successes"], row["causes"]) == (2, 0, {"no_grasp": 2})
    assert row["taught"] is True and row["keeps_failing"] is True
    text = cli.invoke(main, ["history", "--experience", "--memory", memory]).stdout
    assert ("pick_sprocket_taught  on Sprocket: worked 0 of 2 times (no_grasp 2); it keeps "
            "failing - learned here") in text
    assert cli.invoke(main, ["teach", "Sprocket", "--task", "pick", "--demonstration",
                             str(saved), "--memory", memory]).exit_code == 0
    picked = _run(cli, "pick the sprocket", "--no-input", "--explain", "--memory", memory)
    assert picked["status"] == "done", picked
    assert picked["steps"][0]["action_individual"] == "pick_sprocket_taught_2"
    assert any("it keeps failing" in line for line in picked["explanation"])
