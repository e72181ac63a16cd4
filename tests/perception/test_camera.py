"""The cell camera renders metric depth that back-projects onto the true geometry."""

from __future__ import annotations

import numpy as np
import pytest

from semmem.errors import BadInputError
from semmem.sim.camera import CellCamera


def _box(client: int, half: tuple[float, float, float], position: tuple[float, float, float],
         rgba: tuple[float, float, float, float]) -> int:
    import pybullet as p

    visual = p.createVisualShape(p.GEOM_BOX, halfExtents=list(half), rgbaColor=list(rgba),
                                 physicsClientId=client)
    return int(p.createMultiBody(0, -1, visual, basePosition=list(position),
                                 physicsClientId=client))


def test_rendered_depth_lands_on_the_table_and_on_a_box(client: int, camera: CellCamera) -> None:
    _box(client, (0.4, 0.4, 0.01), (0.42, 0.0, -0.01), (0.8, 0.7, 0.5, 1.0))  # table top z=0
    _box(client, (0.01, 0.005, 0.004), (0.35, 0.1, 0.004), (0.1, 0.6, 0.1, 1.0))
    frame = camera.render(client)
    assert frame.rgb.shape == (camera.height, camera.width, 3)
    points = frame.points_in_base()
    table = points[points[:, 2] < 0.001]
    assert np.abs(table[:, 2]).max() < 2e-4
    top = points[points[:, 2] > 0.0075]
    assert len(top) > 100
    assert np.allclose(top[:, :2].mean(axis=0), [0.35, 0.1], atol=5e-4)
    assert np.allclose(top[:, 2], 0.008, atol=2e-4)
    assert top[:, 0].max() - top[:, 0].min() == pytest.approx(0.02, abs=2e-3)


def test_the_camera_checks_its_parameters() -> None:
    with pytest.raises(BadInputError, match="field of view"):
        CellCamera(vertical_fov_deg=0.5)
    with pytest.raises(BadInputError, match="near < far"):
        CellCamera(near=1.0, far=0.5)


def test_intrinsics_follow_the_field_of_view() -> None:
    cam = CellCamera(width=320, height=240, vertical_fov_deg=60.0)
    k = cam.intrinsics()
    assert k.fy == pytest.approx(120.0 / np.tan(np.radians(30.0)))
    assert (k.cx, k.cy) == (159.5, 119.5)
