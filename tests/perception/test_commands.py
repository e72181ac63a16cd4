"""``semmem perceive`` and ``semmem perception`` through click's runner."""

from __future__ import annotations

import json
from pathlib import Path

import pytest
from click.testing import CliRunner

from semmem.cli import main
from semmem.memory.scenefile import read_scene_file, write_scene_file
from semmem.records import PerceivedObject, SceneSpec

pytestmark = pytest.mark.slow


@pytest.fixture
def cache(tmp_path_factory: pytest.TempPathFactory, monkeypatch: pytest.MonkeyPatch,
          template_db: object) -> Path:
    """A cache folder holding the session's template database."""
    from semmem.perception.templates import load_or_build
    from semmem.sim.camera import CellCamera

    folder = tmp_path_factory.getbasetemp() / "cli-cache"
    load_or_build(CellCamera(), cache_dir=folder)
    monkeypatch.setenv("SEMMEM_CACHE_DIR", str(folder))
    return folder


def test_perceive_the_demo_cell_to_a_scene_file(tmp_path: Path, cache: Path) -> None:
    out = tmp_path / "seen.yaml"
    result = CliRunner().invoke(main, ["perceive", "-o", str(out), "--save-frame",
                                           str(tmp_path / "frame")])
    assert result.exit_code == 0, result.output
    spec = read_scene_file(out)
    assert sorted((str(r.type), str(r.color)) for r in spec.objects) == [
        ("Box", "gray"), ("Nut", "green"), ("Screw", "blue")]
    again = CliRunner().invoke(main, ["perceive", str(tmp_path / "frame.json")])
    assert again.exit_code == 0, again.output
    assert again.output.count("type:") == 3


def test_perceive_a_scene_file_with_noise(tmp_path: Path, cache: Path) -> None:
    scene = tmp_path / "scene.yaml"
    write_scene_file(SceneSpec(objects=(
        PerceivedObject(position=(0.4, 0.05, 0.0), type="Washer", color="red"),
        PerceivedObject(position=(0.35, -0.1, 0.0), type="Bolt", color="yellow",
                        orientation=(0.0, 0.0, 1.0)))), scene)
    result = CliRunner().invoke(main, ["perceive", "--scene", str(scene), "--noise", "--seed", "3"])
    assert result.exit_code == 0, result.output
    assert "type: Washer" in result.output and "type: Bolt" in result.output


def test_bad_input_exits_with_status_2(tmp_path: Path, cache: Path) -> None:
    result = CliRunner().invoke(main, ["perceive", "--from", "files"])
    assert result.exit_code == 2
    assert "expected RGB-D or point-cloud FILES" in result.output
    missing = CliRunner().invoke(main, ["perceive", str(tmp_path / "nothing.ply")])
    assert missing.exit_code == 2


def test_build_templates_reuses_a_current_database(cache: Path) -> None:
    result = CliRunner().invoke(main, ["perception", "build-templates", "--cache-dir", str(cache)])
    assert result.exit_code == 0, result.output
    assert "templates of 8 types" in result.output


def test_perceive_json_reports_the_pose_and_what_the_camera_missed(tmp_path: Path,
                                                                   cache: Path) -> None:
    scene = tmp_path / "scene.yaml"
    write_scene_file(SceneSpec(objects=(
        PerceivedObject(position=(0.4, 0.05, 0.0), type="Nut", color="green"),
        PerceivedObject(position=(0.95, 0.0, 0.0), type="Washer", color="red"))), scene)
    result = CliRunner().invoke(main, ["perceive", "--json", "--scene", str(scene)])
    assert result.exit_code == 0, result.output
    document = json.loads(result.stdout)
    assert [o["type"] for o in document["objects"]] == ["Nut"]
    assert document["frame"]["pose_source"] == "cell camera"
    assert abs(document["frame"]["camera_height"] - 0.62) < 0.002
    assert document["unseen"] == [{"index": 1, "type": "Washer", "color": "red",
                                   "position": [0.95, 0.0, 0.0], "reason": "out_of_view",
                                   "detail": "outside the camera's image"}]
    assert "not seen: out_of_view" in result.stderr


def test_convert_a_labelled_cloud_and_perceive_it(tmp_path: Path, cache: Path) -> None:
    import numpy as np

    o3d = pytest.importorskip("open3d")
    h, w = 120, 160
    rows, cols = np.mgrid[0:h, 0:w]
    z = np.full((h, w), 0.7)
    z[40:80, 60:100] = 0.62  # a block 8 cm high in front of a table 70 cm away
    cam = np.stack([(cols - 79.5) / 130.0 * z, (rows - 59.5) / 130.0 * z, z], axis=2)
    cloud = o3d.t.geometry.PointCloud()
    cloud.point.positions = o3d.core.Tensor(cam.reshape(-1, 3).astype(np.float32))
    labels = np.where(z < 0.65, 20, 1).reshape(-1, 1).astype(np.uint32)
    cloud.point.label = o3d.core.Tensor(labels)
    path = tmp_path / "block.pcd"
    o3d.t.io.write_point_cloud(str(path), cloud, write_ascii=True)
    text = path.read_bytes()
    path.write_bytes(text.replace(f"WIDTH {h * w}".encode(), f"WIDTH {w}".encode())
                     .replace(b"HEIGHT 1", f"HEIGHT {h}".encode()))
    result = CliRunner().invoke(main, ["perception", "convert", str(path), "-o",
                                       str(tmp_path / "block")])
    assert result.exit_code == 0, result.output
    assert "no colour, labels, pose to be fitted" in result.output
    meta = json.loads((tmp_path / "block.json").read_text())
    assert abs(meta["fx"] - 130.0) < 0.1 and meta["labels"] == "block_labels.png"
    seen = CliRunner().invoke(main, ["perceive", "--json", str(tmp_path / "block.json")])
    assert seen.exit_code == 0, seen.output
    document = json.loads(seen.stdout)
    assert len(document["objects"]) == 1 and "color" not in document["objects"][0]
    assert document["frame"]["pose_source"] == "fitted to the support plane"
    assert abs(document["objects"][0]["dimensions"][2] - 0.08) < 0.01
