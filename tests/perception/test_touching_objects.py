"""Real-frame segmentation (issue 26): stacked and touching objects told apart by how their
surfaces meet, a container's inside kept with it, the work area taken from the table seen, the
table chosen above a floor, specks a sensor cannot resolve dropped. Scenes are ray-cast
analytically (``raycast``), so what each frame holds is known exactly."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from semmem.perception.frame import PoseSource
from semmem.perception.io import with_fitted_pose
from semmem.perception.pipeline import Perceiver
from semmem.perception.segmentation import SegmentationConfig, segment

from .raycast import Box, render

BIG = Box((0.40, -0.10, 0.0), (0.56, 0.10, 0.08), (200, 60, 40))
SMALL_ON_BIG = Box((0.44, -0.05, 0.08), (0.52, 0.05, 0.14), (40, 60, 200))
TALLER_BESIDE = Box((0.40, 0.10, 0.0), (0.50, 0.18, 0.16), (40, 160, 60))


def _segments(frame, **changes):  # type: ignore[no-untyped-def]
    config = replace(SegmentationConfig(), **changes)
    return segment(frame, config, np.random.default_rng(0))[1]


def _heights(clusters) -> list[float]:  # type: ignore[no-untyped-def]
    return sorted(round(float(np.percentile(c.heights + c.support_height, 98)), 2)
                  for c in clusters)


@pytest.mark.parametrize("noise", [0.0, 0.001])
def test_a_box_stacked_on_a_box_is_two_objects(noise: float) -> None:
    frame = render([BIG, SMALL_ON_BIG], noise=noise)
    clusters = _segments(frame)
    assert len(clusters) == 2, _heights(clusters)
    assert _heights(clusters) == pytest.approx([0.08, 0.14], abs=0.01)


@pytest.mark.parametrize("noise", [0.0, 0.001, 0.002])
def test_three_boxes_stacked_are_three_objects(noise: float) -> None:
    """Each box shows only a thin strip of its top: no support level holds a fifth of the
    region, so support surfaces alone see one object (as before this split)."""
    boxes = [Box((0.40, -0.10, 0.0), (0.56, 0.10, 0.06)),
             Box((0.41, -0.09, 0.06), (0.55, 0.085, 0.11)),
             Box((0.42, -0.08, 0.11), (0.54, 0.07, 0.17))]
    frame = render(boxes, noise=noise)
    assert len(_segments(frame, patches=None)) == 1
    heights = _heights(_segments(frame))
    assert sorted(set(heights)) == pytest.approx([0.06, 0.11, 0.17], abs=0.01)
    assert len(heights) <= 4  # the lowest box may show as two strips


def test_a_box_against_a_taller_box_is_two_objects() -> None:
    clusters = _segments(render([BIG, TALLER_BESIDE], noise=0.001))
    assert len(clusters) == 2
    assert _heights(clusters) == pytest.approx([0.08, 0.16], abs=0.01)


@pytest.mark.parametrize("box", [BIG, TALLER_BESIDE, Box((0.45, -0.02, 0.0),
                                                         (0.49, 0.02, 0.25))])
def test_one_box_stays_one_object(box: Box) -> None:
    clusters = _segments(render([box], noise=0.001))
    assert len(clusters) == 1


@pytest.mark.xfail(strict=True, reason="known limit (issue 26): a thin-walled open box's far "
                   "wall meets its floor in a concave fold and is enclosed by neither the floor "
                   "nor the near walls alone; looking again with the pieces joined fixed this "
                   "but merged more touching objects on the development frames")
def test_an_open_box_is_one_object_with_its_inside() -> None:
    """A container: four walls and a floor meet concavely inside, and stay one object."""
    x0, x1, y0, y1, h, t = 0.40, 0.56, -0.08, 0.08, 0.07, 0.008
    walls = [Box((x0, y0, 0.0), (x1, y0 + t, h)), Box((x0, y1 - t, 0.0), (x1, y1, h)),
             Box((x0, y0, 0.0), (x0 + t, y1, h)), Box((x1 - t, y0, 0.0), (x1, y1, h)),
             Box((x0, y0, 0.0), (x1, y1, 0.01))]
    clusters = _segments(render(walls, noise=0.001))
    assert len(clusters) == 1


def test_a_tall_box_at_the_table_edge_keeps_its_top() -> None:
    """The old work area kept pixels whose ray met the table inside a fixed rectangle: an
    obliquely seen tall box lost its top. The table seen is the work area now."""
    tall = Box((0.62, 0.20, 0.0), (0.70, 0.28, 0.26))
    frame = render([tall], eye=(0.0, -0.3, 0.7), target=(0.6, 0.2, 0.0),
                   table=(0.2, 0.75, -0.3, 0.35))
    clusters = _segments(frame)
    assert len(clusters) == 1
    assert _heights(clusters) == pytest.approx([0.26], abs=0.01)


def test_what_lies_beside_the_table_is_not_perceived() -> None:
    beside = Box((0.85, -0.05, -0.72), (0.95, 0.05, 0.2))  # on the floor, past the table
    frame = render([BIG, beside], table=(0.2, 0.75, -0.3, 0.3), floor=-0.72)
    clusters = _segments(frame)
    assert _heights(clusters) == pytest.approx([0.08], abs=0.01)


def test_a_fitted_pose_takes_the_table_above_a_floor() -> None:
    """A camera that sees more floor than table: the table is the plane objects stand on."""
    frame = render([BIG], eye=(0.0, 0.0, 0.9), target=(0.5, 0.0, 0.0),
                   table=(0.3, 0.7, -0.2, 0.2), floor=-0.72)
    fitted = with_fitted_pose(replace(frame, camera_to_base=np.eye(4),
                                      pose_source=PoseSource.FITTED))
    assert fitted.camera_position[2] == pytest.approx(0.9, abs=0.02)  # not 1.62 above the floor
    clusters = _segments(fitted)
    assert _heights(clusters) == pytest.approx([0.08], abs=0.01)


def test_a_speck_the_sensor_cannot_resolve_is_not_an_object() -> None:
    speck = Box((0.45, 0.0, 0.0), (0.453, 0.003, 0.02))  # 3 mm across: 2-3 pixels at 0.9 m
    part = Box((0.50, 0.0, 0.0), (0.53, 0.03, 0.02))
    clusters = _segments(render([speck, part], noise=0.0005))
    assert len(clusters) == 1


def test_the_cell_camera_keeps_its_rectangle_and_no_split(perceiver: Perceiver) -> None:
    """The simulated cell's frames are perceived as before: its work area is the rectangle
    (the output bin lies outside), its containers are found by their support surfaces."""
    frame = render([BIG, SMALL_ON_BIG], eye=(0.42, 0.0, 0.62), target=(0.42, 0.0, 0.0),
                   pose_source=PoseSource.CELL)
    cell = _segments(frame, cell_max_height=0.3)
    real = _segments(replace(frame, pose_source=PoseSource.GIVEN))
    assert len(real) == 2
    assert len(cell) >= 1  # the cell's own rules: support surfaces, no concave split
