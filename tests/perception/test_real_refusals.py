"""Refusals name the cause and a fix the command line accepts (issue 26), and the real-frame
scoring counts merges, detections off every object and objects seen twice, and goes on past a
refused frame."""

from __future__ import annotations

import json
import shutil
import sys
from pathlib import Path

import numpy as np
import pytest

from semmem.errors import BadInputError
from semmem.perception.labelled import (
    GoldBox,
    LabelledObject,
    gold_boxes,
    score_boxes,
    score_frame,
)
from semmem.perception.sources import UNITS, frame_from_files
from semmem.records import PerceivedObject

REAL = Path(__file__).resolve().parents[1] / "data" / "real"
BENCH = Path(__file__).resolve().parents[2] / "bench"


def _organised_pcd(path: Path, camera, scale: float) -> Path:  # type: ignore[no-untyped-def]
    """mosd_learn36's frame as an organised PCD in camera coordinates, times ``scale``."""
    o3d = pytest.importorskip("open3d")
    frame = frame_from_files([REAL / "mosd_learn36.json"], camera).frame
    k = frame.intrinsics
    rows, cols = np.mgrid[0:k.height, 0:k.width]
    z = np.where(frame.valid_mask(), frame.depth, np.nan).astype(np.float64)
    cam = np.stack([(cols - k.cx) / k.fx * z, (rows - k.cy) / k.fy * z, z], axis=2)
    cloud = o3d.t.geometry.PointCloud()
    cloud.point.positions = o3d.core.Tensor((cam * scale).reshape(-1, 3).astype(np.float32))
    o3d.t.io.write_point_cloud(str(path), cloud)
    text = path.read_bytes()
    path.write_bytes(text.replace(f"WIDTH {k.width * k.height}".encode(), f"WIDTH {k.width}"
                                  .encode()).replace(b"HEIGHT 1", f"HEIGHT {k.height}".encode()))
    return path


@pytest.mark.parametrize(("scale", "given", "fix"), [
    (1.0, "mm", "leave out --units"),      # metres read as millimetres
    (1000.0, "cm", "give --units mm"),    # millimetres read as centimetres
    (1000.0, None, "give --units mm"),
])
def test_a_wrong_unit_names_a_unit_the_cli_accepts(tmp_path: Path, camera, scale: float,  # type: ignore[no-untyped-def]
                                                   given: str | None, fix: str) -> None:
    path = _organised_pcd(tmp_path / "cloud.pcd", camera, scale)
    with pytest.raises(BadInputError) as err:
        frame_from_files([path], camera, units=given)
    assert err.value.hint is not None and fix in err.value.hint, err.value.hint
    unit = err.value.hint.split("--units ")[1].split()[0] if "give" in fix else None
    assert unit is None or unit in UNITS
    frame_from_files([path], camera, units=unit)  # the fix reads it


def test_a_unit_no_choice_fits_says_so(tmp_path: Path, camera) -> None:  # type: ignore[no-untyped-def]
    path = _organised_pcd(tmp_path / "cloud.pcd", camera, 1e5)  # 10 micrometre units
    with pytest.raises(BadInputError) as err:
        frame_from_files([path], camera)
    assert err.value.hint is not None and "does not offer" in err.value.hint


def _camera_ply(path: Path, camera, jitter: float = 0.0) -> Path:  # type: ignore[no-untyped-def]
    """mosd_learn36's valid points, camera coordinates, as a cloud without an image grid (a
    PLY; optionally moved off their pixel rays by ``jitter`` metres)."""
    o3d = pytest.importorskip("open3d")
    frame = frame_from_files([REAL / "mosd_learn36.json"], camera).frame
    rows, cols = np.nonzero(frame.valid_mask())
    k = frame.intrinsics
    z = frame.depth[rows, cols].astype(np.float64)
    cam = np.stack([(cols - k.cx) / k.fx * z, (rows - k.cy) / k.fy * z, z], axis=1)
    cam[:, :2] += np.random.default_rng(0).normal(0.0, jitter, (len(cam), 2)) if jitter else 0
    cloud = o3d.t.geometry.PointCloud()
    cloud.point.positions = o3d.core.Tensor(cam.astype(np.float32))
    o3d.t.io.write_point_cloud(str(path), cloud)
    return path


def test_a_camera_cloud_without_its_grid_is_put_back_on_it(tmp_path: Path, camera,  # type: ignore[no-untyped-def]
                                                           perceiver) -> None:
    organised = frame_from_files([REAL / "mosd_learn36.json"], camera).frame
    loaded = frame_from_files([_camera_ply(tmp_path / "camera.ply", camera)], camera)
    k = loaded.frame.intrinsics
    assert k.fx == pytest.approx(organised.intrinsics.fx, rel=1e-4)
    assert int(loaded.frame.valid_mask().sum()) == int(organised.valid_mask().sum())
    assert loaded.frame.camera_position[2] == pytest.approx(organised.camera_position[2],
                                                            abs=0.005)
    seen = perceiver.perceive(loaded.frame).objects
    assert len(seen) == len(perceiver.perceive(organised).objects) > 0


def test_a_camera_cloud_off_any_grid_names_the_pose(tmp_path: Path, camera) -> None:  # type: ignore[no-untyped-def]
    with pytest.raises(BadInputError) as err:
        frame_from_files([_camera_ply(tmp_path / "merged.ply", camera, jitter=0.002)], camera)
    assert "camera's own coordinates" in err.value.message
    assert err.value.hint is not None and "--camera-to-base" in err.value.hint


def _detection(x: float, y: float, typed: bool = False) -> PerceivedObject:
    return PerceivedObject(position=(x, y, 0.05), type="Nut" if typed else None,
                           dimensions=(0.05, 0.05, 0.1), source="perception")


def test_scoring_counts_merges_off_object_and_extra_detections() -> None:
    labels = np.zeros((40, 40), np.int64)
    labels[:, :] = 1  # table
    labels[5:15, 5:15] = 20  # object 2
    labels[5:15, 25:35] = 30  # object 3
    labels[25:35, 5:15] = 40  # object 4
    truth = [LabelledObject(label=k, pixels=100, centre=(0.0, 0.0), long_side=0.1,
                            short_side=0.1, height=0.1) for k in (2, 3, 4)]

    def pix(mask: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        return np.nonzero(mask)

    merged = np.zeros_like(labels, bool)
    merged[5:15, 5:35] = True  # objects 2 and 3, and the table between them
    piece_a = np.zeros_like(merged)
    piece_a[25:35, 5:12] = True  # most of object 4
    piece_b = np.zeros_like(merged)
    piece_b[25:35, 12:15] = True  # the rest of object 4: seen twice
    table = np.zeros_like(merged)
    table[20:24, 20:30] = True  # a phantom on the table
    dets = [_detection(0, 0), _detection(0, 0), _detection(0, 0), _detection(0, 0, True)]
    score = score_frame(truth, dets, labels=labels, pixels=[pix(merged), pix(piece_a),
                                                            pix(piece_b), pix(table)])
    assert (score.merged, score.off_object, score.extra, score.false_parts) == (1, 1, 1, 1)


def test_scoring_against_gold_boxes() -> None:
    boxes = gold_boxes([{"box": [0, 0, 10, 10]}, {"box": [20, 0, 30, 10]},
                        {"box": [0, 20, 10, 30], "border": True}])
    assert boxes[2] == GoldBox(box=(0, 20, 10, 30), border=True)
    rows, cols = np.mgrid[0:10, 0:30]
    both = (rows.ravel(), cols.ravel())  # one detection over the first two boxes
    rows, cols = np.mgrid[22:28, 2:8]
    third = (rows.ravel(), cols.ravel())
    rows, cols = np.mgrid[40:45, 40:45]
    off = (rows.ravel(), cols.ravel())
    score = score_boxes(boxes, [_detection(0, 0)] * 3, [both, third, off])
    # the merged detection's centroid lies between its two boxes: it finds neither
    assert (score.objects, score.found, score.merged, score.off_object) == (3, 1, 1, 2)
    with pytest.raises(BadInputError, match="gold box"):
        gold_boxes([{"box": [1, 2]}])


def test_the_benchmark_reports_a_refused_frame_and_goes_on(tmp_path: Path, knowledge,  # type: ignore[no-untyped-def]
                                                           template_db, camera) -> None:
    sys.path.insert(0, str(BENCH))
    try:
        import real_frames
    finally:
        sys.path.remove(str(BENCH))
    from semmem.perception.pipeline import Perceiver, PerceptionConfig

    for name in ("mosd_learn36.json", "mosd_learn36_color.png", "mosd_learn36_depth.png",
                 "mosd_learn36_labels.png"):
        shutil.copyfile(REAL / name, tmp_path / name)
    meta = json.loads((REAL / "mosd_learn36.json").read_text())
    meta["depth_scale"] = 1.0  # a 0.1 mm PNG read as metres: refused
    (tmp_path / "bad.json").write_text(json.dumps(meta))
    perceiver = Perceiver(knowledge, template_db, None, PerceptionConfig(fusion="descriptor"),
                          camera)
    score = real_frames.score_folder(tmp_path, perceiver, perceiver, route="fitted",
                                     verbose=False)
    assert [name for name, _ in score.refused] == ["bad.json"]
    assert "median depth" in score.refused[0][1]
    assert len(score.objects) == 1 and score.objects[0].found == score.objects[0].objects
    given = real_frames.score_folder(tmp_path, perceiver, perceiver, route="given",
                                     verbose=False)
    assert len(given.objects) == 1 and given.objects[0].found == given.objects[0].objects
