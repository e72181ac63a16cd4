"""What ``semmem perceive`` tells about a frame: the pose used, the table, the noise.

``frame_summary`` is the ``frame`` object of ``semmem perceive --json`` (docs/interfaces.md) and
``diagnostics`` its lines for standard error.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from semmem.perception.frame import PoseSource, RGBDFrame
from semmem.perception.segmentation import TablePlane


def frame_summary(frame: RGBDFrame, plane: TablePlane, source: str) -> dict[str, Any]:
    """The frame's geometry as a JSON-ready mapping.

    Args:
        frame: the frame as perceived (its pose).
        plane: the table plane found in it.
        source: where the frame came from (``sim`` or a file name).
    """
    pose = np.asarray(frame.camera_to_base, dtype=np.float64)
    height = float(plane.height(pose[:3, 3][None, :])[0])
    axis = pose[:3, 2]
    tilt = math.degrees(math.acos(float(np.clip(-(axis @ plane.normal), -1.0, 1.0))))
    return {
        "source": source,
        "pose_source": str(frame.pose_source),
        "camera_to_base": [[round(float(v), 6) for v in row] for row in pose],
        "camera_height": round(height, 4),
        "camera_tilt_deg": round(tilt, 2),
        "width": frame.intrinsics.width,
        "height": frame.intrinsics.height,
        "has_color": frame.has_color,
        "table": {
            "normal": [round(float(v), 6) for v in plane.normal],
            "offset": round(float(plane.offset), 6),
            "noise_mm": round(1000 * plane.residual, 3),
            "depth_step_mm": round(1000 * plane.depth_step, 3),
        },
    }


def diagnostics(summary: dict[str, Any]) -> list[str]:
    """Lines for standard error: the pose when it was fitted, the colour when there is none."""
    lines = []
    if summary["pose_source"] == str(PoseSource.FITTED):
        lines.append(
            f"camera pose fitted to the support plane (no camera_to_base given): camera "
            f"{summary['camera_height']:.3f} m above the table, tilted "
            f"{summary['camera_tilt_deg']:.1f} deg from straight down; positions are in "
            "that table frame (x along the image's up direction, the optical axis at "
            "x = 0.42, y = 0)")
    if not summary["has_color"]:
        lines.append("the frame has no colour: every object's colour is unknown")
    return lines
