"""Pose refinement: planar ICP of a template's points onto an observed cluster.

Parts rest on the table (roll = pitch = 0 in every part model), so the pose that remains is
x, y and the rotation about the table normal. ``icp_planar`` is point-to-point ICP whose
update is restricted to that motion (a 2-D Kabsch step on matched pairs found in 3-D), which
keeps a top view from tilting the template.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from semmem.perception.deps import require
from semmem.perception.frame import FloatArray


@dataclass(frozen=True)
class PlanarFit:
    """A planar rigid transform of template points onto observed points.

    Attributes:
        angle: rotation about z, radians.
        translation: x, y translation, metres.
        rmse: root-mean-square distance of matched pairs after the fit, metres.
        score: mean of the two directed mean nearest-neighbour distances (lower is better).
    """

    angle: float
    translation: tuple[float, float]
    rmse: float
    score: float


def _rot(angle: float) -> FloatArray:
    c, s = math.cos(angle), math.sin(angle)
    return np.array([[c, -s], [s, c]])


def apply_planar(points: FloatArray, angle: float, translation: tuple[float, float]) -> FloatArray:
    """Rotate points about z by ``angle`` and shift them by ``translation`` (z unchanged)."""
    out = np.array(points, dtype=np.float64, copy=True)
    out[:, :2] = points[:, :2] @ _rot(angle).T + np.asarray(translation)
    return out


def icp_planar(source: FloatArray, target: FloatArray, angle: float,
               translation: tuple[float, float], *, iterations: int = 20,
               max_distance: float = 0.004, target_tree: Any = None,
               score_points: FloatArray | None = None) -> PlanarFit:
    """Refine a planar transform that maps ``source`` onto ``target``.

    Args:
        source: ``(N, 3)`` template points, centred on the template's body frame.
        target: ``(M, 3)`` observed points.
        angle: initial rotation about z.
        translation: initial x, y translation.
        iterations: most iterations.
        max_distance: pairs farther apart than this are not used, metres.
        target_tree: a ``scipy.spatial.cKDTree`` of ``target``, to reuse across calls.
        score_points: the observed points whose distance to the fitted template scores the
            fit from the observation's side (all of ``target`` when None).

    Returns:
        The refined transform and its fit.
    """
    cKDTree = require("scipy.spatial").cKDTree

    tree = target_tree if target_tree is not None else cKDTree(target)
    a, t = angle, np.asarray(translation, dtype=np.float64)
    for _ in range(iterations):
        moved = apply_planar(source, a, (float(t[0]), float(t[1])))
        dist, idx = tree.query(moved, distance_upper_bound=max_distance)
        ok = np.isfinite(dist)
        if ok.sum() < 3:
            break
        src, dst = moved[ok, :2], target[idx[ok], :2]
        ms, md = src.mean(axis=0), dst.mean(axis=0)
        h = (src - ms).T @ (dst - md)
        da = math.atan2(h[0, 1] - h[1, 0], h[0, 0] + h[1, 1])
        r = _rot(da)
        a += da
        t = r @ (t - ms) + md
        if abs(da) < 1e-5 and np.linalg.norm(md - ms) < 1e-6:
            break
    moved = apply_planar(source, a, (float(t[0]), float(t[1])))
    d_src, _ = tree.query(moved)
    d_dst, _ = cKDTree(moved).query(target if score_points is None else score_points)
    rmse = float(np.sqrt(np.mean(np.minimum(d_src, max_distance) ** 2)))
    score = 0.5 * (float(np.mean(d_src)) + float(np.mean(d_dst)))
    return PlanarFit(angle=a, translation=(float(t[0]), float(t[1])), rmse=rmse, score=score)


def wrap_angle(angle: float) -> float:
    """An angle in (-pi, pi]."""
    return math.atan2(math.sin(angle), math.cos(angle))


def yaw_error(estimated: float, truth: float, symmetry: int) -> float:
    """The smallest rotation between two yaws of a part with ``symmetry``-fold symmetry.

    Args:
        estimated: estimated yaw, radians.
        truth: true yaw, radians.
        symmetry: n of the part's n-fold symmetry about z; 0 for full rotational symmetry.

    Returns:
        The error in radians, in [0, pi / n].
    """
    if symmetry == 0:
        return 0.0
    period = 2 * math.pi / symmetry
    d = (estimated - truth) % period
    return float(min(d, period - d))

