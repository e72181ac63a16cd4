"""Global descriptors of an object's point cloud: VFH-style histograms, footprint, CRH.

The viewpoint feature histogram follows the idea of Rusu et al. (VFH, 2010) as the paper uses
it through CVFH: for every point, the angles of its normal in a Darboux frame built at the
cluster's centroid (alpha, phi, theta), its normalised distance to the centroid, and the angle
between its normal and the viewing direction, each binned into a histogram that sums to one.
VFH is blind to scale, and the parts here differ mostly in size, so the descriptor also keeps
the metric footprint (long and short side of the minimum-area rectangle) and height.
The camera-roll histogram (CRH) bins the directions of the normals' components in the table
plane; correlating two CRHs gives the rotation about the table normal between two views.
Normals come from open3d.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from semmem.perception.deps import require
from semmem.perception.frame import FloatArray

HIST_BINS = 45
VIEW_BINS = 64
CRH_BINS = 90
DESCRIPTOR_VERSION = 1


@dataclass(frozen=True)
class Footprint:
    """The minimum-area rectangle of a cluster's points on the table, and its height.

    Attributes:
        centre: rectangle centre, base-frame x and y.
        long_side: the longer side, metres.
        short_side: the shorter side, metres.
        angle: direction of the long side about z, radians in [0, pi).
        height: highest point above the table, metres.
    """

    centre: tuple[float, float]
    long_side: float
    short_side: float
    angle: float
    height: float

    def as_features(self) -> FloatArray:
        """``[long, short, height]`` in metres."""
        return np.array([self.long_side, self.short_side, self.height])


def estimate_normals(points: FloatArray, viewpoint: FloatArray, radius: float = 0.004,
                     max_nn: int = 24) -> FloatArray:
    """Normals of a point cloud with open3d, oriented towards the viewpoint.

    Args:
        points: ``(N, 3)`` points.
        viewpoint: the camera centre, same frame.
        radius: neighbourhood radius, metres.
        max_nn: most neighbours used.

    Returns:
        ``(N, 3)`` unit normals.
    """
    o3d = require("open3d")

    cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(np.asarray(points, np.float64)))
    cloud.estimate_normals(o3d.geometry.KDTreeSearchParamHybrid(radius=radius, max_nn=max_nn))
    normals = np.asarray(cloud.normals)
    flip = np.einsum("ij,ij->i", normals, np.asarray(viewpoint) - points) < 0
    normals[flip] *= -1.0
    return normals


def footprint(points: FloatArray, heights: FloatArray) -> Footprint:
    """The minimum-area rectangle of the points projected on the table (cv2)."""
    cv2 = require("cv2")

    xy = np.ascontiguousarray(points[:, :2], dtype=np.float32)
    (cx, cy), (w, h), deg = cv2.minAreaRect(xy)
    angle = math.radians(deg)
    if h > w:
        w, h, angle = h, w, angle + math.pi / 2
    angle = angle % math.pi
    return Footprint(centre=(float(cx), float(cy)), long_side=float(w), short_side=float(h),
                     angle=float(angle), height=float(np.max(heights)))


def _hist(values: FloatArray, lo: float, hi: float, bins: int) -> FloatArray:
    idx = np.clip(((values - lo) / (hi - lo) * bins).astype(np.intp), 0, bins - 1)
    counts = np.bincount(idx, minlength=bins).astype(np.float64)
    return counts / max(1.0, counts.sum())


def vfh(points: FloatArray, normals: FloatArray, viewpoint: FloatArray) -> FloatArray:
    """The VFH-style histogram of a cluster.

    Args:
        points: ``(N, 3)`` points.
        normals: ``(N, 3)`` unit normals.
        viewpoint: the camera centre.

    Returns:
        ``4 * HIST_BINS + VIEW_BINS`` values: alpha, phi, theta, distance and viewpoint
        histograms, each summing to one.
    """
    centroid = points.mean(axis=0)
    u = normals.mean(axis=0)
    u /= max(np.linalg.norm(u), 1e-12)
    diff = points - centroid
    dist = np.linalg.norm(diff, axis=1)
    safe = np.maximum(dist, 1e-9)
    dirs = diff / safe[:, None]
    v = np.cross(dirs, u)
    v /= np.maximum(np.linalg.norm(v, axis=1), 1e-12)[:, None]
    w = np.cross(u, v)
    alpha = np.einsum("ij,ij->i", v, normals)
    phi = dirs @ u
    theta = np.arctan2(np.einsum("ij,ij->i", w, normals), normals @ u)
    view = np.asarray(viewpoint) - centroid
    view /= max(np.linalg.norm(view), 1e-12)
    cos_view = normals @ view
    return np.concatenate([
        _hist(alpha, -1.0, 1.0, HIST_BINS),
        _hist(phi, -1.0, 1.0, HIST_BINS),
        _hist(theta, -math.pi, math.pi, HIST_BINS),
        _hist(dist / max(float(dist.max()), 1e-9), 0.0, 1.0, HIST_BINS),
        _hist(cos_view, -1.0, 1.0, VIEW_BINS),
    ])


def crh(normals: FloatArray, axis: FloatArray | None = None, bins: int = CRH_BINS) -> FloatArray:
    """Camera-roll histogram: directions of the normals' components across ``axis``.

    Args:
        normals: ``(N, 3)`` unit normals.
        axis: the roll axis (the table normal, base z, when None).
        bins: histogram bins over a full turn.

    Returns:
        ``bins`` values weighted by the length of each normal's in-plane component.
    """
    n = np.asarray(normals)
    if axis is not None:
        a = np.asarray(axis, dtype=np.float64)
        a = a / np.linalg.norm(a)
        ref = np.array([1.0, 0.0, 0.0]) if abs(a[0]) < 0.9 else np.array([0.0, 1.0, 0.0])
        e1 = np.cross(a, ref)
        e1 /= np.linalg.norm(e1)
        e2 = np.cross(a, e1)
        px, py = n @ e1, n @ e2
    else:
        px, py = n[:, 0], n[:, 1]
    weight = np.hypot(px, py)
    angle = np.arctan2(py, px) % (2 * math.pi)
    idx = np.minimum((angle / (2 * math.pi) * bins).astype(np.intp), bins - 1)
    hist = np.bincount(idx, weights=weight, minlength=bins)
    return hist / max(float(hist.sum()), 1e-12)


def roll_candidates(observed: FloatArray, template: FloatArray, k: int = 3) -> list[float]:
    """Rotations about the roll axis that best align a template's CRH with an observed one.

    Args:
        observed: the observed CRH.
        template: the template's CRH (same bin count).
        k: how many peaks of the circular cross-correlation to return.

    Returns:
        Up to ``k`` angles in radians (template rotated by the angle matches the observation),
        best first.
    """
    bins = len(observed)
    corr = np.real(np.fft.ifft(np.fft.fft(observed) * np.conj(np.fft.fft(template))))
    peaks = [i for i in range(bins) if corr[i] >= corr[i - 1] and corr[i] >= corr[(i + 1) % bins]]
    peaks.sort(key=lambda i: -corr[i])
    step = 2 * math.pi / bins
    return [i * step for i in peaks[:k]]


def subsample(points: FloatArray, limit: int) -> NDArray[np.intp]:
    """Indices of at most ``limit`` points, evenly strided (deterministic)."""
    n = len(points)
    if n <= limit:
        return np.arange(n)
    return np.linspace(0, n - 1, limit).astype(np.intp)


@dataclass(frozen=True)
class Description:
    """Everything recognition and pose estimation use of one cluster.

    Attributes:
        points: the (subsampled) points, base frame.
        normals: their normals.
        heights: their heights above the table.
        histogram: the VFH-style histogram.
        footprint: the metric footprint and height.
        crh: the camera-roll histogram about the table normal.
        index: which of the cluster's points were used.
    """

    points: FloatArray
    normals: FloatArray
    heights: FloatArray
    histogram: FloatArray
    footprint: Footprint
    crh: FloatArray
    index: NDArray[np.intp]


def describe(points: FloatArray, heights: FloatArray, viewpoint: FloatArray,
             limit: int = 1200) -> Description:
    """Describe a cluster: normals, VFH-style histogram, footprint and CRH.

    Args:
        points: ``(N, 3)`` base-frame points of the cluster.
        heights: their heights above the table.
        viewpoint: the camera centre, base frame.
        limit: most points used (larger clusters are strided down).

    Returns:
        The description.
    """
    idx = subsample(points, limit)
    pts, hts = points[idx], heights[idx]
    normals = estimate_normals(pts, viewpoint)
    return Description(points=pts, normals=normals, heights=hts,
                       histogram=vfh(pts, normals, viewpoint), footprint=footprint(pts, hts),
                       crh=crh(normals), index=idx)
