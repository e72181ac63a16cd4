"""Plane fitting: seeded RANSAC and a least-squares refinement, in numpy only.

Open3D's ``segment_plane`` runs its hypotheses in parallel threads, so the same cloud and the
same seed can give different planes from run to run; this RANSAC draws every hypothesis from
the generator passed in and scores them all in one vectorised pass, so that the same points and
the same generator state always give the same plane.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from semmem.errors import BadInputError
from semmem.perception.frame import FloatArray


@dataclass(frozen=True)
class PlaneFit:
    """A plane ``normal . p + offset = 0`` and the points that support it.

    Attributes:
        normal: unit normal (its sign is the caller's to choose).
        offset: plane offset.
        inliers: which of the fitted points lie within the threshold.
        residual: robust spread (1.4826 MAD) of the inliers' distances.
    """

    normal: FloatArray
    offset: float
    inliers: NDArray[np.bool_]
    residual: float


MAX_COORDINATE = 1e4
"""The largest coordinate (in the points' unit, metres as perception uses them) a plane is
fitted to: far beyond any cell, well inside what products of coordinates keep finite."""

def fit_plane(points: FloatArray, threshold: float, rng: np.random.Generator, *,
              hypotheses: int = 200) -> PlaneFit:
    """The plane most points lie on (RANSAC), refined by least squares on its inliers.

    Args:
        points: ``(N, 3)`` points, N >= 3.
        threshold: inlier distance, same unit as the points.
        rng: the generator every hypothesis is drawn from.
        hypotheses: how many random triples are tried.

    Returns:
        The plane.

    Raises:
        BadInputError: fewer than three points, all of them on a line, or points that are
            not finite or beyond ``MAX_COORDINATE`` (LAPACK's SVD does not end on those).
    """
    pts = np.asarray(points, dtype=np.float64)
    if len(pts) < 3:
        raise BadInputError(f"expected at least 3 points to fit a plane, got {len(pts)}")
    if not np.all(np.isfinite(pts)) or float(np.max(np.abs(pts))) > MAX_COORDINATE:
        raise BadInputError("expected points within a few kilometres of the camera to fit a "
                            "plane to, got points that are not finite or farther (check the "
                            "frame's intrinsics and depth scale)")
    triples = rng.integers(0, len(pts), size=(hypotheses, 3))
    a, b, c = pts[triples[:, 0]], pts[triples[:, 1]], pts[triples[:, 2]]
    normals = np.cross(b - a, c - a)
    norms = np.linalg.norm(normals, axis=1)
    good = norms > 1e-12
    if not good.any():
        raise BadInputError("expected points that span a plane, got points on a line")
    normals = normals[good] / norms[good, None]
    offsets = -np.einsum("ij,ij->i", normals, a[good])
    # hypotheses are scored on an evenly strided share of the points (at most 800), the
    # winner is refined on all of them
    scoring = pts[np.linspace(0, len(pts) - 1, min(len(pts), 800)).astype(np.intp)]
    counts = (np.abs(scoring @ normals.T + offsets) < threshold).sum(axis=0)
    best = int(np.argmax(counts))
    normal, offset = normals[best], float(offsets[best])
    inliers = np.abs(pts @ normal + offset) < threshold
    for _ in range(2):  # least squares on the inliers, then the inliers of that plane
        chosen = pts[inliers]
        if len(chosen) < 3:
            break
        centre = chosen.mean(axis=0)
        _, _, vt = np.linalg.svd(chosen - centre, full_matrices=False)
        refined = vt[2] if vt[2] @ normal >= 0 else -vt[2]
        normal, offset = refined, float(-(refined @ centre))
        inliers = np.abs(pts @ normal + offset) < threshold
    dist = pts[inliers] @ normal + offset
    residual = float(1.4826 * np.median(np.abs(dist - np.median(dist)))) if len(dist) else 0.0
    return PlaneFit(normal=normal, offset=offset, inliers=inliers, residual=residual)
