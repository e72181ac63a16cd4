"""An RGB-D frame's JSON file whose numbers are not numbers, or not a camera's (found by issue
29's fuzz campaign: a depth_scale of "x" or [], a camera_to_base of texts ended in a
traceback; a principal point at 1e308 pixels hung the table fit): every value is checked and
refused as bad input naming the key and what is expected."""

from __future__ import annotations

import json
import shutil
from pathlib import Path
from typing import Any

import pytest

from semmem.errors import BadInputError
from semmem.perception.sources import frame_from_files

REAL = Path(__file__).resolve().parents[1] / "data" / "real"


def _frame(tmp_path: Path, **changes: Any) -> Path:
    for suffix in ("_color.png", "_depth.png", "_labels.png"):
        shutil.copy(REAL / f"mosd_learn36{suffix}", tmp_path / f"mosd_learn36{suffix}")
    meta = json.loads((REAL / "mosd_learn36.json").read_text())
    meta.update(changes)
    path = tmp_path / "mosd_learn36.json"
    path.write_text(json.dumps(meta))
    return path


@pytest.mark.parametrize(("key", "value", "expected"), [
    ("depth_scale", "x", "depth_scale in .* is \"x\"; expected metres per depth unit"),
    ("depth_scale", [], "depth_scale in .* is \\[\\]; expected metres"),
    ("depth_scale", None, "depth_scale in .* is null"),
    ("depth_scale", -0.001, "depth_scale in .* is -0.001; expected metres per depth unit, "
                            "above 0"),
    ("depth_scale", True, "depth_scale in .* is true"),
    ("fx", float("nan"), "fx in .* is NaN; expected a focal length"),
    ("fy", 0, "fy in .* is 0; expected a focal length of 1 to 1,000,000 pixels"),
    ("fx", 1e-12, "fx in .* is 1e-12; expected a focal length"),
    # the campaign's hang: a principal point far off the image, the points it gives
    # beyond 1e300 m, and LAPACK's SVD of them never ended
    ("cx", 1e308, "cx in .* is 1e\\+308; expected a pixel coordinate within the image "
                  "\\(0 to 640\\)"),
    ("cy", -1, "cy in .* is -1; expected a pixel coordinate within the image \\(0 to 480\\)"),
    ("cx", "320", "cx in .* is \"320\"; expected a pixel coordinate"),
    ("width", 640.5, "width in .* is 640.5; expected a whole number of pixels"),
    ("height", True, "height in .* is true"),
    ("camera_to_base", [["x"] * 4] * 4, "camera_to_base as a 4 x 4 matrix of numbers"),
    ("camera_to_base", [[1, 0], [0, 1, 0]], "camera_to_base as a 4 x 4 matrix of numbers"),
    ("camera_to_base", [[1e999] * 4] * 4, "4 x 4 matrix of finite numbers"),
])
def test_a_frame_files_values_are_checked(tmp_path: Path, camera: Any, key: str, value: Any,
                                          expected: str) -> None:
    path = _frame(tmp_path, **{key: value})
    with pytest.raises(BadInputError, match=expected):
        frame_from_files([path], camera)


def test_the_frame_as_it_is_reads(tmp_path: Path, camera: Any) -> None:
    assert frame_from_files([_frame(tmp_path)], camera).frame.depth.shape == (480, 640)


def test_a_plane_is_not_fitted_to_points_no_svd_ends_on() -> None:
    import numpy as np

    from semmem.perception.plane import fit_plane

    points = np.random.default_rng(1).normal(size=(50, 3))
    points[:, 0] *= 1e300
    with pytest.raises(BadInputError, match="not finite or farther"):
        fit_plane(points, 0.01, np.random.default_rng(2))
