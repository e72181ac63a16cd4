"""A camera pose from the support plane, for frames that come without one.

A frame read from a file in the camera's own coordinates (a Kinect cloud, an RGB-D file
without ``camera_to_base``) has no robot base frame. The dominant plane of its points is taken
as the table, unless a plane parallel to it, above it and large enough, with something
standing on it, is the table and the dominant one the floor (``table_above``). The pose put
on the frame has the table at z = 0 with z up, x along the image's
upward direction projected on the table, and the point where the optical axis meets the table
at the cell camera's target (x = 0.42 m, y = 0), so that a cell camera looking straight down
gets back (nearly) its own pose. A plane that cannot be a table seen by a camera above it is
refused with the reason (``BadInputError``), never used on a guess.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from semmem.errors import BadInputError
from semmem.perception.frame import FloatArray, RGBDFrame
from semmem.perception.plane import fit_plane

CELL_TARGET = (0.42, 0.0)
"""Where the fitted pose puts the optical axis's foot on the table (the cell camera's target)."""

MIN_CAMERA_HEIGHT = 0.1
MAX_CAMERA_HEIGHT = 3.0
MAX_TILT_DEG = 80.0
MIN_PLANE_SHARE = 0.15
PARALLEL_DEG = 10.0
"""A table above a floor is parallel to it within this (degrees) ..."""
MIN_RISE = 0.35
"""... and stands at least this high above it (metres)."""
ABOVE_SHARE = 0.08
"""A table above the plane found holds at least this share of the frame's points."""


@dataclass(frozen=True)
class SupportPose:
    """The pose fitted to a frame's support plane.

    Attributes:
        camera_to_base: ``(4, 4)`` camera pose (OpenCV axes) in the table frame.
        camera_height: the camera's distance from the plane, metres.
        tilt_deg: angle between the optical axis and straight down, degrees.
        plane_share: share of the frame's valid pixels that lie on the plane.
    """

    camera_to_base: FloatArray
    camera_height: float
    tilt_deg: float
    plane_share: float

    def describe(self) -> str:
        """One line for diagnostics."""
        return (f"camera pose fitted to the support plane: camera {self.camera_height:.2f} m "
                f"above it, tilted {self.tilt_deg:.0f} deg from straight down, plane holds "
                f"{100 * self.plane_share:.0f} % of the points")


def fit_support_pose(frame: RGBDFrame, rng: np.random.Generator,
                     samples: int = 6000) -> SupportPose:
    """Fit the table plane in the camera's coordinates and derive the camera's pose from it.

    Args:
        frame: a frame whose depth is metric (``camera_to_base`` is ignored).
        rng: generator of the subsample and of the RANSAC hypotheses.
        samples: pixels used.

    Returns:
        The pose and how it was found.

    Raises:
        BadInputError: too few points, or the dominant plane is not a table a camera could
            be looking down at (camera below it, too near or too far, seen edge-on, or
            holding too few of the points).
    """
    valid = frame.valid_mask()
    rows, cols = np.nonzero(valid)
    if len(rows) < 100:
        raise BadInputError(f"expected depth on at least 100 pixels to fit the table, got "
                            f"{len(rows)}")
    pick = np.sort(rng.choice(len(rows), size=min(samples, len(rows)), replace=False))
    k = frame.intrinsics
    z = frame.depth[rows[pick], cols[pick]].astype(np.float64)
    cam = np.stack([(cols[pick] - k.cx) / k.fx * z, (rows[pick] - k.cy) / k.fy * z, z], axis=1)
    median_z = float(np.median(z))
    threshold = max(0.004, 0.008 * median_z ** 2)
    fit = fit_plane(cam, threshold, rng)
    normal, offset = fit.normal, fit.offset
    if offset < 0:  # the normal towards the camera (the origin of these coordinates)
        normal, offset = -normal, -offset
    share = float(fit.inliers.mean())  # the dominant plane: a frame must have one
    inliers = fit.inliers
    for _ in range(2):  # twice: a floor, below a low platform, below the table
        above = table_above(cam, normal, offset, offset, threshold, rng)
        if above is None:
            break
        normal, offset, inliers = above
    height = offset
    tilt = math.degrees(math.acos(float(np.clip(-normal[2], -1.0, 1.0))))
    hint = ("give the camera's pose in the robot base frame (camera_to_base in the RGB-D "
            "JSON file, or --camera-to-base)")
    if share < MIN_PLANE_SHARE:
        raise BadInputError(
            f"expected a table holding at least {100 * MIN_PLANE_SHARE:.0f} % of the points to "
            f"fit the camera pose to, got a best plane with {100 * share:.0f} %", hint=hint)
    if tilt > MAX_TILT_DEG:
        raise BadInputError(
            f"expected the camera to look down at the table (at most {MAX_TILT_DEG:.0f} deg "
            f"from straight down), got a best plane seen at {tilt:.0f} deg", hint=hint)
    if not MIN_CAMERA_HEIGHT <= height <= MAX_CAMERA_HEIGHT:
        raise BadInputError(
            f"expected the camera {MIN_CAMERA_HEIGHT}-{MAX_CAMERA_HEIGHT} m above the table, "
            f"got {height:.3f} m above the best plane (are the units metres?)", hint=hint)
    return SupportPose(camera_to_base=pose_from_plane(normal, offset), camera_height=height,
                       tilt_deg=tilt, plane_share=float(inliers.mean()))


def table_above(points: FloatArray, normal: FloatArray, offset: float, camera_height: float,
                threshold: float, rng: np.random.Generator
                ) -> tuple[FloatArray, float, np.ndarray] | None:
    """A support surface standing above the plane found: the table, when that plane is the
    floor.

    Objects stand on the table and the table stands on the floor; a frame that shows the floor
    around a table can hold far more floor than table, but the table is the plane parallel to
    the floor (within ``PARALLEL_DEG``), between ``MIN_RISE`` (higher than boxes stand) and
    the camera's height less ``MIN_CAMERA_HEIGHT`` above it, that holds at least
    ``ABOVE_SHARE`` of the points, with something standing on it.

    Args:
        points: the frame's points (any frame: the camera's, the base's).
        normal: the plane found, its unit normal towards the camera ...
        offset: ... and offset.
        camera_height: the camera's height above that plane.
        threshold: the inlier distance of a plane.
        rng: generator of the RANSAC hypotheses.

    Returns:
        ``(normal, offset, inliers)`` of that plane (normal towards the camera), or None.
    """
    height = points @ normal + offset
    candidates = (height > MIN_RISE) & (height < camera_height - MIN_CAMERA_HEIGHT)
    if candidates.sum() < ABOVE_SHARE * len(points):
        return None
    upper = fit_plane(points[candidates], threshold, rng)
    n_up, off_up = upper.normal, upper.offset
    if float(n_up @ normal) < 0:  # the same side as the plane below: towards the camera
        n_up, off_up = -n_up, -off_up
    if float(n_up @ normal) < math.cos(math.radians(PARALLEL_DEG)):
        return None
    up_height = points @ n_up + off_up
    on = np.abs(up_height) < threshold
    if on.sum() < ABOVE_SHARE * len(points):
        return None
    if (up_height > MIN_RISE / 5).sum() < 0.01 * len(points):
        return None  # nothing stands on it
    return n_up, float(off_up), on


def pose_from_plane(normal: FloatArray, offset: float) -> FloatArray:
    """The camera-to-table pose for a plane ``normal . p + offset = 0`` in camera coordinates.

    Args:
        normal: unit normal towards the camera.
        offset: positive plane offset (the camera's height above it).

    Returns:
        ``(4, 4)``: table z along ``normal``, table x along the image's up direction on the
        table, the optical axis's foot at ``CELL_TARGET``.
    """
    n = np.asarray(normal, dtype=np.float64)
    up_image = np.array([0.0, -1.0, 0.0])
    x_axis = up_image - (up_image @ n) * n
    if np.linalg.norm(x_axis) < 1e-6:  # the image's up is the table normal: use forward
        forward = np.array([0.0, 0.0, 1.0])
        x_axis = forward - (forward @ n) * n
    x_axis /= np.linalg.norm(x_axis)
    y_axis = np.cross(n, x_axis)
    axes = np.column_stack([x_axis, y_axis, n])  # table axes in camera coordinates
    foot = np.array([0.0, 0.0, -offset / n[2]]) if abs(n[2]) > 1e-9 else -offset * n
    origin = foot - CELL_TARGET[0] * x_axis - CELL_TARGET[1] * y_axis
    pose = np.eye(4)
    pose[:3, :3] = axes.T
    pose[:3, 3] = -axes.T @ origin
    return pose
