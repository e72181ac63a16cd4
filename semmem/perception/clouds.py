"""Point-cloud files: reading them with their labels and organisation, and organised clouds
(a depth camera's pixels in its own coordinates) as RGB-D frames.

``semmem.inputs.cloud_data`` gives the points, the colours and the ``label`` of a labelled
data set; a PCD's WIDTH and HEIGHT (read from its header) tell an organised cloud, whose
pinhole intrinsics ``frame_from_organised`` fits to the points.
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path

import numpy as np
from numpy.typing import NDArray

from semmem.errors import BadInputError
from semmem.perception.frame import CameraIntrinsics, FloatArray, PoseSource, RGBDFrame
from semmem.perception.io import check_depth_range


@dataclass(frozen=True)
class PointCloud:
    """A point cloud as read from a file.

    Attributes:
        points: ``(N, 3)`` points, metres (non-finite where an organised cloud has none).
        colours: ``(N, 3)`` sRGB 0..255, or None when the file has no colour.
        labels: ``(N,)`` per-point labels of a labelled data set, or None.
        shape: ``(height, width)`` of an organised cloud, or None.
    """

    points: FloatArray
    colours: FloatArray | None
    labels: NDArray[np.int64] | None
    shape: tuple[int, int] | None


def read_cloud(path: str | Path, units: float = 1.0) -> PointCloud:
    """Read a point cloud file (PCD, PLY, XYZ, PTS) with its labels and organisation.

    Args:
        path: the file.
        units: metres per unit of the file's coordinates.

    The file goes through the input layer (``semmem.inputs.clouds``): a device, a folder or
    a FIFO nobody writes to is refused, and a header that claims more points than the file
    holds (or than ``MAX_CLOUD_POINTS``) is refused before anything is allocated; its body
    is decoded by ``semmem.inputs.cloud_data`` (not open3d, which a hostile file crashed).

    Raises:
        BadInputError: the file is missing, not a whole cloud file, or holds no points.
    """
    from semmem.inputs.cloud_data import decode_cloud
    from semmem.inputs.clouds import read_cloud_bytes

    target = Path(path)
    data, header = read_cloud_bytes(target)
    decoded = decode_cloud(data, header, str(target))
    del data
    if len(decoded.points) == 0:
        raise BadInputError(f"expected points in {target} (PCD/PLY/XYZ), got none")
    points = decoded.points * units
    shape = None
    width, height = header.width or 0, header.height or 1
    if height > 1 and width * height == len(points):  # an organised PCD
        shape = (height, width)
    return PointCloud(points=points, colours=decoded.colours, labels=decoded.labels,
                      shape=shape)


def frame_from_organised(cloud: PointCloud, where: str = "the cloud",
                         units_name: str = "--units", unit: float = 1.0) -> RGBDFrame:
    """The RGB-D frame of an organised cloud in its camera's coordinates (z forward).

    The pinhole intrinsics are fitted to the points (x / z against the column, y / z against
    the row, least squares); the pose is left to the caller (``pose_source`` FITTED with an
    identity matrix until one is given or fitted).

    Raises:
        BadInputError: not organised, the points are not a pinhole camera's, or the depths
            are not a tabletop camera's (units).
    """
    if cloud.shape is None:
        raise BadInputError(f"expected an organised cloud (a PCD with HEIGHT > 1) in {where}, "
                            "got an unorganised one")
    h, w = cloud.shape
    pts = cloud.points.reshape(h, w, 3)
    valid = np.all(np.isfinite(pts), axis=2) & (pts[:, :, 2] > 0)
    if valid.sum() < 100:
        raise BadInputError(f"expected at least 100 points in front of the camera in {where}, "
                            f"got {int(valid.sum())}")
    depth = np.where(valid, pts[:, :, 2], 0.0)
    from semmem.perception.sources import UNITS

    check_depth_range(depth, where, units_name, unit, UNITS)
    rows, cols = np.nonzero(valid)
    z = pts[rows, cols, 2]
    fx, cx, rx = _fit_axis(cols, pts[rows, cols, 0] / z)
    fy, cy, ry = _fit_axis(rows, pts[rows, cols, 1] / z)
    if max(rx, ry) > 0.5:
        raise BadInputError(
            f"expected an organised cloud of a pinhole camera in {where}, got points that "
            f"lie up to {max(rx, ry):.1f} pixels off any pinhole model")
    rgb = np.zeros((h, w, 3), np.uint8)
    if cloud.colours is not None:
        rgb = np.clip(cloud.colours.reshape(h, w, 3), 0, 255).astype(np.uint8)
    return RGBDFrame(rgb=rgb, depth=depth.astype(np.float32),
                     intrinsics=CameraIntrinsics(width=w, height=h, fx=fx, fy=fy, cx=cx, cy=cy),
                     camera_to_base=np.eye(4), has_color=cloud.colours is not None,
                     pose_source=PoseSource.FITTED)


def _fit_axis(pixel: NDArray[np.intp], ratio: FloatArray) -> tuple[float, float, float]:
    """Focal length, principal point and the 99th-percentile residual (pixels) of
    ``ratio = (pixel - c) / f``."""
    a = np.column_stack([ratio, np.ones_like(ratio)])
    (f, c), *_ = np.linalg.lstsq(a, pixel.astype(np.float64), rcond=None)
    residual = float(np.percentile(np.abs(a @ np.array([f, c]) - pixel), 99))
    return float(f), float(c), residual
