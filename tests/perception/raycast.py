"""Depth frames of boxes and planes ray-cast analytically: scenes a test states exactly (two
boxes stacked, a tall box at a table's edge, a table above a floor), seen by a pinhole camera
with a given pose and optional depth noise."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from semmem.perception.frame import CameraIntrinsics, PoseSource, RGBDFrame, look_at

INTRINSICS = CameraIntrinsics(width=640, height=480, fx=570.0, fy=570.0, cx=319.5, cy=239.5)


@dataclass(frozen=True)
class Box:
    """An axis-aligned box ``lo``..``hi`` (metres, base frame) of an sRGB colour."""

    lo: tuple[float, float, float]
    hi: tuple[float, float, float]
    colour: tuple[int, int, int] = (200, 60, 40)


def render(boxes: Sequence[Box], *, eye: tuple[float, float, float] = (0.0, 0.0, 0.8),
           target: tuple[float, float, float] = (0.45, 0.0, 0.0),
           table: tuple[float, float, float, float] = (-0.5, 1.5, -0.8, 0.8),
           table_height: float = 0.0, floor: float | None = None, noise: float = 0.0,
           seed: int = 0, pose_source: PoseSource = PoseSource.GIVEN) -> RGBDFrame:
    """The frame of a table (the rectangle ``table`` at ``table_height``), the boxes on it and,
    when given, a floor at height ``floor`` beyond the table; depth noise of ``noise``
    metres (one deviation)."""
    pose = look_at(eye, target, (1.0, 0.0, 0.0))
    k = INTRINSICS
    cols, rows = np.meshgrid(np.arange(k.width), np.arange(k.height))
    rays_cam = np.stack([(cols - k.cx) / k.fx, (rows - k.cy) / k.fy,
                         np.ones_like(cols, dtype=np.float64)], axis=-1)
    rays = rays_cam @ pose[:3, :3].T  # base-frame directions with unit camera z
    origin = pose[:3, 3]
    best = np.full(rows.shape, np.inf)
    colour = np.zeros((*rows.shape, 3), np.uint8)

    def plane(height: float, rect: tuple[float, float, float, float] | None,
              rgb: tuple[int, int, int]) -> None:
        with np.errstate(divide="ignore", invalid="ignore"):
            t = (height - origin[2]) / rays[..., 2]
        hit = origin + t[..., None] * rays
        ok = (t > 0) & (t < best)
        if rect is not None:
            x0, x1, y0, y1 = rect
            ok &= (hit[..., 0] >= x0) & (hit[..., 0] <= x1) & (hit[..., 1] >= y0) & \
                (hit[..., 1] <= y1)
        best[ok] = t[ok]
        colour[ok] = rgb

    if floor is not None:
        plane(floor, None, (90, 90, 100))
    plane(table_height, table, (190, 170, 140))
    for box in boxes:
        lo, hi = np.array(box.lo), np.array(box.hi)
        with np.errstate(divide="ignore", invalid="ignore"):
            t1 = (lo - origin) / rays
            t2 = (hi - origin) / rays
        near = np.nanmax(np.minimum(t1, t2), axis=-1)
        far = np.nanmin(np.maximum(t1, t2), axis=-1)
        ok = (near <= far) & (near > 0) & (near < best)
        best[ok] = near[ok]
        colour[ok] = box.colour
    depth = np.where(np.isfinite(best), best, 0.0)  # t is the camera-z depth (unit z rays)
    if noise > 0:
        rng = np.random.default_rng(seed)
        depth = np.where(depth > 0, depth + rng.normal(0.0, noise, depth.shape) *
                         (depth / 0.8) ** 2, 0.0)
    return RGBDFrame(rgb=colour, depth=depth.astype(np.float32), intrinsics=k,
                     camera_to_base=pose, has_color=True, pose_source=pose_source)
