"""Descriptor pieces (VFH-style histogram, footprint, CRH) and planar ICP on synthetic points."""

from __future__ import annotations

import math

import numpy as np
import pytest

from semmem.perception.descriptor import crh, footprint, roll_candidates, vfh
from semmem.perception.pose import apply_planar, icp_planar, wrap_angle, yaw_error


def _l_shape(rng: np.random.Generator) -> np.ndarray:
    a = np.column_stack([rng.uniform(0, 0.03, 300), rng.uniform(0, 0.006, 300)])
    b = np.column_stack([rng.uniform(0, 0.006, 200), rng.uniform(0, 0.02, 200)])
    xy = np.vstack([a, b])
    return np.column_stack([xy - xy.mean(axis=0), rng.uniform(0, 0.005, len(xy))])


def test_footprint_measures_a_rotated_rectangle() -> None:
    rng = np.random.default_rng(0)
    xy = np.column_stack([rng.uniform(-0.02, 0.02, 2000), rng.uniform(-0.005, 0.005, 2000)])
    c, s = math.cos(0.7), math.sin(0.7)
    pts = np.column_stack([xy @ np.array([[c, s], [-s, c]]) + [0.4, 0.1], np.zeros(2000)])
    fp = footprint(pts, np.full(2000, 0.006))
    assert fp.long_side == pytest.approx(0.04, abs=5e-4)
    assert fp.short_side == pytest.approx(0.01, abs=5e-4)
    assert fp.angle == pytest.approx(0.7, abs=0.02)
    assert fp.centre == pytest.approx((0.4, 0.1), abs=5e-4)
    assert fp.height == pytest.approx(0.006)


def test_vfh_sums_to_one_per_histogram_and_ignores_translation() -> None:
    rng = np.random.default_rng(1)
    pts = rng.normal(size=(400, 3)) * 0.01
    normals = pts / np.linalg.norm(pts, axis=1)[:, None]
    view = np.array([0.0, 0.0, 0.6])
    h = vfh(pts, normals, view)
    assert h.shape == (4 * 45 + 64,)
    for start, size in ((0, 45), (45, 45), (90, 45), (135, 45), (180, 64)):
        assert h[start:start + size].sum() == pytest.approx(1.0)
    offset = np.array([0.1, 0.0, 0.0])
    shifted = vfh(pts + offset, normals, view + offset)
    assert np.allclose(h, shifted)


def test_crh_correlation_recovers_a_roll() -> None:
    rng = np.random.default_rng(2)
    angles = rng.choice([0.3, 1.2, 2.9], size=600) + rng.normal(0, 0.02, 600)
    normals = np.column_stack([np.cos(angles), np.sin(angles), np.full(600, 0.3)])
    roll = 0.8
    turned = angles + roll
    rotated = np.column_stack([np.cos(turned), np.sin(turned), np.full(600, 0.3)])
    best = roll_candidates(crh(rotated), crh(normals), k=1)[0]
    assert abs(wrap_angle(best - roll)) < 2 * math.pi / 90 + 1e-9


def test_planar_icp_recovers_a_rigid_motion() -> None:
    rng = np.random.default_rng(3)
    source = _l_shape(rng)
    target = apply_planar(source, 0.25, (0.41, -0.07))
    start = (0.41 + 0.002, -0.07 - 0.001)
    fit = icp_planar(source, target, 0.15, start, iterations=40, max_distance=0.01)
    assert fit.angle == pytest.approx(0.25, abs=1e-3)
    assert fit.translation == pytest.approx((0.41, -0.07), abs=1e-4)
    assert fit.rmse < 1e-4


@pytest.mark.parametrize(("est", "truth", "sym", "err"), [
    (0.1, 0.1 + math.pi / 3, 6, 0.0), (0.0, math.pi, 2, 0.0), (0.0, math.pi, 1, math.pi),
    (1.0, -2.0, 0, 0.0), (0.05, -0.05, 1, 0.1)])
def test_yaw_error_is_taken_modulo_symmetry(est: float, truth: float, sym: int,
                                            err: float) -> None:
    assert yaw_error(est, truth, sym) == pytest.approx(err, abs=1e-9)
