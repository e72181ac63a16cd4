"""Perception on real Kinect frames (mOSD, tests/data/real): poses fitted to the table, tall
objects kept whole, nothing typed as a part, the same records every run, clean stdout."""

from __future__ import annotations

import json
import subprocess
import sys
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
import yaml

from semmem.errors import BadInputError
from semmem.perception.frame import PoseSource
from semmem.perception.io import read_rgbd, write_rgbd
from semmem.perception.labelled import labelled_objects, score_frame
from semmem.perception.pipeline import Perceiver, PerceptionConfig
from semmem.perception.sources import frame_from_files

REAL = Path(__file__).resolve().parents[1] / "data" / "real"
FRAMES = sorted(REAL.glob("mosd_learn*.json"))


@pytest.fixture(scope="module")
def real_perceiver(knowledge, template_db, camera) -> Perceiver:  # type: ignore[no-untyped-def]
    return Perceiver(knowledge, template_db, None, PerceptionConfig(fusion="descriptor"), camera)


@pytest.mark.parametrize("meta", FRAMES, ids=lambda p: p.stem)
def test_a_kinect_frame_gets_a_pose_fitted_to_its_table(meta: Path, camera) -> None:  # type: ignore[no-untyped-def]
    loaded = frame_from_files([meta], camera)
    frame = loaded.frame
    assert frame.pose_source == PoseSource.FITTED and frame.has_color
    assert loaded.labels is not None and loaded.labels.shape == frame.depth.shape
    table = frame.points_at(*np.nonzero((loaded.labels >= 1) & (loaded.labels <= 9)
                                        & frame.valid_mask()))
    assert abs(float(np.median(table[:, 2]))) < 0.003  # the table is at z = 0
    assert np.percentile(np.abs(table[:, 2]), 90) < 0.01
    assert 0.4 < frame.camera_position[2] < 1.2  # a camera above a table, as mOSD's


@pytest.mark.parametrize("meta", FRAMES, ids=lambda p: p.stem)
def test_real_objects_are_found_whole_and_never_typed(meta: Path, camera,  # type: ignore[no-untyped-def]
                                                      real_perceiver: Perceiver) -> None:
    loaded = frame_from_files([meta], camera)
    result = real_perceiver.perceive(loaded.frame)
    assert loaded.labels is not None
    truth = labelled_objects(loaded.frame, loaded.labels, result.plane, merge_segments=True)
    score = score_frame(truth, result.objects)
    assert score.false_parts == 0, [r.label for r in result.objects if r.type]
    assert score.found == score.objects
    for det in result.detections:  # each detection is (part of) a labelled object, no blob
        labels = loaded.labels[det.cluster.rows, det.cluster.cols]
        assert np.mean(labels >= 20) > 0.8, (det.record.label, np.unique(labels))
    for t in truth:  # tall boxes and tins keep their height
        nearest = min(result.objects, key=lambda r: np.hypot(r.position[0] - t.centre[0],
                                                             r.position[1] - t.centre[1]))
        assert nearest.dimensions is not None
        assert abs(nearest.dimensions[2] - t.height) < 0.02, (t, nearest)


def test_the_same_frame_gives_the_same_records_in_one_process(camera,  # type: ignore[no-untyped-def]
                                                               real_perceiver: Perceiver,
                                                               knowledge, template_db) -> None:
    frame = frame_from_files([FRAMES[0]], camera).frame
    first = real_perceiver.perceive(frame).objects
    again = real_perceiver.perceive(frame).objects
    other = Perceiver(knowledge, template_db, None, PerceptionConfig(fusion="descriptor"),
                      camera).perceive(frame).objects
    assert first == again == other and first


def _semmem(*args: str, cache: Path) -> subprocess.CompletedProcess[str]:
    env = {"SEMMEM_CACHE_DIR": str(cache), "PATH": "/usr/bin:/bin"}
    return subprocess.run([sys.executable, "-m", "semmem", *args], capture_output=True,
                          text=True, env=env, timeout=300, check=False)


@pytest.mark.slow
def test_two_processes_agree_and_stdout_holds_only_the_scene(tmp_path: Path,
                                                             template_db) -> None:  # type: ignore[no-untyped-def]
    cache = tmp_path / "cache"
    cache.mkdir()
    template_db.save(cache / f"templates-{template_db.key}.npz")
    runs = [_semmem("perceive", "--fusion", "descriptor", str(FRAMES[1]), cache=cache)
            for _ in range(2)]
    assert [r.returncode for r in runs] == [0, 0], runs[0].stderr
    assert runs[0].stdout == runs[1].stdout
    scene = yaml.safe_load(runs[0].stdout)  # nothing but the scene file on stdout
    assert len(scene["objects"]) >= 3 and all("type" not in o for o in scene["objects"])
    assert "fitted to the support plane" in runs[0].stderr
    as_json = _semmem("perceive", "--json", "--fusion", "descriptor", str(FRAMES[1]),
                      cache=cache)
    document = json.loads(as_json.stdout)
    assert document["frame"]["pose_source"] == "fitted to the support plane"
    assert 30 < document["frame"]["camera_tilt_deg"] < 70
    assert len(document["objects"]) == len(scene["objects"])


def test_a_wrong_depth_scale_is_refused_with_the_fix(tmp_path: Path, camera) -> None:  # type: ignore[no-untyped-def]
    frame = frame_from_files([FRAMES[0]], camera).frame
    meta = write_rgbd(frame, tmp_path / "mm", depth_scale=0.001)  # PNG in millimetres
    data = json.loads(meta.read_text())
    data["depth_scale"] = 1.0  # ... read as metres
    meta.write_text(json.dumps(data))
    with pytest.raises(BadInputError) as err:
        read_rgbd([meta])
    assert "median depth" in str(err.value) and err.value.exit_code == 2
    assert err.value.hint is not None and "0.001" in err.value.hint
    assert read_rgbd([meta], depth_scale=0.001).depth.max() < 5.0


def test_a_cloud_in_millimetres_is_refused_and_read_with_units(tmp_path: Path, camera) -> None:  # type: ignore[no-untyped-def]
    o3d = pytest.importorskip("open3d")
    frame = frame_from_files([FRAMES[0]], camera).frame
    k = frame.intrinsics
    rows, cols = np.mgrid[0:k.height, 0:k.width]
    z = np.where(frame.valid_mask(), frame.depth, np.nan).astype(np.float64)
    cam = np.stack([(cols - k.cx) / k.fx * z, (rows - k.cy) / k.fy * z, z], axis=2)
    cloud = o3d.t.geometry.PointCloud()
    cloud.point.positions = o3d.core.Tensor((cam * 1000.0).reshape(-1, 3).astype(np.float32))
    path = tmp_path / "mm.pcd"
    o3d.t.io.write_point_cloud(str(path), cloud)
    text = path.read_bytes()
    assert b"HEIGHT 1" in text  # open3d writes it unorganised: make it the camera's image
    path.write_bytes(text.replace(b"WIDTH 307200", f"WIDTH {k.width}".encode())
                     .replace(b"HEIGHT 1", f"HEIGHT {k.height}".encode()))
    with pytest.raises(BadInputError) as err:
        frame_from_files([path], camera)
    assert err.value.hint is not None and "--units" in err.value.hint
    loaded = frame_from_files([path], camera, units="mm")
    assert not loaded.frame.has_color  # no colour in the cloud
    assert abs(loaded.frame.intrinsics.fx - 525.0) < 0.5


def test_without_colour_every_colour_is_unknown(camera, real_perceiver: Perceiver) -> None:  # type: ignore[no-untyped-def]
    frame = frame_from_files([FRAMES[0]], camera).frame
    grey = replace(frame, rgb=np.zeros_like(frame.rgb), has_color=False)
    records = real_perceiver.perceive(grey).objects
    assert records and all(r.color is None for r in records)


def test_a_pose_that_cannot_be_a_table_is_refused(camera) -> None:  # type: ignore[no-untyped-def]
    from semmem.perception.io import with_fitted_pose

    frame = frame_from_files([FRAMES[0]], camera).frame
    flat = replace(frame, depth=np.where(frame.valid_mask(), np.float32(0.05), np.float32(0)))
    with pytest.raises(BadInputError, match="above the table"):  # a plane 5 cm away
        with_fitted_pose(flat)


def test_an_object_cut_in_two_by_an_occluder_is_one_detection(camera,  # type: ignore[no-untyped-def]
                                                               real_perceiver: Perceiver) -> None:
    loaded = frame_from_files([REAL / "mosd_learn28.json"], camera)
    assert loaded.labels is not None
    segments = [lab for lab in (30, 31) if (loaded.labels == lab).sum() > 500]
    assert len(segments) == 2  # the lying box shows on both sides of the standing one
    result = real_perceiver.perceive(loaded.frame)
    owners = set()
    for lab in segments:
        covering = [k for k, d in enumerate(result.detections)
                    if np.mean(loaded.labels[d.cluster.rows, d.cluster.cols] == lab) > 0.2]
        assert len(covering) == 1
        owners.add(covering[0])
    assert len(owners) == 1 and len(result.detections) == 2
