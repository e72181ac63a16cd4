"""Reading and writing RGB-D files and point clouds.

An RGB-D frame on disk is three files: a colour PNG (8-bit RGB), a 16-bit depth PNG and a JSON
file with the intrinsics (``width``, ``height``, ``fx``, ``fy``, ``cx``, ``cy``), the depth
unit (``depth_scale``, metres per depth unit, 0.001 by default) and the camera's pose in the
robot base frame (``camera_to_base``, a 4 x 4 matrix in rows, OpenCV camera axes; the cell
camera's pose when absent). The JSON file may name its PNGs (``color``, ``depth``, relative to
itself). A point cloud (PLY or PCD, read with open3d) is taken to be in the robot base frame;
it is turned into a frame by projecting it into the cell camera (nearest point per pixel), so
that it goes through the same pipeline.
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from semmem.errors import BadInputError
from semmem.perception.deps import require
from semmem.perception.frame import CameraIntrinsics, FloatArray, RGBDFrame

if TYPE_CHECKING:
    from semmem.sim.camera import CellCamera

DEFAULT_DEPTH_SCALE = 0.001
POINT_CLOUD_SUFFIXES = (".ply", ".pcd", ".xyz", ".xyzrgb", ".pts")


def write_rgbd(frame: RGBDFrame, stem: str | Path, depth_scale: float = 0.0001) -> Path:
    """Write a frame as ``STEM_color.png``, ``STEM_depth.png`` and ``STEM.json``.

    Args:
        frame: the frame.
        stem: path without suffix.
        depth_scale: metres per depth unit (0.1 mm by default: 6.5 m range).

    Returns:
        The JSON file's path.
    """
    cv2 = require("cv2")

    base = Path(stem)
    base.parent.mkdir(parents=True, exist_ok=True)
    color = base.with_name(base.name + "_color.png")
    depth = base.with_name(base.name + "_depth.png")
    cv2.imwrite(str(color), np.ascontiguousarray(frame.rgb[:, :, ::-1]))
    units = np.round(np.where(frame.valid_mask(), frame.depth, 0.0) / depth_scale)
    cv2.imwrite(str(depth), np.clip(units, 0, 65535).astype(np.uint16))
    meta = {
        **frame.intrinsics.to_dict(),
        "depth_scale": depth_scale,
        "camera_to_base": np.asarray(frame.camera_to_base).tolist(),
        "color": color.name,
        "depth": depth.name,
    }
    out = base.with_suffix(".json")
    out.write_text(json.dumps(meta, indent=2), encoding="utf-8")
    return out


def _read_json(path: Path) -> dict[str, Any]:
    try:
        data = json.loads(path.read_text(encoding="utf-8"))
    except (OSError, ValueError) as exc:
        raise BadInputError(
            f"expected a readable JSON intrinsics file at {path}, got: {exc}"
        ) from exc
    if not isinstance(data, dict):
        raise BadInputError(f"expected a JSON object in {path}, got {type(data).__name__}")
    return data


def _intrinsics(meta: dict[str, Any], where: Path) -> CameraIntrinsics:
    try:
        return CameraIntrinsics(
            width=int(meta["width"]),
            height=int(meta["height"]),
            fx=float(meta["fx"]),
            fy=float(meta["fy"]),
            cx=float(meta["cx"]),
            cy=float(meta["cy"]),
        )
    except (KeyError, TypeError, ValueError) as exc:
        raise BadInputError(
            f"expected width, height, fx, fy, cx, cy in {where}, got {sorted(meta)}"
        ) from exc


def read_rgbd(files: Sequence[str | Path], camera: CellCamera | None = None) -> RGBDFrame:
    """Read a frame from its files: a JSON file, and the PNGs (named in it or given).

    Args:
        files: the JSON file and optionally the colour and depth PNGs (told apart by their
            pixel type: 16-bit is depth).
        camera: whose pose is used when the JSON file has no ``camera_to_base``.

    Returns:
        The frame.

    Raises:
        BadInputError: a file is missing, unreadable or of the wrong kind.
    """
    cv2 = require("cv2")

    paths = [Path(f) for f in files]
    metas = [p for p in paths if p.suffix.lower() == ".json"]
    if len(metas) != 1:
        raise BadInputError(
            f"expected one JSON intrinsics file among the RGB-D files, got {len(metas)}"
        )
    meta = _read_json(metas[0])
    colour_img = depth_img = None
    pngs = [p for p in paths if p.suffix.lower() == ".png"]
    for key in ("color", "depth"):
        if key in meta:
            pngs.append(metas[0].parent / str(meta[key]))
    for png in pngs:
        img = cv2.imread(str(png), cv2.IMREAD_UNCHANGED)
        if img is None:
            raise BadInputError(f"expected a readable PNG image at {png}, got none")
        if img.dtype == np.uint16 and img.ndim == 2:
            depth_img = img
        elif img.dtype == np.uint8 and img.ndim == 3:
            colour_img = np.ascontiguousarray(img[:, :, 2::-1], dtype=np.uint8)
        else:
            raise BadInputError(
                f"expected an 8-bit colour or 16-bit depth PNG at {png}, got {img.dtype} "
                f"with shape {img.shape}"
            )
    if colour_img is None or depth_img is None:
        raise BadInputError(
            "expected a colour PNG and a 16-bit depth PNG for the RGB-D frame, "
            f"got {'no colour' if colour_img is None else 'no depth'} image"
        )
    scale = float(meta.get("depth_scale", DEFAULT_DEPTH_SCALE))
    if "camera_to_base" in meta:
        pose = np.asarray(meta["camera_to_base"], dtype=np.float64)
    else:
        from semmem.sim.camera import CellCamera

        pose = (camera or CellCamera()).camera_to_base()
    return RGBDFrame(
        rgb=colour_img,
        depth=(depth_img.astype(np.float32) * np.float32(scale)),
        intrinsics=_intrinsics(meta, metas[0]),
        camera_to_base=pose,
    )


def read_point_cloud(path: str | Path) -> tuple[FloatArray, FloatArray | None]:
    """Read a point cloud file with open3d.

    Returns:
        ``(points, colours)``: base-frame points and sRGB colours 0..255, or None.

    Raises:
        BadInputError: the file is missing or holds no points.
    """
    o3d = require("open3d")

    target = Path(path)
    if not target.exists():
        raise BadInputError(f"expected a point cloud file at {target}, found none")
    cloud = o3d.io.read_point_cloud(str(target))
    points = np.asarray(cloud.points, dtype=np.float64)
    if len(points) == 0:
        raise BadInputError(f"expected points in {target} (PLY/PCD), got none")
    colours = np.asarray(cloud.colors, dtype=np.float64) * 255.0 if cloud.has_colors() else None
    return points, colours


def write_point_cloud(path: str | Path, points: FloatArray, colours: FloatArray | None) -> None:
    """Write points (base frame) and sRGB colours 0..255 as PLY or PCD (by suffix)."""
    o3d = require("open3d")

    cloud = o3d.geometry.PointCloud(o3d.utility.Vector3dVector(np.asarray(points, np.float64)))
    if colours is not None:
        cloud.colors = o3d.utility.Vector3dVector(np.asarray(colours, np.float64) / 255.0)
    if not o3d.io.write_point_cloud(str(path), cloud):
        raise BadInputError(f"expected to write a point cloud to {path}, open3d refused")


def frame_from_points(
    points: FloatArray, colours: FloatArray | None, camera: CellCamera
) -> RGBDFrame:
    """Project base-frame points into ``camera``: the nearest point per pixel.

    Pixels that no point falls on are filled from their nearest neighbour within one pixel,
    so that a cloud as dense as the camera's pixels becomes a closed depth image.

    Args:
        points: ``(N, 3)`` base-frame points.
        colours: ``(N, 3)`` sRGB 0..255, or None (mid grey).
        camera: the camera to project into.

    Returns:
        The frame.
    """
    cv2 = require("cv2")

    k = camera.intrinsics()
    pose = camera.camera_to_base()
    cam = (np.asarray(points, np.float64) - pose[:3, 3]) @ pose[:3, :3]
    front = cam[:, 2] > 1e-6
    cam = cam[front]
    cols = np.full((len(cam), 3), 128.0) if colours is None else np.asarray(colours)[front]
    u = np.round(cam[:, 0] / cam[:, 2] * k.fx + k.cx).astype(np.intp)
    v = np.round(cam[:, 1] / cam[:, 2] * k.fy + k.cy).astype(np.intp)
    inside = (u >= 0) & (u < k.width) & (v >= 0) & (v < k.height)
    u, v, z, cols = u[inside], v[inside], cam[inside, 2], cols[inside]
    order = np.argsort(-z)  # far first, so that the nearest point is written last
    depth = np.zeros((k.height, k.width), np.float32)
    rgb = np.zeros((k.height, k.width, 3), np.uint8)
    depth[v[order], u[order]] = z[order]
    rgb[v[order], u[order]] = np.clip(cols[order], 0, 255).astype(np.uint8)
    holes = depth <= 0
    if holes.any():
        far = np.where(holes, np.float32(1e6), depth)
        filled = cv2.erode(far, np.ones((3, 3), np.uint8))
        near_rgb = cv2.dilate(rgb, np.ones((3, 3), np.uint8))
        fill = holes & (filled < 1e6)
        depth[fill] = filled[fill]
        rgb[fill] = near_rgb[fill]
    return RGBDFrame(rgb=rgb, depth=depth, intrinsics=k, camera_to_base=pose)
