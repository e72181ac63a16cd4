"""Frames from files: RGB-D files, organised clouds (camera coordinates) and base-frame clouds.

``frame_from_files`` is what ``semmem perceive FILES`` and ``semmem perception convert`` read
through, so that both accept the same inputs and refuse the same wrong ones (units, poses).
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from semmem.errors import BadInputError
from semmem.perception.clouds import frame_from_organised, read_cloud
from semmem.perception.frame import FloatArray, PoseSource, RGBDFrame
from semmem.perception.io import (
    POINT_CLOUD_SUFFIXES,
    check_depth_range,
    frame_from_points,
    read_rgbd,
    with_fitted_pose,
    with_pose,
)

if TYPE_CHECKING:
    from semmem.perception.organise import Organised
    from semmem.sim.camera import CellCamera

UNITS = {"m": 1.0, "cm": 0.01, "mm": 0.001}
"""Unit names of ``--units`` and their metres."""

MAX_BASE_COORDINATE = 20.0
"""A base-frame cloud whose coordinates reach beyond this (metres) is not in metres."""

MIN_SEEN_PIXELS = 100
"""Fewer pixels of the cell camera's view holding a base-frame cloud's points: not a view of
the cell (the table's plane needs at least this many)."""


@dataclass(frozen=True)
class LoadedFrame:
    """A frame read from files, with what a labelled data set adds.

    Attributes:
        frame: the frame.
        labels: ``(H, W)`` per-pixel labels, or None.
        source: the file it came from.
    """

    frame: RGBDFrame
    labels: NDArray[np.int64] | None
    source: str


def frame_from_files(files: Sequence[str | Path], camera: CellCamera, *,
                     depth_scale: float | None = None, units: str | None = None,
                     camera_to_base: FloatArray | None = None) -> LoadedFrame:
    """Read a frame from RGB-D files or one point-cloud file.

    Args:
        files: the RGB-D files (a JSON file and its PNGs) or one cloud (PCD, PLY, XYZ).
        camera: the cell camera (base-frame clouds are projected into it).
        depth_scale: metres per depth unit of an RGB-D depth PNG (overrides its JSON).
        units: ``m``, ``cm`` or ``mm``: the unit of a cloud's coordinates (metres when None).
        camera_to_base: the camera's pose (an organised cloud, an RGB-D frame); fitted to the
            support plane when neither this nor the file gives one.

    Returns:
        The frame, its labels (a labelled cloud, or ``labels`` of an RGB-D JSON file) and
        the file read.

    Raises:
        BadInputError: no files, several clouds, units or depths that cannot be right, a
            pose that cannot be fitted.
    """
    paths = [Path(f) for f in files]
    if not paths:
        raise BadInputError("expected RGB-D files or a point-cloud file, got none")
    clouds = [p for p in paths if p.suffix.lower() in POINT_CLOUD_SUFFIXES]
    if not clouds:
        if units is not None:
            raise BadInputError("expected --units with a point cloud, got RGB-D files",
                                hint="an RGB-D depth PNG's unit is --depth-scale")
        frame = read_rgbd(paths, camera, depth_scale=depth_scale, camera_to_base=camera_to_base)
        return LoadedFrame(frame=frame, labels=_label_image(paths, frame), source=str(paths[0]))
    if len(paths) != 1:
        raise BadInputError(f"expected one point-cloud file alone, got {len(paths)} files")
    if depth_scale is not None:
        raise BadInputError("expected --depth-scale with RGB-D files, got a point cloud",
                            hint="a cloud's unit is --units m|cm|mm")
    if units is not None and units not in UNITS:
        raise BadInputError(f"expected --units to be one of {', '.join(UNITS)}, got {units!r}")
    scale = UNITS[units or "m"]
    cloud = read_cloud(paths[0], units=scale)
    if cloud.shape is not None:
        frame = frame_from_organised(cloud, str(paths[0]), "--units", scale)
        frame = (with_pose(frame, camera_to_base, PoseSource.GIVEN)
                 if camera_to_base is not None else with_fitted_pose(frame))
        labels = None if cloud.labels is None else cloud.labels.reshape(cloud.shape)
        return LoadedFrame(frame=frame, labels=labels, source=str(paths[0]))
    keep = np.all(np.isfinite(cloud.points), axis=1)
    points = cloud.points[keep]
    if len(points) == 0:
        raise BadInputError(f"expected finite points in {paths[0]}, got none")
    if _camera_coordinates(points):
        # a camera's cloud saved without its grid (its invalid points removed): put back
        from semmem.perception.organise import organise

        grid = organise(points, None if cloud.colours is None else cloud.colours[keep])
        if grid is not None:
            check_depth_range(grid.frame.depth, str(paths[0]), "--units", scale, UNITS)
            frame = (with_pose(grid.frame, camera_to_base, PoseSource.GIVEN)
                     if camera_to_base is not None else with_fitted_pose(grid.frame))
            return LoadedFrame(frame=frame, labels=_placed_labels(cloud.labels, keep, grid),
                               source=str(paths[0]))
    reach = float(np.percentile(np.abs(points), 95))
    if reach > MAX_BASE_COORDINATE:
        raise BadInputError(
            f"expected a cloud in metres in the robot base frame in {paths[0]}, got "
            f"coordinates of {reach:.4g} units", hint="give its unit: --units mm (or cm)")
    if camera_to_base is not None:
        pose = np.asarray(camera_to_base, dtype=np.float64)  # the cloud is in camera axes
        points = points @ pose[:3, :3].T + pose[:3, 3]
    colours = None if cloud.colours is None else cloud.colours[keep]
    frame = frame_from_points(points, colours, camera)
    seen = int(frame.valid_mask().sum())
    if seen < MIN_SEEN_PIXELS:
        raise BadInputError(
            f"expected the points of {paths[0]} (a cloud without an image grid) in the robot "
            f"base frame, where the cell camera sees them; {seen} pixels of its view hold any "
            f"of its {len(points)} points"
            + (" (its points lie in front of the origin, as a camera's own coordinates do)"
               if _camera_coordinates(points) else ""),
            hint="give the camera's pose with --camera-to-base FILE (the cloud is then read in "
            "the camera's coordinates), or perceive the organised cloud (a PCD with HEIGHT > 1) "
            "or RGB-D files the camera wrote")
    return LoadedFrame(frame=frame, labels=None, source=str(paths[0]))


def _placed_labels(labels: NDArray[np.int64] | None, keep: NDArray[np.bool_],
                   grid: Organised) -> NDArray[np.int64] | None:
    """A cloud's per-point labels as the label image of the grid its points were put back on."""
    if labels is None:
        return None
    image = np.zeros(grid.frame.depth.shape, np.int64)
    image[grid.rows, grid.cols] = labels[keep]
    return image


def _camera_coordinates(points: FloatArray) -> bool:
    """Whether a cloud looks like a camera's own view: nearly all points at positive z, well in
    front of the origin, spread around the z axis."""
    z = points[:, 2]
    return bool(np.mean(z > 0.05) > 0.95 and abs(float(np.median(points[:, 0]))) <
                float(np.median(z)) and abs(float(np.median(points[:, 1]))) < float(np.median(z)))


def _label_image(paths: Sequence[Path], frame: RGBDFrame) -> NDArray[np.int64] | None:
    """The ``labels`` PNG an RGB-D JSON file names, or None."""
    from semmem.inputs.structured import read_json_file

    meta_file = next(p for p in paths if p.suffix.lower() == ".json")
    meta: Any = read_json_file(meta_file, "RGB-D file")
    name = meta.get("labels") if isinstance(meta, dict) else None
    if not name:
        return None
    from semmem.perception.io import read_image_file

    img = read_image_file(meta_file.parent / str(name), "label image")
    if img.shape[:2] != frame.depth.shape:
        raise BadInputError(f"expected a label PNG of {frame.depth.shape} pixels at "
                            f"{meta_file.parent / str(name)}, got none or another size")
    return np.asarray(img, dtype=np.int64)
