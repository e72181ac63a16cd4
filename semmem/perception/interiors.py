"""Pieces of one object that a concave fold split apart: a container's inside.

``patches`` cuts a region where its surfaces meet concavely, which is where one object stands
on or against another, and also where a bowl's or a pot's inside turns into its rim. Such an
inside is told apart by how it lies with another piece of its region, its container: on at
least ``ENCLOSED_SHARE`` of its points, higher points of the two (its own count: a bowl's back
wall rises to its own rim behind it, the front rim stands before it) surround the point within
``reach``, in at least ``ENCLOSED_AXES`` of four directions both ways; and its top is no
higher than the others'. A box beside a taller one has the taller box on one side only; a box
under a smaller one has nothing higher in front of it; a box on another is above it. Only the
piece and one other are looked at together (a container's walls must enclose it, not
whatever else stands around); an enclosed piece takes the label of the piece that encloses
most of it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from semmem.perception.edges import pixels_by_label
from semmem.perception.frame import RGBDFrame

ENCLOSED_AXES = 3
"""Of four directions (both ways each), how many must hold higher points of the others."""
ENCLOSED_SHARE = 0.35
"""Share of a piece's points that must be enclosed for the piece to be an inside."""
SAMPLE = 60
"""Points of a piece looked at (evenly strided)."""


@dataclass(frozen=True)
class _Piece:
    """One piece: its label, sampled points (x, y, height above the table) and top."""

    label: int
    xyh: NDArray[np.float64]
    top: float


def rejoin_interiors(labels: NDArray[np.int32], parents: NDArray[np.int32], count: int,
                     frame: RGBDFrame, height: NDArray[np.float32], *, reach: float = 0.25,
                     rest: float = 0.02) -> NDArray[np.int32]:
    """The pieces of each region of ``parents`` that are another piece's inside, joined to it.

    Args:
        labels: the pieces (0 none, 1..count-1).
        parents: the regions they were cut from.
        count: ``labels``' count.
        frame: the frame (its points, base frame).
        height: every pixel's height above the table.
        reach: how far around a point the enclosing points may stand, metres.
        rest: how much higher than the others' top an inside may reach, metres.

    Returns:
        The labels, insides given their container's label.
    """
    order, starts = pixels_by_label(labels, count)
    w = labels.shape[1]
    regions: dict[int, list[_Piece]] = {}
    for label in range(1, count):
        idx = order[starts[label]:starts[label + 1]]
        if len(idx) < 20:
            continue
        rr, cc = np.divmod(idx[:: max(1, len(idx) // SAMPLE)], w)
        parent = int(np.bincount(parents[rr, cc]).argmax())
        if parent == 0:
            continue
        xyh = np.column_stack([frame.points_at(rr, cc)[:, :2], height[rr, cc]])
        regions.setdefault(parent, []).append(
            _Piece(label, xyh, float(np.percentile(xyh[:, 2], 95))))
    remap = np.arange(count, dtype=np.int32)
    touching = _neighbours(labels)
    for pieces in regions.values():
        if len(pieces) < 2:
            continue
        for piece in pieces:
            others = [p for p in pieces if p.label != piece.label]
            if piece.top > max(p.top for p in others) + rest:
                continue
            near = [p for p in others if (min(p.label, piece.label),
                                          max(p.label, piece.label)) in touching]
            holder = _enclosed_by(piece, near, reach)
            if holder is not None:
                remap[piece.label] = holder
    for _ in range(count):  # follow chains (an inside of an inside)
        followed = remap[remap]
        if np.array_equal(followed, remap):
            break
        remap = followed
    return remap[labels]


def _neighbours(labels: NDArray[np.int32]) -> set[tuple[int, int]]:
    """Pairs ``(a, b)``, a < b, of labels whose pixels touch (within two pixels)."""
    h, w = labels.shape
    base = int(labels.max(initial=0)) + 1
    keys = []
    for dr, dc in ((0, 1), (1, 0), (0, 2), (2, 0)):
        a, b = labels[:h - dr, :w - dc], labels[dr:, dc:]
        sel = (a > 0) & (b > 0) & (a != b)
        if sel.any():
            lo, hi = np.minimum(a[sel], b[sel]), np.maximum(a[sel], b[sel])
            keys.append(lo.astype(np.int64) * base + hi)
    if not keys:
        return set()
    lo, hi = np.divmod(np.unique(np.concatenate(keys)), base)
    return set(zip(lo.tolist(), hi.tolist(), strict=True))


def _enclosed_by(piece: _Piece, candidates: list[_Piece], reach: float) -> int | None:
    """The label of the candidate (a piece touching ``piece``) that, with ``piece`` itself,
    encloses the most of ``piece``'s points, or None when none encloses enough of them
    (``ENCLOSED_SHARE``): the container's walls must do it, not what stands around."""
    best, best_share = None, ENCLOSED_SHARE
    for other in candidates:
        share = _enclosed_share(piece, other, reach)
        if share >= best_share:
            best, best_share = other.label, share
    return best


def _enclosed_share(piece: _Piece, other: _Piece, reach: float) -> float:
    """The share of ``piece``'s points that higher points of ``piece`` and ``other`` (within
    ``reach``) surround in at least ``ENCLOSED_AXES`` of four directions, both ways, with
    ``other`` among them."""
    pts = piece.xyh
    around = np.concatenate([piece.xyh, other.xyh])
    theirs = np.concatenate([np.zeros(len(piece.xyh), bool), np.ones(len(other.xyh), bool)])
    dx = around[None, :, 0] - pts[:, None, 0]
    dy = around[None, :, 1] - pts[:, None, 1]
    dist = np.sqrt(dx * dx + dy * dy)
    higher = (around[None, :, 2] > pts[:, None, 2]) & (dist <= reach) & (dist > 1e-9)
    if not np.any(higher & theirs[None, :]):
        return 0.0
    sector = (np.floor((np.arctan2(dy, dx) + np.pi) / (np.pi / 4))
              .astype(np.int64) % 8)
    has = np.zeros((len(pts), 8), dtype=bool)
    for k in range(8):
        has[:, k] = np.any(higher & (sector == k), axis=1)
    axes = sum((has[:, k] & has[:, k + 4]).astype(np.int64) for k in range(4))
    return float(np.mean(axes >= ENCLOSED_AXES))
