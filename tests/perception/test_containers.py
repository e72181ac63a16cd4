"""Parts in a box or on a tray are seen there; a part put in the box is picked again from it
with camera perception; what the camera does not see of a scene file is reported, with why."""

from __future__ import annotations

import math
from pathlib import Path

import pytest

from semmem.app import MemoryOptions
from semmem.memory.scenefile import read_scene_file
from semmem.perception.accounting import UnseenReason
from semmem.perception.pipeline import Perceiver
from semmem.records import PerceivedObject, SceneSpec
from semmem.runner import RunOptions, run_instructions
from semmem.sim import parts
from semmem.sim.cell import SimCell

SCENE = """\
robot: YuMi
objects:
  - {type: Box, color: gray, position: [0.44, 0.0, 0.025], dimensions: [0.12, 0.09, 0.05]}
  - {type: Tray, color: blue, position: [0.45, -0.17, 0.01], dimensions: [0.16, 0.11, 0.02]}
  - {type: Screw, color: blue, position: [0.36, 0.15, 0.0053], orientation: [0, 0, -0.4]}
"""


def _scene(tmp_path: Path, text: str = SCENE) -> SceneSpec:
    path = tmp_path / "scene.yaml"
    path.write_text(text)
    return read_scene_file(path)


INSIDE = (("Box", None, (0.44, 0.0), 0.0), ("Tray", None, (0.45, -0.17), 0.0),
          ("Nut", (0.1, 0.7, 0.2, 1.0), (0.43, 0.015), 0.003),
          ("Washer", (0.9, 0.8, 0.1, 1.0), (0.46, -0.02), 0.003),
          ("Clip", (0.8, 0.1, 0.1, 1.0), (0.47, -0.17), 0.003),
          ("Screw", (0.1, 0.2, 0.8, 1.0), (0.36, 0.15), 0.0))


def test_parts_in_a_box_and_on_a_tray_are_seen_there(client: int,
                                                     perceiver: Perceiver) -> None:
    parts.spawn_table(client)
    for i, (name, rgba, (x, y), floor) in enumerate(INSIDE):
        model = parts.part_model(name)
        parts.spawn_model(client, model, rgba or (0.5, 0.5, 0.5, 1.0),
                          (x, y, floor + model.extents[2] / 2), (0.0, 0.0, 0.3 * i))
    seen = {r.type: r for r in perceiver.perceive_frame(perceiver.camera.render(client))}
    assert sorted(map(str, seen)) == ["Box", "Clip", "Nut", "Screw", "Tray", "Washer"]
    for name, _, xy, floor in INSIDE:
        got = seen[name]
        assert math.dist(got.position[:2], xy) < 0.003, name
        assert got.dimensions is not None
        assert abs(got.position[2] - (floor + got.dimensions[2] / 2)) < 0.0015, name
        if floor:
            assert "stands on a surface 3 mm high" in str(got.label)
    assert seen["Box"].dimensions is not None and abs(seen["Box"].dimensions[2] - 0.05) < 0.002


def test_what_a_scene_file_has_but_the_camera_misses_is_reported(
        tmp_path: Path, perceiver: Perceiver) -> None:
    spec = _scene(tmp_path)
    stated = (
        *spec.objects,
        PerceivedObject(position=(0.90, 0.0, 0.001), type="Washer", color="red"),
        PerceivedObject(position=(0.60, 0.10, 0.003), type="Nut", color="red"),
        PerceivedObject(position=(0.45, -0.17, 0.003), type="Nut", color="green"),
    )
    with SimCell.from_scene(spec) as cell:
        result = perceiver.perceive(perceiver.camera.render(cell.client_id))
    unseen = perceiver.unseen(stated, result)
    reasons = {u.index: u.reason for u in unseen}
    assert reasons == {3: UnseenReason.OUT_OF_VIEW, 4: UnseenReason.NOT_FOUND,
                       5: UnseenReason.MERGED}, [u.describe() for u in unseen]
    merged = next(u for u in unseen if u.index == 5)
    assert "Tray" in merged.detail


def test_a_scene_object_out_of_view_is_named_when_the_cell_is_built(
        tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    scene = tmp_path / "scene.yaml"
    scene.write_text(SCENE + "  - {type: Nut, color: red, position: [0.9, 0.0, 0.00325]}\n")
    result, = run_instructions(RunOptions(
        memory=MemoryOptions(memory=tmp_path / "m.sqlite3"), instructions=["pick the screw"],
        scene=scene, simulate=True, no_input=True))
    assert result.status == "done", result.to_json()
    err = capsys.readouterr().err
    assert "red Nut at (0.900, 0.000) not seen: out_of_view" in err


@pytest.mark.slow
def test_put_the_nut_in_the_box_then_pick_it_from_the_box(tmp_path: Path) -> None:
    scene = tmp_path / "scene.yaml"
    scene.write_text(Path(__file__).resolve().parents[1].joinpath(
        "data", "scenes", "experiment1.yaml").read_text())
    memory = MemoryOptions(memory=tmp_path / "m.sqlite3")
    put, = run_instructions(RunOptions(memory=memory, instructions=[
        "put the green nut in the box"], scene=scene, simulate=True, no_input=True))
    assert put.status == "done", put.to_json()
    nut = next(o for o in put.scene if o["name"] == "nut_1")  # kept: seen in the box
    box = next(o for o in put.scene if o["name"] == "box_1")
    assert abs(nut["position"][0] - box["position"][0]) < 0.05
    assert abs(nut["position"][1] - box["position"][1]) < 0.04
    assert nut["position"][2] > 0.005  # on the box's floor, above the table
    pick, = run_instructions(RunOptions(memory=memory, instructions=[
        "pick the nut in the box"], simulate=True, no_input=True))  # a new process, same cell
    assert pick.status == "done", pick.to_json()
    assert pick.steps[0].step.target.name == "nut_1" and pick.steps[0].success
    assert {o["name"] for o in pick.scene} == {"box_1", "screw_1"}


@pytest.mark.slow
def test_put_the_clip_on_the_tray_then_pick_it_from_the_tray(tmp_path: Path) -> None:
    # a part put on a tray lies on its floor, 3 mm up, below the rim: "on" a shallow container
    scene = tmp_path / "scene.yaml"
    scene.write_text("""\
robot: YuMi
objects:
  - {type: Tray, color: blue, position: [0.46, 0.0, 0.01], dimensions: [0.16, 0.11, 0.02]}
  - {type: Clip, color: red, position: [0.36, 0.12, 0.003], orientation: [0, 0, 0.2]}
""")
    memory = MemoryOptions(memory=tmp_path / "m.sqlite3")
    results = run_instructions(RunOptions(memory=memory, instructions=[
        "put the red clip on the tray", "pick the clip on the tray"], scene=scene,
        simulate=True, no_input=True))
    assert [r.status for r in results] == ["done", "done"], [r.to_json() for r in results]
    assert results[1].steps[0].step.target.name == "clip_1"
    assert {o["name"] for o in results[1].scene} == {"tray_1"}
