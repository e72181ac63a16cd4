"""The bodies of point-cloud files decoded by semmem itself, with NumPy, after their headers
were checked (``semmem.inputs.clouds``): PCD (ascii, binary, binary_compressed), PLY (ascii,
binary little and big endian), XYZ (``.xyz``, ``.xyzrgb``, ``.xyzn``) and PTS.

Every count and offset is checked before it is used, so a file that lies about its body (cut
short, a wrong size, a block that decompresses to more or less than it says) is refused with
``BadInputError`` naming the file and what is wrong; nothing here can crash the process (the
reason open3d's readers are not used: see ``semmem.inputs.clouds``).

What comes back (``CloudData``): the points ``(N, 3)`` as float64 in the file's units, the
colours ``(N, 3)`` as sRGB 0..255 when the file has them (PCD ``rgb``/``rgba`` packed or
``r g b`` fields; PLY ``red green blue``; ``.xyzrgb`` in 0..1; PTS in 0..255), and per-point
``label`` values when the file has a ``label`` field.
"""

from __future__ import annotations

import re
import warnings
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from semmem.errors import BadInputError
from semmem.inputs.clouds import CloudHeader, Element, Field

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class CloudData:
    """The decoded points of a cloud file (see the module's docstring)."""

    points: FloatArray
    colours: FloatArray | None
    labels: NDArray[np.int64] | None


def decode_cloud(data: bytes, header: CloudHeader, name: str) -> CloudData:
    """Decode the body of the cloud file ``name`` whose bytes are ``data``.

    Raises:
        BadInputError: the body does not hold what the header says, a value is not a number,
            or it holds no x, y and z.
    """
    if header.format == "pcd":
        columns = _pcd_columns(data, header, name)
    elif header.format == "ply":
        columns = _ply_columns(data, header, name)
    elif header.format == "pts":
        return _pts(data, header, name)
    else:
        return _xyz(data, header.suffix, name)
    return _from_columns(columns, name, "PCD" if header.format == "pcd" else "PLY")


def _bad(name: str, kind: str, why: str) -> BadInputError:
    return BadInputError(f"cannot read the {kind} file {name!r}: {why}",
                         hint="check that it is a whole point cloud file")


# ---------------------------------------------------------------------- columns
def _from_columns(columns: dict[str, NDArray[np.generic]], name: str, kind: str) -> CloudData:
    missing = [axis for axis in "xyz" if axis not in columns]
    if missing:
        raise _bad(name, kind, f"has no {' and no '.join(missing)} field; expected x, y and z")
    points = np.column_stack([np.asarray(columns[a], np.float64).reshape(-1) for a in "xyz"])
    colours = None
    for packed in ("rgb", "rgba"):
        if packed in columns:
            raw = np.ascontiguousarray(columns[packed]).reshape(-1)
            if raw.dtype.itemsize != 4:
                raise _bad(name, kind, f"has a {packed} field of {raw.dtype.itemsize} bytes; "
                                       "expected 4 (packed 8-bit red, green, blue)")
            value = raw.view(np.uint32)
            colours = np.column_stack([(value >> s) & 0xFF for s in (16, 8, 0)]).astype(
                np.float64)
            break
    else:
        for names in (("r", "g", "b"), ("red", "green", "blue")):
            if all(n in columns for n in names):
                channels = [np.asarray(columns[n]) for n in names]
                colours = np.column_stack([c.reshape(-1) for c in channels]).astype(np.float64)
                if channels[0].dtype.kind == "f":
                    colours *= 255.0
                break
    labels = None
    if "label" in columns:
        raw_labels = np.asarray(columns["label"]).reshape(-1)
        if raw_labels.dtype.kind == "f" and not np.all(np.isfinite(raw_labels)):
            raise _bad(name, kind, "has labels that are not finite numbers")
        labels = raw_labels.astype(np.int64)
    return CloudData(points, colours, labels)


def _dtype(fields: tuple[Field, ...], order: str) -> np.dtype[np.void]:
    return np.dtype([(f.name, f"{order}{f.kind}{f.size}", (f.count,) if f.count > 1 else ())
                     for f in fields])


def _structured(body: bytes, fields: tuple[Field, ...], count: int, order: str, name: str,
                kind: str) -> dict[str, NDArray[np.generic]]:
    dtype = _dtype(fields, order)
    needed = count * dtype.itemsize
    if len(body) < needed:
        raise _bad(name, kind, f"holds {len(body):,} bytes of points; {count:,} points of "
                               f"{dtype.itemsize} bytes need {needed:,}")
    table = np.frombuffer(body, dtype=dtype, count=count)
    return {f.name: table[f.name] for f in fields}


def _numbers(text: bytes, name: str, kind: str) -> FloatArray:
    """The numbers of a text body, parsed in C without a list of its words (a 512 MiB body
    would make one of gigabytes)."""
    if not text.strip():  # (NumPy reads white space alone as [-1.0])
        return np.empty(0, np.float64)
    with warnings.catch_warnings():
        warnings.simplefilter("error")  # older NumPy warns where newer raises
        try:
            return np.fromstring(text, dtype=np.float64, sep=" ")
        except (ValueError, DeprecationWarning):
            pass
    bad = next((m.group() for m in re.finditer(rb"\S+", text) if not _is_number(m.group())),
               b"?")
    raise _bad(name, kind, f"holds {bad[:40]!r} where a number was expected")


def _is_number(token: bytes) -> bool:
    try:
        float(token)
    except ValueError:
        return False
    return True


def _typed(values: FloatArray, field: Field) -> NDArray[np.generic]:
    """ASCII values as the field's type says (a packed F4 ``rgb`` keeps its bits)."""
    if field.kind == "f":
        return values.astype(f"f{field.size}")
    if not np.all(np.isfinite(values)) or np.any(values != np.round(values)):
        return values.astype(np.float64)  # not integers: kept as they are, then checked
    return values.astype(np.int64).astype(f"{field.kind}{field.size}")


# ---------------------------------------------------------------------- PCD
def _pcd_columns(data: bytes, header: CloudHeader, name: str) -> dict[str, NDArray[np.generic]]:
    body = data[header.body:]
    fields, points = header.fields, header.points
    if header.encoding == "binary":
        return _structured(body, fields, points, "<", name, "PCD")
    if header.encoding == "binary_compressed":
        packed = int.from_bytes(body[:4], "little")
        unpacked = int.from_bytes(body[4:8], "little")
        raw = lzf_decompress(body[8:8 + packed], unpacked, name)
        columns: dict[str, NDArray[np.generic]] = {}
        offset = 0
        for f in fields:  # field by field: all the points' values of one, then the next
            width = f.size * f.count * points
            column = np.frombuffer(raw, dtype=f"<{f.kind}{f.size}", count=points * f.count,
                                   offset=offset)
            columns[f.name] = column.reshape(points, f.count) if f.count > 1 else column
            offset += width
        return columns
    per_point = sum(f.count for f in fields)
    values = _numbers(body, name, "PCD")
    if len(values) < points * per_point:
        raise _bad(name, "PCD", f"holds {len(values):,} numbers; {points:,} points of "
                                f"{per_point} values need {points * per_point:,}")
    table = values[:points * per_point].reshape(points, per_point) if points else \
        values[:0].reshape(0, per_point)
    out: dict[str, NDArray[np.generic]] = {}
    start = 0
    for f in fields:
        out[f.name] = _typed(table[:, start:start + f.count].reshape(-1), f)
        start += f.count
    return out


def lzf_decompress(packed: bytes, size: int, name: str) -> bytes:
    """LZF (liblzf's format, as PCD's binary_compressed uses) decompressed to exactly
    ``size`` bytes.

    Raises:
        BadInputError: a reference before the start, a run past either end, another size.
    """
    out = bytearray()
    i, end = 0, len(packed)
    while i < end:
        control = packed[i]
        i += 1
        if control < 32:  # a literal run of control + 1 bytes
            length = control + 1
            if i + length > end:
                raise _bad(name, "PCD", "has a compressed block cut in a literal run")
            out += packed[i:i + length]
            i += length
        else:  # a back-reference: length from the top bits, distance from the rest
            length = control >> 5
            if length == 7:
                if i >= end:
                    raise _bad(name, "PCD", "has a compressed block cut in a reference")
                length += packed[i]
                i += 1
            if i >= end:
                raise _bad(name, "PCD", "has a compressed block cut in a reference")
            distance = ((control & 0x1F) << 8) + packed[i] + 1
            i += 1
            length += 2
            start = len(out) - distance
            if start < 0:
                raise _bad(name, "PCD", "has a compressed block that refers before its start")
            if distance >= length:
                out += out[start:start + length]
            else:  # the run overlaps what it writes: its pattern repeats
                pattern = bytes(out[start:])
                out += (pattern * (length // distance + 1))[:length]
        if len(out) > size:
            break
    if len(out) != size:
        raise _bad(name, "PCD", f"has a compressed block of {len(out):,} bytes where its header "
                                f"says {size:,}")
    return bytes(out)


# ---------------------------------------------------------------------- PLY
def _ply_columns(data: bytes, header: CloudHeader, name: str) -> dict[str, NDArray[np.generic]]:
    if header.encoding == "ascii":
        return _ply_ascii(data[header.body:], header.elements, name)
    order = "<" if header.encoding == "binary_little_endian" else ">"
    offset = header.body
    for element in header.elements:
        if element.name == "vertex":
            if any(f.count == 0 for f in element.fields):  # a list in a vertex: walked
                return _ply_walk_binary(data, offset, element, order, name)[1]
            return _structured(data[offset:], element.fields, element.count, order, name,
                               "PLY")
        offset = _ply_walk_binary(data, offset, element, order, name)[0]
    raise _bad(name, "PLY", "has no vertex element; expected the points as 'element vertex N'")


def _ply_walk_binary(data: bytes, offset: int, element: Element, order: str, name: str
                     ) -> tuple[int, dict[str, NDArray[np.generic]]]:
    """The offset after ``element`` and its scalar columns, read row by row where a list
    makes the rows' sizes differ."""
    if all(f.count == 1 for f in element.fields):
        dtype = _dtype(element.fields, order)
        after = offset + element.count * dtype.itemsize
        if after > len(data):
            raise _bad(name, "PLY", f"is cut short in its {element.name} element")
        return after, _structured(data[offset:after], element.fields, element.count, order,
                                  name, "PLY")
    scalars: dict[str, list[float]] = {f.name: [] for f in element.fields if f.count}
    for _ in range(element.count):
        for f in element.fields:
            if f.count:  # a scalar
                scalars[f.name].append(_one(data, offset, f.kind, f.size, order, name))
                offset += f.size
            else:  # a list: its count (in its own type), then that many items
                items = _one(data, offset, f.kind, f.size, order, name)
                if not items >= 0 or items != int(items):
                    raise _bad(name, "PLY", f"gives a list of {items} items")
                offset += f.size + int(items) * f.item_size
        if offset > len(data):
            break
    if offset > len(data):
        raise _bad(name, "PLY", f"is cut short in its {element.name} element")
    return offset, {k: np.array(v) for k, v in scalars.items()}


def _one(data: bytes, offset: int, kind: str, size: int, order: str, name: str) -> float:
    if offset + size > len(data):
        raise _bad(name, "PLY", "is cut short in the middle of an element")
    return float(np.frombuffer(data, dtype=f"{order}{kind}{size}", count=1, offset=offset)[0])


def _ply_ascii(body: bytes, elements: tuple[Element, ...], name: str
               ) -> dict[str, NDArray[np.generic]]:
    lines = body.split(b"\n")
    row = 0
    for element in elements:
        rows = lines[row:row + element.count]
        if len(rows) < element.count:
            raise _bad(name, "PLY", f"holds {len(rows):,} lines of its {element.name} element; "
                                    f"its header says {element.count:,}")
        if element.name == "vertex":
            scalars = [f for f in element.fields if f.count]
            if len(scalars) == len(element.fields):
                values = _numbers(b"\n".join(rows), name, "PLY")
                if len(values) != element.count * len(scalars):
                    raise _bad(name, "PLY", f"holds {len(values):,} numbers in its "
                                            f"{element.count:,} vertices of {len(scalars)} "
                                            "values each")
                table = values.reshape(element.count, len(scalars))
            else:  # a list among a vertex's properties: each line read on its own
                table = np.array([_ply_ascii_row(r, element.fields, name) for r in rows],
                                 dtype=np.float64).reshape(element.count, len(scalars))
            return {f.name: _typed(table[:, i], f) for i, f in enumerate(scalars)}
        row += element.count
    raise _bad(name, "PLY", "has no vertex element; expected the points as 'element vertex N'")


def _ply_ascii_row(line: bytes, fields: tuple[Field, ...], name: str) -> list[float]:
    values = list(_numbers(line, name, "PLY"))
    out, i = [], 0
    for f in fields:
        if i >= len(values):
            raise _bad(name, "PLY", f"has a vertex line with too few values: {line[:60]!r}")
        if f.count:
            out.append(values[i])
            i += 1
        else:
            i += 1 + max(int(values[i]), 0)
    return out


# ---------------------------------------------------------------------- XYZ, PTS
XYZ_COLUMNS = {".xyz": 3, ".xyzrgb": 6, ".xyzn": 6}


def _table(text: bytes, columns: tuple[int, ...], name: str, kind: str) -> FloatArray:
    """The numbers of ``text``, a row a line, every row of one of ``columns`` lengths (the
    first line's)."""
    rows = [line for line in text.split(b"\n") if line.strip()]
    if not rows:
        raise _bad(name, kind, "holds no points")
    width = len(rows[0].split())
    if width not in columns:
        raise _bad(name, kind, f"has {width} values on its first line; expected "
                               f"{' or '.join(map(str, columns))}")
    values = _numbers(b"\n".join(rows), name, kind)
    if len(values) != width * len(rows):
        line = next(i for i, r in enumerate(rows) if len(r.split()) != width)
        raise _bad(name, kind, f"has {len(rows[line].split())} values on its point "
                               f"{line + 1}; expected {width}, as on the first")
    return values.reshape(len(rows), width)


def _xyz(data: bytes, suffix: str, name: str) -> CloudData:
    width = XYZ_COLUMNS.get(suffix, 3)
    table = _table(data, (width,), name, "XYZ")
    colours = np.clip(table[:, 3:6], 0.0, 1.0) * 255.0 if suffix == ".xyzrgb" else None
    return CloudData(np.ascontiguousarray(table[:, :3]), colours, None)


def _pts(data: bytes, header: CloudHeader, name: str) -> CloudData:
    table = _table(data[header.body:], (3, 4, 6, 7), name, "PTS")
    if header.points and len(table) != header.points:
        raise _bad(name, "PTS", f"holds {len(table):,} points; its first line says "
                                f"{header.points:,}")
    colours = table[:, -3:] if table.shape[1] >= 6 else None
    return CloudData(np.ascontiguousarray(table[:, :3]), colours, None)
