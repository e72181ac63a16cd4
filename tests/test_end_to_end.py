"""The paper's experiments end to end: ``semmem run`` in the simulated cell (camera
perception, physical grasps), each instruction on the scene the previous one left."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from semmem.app import MemoryOptions
from semmem.runner import RunOptions, run_instructions
from tests.conftest import SCENES

pytestmark = pytest.mark.slow


def run(memory: Path, *instructions: str, scene: Path | None = None, answers: Path | None = None,
        seed: int = 0, ground_truth: bool = False):  # type: ignore[no-untyped-def]
    return run_instructions(RunOptions(
        memory=MemoryOptions(memory=memory), instructions=list(instructions), scene=scene,
        simulate=True, no_input=answers is None, answers=answers, seed=seed,
        ground_truth=ground_truth))


def test_experiment_1_pick_the_screw_then_the_green_nut(tmp_path: Path) -> None:
    memory = tmp_path / "m.sqlite3"
    first, = run(memory, "YuMi, pick the screw!")
    assert first.status == "done", first.to_json()
    assert first.steps[0].executed and first.steps[0].success
    assert {o["name"] for o in first.scene} == {"nut_1", "box_1"}   # the screw is gone
    second, = run(memory, "YuMi, pick the green nut!")            # a new process, same cell
    assert second.status == "done", second.to_json()
    assert second.steps[0].step.target.name == "nut_1" and second.steps[0].success
    assert {o["name"] for o in second.scene} == {"box_1"}


def test_experiment_2_the_big_clip_then_the_blue_clip(tmp_path: Path) -> None:
    results = run(tmp_path / "m.sqlite3", "YuMi, pick the big clip!", "YuMi, pick the blue clip!",
                  scene=SCENES / "experiment2.yaml")
    assert [r.status for r in results] == ["done", "done"], [r.to_json() for r in results]
    assert [r.steps[0].step.target.name for r in results] == ["clip_1", "clip_2"]
    assert {o["name"] for o in results[-1].scene} == {"clip_3"}


def test_experiment_3_a_new_object_learned_then_picked(tmp_path: Path) -> None:
    answers = tmp_path / "answers.txt"
    answers.write_text("sprocket is a part\npick_nut\n")
    memory = tmp_path / "m.sqlite3"
    result, = run(memory, "YuMi, pick the new object!", scene=SCENES / "experiment3.yaml",
                  answers=answers)
    # what the camera measured of it is kept with the type (issue 10: learning that lasts)
    looks = [f for f in result.learned if f.startswith("what Sprocket looks like: ")]
    assert len(looks) == 1 and looks[0].endswith(
        ", orange, rectangular, a view measured by the camera (signature_sprocket_1)")
    assert [f for f in result.learned if f not in looks] == [
        "new type Sprocket ('sprocket'), a kind of Part", "new_obj_1 is now a Sprocket",
        "new action pick_sprocket: YuMi pick Sprocket with skill pick"]
    assert result.status == "done", result.to_json()
    assert result.steps[0].step.action_individual == "pick_sprocket"
    assert result.steps[0].executed and result.steps[0].success
    assert {o["name"] for o in result.scene} == {"nut_1", "box_1"}
    again, = run(memory, "pick the green nut")  # the next instruction, in a new process
    assert again.status == "done" and again.steps[0].step.target.name == "nut_1"


def test_the_same_seed_gives_the_same_outcome(tmp_path: Path) -> None:
    def outcome(folder: str) -> list[dict]:  # type: ignore[type-arg]
        results = run(tmp_path / folder / "m.sqlite3", "pick the green nut and put it in the box",
                      seed=3)
        data = [r.to_json() for r in results]
        for d in data:
            d["explanation"] = [e.split(" (")[0] for e in d["explanation"]]  # drop timings
        return json.loads(json.dumps(data))

    assert outcome("a") == outcome("b")
