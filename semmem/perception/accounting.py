"""What the camera did not see of a stated scene, and why.

A scene file (or the memory) says what should be on the table; perception says what the camera
sees. ``account`` pairs the two by position and gives every stated object that no detection
stands for a reason, from the frame alone (never the simulator's ground truth):

- ``out_of_view``: its footprint projects outside the image, or outside the perceived
  workspace, or is cut by the image's edge;
- ``occluded``: the camera sees a surface more than 1 cm nearer than its top over most of
  its footprint (an arm above it, a taller object in front of it);
- ``merged``: its footprint lies mostly in a detection that was paired with something else or
  is much larger (it touches another object and the two were seen as one);
- ``not_found``: the camera sees the table there: nothing stands where it is said to be.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass
from enum import StrEnum

import numpy as np

from semmem.perception.deps import require
from semmem.perception.frame import RGBDFrame
from semmem.records import PerceivedObject


class UnseenReason(StrEnum):
    """Why a stated object has no detection."""

    OUT_OF_VIEW = "out_of_view"
    OCCLUDED = "occluded"
    MERGED = "merged"
    NOT_FOUND = "not_found"


@dataclass(frozen=True)
class Unseen:
    """A stated object the camera did not see.

    Attributes:
        index: its position in the stated list.
        record: the stated record.
        reason: why.
        detail: the reason in words, for people.
    """

    index: int
    record: PerceivedObject
    reason: UnseenReason
    detail: str

    def to_json(self) -> dict[str, object]:
        """The JSON form (docs/interfaces.md, ``perceive --json``)."""
        return {"index": self.index, "type": self.record.type, "color": self.record.color,
                "position": list(self.record.position), "reason": str(self.reason),
                "detail": self.detail}

    def describe(self, name: str | None = None) -> str:
        """One line: what was not seen, where, and why."""
        x, y, _ = self.record.position
        what = name or f"{self.record.color or ''} {self.record.type or 'object'}".strip()
        return f"{what} at ({x:.3f}, {y:.3f}) not seen: {self.reason} ({self.detail})"


def pair_stated(stated: Sequence[PerceivedObject],
                seen: Sequence[PerceivedObject]) -> dict[int, int]:
    """Stated index -> seen index, one to one, each pair within max(2 cm, half the stated
    object's shorter side) in x-y."""
    linear_sum_assignment = require("scipy.optimize").linear_sum_assignment

    if not stated or not seen:
        return {}
    a = np.array([s.position[:2] for s in stated])
    b = np.array([d.position[:2] for d in seen])
    dist = np.linalg.norm(a[:, None, :] - b[None, :, :], axis=2)
    radius = np.array([_radius(s) for s in stated])[:, None]
    cost = np.where(dist <= radius, dist, 1e3)
    rows, cols = linear_sum_assignment(cost)
    return {int(r): int(c) for r, c in zip(rows, cols, strict=True) if dist[r, c] <= radius[r, 0]}


def _radius(record: PerceivedObject) -> float:
    dims = record.dimensions or (0.02, 0.02, 0.02)
    return max(0.02, 0.5 * min(dims[0], dims[1]))


def account(stated: Sequence[PerceivedObject], seen: Sequence[PerceivedObject],
            clusters: Sequence[tuple[np.ndarray, np.ndarray]], frame: RGBDFrame,
            workspace: np.ndarray | None = None) -> list[Unseen]:
    """The stated objects no detection stands for, each with its reason.

    Args:
        stated: what should be there (a scene file's records), base frame.
        seen: the detections' records.
        clusters: each detection's ``(rows, cols)`` pixels, in the order of ``seen``.
        frame: the frame they were seen in.
        workspace: the pixels of the perceived workspace, or None for the whole image.

    Returns:
        One ``Unseen`` per stated object without a detection, in the stated order.
    """
    paired = pair_stated(stated, seen)
    taken = set(paired.values())
    owner = np.full(frame.depth.shape, -1, dtype=np.int32)
    for k, (rows, cols) in enumerate(clusters):
        owner[rows, cols] = k
    out = []
    for i, record in enumerate(stated):
        if i in paired:
            continue
        reason, detail = _reason(record, seen, taken, owner, frame, workspace)
        out.append(Unseen(index=i, record=record, reason=reason, detail=detail))
    return out


def _reason(record: PerceivedObject, seen: Sequence[PerceivedObject], taken: set[int],
            owner: np.ndarray, frame: RGBDFrame,
            workspace: np.ndarray | None) -> tuple[UnseenReason, str]:
    h, w = owner.shape
    top_face = _footprint_points(record)
    pix = frame.project(top_face)
    cols, rows = pix[:, 0], pix[:, 1]
    inside = (cols >= 0) & (cols <= w - 1) & (rows >= 0) & (rows <= h - 1)
    if not inside.any():
        return UnseenReason.OUT_OF_VIEW, "outside the camera's image"
    if not inside.all():
        return UnseenReason.OUT_OF_VIEW, "cut by the edge of the camera's image"
    r = np.round(rows).astype(np.intp)
    c = np.round(cols).astype(np.intp)
    if workspace is not None and not workspace[r, c].mean() > 0.5:
        return UnseenReason.OUT_OF_VIEW, "outside the table area perceived"
    ok = frame.valid_mask()[r, c]
    if not ok.any():
        return UnseenReason.OCCLUDED, "the camera measures no depth there"
    cam = frame.camera_position
    seen_dist = np.linalg.norm(frame.points_at(r[ok], c[ok]) - cam, axis=1)
    want_dist = np.linalg.norm(top_face[ok] - cam, axis=1)
    if np.mean(seen_dist < want_dist - 0.01) > 0.5:
        return UnseenReason.OCCLUDED, "something nearer the camera covers it"
    owners = owner[r, c]
    covered = owners[owners >= 0]
    if len(covered) >= 0.5 * len(owners):
        k = int(np.bincount(covered).argmax())
        other = seen[k]
        what = other.type or "unrecognised object"
        return UnseenReason.MERGED, (
            f"seen as one with the {what} at ({other.position[0]:.3f}, {other.position[1]:.3f})"
            + ("" if k in taken else ", which stands for neither alone"))
    return UnseenReason.NOT_FOUND, "the camera sees the table where it should stand"


def _footprint_points(record: PerceivedObject) -> np.ndarray:
    """A 9 x 9 grid of points on a record's top face, base frame."""
    dims = record.dimensions or (0.02, 0.02, 0.02)
    x, y, z = record.position
    yaw = record.orientation[2]
    c, s = math.cos(yaw), math.sin(yaw)
    u = np.linspace(-dims[0] / 2, dims[0] / 2, 9)
    v = np.linspace(-dims[1] / 2, dims[1] / 2, 9)
    uu, vv = np.meshgrid(u, v)
    return np.column_stack([x + c * uu.ravel() - s * vv.ravel(),
                            y + s * uu.ravel() + c * vv.ravel(),
                            np.full(uu.size, z + dims[2] / 2)])
