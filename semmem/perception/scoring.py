"""Scoring perception against ground truth (for the benchmark and the tests only).

Perceived records are paired with true records by position (Hungarian assignment on x-y
distance, pairs farther apart than ``max_distance`` are not paired). Orientation errors are
taken modulo each type's symmetry about the table normal.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from semmem.perception.deps import require
from semmem.perception.pose import yaw_error
from semmem.records import PerceivedObject

TYPE_SYMMETRY = {"Nut": 6, "Washer": 0, "Screw": 1, "Bolt": 1, "Clip": 1, "Box": 2, "Tray": 2,
                 "Bin": 4}
"""n-fold symmetry about z of each type's model (0 = full), as ``templates.model_symmetry``."""


@dataclass
class Pairing:
    """One true object and what perception made of it (or None when it was missed)."""

    truth: PerceivedObject
    perceived: PerceivedObject | None


@dataclass
class Tally:
    """Counts and errors of one true type (``unknown`` for unknown solids).

    Attributes:
        count: true objects.
        missed: of those, not paired with any perceived record.
        type_ok: paired and typed right (for unknown solids: flagged as unknown).
        colour_ok: paired and coloured right.
        position_mm: position errors of the rightly typed, millimetres.
        yaw_deg: yaw errors of the rightly typed, degrees, modulo symmetry.
    """

    count: int = 0
    missed: int = 0
    type_ok: int = 0
    colour_ok: int = 0
    position_mm: list[float] = field(default_factory=list)
    yaw_deg: list[float] = field(default_factory=list)


def pair(truth: Sequence[PerceivedObject], perceived: Sequence[PerceivedObject],
         max_distance: float = 0.02) -> tuple[list[Pairing], list[PerceivedObject]]:
    """Pair perceived records with true ones by x-y position.

    Returns:
        The pairing of every true record, and the perceived records left over (false
        detections).
    """
    linear_sum_assignment = require("scipy.optimize").linear_sum_assignment

    if not truth or not perceived:
        return [Pairing(t, None) for t in truth], list(perceived)
    a = np.array([t.position[:2] for t in truth])
    b = np.array([p.position[:2] for p in perceived])
    cost = np.linalg.norm(a[:, None, :] - b[None, :, :], axis=2)
    rows, cols = linear_sum_assignment(cost)
    found: dict[int, int] = {int(r): int(c) for r, c in zip(rows, cols, strict=True)
                             if cost[r, c] <= max_distance}
    pairs = [Pairing(t, perceived[found[i]] if i in found else None)
             for i, t in enumerate(truth)]
    used = set(found.values())
    return pairs, [p for j, p in enumerate(perceived) if j not in used]


def is_unknown(record: PerceivedObject) -> bool:
    """Whether a record is of an unrecognised object."""
    return record.type in (None, "NewObject", "unknown")


def tally(pairs: Sequence[Pairing], tallies: dict[str, Tally]) -> None:
    """Add pairings to per-type tallies (keyed by true type, ``unknown`` for solids)."""
    for pairing in pairs:
        t, p = pairing.truth, pairing.perceived
        key = "unknown" if is_unknown(t) else str(t.type)
        row = tallies.setdefault(key, Tally())
        row.count += 1
        if p is None:
            row.missed += 1
            continue
        if p.color == t.color:
            row.colour_ok += 1
        if key == "unknown":
            row.type_ok += int(is_unknown(p))
            continue
        if p.type != t.type:
            continue
        row.type_ok += 1
        row.position_mm.append(1000.0 * math.dist(p.position, t.position))
        row.yaw_deg.append(math.degrees(
            yaw_error(p.orientation[2], t.orientation[2], TYPE_SYMMETRY.get(key, 1))))
