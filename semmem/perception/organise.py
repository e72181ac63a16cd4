"""A depth camera's cloud saved without its image grid, put back on it.

A cloud a depth camera took, saved with its invalid points removed (PCL's ``removeNaN``, a PCD
whose HEIGHT is 1), still holds the camera's image: each point lies on one pixel's ray, so
``x / z`` takes one value per image column, ``(column - cx) / fx``, and ``y / z`` one per row.
Those values are found as clusters (float rounding spreads each by about 1e-7), their spacing
gives ``1 / fx`` (a missing column is a gap of two steps), and every point goes back to its
pixel. A cloud whose rays do not fall on such a lattice (a scan merged from several views, a
cloud in the robot's frame) is not a camera's image: ``organise`` gives None.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from semmem.perception.frame import CameraIntrinsics, FloatArray, PoseSource, RGBDFrame

CLUSTER_GAP = 1e-5
"""Ray slopes closer than this belong to one pixel column (or row)."""
ON_LATTICE = 0.98
"""Share of the points whose pixel must come out within a tenth of a pixel of a whole one."""
MAX_SIDE = 4096
"""The largest image side put back, pixels."""


@dataclass(frozen=True)
class _Axis:
    """One image axis: ``slope = (pixel - centre) / focal``."""

    focal: float
    centre: float
    size: int
    pixels: NDArray[np.intp]


@dataclass(frozen=True)
class Organised:
    """A cloud put back on its image grid.

    Attributes:
        frame: the RGB-D frame (fitted intrinsics; no pose yet: ``PoseSource.FITTED``,
            identity).
        rows: each point's image row.
        cols: each point's image column.
    """

    frame: RGBDFrame
    rows: NDArray[np.intp]
    cols: NDArray[np.intp]


def organise(points: FloatArray, colours: FloatArray | None) -> Organised | None:
    """The frame of a camera's cloud in its own coordinates (z forward), or None when its
    points do not lie on a pinhole camera's pixel rays.

    Args:
        points: ``(N, 3)`` finite points, camera coordinates (any unit).
        colours: ``(N, 3)`` sRGB 0..255, or None.
    """
    z = points[:, 2]
    if len(points) < 100 or not np.all(z > 0):
        return None
    cols = _axis(points[:, 0] / z)
    rows = _axis(points[:, 1] / z)
    if cols is None or rows is None or not 0.5 < cols.focal / rows.focal < 2.0:
        return None
    depth = np.zeros((rows.size, cols.size), np.float32)
    rgb = np.zeros((rows.size, cols.size, 3), np.uint8)
    order = np.argsort(-z, kind="stable")  # the nearest point of a pixel is written last
    depth[rows.pixels[order], cols.pixels[order]] = z[order]
    if colours is not None:
        rgb[rows.pixels[order], cols.pixels[order]] = np.clip(colours[order], 0, 255)
    k = CameraIntrinsics(width=cols.size, height=rows.size, fx=cols.focal, fy=rows.focal,
                         cx=cols.centre, cy=rows.centre)
    frame = RGBDFrame(rgb=rgb, depth=depth, intrinsics=k, camera_to_base=np.eye(4),
                      has_color=colours is not None, pose_source=PoseSource.FITTED)
    return Organised(frame=frame, rows=rows.pixels, cols=cols.pixels)


def _axis(slopes: FloatArray) -> _Axis | None:
    """The image axis whose pixel rays the slopes lie on, or None."""
    values = np.sort(slopes)
    breaks = np.flatnonzero(np.diff(values) > CLUSTER_GAP)
    if len(breaks) < 10:
        return None
    starts = np.concatenate([[0], breaks + 1])
    sums = np.add.reduceat(values, starts)
    centres = sums / np.diff(np.concatenate([starts, [len(values)]]))
    steps = np.diff(centres)
    step = float(np.median(steps))
    counts = np.round(steps / step)
    if step <= 0 or np.any(counts < 1) or counts.sum() + 1 > MAX_SIDE:
        return None
    step = float((centres[-1] - centres[0]) / counts.sum())  # the mean over the whole span
    position = (slopes - centres[0]) / step
    pixels = np.round(position).astype(np.intp)
    if float(np.mean(np.abs(position - pixels) < 0.1)) < ON_LATTICE:
        return None
    focal = 1.0 / step
    return _Axis(focal=focal, centre=-float(centres[0]) * focal, size=int(pixels.max()) + 1,
                 pixels=pixels)
