"""Cutting the foreground into regions at depth jumps (occlusion boundaries).

Two neighbouring pixels whose depths differ by more than ``jump_fraction`` of their distance,
or by six deviations of the sensor's noise there (whichever is more), lie on different
surfaces: one in front of the other. The foreground is cut there before its connected regions
are taken, and the pixels on the cut are then given back to the region whose depth they
continue; mixed pixels between a near and a far surface (a Kinect's flying pixels) belong to
neither and are left out.
"""

from __future__ import annotations

from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from semmem.perception.deps import require

if TYPE_CHECKING:
    from semmem.perception.segmentation import TablePlane


_SHIFTS = ((0, 1), (1, 0), (0, -1), (-1, 0))


def _shifted(a: NDArray[Any], dr: int, dc: int, fill: Any) -> NDArray[Any]:
    """``a`` moved by (dr, dc): out[r, c] = a[r - dr, c - dc], ``fill`` where nothing moves in."""
    out = np.full_like(a, fill)
    h, w = a.shape[:2]
    out[max(dr, 0):h + min(dr, 0), max(dc, 0):w + min(dc, 0)] = \
        a[max(-dr, 0):h + min(-dr, 0), max(-dc, 0):w + min(-dc, 0)]
    return out


def jump_edges(depth: NDArray[np.float32], fg: NDArray[np.bool_], plane: TablePlane,
               jump_fraction: float) -> NDArray[np.bool_]:
    """Foreground pixels next to a depth jump (an occlusion boundary) to any of their eight
    neighbours (diagonals too: pixels without depth along a boundary would otherwise let two
    surfaces touch corner to corner)."""
    d = np.where(fg, depth, np.float32(np.nan))
    edge = np.zeros(fg.shape, dtype=bool)
    h, w = d.shape
    noise6 = np.float32(6.0 * plane.residual / max(plane.depth, 1e-6) ** 2)
    for dr, dc in ((1, 0), (0, 1), (1, 1), (1, -1)):
        a = d[:h - dr, :w - dc] if dc >= 0 else d[:h - dr, -dc:]
        b = d[dr:, dc:] if dc >= 0 else d[dr:, :w + dc]
        near = np.fmin(a, b)
        limit = np.maximum(np.float32(jump_fraction) * near, noise6 * near * near)
        with np.errstate(invalid="ignore"):
            jump = np.abs(a - b) > limit
        if dc >= 0:
            edge[:h - dr, :w - dc] |= jump
            edge[dr:, dc:] |= jump
        else:
            edge[:h - dr, -dc:] |= jump
            edge[dr:, :w + dc] |= jump
    return edge & fg


def components(depth: NDArray[np.float32], fg: NDArray[np.bool_], edges: NDArray[np.bool_],
               plane: TablePlane, jump_fraction: float) -> tuple[int, NDArray[np.int32]]:
    """Connected foreground regions, cut apart at depth jumps.

    Pixels on a jump are given back to the neighbouring region whose depth they continue
    (two rounds); those that continue none (mixed pixels between a near and a far surface)
    stay unlabelled.

    Returns:
        ``(count, labels)``: labels 1..count-1, 0 for none.
    """
    cv2 = require("cv2")

    count, labels = cv2.connectedComponents((fg & ~edges).astype(np.uint8), connectivity=8)
    labels = labels.astype(np.int32)
    if not edges.any():
        return int(count), labels
    er, ec = np.nonzero(edges)
    r0, r1 = max(int(er.min()) - 3, 0), int(er.max()) + 4
    c0, c1 = max(int(ec.min()) - 3, 0), int(ec.max()) + 4
    window = labels[r0:r1, c0:c1]  # a view: what is given back is written into ``labels``
    dep = depth[r0:r1, c0:c1]
    pending = edges[r0:r1, c0:c1].copy()
    noise6 = np.float32(6.0 * plane.residual / max(plane.depth, 1e-6) ** 2)
    limit = np.maximum(np.float32(jump_fraction) * dep, noise6 * dep * dep)
    for _ in range(2):
        for dr, dc in _SHIFTS:
            lab_n = _shifted(window, dr, dc, 0)
            dep_n = _shifted(dep, dr, dc, np.float32(0.0))
            take = pending & (lab_n > 0) & (np.abs(dep_n - dep) <= limit)
            window[take] = lab_n[take]
            pending &= ~take
    return int(count), labels


def cut_components(depth: NDArray[np.float32], fg: NDArray[np.bool_], plane: TablePlane,
                   jump_fraction: float) -> tuple[int, NDArray[np.int32]]:
    """``components`` cut at ``jump_edges``, computed within the foreground's bounding box."""
    rows = np.flatnonzero(fg.any(axis=1))
    cols = np.flatnonzero(fg.any(axis=0))
    labels = np.zeros(fg.shape, dtype=np.int32)
    if len(rows) == 0:
        return 1, labels
    r0, r1, c0, c1 = int(rows[0]), int(rows[-1]) + 1, int(cols[0]), int(cols[-1]) + 1
    d, f = depth[r0:r1, c0:c1], fg[r0:r1, c0:c1]
    count, inner = components(d, f, jump_edges(d, f, plane, jump_fraction), plane,
                              jump_fraction)
    labels[r0:r1, c0:c1] = inner
    return count, labels


def pixels_by_label(labels: NDArray[np.int32],
                    count: int) -> tuple[NDArray[np.intp], NDArray[np.intp]]:
    """The flat indices of the labelled pixels of ``labels`` (0 none, 1..count-1) grouped by
    label, ascending within each: label k's are ``order[starts[k]:starts[k + 1]]`` (label 0
    has none). Only the labelled pixels are sorted, as 16-bit keys where the labels fit
    (a stable sort of those is a radix sort)."""
    flat = labels.ravel()
    idx = np.flatnonzero(flat)
    keys = flat[idx]
    sort = np.argsort(keys.astype(np.uint16) if count <= 65536 else keys, kind="stable")
    return idx[sort], np.searchsorted(keys[sort], np.arange(count + 1))
