"""RGB-D files and point clouds go through the same pipeline as rendered frames."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from semmem.errors import BadInputError
from semmem.perception.io import (
    frame_from_points,
    read_point_cloud,
    read_rgbd,
    write_point_cloud,
    write_rgbd,
)
from semmem.perception.pipeline import Perceiver
from semmem.sim import parts


def _scene(client: int) -> None:
    parts.spawn_table(client)
    parts.spawn_part(client, "Nut", (0.18, 0.61, 0.22, 1.0), (0.36, 0.1), 0.3)
    parts.spawn_part(client, "Screw", (0.14, 0.27, 0.76, 1.0), (0.44, -0.1), -0.4)


def test_rgbd_files_round_trip(tmp_path: Path, client: int, perceiver: Perceiver) -> None:
    _scene(client)
    frame = perceiver.camera.render(client)
    meta = write_rgbd(frame, tmp_path / "shot")
    back = read_rgbd([meta])
    assert np.array_equal(back.rgb, frame.rgb)
    assert np.allclose(back.depth, frame.depth, atol=6e-5)
    assert np.allclose(back.camera_to_base, frame.camera_to_base)
    assert back.intrinsics == frame.intrinsics
    types = sorted(str(r.type) for r in perceiver.perceive_frame(back))
    assert types == ["Nut", "Screw"]


def test_rgbd_files_can_be_given_one_by_one(tmp_path: Path, client: int,
                                             perceiver: Perceiver) -> None:
    _scene(client)
    meta = write_rgbd(perceiver.camera.render(client), tmp_path / "shot")
    data = json.loads(meta.read_text())
    for key in ("color", "depth", "camera_to_base"):
        data.pop(key)
    meta.write_text(json.dumps(data))
    frame = read_rgbd([tmp_path / "shot_depth.png", tmp_path / "shot_color.png", meta],
                      perceiver.camera)
    assert len(perceiver.perceive_frame(frame)) == 2


def test_missing_pieces_are_reported(tmp_path: Path) -> None:
    meta = tmp_path / "m.json"
    meta.write_text(json.dumps({"width": 4, "height": 3, "fx": 1, "fy": 1, "cx": 1, "cy": 1}))
    with pytest.raises(BadInputError, match="16-bit depth PNG"):
        read_rgbd([meta])
    with pytest.raises(BadInputError, match="one JSON intrinsics file"):
        read_rgbd([tmp_path / "a.png"])
    with pytest.raises(BadInputError, match="point cloud file"):
        read_point_cloud(tmp_path / "none.ply")


def test_a_point_cloud_is_perceived_like_the_frame_it_came_from(
        tmp_path: Path, client: int, perceiver: Perceiver) -> None:
    _scene(client)
    frame = perceiver.camera.render(client)
    valid = frame.valid_mask()
    write_point_cloud(tmp_path / "cloud.ply", frame.points_in_base(),
                      frame.rgb[valid].astype(float))
    points, colours = read_point_cloud(tmp_path / "cloud.ply")
    assert colours is not None and len(points) == int(valid.sum())
    again = frame_from_points(points, colours, perceiver.camera)
    assert np.allclose(again.depth[valid], frame.depth[valid], atol=1e-5)
    records = perceiver.perceive_points(points, colours)
    assert sorted((str(r.type), str(r.color)) for r in records) == [("Nut", "green"),
                                                                     ("Screw", "blue")]


@pytest.mark.parametrize(("text", "message"), [
    ("[" * 5000 + "]" * 5000, "nested"),
    ('{"camera_to_base": [[1, 0], [0, 1, 0]]}', "4 x 4"),
    ('{"camera_to_base": "eye"}', "4 x 4"),
    ("1" * 5000, "5,000 characters"),
    ("{'single': 'quotes'}", "JSON"),
])
def test_a_hostile_pose_file_is_refused_with_a_message(tmp_path: Path, text: str,
                                                        message: str) -> None:
    from semmem.perception.io import read_pose_file

    pose = tmp_path / "pose.json"
    pose.write_text(text)
    with pytest.raises(BadInputError, match=message):
        read_pose_file(pose)


def test_a_hostile_intrinsics_file_is_refused_with_a_message(tmp_path: Path) -> None:
    meta = tmp_path / "m.json"
    meta.write_text('{"width": ' * 3000 + "1" + "}" * 3000)
    with pytest.raises(BadInputError, match=r"intrinsics file.*nested"):
        read_rgbd([meta])
