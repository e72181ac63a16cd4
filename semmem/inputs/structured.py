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
from typing import Any

import yaml
from yaml.nodes import MappingNode, Node, ScalarNode, SequenceNode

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


def check_shape(data: Any, origin: str) -> None:
    """Refuse parsed data nested deeper than ``MAX_DEPTH`` or with more than ``MAX_NODES``
    values (walked without recursion).

    Raises:
        LimitError: it is.
    """
    stack = [(data, 1)]
    count = 0
    while stack:
        value, depth = stack.pop()
        count += 1
        if count > MAX_NODES:
            raise LimitError(f"{origin}: more than {MAX_NODES:,} values in one document")
        if isinstance(value, dict | list):
            if depth > MAX_DEPTH:
                raise _too_deep(origin)
            children = value.values() if isinstance(value, dict) else value
            stack.extend((child, depth + 1) for child in children)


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
_YAML12_INT = re.compile(r"^(?:[-+]?[0-9]+|0o[0-7]+|0x[0-9a-fA-F]+)$")
_YAML12_FLOAT = re.compile(r"^(?:[-+]?(?:\.[0-9]+|[0-9]+(?:\.[0-9]*)?)(?:[eE][-+]?[0-9]+)?"
                           r"|[-+]?\.(?:inf|Inf|INF)|\.(?:nan|NaN|NAN))$")


class _Loader(yaml.SafeLoader):
    """PyYAML's safe loader with YAML 1.2 core-schema scalars and semmem's limits."""

    yaml_implicit_resolvers = {}  # noqa: RUF012 - filled below: YAML 1.2 only

    def __init__(self, stream: str, origin: str) -> None:
        super().__init__(stream)
        self.origin = origin
        self._depth = 0
        self._aliases = 0
        self._sizes: dict[int, int] = {}

    def compose_node(self, parent: Node | None, index: Any) -> Node | None:
        if self.check_event(yaml.AliasEvent):
            self._aliases += 1
            if self._aliases > MAX_ALIASES:
                raise LimitError(f"{self.origin}: more than {MAX_ALIASES:,} YAML aliases")
            node = super().compose_node(parent, index)
            if id(node) not in self._sizes:
                raise BadInputError(f"{self.origin}: a YAML alias refers to a node that holds "
                                    "it (a recursive structure); expected plain data")
            return node
        self._depth += 1
        if self._depth > MAX_DEPTH:
            raise _too_deep(self.origin)
        try:
            node = super().compose_node(parent, index)
        finally:
            self._depth -= 1
        size = 1
        if isinstance(node, SequenceNode):
            size += sum(self._sizes.get(id(child), 1) for child in node.value)
        elif isinstance(node, MappingNode):
            size += sum(self._sizes.get(id(k), 1) + self._sizes.get(id(v), 1)
                        for k, v in node.value)
        if size > MAX_NODES:
            raise LimitError(f"{self.origin}: more than {MAX_NODES:,} values in one document "
                             "(counting what aliases repeat)")
        self._sizes[id(node)] = size
        return node

    def construct_mapping(self, node: Any, deep: bool = False) -> dict[Any, Any]:
        if isinstance(node, MappingNode):
            self.flatten_mapping(node)
            seen: set[Any] = set()
            for key_node, _ in node.value:
                key = self.construct_object(key_node, deep=True)
                if not isinstance(key, str | int | float | bool | None):
                    raise BadInputError(f"{self.origin}: a mapping key must be text, got "
                                        f"{shorten(key)} (line {key_node.start_mark.line + 1})")
                if key in seen:
                    raise BadInputError(f"{self.origin}: the key {shorten(key)} appears twice "
                                        f"in one mapping (line {key_node.start_mark.line + 1});"
                                        " expected each key once")
                seen.add(key)
        return super().construct_mapping(node, deep=deep)

    def construct_yaml_int(self, node: ScalarNode) -> int:
        text = str(node.value)
        _number_text(text, self.origin)
        if text.startswith(("0o", "0x")):
            return int(text[2:], 8 if text[1] == "o" else 16)
        return int(text)

    def construct_yaml_float(self, node: ScalarNode) -> float:
        text = str(node.value)
        _number_text(text, self.origin)
        low = text.lower()
        if low == ".nan":
            return math.nan
        if low.lstrip("+-") == ".inf":
            return -math.inf if low.startswith("-") else math.inf
        return float(text)

    def construct_yaml_str(self, node: ScalarNode) -> str:
        return join_surrogate_pairs(str(self.construct_scalar(node)))


_Loader.add_implicit_resolver("tag:yaml.org,2002:null", re.compile(r"^(?:~|null|Null|NULL|)$"),
                              ["~", "n", "N", ""])
_Loader.add_implicit_resolver("tag:yaml.org,2002:bool",
                              re.compile(r"^(?:true|True|TRUE|false|False|FALSE)$"),
                              list("tTfF"))
_Loader.add_implicit_resolver("tag:yaml.org,2002:int", _YAML12_INT, list("-+0123456789"))
_Loader.add_implicit_resolver("tag:yaml.org,2002:float", _YAML12_FLOAT, list("-+.0123456789"))
_Loader.add_implicit_resolver("tag:yaml.org,2002:merge", re.compile(r"^(?:<<)$"), ["<"])
_Loader.add_constructor("tag:yaml.org,2002:int", _Loader.construct_yaml_int)
_Loader.add_constructor("tag:yaml.org,2002:float", _Loader.construct_yaml_float)
_Loader.add_constructor("tag:yaml.org,2002:str", _Loader.construct_yaml_str)


def load_yaml(text: str, origin: str) -> Any:
    """Parse one YAML document with semmem's limits (YAML 1.2 core-schema scalars).

    Raises:
        BadInputError: not YAML (with the line), more than one document, a duplicated key, a
            recursive alias, a tag that is not plain data.
        LimitError: too deep, too many values or aliases, a number too long.
    """
    loader = None
    try:
        loader = _Loader(text, origin)  # (its reader refuses control characters at once)
        return loader.get_single_data()
    except yaml.YAMLError as exc:
        raise BadInputError(f"{origin} is not valid YAML or JSON: {_yaml_message(exc)}"
                            ) from None
    except RecursionError:
        raise LimitError(f"{origin}: nested deeper than Python can read") from None
    finally:
        if loader is not None:
            loader.dispose()


def _yaml_message(exc: yaml.YAMLError) -> str:
    text = " ".join(str(exc).replace('in "<unicode string>", ', "at ").split())
    return text if len(text) < 400 else text[:400] + " …"
