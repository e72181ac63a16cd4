"""Point-cloud files, read by semmem itself: the header checked against the file's size
before anything is allocated, the body decoded by ``semmem.inputs.cloud_data``.

A PCD or PLY header says how many points follow, and a reader allocates that many before it
reads them: a header that claims 3.5 billion points costs gigabytes. Here the header is parsed
and held against the file's size: a binary body must have ``points x bytes a point`` bytes, an
ASCII body at least two bytes a value (a digit and a separator), a compressed PCD the sizes
its block header gives; no file may claim more than ``MAX_CLOUD_POINTS`` points. A ``.pts``
file's first line (a count) is checked the same way; XYZ files claim nothing.

(open3d's readers are not used: a hostile file made them abort the process — an XYZ file cut
in the middle of a number corrupted the heap, ``malloc(): invalid size``, found by the
fuzzing campaign of issue 29; what semmem parses itself cannot crash it.)

``read_cloud_bytes`` reads the file through ``semmem.inputs.reading`` (size bounded, a FIFO
waited for a while, a device, a folder or a socket refused at once) and parses its header.
"""

from __future__ import annotations

import struct
from dataclasses import dataclass
from pathlib import Path

from semmem.errors import BadInputError, LimitError
from semmem.inputs.limits import MAX_CLOUD_BYTES, MAX_CLOUD_POINTS
from semmem.inputs.reading import file_kind, read_input

HEADER_BYTES = 64 * 1024
"""The most bytes a PCD or PLY header may take."""
CLOUD_SUFFIXES = (".pcd", ".ply", ".xyz", ".xyzrgb", ".xyzn", ".pts")
PCD_SIZES = {"I": (1, 2, 4, 8), "U": (1, 2, 4, 8), "F": (4, 8)}
PLY_TYPES = {"char": ("i", 1), "uchar": ("u", 1), "int8": ("i", 1), "uint8": ("u", 1),
             "short": ("i", 2), "ushort": ("u", 2), "int16": ("i", 2), "uint16": ("u", 2),
             "int": ("i", 4), "uint": ("u", 4), "int32": ("i", 4), "uint32": ("u", 4),
             "float": ("f", 4), "float32": ("f", 4), "double": ("f", 8), "float64": ("f", 8)}


@dataclass(frozen=True)
class Field:
    """One value of a point: its name, NumPy kind (``f``, ``i``, ``u``), bytes and count; a
    PLY list property has ``count`` 0, the kind and size of its count's type, and its items'
    in ``item_kind`` and ``item_size``."""

    name: str
    kind: str
    size: int
    count: int = 1
    item_kind: str = ""
    item_size: int = 0


@dataclass(frozen=True)
class Element:
    """A PLY element: its name, how many, its properties."""

    name: str
    count: int
    fields: tuple[Field, ...]


@dataclass(frozen=True)
class CloudHeader:
    """What a cloud file's header says.

    Attributes:
        format: ``pcd``, ``ply``, ``xyz`` (also ``.xyzrgb``, ``.xyzn``) or ``pts``.
        encoding: PCD ``ascii``, ``binary``, ``binary_compressed``; PLY ``ascii``,
            ``binary_little_endian``, ``binary_big_endian``; ``text`` for XYZ and PTS.
        points: the points it claims (0: as many as the text holds).
        width, height: an organised PCD's grid (None otherwise).
        fields: the values of a point (PCD; a PLY's vertex properties).
        elements: a PLY's elements, in file order.
        body: where the body starts.
        suffix: the file's suffix, lowercase.
    """

    format: str
    encoding: str
    points: int
    body: int
    suffix: str
    width: int | None = None
    height: int | None = None
    fields: tuple[Field, ...] = ()
    elements: tuple[Element, ...] = ()


def read_cloud_bytes(path: str | Path, what: str = "point cloud file"
                     ) -> tuple[bytes, CloudHeader]:
    """The bytes of the cloud file ``path`` and its checked header.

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
                            f".xyzrgb, .xyzn or .pts file, got {suffix or 'no suffix'}")
    file_kind(source, what)
    data = read_input(source, what, MAX_CLOUD_BYTES)
    return data, check_cloud_header(data[:HEADER_BYTES], len(data), suffix, str(source))


def check_cloud_header(head: bytes, size: int, suffix: str, name: str) -> CloudHeader:
    """Parse the header at the start of ``head`` and hold it against the file's ``size``.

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
    return CloudHeader("xyz", "text", 0, 0, suffix)


def _bad(name: str, kind: str, why: str) -> BadInputError:
    return BadInputError(f"cannot read the point cloud {name!r}: its {kind} header {why}",
                         hint=f"check that it is a whole {kind} file")


def _points(count: int, name: str, kind: str) -> int:
    if count > MAX_CLOUD_POINTS:
        raise LimitError(f"cannot read the point cloud {name!r}: its {kind} header claims "
                         f"{count:,} points; at most {MAX_CLOUD_POINTS:,} are read",
                         hint="thin it out (a voxel grid) or crop it to the workspace")
    return count


def _lines(head: bytes, end: str, name: str, kind: str) -> tuple[list[str], int]:
    """The header's lines up to the one starting with ``end``, and the body's offset."""
    lines: list[str] = []
    offset = 0
    while True:
        stop = head.find(b"\n", offset)
        if stop < 0:
            raise _bad(name, kind, f"has no {end} line within its first "
                                   f"{HEADER_BYTES // 1024} KiB")
        raw = head[offset:stop].rstrip(b"\r")
        offset = stop + 1
        try:
            line = raw.decode("ascii").strip()
        except UnicodeDecodeError:
            raise _bad(name, kind, f"has a line that is not ASCII text: {raw[:40]!r}") from None
        lines.append(line)
        if line.split(" ", 1)[0] == end:
            return lines, offset


def _int(text: str, name: str, kind: str, field: str) -> int:
    try:
        value = int(text)
    except ValueError:
        raise _bad(name, kind, f"gives {field} {text[:40]!r}; expected a whole number") from None
    if value < 0:
        raise _bad(name, kind, f"gives {field} {value}; expected 0 or more")
    return value


# ---------------------------------------------------------------------- PCD
def _pcd(head: bytes, size: int, name: str) -> CloudHeader:
    lines, body = _lines(head, "DATA", name, "PCD")
    values: dict[str, list[str]] = {}
    for line in lines:
        if not line or line.startswith("#"):
            continue
        key, *rest = line.split()
        values[key.upper()] = rest
    names = values.get("FIELDS", [])
    sizes = [_int(v, name, "PCD", "SIZE") for v in values.get("SIZE", [])]
    types = [t.upper() for t in values.get("TYPE", [])]
    counts = [_int(v, name, "PCD", "COUNT") for v in values.get("COUNT", ["1"] * len(names))]
    if not names or not (len(names) == len(sizes) == len(types) == len(counts)):
        raise _bad(name, "PCD", f"gives {len(names)} FIELDS, {len(sizes)} SIZE, {len(types)} "
                                f"TYPE and {len(counts)} COUNT values; expected one of each "
                                "per field")
    named = [n for n in names if n != "_"]  # PCL's padding fields are all called _
    if len(set(named)) != len(named):
        raise _bad(name, "PCD", f"names a field twice: {' '.join(names)}")
    names = [n if n != "_" else f"_{i}" for i, n in enumerate(names)]
    fields = []
    for field, width, kind, count in zip(names, sizes, types, counts, strict=True):
        if width not in PCD_SIZES.get(kind, ()):
            raise _bad(name, "PCD", f"gives the field {field!r} TYPE {kind} with SIZE {width}; "
                                    "expected I or U of 1, 2, 4 or 8 bytes, F of 4 or 8")
        if count < 1:
            raise _bad(name, "PCD", f"gives the field {field!r} COUNT {count}; expected 1 or "
                                    "more")
        fields.append(Field(field, kind.lower(), width, count))
    if "WIDTH" not in values:
        raise _bad(name, "PCD", "has no WIDTH line")
    width = _int((values["WIDTH"] or [""])[0], name, "PCD", "WIDTH")
    height = _int((values.get("HEIGHT") or ["1"])[0], name, "PCD", "HEIGHT")
    points = _int((values.get("POINTS") or [str(width * height)])[0], name, "PCD", "POINTS")
    if points != width * height:
        raise _bad(name, "PCD", f"gives POINTS {points:,} but WIDTH x HEIGHT {width:,} x "
                                f"{height:,}; expected them equal")
    _points(points, name, "PCD")
    data = (values.get("DATA") or [""])[0].lower()
    per_point = sum(f.size * f.count for f in fields)
    left = size - body
    if data == "binary":
        needed = points * per_point
    elif data == "ascii":
        needed = points * 2 * sum(f.count for f in fields) - (1 if points else 0)
    elif data == "binary_compressed":
        if left < 8 or len(head) < body + 8:
            raise _bad(name, "PCD", "says DATA binary_compressed, and no block sizes follow")
        packed, unpacked = struct.unpack("<II", head[body:body + 8])
        if unpacked != points * per_point:
            raise _bad(name, "PCD", f"claims {unpacked:,} bytes uncompressed; {points:,} points "
                                    f"of {per_point} bytes are {points * per_point:,}")
        needed = 8 + packed
    else:
        raise _bad(name, "PCD", f"gives DATA {data or 'nothing'!r}; expected ascii, binary or "
                                "binary_compressed")
    if needed > left:
        raise _bad(name, "PCD", f"claims {points:,} points, {needed:,} bytes of {data} data, "
                                f"and the file holds {left:,} after it")
    return CloudHeader("pcd", data, points, body, ".pcd", width=width, height=height,
                       fields=tuple(fields))


# ---------------------------------------------------------------------- PLY
def _ply(head: bytes, size: int, name: str) -> CloudHeader:
    if not head.startswith(b"ply"):
        raise _bad(name, "PLY", "does not start with 'ply'")
    lines, body = _lines(head, "end_header", name, "PLY")
    fmt = ""
    elements: list[Element] = []
    for line in lines[1:]:
        words = line.split()
        if not words or words[0] in ("comment", "obj_info", "end_header"):
            continue
        if words[0] == "format" and len(words) >= 2:
            fmt = words[1]
        elif words[0] == "element" and len(words) == 3:
            elements.append(Element(words[1], _int(words[2], name, "PLY",
                                                   f"element {words[1]}"), ()))
        elif words[0] == "property" and elements:
            last = elements[-1]
            if len(words) == 5 and words[1] == "list":
                if words[2] not in PLY_TYPES or words[3] not in PLY_TYPES:
                    raise _bad(name, "PLY", f"has a list property of types {words[2]!r}, "
                                            f"{words[3]!r}; expected PLY's number types")
                kind, width = PLY_TYPES[words[2]]
                item_kind, item_size = PLY_TYPES[words[3]]
                field = Field(words[4], kind, width, 0, item_kind, item_size)
            elif len(words) == 3 and words[1] in PLY_TYPES:
                kind, width = PLY_TYPES[words[1]]
                field = Field(words[2], kind, width)
            else:
                raise _bad(name, "PLY", f"has the property line {line[:60]!r}; expected "
                                        "'property TYPE NAME' or 'property list T T NAME'")
            if any(f.name == field.name for f in last.fields):
                raise _bad(name, "PLY", f"names the property {field.name!r} of its "
                                        f"{last.name} element twice")
            elements[-1] = Element(last.name, last.count, (*last.fields, field))
        else:
            raise _bad(name, "PLY", f"has the line {line[:60]!r}")
    if fmt not in ("ascii", "binary_little_endian", "binary_big_endian"):
        raise _bad(name, "PLY", f"gives format {fmt or 'nothing'!r}; expected ascii, "
                                "binary_little_endian or binary_big_endian")
    _points(sum(e.count for e in elements), name, "PLY")
    if fmt == "ascii":
        needed = sum(e.count * 2 * max(len(e.fields), 1) for e in elements)
        needed -= 1 if needed else 0
    else:
        needed = sum(e.count * sum(f.size for f in e.fields) for e in elements)
    left = size - body
    if needed > left:
        claims = ", ".join(f"{e.count:,} {e.name}" for e in elements)
        raise _bad(name, "PLY", f"claims {claims}: at least {needed:,} bytes of {fmt} data, "
                                f"and the file holds {left:,} after it")
    vertex = next((e for e in elements if e.name == "vertex"), None)
    return CloudHeader("ply", fmt, vertex.count if vertex else 0, body, ".ply",
                       fields=vertex.fields if vertex else (), elements=tuple(elements))


# ---------------------------------------------------------------------- PTS
def _pts(head: bytes, size: int, name: str) -> CloudHeader:
    first = head.split(b"\n", 1)[0].strip()
    if not first.isdigit():
        return CloudHeader("pts", "text", 0, 0, ".pts")  # no count: points until the end
    count = _points(int(first), name, "PTS")
    left = size - len(first) - 1
    if count * 6 - 1 > left:  # three values of a digit and a separator each
        raise _bad(name, "PTS", f"claims {count:,} points, and the file holds {left:,} bytes "
                                "after that line")
    return CloudHeader("pts", "text", count, head.index(b"\n") + 1 if b"\n" in head
                       else len(head), ".pts")
