"""Spatial relations on shallow and deep containers: on and in a tray, in a box, on its lid
(semmem.grounding.geometry)."""

from __future__ import annotations

import pytest

from semmem.grounding.geometry import holds
from semmem.records import SceneObject

TRAY = SceneObject("tray_1", "Tray", (0.45, 0.10, 0.010), dimensions=(0.16, 0.11, 0.02))
BOX = SceneObject("box_1", "Box", (0.45, -0.15, 0.030), dimensions=(0.12, 0.10, 0.06))


def _clip(x: float, y: float, z: float) -> SceneObject:
    return SceneObject("clip_1", "Clip", (x, y, z), dimensions=(0.03, 0.01, 0.008))


def test_a_part_on_a_trays_floor_is_on_and_in_the_tray() -> None:
    clip = _clip(0.45, 0.10, 0.003 + 0.004)  # resting on the 3 mm floor
    assert holds("on", clip, TRAY)
    assert holds("in", clip, TRAY)


def test_a_part_on_a_deep_boxs_floor_is_in_it_not_on_it() -> None:
    clip = _clip(0.45, -0.15, 0.003 + 0.004)
    assert holds("in", clip, BOX)
    assert not holds("on", clip, BOX)


def test_a_part_on_a_boxs_lid_is_on_it_not_in_it() -> None:
    clip = _clip(0.45, -0.15, 0.06 + 0.004)
    assert holds("on", clip, BOX)
    assert not holds("in", clip, BOX)


@pytest.mark.parametrize("x", [0.35, 0.56])
def test_a_part_beside_the_tray_is_not_on_it(x: float) -> None:
    assert not holds("on", _clip(x, 0.10, 0.004), TRAY)


def test_a_part_hovering_above_the_tray_is_not_on_it() -> None:
    assert not holds("on", _clip(0.45, 0.10, 0.05), TRAY)
