"""Scene files (docs/interfaces.md): YAML or JSON, one record per perceived object.

This module reads and writes the file's structure only; what the values mean (is "purpel" a
colour?) is checked by the SHACL shapes (``validation.py``) before anything is written. The
file is read through ``semmem.inputs`` (JSON as JSON, YAML 1.2 numbers, sizes, depths and
number lengths bounded), and every text field is checked for characters that memory could not
export (``semmem.inputs.text``).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import yaml

from semmem.errors import BadInputError, LimitError, SceneFileError
from semmem.inputs.limits import (
    MAX_LABEL_CHARS,
    MAX_NAME_CHARS,
    MAX_SCENE_BYTES,
    MAX_YAML_BYTES,
)
from semmem.inputs.reading import STDIN, read_input
from semmem.inputs.structured import check_shape, load_json, load_yaml
from semmem.inputs.text import check_name, check_text, decode, shorten
from semmem.records import PerceivedObject, SceneSpec

_FIELDS = {"type", "color", "size", "shape", "position", "orientation", "dimensions",
           "confidence", "label"}
_TEXT_FIELDS = ("type", "color", "size", "shape", "label")
MAX_OBJECTS = 100_000


def read_scene_file(path: str | Path) -> SceneSpec:
    """Read a scene file (``-``: standard input).

    Args:
        path: a ``.json`` file (read as JSON), a ``.yaml``/``.yml`` file (YAML), or another
            name or ``-`` (JSON if it parses as JSON, else YAML).

    Returns:
        The scene, its records in file order.

    Raises:
        SceneFileError: the file cannot be read, does not parse, is over a limit, or a record
            is malformed (the message names the record and the field).
        FileSystemError: the file cannot be read (permissions, I/O), diagnosed.
    """
    name = "<stdin>" if str(path) == STDIN else str(path)
    try:
        data = read_input(path, "scene file", MAX_SCENE_BYTES)
        text = decode(data, "scene file", name)
    except BadInputError as exc:
        raise SceneFileError(exc.message, hint=exc.hint) from None
    return parse_scene_text(text, origin=name, fmt=scene_format(name))


def scene_format(name: str) -> str | None:
    """The syntax a scene file's name says: ``json`` (``.json``), ``yaml`` (``.yaml``,
    ``.yml``), or None (JSON if it parses as JSON, else YAML)."""
    suffix = Path(name).suffix.lower()
    return "json" if suffix == ".json" else "yaml" if suffix in (".yaml", ".yml") else None


def parse_scene_text(text: str, origin: str = "<text>", fmt: str | None = None) -> SceneSpec:
    """Parse the text of a scene file.

    Args:
        text: the file's text.
        origin: its name, for messages.
        fmt: ``json``, ``yaml``, or None: JSON when the text parses as JSON, else YAML.

    Raises:
        SceneFileError: it does not parse, is over a limit, or a record is malformed.
    """
    try:
        if fmt == "json":
            data = load_json(text, origin)
        elif fmt == "yaml" or not text.lstrip().startswith(("{", "[")):
            data = load_yaml(_yaml_sized(text, origin), origin)
        else:
            data = _json_else_yaml(text, origin)
    except SceneFileError:
        raise
    except BadInputError as exc:
        raise SceneFileError(exc.message, hint=exc.hint) from None
    return scene_from_data(data, origin=origin)


def _yaml_sized(text: str, origin: str) -> str:
    if len(text) > MAX_YAML_BYTES:
        raise LimitError(f"{origin} is a YAML file of more than {MAX_YAML_BYTES >> 20} MiB, the "
                         f"limit for YAML scene files", hint="write a large scene as JSON "
                         f"(up to {MAX_SCENE_BYTES >> 20} MiB)")
    return text


def _json_else_yaml(text: str, origin: str) -> Any:
    """Text that looks like JSON: JSON, or YAML's flow style (``{objects: []}``)."""
    import json

    try:
        json.loads(text)
    except json.JSONDecodeError as exc:
        try:
            return load_yaml(_yaml_sized(text, origin), origin)
        except LimitError:
            raise
        except BadInputError as yaml_exc:
            raise SceneFileError(
                f"{origin} is neither JSON ({exc.msg} at line {exc.lineno}, column "
                f"{exc.colno}) nor YAML ({yaml_exc.message.split(': ', 1)[-1]})") from None
    except (ValueError, RecursionError):
        pass  # JSON, but over a limit: load_json says which
    return load_json(text, origin)


def scene_from_data(data: Any, origin: str = "<data>") -> SceneSpec:
    """Build a scene from parsed YAML/JSON data (or the same structure built in Python).

    Raises:
        SceneFileError: the data is not a scene: the message names the record and the field.
    """
    try:
        check_shape(data, origin)
        return _scene(data, origin)
    except SceneFileError:
        raise
    except BadInputError as exc:  # a text or number check of a field
        raise SceneFileError(exc.message, hint=exc.hint) from None


def _scene(data: Any, origin: str) -> SceneSpec:
    if data is None:
        raise SceneFileError(f"{origin} is empty; expected a mapping with 'objects' (and "
                             "optionally 'robot'), e.g. objects: []")
    if not isinstance(data, Mapping):
        raise SceneFileError(
            f"{origin}: expected a mapping with 'objects' (and optionally 'robot'), "
            f"got {type(data).__name__}"
        )
    unknown = {k for k in data if not isinstance(k, str)} | (set(data) - {"robot", "objects"})
    if unknown:
        raise SceneFileError(
            f"{origin}: unknown top-level keys {shorten(sorted(map(str, unknown)))}; "
            "expected 'robot' and 'objects'"
        )
    robot = data.get("robot", "YuMi")
    if not isinstance(robot, str) or not robot.strip():
        raise SceneFileError(f"{origin}: 'robot' must be a robot type name, got "
                             f"{shorten(robot)}")
    check_name(robot, f"{origin}: 'robot'")
    objects = data.get("objects")
    if objects is None:  # absent, or YAML's "objects:" with nothing after it
        # loading a scene removes every individual not in it: an empty scene must be meant
        raise SceneFileError(
            f"{origin}: 'objects' is {'empty' if 'objects' in data else 'missing'}; expected "
            "a list of records (write objects: [] for a scene with no objects, which removes "
            "every object from the scene graph)")
    if not isinstance(objects, list):
        raise SceneFileError(f"{origin}: 'objects' must be a list, got {type(objects).__name__}")
    if len(objects) > MAX_OBJECTS:
        raise SceneFileError(f"{origin}: {len(objects)} objects; at most {MAX_OBJECTS} allowed")
    records = tuple(_record(item, i, origin) for i, item in enumerate(objects))
    return SceneSpec(objects=records, robot=robot.strip(), origin=origin)


def _record(item: Any, index: int, origin: str) -> PerceivedObject:
    where = f"{origin}: record {index + 1} (objects[{index}])"
    if not isinstance(item, Mapping):
        raise SceneFileError(f"{where}: expected a mapping of fields, got {type(item).__name__}")
    if not all(isinstance(key, str) for key in item):
        raise SceneFileError(f"{where}: field names must be text, got "
                             f"{shorten([k for k in item if not isinstance(k, str)])}")
    extra = set(item) - _FIELDS
    if extra:
        raise SceneFileError(
            f"{where}: unknown fields {shorten(sorted(map(str, extra)))}; expected some of "
            f"{sorted(_FIELDS)}"
        )
    if "position" not in item or item["position"] is None:
        raise SceneFileError(f"{where}: 'position' is missing; expected [x, y, z] in metres")
    position = _vector(item["position"], where, "position")
    orientation = (
        _vector(item["orientation"], where, "orientation")
        if item.get("orientation") is not None else (0.0, 0.0, 0.0)
    )
    dimensions = (
        _vector(item["dimensions"], where, "dimensions")
        if item.get("dimensions") is not None else None
    )
    texts: dict[str, str | None] = {}
    for key in _TEXT_FIELDS:
        value = item.get(key)
        if value is None:
            texts[key] = None
        elif isinstance(value, str):
            field = f"{where}: '{key}'"
            if key == "label":
                texts[key] = check_text(value, field, limit=MAX_LABEL_CHARS).strip() or None
            else:
                texts[key] = check_name(value, field, limit=MAX_NAME_CHARS).strip() or None
        else:
            raise SceneFileError(f"{where}: '{key}' must be text, got {shorten(value)}")
    kind = texts["type"]
    if kind is not None and kind.lower() == "unknown":
        kind = None
    confidence = item.get("confidence")
    if confidence is not None:
        confidence = _number(confidence, where, "confidence")
    return PerceivedObject(
        position=position, type=kind, color=texts["color"], size=texts["size"],
        shape=texts["shape"], orientation=orientation, dimensions=dimensions,
        confidence=confidence, label=texts["label"], source="file",
    )


def _number(value: Any, where: str, field: str) -> float:
    if isinstance(value, bool) or not isinstance(value, int | float):
        raise SceneFileError(f"{where}: '{field}' must be a number, got {shorten(value)}")
    try:
        number = float(value)
    except OverflowError:  # an integer beyond any float: the shapes refuse it as not finite
        number = math.copysign(math.inf, value)
    return number + 0.0  # a negative zero is zero


def _vector(value: Any, where: str, field: str) -> tuple[float, float, float]:
    if not isinstance(value, Sequence) or isinstance(value, str) or len(value) != 3:
        raise SceneFileError(f"{where}: '{field}' must be a list of 3 numbers, got "
                             f"{shorten(value)}")
    x, y, z = (_number(v, where, field) for v in value)
    return (x, y, z)


def write_scene_file(spec: SceneSpec, path: str | Path | None = None) -> str:
    """Serialise a scene as YAML (and write it to ``path`` if given); returns the text."""
    data = {"robot": spec.robot, "objects": [_clean(r.to_dict()) for r in spec.objects]}
    text = yaml.safe_dump(data, sort_keys=False, default_flow_style=None, allow_unicode=True)
    if path is not None:
        from semmem.outputs import write_output

        write_output(path, text.encode("utf-8"), what="scene file")
    return text


def _clean(record: dict[str, Any]) -> dict[str, Any]:
    out: dict[str, Any] = {}
    for key, value in record.items():
        if isinstance(value, list):
            out[key] = [round(v, 5) if math.isfinite(v) else v for v in value]
        elif isinstance(value, float):
            out[key] = round(value, 4)
        else:
            out[key] = value
    return out
