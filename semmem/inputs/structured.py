"""JSON and YAML documents, read with limits.

JSON is read as JSON (``1e-2`` is a number, ``\\ud83e\\udd5c`` one character); YAML with the
numbers, booleans and nulls of YAML 1.2's core schema (``1e-2`` is a number there too, ``yes``
is a word) and without implicit timestamps. Both refuse, with the limit named:

- nesting deeper than ``MAX_DEPTH`` and more than ``MAX_NODES`` values (in YAML counting what
  aliases repeat, so that "billion laughs" of aliases is refused before anything walks it),
  more than ``MAX_ALIASES`` aliases, and recursive aliases;
- numbers longer than ``MAX_NUMBER_CHARS`` characters (``NaN``, ``Infinity``, ``.inf`` and
  ``1e999`` are read as the floats they name: the reader of each field says, with the record
  and the field, that it expects a finite number);
- a key given twice in one mapping (JSON and YAML readers otherwise keep the last silently),
  keys that are not text.
"""

from __future__ import annotations

import json
import math
import re
from pathlib import Path
from typing import Any

import yaml

from semmem.errors import BadInputError, LimitError
from semmem.inputs.limits import MAX_ALIASES, MAX_DEPTH, MAX_NODES, MAX_NUMBER_CHARS
from semmem.inputs.text import join_surrogate_pairs, shorten


# ---------------------------------------------------------------------- JSON
def load_json(text: str, origin: str) -> Any:
    """Parse a JSON document with semmem's limits.

    Raises:
        BadInputError: not JSON (with line and column), a duplicated key.
        LimitError: too deep, too many values, a number too long.
    """

    def pairs(items: list[tuple[str, Any]]) -> dict[str, Any]:
        out: dict[str, Any] = {}
        for key, value in items:
            if key in out:
                raise BadInputError(f"{origin}: the key {shorten(key)} appears twice in one "
                                    "object; expected each key once")
            out[key] = value
        return out

    try:
        data = json.loads(text, object_pairs_hook=pairs, parse_int=_json_int(origin),
                          parse_float=_json_float(origin))
    except json.JSONDecodeError as exc:
        raise BadInputError(f"{origin} is not JSON: {exc.msg} at line {exc.lineno}, "
                            f"column {exc.colno}") from None
    except RecursionError:
        raise _too_deep(origin) from None
    check_shape(data, origin)
    return data


def read_json_file(path: str | Path, what: str, limit: int = 4 * 1024 * 1024) -> Any:
    """A JSON file read through the input layer: size bounded (``limit`` bytes), FIFOs and
    folders handled, UTF-8, and ``load_json``'s limits.

    Raises:
        BadInputError: it cannot be read or is not JSON within the limits.
        FileSystemError: permissions or I/O, diagnosed.
    """
    from semmem.inputs.reading import read_input
    from semmem.inputs.text import decode

    name = str(path)
    return load_json(decode(read_input(path, what, limit), what, name), name)


def check_shape(data: Any, origin: str) -> None:
    """Refuse parsed data nested deeper than ``MAX_DEPTH`` or with more than ``MAX_NODES``
    values (walked without recursion; a container's values are counted by its length, and
    only containers are walked into, so a long list of numbers costs one step).

    Raises:
        LimitError: it is.
    """
    if not isinstance(data, dict | list):
        return
    stack = [(data, 1)]
    count = 1
    containers = (dict, list)
    while stack:
        value, depth = stack.pop()
        if depth > MAX_DEPTH:
            raise _too_deep(origin)
        children = value.values() if isinstance(value, dict) else value
        count += len(children)
        if count > MAX_NODES:
            raise LimitError(f"{origin}: more than {MAX_NODES:,} values in one document")
        stack.extend([(child, depth + 1) for child in children
                      if isinstance(child, containers)])


def _too_deep(origin: str) -> LimitError:
    return LimitError(f"{origin}: lists and mappings nested deeper than {MAX_DEPTH} levels")


def _number_text(text: str, origin: str) -> None:
    if len(text) > MAX_NUMBER_CHARS:
        raise LimitError(f"{origin}: a number of {len(text):,} characters ({text[:20]}…); at "
                         f"most {MAX_NUMBER_CHARS} allowed")


def _json_int(origin: str) -> Any:
    def parse(text: str) -> int:
        _number_text(text, origin)
        return int(text)
    return parse


def _json_float(origin: str) -> Any:
    def parse(text: str) -> float:
        _number_text(text, origin)
        return float(text)
    return parse


# ---------------------------------------------------------------------- YAML
_NULL = re.compile(r"~|null|Null|NULL|")
_BOOL = {"true": True, "True": True, "TRUE": True, "false": False, "False": False,
         "FALSE": False}
_INT = re.compile(r"[-+]?[0-9]+|0o[0-7]+|0x[0-9a-fA-F]+")
_FLOAT = re.compile(r"[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?"
                    r"|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN)")
_CORE = "tag:yaml.org,2002:"
_EVENTS_LOADER = getattr(yaml, "CSafeLoader", yaml.SafeLoader)  # libyaml's parser when built


def load_yaml(text: str, origin: str) -> Any:
    """Parse one YAML document with semmem's limits and YAML 1.2 core-schema scalars.

    The document is built straight from the parser's events (libyaml's, when PyYAML has it),
    so that the limits hold while it is read: nothing of an alias bomb is ever built.

    Raises:
        BadInputError: not YAML (with the line), more than one document, a duplicated key, a
            recursive alias, a tag that is not plain data (``!!python/…``, ``!!binary`` …).
        LimitError: too deep, too many values or aliases, a number too long.
    """
    try:
        return _Builder(origin).build(yaml.parse(text, Loader=_EVENTS_LOADER))
    except yaml.YAMLError as exc:
        if "invalid Unicode character escape" in str(exc) and _EVENTS_LOADER is not (
                yaml.SafeLoader):  # libyaml refuses escaped UTF-16 halves; PyYAML reads them
            try:
                return _Builder(origin).build(yaml.parse(text, Loader=yaml.SafeLoader))
            except yaml.YAMLError as again:
                exc = again
        raise BadInputError(f"{origin} is not valid YAML or JSON: {_yaml_message(exc)}"
                            ) from None


class _Frame:
    """A sequence or mapping being built."""

    __slots__ = ("anchor", "key", "merges", "size", "value")

    def __init__(self, value: list[Any] | dict[Any, Any], anchor: str | None) -> None:
        self.value = value
        self.anchor = anchor
        self.size = 1
        self.key: Any = _NO_KEY
        self.merges: list[Any] = []


_NO_KEY = object()


class _Builder:
    """Builds plain data (dicts, lists, str, int, float, bool, None) from YAML events."""

    def __init__(self, origin: str) -> None:
        self.origin = origin
        self.stack: list[_Frame] = []
        self.anchors: dict[str, tuple[Any, int]] = {}
        self.open_anchors: set[str] = set()
        self.aliases = 0
        self.documents = 0
        self.result: Any = None

    def build(self, events: Any) -> Any:
        for event in events:
            if isinstance(event, yaml.DocumentStartEvent):
                self.documents += 1
                if self.documents > 1:
                    raise BadInputError(f"{self.origin} is not valid YAML or JSON: it holds "
                                        "more than one document (---); expected one")
            elif isinstance(event, yaml.ScalarEvent):
                self._add(self._scalar(event), 1, event)
            elif isinstance(event, yaml.AliasEvent):
                self._alias(event)
            elif isinstance(event, yaml.SequenceStartEvent | yaml.MappingStartEvent):
                self._open(event)
            elif isinstance(event, yaml.SequenceEndEvent | yaml.MappingEndEvent):
                self._close()
        return self.result

    # ------------------------------------------------------------------ structure
    def _open(self, event: Any) -> None:
        self._plain_tag(event, "seq" if isinstance(event, yaml.SequenceStartEvent) else "map")
        if len(self.stack) >= MAX_DEPTH:
            raise _too_deep(self.origin)
        value: list[Any] | dict[Any, Any] = (
            [] if isinstance(event, yaml.SequenceStartEvent) else {})
        if event.anchor:
            self.open_anchors.add(event.anchor)
        self.stack.append(_Frame(value, event.anchor))

    def _close(self) -> None:
        frame = self.stack.pop()
        if isinstance(frame.value, dict):
            for source in frame.merges:
                for key, value in source.items():
                    frame.value.setdefault(key, value)
        if frame.anchor:
            self.open_anchors.discard(frame.anchor)
        self._add(frame.value, frame.size, None, anchor=frame.anchor)

    def _alias(self, event: Any) -> None:
        self.aliases += 1
        if self.aliases > MAX_ALIASES:
            raise LimitError(f"{self.origin}: more than {MAX_ALIASES:,} YAML aliases")
        if event.anchor in self.open_anchors:
            raise BadInputError(f"{self.origin}: a YAML alias refers to a node that holds it "
                                "(a recursive structure); expected plain data")
        if event.anchor not in self.anchors:
            raise BadInputError(f"{self.origin} is not valid YAML or JSON: the alias "
                                f"*{shorten(event.anchor)} names no anchor before it")
        value, size = self.anchors[event.anchor]
        self._add(value, size, None, alias=True)

    def _add(self, value: Any, size: int, event: Any, *, anchor: str | None = None,
             alias: bool = False) -> None:
        anchor = anchor or (event.anchor if event is not None else None)
        if anchor:
            self.anchors[anchor] = (value, size)
        if not self.stack:
            self.result = value
            return
        frame = self.stack[-1]
        frame.size += size
        if frame.size > MAX_NODES or sum(f.size for f in self.stack) > MAX_NODES:
            raise LimitError(f"{self.origin}: more than {MAX_NODES:,} values in one document "
                             "(counting what aliases repeat)")
        if isinstance(frame.value, list):
            frame.value.append(value)
        elif frame.key is _NO_KEY:
            if not isinstance(value, str | int | float | bool) and value is not None:
                raise BadInputError(f"{self.origin}: a mapping key must be text, got "
                                    f"{shorten(value)}")
            if value in frame.value:
                raise BadInputError(f"{self.origin}: the key {shorten(value)} appears twice "
                                    "in one mapping; expected each key once")
            frame.key = value
        else:
            key, frame.key = frame.key, _NO_KEY
            if key == "<<" and event is None and not isinstance(value, str):
                self._merge(frame, value)
            else:
                frame.value[key] = value

    def _merge(self, frame: _Frame, value: Any) -> None:
        sources = value if isinstance(value, list) else [value]
        if not all(isinstance(v, dict) for v in sources):
            raise BadInputError(f"{self.origin}: a merge key (<<) takes a mapping or a list of "
                                "mappings")
        frame.merges.extend(sources)

    # ------------------------------------------------------------------ scalars
    def _scalar(self, event: Any) -> Any:
        text = str(event.value)
        tag = event.tag
        if tag in (None, "!") and event.implicit[0]:
            return self._plain(text)
        name = self._plain_tag(event, "str")
        if name in (None, "!", "str"):
            return join_surrogate_pairs(text)
        if name == "null":
            return None
        if name == "bool" and text in _BOOL:
            return _BOOL[text]
        value = self._plain(text)
        if name == "int" and isinstance(value, int) and not isinstance(value, bool):
            return value
        if name == "float" and isinstance(value, int | float) and not isinstance(value, bool):
            return float(value)
        raise BadInputError(f"{self.origin}: {shorten(text)} is not a !!{name}")

    def _plain(self, text: str) -> Any:
        if _NULL.fullmatch(text):
            return None
        if text in _BOOL:
            return _BOOL[text]
        if _INT.fullmatch(text):
            _number_text(text, self.origin)
            if text.startswith(("0o", "0x")):
                return int(text[2:], 8 if text[1] == "o" else 16)
            return int(text)
        if _FLOAT.fullmatch(text):
            _number_text(text, self.origin)
            low = text.lower()
            if low == ".nan":
                return math.nan
            if low.lstrip("+-") == ".inf":
                return -math.inf if low.startswith("-") else math.inf
            return float(text)
        return text

    def _plain_tag(self, event: Any, default: str) -> str | None:
        """The core-schema name of an explicit tag; refuses any other tag."""
        tag = event.tag
        if tag in (None, "!"):
            return tag
        if tag.startswith(_CORE) and tag[len(_CORE):] in ("str", "int", "float", "bool", "null",
                                                          "seq", "map"):
            name = tag[len(_CORE):]
            if name in ("seq", "map") and name != default:
                raise BadInputError(f"{self.origin}: the tag {shorten(tag)} does not fit its "
                                    "node")
            return name
        raise BadInputError(f"{self.origin}: the tag {shorten(tag)} is not plain data; "
                            "expected text, numbers, lists and mappings")


def _yaml_message(exc: yaml.YAMLError) -> str:
    text = " ".join(str(exc).replace('in "<unicode string>", ', "at ").split())
    return text if len(text) < 400 else text[:400] + " …"
