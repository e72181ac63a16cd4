"""The RGB-D frame record and its geometry: intrinsics, extrinsics, back-projection.

A frame is what a camera delivers: colour, metric depth, the pinhole intrinsics and the
camera's pose in the robot base frame. The camera frame follows the OpenCV convention
(x right, y down, z forward along the optical axis). This module needs numpy only, so that the
simulator's camera and file readers can build frames without importing open3d or torch.
"""

from __future__ import annotations

import functools
from dataclasses import dataclass
from enum import StrEnum

import numpy as np
from numpy.typing import NDArray

from semmem.errors import BadInputError

FloatArray = NDArray[np.float64]


class PoseSource(StrEnum):
    """Where a frame's ``camera_to_base`` came from."""

    CELL = "cell camera"
    """The simulated cell's camera (rendered frames)."""
    GIVEN = "given"
    """Stated with the frame (the RGB-D JSON file, ``--camera-to-base``)."""
    FITTED = "fitted to the support plane"
    """Not stated: fitted so that the dominant plane is the table at z = 0 (``support``)."""


@dataclass(frozen=True)
class CameraIntrinsics:
    """Pinhole intrinsics of an image of ``width`` x ``height`` pixels.

    Attributes:
        width: image width, pixels.
        height: image height, pixels.
        fx: focal length along x, pixels.
        fy: focal length along y, pixels.
        cx: principal point x (column of the optical axis), pixels.
        cy: principal point y (row of the optical axis), pixels.
    """

    width: int
    height: int
    fx: float
    fy: float
    cx: float
    cy: float

    def to_dict(self) -> dict[str, float | int]:
        """The intrinsics as a JSON-ready mapping."""
        return {"width": self.width, "height": self.height, "fx": self.fx, "fy": self.fy,
                "cx": self.cx, "cy": self.cy}


@dataclass(frozen=True)
class RGBDFrame:
    """One RGB-D image with its camera model.

    Attributes:
        rgb: colour, ``(H, W, 3)`` uint8, sRGB.
        depth: metric depth along the optical axis, ``(H, W)`` float32 metres; 0 or
            non-finite where there is no measurement.
        intrinsics: the pinhole model of the image.
        camera_to_base: ``(4, 4)`` pose of the camera (OpenCV axes) in the robot base frame.
        has_color: False when the sensor gave no colour (``rgb`` is then all zero and every
            object's colour is unknown).
        pose_source: where ``camera_to_base`` came from.
    """

    rgb: NDArray[np.uint8]
    depth: NDArray[np.float32]
    intrinsics: CameraIntrinsics
    camera_to_base: FloatArray
    has_color: bool = True
    pose_source: PoseSource = PoseSource.CELL

    def __post_init__(self) -> None:
        h, w = self.intrinsics.height, self.intrinsics.width
        if self.rgb.shape != (h, w, 3):
            raise BadInputError(
                f"expected a colour image of shape {(h, w, 3)}, got {self.rgb.shape}")
        if self.depth.shape != (h, w):
            raise BadInputError(f"expected a depth image of shape {(h, w)}, got {self.depth.shape}")
        if np.asarray(self.camera_to_base).shape != (4, 4):
            raise BadInputError(
                f"expected a 4x4 camera pose, got shape {np.asarray(self.camera_to_base).shape}")

    @functools.cached_property
    def _valid(self) -> NDArray[np.bool_]:
        d = self.depth
        mask = np.isfinite(d) & (d > 0)
        mask.setflags(write=False)
        return mask

    def valid_mask(self) -> NDArray[np.bool_]:
        """Pixels with a usable depth measurement (computed once per frame: read only)."""
        return self._valid

    def points_in_base(self, mask: NDArray[np.bool_] | None = None) -> FloatArray:
        """Back-project pixels to 3-D points in the robot base frame.

        Args:
            mask: ``(H, W)`` pixels to use; all pixels with valid depth when None.

        Returns:
            ``(N, 3)`` points, in the row-major order of the selected pixels.
        """
        sel = self.valid_mask() if mask is None else (mask & self.valid_mask())
        rows, cols = np.nonzero(sel)
        z = self.depth[rows, cols].astype(np.float64)
        k = self.intrinsics
        x = (cols - k.cx) / k.fx * z
        y = (rows - k.cy) / k.fy * z
        cam = np.stack([x, y, z], axis=1)
        pose = np.asarray(self.camera_to_base, dtype=np.float64)
        return cam @ pose[:3, :3].T + pose[:3, 3]

    def project(self, points_base: FloatArray) -> FloatArray:
        """Project base-frame points to pixel coordinates ``(N, 2)`` as (column, row)."""
        pose = np.asarray(self.camera_to_base, dtype=np.float64)
        cam = (np.asarray(points_base, dtype=np.float64) - pose[:3, 3]) @ pose[:3, :3]
        k = self.intrinsics
        return np.stack([cam[:, 0] / cam[:, 2] * k.fx + k.cx,
                         cam[:, 1] / cam[:, 2] * k.fy + k.cy], axis=1)

    def rays(self) -> NDArray[np.float32]:
        """``(H, W, 3)`` camera-frame rays with unit z: a pixel's point is ``depth * ray``.

        The array is shared between frames of the same intrinsics: do not write to it.
        """
        return _rays(self.intrinsics)

    def points_at(self, rows: NDArray[np.intp], cols: NDArray[np.intp]) -> FloatArray:
        """Base-frame points of the given pixels (their depth must be valid)."""
        z = self.depth[rows, cols].astype(np.float64)
        k = self.intrinsics
        cam = np.stack([(cols - k.cx) / k.fx * z, (rows - k.cy) / k.fy * z, z], axis=1)
        pose = np.asarray(self.camera_to_base, dtype=np.float64)
        return cam @ pose[:3, :3].T + pose[:3, 3]

    @property
    def camera_position(self) -> FloatArray:
        """The camera centre in the robot base frame."""
        return np.asarray(self.camera_to_base, dtype=np.float64)[:3, 3]


def look_at(eye: tuple[float, float, float], target: tuple[float, float, float],
            up: tuple[float, float, float]) -> FloatArray:
    """The camera-to-base pose (OpenCV axes) of a camera at ``eye`` looking at ``target``.

    Args:
        eye: camera centre in the base frame.
        target: a point on the optical axis.
        up: the base-frame direction that appears upwards in the image.

    Returns:
        A ``(4, 4)`` homogeneous transform.

    Raises:
        BadInputError: when ``up`` is parallel to the viewing direction.
    """
    e, t, u = (np.asarray(v, dtype=np.float64) for v in (eye, target, up))
    forward = t - e
    forward /= np.linalg.norm(forward)
    right = np.cross(forward, u)
    norm = np.linalg.norm(right)
    if norm < 1e-9:
        raise BadInputError(f"expected an up vector not parallel to the view direction, got {up}")
    right /= norm
    down = np.cross(forward, right)
    pose = np.eye(4)
    pose[:3, 0], pose[:3, 1], pose[:3, 2], pose[:3, 3] = right, down, forward, e
    return pose


@functools.lru_cache(maxsize=8)
def _rays(k: CameraIntrinsics) -> NDArray[np.float32]:
    """Camera-frame rays with unit z of every pixel of an image with intrinsics ``k``."""
    cols = (np.arange(k.width, dtype=np.float32) - np.float32(k.cx)) / np.float32(k.fx)
    rows = (np.arange(k.height, dtype=np.float32) - np.float32(k.cy)) / np.float32(k.fy)
    out = np.ones((k.height, k.width, 3), dtype=np.float32)
    out[:, :, 0] = cols[None, :]
    out[:, :, 1] = rows[:, None]
    out.setflags(write=False)
    return out
