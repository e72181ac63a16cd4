"""The evidence a detection needs before it is given a part type.

The nearest template and the classifier always name *some* type; a type is kept only when the
frame can show that type at all and the detection agrees with it in the numbers that matter.
The templates are views of the part models from the cell camera (0.62 m above the table,
looking down, 0.9 mm per pixel, sub-millimetre noise), so a detection is typed only when:

- it is seen from within the templates' range of views (at most ``max_view_deg`` from
  straight down, as the cell camera sees its workspace);
- the sensor resolves the part: a pixel at the detection's distance spans at most
  ``max_pixel_size``, and the depth noise there is at most ``max_noise_share`` of the part's
  height (a 1.6 mm washer is not seen in 3 mm of noise);
- its measured footprint and height match the part's within the larger of an absolute,
  a relative, a two-pixel and a three-sigma tolerance;
- the fitted template explains its points (ICP score at most ``max_fit_score``, a pixel, the
  spacing of the template's points or a tenth of the part's shorter side, whichever is larger).

Anything else is an unrecognised object, with the reason in its label; an object that is not a
part is never given a part type on the strength of the nearest template alone.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from semmem.perception.descriptor import Description
from semmem.perception.frame import FloatArray
from semmem.perception.recognition import PoseEstimate
from semmem.perception.segmentation import Cluster, TablePlane


@dataclass(frozen=True)
class EvidenceConfig:
    """Thresholds of the evidence a part type needs.

    Attributes:
        max_view_deg: largest angle between the viewing ray and straight down, degrees.
        max_pixel_size: largest pixel footprint at the object's distance, metres.
        max_noise_share: largest depth noise as a share of the part's height.
        abs_tolerance: absolute tolerance of footprint sides and height, metres.
        rel_tolerance: relative tolerance of footprint sides and height.
        max_fit_score: largest ICP score (mean nearest-neighbour distance), metres.
    """

    max_view_deg: float = 35.0
    max_pixel_size: float = 0.0016
    max_noise_share: float = 0.25
    abs_tolerance: float = 0.002
    rel_tolerance: float = 0.2
    max_fit_score: float = 0.0015


def missing_evidence(config: EvidenceConfig, *, cluster: Cluster, description: Description,
                     plane: TablePlane, camera_position: FloatArray, focal: float,
                     expected: FloatArray, pose: PoseEstimate | None,
                     icp_points: int = 128) -> str | None:
    """Why a detection may not be given the type whose template features are ``expected``.

    Args:
        config: thresholds.
        cluster: the detection's pixels and points.
        description: its descriptor (measured footprint and height).
        plane: the table plane.
        camera_position: the camera centre, base frame.
        focal: the focal length, pixels.
        expected: ``(K, 3)`` template features ``[long, short, height]`` of every template of
            the type (its views from across the workspace).
        pose: the fitted pose, or None when fitting was not possible.
        icp_points: how many template points the pose was fitted with.

    Returns:
        None when the evidence is there, else the reason, for the record's label.
    """
    centre = cluster.points.mean(axis=0)
    ray = np.asarray(camera_position) - centre
    view = math.degrees(math.acos(float(np.clip(ray @ plane.normal / np.linalg.norm(ray),
                                                -1.0, 1.0))))
    if view > config.max_view_deg:
        return (f"seen {view:.0f} deg from straight down; the part templates cover "
                f"{config.max_view_deg:.0f} deg")
    pixel = float(np.linalg.norm(ray)) / max(focal, 1e-6)
    if pixel > config.max_pixel_size:
        return (f"{pixel * 1000:.1f} mm per pixel at its distance; parts need "
                f"{config.max_pixel_size * 1000:.1f} mm or finer")
    views = np.asarray(expected, dtype=np.float64).reshape(-1, 3)
    part_height = float(np.median(views[:, 2]))
    if cluster.noise > config.max_noise_share * part_height:
        return (f"depth noise {cluster.noise * 1000:.1f} mm at its distance is more than "
                f"{100 * config.max_noise_share:.0f} % of the part's height "
                f"{part_height * 1000:.1f} mm")
    measured = description.footprint.as_features()
    tol = np.maximum(config.rel_tolerance * views,
                     max(config.abs_tolerance, 2.0 * pixel, 3.0 * cluster.noise))
    excess = np.abs(measured[None, :] - views) / tol
    best = int(np.argmin(excess.max(axis=1)))
    if excess[best].max() > 1.0:
        worst = int(np.argmax(excess[best]))
        name = ("long side", "short side", "height")[worst]
        return (f"{name} {measured[worst] * 1000:.1f} mm where the part has "
                f"{views[best, worst] * 1000:.1f} mm")
    # the score is a mean distance to the template's ICP points (``icp_points`` of them), so
    # on a large part (a box, a tray) it cannot be smaller than their spacing
    spacing = math.sqrt(float(views[best, 0] * views[best, 1]) / max(icp_points, 1))
    allowed = max(config.max_fit_score, pixel, spacing, 0.1 * float(views[best, 1]))
    if pose is not None and pose.fit.score > allowed:
        return (f"the part's template fits its points only to {pose.fit.score * 1000:.1f} mm")
    return None
