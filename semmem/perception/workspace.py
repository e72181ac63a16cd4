"""The part of a frame that is perceived: the cell's work area, or the table actually seen.

In the simulated cell (``PoseSource.CELL``) the work area is the configured rectangle of the
table (the output bin, in front of the robot, lies outside it): a pixel is kept when its ray
meets the table inside it. A real frame (a pose given with the file, or fitted to its support
plane) has no such rectangle: the work area is the support surface seen in it, the convex hull
of the pixels that lie on the table plane, and a pixel is kept when the point it sees stands
above that area (its foot, straight down on the plane, within ``TABLE_MARGIN`` of the hull).
So an object seen obliquely keeps its top, which the image shows beyond the table's edge, and
what lies beside the table (a floor, a wall, the next bench) is left out.
"""

from __future__ import annotations

from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from semmem.perception.deps import require
from semmem.perception.frame import PoseSource, RGBDFrame

if TYPE_CHECKING:
    from semmem.perception.segmentation import SegmentationConfig, TablePlane

TABLE_MARGIN = 0.03
"""How far beyond the seen table's hull an object's foot may stand, metres (an object at the
table's edge hides the edge behind it)."""

MIN_TABLE_PIXELS = 200
"""Fewer table pixels than this give no hull: the whole frame is kept."""

GRID_CELL = 0.004
"""Side of the squares the table's hull is drawn on to test many points, metres."""


def rectangle_mask(frame: RGBDFrame, plane: TablePlane,
                   area: tuple[float, float, float, float]) -> NDArray[np.bool_]:
    """Pixels whose ray meets the table inside ``area`` (x_min, x_max, y_min, y_max)."""
    cv2 = require("cv2")

    x0, x1, y0, y1 = area
    corners = np.array([[x0, y0], [x1, y0], [x1, y1], [x0, y1]], dtype=np.float64)
    n = plane.normal
    z = -(plane.offset + corners @ n[:2]) / n[2]
    pixels = frame.project(np.column_stack([corners, z]))
    mask = np.zeros(frame.depth.shape, dtype=np.uint8)
    cv2.fillConvexPoly(mask, np.round(pixels).astype(np.int32), 1)
    return mask.astype(bool)


def table_hull(frame: RGBDFrame, plane: TablePlane,
               height: NDArray[np.float32]) -> NDArray[np.float64] | None:
    """The convex hull ``(K, 2)`` (x, y in the table plane's frame) of the table seen: the
    pixels within three noise deviations (at least 4 mm) of the plane, opened by a 7 x 7
    square (a surface that only crosses the plane's height, such as the side of a box on the
    floor beyond the table, leaves a thin line there, not an area), in the connected areas
    holding at least a twentieth of the largest; None when too few pixels are."""
    cv2 = require("cv2")

    valid = height > -0.5
    depth = np.where(valid, frame.depth, 0.0)
    band = np.maximum(0.004, 3.0 * plane.noise_at(depth))
    on = (valid & (np.abs(height) < band)).astype(np.uint8)
    on = cv2.morphologyEx(on, cv2.MORPH_OPEN, np.ones((7, 7), np.uint8))
    count, parts, stats, _ = cv2.connectedComponentsWithStats(on, connectivity=8)
    if count < 2:
        return None
    areas = stats[1:, cv2.CC_STAT_AREA]
    keep = np.zeros(count, dtype=bool)
    keep[1:] = areas >= max(MIN_TABLE_PIXELS, areas.max() / 20)
    table = keep[parts]
    step = 2 if table.sum() > 20 * MIN_TABLE_PIXELS else 1
    rows, cols = np.nonzero(table[::step, ::step])
    if len(rows) < MIN_TABLE_PIXELS // step ** 2:
        return None
    xy = plane_coordinates(frame, plane, rows * step, cols * step)
    hull = cv2.convexHull(np.ascontiguousarray(xy, dtype=np.float32))[:, 0, :]
    if len(hull) < 3:
        return None
    return np.asarray(hull, dtype=np.float64)


def inside_hull_grid(xy: NDArray[np.float64], hull: NDArray[np.float64], margin: float,
                     cell: float = GRID_CELL) -> NDArray[np.bool_]:
    """Which points lie within ``margin`` of a convex polygon: the polygon, grown by
    ``margin``, drawn on a grid of ``cell``-metre squares and looked up (exact to a cell)."""
    cv2 = require("cv2")

    lo = hull.min(axis=0) - margin - cell
    hi = hull.max(axis=0) + margin + cell
    shape = np.ceil((hi - lo) / cell).astype(np.int64) + 1
    grid = np.zeros((int(shape[1]), int(shape[0])), np.uint8)
    corners = np.round((hull - lo) / cell).astype(np.int32)
    cv2.fillConvexPoly(grid, corners, 1)
    thickness = max(1, round(2 * margin / cell))
    cv2.polylines(grid, [corners], True, 1, thickness=thickness)
    ij = np.floor((xy - lo) / cell).astype(np.int64)
    ok = (ij[:, 0] >= 0) & (ij[:, 1] >= 0) & (ij[:, 0] < grid.shape[1]) & \
        (ij[:, 1] < grid.shape[0])
    out = np.zeros(len(xy), dtype=bool)
    out[ok] = grid[ij[ok, 1], ij[ok, 0]] > 0
    return out


def workspace(frame: RGBDFrame, plane: TablePlane, height: NDArray[np.float32],
              config: SegmentationConfig,
              candidates: NDArray[np.bool_] | None = None) -> NDArray[np.bool_] | None:
    """The pixels perceived, or None for all of them.

    Args:
        frame: the frame.
        plane: its table plane.
        height: every pixel's height above the plane (``segmentation.height_image``).
        config: ``workspace`` is the cell's rectangle.
        candidates: only these pixels need an answer (the foreground); others come back
            False. All pixels when None.
    """
    if frame.pose_source == PoseSource.CELL:
        return None if config.workspace is None else rectangle_mask(frame, plane,
                                                                     config.workspace)
    hull = table_hull(frame, plane, height)
    if hull is None:
        return None
    ask = (height > -0.5) if candidates is None else candidates
    rows, cols = np.nonzero(ask)
    mask = np.zeros(frame.depth.shape, dtype=bool)
    if len(rows):
        xy = plane_coordinates(frame, plane, rows, cols)
        mask[rows, cols] = inside_hull_grid(xy, hull, TABLE_MARGIN)
    return mask


def plane_coordinates(frame: RGBDFrame, plane: TablePlane, rows: NDArray[np.intp],
                      cols: NDArray[np.intp]) -> NDArray[np.float64]:
    """The feet on the plane of the points the pixels see, as 2-D coordinates of an
    orthonormal basis of the plane (``(N, 2)``).

    A foot's coordinates are its point's along the basis (the basis is orthogonal to the
    normal), so they are the depth times the ray's component along each basis vector turned
    into the camera's frame, plus the camera centre's: no base-frame points are made.
    """
    n = np.asarray(plane.normal, dtype=np.float64)
    u = np.cross(n, [0.0, 1.0, 0.0] if abs(n[1]) < 0.9 else [1.0, 0.0, 0.0])
    u /= np.linalg.norm(u)
    v = np.cross(n, u)
    pose = np.asarray(frame.camera_to_base, dtype=np.float64)
    k = frame.intrinsics
    z = frame.depth[rows, cols].astype(np.float64)
    x = (cols - k.cx) / k.fx
    y = (rows - k.cy) / k.fy
    out = np.empty((len(z), 2))
    for i, axis in enumerate((u, v)):
        a = pose[:3, :3].T @ axis  # the basis vector in the camera's frame
        out[:, i] = (a[0] * x + a[1] * y + a[2]) * z + float(pose[:3, 3] @ axis)
    return out
