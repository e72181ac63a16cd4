"""The frame record: look-at poses, back-projection and projection, shape checks."""

from __future__ import annotations

import numpy as np
import pytest

from semmem.errors import BadInputError
from semmem.perception.frame import CameraIntrinsics, RGBDFrame, look_at


def _frame(depth: np.ndarray, pose: np.ndarray) -> RGBDFrame:
    h, w = depth.shape
    k = CameraIntrinsics(width=w, height=h, fx=100.0, fy=100.0, cx=(w - 1) / 2, cy=(h - 1) / 2)
    return RGBDFrame(rgb=np.zeros((h, w, 3), np.uint8), depth=depth.astype(np.float32),
                     intrinsics=k, camera_to_base=pose)


def test_look_at_is_a_right_handed_rotation_looking_at_the_target() -> None:
    pose = look_at((0.4, 0.0, 0.6), (0.4, 0.0, 0.0), (1.0, 0.0, 0.0))
    r = pose[:3, :3]
    assert np.allclose(r.T @ r, np.eye(3))
    assert np.isclose(np.linalg.det(r), 1.0)
    assert np.allclose(r[:, 2], [0.0, 0.0, -1.0])  # optical axis down
    assert np.allclose(r[:, 1], [-1.0, 0.0, 0.0])  # image down = towards the robot


def test_look_at_rejects_an_up_vector_along_the_view() -> None:
    with pytest.raises(BadInputError, match="not parallel"):
        look_at((0.0, 0.0, 1.0), (0.0, 0.0, 0.0), (0.0, 0.0, 1.0))


def test_back_projection_and_projection_are_inverse() -> None:
    rng = np.random.default_rng(0)
    pose = look_at((0.4, 0.1, 0.6), (0.45, 0.0, 0.0), (1.0, 0.0, 0.0))
    depth = rng.uniform(0.4, 0.7, (30, 40))
    frame = _frame(depth, pose)
    points = frame.points_in_base()
    pixels = frame.project(points)
    rows, cols = np.nonzero(frame.valid_mask())
    assert np.allclose(pixels[:, 0], cols, atol=1e-6)
    assert np.allclose(pixels[:, 1], rows, atol=1e-6)
    assert np.allclose(frame.points_at(rows, cols), points)


def test_pixels_without_depth_are_not_back_projected() -> None:
    depth = np.full((10, 12), 0.5)
    depth[0, 0] = 0.0
    depth[1, 1] = np.nan
    frame = _frame(depth, np.eye(4))
    assert len(frame.points_in_base()) == 10 * 12 - 2


def test_a_frame_with_mismatched_images_is_refused() -> None:
    k = CameraIntrinsics(width=4, height=3, fx=1, fy=1, cx=1.5, cy=1)
    with pytest.raises(BadInputError, match="depth image of shape"):
        RGBDFrame(rgb=np.zeros((3, 4, 3), np.uint8), depth=np.zeros((4, 3), np.float32),
                  intrinsics=k, camera_to_base=np.eye(4))
