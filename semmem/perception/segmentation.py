"""Segmentation of an RGB-D frame: the table plane, object candidates, too-small rejects.

The table is found by RANSAC (open3d's ``segment_plane``) on a subsample of the frame's points;
every pixel then gets its height above that plane. A pixel belongs to an object when it stands
out of the plane, or when its colour differs clearly from the table's (a 1.6 mm washer barely
stands out of a noisy depth image); object pixels are grouped into 8-connected components in
the image, which is fast and keeps neighbouring parts apart as long as they do not touch.
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import numpy as np
from numpy.typing import NDArray

from semmem.errors import BadInputError
from semmem.perception.colour import srgb255_to_lab
from semmem.perception.deps import require
from semmem.perception.frame import FloatArray, RGBDFrame


@dataclass(frozen=True)
class TablePlane:
    """The table plane ``normal . p + offset = 0`` in the base frame, normal pointing up.

    Attributes:
        normal: unit normal, towards the camera.
        offset: plane offset.
        residual: robust spread (1.4826 MAD) of the inliers' distances, metres.
        lab: median CIELAB colour of the table.
        rgb: median sRGB colour (0..255) of the table.
    """

    normal: FloatArray
    offset: float
    residual: float
    lab: FloatArray
    rgb: FloatArray

    def height(self, points: FloatArray) -> FloatArray:
        """Signed height of points above the plane, metres."""
        return np.asarray(points) @ self.normal + self.offset


@dataclass(frozen=True)
class Cluster:
    """One object candidate.

    Attributes:
        rows: image rows of its pixels.
        cols: image columns of its pixels.
        points: ``(N, 3)`` base-frame points (pixels with valid depth).
        colors: ``(N, 3)`` sRGB colours 0..255 of those points.
        heights: heights of the points above the table plane.
        touches_border: whether it touches the image border (maybe cut off).
    """

    rows: NDArray[np.intp]
    cols: NDArray[np.intp]
    points: FloatArray
    colors: FloatArray
    heights: FloatArray
    touches_border: bool

    @property
    def bbox(self) -> tuple[int, int, int, int]:
        """Pixel bounding box ``(row0, col0, row1, col1)``, inclusive-exclusive."""
        return (int(self.rows.min()), int(self.cols.min()),
                int(self.rows.max()) + 1, int(self.cols.max()) + 1)


@dataclass(frozen=True)
class SegmentationConfig:
    """Thresholds of the segmentation.

    Attributes:
        plane_threshold: RANSAC inlier distance, metres.
        min_height: smallest height above the plane that counts as object, metres (raised
            to 3 plane residuals on noisy frames).
        colour_delta_e: CIELAB distance from the table colour that counts as object.
        max_height: points higher than this above the table are ignored (robot, camera rig).
        min_points: fewest points of a candidate.
        min_extent: smallest largest-extent of a candidate, metres (from the part models).
        min_width: smallest shorter side of a candidate's footprint, metres.
        ransac_samples: points given to RANSAC.
        smooth_residual: when the table's residual exceeds this (a noisy sensor), the depth
            image is median-filtered (5 x 5) before segmentation, metres.
        workspace: ``(x_min, x_max, y_min, y_max)`` of the table area perceived, base frame
            (the cell's output bin, in front of the robot, lies outside), or None for all.
        drop_border: leave out candidates that touch the image border (cut off: the robot's
            grippers at rest, objects half out of view).
    """

    plane_threshold: float = 0.0015
    min_height: float = 0.0006
    colour_delta_e: float = 14.0
    max_height: float = 0.12
    min_points: int = 12
    min_extent: float = 0.004
    min_width: float = 0.003
    ransac_samples: int = 4000
    smooth_residual: float = 0.0003
    workspace: tuple[float, float, float, float] | None = (0.27, 0.66, -0.27, 0.27)
    drop_border: bool = True


def fit_table(frame: RGBDFrame, config: SegmentationConfig,
              rng: np.random.Generator) -> TablePlane:
    """Find the table plane of a frame.

    Args:
        frame: the RGB-D frame.
        config: thresholds.
        rng: random generator for the subsample (RANSAC itself is open3d's).

    Returns:
        The plane, its residual and colour.

    Raises:
        BadInputError: fewer than 100 pixels have depth, or no plane faces the camera.
    """
    o3d = require("open3d")

    valid = frame.valid_mask()
    rows, cols = np.nonzero(valid)
    if len(rows) < 100:
        raise BadInputError(f"expected a frame with depth on at least 100 pixels, got {len(rows)}")
    pick = rng.choice(len(rows), size=min(config.ransac_samples, len(rows)), replace=False)
    mask = np.zeros_like(valid)
    mask[rows[pick], cols[pick]] = True
    pts = frame.points_in_base(mask)
    colours = frame.rgb[mask].astype(np.float64)
    cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(pts))
    o3d.utility.random.seed(int(rng.integers(0, 2**31 - 1)))
    model, inliers = cloud.segment_plane(config.plane_threshold, 3, 300)
    normal = np.asarray(model[:3], dtype=np.float64)
    offset = float(model[3])
    scale = float(np.linalg.norm(normal))
    normal, offset = normal / scale, offset / scale
    if normal @ (frame.camera_position) + offset < 0:
        normal, offset = -normal, -offset
    inl = pts[np.asarray(inliers, dtype=np.intp)]
    # least-squares refinement on the inliers
    centre = inl.mean(axis=0)
    _, _, vt = np.linalg.svd(inl - centre, full_matrices=False)
    refined = vt[2] if vt[2] @ normal > 0 else -vt[2]
    normal, offset = refined, float(-(refined @ centre))
    dist = inl @ normal + offset
    residual = float(1.4826 * np.median(np.abs(dist - np.median(dist))))
    on_table = colours[np.asarray(inliers, dtype=np.intp)]
    lab = np.median(srgb255_to_lab(on_table), axis=0)
    return TablePlane(normal=normal, offset=offset, residual=residual, lab=lab,
                      rgb=np.median(on_table, axis=0))


def workspace_mask(frame: RGBDFrame, plane: TablePlane,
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


def smooth_depth(frame: RGBDFrame) -> RGBDFrame:
    """The frame with its depth median-filtered (5 x 5); pixels without depth stay so."""
    cv2 = require("cv2")

    depth = np.where(frame.valid_mask(), frame.depth, 0.0).astype(np.float32)
    filtered = np.asarray(cv2.medianBlur(depth, 5), dtype=np.float32)
    filtered[depth <= 0] = 0.0
    return replace(frame, depth=filtered)


def segment(frame: RGBDFrame, config: SegmentationConfig,
            rng: np.random.Generator) -> tuple[TablePlane, list[Cluster], RGBDFrame]:
    """Remove the table and group what stands on it into object candidates.

    Args:
        frame: the RGB-D frame.
        config: thresholds.
        rng: random generator (plane-fit subsample).

    Returns:
        The table plane, the candidates that pass the size thresholds (largest first) and
        the frame they were cut from (depth-smoothed when the sensor is noisy).
    """
    cv2 = require("cv2")

    plane = fit_table(frame, config, rng)
    if plane.residual > config.smooth_residual:
        frame = smooth_depth(frame)
        plane = fit_table(frame, config, rng)
    valid = frame.valid_mask()
    pose = np.asarray(frame.camera_to_base, dtype=np.float64)
    n_cam = (pose[:3, :3].T @ plane.normal).astype(np.float32)
    off_cam = np.float32(plane.offset + plane.normal @ pose[:3, 3])
    depth = np.where(valid, frame.depth, 0.0).astype(np.float32)
    height = depth * (frame.rays() @ n_cam) + off_cam
    height[~valid] = -1.0
    min_h = max(config.min_height, 3.0 * plane.residual)
    lab = cv2.cvtColor(frame.rgb.astype(np.float32) / np.float32(255.0), cv2.COLOR_RGB2Lab)
    delta = np.linalg.norm(lab - plane.lab.astype(np.float32), axis=2)
    delta = cv2.medianBlur(delta.astype(np.float32), 3)
    fg = valid & (height < config.max_height) & (
        (height > min_h) | ((delta > config.colour_delta_e) & (height > -3.0 * min_h)))
    # the rim of what is too high to be a part (the robot's grippers) is left out as well: a
    # smoothed noisy depth image blends the rim's depth with the table's
    tall = (valid & (height >= config.max_height)).astype(np.uint8)
    if tall.any():
        fg &= cv2.dilate(tall, np.ones((9, 9), np.uint8)) == 0
    if config.workspace is not None:
        fg &= workspace_mask(frame, plane, config.workspace)
    fg_u8 = fg.astype(np.uint8)
    count, labels, stats, _ = cv2.connectedComponentsWithStats(fg_u8, connectivity=8)
    h_img, w_img = valid.shape
    clusters: list[Cluster] = []
    for label in range(1, count):
        if stats[label, cv2.CC_STAT_AREA] < config.min_points:
            continue
        x0, y0 = stats[label, cv2.CC_STAT_LEFT], stats[label, cv2.CC_STAT_TOP]
        w, h = stats[label, cv2.CC_STAT_WIDTH], stats[label, cv2.CC_STAT_HEIGHT]
        sub = labels[y0:y0 + h, x0:x0 + w] == label
        rr, cc = np.nonzero(sub)
        rr, cc = rr + y0, cc + x0
        pts = frame.points_at(rr, cc)
        hts = height[rr, cc].astype(np.float64)
        span = pts.max(axis=0) - pts.min(axis=0)
        if float(np.max(span[:2])) < config.min_extent:
            continue
        _, sides, _ = cv2.minAreaRect(np.ascontiguousarray(pts[:, :2], dtype=np.float32))
        if min(sides) < config.min_width:  # a streak: a shadow edge or a gripper's rim
            continue
        border = bool(x0 == 0 or y0 == 0 or x0 + w >= w_img or y0 + h >= h_img)
        if border and config.drop_border:
            continue
        clusters.append(Cluster(rows=rr, cols=cc, points=pts,
                                colors=frame.rgb[rr, cc].astype(np.float64),
                                heights=np.maximum(hts, 0.0), touches_border=border))
    clusters.sort(key=lambda c: -len(c.rows))
    return plane, clusters, frame
