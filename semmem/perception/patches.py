"""Touching and stacked objects told apart by how their surfaces meet.

A region cut out at depth jumps can still be several objects: a box on a box, a box against a
taller one. Their surfaces meet without a jump, but in a valley: the lower box's top turns up
into the upper box's side, a concave fold, which the faces of one convex object never make.
The region is split into smooth surface patches (normals ``edge_span`` pixels apart within
``patch_angle_deg``; a cylinder's side turns slowly and stays one patch, a box's edge does
not), and two neighbouring patches belong to one object when they meet convexly or as one
plane — the criterion of locally convex connected patches (Stein et al., CVPR 2014), measured
where they meet, over the pixel pairs ``edge_span`` apart that straddle their border:

- nearly parallel (mean cosine above that of ``flat_angle_deg``): one surface when the steps
  across the border stay in its plane (``max_step_tilt``), not a step between two tops;
- folded: joined when the mean convexity ``(n_b - n_a) . (x_b - x_a) / |x_b - x_a|`` is at
  least ``-concave_tolerance`` and at most ``max_concave_share`` of the pairs are clearly
  concave;
- never when over ``max_stepped_share`` of the pairs step in depth (``SOFT_JUMP``): one
  surface stands in front of the other, by less than a depth jump.

Patches joined that way, over any path, are one object; a concave fold between them is a cut.
A container's inside meets its rim concavely too: ``interiors`` joins such pieces again.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from semmem.perception.deps import require
from semmem.perception.edges import pixels_by_label
from semmem.perception.frame import RGBDFrame

CONCAVE = 0.15
"""A pixel pair across a border whose convexity is below minus this is clearly concave."""
SOFT_JUMP = 0.01
"""A pixel pair across a border whose depths differ by more than this share of the distance
steps from one surface to another behind it (``edges`` cuts at twice this and more)."""


@dataclass(frozen=True)
class PatchConfig:
    """Thresholds of the patch split.

    Attributes:
        baseline: pixels either side of a pixel used for its normal.
        smooth: side of the box filter applied to the normals (pixels).
        edge_span: pixels between the two normals compared for a fold.
        patch_angle_deg: pixels ``edge_span`` apart whose normals differ more lie on two
            patches (a box's edge; not a cylinder's side, whose normal turns slowly).
        flat_angle_deg: two patches whose mean normals differ less are one surface.
        concave_tolerance: how concave a connection may be on average and still join.
        max_concave_share: the share of a border's pixel pairs that may be clearly concave
            in a connection that joins.
        max_step_tilt: two nearly parallel patches are one surface when the steps across
            their border tilt out of their planes by at most this (sine); more is a step
            between two parallel faces, such as two boxes' tops.
        max_stepped_share: patches whose border steps in depth (``SOFT_JUMP``) over more
            than this share of it lie one in front of the other: never joined.
        min_patch: patches with fewer pixels take part only through their neighbours.
        min_region: regions with fewer pixels are not split.
        max_jump_fraction: a normal's baseline with depths further apart than this fraction
            of the distance spans a jump: no normal there.
    """

    baseline: int = 3
    smooth: int = 5
    edge_span: int = 4
    patch_angle_deg: float = 20.0
    flat_angle_deg: float = 20.0
    concave_tolerance: float = 0.08
    max_concave_share: float = 0.3
    max_step_tilt: float = 0.12
    max_stepped_share: float = 0.3
    min_patch: int = 40
    min_region: int = 1200
    max_jump_fraction: float = 0.03


def normals_image(frame: RGBDFrame, depth: NDArray[np.float32], window: tuple[int, int, int, int],
                  config: PatchConfig) -> tuple[NDArray[np.float32], NDArray[np.float32]]:
    """Camera-frame points and smoothed unit normals (towards the camera; NaN where a baseline
    lacks depth or spans a jump) of the pixels of ``window`` (row0, row1, col0, col1).

    Computed one coordinate plane at a time (``(H, W)`` arrays: sums of products over the
    last axis of ``(H, W, 3)`` arrays are slower and give the same float32 values)."""
    cv2 = require("cv2")

    r0, r1, c0, c1 = window
    d = depth[r0:r1, c0:c1]
    pts = np.ascontiguousarray(frame.rays()[r0:r1, c0:c1] * d[:, :, None], dtype=np.float32)
    s = config.baseline
    h, w = d.shape
    n = [np.zeros(d.shape, dtype=np.float32) for _ in range(3)]
    ok = np.zeros(d.shape, dtype=bool)
    if h > 2 * s and w > 2 * s:
        du = pts[s:h - s, 2 * s:] - pts[s:h - s, :w - 2 * s]
        dv = pts[2 * s:, s:w - s] - pts[:h - 2 * s, s:w - s]
        zc = d[s:h - s, s:w - s]
        limit = np.float32(2 * config.max_jump_fraction) * zc
        good = (zc > 0) & (d[s:h - s, 2 * s:] > 0) & (d[s:h - s, :w - 2 * s] > 0) & \
            (d[2 * s:, s:w - s] > 0) & (d[:h - 2 * s, s:w - s] > 0) & \
            (np.abs(du[:, :, 2]) < limit) & (np.abs(dv[:, :, 2]) < limit)
        for i in range(3):  # the cross product du x dv
            j, k = (i + 1) % 3, (i + 2) % 3
            cross = du[:, :, j] * dv[:, :, k] - du[:, :, k] * dv[:, :, j]
            n[i][s:h - s, s:w - s] = np.where(good, cross, np.float32(0.0))
        ok[s:h - s, s:w - s] = good
    _normalise(n)
    flip = (n[0] * pts[:, :, 0] + n[1] * pts[:, :, 1] + n[2] * pts[:, :, 2]) > 0
    for i in range(3):  # towards the camera at the origin
        np.negative(n[i], out=n[i], where=flip)
    n = [cv2.blur(plane, (config.smooth, config.smooth)) for plane in n]
    ok &= _normalise(n) > 0.5  # most of the box's normals agreed
    normals = np.stack(n, axis=2)
    normals[~ok] = np.nan
    return pts, normals


def _normalise(planes: list[NDArray[np.float32]]) -> NDArray[np.float32]:
    """Divide the three coordinate planes of vectors by their lengths (at least 1e-12), in
    place; the lengths."""
    norm = np.sqrt(planes[0] * planes[0] + planes[1] * planes[1] + planes[2] * planes[2])
    safe = np.maximum(norm, np.float32(1e-12))
    for plane in planes:
        plane /= safe
    return norm


def split_convex(frame: RGBDFrame, depth: NDArray[np.float32], labels: NDArray[np.int32],
                 count: int, config: PatchConfig | None = None) -> tuple[int, NDArray[np.int32]]:
    """Each large region of ``labels`` split where its surfaces meet concavely.

    Args:
        frame: the frame.
        depth: its depth (0 where none).
        labels: regions (0 none, 1..count-1).
        count: their count.
        config: thresholds.

    Returns:
        ``(count, labels)`` of the pieces (a region not split keeps its pixels).
    """
    cfg = config or PatchConfig()
    out = labels.copy()
    order, starts = pixels_by_label(labels, count)
    h_img, w_img = labels.shape
    pad = cfg.baseline + cfg.smooth
    next_label = count
    for label in range(1, count):
        idx = order[starts[label]:starts[label + 1]]
        if len(idx) < cfg.min_region:
            continue
        rr, cc = np.divmod(idx, w_img)
        r0, r1 = max(int(rr.min()) - pad, 0), min(int(rr.max()) + pad + 1, h_img)
        c0, c1 = max(int(cc.min()) - pad, 0), min(int(cc.max()) + pad + 1, w_img)
        region = labels[r0:r1, c0:c1] == label
        pts, normals = normals_image(frame, depth, (r0, r1, c0, c1), cfg)
        groups = _convex_groups(region, pts, normals, cfg)
        if groups is None:
            continue
        window = out[r0:r1, c0:c1]  # a view
        for g in range(1, int(groups.max()) + 1):
            if g == 1:
                continue  # the first group keeps the region's label
            window[groups == g] = next_label
            next_label += 1
    return next_label, out


def _convex_groups(region: NDArray[np.bool_], pts: NDArray[np.float32],
                   normals: NDArray[np.float32],
                   cfg: PatchConfig) -> NDArray[np.int32] | None:
    """Labels 1..K of the region's convexly connected groups of patches (every pixel of the
    region given one), or None when the region is one group."""
    cv2 = require("cv2")

    valid = region & np.isfinite(normals[:, :, 0])
    cos_patch = np.float32(np.cos(np.radians(cfg.patch_angle_deg)))
    edge = ~valid
    k = cfg.edge_span
    h, w = valid.shape
    for dr, dc in ((0, k), (k, 0), (k, k), (k, -k)):
        # pixels k apart (along rows, columns, diagonals): a fold between them marks both
        # and every pixel between
        a = normals[:h - dr, max(-dc, 0):w - max(dc, 0)]
        b = normals[dr:, max(dc, 0):w - max(-dc, 0)]
        with np.errstate(invalid="ignore"):
            differs = (a[:, :, 0] * b[:, :, 0] + a[:, :, 1] * b[:, :, 1]
                       + a[:, :, 2] * b[:, :, 2]) < cos_patch
        for t in range(k + 1):
            rt = dr * t // k
            ct = dc * t // k
            edge[rt:rt + differs.shape[0],
                 max(-dc, 0) + ct:max(-dc, 0) + ct + differs.shape[1]] |= differs
    n_patch, patches = cv2.connectedComponents((valid & ~edge).astype(np.uint8), connectivity=4)
    if n_patch <= 2:
        return None
    patches = patches.astype(np.int32)
    sizes = np.bincount(patches.ravel(), minlength=n_patch)
    small = sizes < cfg.min_patch
    small[0] = True
    patches[small[patches]] = 0
    big = np.flatnonzero(~small)
    if len(big) < 2:
        return None
    # neighbouring patches meet where the region, shared out between them, changes hands;
    # how they meet is measured there: normals and points edge_span pixels apart across it
    grown = _grow_into(patches, region, rounds=max(region.shape))
    keys, stats = _boundary(grown, pts, normals, cfg.edge_span, n_patch)
    parent = {int(p): int(p) for p in big}

    def find(x: int) -> int:
        while parent[x] != x:
            parent[x] = parent[parent[x]]
            x = parent[x]
        return x

    cos_flat = np.cos(np.radians(cfg.flat_angle_deg))
    for key, (convexity, cosine, tilt, concave, stepped) in zip(keys.tolist(), stats.tolist(),
                                                                strict=True):
        p, q = divmod(int(key), n_patch)
        if p not in parent or q not in parent:
            continue
        if stepped > cfg.max_stepped_share:
            joins = False  # one in front of the other, a depth step too small to be a jump
        elif cosine >= cos_flat:
            joins = tilt <= cfg.max_step_tilt  # one surface, not a step between two
        else:
            joins = convexity >= -cfg.concave_tolerance and concave <= cfg.max_concave_share
        if joins:
            rp, rq = find(p), find(q)
            if rp != rq:
                parent[max(rp, rq)] = min(rp, rq)
    roots = sorted({find(int(p)) for p in big})
    if len(roots) < 2:
        return None
    number = {r: k + 1 for k, r in enumerate(roots)}
    lut = np.zeros(n_patch, np.int32)
    for p in big:
        lut[p] = number[find(int(p))]
    groups = _grow_into(lut[grown], region, rounds=max(region.shape))
    groups[~region] = 0
    return groups


def _boundary(grown: NDArray[np.int32], pts: NDArray[np.float32],
              normals: NDArray[np.float32], span: int,
              n_patch: int) -> tuple[NDArray[np.int64], NDArray[np.float64]]:
    """For every pair of neighbouring patches (key ``p * n_patch + q``, p < q), over the
    pixel pairs ``span`` apart that lie on the two patches: the mean convexity ``(n_b - n_a)
    . (x_b - x_a) / |x_b - x_a|``, the mean cosine between their normals, the mean tilt of
    the step out of their planes ``|n . (x_b - x_a)| / |x_b - x_a|``, the share of pixel
    pairs clearly concave (convexity below ``-CONCAVE``) and the share that step in depth by
    more than ``SOFT_JUMP`` of the distance (one surface in front of the other): columns of
    ``(K, 5)``."""
    h, w = grown.shape
    all_keys, all_s, all_c, all_o, all_j = [], [], [], [], []
    for dr, dc in ((0, span), (span, 0), (span, span), (span, -span)):
        ra, rb = slice(0, h - dr), slice(dr, h)
        ca, cb = (slice(0, w - dc), slice(dc, w)) if dc >= 0 else (slice(-dc, w),
                                                                     slice(0, w + dc))
        a, b = grown[ra, ca], grown[rb, cb]
        na, nb = normals[ra, ca], normals[rb, cb]
        sel = (a > 0) & (b > 0) & (a != b) & np.isfinite(na[:, :, 0]) & np.isfinite(nb[:, :, 0])
        if not sel.any():
            continue
        n1, n2 = na[sel].astype(np.float64), nb[sel].astype(np.float64)
        xa, xb = pts[ra, ca][sel], pts[rb, cb][sel]
        step = (xb - xa).astype(np.float64)
        length = np.maximum(np.linalg.norm(step, axis=1), 1e-9)
        all_s.append(np.einsum("ij,ij->i", n2 - n1, step) / length)
        all_c.append(np.einsum("ij,ij->i", n1, n2))
        all_o.append(0.5 * (np.abs(np.einsum("ij,ij->i", n1, step))
                            + np.abs(np.einsum("ij,ij->i", n2, step))) / length)
        near = np.minimum(xa[:, 2], xb[:, 2])
        all_j.append((np.abs(step[:, 2]) > SOFT_JUMP * near).astype(np.float64))
        lo, hi = np.minimum(a[sel], b[sel]), np.maximum(a[sel], b[sel])
        all_keys.append(lo.astype(np.int64) * n_patch + hi)
    if not all_keys:
        return np.zeros(0, np.int64), np.zeros((0, 5))
    keys, inverse, counts = np.unique(np.concatenate(all_keys), return_inverse=True,
                                      return_counts=True)
    conv = np.concatenate(all_s)
    stats = np.column_stack([
        np.bincount(inverse, weights=conv) / counts,
        np.bincount(inverse, weights=np.concatenate(all_c)) / counts,
        np.bincount(inverse, weights=np.concatenate(all_o)) / counts,
        np.bincount(inverse, weights=(conv < -CONCAVE).astype(np.float64)) / counts,
        np.bincount(inverse, weights=np.concatenate(all_j)) / counts,
    ])
    return keys, stats


def _grow_into(labels: NDArray[np.int32], region: NDArray[np.bool_],
               rounds: int) -> NDArray[np.int32]:
    """Labels spread into the region's unlabelled pixels (the largest label among the eight
    neighbours, round after round, until none is left or ``rounds`` are done)."""
    cv2 = require("cv2")

    # labels of up to 65535 are dilated as 16-bit integers, more as float32 (both exact)
    kind = np.uint16 if int(labels.max(initial=0)) < 65536 else np.float32
    out = labels.astype(kind)
    kernel = np.ones((3, 3), np.uint8)
    pending = region & (out == 0)
    for _ in range(rounds):
        if not pending.any():
            break
        grown = cv2.dilate(out, kernel)
        fill = pending & (grown > 0)
        if not fill.any():
            break
        out[fill] = grown[fill]
        pending &= ~fill
    return out.astype(np.int32)
