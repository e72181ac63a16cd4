"""Segmentation of an RGB-D frame: the table plane, object candidates, noise rejects.

The table is found by a seeded RANSAC (``plane``) on a subsample of the frame's pixels; every
pixel then gets its height above that plane. A pixel belongs to an object when it stands out
of the plane by more than the sensor's noise at its distance allows (the table's residual,
growing with the square of the distance), or when its colour differs clearly from a table whose
own colour is uniform (a 1.6 mm washer barely stands out of a noisy depth image). Object pixels
are cut at depth jumps (``edges``) and grouped into 8-connected regions. A region is kept when
it is large enough for a part and rises above the table right around it by more than noise
(``_rises``: a warped table or a depth sensor's ripple makes no object); a large region is
searched for a support surface inside it (a box's or a tray's floor, a lower box's top), and
what stands on that surface becomes a candidate of its own (``surfaces``).

Frames other than the simulated cell's (a real camera's) take three more steps: the table is
the plane above a floor when one is in view (``support.table_above``), the work area is the
table seen (``workspace``), and each region is split where its surfaces meet concavely
(``patches``), a container's inside joined back to it (``interiors``); a detection smaller
than a depth sensor resolves (``_resolvable``) is dropped, and a region that a thin strip joins
to the image's border keeps its part clear of the border (``_off_border``).
"""

from __future__ import annotations

from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np
from numpy.typing import NDArray

from semmem.errors import BadInputError
from semmem.perception.colour import srgb255_to_lab
from semmem.perception.deps import require
from semmem.perception.edges import cut_components, pixels_by_label
from semmem.perception.frame import FloatArray, PoseSource, RGBDFrame
from semmem.perception.interiors import rejoin_interiors
from semmem.perception.occlusion import join_occluded
from semmem.perception.patches import PatchConfig, split_convex
from semmem.perception.plane import fit_plane
from semmem.perception.support import table_above
from semmem.perception.surfaces import support_pieces
from semmem.perception.workspace import workspace


@dataclass(frozen=True)
class TablePlane:
    """The table plane ``normal . p + offset = 0`` in the base frame, normal pointing up.

    Attributes:
        normal: unit normal, towards the camera.
        offset: plane offset.
        residual: robust spread (1.4826 MAD) of the inliers' distances, metres.
        lab: median CIELAB colour of the table.
        rgb: median sRGB colour (0..255) of the table.
        depth: median camera distance of the table's points, metres (where ``residual``
            was measured).
        colour_spread: 90th percentile of the table points' CIELAB distance from their median
            in a 7 x 7 blurred image (a uniform table: about 1 whatever the pixel noise; wood
            grain, light gradients and shadows: more).
        depth_step: the depth resolution of the sensor, metres (the median step between
            distinct depth values; about 0 for a continuous depth, 1 mm for a Kinect cloud).
    """

    normal: FloatArray
    offset: float
    residual: float
    lab: FloatArray
    rgb: FloatArray
    depth: float = 0.62
    colour_spread: float = 0.0
    depth_step: float = 0.0

    def noise_at(self, depth: float | NDArray[Any]) -> Any:
        """The depth noise (one standard deviation, metres) at a camera distance: the
        table's residual, growing with the square of the distance (stereo and
        structured-light sensors)."""
        return self.residual * (np.asarray(depth) / max(self.depth, 1e-6)) ** 2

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
        support_height: height above the table of the surface it stands on (a box's or a
            tray's floor, another object's top); 0 on the table. ``heights`` are measured
            from that surface.
        noise: the sensor's depth noise at its distance, metres (``TablePlane.noise_at``).
        depth: its median camera distance, metres.
    """

    rows: NDArray[np.intp]
    cols: NDArray[np.intp]
    points: FloatArray
    colors: FloatArray
    heights: FloatArray
    touches_border: bool
    support_height: float = 0.0
    noise: float = 0.0
    depth: float = 0.0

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
        max_height: points higher than this above the table are ignored (a camera rig, a
            shelf); objects up to this height are kept whole.
        cell_max_height: the same in frames of the simulated cell's camera, where the robot's
            fingers at rest hang 12 cm above the table and no part is taller than 7 cm.
        min_points: fewest points of a candidate.
        min_extent: smallest largest-extent of a candidate, metres (from the part models).
        min_width: smallest shorter side of a candidate's footprint, metres.
        ransac_samples: points given to RANSAC.
        smooth_residual: when the table's residual exceeds this (a noisy sensor), the depth
            image is median-filtered (5 x 5) before segmentation, metres.
        workspace: ``(x_min, x_max, y_min, y_max)`` of the table area perceived in the
            simulated cell's frames, base frame (the cell's output bin, in front of the robot,
            lies outside), or None for all; a real frame's work area is the table seen in it
            (``workspace``).
        drop_border: leave out candidates that touch the image border (cut off: the robot's
            grippers at rest, objects half out of view).
        uniform_table: the table's ``colour_spread`` below which colour alone makes a pixel
            foreground (the cell's table: about 1; a real wooden table: 6-13).
        jump_fraction: neighbouring pixels whose depths differ by more than this fraction of
            their distance (or six noise deviations, whichever is larger) lie on different
            surfaces: an occlusion boundary cuts candidates apart there.
        noise_sigmas: a candidate must stand this many noise deviations above its support
            (or differ in colour from a uniform table) to be an object, not sensor noise.
        support_min_pixels: candidates at least this large are searched for a support
            surface inside them (a container's floor, a box's top) and for the objects
            standing on it.
        support_share: the share of a candidate's pixels that a support surface must hold.
        patches: how real frames' regions are split where surfaces meet concavely
            (``patches``), or None for no split.
        resolvable_pixels: in a real frame, the smallest longer side (pixels) of an object a
            depth sensor resolves (``_resolvable``).
    """

    plane_threshold: float = 0.0015
    min_height: float = 0.0006
    colour_delta_e: float = 14.0
    max_height: float = 0.60
    cell_max_height: float = 0.12
    min_points: int = 12
    min_extent: float = 0.004
    min_width: float = 0.003
    ransac_samples: int = 4000
    smooth_residual: float = 0.0003
    workspace: tuple[float, float, float, float] | None = (0.27, 0.66, -0.27, 0.27)
    drop_border: bool = True
    jump_fraction: float = 0.02
    uniform_table: float = 3.5
    noise_sigmas: float = 4.0
    support_min_pixels: int = 1500
    support_share: float = 0.2
    patches: PatchConfig | None = field(default_factory=PatchConfig)
    resolvable_pixels: int = 8


def fit_table(frame: RGBDFrame, config: SegmentationConfig,
              rng: np.random.Generator) -> TablePlane:
    """Find the table plane of a frame.

    Args:
        frame: the RGB-D frame.
        config: thresholds.
        rng: random generator of the subsample and of the RANSAC hypotheses (``plane``).

    Returns:
        The plane, its residual, its depth and colour.

    Raises:
        BadInputError: fewer than 100 pixels have depth.
    """
    valid = frame.valid_mask()
    rows, cols = np.nonzero(valid)
    if len(rows) < 100:
        raise BadInputError(f"expected a frame with depth on at least 100 pixels, got {len(rows)}")
    pick = np.sort(rng.choice(len(rows), size=min(config.ransac_samples, len(rows)),
                              replace=False))
    rows, cols = rows[pick], cols[pick]
    pts = frame.points_at(rows, cols)
    colours = frame.rgb[rows, cols].astype(np.float64)
    # the table's own unevenness (grain, light gradients, shadows), not the sensor's pixel
    # noise, is what makes colour alone unreliable: it is measured on a blurred image
    blurred = require("cv2").blur(frame.rgb, (7, 7))[rows, cols].astype(np.float64)
    # a noisy far sensor needs a wider inlier band than the cell camera's 1.5 mm
    depth = frame.depth[rows, cols].astype(np.float64)
    threshold = config.plane_threshold * max(1.0, (float(np.median(depth)) / 0.62) ** 2)
    fit = fit_plane(pts, threshold, rng)
    normal, offset, inliers = fit.normal, fit.offset, fit.inliers
    if normal @ frame.camera_position + offset < 0:
        normal, offset = -normal, -offset
    if frame.pose_source != PoseSource.CELL:  # a real frame may show a floor below its table
        for _ in range(2):
            above = table_above(pts, normal, offset, float(normal @ frame.camera_position +
                                                           offset), threshold, rng)
            if above is None:
                break
            normal, offset, inliers = above
    on_table = colours[inliers]
    lab = np.median(srgb255_to_lab(on_table), axis=0)
    lab_blurred = srgb255_to_lab(blurred[inliers])
    spread = float(np.percentile(np.linalg.norm(lab_blurred - np.median(lab_blurred, axis=0),
                                                axis=1), 90)) if len(on_table) else 0.0
    distinct = np.unique(depth)
    step = float(np.median(np.diff(distinct))) if len(distinct) > 2 else 0.0
    residual = fit.residual
    if inliers is not fit.inliers:
        dist = pts[inliers] @ normal + offset
        residual = float(1.4826 * np.median(np.abs(dist - np.median(dist))))
    return TablePlane(normal=normal, offset=offset, residual=residual, lab=lab,
                      rgb=np.median(on_table, axis=0),
                      depth=float(np.median(depth[inliers])), colour_spread=spread,
                      depth_step=step)


def smooth_depth(frame: RGBDFrame) -> RGBDFrame:
    """The frame with its depth median-filtered (5 x 5); pixels without depth stay so."""
    cv2 = require("cv2")

    depth = np.where(frame.valid_mask(), frame.depth, 0.0).astype(np.float32)
    filtered = np.asarray(cv2.medianBlur(depth, 5), dtype=np.float32)
    filtered[depth <= 0] = 0.0
    return replace(frame, depth=filtered)


def height_image(frame: RGBDFrame, plane: TablePlane) -> NDArray[np.float32]:
    """Every pixel's height above the plane (-1 where there is no depth)."""
    valid = frame.valid_mask()
    pose = np.asarray(frame.camera_to_base, dtype=np.float64)
    n_cam = (pose[:3, :3].T @ plane.normal).astype(np.float32)
    off_cam = np.float32(plane.offset + plane.normal @ pose[:3, 3])
    depth = np.where(valid, frame.depth, 0.0).astype(np.float32)
    height = depth * (frame.rays() @ n_cam) + off_cam
    height[~valid] = -1.0
    return np.asarray(height, dtype=np.float32)


def foreground(frame: RGBDFrame, plane: TablePlane, height: NDArray[np.float32],
               config: SegmentationConfig) -> NDArray[np.bool_]:
    """Pixels that belong to something on the table.

    A pixel is foreground when it stands out of the plane by more than the sensor's noise at
    its distance allows, or when its colour differs clearly from the table's and the table's
    own colour is uniform enough for that to mean something (a 1.6 mm washer on the cell's
    table; never on a textured or unevenly lit table, where colour alone makes noise blobs).
    """
    cv2 = require("cv2")

    valid = frame.valid_mask()
    depth = np.where(valid, frame.depth, np.float32(0.0)).astype(np.float32)
    scale = np.float32(3.0 * plane.residual / max(plane.depth, 1e-6) ** 2)
    min_h = np.maximum(np.float32(config.min_height), scale * depth * depth)
    stands_out = height > min_h
    if frame.has_color and plane.colour_spread < config.uniform_table:
        lab = cv2.cvtColor(frame.rgb.astype(np.float32) / np.float32(255.0), cv2.COLOR_RGB2Lab)
        diff = lab - plane.lab.astype(np.float32)
        delta = np.sqrt(np.einsum("ijk,ijk->ij", diff, diff))
        delta = cv2.medianBlur(delta.astype(np.float32), 3)
        stands_out |= (delta > config.colour_delta_e) & (height > -3.0 * min_h)
    ceiling = config.cell_max_height if frame.pose_source == PoseSource.CELL else config.max_height
    fg = valid & (height < ceiling) & stands_out
    # the rim of what is too high (the robot's grippers) is left out as well: a smoothed noisy
    # depth image blends the rim's depth with the table's
    tall = (valid & (height >= ceiling)).astype(np.uint8)
    if tall.any():
        fg &= cv2.dilate(tall, np.ones((9, 9), np.uint8)) == 0
    area = workspace(frame, plane, height, config, candidates=fg)
    if area is not None:
        fg &= area
    return np.asarray(fg)


def segment(frame: RGBDFrame, config: SegmentationConfig,
            rng: np.random.Generator) -> tuple[TablePlane, list[Cluster], RGBDFrame]:
    """Remove the table and group what stands on it into object candidates.

    Args:
        frame: the RGB-D frame.
        config: thresholds.
        rng: random generator (plane-fit subsample and hypotheses).

    Returns:
        The table plane, the candidates that pass the size and noise thresholds (largest
        first) and the frame they were cut from (depth-smoothed when the sensor is noisy).
    """
    plane = fit_table(frame, config, rng)
    if plane.residual > config.smooth_residual:
        frame = smooth_depth(frame)
        plane = fit_table(frame, config, rng)
    height = height_image(frame, plane)
    fg = foreground(frame, plane, height, config)
    depth = np.where(frame.valid_mask(), frame.depth, 0.0).astype(np.float32)
    count, labels = cut_components(depth, fg, plane, config.jump_fraction)
    if config.patches is not None and frame.pose_source != PoseSource.CELL:
        # a real frame's touching and stacked objects meet in concave folds; the cell's
        # containers (a box's floor and walls) do too, and are found by ``surfaces`` instead
        parents = labels
        count, labels = split_convex(frame, depth, labels, count, config.patches)
        labels = rejoin_interiors(labels, parents, count, frame, height)
    maps = _Maps(frame=frame, plane=plane, height=height, fg=fg, valid=frame.valid_mask())
    w_img = fg.shape[1]
    order, starts = pixels_by_label(labels, count)
    clusters: list[Cluster] = []
    regions: list[tuple[NDArray[np.intp], NDArray[np.intp], bool]] = []
    for label in range(1, count):
        idx = order[starts[label]:starts[label + 1]]
        if len(idx) < config.min_points:
            continue
        rr, cc = np.divmod(idx, w_img)
        border = _at_border(rr, cc, fg.shape)
        if border and config.drop_border:
            if frame.pose_source == PoseSource.CELL:
                continue
            # a real frame: what a thin strip (a table's edge) joins to the border stays
            regions.extend((pr, pc, False) for pr, pc in _off_border(rr, cc, fg.shape))
            continue
        regions.append((rr, cc, border))
    for rr, cc, border in regions:
        z = float(np.median(depth[rr, cc]))
        noise = float(plane.noise_at(z))
        pieces = [(rr, cc, 0.0)]
        if len(rr) >= config.support_min_pixels:
            lab = srgb255_to_lab(frame.rgb[rr, cc].astype(np.float64)) if frame.has_color \
                else None
            pieces = support_pieces(rr, cc, height, noise, min_height=config.min_height,
                                    min_points=config.min_points, share=config.support_share,
                                    min_pixels=config.support_min_pixels, lab=lab,
                                    colour_delta=config.colour_delta_e)
        for pr, pc, support in pieces:
            cluster = _cluster(maps, pr, pc, support, border, noise, z, config)
            if cluster is not None:
                clusters.append(cluster)
    clusters = join_occluded(clusters, depth, fg, lambda z: _jump(plane, config, z),
                             frame.has_color, lambda r, c: _rebuilt(maps, r, c, config))
    clusters.sort(key=lambda c: (-len(c.rows), int(c.rows[0]), int(c.cols[0])))
    return plane, clusters, frame


def _at_border(rr: NDArray[np.intp], cc: NDArray[np.intp], shape: tuple[int, ...]) -> bool:
    """Whether pixels reach the image's edge."""
    return bool(rr.min() == 0 or cc.min() == 0 or rr.max() >= shape[0] - 1
                or cc.max() >= shape[1] - 1)


def _off_border(rr: NDArray[np.intp], cc: NDArray[np.intp], shape: tuple[int, ...],
                strip: int = 7) -> list[tuple[NDArray[np.intp], NDArray[np.intp]]]:
    """The parts of a region that reaches the image's edge which stay clear of it once strips
    narrower than ``strip`` pixels are opened away: an object that a table's edge or a
    shadow's rim joins to the border, without that strip."""
    cv2 = require("cv2")

    r0, c0 = int(rr.min()), int(cc.min())
    mask = np.zeros((int(rr.max()) - r0 + 1, int(cc.max()) - c0 + 1), np.uint8)
    mask[rr - r0, cc - c0] = 1
    opened = cv2.morphologyEx(mask, cv2.MORPH_OPEN, np.ones((strip, strip), np.uint8))
    count, parts = cv2.connectedComponents(opened, connectivity=8)
    out = []
    for k in range(1, count):
        pr, pc = np.nonzero(parts == k)
        pr, pc = pr + r0, pc + c0
        if not _at_border(pr, pc, shape):
            keep = mask[pr - r0, pc - c0] > 0
            out.append((pr[keep].astype(np.intp), pc[keep].astype(np.intp)))
    return out


def _jump(plane: TablePlane, config: SegmentationConfig, depth: float) -> float:
    """The depth difference that is a jump between surfaces at ``depth`` (``edges``)."""
    return max(config.jump_fraction * depth, 6.0 * float(plane.noise_at(depth)))


def _rebuilt(maps: _Maps, rr: NDArray[np.intp], cc: NDArray[np.intp],
             config: SegmentationConfig) -> Cluster | None:
    """The candidate of the pixels of two joined pieces (on the table)."""
    z = float(np.median(maps.frame.depth[rr, cc]))
    return _cluster(maps, rr, cc, 0.0, False, float(maps.plane.noise_at(z)), z, config)


@dataclass(frozen=True)
class _Maps:
    """What ``segment`` computed for the whole frame."""

    frame: RGBDFrame
    plane: TablePlane
    height: NDArray[np.float32]
    fg: NDArray[np.bool_]
    valid: NDArray[np.bool_]


def _cluster(maps: _Maps, rr: NDArray[np.intp], cc: NDArray[np.intp], support: float,
             border: bool, noise: float, depth: float,
             config: SegmentationConfig) -> Cluster | None:
    """The candidate of these pixels, or None when it is too small, a streak or noise."""
    cv2 = require("cv2")

    if len(rr) < config.min_points:
        return None
    frame, plane = maps.frame, maps.plane
    pts = frame.points_at(rr, cc)
    hts = maps.height[rr, cc].astype(np.float64) - support
    extent = max(float(pts[:, 0].max() - pts[:, 0].min()), float(pts[:, 1].max() - pts[:, 1].min()))
    if extent < config.min_extent:
        return None
    _, sides, _ = cv2.minAreaRect(np.ascontiguousarray(pts[:, :2], dtype=np.float32))
    if min(sides) < config.min_width:  # a streak: a shadow edge or a gripper's rim
        return None
    if frame.pose_source != PoseSource.CELL and not _resolvable(rr, cc, config):
        return None
    colours = frame.rgb[rr, cc].astype(np.float64)
    if not _rises(maps, rr, cc, pts, hts, noise, config) and \
            not _distinct_colour(frame, plane, colours, config):
        return None  # a blob of sensor noise: neither high enough nor of another colour
    return Cluster(rows=rr, cols=cc, points=pts, colors=colours,
                   heights=np.maximum(hts, 0.0), touches_border=border,
                   support_height=support, noise=noise, depth=depth)


def _resolvable(rr: NDArray[np.intp], cc: NDArray[np.intp], config: SegmentationConfig) -> bool:
    """Whether a real depth sensor resolves a candidate this size in its image: its longer
    side at least ``resolvable_pixels`` pixels, its shorter side at least a third of that,
    and at least half of ``resolvable_pixels`` squared pixels in all (a depth camera's
    correlation window, 7-11 pixels, smears anything narrower into its surroundings)."""
    cv2 = require("cv2")

    n = config.resolvable_pixels
    if len(rr) < n * n / 2:
        return False
    step = max(1, len(rr) // 2000)  # the rectangle of a large candidate from a stride of it
    _, sides, _ = cv2.minAreaRect(np.column_stack([cc[::step], rr[::step]]).astype(np.float32))
    return max(sides) >= n and min(sides) >= n / 3


def _rises(maps: _Maps, rr: NDArray[np.intp], cc: NDArray[np.intp], pts: FloatArray,
           hts: FloatArray, noise: float, config: SegmentationConfig) -> bool:
    """Whether a candidate stands out of its surroundings by more than the sensor's noise.

    Anything 3 cm high does. Lower candidates are measured against the table right around
    them (a plane fitted to a ring of table pixels 2-7 pixels away, which takes out a warped
    table or a sensor's low-frequency depth error): at least half of their pixels, and at
    least ``min_points``, must stand ``noise_sigmas`` deviations of that ring (and 2.5 depth
    steps of a quantised sensor) above it.
    """
    cv2 = require("cv2")

    threshold = max(config.min_height, config.noise_sigmas * noise,
                    2.5 * maps.plane.depth_step)
    if float(np.median(hts)) > max(0.004, 6.0 * threshold) or \
            float(np.percentile(hts, 90)) >= 0.03:
        return True  # far above anything noise or a warped table makes
    h_img, w_img = maps.fg.shape
    r0, r1 = max(int(rr.min()) - 8, 0), min(int(rr.max()) + 9, h_img)
    c0, c1 = max(int(cc.min()) - 8, 0), min(int(cc.max()) + 9, w_img)
    mask = np.zeros((r1 - r0, c1 - c0), np.uint8)
    mask[rr - r0, cc - c0] = 1
    ring = (cv2.dilate(mask, np.ones((15, 15), np.uint8)) > 0) & \
        (cv2.dilate(mask, np.ones((5, 5), np.uint8)) == 0) & \
        ~maps.fg[r0:r1, c0:c1] & maps.valid[r0:r1, c0:c1]
    ring_r, ring_c = np.nonzero(ring)
    local = hts
    if len(ring_r) >= 20:
        ring_r, ring_c = ring_r + r0, ring_c + c0
        ring_p = maps.frame.points_at(ring_r, ring_c)
        ring_h = maps.height[ring_r, ring_c].astype(np.float64)
        design = np.column_stack([ring_p[:, :2], np.ones(len(ring_p))])
        coef, *_ = np.linalg.lstsq(design, ring_h, rcond=None)
        resid = ring_h - design @ coef
        spread = 1.4826 * float(np.median(np.abs(resid - np.median(resid))))
        threshold = max(threshold, config.noise_sigmas * spread)
        local = hts - np.column_stack([pts[:, :2], np.ones(len(pts))]) @ coef
    above = int((local > threshold).sum())
    return above >= config.min_points and above >= 0.5 * len(local)


def _distinct_colour(frame: RGBDFrame, plane: TablePlane, colours: FloatArray,
                     config: SegmentationConfig) -> bool:
    """Whether most of a candidate's pixels differ in colour from a uniform table."""
    if not frame.has_color or plane.colour_spread >= config.uniform_table:
        return False
    delta = np.linalg.norm(srgb255_to_lab(colours) - plane.lab, axis=1)
    return bool(np.median(delta) > config.colour_delta_e)
