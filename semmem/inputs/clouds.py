"""Point-cloud files checked before a reader allocates anything for them.

A PCD or PLY header says how many points follow; a reader (open3d's) allocates that many
before it reads them, so a header that claims 3.5 billion points costs gigabytes and a
``Malloc`` error. Here the header is read and held against the file's size: a binary body
must have ``points x bytes a point`` bytes, an ASCII body at least two bytes a value (a digit
and a separator), a compressed PCD the sizes its block header gives; and no file may claim
more than ``MAX_CLOUD_POINTS`` points. XYZ files (``.xyz``, ``.xyzrgb``, ``.pts``) claim
nothing but a ``.pts`` file's first line, which is checked the same way.

``cloud_file`` gives the path a reader may open: the file itself when it is a regular file,
else (a FIFO, a pipe) its bytes, read through ``semmem.inputs.reading`` with the size limit,
in a temporary file; a device (``/dev/zero``), a folder or a socket is refused at once.
"""

from __future__ import annotations

import contextlib
import stat
import struct
import tempfile
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

from semmem.errors import BadInputError, LimitError, diagnose_os_error
from semmem.inputs.limits import MAX_CLOUD_BYTES, MAX_CLOUD_POINTS, MiB
from semmem.inputs.reading import file_kind, read_input

HEADER_BYTES = 64 * 1024
"""The most bytes a PCD or PLY header may take."""
CLOUD_SUFFIXES = (".pcd", ".ply", ".xyz", ".xyzrgb", ".xyzn", ".pts")
PCD_SIZES = {"I": (1, 2, 4, 8), "U": (1, 2, 4, 8), "F": (4, 8)}
PLY_SIZES = {"char": 1, "uchar": 1, "int8": 1, "uint8": 1, "short": 2, "ushort": 2,
             "int16": 2, "uint16": 2, "int": 4, "uint": 4, "int32": 4, "uint32": 4,
             "float": 4, "float32": 4, "double": 8, "float64": 8}


@dataclass(frozen=True)
class CloudHeader:
    """What a cloud file's header claims: points, and the grid of an organised PCD."""

    points: int
    width: int | None = None
    height: int | None = None


@contextlib.contextmanager
def cloud_file(path: str | Path,
               what: str = "point cloud file") -> Iterator[tuple[Path, CloudHeader]]:
    """A regular file holding the cloud of ``path`` and what its header claims, checked.

    Raises:
        BadInputError: missing, a folder, a device, a socket, a FIFO nobody writes to, an
            unknown suffix, a header that does not parse or claims more than the file holds.
        LimitError: larger than ``MAX_CLOUD_BYTES`` or more than ``MAX_CLOUD_POINTS`` points.
        FileSystemError: permissions or I/O, diagnosed.
    """
    source = Path(path)
    suffix = source.suffix.lower()
    if suffix not in CLOUD_SUFFIXES:
        raise BadInputError(f"cannot read {what} {str(source)!r}: expected a .pcd, .ply, .xyz, "
                            f".xyzrgb or .pts file, got {suffix or 'no suffix'}")
    info = file_kind(source, what)
    if stat.S_ISREG(info.st_mode):
        if info.st_size > MAX_CLOUD_BYTES:
            raise _too_large(source, what)
        try:
            with open(source, "rb") as handle:
                head = handle.read(HEADER_BYTES)
        except OSError as exc:
            raise diagnose_os_error(exc, source, f"read the {what}") from None
        yield source, check_cloud_header(head, info.st_size, suffix, str(source))
        return
    data = read_input(source, what, MAX_CLOUD_BYTES)  # a FIFO or a pipe: waited for, bounded
    header = check_cloud_header(data[:HEADER_BYTES], len(data), suffix, str(source))
    with tempfile.TemporaryDirectory(prefix="semmem-cloud-") as folder:
        copy = Path(folder) / f"cloud{suffix}"
        copy.write_bytes(data)
        del data
        yield copy, header


def _too_large(source: Path, what: str) -> LimitError:
    return LimitError(f"cannot read {what} {str(source)!r}: it is larger than "
                      f"{MAX_CLOUD_BYTES // MiB} MiB, the limit for {what}s",
                      hint="thin it out (a voxel grid) or crop it to the workspace")


def check_cloud_header(head: bytes, size: int, suffix: str, name: str) -> CloudHeader:
    """Hold the header at the start of ``head`` against the file's ``size``.

    Raises:
        BadInputError: the header does not parse, or claims more than ``size`` bytes hold.
        LimitError: it claims more than ``MAX_CLOUD_POINTS`` points.
    """
    if suffix == ".pcd":
        return _pcd(head, size, name)
    if suffix == ".ply":
        return _ply(head, size, name)
    if suffix == ".pts":
        return _pts(head, size, name)
    return CloudHeader(points=0)


def _bad(name: str, kind: str, why: str) -> BadInputError:
    return BadInputError(f"cannot read the point cloud {name!r}: its {kind} header {why}",
                         hint=f"check that it is a whole {kind} file")


def _points(count: int, name: str, kind: str) -> int:
    if count > MAX_CLOUD_POINTS:
        raise LimitError(f"cannot read the point cloud {name!r}: its {kind} header claims "
                         f"{count:,} points; at most {MAX_CLOUD_POINTS:,} are read",
                         hint="thin it out (a voxel grid) or crop it to the workspace")
    return count


def _lines(head: bytes, end: bytes, name: str, kind: str) -> tuple[list[str], int]:
    """The header's lines up to the one starting with ``end``, and the body's offset."""
    lines: list[str] = []
    offset = 0
    while True:
        stop = head.find(b"\n", offset)
        if stop < 0:
            raise _bad(name, kind, f"has no {end.decode().strip()} line within its first "
                                   f"{HEADER_BYTES // 1024} KiB")
        raw = head[offset:stop].rstrip(b"\r")
        offset = stop + 1
        try:
            line = raw.decode("ascii").strip()
        except UnicodeDecodeError:
            raise _bad(name, kind, f"has a line that is not ASCII text: {raw[:40]!r}") from None
        lines.append(line)
        if line.split(" ", 1)[0] == end.decode().strip():
            return lines, offset


def _int(text: str, name: str, kind: str, field: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise _bad(name, kind, f"gives {field} {text[:40]!r}; expected a whole number") from None
    if value < 0:
        raise _bad(name, kind, f"gives {field} {value}; expected 0 or more")
    return value


def _pcd(head: bytes, size: int, name: str) -> CloudHeader:
    lines, body = _lines(head, b"DATA", name, "PCD")
    fields: dict[str, list[str]] = {}
    for line in lines:
        if not line or line.startswith("#"):
            continue
        key, *values = line.split()
        fields[key.upper()] = values
    names = fields.get("FIELDS", [])
    sizes = [_int(v, name, "PCD", "SIZE") for v in fields.get("SIZE", [])]
    types = [t.upper() for t in fields.get("TYPE", [])]
    counts = [_int(v, name, "PCD", "COUNT") for v in fields.get("COUNT", ["1"] * len(names))]
    if not names or not (len(names) == len(sizes) == len(types) == len(counts)):
        raise _bad(name, "PCD", f"gives {len(names)} FIELDS, {len(sizes)} SIZE, {len(types)} "
                                f"TYPE and {len(counts)} COUNT values; expected one of each "
                                "per field")
    for field, width, kind in zip(names, sizes, types, strict=True):
        if width not in PCD_SIZES.get(kind, ()):
            raise _bad(name, "PCD", f"gives the field {field!r} TYPE {kind} with SIZE {width}; "
                                    "expected I or U of 1, 2, 4 or 8 bytes, F of 4 or 8")
    width = _int(_one(fields, "WIDTH", name), name, "PCD", "WIDTH")
    height = _int((fields.get("HEIGHT") or ["1"])[0], name, "PCD", "HEIGHT")
    points = _int((fields.get("POINTS") or [str(width * height)])[0], name, "PCD", "POINTS")
    if points != width * height:
        raise _bad(name, "PCD", f"gives POINTS {points:,} but WIDTH x HEIGHT {width:,} x "
                                f"{height:,}; expected them equal")
    _points(points, name, "PCD")
    data = (fields.get("DATA") or [""])[0].lower()
    values = sum(counts)
    point_bytes = sum(w * c for w, c in zip(sizes, counts, strict=True))
    left = size - body
    if data == "binary":
        needed = points * point_bytes
    elif data == "ascii":
        needed = points * 2 * values - (1 if points else 0)
    elif data == "binary_compressed":
        if left < 8:
            raise _bad(name, "PCD", "says DATA binary_compressed, and no block sizes follow")
        packed, unpacked = struct.unpack("<II", head[body:body + 8]) if len(head) >= body + 8 \
            else (0, 0)
        if unpacked != points * point_bytes:
            raise _bad(name, "PCD", f"claims {unpacked:,} bytes uncompressed; {points:,} points "
                                    f"of {point_bytes} bytes are {points * point_bytes:,}")
        needed = 8 + packed
    else:
        raise _bad(name, "PCD", f"gives DATA {data or 'nothing'!r}; expected ascii, binary or "
                                "binary_compressed")
    if needed > left:
        raise _bad(name, "PCD", f"claims {points:,} points, {needed:,} bytes of {data} data, "
                                f"and the file holds {left:,} after it")
    return CloudHeader(points=points, width=width, height=height)


def _one(fields: dict[str, list[str]], key: str, name: str) -> str:
    values = fields.get(key)
    if not values:
        raise _bad(name, "PCD", f"has no {key} line")
    return values[0]


def _ply(head: bytes, size: int, name: str) -> CloudHeader:
    if not head.startswith(b"ply"):
        raise _bad(name, "PLY", "does not start with 'ply'")
    lines, body = _lines(head, b"end_header", name, "PLY")
    fmt = ""
    elements: list[tuple[str, int, int, int]] = []  # name, count, least bytes, values
    for line in lines[1:]:
        words = line.split()
        if not words or words[0] in ("comment", "obj_info", "end_header"):
            continue
        if words[0] == "format" and len(words) >= 2:
            fmt = words[1]
        elif words[0] == "element" and len(words) == 3:
            elements.append((words[1], _int(words[2], name, "PLY", f"element {words[1]}"), 0,
                             0))
        elif words[0] == "property" and elements:
            element, count, least, values = elements[-1]
            if len(words) == 5 and words[1] == "list":
                width = PLY_SIZES.get(words[2])
                if width is None or words[3] not in PLY_SIZES:
                    raise _bad(name, "PLY", f"has a list property of types {words[2]!r}, "
                                            f"{words[3]!r}; expected PLY's number types")
                elements[-1] = (element, count, least + width, values + 1)
            elif len(words) == 3 and words[1] in PLY_SIZES:
                elements[-1] = (element, count, least + PLY_SIZES[words[1]], values + 1)
            else:
                raise _bad(name, "PLY", f"has the property line {line[:60]!r}; expected "
                                        "'property TYPE NAME' or 'property list T T NAME'")
        else:
            raise _bad(name, "PLY", f"has the line {line[:60]!r}")
    if fmt not in ("ascii", "binary_little_endian", "binary_big_endian"):
        raise _bad(name, "PLY", f"gives format {fmt or 'nothing'!r}; expected ascii, "
                                "binary_little_endian or binary_big_endian")
    total = sum(count for _, count, _, _ in elements)
    _points(total, name, "PLY")
    if fmt == "ascii":
        needed = sum(count * 2 * max(values, 1) for _, count, _, values in elements)
        needed -= 1 if needed else 0
    else:
        needed = sum(count * least for _, count, least, _ in elements)
    left = size - body
    if needed > left:
        claims = ", ".join(f"{count:,} {element}" for element, count, _, _ in elements)
        raise _bad(name, "PLY", f"claims {claims}: at least {needed:,} bytes of {fmt} data, "
                                f"and the file holds {left:,} after it")
    vertices = next((count for element, count, _, _ in elements if element == "vertex"), 0)
    return CloudHeader(points=vertices)


def _pts(head: bytes, size: int, name: str) -> CloudHeader:
    first = head.split(b"\n", 1)[0].strip()
    if not first.isdigit():
        return CloudHeader(points=0)  # no count: points until the end
    count = _points(int(first), name, "PTS")
    left = size - len(first) - 1
    if count * 6 - 1 > left:  # three values of a digit and a separator each
        raise _bad(name, "PTS", f"claims {count:,} points, and the file holds {left:,} bytes "
                                "after that line")
    return CloudHeader(points=count)
