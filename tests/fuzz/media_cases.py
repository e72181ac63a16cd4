"""Fuzzing what perception reads: point clouds (PCD, PLY, XYZ, PTS) and RGB-D frames (a JSON
file and its PNG or JPEG images).

The seeds are one real frame (tests/data/real/mosd_learn36, a depth camera's table scene,
scaled down to 160 x 120 pixels): as an RGB-D frame, as an organised PCD (ASCII, binary,
binary_compressed), as a PLY of its valid points (ASCII, binary), and as XYZ text; the
cases are those seeds edited where hostile files differ: a header field given another value
(a count of billions, a negative or non-numeric one, sizes and types that do not agree,
another DATA), the body cut, lengthened or overwritten, bytes flipped; an image's header
chunk claiming other sizes, depths or colour types, its data cut or corrupted, a JPEG with no
frame header; the JSON file's intrinsics, depth scale, pose and file names (missing, a
folder, /dev/zero, a FIFO nobody writes to, ``..``, the JSON itself) changed.

A case's bytes are JSON: the files of the case (base64) and which of them are given to the
reader, as ``semmem perceive FILES`` gives them (``frame_from_files``). Its contract: exit 0
or 2, never a traceback (open3d's and OpenCV's errors included), within the time limit.
"""

from __future__ import annotations

import base64
import json
import os
import struct
import zlib
from functools import cache
from pathlib import Path
from typing import Any

from hypothesis import strategies as st

from tests.fuzz.strategies import HOSTILE_TOKENS, Case, mutated

REAL = Path(__file__).resolve().parents[1] / "data" / "real" / "mosd_learn36"
SCALE = 4
SPECIAL = ("@dev_zero", "@fifo", "@folder", "@missing", "@loop", "@self")


# ---------------------------------------------------------------------- the seeds
@cache
def _real_frame() -> tuple[Any, Any, dict[str, Any]]:
    """The real frame's depth (16-bit) and colour (BGR) images, scaled down, and its JSON."""
    import cv2
    import numpy as np

    meta = json.loads(REAL.with_suffix(".json").read_text())
    depth = cv2.imread(str(REAL.with_name(REAL.name + "_depth.png")), cv2.IMREAD_UNCHANGED)
    colour = cv2.imread(str(REAL.with_name(REAL.name + "_color.png")), cv2.IMREAD_COLOR)
    depth = np.ascontiguousarray(depth[::SCALE, ::SCALE])
    colour = np.ascontiguousarray(colour[::SCALE, ::SCALE])
    small = {k: meta[k] / SCALE for k in ("fx", "fy", "cx", "cy")}
    small.update(width=depth.shape[1], height=depth.shape[0], depth_scale=meta["depth_scale"],
                 depth="f_depth.png", color="f_color.png")
    return depth, colour, small


@cache
def _camera_points() -> Any:
    import numpy as np

    depth, _, meta = _real_frame()
    rows, cols = np.mgrid[0:meta["height"], 0:meta["width"]]
    z = depth.astype(np.float64) * meta["depth_scale"]
    z = np.where(z > 0, z, np.nan)
    cam = np.stack([(cols - meta["cx"]) / meta["fx"] * z, (rows - meta["cy"]) / meta["fy"] * z,
                    z], axis=2)
    return cam.reshape(-1, 3).astype(np.float32)


def _png(image: Any) -> bytes:
    import cv2

    ok, buffer = cv2.imencode(".png", image)
    assert ok
    return bytes(buffer.tobytes())


@cache
def frame_seed() -> dict[str, bytes]:
    depth, colour, meta = _real_frame()
    return {"f.json": json.dumps(meta).encode(), "f_depth.png": _png(depth),
            "f_color.png": _png(colour)}


def _lzf_literal(data: bytes) -> bytes:
    """``data`` as LZF that only copies literals (runs of at most 32 bytes)."""
    out = bytearray()
    for at in range(0, len(data), 32):
        run = data[at:at + 32]
        out.append(len(run) - 1)
        out += run
    return bytes(out)


@cache
def cloud_seeds() -> dict[str, bytes]:
    import numpy as np

    points = _camera_points()
    _, _, meta = _real_frame()
    width, height = meta["width"], meta["height"]
    head = ("VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
            f"WIDTH {width}\nHEIGHT {height}\nVIEWPOINT 0 0 0 1 0 0 0\n"
            f"POINTS {width * height}\nDATA ")
    ascii_body = "\n".join(" ".join("nan" if np.isnan(v) else f"{v:.5f}" for v in p)
                           for p in points) + "\n"
    binary = points.tobytes()
    columns = b"".join(points[:, i].tobytes() for i in range(3))  # compressed: by field
    valid = points[~np.isnan(points).any(axis=1)]
    ply_head = ("ply\nformat {fmt} 1.0\nelement vertex {n}\nproperty float x\n"
                "property float y\nproperty float z\nend_header\n")
    return {
        "cloud.pcd@ascii": (head + "ascii\n" + ascii_body).encode(),
        "cloud.pcd@binary": (head + "binary\n").encode() + binary,
        "cloud.pcd@compressed": (head + "binary_compressed\n").encode() + struct.pack(
            "<II", len(_lzf_literal(columns)), len(columns)) + _lzf_literal(columns),
        "cloud.ply@ascii": ply_head.format(fmt="ascii", n=len(valid)).encode()
        + ("\n".join(" ".join(f"{v:.5f}" for v in p) for p in valid) + "\n").encode(),
        "cloud.ply@binary": ply_head.format(fmt="binary_little_endian", n=len(valid)).encode()
        + valid.astype("<f4").tobytes(),
        "cloud.xyz@text": ("\n".join(" ".join(f"{v:.5f}" for v in p) for p in valid)
                           + "\n").encode(),
    }


# ---------------------------------------------------------------------- edits
HEADER_VALUES = [b"3500000000", b"4294967295", b"-1", b"0", b"1", b"nan", b"1e9", b"x",
                 b"99999999999999999999", b"", b"2 3", b"\xff"]


@st.composite
def _cloud(draw: st.DrawFn) -> Case:
    name, data = draw(st.sampled_from(sorted(cloud_seeds().items())))
    file = name.split("@", 1)[0]
    edit = draw(st.sampled_from(["header", "header", "body", "cut", "extend", "mutate",
                                 "seed", "suffix", "special"]))
    if edit == "header" and b"\n" in data:
        lines = data.split(b"\n")
        header_end = next((i for i, line in enumerate(lines)
                           if line.startswith((b"DATA", b"end_header"))), 0)
        at = draw(st.integers(0, max(header_end, 0)))
        words = lines[at].split(b" ")
        if len(words) > 1:
            words[draw(st.integers(1, len(words) - 1))] = draw(st.sampled_from(
                [*HEADER_VALUES, b"binary", b"ascii", b"binary_compressed", b"bogus",
                 b"binary_big_endian", b"double", b"list uchar int"]))
        lines[at] = b" ".join(words)
        data = b"\n".join(lines)
    elif edit == "body":
        at = draw(st.integers(len(data) // 2, len(data) - 1))
        data = data[:at] + draw(st.binary(min_size=1, max_size=64)) * draw(
            st.integers(1, 64)) + data[at + 1:]
    elif edit == "cut":
        data = data[:draw(st.integers(0, len(data)))]
    elif edit == "extend":
        data += draw(st.sampled_from([b"\x00" * 4096, b"nan nan nan\n" * 100,
                                      b"1e999 -1e999 0\n", bytes(range(256)) * 2]))
    elif edit == "mutate":
        data = draw(mutated(data))
    elif edit == "suffix":
        file = "cloud" + draw(st.sampled_from([".PCD", ".Ply", ".pts", ".xyzrgb", ".xyzn",
                                               ".pcd.gz", ""]))
    if edit == "special":
        return _case("cloud", "special", {}, [draw(st.sampled_from(SPECIAL)) + ".pcd"])
    return _case("cloud", edit, {file: data}, [file])


@st.composite
def _frame(draw: st.DrawFn) -> Case:
    files = dict(frame_seed())
    meta = json.loads(files["f.json"])
    edit = draw(st.sampled_from(["seed", "ihdr", "ihdr", "png_cut", "png_mutate", "jpeg",
                                 "meta", "meta", "names", "given"]))
    target = draw(st.sampled_from(["f_depth.png", "f_color.png"]))
    if edit == "ihdr":
        png = bytearray(files[target])
        field = draw(st.sampled_from(["width", "height", "depth", "colour", "interlace"]))
        offset = {"width": 16, "height": 20, "depth": 24, "colour": 25, "interlace": 28}[field]
        if field in ("width", "height"):
            png[offset:offset + 4] = struct.pack(">I", draw(st.sampled_from(
                [0, 1, 60000, 65535, 2 ** 31 - 1, 2 ** 32 - 1, 4096])))
        else:
            png[offset] = draw(st.integers(0, 255))
        crc = zlib.crc32(bytes(png[12:29])) & 0xFFFFFFFF
        if draw(st.booleans()):
            png[29:33] = struct.pack(">I", crc)  # a header that checks out, lying anyway
        files[target] = bytes(png)
    elif edit == "png_cut":
        files[target] = files[target][:draw(st.integers(0, len(files[target])))]
    elif edit == "png_mutate":
        files[target] = draw(mutated(files[target]))
    elif edit == "jpeg":
        import cv2

        _, colour, _ = _real_frame()
        _, buffer = cv2.imencode(".jpg", colour)
        data = bytes(buffer.tobytes())
        files["f_color.png"] = draw(st.sampled_from([data, data[:200], data[:2] + data[20:],
                                                     b"\xff\xd8\xff\xda" + data[-100:]]))
    elif edit == "meta":
        key = draw(st.sampled_from(["width", "height", "fx", "fy", "cx", "cy", "depth_scale",
                                    "camera_to_base", "extra"]))
        meta[key] = draw(st.sampled_from(
            [0, -1, 1e308, float("nan"), "x", None, [], 160, 120, 100000, 1e-12, True,
             [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]], [[2] * 4] * 4]))
    elif edit == "names":
        role = draw(st.sampled_from(["depth", "color", "labels"]))
        meta[role] = draw(st.sampled_from([*SPECIAL, "../../etc/passwd", "f.json", "/dev/zero",
                                           "", "missing.png", "f_color.png", "f_depth.png"]))
    if edit in ("meta", "names"):
        try:
            files["f.json"] = json.dumps(meta).encode()
        except ValueError:
            files["f.json"] = json.dumps(meta, allow_nan=True).encode()
        if draw(st.integers(0, 9)) == 0:
            files["f.json"] = draw(mutated(files["f.json"] + draw(st.sampled_from(
                HOSTILE_TOKENS))))
    given = ["f.json"]
    if edit == "given":
        given = draw(st.lists(st.sampled_from(["f.json", "f_depth.png", "f_color.png",
                                               "@dev_zero.png", "@fifo.png", "f.json"]),
                              min_size=1, max_size=4))
    return _case("image", edit, files, given)


def _case(kind: str, how: str, files: dict[str, bytes], given: list[str]) -> Case:
    data = {"files": {n: base64.b64encode(b).decode() for n, b in files.items()},
            "given": given}
    return Case(kind, how, json.dumps(data).encode())


def cloud_cases() -> st.SearchStrategy[Case]:
    return _cloud()


def image_cases() -> st.SearchStrategy[Case]:
    return _frame()


# ---------------------------------------------------------------------- the worker's side
def run_media_case(case: Case, folder: Path, camera: Any) -> int:
    """Write the case's files (and its special paths) and read them as ``semmem perceive
    FILES`` does; returns 0 (a refusal raises)."""
    import shutil

    from semmem.perception.sources import frame_from_files

    if folder.exists():
        shutil.rmtree(folder)
    folder.mkdir()
    spec = json.loads(case.data)
    for name, data in spec["files"].items():
        (folder / name).write_bytes(base64.b64decode(data))
    for name in {*spec["given"], *_named(folder)}:
        _special(folder, name)
    frame_from_files([folder / n for n in spec["given"]], camera)
    return 0


def _named(folder: Path) -> list[str]:
    meta = folder / "f.json"
    if not meta.exists():
        return []
    try:
        data = json.loads(meta.read_bytes())
    except (ValueError, UnicodeDecodeError):
        return []
    if not isinstance(data, dict):
        return []
    return [str(v) for v in data.values() if isinstance(v, str) and v.startswith("@")]


def _special(folder: Path, name: str) -> None:
    """Make the special file a case names (``@fifo``: a FIFO nobody writes to …)."""
    if not name.startswith("@") or os.path.lexists(folder / name):
        return
    path = folder / name
    kind = name[1:].split(".", 1)[0]
    if kind == "dev_zero":
        path.symlink_to("/dev/zero")
    elif kind == "fifo":
        os.mkfifo(path)
    elif kind == "folder":
        path.mkdir()
    elif kind == "loop":
        path.symlink_to(name)
    elif kind == "self":
        path.symlink_to("f.json")
