"""Scoring perception on labelled real frames (``bench/bench_perception.py --real``, tests).

A labelled frame carries a per-pixel label image in the mOSD convention (the PCL data
repository's ``segmentation/mOSD``, from the Object Segmentation Database of Richtsfeld et al.):
0 no measurement, 1-9 the supporting table, 20-29 the first object, 30-39 the second, and so
on; within an object, each label is one geometrically disjoint segment (an object cut in two by
an occluder has two). ``labelled_objects`` gives both views: ``segments`` (each label >= 20 on
its own, what a model-free segmentation can be asked to find) and ``objects`` (labels divided
by ten). A labelled object is found when a detection's centre lies within
``max(2 cm, half its shorter side)`` of the centre of the object's seen points (one detection
per object). Nothing in a labelled data set of real objects is one of the cell's parts, so a
detection given any type is a false part.

With the detections' pixels (``DetectionPixels``), two more counts come from the label image
itself: a detection holding at least ``MERGE_SHARE`` of the pixels of two or more labelled
objects has merged them (each object beyond the first counts as merged), and a detection of
which less than half the pixels lie on any labelled object stands on no labelled object (a
phantom, or a piece of the table).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from semmem.perception.deps import require
from semmem.perception.frame import RGBDFrame
from semmem.perception.segmentation import TablePlane
from semmem.records import PerceivedObject

FIRST_OBJECT_LABEL = 20
FOUND_DISTANCE = 0.02
MERGE_SHARE = 0.3
"""Share of a labelled object's pixels a detection must hold to count as covering it."""
ON_OBJECT_SHARE = 0.5
"""Share of a detection's pixels that must lie on labelled objects for it to stand on one."""

DetectionPixels = tuple[NDArray[np.intp], NDArray[np.intp]]
"""The image rows and columns of one detection's pixels."""


@dataclass(frozen=True)
class LabelledObject:
    """One labelled object (or segment) as seen in a frame.

    Attributes:
        label: its label (a segment's) or label // 10 (an object's).
        pixels: how many pixels it has.
        centre: centre x, y of its seen points' minimum-area rectangle, base frame.
        long_side: the rectangle's longer side, metres.
        short_side: its shorter side, metres.
        height: its highest point above the table, metres.
    """

    label: int
    pixels: int
    centre: tuple[float, float]
    long_side: float
    short_side: float
    height: float

    @property
    def found_radius(self) -> float:
        """How near a detection's centre must be: max(2 cm, half the shorter side)."""
        return max(FOUND_DISTANCE, 0.5 * self.short_side)


def labelled_objects(frame: RGBDFrame, labels: NDArray[np.int64], plane: TablePlane, *,
                     merge_segments: bool, min_pixels: int = 50) -> list[LabelledObject]:
    """The labelled objects of a frame, measured in its base frame.

    Args:
        frame: the frame (its pose puts the table at the plane).
        labels: ``(H, W)`` mOSD labels.
        plane: the frame's table plane (heights are measured from it).
        merge_segments: True for objects (label // 10), False for segments.
        min_pixels: objects with fewer valid pixels are left out (a sliver at an edge).
    """
    cv2 = require("cv2")

    valid = frame.valid_mask() & (labels >= FIRST_OBJECT_LABEL)
    keys = np.where(valid, labels // 10 if merge_segments else labels, 0)
    out = []
    for key in np.unique(keys[valid]):
        rows, cols = np.nonzero(keys == key)
        if len(rows) < min_pixels:
            continue
        pts = frame.points_at(rows, cols)
        (cx, cy), (w, h), _ = cv2.minAreaRect(np.ascontiguousarray(pts[:, :2], np.float32))
        out.append(LabelledObject(label=int(key), pixels=len(rows), centre=(float(cx), float(cy)),
                                  long_side=float(max(w, h)), short_side=float(min(w, h)),
                                  height=float(np.max(plane.height(pts)))))
    return out


@dataclass(frozen=True)
class FrameScore:
    """How one frame's detections compare with its labels.

    Attributes:
        objects: labelled objects.
        found: of those, found by a detection.
        detections: detections.
        false_parts: detections given a type (nothing labelled is a part of the cell).
        size_errors: ``(long, short, height)`` absolute errors of each found object, metres.
        merged: labelled objects that share a detection with another labelled object (each
            object beyond the first under one detection); 0 when no pixels were given.
        off_object: detections with less than half their pixels on labelled objects; 0 when
            no pixels were given.
        extra: detections lying mostly on a labelled object that a larger detection lies
            mostly on already (a piece of an object cut off: the object seen twice).
    """

    objects: int
    found: int
    detections: int
    false_parts: int
    size_errors: tuple[tuple[float, float, float], ...]
    merged: int = 0
    off_object: int = 0
    extra: int = 0


def score_frame(truth: Sequence[LabelledObject],
                detections: Sequence[PerceivedObject], *,
                labels: NDArray[np.int64] | None = None,
                pixels: Sequence[DetectionPixels] | None = None,
                merge_segments: bool = True) -> FrameScore:
    """Pair detections with labelled objects (Hungarian assignment on centre distance, each
    pair within the object's ``found_radius``) and count what was found and what was typed.

    Args:
        truth: the labelled objects (``labelled_objects``).
        detections: the records perceived.
        labels: the frame's label image, to count merges and detections off every object.
        pixels: each detection's pixels, in the order of ``detections``.
        merge_segments: whether ``truth`` holds objects (label // 10) or segments.
    """
    linear_sum_assignment = require("scipy.optimize").linear_sum_assignment

    errors = []
    found = 0
    if truth and detections:
        a = np.array([t.centre for t in truth])
        b = np.array([d.position[:2] for d in detections])
        dist = np.linalg.norm(a[:, None, :] - b[None, :, :], axis=2)
        radius = np.array([t.found_radius for t in truth])[:, None]
        cost = np.where(dist <= radius, dist, 1e3)
        for r, c in zip(*linear_sum_assignment(cost), strict=True):
            if dist[r, c] > radius[r, 0]:
                continue
            found += 1
            dims = detections[c].dimensions or (0.0, 0.0, 0.0)
            seen_long, seen_short = max(dims[0], dims[1]), min(dims[0], dims[1])
            t = truth[r]
            errors.append((abs(seen_long - t.long_side), abs(seen_short - t.short_side),
                           abs(dims[2] - t.height)))
    typed = sum(1 for d in detections if d.type is not None)
    merged = off_object = extra = 0
    if labels is not None and pixels is not None:
        merged, off_object, extra = _overlaps(truth, labels, pixels, merge_segments)
    return FrameScore(objects=len(truth), found=found, detections=len(detections),
                      false_parts=typed, size_errors=tuple(errors), merged=merged,
                      off_object=off_object, extra=extra)


def _overlaps(truth: Sequence[LabelledObject], labels: NDArray[np.int64],
              pixels: Sequence[DetectionPixels], merge_segments: bool) -> tuple[int, int, int]:
    """``(merged, off_object, extra)`` of ``FrameScore`` from the label image."""
    keys = np.where(labels >= FIRST_OBJECT_LABEL, labels // 10 if merge_segments else labels, 0)
    wanted = {t.label: t.pixels for t in truth}
    sizes = {int(k): int(n) for k, n in zip(*np.unique(keys, return_counts=True), strict=True)}
    merged = off_object = extra = 0
    claimed: set[int] = set()
    for rows, cols in sorted(pixels, key=lambda p: -len(p[0])):
        under = keys[rows, cols]
        if len(under) == 0 or np.mean(under > 0) < ON_OBJECT_SHARE:
            off_object += 1
            continue
        found, counts = np.unique(under[under > 0], return_counts=True)
        main = int(found[int(np.argmax(counts))])
        extra += int(main in claimed)
        claimed.add(main)
        covered = [int(k) for k, n in zip(found, counts, strict=True)
                   if int(k) in wanted and n >= MERGE_SHARE * sizes[int(k)]]
        merged += max(len(covered) - 1, 0)
    return merged, off_object, extra


BOX_COVER = 0.5
"""Share of a gold box's pixels a detection must hold to cover the object in it."""


@dataclass(frozen=True)
class GoldBox:
    """One object of a frame annotated by its image box.

    Attributes:
        box: ``(x0, y0, x1, y1)`` pixels, inclusive-exclusive.
        border: whether the image's edge cuts the object.
    """

    box: tuple[int, int, int, int]
    border: bool = False

    def contains(self, x: float, y: float) -> bool:
        """Whether the pixel position (column, row) lies in the box."""
        x0, y0, x1, y1 = self.box
        return x0 <= x < x1 and y0 <= y < y1

    @property
    def area(self) -> int:
        """Pixels in the box."""
        x0, y0, x1, y1 = self.box
        return max(x1 - x0, 0) * max(y1 - y0, 0)


def gold_boxes(entries: Sequence[object]) -> list[GoldBox]:
    """Gold boxes from a frame's JSON ``boxes`` list (objects with ``box`` and ``border``).

    Raises:
        BadInputError: an entry without a box of four numbers.
    """
    from semmem.errors import BadInputError

    out = []
    for entry in entries:
        box = entry.get("box") if isinstance(entry, dict) else None
        if not (isinstance(entry, dict) and isinstance(box, list) and len(box) == 4
                and all(isinstance(v, int | float) for v in box)):
            raise BadInputError(f"expected a gold box [x0, y0, x1, y1], got {entry!r}")
        x0, y0, x1, y1 = (int(v) for v in box)
        out.append(GoldBox(box=(x0, y0, x1, y1), border=bool(entry.get("border", False))))
    return out


def score_boxes(truth: Sequence[GoldBox], detections: Sequence[PerceivedObject],
                pixels: Sequence[DetectionPixels]) -> FrameScore:
    """Score detections against gold boxes, in the image.

    A box is found by a detection whose pixels' centroid lies in it (one detection per box,
    the nearest to the box's centre first); a detection covering at least ``BOX_COVER`` of two
    or more boxes has merged them; a detection whose centroid lies in no box stands on no
    labelled object; one whose centroid lies in a box a larger detection's centroid lies in
    already is extra. No size errors (a box has no metric extent).
    """
    linear_sum_assignment = require("scipy.optimize").linear_sum_assignment

    centroids = np.array([[float(np.mean(c)), float(np.mean(r))] if len(r) else [-1.0, -1.0]
                          for r, c in pixels]).reshape(-1, 2)
    found = 0
    if truth and detections:
        centres = np.array([[(b.box[0] + b.box[2]) / 2, (b.box[1] + b.box[3]) / 2]
                            for b in truth])
        inside = np.array([[b.contains(x, y) for x, y in centroids] for b in truth])
        dist = np.linalg.norm(centres[:, None, :] - centroids[None, :, :], axis=2)
        cost = np.where(inside, dist, 1e6)
        for r, c in zip(*linear_sum_assignment(cost), strict=True):
            found += int(inside[r, c])
    merged = off_object = extra = 0
    claimed: set[int] = set()
    order = sorted(range(len(pixels)), key=lambda i: -len(pixels[i][0]))
    for i in order:
        rows, cols = pixels[i]
        x, y = centroids[i]
        holding = [k for k, b in enumerate(truth) if b.contains(x, y)]
        if not holding:
            off_object += 1
        else:
            main = min(holding, key=lambda k: truth[k].area)
            extra += int(main in claimed)
            claimed.add(main)
        covered = 0
        for b in truth:
            x0, y0, x1, y1 = b.box
            held = int(np.sum((cols >= x0) & (cols < x1) & (rows >= y0) & (rows < y1)))
            covered += int(b.area > 0 and held >= BOX_COVER * b.area)
        merged += max(covered - 1, 0)
    typed = sum(1 for d in detections if d.type is not None)
    return FrameScore(objects=len(truth), found=found, detections=len(detections),
                      false_parts=typed, size_errors=(), merged=merged,
                      off_object=off_object, extra=extra)
