"""Joining the pieces of an object that something in front of it cuts in two.

A box behind a nearer box shows up as two regions, one on each side of the occluder. Two
regions are taken to be one object when the straight image line between them crosses only the
occluder — every pixel of the gap is foreground or without depth, and those with depth are
nearer the camera than both pieces by more than a depth jump — and when the pieces agree as
parts of one object would: about the same height above the table, the same distance from the
camera, and (with colour) a similar colour. Small regions (fewer than ``min_pixels``: every
part of the cell) are never joined.
"""

from __future__ import annotations

from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from semmem.perception.colour import srgb255_to_lab

if TYPE_CHECKING:
    from semmem.perception.segmentation import Cluster

MIN_PIXELS = 400
MAX_GAP_PIXELS = 200
HEIGHT_TOLERANCE = 0.02
DEPTH_TOLERANCE = 0.15
COLOUR_TOLERANCE = 30.0


def join_occluded(clusters: Sequence[Cluster], depth: NDArray[np.float32],
                  fg: NDArray[np.bool_], jump: Callable[[float], float], has_color: bool,
                  rebuild: Callable[[NDArray[np.intp], NDArray[np.intp]], Cluster | None]
                  ) -> list[Cluster]:
    """The clusters with the pieces of occluded objects joined.

    Args:
        clusters: the candidates of a frame.
        depth: the frame's depth (0 where none).
        fg: its foreground.
        jump: the depth jump (metres) at a distance (metres).
        has_color: whether colours can be compared.
        rebuild: makes the candidate of a set of pixels (rows, cols).

    Returns:
        The candidates, joined pieces replaced by one candidate each.
    """
    out = list(clusters)
    # by id() of the clusters; ``alive`` keeps every cluster seen alive, so no id is reused
    alive = list(clusters)
    looks: dict[int, _Look] = {}
    verdicts: dict[tuple[int, int], bool] = {}  # a pair's answer does not change
    joined = True
    while joined:
        joined = False
        big = [i for i, c in enumerate(out) if len(c.rows) >= MIN_PIXELS and c.support_height == 0]
        for i in big:
            if id(out[i]) not in looks:
                looks[id(out[i])] = _Look.of(out[i], has_color)
        for a_i in big:
            for b_i in big:
                if b_i <= a_i:
                    continue
                a, b = out[a_i], out[b_i]
                key = (id(a), id(b))
                if key not in verdicts:
                    verdicts[key] = _one_object(a, b, looks[id(a)], looks[id(b)], depth, fg,
                                                jump)
                if not verdicts[key]:
                    continue
                merged = rebuild(np.concatenate([a.rows, b.rows]),
                                 np.concatenate([a.cols, b.cols]))
                if merged is None:
                    continue
                alive.append(merged)
                out = [c for k, c in enumerate(out) if k not in (a_i, b_i)] + [merged]
                joined = True
                break
            if joined:
                break
    return out


@dataclass(frozen=True)
class _Look:
    """What two pieces of one object agree in: their top (95th percentile of the heights)
    and median CIELAB colour (None without colour)."""

    top: float
    lab: NDArray[np.float64] | None

    @classmethod
    def of(cls, cluster: Cluster, has_color: bool) -> _Look:
        lab = np.median(srgb255_to_lab(cluster.colors), axis=0) if has_color else None
        return cls(top=float(np.percentile(cluster.heights, 95)), lab=lab)


def _one_object(a: Cluster, b: Cluster, look_a: _Look, look_b: _Look,
                depth: NDArray[np.float32], fg: NDArray[np.bool_],
                jump: Callable[[float], float]) -> bool:
    if abs(a.depth - b.depth) > DEPTH_TOLERANCE:
        return False
    top_a, top_b = look_a.top, look_b.top
    if abs(top_a - top_b) > max(HEIGHT_TOLERANCE, 0.1 * max(top_a, top_b)):
        return False
    if look_a.lab is not None and look_b.lab is not None and \
            float(np.linalg.norm(look_a.lab - look_b.lab)) > COLOUR_TOLERANCE:
        return False
    return _gap_is_an_occluder(a, b, depth, fg, jump)


def _gap_is_an_occluder(a: Cluster, b: Cluster, depth: NDArray[np.float32],
                        fg: NDArray[np.bool_], jump: Callable[[float], float]) -> bool:
    """Whether the image line between the two pieces crosses only something nearer."""
    start = np.array([a.rows.mean(), a.cols.mean()])
    end = np.array([b.rows.mean(), b.cols.mean()])
    steps = int(np.ceil(np.abs(end - start).max())) + 1
    line = np.round(start[None, :] + np.linspace(0.0, 1.0, steps)[:, None] * (end - start))
    rows, cols = line[:, 0].astype(np.intp), line[:, 1].astype(np.intp)
    in_a = _member(a, rows, cols)
    in_b = _member(b, rows, cols)
    if not in_a.any() or not in_b.any():
        return False
    first_b = int(np.argmax(in_b))
    last_a = len(in_a) - 1 - int(np.argmax(in_a[::-1]))
    if last_a >= first_b:
        return False
    gap = slice(last_a + 1, first_b)
    g_rows, g_cols = rows[gap], cols[gap]
    if len(g_rows) == 0 or len(g_rows) > MAX_GAP_PIXELS:
        return False
    d = depth[g_rows, g_cols]
    if (~fg[g_rows, g_cols] & (d > 0)).any():
        return False  # the line crosses the table: the pieces are apart
    measured = d > 0
    if measured.sum() < 0.5 * len(d):
        return False
    limit = min(a.depth, b.depth) - jump(min(a.depth, b.depth))
    return bool((d[measured] < limit).all())


def _member(cluster: Cluster, rows: NDArray[np.intp], cols: NDArray[np.intp]) -> NDArray[np.bool_]:
    """Which of the pixels belong to the cluster (looked up in a mask of its bounding box)."""
    r0, c0 = int(cluster.rows.min()), int(cluster.cols.min())
    mask = np.zeros((int(cluster.rows.max()) - r0 + 1, int(cluster.cols.max()) - c0 + 1), bool)
    mask[cluster.rows - r0, cluster.cols - c0] = True
    r, c = rows - r0, cols - c0
    inside = (r >= 0) & (c >= 0) & (r < mask.shape[0]) & (c < mask.shape[1])
    out = np.zeros(len(rows), dtype=bool)
    out[inside] = mask[r[inside], c[inside]]
    return out
