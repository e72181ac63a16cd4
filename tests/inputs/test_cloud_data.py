"""semmem's own point-cloud decoder (semmem/inputs/cloud_data.py): the same points, colours and
labels as open3d reads from the files open3d writes, in every format and encoding; LZF as
liblzf writes it; and hostile bodies refused as bad input, never a crash (the fuzz campaign's
XYZ file cut in a number, which made open3d abort the process, among them)."""

from __future__ import annotations

import base64
import json
import struct
from pathlib import Path

import numpy as np
import pytest

from semmem.errors import BadInputError
from semmem.inputs.cloud_data import lzf_decompress
from semmem.perception.clouds import read_cloud
from tests.conftest import DATA

o3d = pytest.importorskip("open3d")
FOUND = DATA / "fuzz" / "found" / "cloud" / "664dbe0d98c8242c.case"
RNG = np.random.default_rng(29)
POINTS = RNG.normal(size=(300, 3)).astype(np.float32)
COLOURS = RNG.integers(0, 256, size=(300, 3)).astype(np.uint8)
LABELS = RNG.integers(0, 9, size=(300, 1)).astype(np.int32)
WRITTEN = [("pcd", False, False), ("pcd", True, False), ("pcd", False, True),
           ("ply", False, False), ("ply", True, False), ("xyz", True, False),
           ("xyzrgb", True, False), ("xyzn", True, False), ("pts", True, False)]


@pytest.mark.parametrize(("suffix", "ascii_", "compressed"), WRITTEN)
def test_reads_what_open3d_reads(tmp_path: Path, suffix: str, ascii_: bool,
                                 compressed: bool) -> None:
    cloud = o3d.t.geometry.PointCloud(o3d.core.Tensor(POINTS))
    float_colours = suffix in ("xyzrgb", "pts")  # open3d writes those from float colours
    cloud.point.colors = o3d.core.Tensor((COLOURS / 255).astype(np.float32) if float_colours
                                         else COLOURS)
    if suffix == "pcd":
        cloud.point.label = o3d.core.Tensor(LABELS)
    if suffix == "xyzn":
        cloud.point.normals = o3d.core.Tensor(POINTS)
    path = tmp_path / f"cloud.{suffix}"
    o3d.t.io.write_point_cloud(str(path), cloud, write_ascii=ascii_, compressed=compressed)
    reference = o3d.t.io.read_point_cloud(str(path))
    mine = read_cloud(path)
    np.testing.assert_allclose(mine.points, reference.point.positions.numpy(), atol=1e-4)
    if "colors" in reference.point:
        raw = reference.point.colors.numpy()
        expected = raw.astype(np.float64) * (255.0 if raw.dtype.kind == "f" else 1.0)
        assert mine.colours is not None
        np.testing.assert_allclose(mine.colours, expected, atol=1.0)
    else:
        assert mine.colours is None
    if suffix == "pcd":
        assert mine.labels is not None
        np.testing.assert_array_equal(mine.labels, LABELS.reshape(-1))


def test_lzf_references_that_overlap_repeat_their_pattern() -> None:
    # a literal "ab", then a reference of length 6 at distance 2: "ababab" more
    packed = bytes([1]) + b"ab" + bytes([(4 << 5) | 0, 1])
    assert lzf_decompress(packed, 8, "c.pcd") == b"abababab"
    # a long reference (length byte) at distance 1
    packed = bytes([0]) + b"x" + bytes([(7 << 5), 3, 0])
    assert lzf_decompress(packed, 1 + 7 + 3 + 2, "c.pcd") == b"x" * 13


@pytest.mark.parametrize(("packed", "size", "why"), [
    (bytes([(1 << 5), 0]), 3, "refers before its start"),
    (bytes([5]) + b"ab", 6, "cut in a literal run"),
    (bytes([0]) + b"a" + bytes([(7 << 5)]), 10, "cut in a reference"),
    (bytes([1]) + b"ab", 3, "of 2 bytes where its header says 3"),
])
def test_lzf_that_lies_is_refused(packed: bytes, size: int, why: str) -> None:
    with pytest.raises(BadInputError, match=why):
        lzf_decompress(packed, size, "c.pcd")


def _compressed_pcd(path: Path, columns: bytes, packed: bytes, points: int) -> Path:
    path.write_bytes(b"VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\n"
                     + f"WIDTH {points}\nHEIGHT 1\nPOINTS {points}\nDATA binary_compressed\n"
                     .encode() + struct.pack("<II", len(packed), len(columns)) + packed)
    return path


def test_a_compressed_pcd_is_read_field_by_field(tmp_path: Path) -> None:
    points = np.arange(12, dtype="<f4").reshape(4, 3)
    columns = b"".join(points[:, i].tobytes() for i in range(3))
    literal = b"".join(bytes([len(columns[i:i + 32]) - 1]) + columns[i:i + 32]
                       for i in range(0, len(columns), 32))
    cloud = read_cloud(_compressed_pcd(tmp_path / "c.pcd", columns, literal, 4))
    np.testing.assert_array_equal(cloud.points, points)


def test_a_ply_with_faces_before_its_vertices(tmp_path: Path) -> None:
    head = ("ply\nformat {fmt} 1.0\nelement face 2\nproperty list uchar int vertex_indices\n"
            "element vertex 3\nproperty float x\nproperty float y\nproperty float z\n"
            "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n")
    text = tmp_path / "a.ply"
    text.write_text(head.format(fmt="ascii") + "3 0 1 2\n2 0 1\n" +
                    "0 0 1 255 0 0\n1 0 1 0 255 0\n0 1 1 0 0 255\n")
    binary = tmp_path / "b.ply"
    faces = struct.pack("<B3i", 3, 0, 1, 2) + struct.pack("<B2i", 2, 0, 1)
    vertices = b"".join(struct.pack("<3f3B", *p) for p in [(0, 0, 1, 255, 0, 0),
                                                           (1, 0, 1, 0, 255, 0),
                                                           (0, 1, 1, 0, 0, 255)])
    binary.write_bytes(head.format(fmt="binary_little_endian").encode() + faces + vertices)
    for path in (text, binary):
        cloud = read_cloud(path)
        np.testing.assert_array_equal(cloud.points, [[0, 0, 1], [1, 0, 1], [0, 1, 1]])
        assert cloud.colours is not None
        np.testing.assert_array_equal(cloud.colours, 255 * np.eye(3))


@pytest.mark.parametrize(("name", "body", "why"), [
    ("a.xyz", b"1 2 3\n4 5 six\n", r"holds b'six' where a number was expected"),
    ("a.xyz", b"1 2 3\n4 5\n", "has 2 values on its point 2; expected 3"),
    ("a.xyz", b"1 2 3\n4 5 6.", None),  # cut after a dot: still a number
    ("a.xyz", b"1 2 3\n4 5 6e", "where a number was expected"),
    ("a.xyz", b"\n\n", "holds no points"),
    ("a.pts", b"3\n1.000 2.000 3.000\n4.000 5.000 6.000\n",
     "holds 2 points; its first line says 3"),
    ("a.ply", b"ply\nformat ascii 1.0\nelement vertex 2\nproperty float x\nproperty float y\n"
              b"end_header\n1 2\n3 4\n", "has no z field"),
    ("a.pcd", b"VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\n"
              b"HEIGHT 1\nPOINTS 2\nDATA ascii\n1 2 3\n4 5 nope\n", "where a number"),
])
def test_bodies_that_do_not_hold_points_are_refused(tmp_path: Path, name: str, body: bytes,
                                                    why: str | None) -> None:
    path = tmp_path / name
    path.write_bytes(body)
    if why is None:
        assert len(read_cloud(path).points) == 2
        return
    with pytest.raises(BadInputError, match=why):
        read_cloud(path)


def test_every_cut_of_the_file_that_crashed_open3d_is_read_or_refused(tmp_path: Path) -> None:
    case = json.loads(FOUND.read_bytes())
    data = base64.b64decode(case["files"]["cloud.xyz"])
    path = tmp_path / "cloud.xyz"
    outcomes = {"read": 0, "refused": 0}
    for end in range(0, len(data) + 1, 7):
        path.write_bytes(data[:end])
        try:
            read_cloud(path)
            outcomes["read"] += 1
        except BadInputError:
            outcomes["refused"] += 1
    assert outcomes["read"] > 0 and outcomes["refused"] > 0, outcomes


def test_pcl_padding_fields_may_share_their_name(tmp_path: Path) -> None:
    path = tmp_path / "padded.pcd"
    path.write_bytes(b"VERSION 0.7\nFIELDS x y z _ _\nSIZE 4 4 4 1 1\nTYPE F F F U U\n"
                     b"COUNT 1 1 1 4 4\nWIDTH 2\nHEIGHT 1\nPOINTS 2\nDATA binary\n"
                     + struct.pack("<3f8B", 1, 2, 3, *range(8))
                     + struct.pack("<3f8B", 4, 5, 6, *range(8)))
    np.testing.assert_array_equal(read_cloud(path).points, [[1, 2, 3], [4, 5, 6]])


def test_a_property_named_twice_is_refused(tmp_path: Path) -> None:
    path = tmp_path / "twice.ply"
    path.write_bytes(b"ply\nformat ascii 1.0\nelement vertex 1\nproperty float x\n"
                     b"property float x\nproperty float z\nend_header\n1 2 3\n")
    with pytest.raises(BadInputError, match="names the property 'x' of its vertex element "
                                            "twice"):
        read_cloud(path)
