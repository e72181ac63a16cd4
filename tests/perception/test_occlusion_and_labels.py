"""An object cut in two by something nearer is joined back into one candidate (``occlusion``),
two objects behind one occluder are not, and the pixels of a label image are grouped by label
exactly as a full stable sort would (``edges.pixels_by_label``)."""

from __future__ import annotations

import numpy as np
import pytest

from semmem.perception.edges import pixels_by_label
from semmem.perception.segmentation import SegmentationConfig, segment

from .raycast import Box, render

POLE = Box((0.40, -0.015, 0.0), (0.43, 0.015, 0.30), (200, 60, 40))
"""A tall narrow post nearer the camera than the boxes behind it, cutting them in the image."""


def _clusters(boxes: list[Box], noise: float):  # type: ignore[no-untyped-def]
    frame = render(boxes, noise=noise)
    return segment(frame, SegmentationConfig(), np.random.default_rng(0))[1]


@pytest.mark.parametrize("noise", [0.0, 0.001])
def test_a_box_cut_in_two_by_a_nearer_post_is_one_candidate(noise: float) -> None:
    behind = Box((0.55, -0.12, 0.0), (0.63, 0.12, 0.05), (40, 60, 200))
    clusters = _clusters([behind, POLE], noise)
    assert len(clusters) == 2
    post = min(clusters, key=lambda c: int(c.cols.max() - c.cols.min()))
    box = max(clusters, key=lambda c: int(c.cols.max() - c.cols.min()))
    assert float(np.percentile(post.heights, 98)) == pytest.approx(0.30, abs=0.01)
    assert float(np.percentile(box.heights, 98)) == pytest.approx(0.05, abs=0.01)
    # the box's pixels lie on both sides of the post's
    assert box.cols.min() < post.cols.min() and box.cols.max() > post.cols.max()


@pytest.mark.parametrize("noise", [0.0, 0.001])
def test_two_boxes_of_different_heights_behind_one_post_stay_two(noise: float) -> None:
    left = Box((0.55, -0.12, 0.0), (0.63, -0.005, 0.05), (40, 60, 200))
    right = Box((0.55, 0.005, 0.0), (0.63, 0.12, 0.10), (40, 60, 200))
    clusters = _clusters([left, right, POLE], noise)
    tops = sorted(round(float(np.percentile(c.heights, 98)), 2) for c in clusters)
    assert tops == pytest.approx([0.05, 0.10, 0.30], abs=0.01)


@pytest.mark.parametrize("count", [5, 300, 70_000])
def test_pixels_are_grouped_by_label_in_image_order(count: int) -> None:
    rng = np.random.default_rng(count)
    labels = rng.integers(0, count, size=(120, 700)).astype(np.int32)
    labels[:10] = 0  # rows without labels
    order, starts = pixels_by_label(labels, count)
    flat = labels.ravel()
    assert starts[1] - starts[0] == 0  # label 0 (none) has no pixels
    for k in rng.choice(np.arange(1, count), size=min(count - 1, 50), replace=False):
        np.testing.assert_array_equal(order[starts[k]:starts[k + 1]], np.flatnonzero(flat == k))
    assert len(order) == int((flat > 0).sum())
