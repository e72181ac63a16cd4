"""Support surfaces inside a region: what stands in a box, on a tray or on another box.

A large region of the foreground may be several objects, one standing on another: a nut on a
box's floor, a clip on a tray, a box stacked on a box. Its height levels are tried, most
populated first: a level holding at least ``share`` of the region's pixels (as its largest
connected piece), flat (its heights spread like noise, not evenly across the level's band as
on a slope) and with something rising above it is a support surface. What rises above it splits
into connected pieces; a piece that does not enclose the surface (a part on a floor, a box on
a box's top) stands on it, whole; a piece that encloses it (a container's walls) keeps what it
has, except what lies within the surface's outline in another colour than the surface (a part
leaning on a wall; without colour it stays with the wall). Pieces large enough are searched
again (three boxes stacked).
"""

from __future__ import annotations

import numpy as np
from numpy.typing import NDArray

from semmem.perception.deps import require

Piece = tuple[NDArray[np.intp], NDArray[np.intp], float]
"""Rows, columns and the height of the surface the pixels stand on (0: the table)."""


def support_pieces(rr: NDArray[np.intp], cc: NDArray[np.intp], height: NDArray[np.float32],
                   noise: float, *, min_height: float, min_points: int, share: float,
                   min_pixels: int, lab: NDArray[np.float64] | None = None,
                   colour_delta: float = 14.0, depth: int = 3) -> list[Piece]:
    """A region split into what stands on the table and what stands on surfaces inside it.

    Args:
        rr: the region's rows.
        cc: its columns.
        height: the frame's heights above the table.
        noise: the sensor's depth noise at the region's distance, metres.
        min_height: smallest rise above a surface that counts, metres.
        min_points: fewest pixels of a piece.
        share: the share of the region's pixels a support surface must hold.
        min_pixels: pieces at least this large are searched again.
        lab: the region's CIELAB colours (None without colour).
        colour_delta: how far a piece leaning on a container's wall must be from the
            surface's colour (without colour, such pieces stay with the wall).
        depth: how many times pieces are searched again.

    Returns:
        The pieces, the region's own first (on the table, support 0).
    """
    h = height[rr, cc].astype(np.float64)
    tol = max(0.0015, 3.0 * noise)
    top = float(np.percentile(h, 99))
    bins = np.arange(0.0, top + tol, tol)
    if len(bins) < 3 or depth <= 0:
        return [(rr, cc, 0.0)]
    counts, edges = np.histogram(h, bins=bins)
    near = np.convolve(counts, np.ones(3, dtype=np.int64), mode="same")  # a level +- tol
    for level in np.argsort(-near, kind="stable"):
        if near[level] < share * len(h):
            break
        window = range(max(int(level) - 1, 0), min(int(level) + 2, len(counts)))
        peak = max(window, key=lambda k: counts[k])  # the level's own bin, not a neighbour
        in_level = (h >= edges[peak]) & (h < edges[peak + 1])
        if not in_level.any():
            continue
        support = float(np.median(h[in_level]))
        if support > top - 2 * tol:
            continue  # the region's top: nothing stands on it
        found = _standing(rr, cc, h, support, tol, min_height, min_points, share, lab,
                          colour_delta)
        if not found:
            continue
        rest = np.ones(len(rr), dtype=bool)
        pieces: list[Piece] = []
        for sel in found:
            rest &= ~sel
            if sel.sum() >= min_pixels:
                inner = support_pieces(rr[sel], cc[sel], height, noise, min_height=min_height,
                                       min_points=min_points, share=share,
                                       min_pixels=min_pixels,
                                       lab=None if lab is None else lab[sel],
                                       colour_delta=colour_delta, depth=depth - 1)
                own, *more = inner
                pieces.append((own[0], own[1], support))
                pieces.extend(more)
            else:
                pieces.append((rr[sel], cc[sel], support))
        return [(rr[rest], cc[rest], 0.0), *pieces]
    return [(rr, cc, 0.0)]


def _standing(rr: NDArray[np.intp], cc: NDArray[np.intp], h: NDArray[np.float64],
              support: float, tol: float, min_height: float, min_points: int,
              share: float, lab: NDArray[np.float64] | None,
              colour_delta: float) -> list[NDArray[np.bool_]]:
    """Masks (over the region's pixels) of what stands on the surface at ``support``."""
    cv2 = require("cv2")

    r0, c0 = int(rr.min()), int(cc.min())
    shape = (int(rr.max()) - r0 + 1, int(cc.max()) - c0 + 1)
    lr, lc = rr - r0, cc - c0
    layer = np.abs(h - support) <= tol
    box = np.zeros(shape, np.uint8)
    box[lr[layer], lc[layer]] = 1
    n_layer, lab_layer = cv2.connectedComponents(box, connectivity=8)
    if n_layer > 2:  # the surface is the largest piece of the level (not a wall's foot)
        sizes = np.bincount(lab_layer[lr[layer], lc[layer]], minlength=n_layer)
        sizes[0] = 0
        layer &= lab_layer[lr, lc] == int(np.argmax(sizes))
    if layer.sum() < share * len(h):
        return []
    offsets = h[layer] - support
    if 1.4826 * float(np.median(np.abs(offsets - np.median(offsets)))) > 0.5 * tol:
        return []  # a band of a slope (a sphere, a cylinder's side), not a flat surface
    layer_img = np.zeros(shape, np.uint8)
    layer_img[lr[layer], lc[layer]] = 1
    outline = np.zeros(shape, np.uint8)
    cv2.fillConvexPoly(outline, cv2.convexHull(np.column_stack([lc[layer], lr[layer]])
                                               .astype(np.int32)), 1)
    inside = cv2.erode(outline, np.ones((5, 5), np.uint8))[lr, lc] > 0
    touching = cv2.dilate(layer_img, np.ones((5, 5), np.uint8))[lr, lc] > 0
    above = h > support + max(min_height, tol)
    mask = np.zeros(shape, np.uint8)
    mask[lr[above], lc[above]] = 1
    n, comp = cv2.connectedComponents(mask, connectivity=8)
    comp_px = comp[lr, lc]
    found = []
    for k in range(1, n):
        sel = above & (comp_px == k)
        if sel.sum() < min_points or not (sel & touching).any():
            continue
        hull = np.zeros(shape, np.uint8)
        cv2.fillConvexPoly(hull, cv2.convexHull(np.column_stack([lc[sel], lr[sel]])
                                                .astype(np.int32)), 1)
        enclosed = float(np.mean(hull[lr[layer], lc[layer]] > 0))
        if enclosed < 0.5:
            found.append(sel)  # stands on the surface, whole
            continue
        leaning = sel & inside  # within a container's walls: a part against a wall
        if leaning.sum() < min_points or lab is None:
            continue
        floor_lab = np.median(lab[layer], axis=0)
        leaning &= np.linalg.norm(lab - floor_lab, axis=1) > colour_delta  # not the wall
        if leaning.sum() < min_points:
            continue
        part = np.zeros(shape, np.uint8)
        part[lr[leaning], lc[leaning]] = 1
        m, sub = cv2.connectedComponents(part, connectivity=8)
        sub_px = sub[lr, lc]
        found.extend(s for j in range(1, m)
                     if (s := leaning & (sub_px == j)).sum() >= min_points)
    return found
