"""Reading and writing RGB-D files and point clouds.

An RGB-D frame on disk is a JSON file, a 16-bit depth PNG and, when the sensor has colour, a
colour PNG (8-bit RGB). The JSON file holds the intrinsics (``width``, ``height``, ``fx``,
``fy``, ``cx``, ``cy``), the depth unit (``depth_scale``, metres per depth unit, 0.001 by
default) and, when known, the camera's pose in the robot base frame (``camera_to_base``, a
4 x 4 matrix in rows, OpenCV camera axes); without it the pose is fitted to the support plane
(``support``) and the frame says so. It may name its PNGs (``color``, ``depth``, ``labels``:
a 16-bit per-pixel label image of a labelled data set, relative to itself), ``pose_source``
(``cell camera`` for frames of the simulated cell) and ``source`` (where it was converted from).

A point cloud (PLY, PCD, XYZ, PTS) is read by semmem itself (``clouds``, ``semmem.inputs``).
An organised cloud (a PCD whose HEIGHT is more than 1: a depth camera's pixels in its own
coordinates) becomes a frame directly, its pinhole intrinsics fitted to the points
(``clouds.frame_from_organised``); any other cloud is taken to be in the robot base frame and
projected into the cell camera (nearest point). Depths that no tabletop camera measures
(millimetres read as metres, a wrong depth scale) are refused with the fix
(``check_depth_range``).
"""

from __future__ import annotations

import json
import math
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from semmem.errors import BadInputError
from semmem.perception.deps import require
from semmem.perception.frame import CameraIntrinsics, FloatArray, PoseSource, RGBDFrame

if TYPE_CHECKING:
    from semmem.sim.camera import CellCamera

DEFAULT_DEPTH_SCALE = 0.001
POINT_CLOUD_SUFFIXES = (".ply", ".pcd", ".xyz", ".xyzrgb", ".pts")
MIN_DEPTH = 0.1
MAX_DEPTH = 5.0
"""Median depths (metres) a tabletop depth camera can give; outside, the unit must be wrong."""


def check_depth_range(depth: NDArray[np.floating[Any]], where: str, unit_name: str,
                      unit: float, choices: dict[str, float] | None = None) -> None:
    """Refuse depths no tabletop camera gives, naming the unit that would make them right.

    Args:
        depth: metric depths (metres) as read, 0 or non-finite where none.
        where: the file, for the message.
        unit_name: what sets the unit (``depth_scale in X.json``, ``--units``).
        unit: metres per unit as used.
        choices: the unit names ``unit_name`` accepts and their metres (``--units``' m, cm,
            mm), or None when it takes a number; the fix names one of them, or says that
            none fits.

    Raises:
        BadInputError: the median depth lies outside ``MIN_DEPTH`` .. ``MAX_DEPTH``.
    """
    d = np.asarray(depth, dtype=np.float64)
    d = d[np.isfinite(d) & (d > 0)]
    if len(d) == 0:
        raise BadInputError(f"expected depth measurements in {where}, got none")
    median = float(np.median(d))
    if MIN_DEPTH <= median <= MAX_DEPTH:
        return
    power = round(math.log10(0.8 / median))
    fixed = unit * 10.0 ** power
    problem = (f"expected a median depth of {MIN_DEPTH}-{MAX_DEPTH} m in {where}, got "
               f"{median:.4g} m with {unit_name} = {unit:g} m per unit")
    then = f"median depth {median * 10.0 ** power:.2f} m"
    if choices is None:
        raise BadInputError(problem, hint=f"set {unit_name} to {fixed:g} ({then})")
    named = [name for name, metres in choices.items() if math.isclose(metres, fixed)]
    if named:
        hint = (f"give {unit_name} {named[0]} ({then})" if not math.isclose(fixed, 1.0)
                else f"leave out {unit_name}: the file is in metres ({then})")
        raise BadInputError(problem, hint=hint)
    raise BadInputError(problem, hint=(
        f"its unit would be {fixed:g} m, which {unit_name} ({', '.join(choices)}) does not "
        f"offer: scale the file's coordinates to metres, centimetres or millimetres"))


def write_rgbd(frame: RGBDFrame, stem: str | Path, depth_scale: float = 0.0001, *,
               labels: NDArray[np.integer[Any]] | None = None,
               extra: dict[str, Any] | None = None) -> Path:
    """Write a frame as ``STEM_color.png`` (when it has colour), ``STEM_depth.png`` and
    ``STEM.json``; a fitted pose is not written (a reader fits it again).

    Args:
        frame: the frame.
        stem: path without suffix.
        depth_scale: metres per depth unit (0.1 mm by default: 6.5 m range).
        labels: a per-pixel label image to write as ``STEM_labels.png`` (16-bit).
        extra: more keys for the JSON file (``source``).

    Returns:
        The JSON file's path.

    Raises:
        BadInputError, FileSystemError: a path the output layer refuses (a memory's file, a
            folder, a device), a full or read-only disk; no file of the frame was written.
    """
    from semmem.outputs import write_outputs

    files = rgbd_files(frame, stem, depth_scale, labels=labels, extra=extra)
    write_outputs(files, what="RGB-D frame")
    return files[-1][0]


def rgbd_files(frame: RGBDFrame, stem: str | Path, depth_scale: float = 0.0001, *,
               labels: NDArray[np.integer[Any]] | None = None,
               extra: dict[str, Any] | None = None) -> list[tuple[Path, bytes]]:
    """The files of ``write_rgbd`` and their bytes, the JSON file last."""
    base = Path(stem)
    color = base.with_name(base.name + "_color.png")
    depth = base.with_name(base.name + "_depth.png")
    files: list[tuple[Path, bytes]] = []
    if frame.has_color:
        files.append((color, _png(np.ascontiguousarray(frame.rgb[:, :, ::-1]))))
    units = np.round(np.where(frame.valid_mask(), frame.depth, 0.0) / depth_scale)
    files.append((depth, _png(np.clip(units, 0, 65535).astype(np.uint16))))
    meta: dict[str, Any] = {**frame.intrinsics.to_dict(), "depth_scale": depth_scale}
    if frame.pose_source != PoseSource.FITTED:
        meta["camera_to_base"] = np.asarray(frame.camera_to_base).tolist()
        meta["pose_source"] = str(frame.pose_source)
    if frame.has_color:
        meta["color"] = color.name
    meta["depth"] = depth.name
    if labels is not None:
        label_file = base.with_name(base.name + "_labels.png")
        files.append((label_file, _png(np.asarray(labels, dtype=np.uint16))))
        meta["labels"] = label_file.name
    meta.update(extra or {})
    files.append((base.with_suffix(".json"), json.dumps(meta, indent=2).encode("utf-8")))
    return files


def _png(image: NDArray[Any]) -> bytes:
    """An image as PNG bytes."""
    cv2 = require("cv2")
    ok, buffer = cv2.imencode(".png", image)
    if not ok:
        raise BadInputError(f"OpenCV could not encode an image of shape {image.shape} as PNG")
    return bytes(buffer.tobytes())


def _read_json(path: Path) -> dict[str, Any]:
    from semmem.inputs.structured import read_json_file

    try:  # through the input layer: size, depth and number limits, FIFOs (semmem.inputs)
        data = read_json_file(path, "RGB-D file")
    except BadInputError as exc:
        raise BadInputError(
            f"expected a readable JSON intrinsics file at {path}, got: {exc.message}"
        ) from None
    if not isinstance(data, dict):
        raise BadInputError(f"expected a JSON object in {path}, got {type(data).__name__}")
    return data


def _intrinsics(meta: dict[str, Any], where: Path) -> CameraIntrinsics:
    missing = [k for k in ("width", "height", "fx", "fy", "cx", "cy") if k not in meta]
    if missing:
        raise BadInputError(f"expected width, height, fx, fy, cx, cy in {where}, got "
                            f"{sorted(meta)}")
    sizes = {k: _meta_number(meta, k, where, "a whole number of pixels, 1 or more",
                             lambda v: v >= 1 and float(v).is_integer())
             for k in ("width", "height")}
    focal = {k: _meta_number(meta, k, where, "a focal length of 1 to 1,000,000 pixels",
                             lambda v: 1 <= v <= 1e6) for k in ("fx", "fy")}
    centre = {k: _meta_number(meta, k, where, f"a pixel coordinate within the image (0 to "
                              f"{sizes[side]:g})", _within(sizes[side]))
              for k, side in (("cx", "width"), ("cy", "height"))}
    return CameraIntrinsics(width=int(sizes["width"]), height=int(sizes["height"]),
                            fx=focal["fx"], fy=focal["fy"], cx=centre["cx"], cy=centre["cy"])


def _within(size: float) -> Callable[[float], bool]:
    return lambda value: 0 <= value <= size


def _meta_number(meta: dict[str, Any], key: str, where: Path, expected: str,
                 fits: Callable[[float], bool]) -> float:
    """``meta[key]`` as a finite number that ``fits``, or a refusal naming what is expected."""
    value = meta[key]
    if isinstance(value, bool) or not isinstance(value, int | float) \
            or not math.isfinite(value) or not fits(float(value)):
        raise BadInputError(f"{key} in {where} is {json.dumps(value)[:60]}; expected "
                            f"{expected}")
    return float(value)


def read_rgbd(files: Sequence[str | Path], camera: CellCamera | None = None, *,
              depth_scale: float | None = None,
              camera_to_base: FloatArray | None = None) -> RGBDFrame:
    """Read a frame from its files: a JSON file, and the PNGs (named in it or given).

    Args:
        files: the JSON file and optionally the colour and depth PNGs (told apart by their
            pixel type: 16-bit is depth).
        camera: unused (kept for callers that pass the cell camera); a frame without
            ``camera_to_base`` gets a pose fitted to its support plane.
        depth_scale: metres per depth unit, overriding the JSON file's.
        camera_to_base: the camera's pose, overriding the JSON file's.

    Returns:
        The frame (``has_color`` False when no colour image is given).

    Raises:
        BadInputError: a file is missing, unreadable or of the wrong kind; the depths are
            not those of a tabletop camera (the message gives the depth scale that fits);
            no pose is given and none can be fitted.
    """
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
        img = read_image_file(png)
        if img.dtype == np.uint16 and img.ndim == 2:
            depth_img = img
        elif img.dtype == np.uint8 and img.ndim == 3:
            colour_img = np.ascontiguousarray(img[:, :, 2::-1], dtype=np.uint8)
        else:
            raise BadInputError(
                f"expected an 8-bit colour or 16-bit depth PNG at {png}, got {img.dtype} "
                f"with shape {img.shape}"
            )
    if depth_img is None:
        raise BadInputError("expected a 16-bit depth PNG for the RGB-D frame, got none")
    intrinsics = _intrinsics(meta, metas[0])
    for name, image in (("depth", depth_img), ("colour", colour_img)):
        if image is not None and image.shape[:2] != (intrinsics.height, intrinsics.width):
            raise BadInputError(
                f"the {name} image of {metas[0]} is {image.shape[1]} x {image.shape[0]} "
                f"pixels; its JSON file says {intrinsics.width} x {intrinsics.height}",
                hint="give the images of this frame, or fix width and height in its JSON file")
    has_color = colour_img is not None
    if colour_img is None:
        colour_img = np.zeros((intrinsics.height, intrinsics.width, 3), np.uint8)
    if depth_scale is not None:
        scale = float(depth_scale)
    elif "depth_scale" in meta:
        scale = _meta_number(meta, "depth_scale", metas[0], "metres per depth unit, above 0",
                             lambda v: v > 0)
    else:
        scale = DEFAULT_DEPTH_SCALE
    depth = depth_img.astype(np.float32) * np.float32(scale)
    check_depth_range(depth, str(metas[0]),
                      "--depth-scale" if depth_scale is not None
                      else f"depth_scale in {metas[0].name}", scale)
    frame = RGBDFrame(rgb=colour_img, depth=depth, intrinsics=intrinsics,
                      camera_to_base=np.eye(4), has_color=has_color,
                      pose_source=PoseSource.FITTED)
    if camera_to_base is not None:
        return with_pose(frame, camera_to_base, PoseSource.GIVEN)
    if "camera_to_base" in meta:
        source = (PoseSource.CELL if meta.get("pose_source") == str(PoseSource.CELL)
                  else PoseSource.GIVEN)
        return with_pose(frame, meta["camera_to_base"], source)
    return with_fitted_pose(frame)


def read_image_file(path: str | Path, what: str = "image") -> NDArray[Any]:
    """An image of an RGB-D frame, read through the input layer (``semmem.inputs.images``:
    size, devices and FIFOs, the header's pixel count checked before decoding) and decoded
    by OpenCV as it is stored (16-bit depth stays 16-bit).

    Raises:
        BadInputError: the input layer refuses it, or OpenCV cannot decode it (its error
            named, never an exit 70).
    """
    from semmem.inputs.images import read_image

    cv2 = require("cv2")
    data, header = read_image(path, what)
    from semmem.noise import c_stderr_muted

    try:
        with c_stderr_muted():  # libpng's own messages: semmem says what is wrong
            img = cv2.imdecode(np.frombuffer(data, np.uint8), cv2.IMREAD_UNCHANGED)
    except cv2.error as exc:
        raise BadInputError(f"cannot read {what} {str(path)!r}: OpenCV says "
                            f"{str(exc).strip().splitlines()[-1][:300]}") from None
    if img is None:
        raise BadInputError(f"cannot read {what} {str(path)!r}: OpenCV cannot decode it (a "
                            f"damaged or cut-off {header.format} file)",
                            hint="check that it is a whole image file")
    if img.shape[:2] != (header.height, header.width):
        raise BadInputError(f"cannot read {what} {str(path)!r}: it decodes to {img.shape[1]} "
                            f"x {img.shape[0]} pixels, and its header says {header.width} x "
                            f"{header.height}")
    return np.asarray(img)


def with_pose(frame: RGBDFrame, pose: Any, source: PoseSource) -> RGBDFrame:
    """The frame with ``pose`` as its camera_to_base, from ``source``.

    Raises:
        BadInputError: not a 4 x 4 rigid transform.
    """
    from dataclasses import replace

    try:
        matrix = np.asarray(pose, dtype=np.float64)
    except (TypeError, ValueError):  # texts, nulls, rows of different lengths
        raise BadInputError("expected camera_to_base as a 4 x 4 matrix of numbers, got "
                            f"{json.dumps(pose, default=str)[:80]}") from None
    if matrix.shape != (4, 4) or not np.all(np.isfinite(matrix)):
        raise BadInputError(f"expected camera_to_base as a 4 x 4 matrix of finite numbers, "
                            f"got shape {matrix.shape}")
    rot = matrix[:3, :3]
    if not np.allclose(rot @ rot.T, np.eye(3), atol=1e-3) or np.linalg.det(rot) < 0:
        raise BadInputError("expected camera_to_base to be a rigid transform (a rotation and a "
                            "translation), got a matrix whose 3 x 3 part is not a rotation")
    return replace(frame, camera_to_base=matrix, pose_source=source)


def with_fitted_pose(frame: RGBDFrame) -> RGBDFrame:
    """The frame with a camera pose fitted to its support plane (``support``).

    Raises:
        BadInputError: no plausible table plane.
    """
    from semmem.perception.support import fit_support_pose

    fitted = fit_support_pose(frame, np.random.default_rng(0))
    return with_pose(frame, fitted.camera_to_base, PoseSource.FITTED)


def read_pose_file(path: str | Path) -> FloatArray:
    """A camera pose from a JSON file: a 4 x 4 list of rows, or an object with
    ``camera_to_base``.

    Raises:
        BadInputError: unreadable, or not a 4 x 4 matrix.
    """
    from semmem.inputs.structured import read_json_file

    target = Path(path)
    try:
        data = read_json_file(target, "camera pose file")
    except BadInputError as exc:
        raise BadInputError(f"expected a JSON camera pose at {target}, got: {exc.message}"
                            ) from None
    if isinstance(data, dict):
        data = data.get("camera_to_base")
    try:
        matrix = np.asarray(data, dtype=np.float64) if data is not None else np.zeros(0)
    except (TypeError, ValueError):  # ragged rows, text
        matrix = np.zeros(0)
    if matrix.shape != (4, 4):
        raise BadInputError(f"expected a 4 x 4 camera_to_base matrix in {target}, got shape "
                            f"{matrix.shape}")
    return matrix


def read_point_cloud(path: str | Path) -> tuple[FloatArray, FloatArray | None]:
    """Read a point cloud file (``clouds.read_cloud``).

    Returns:
        ``(points, colours)``: the finite points and their sRGB colours 0..255, or None.

    Raises:
        BadInputError: the file is missing or holds no points.
    """
    from semmem.perception.clouds import read_cloud

    cloud = read_cloud(path)
    keep = np.all(np.isfinite(cloud.points), axis=1)
    if not keep.any():
        raise BadInputError(f"expected finite points in {path}, got none")
    return cloud.points[keep], None if cloud.colours is None else cloud.colours[keep]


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
        colours: ``(N, 3)`` sRGB 0..255, or None (no colour: ``has_color`` False).
        camera: the camera to project into.

    Returns:
        The frame (posed as the cell camera).
    """
    cv2 = require("cv2")

    k = camera.intrinsics()
    pose = camera.camera_to_base()
    cam = (np.asarray(points, np.float64) - pose[:3, 3]) @ pose[:3, :3]
    front = cam[:, 2] > 1e-6
    cam = cam[front]
    cols = np.zeros((len(cam), 3)) if colours is None else np.asarray(colours)[front]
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
    return RGBDFrame(rgb=rgb, depth=depth, intrinsics=k, camera_to_base=pose,
                     has_color=colours is not None, pose_source=PoseSource.GIVEN)
