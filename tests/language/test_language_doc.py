"""docs/language.md stays the grammar: every example of its tables gives the frame part its row
names (or is refused), and every function phrase of the grammar is listed under its kind."""

from __future__ import annotations

import json
import re
from pathlib import Path
from typing import Any

import pytest

from semmem.language.grammar import INTENSIFIERS, function_phrases
from semmem.language.lexicon import Lexicon
from semmem.language.parser import parse

DOC = Path(__file__).resolve().parents[2] / "docs" / "language.md"
TEXT = DOC.read_text(encoding="utf-8")


def _section(title: str) -> str:
    start = TEXT.index(f"## {title}\n")
    end = TEXT.find("\n## ", start + 1)
    return TEXT[start:end if end >= 0 else None]


def _rows(title: str) -> list[list[str]]:
    rows = []
    for line in _section(title).splitlines():
        if line.startswith("| ") and not line.startswith(("| id ", "| ---")):
            rows.append([c.strip() for c in line.strip().strip("|").split(" | ")])
    return rows


def _code(cell: str) -> str:
    match = re.fullmatch(r"`(.*)`", cell)
    assert match, f"expected one code span, got {cell!r}"
    return match.group(1)


CONSTRUCTIONS = _rows("Constructions")
REFUSED = _rows("Refused")


def contains(tree: Any, part: Any) -> bool:
    """Whether ``part`` (a dict) matches a dict node of ``tree`` key by key (dict values match
    recursively as sub-dicts, other values exactly)."""
    if isinstance(tree, dict):
        if isinstance(part, dict) and _matches(tree, part):
            return True
        return any(contains(v, part) for v in tree.values())
    if isinstance(tree, list):
        return any(contains(v, part) for v in tree)
    return False


def _matches(node: dict[str, Any], part: dict[str, Any]) -> bool:
    for key, want in part.items():
        if key not in node:
            return False
        have = node[key]
        if isinstance(want, dict):
            if not isinstance(have, dict) or not _matches(have, want):
                return False
        elif have != want:
            return False
    return True


def test_the_tables_are_there_and_their_ids_unique() -> None:
    assert len(CONSTRUCTIONS) >= 50 and len(REFUSED) >= 15
    ids = [r[0] for r in CONSTRUCTIONS + REFUSED]
    assert len(ids) == len(set(ids))


@pytest.mark.parametrize("row", CONSTRUCTIONS, ids=lambda r: r[0])
def test_a_construction_gives_its_frame(row: list[str], lexicon: Lexicon) -> None:
    _, _, frame_cell, example_cell = row
    part = json.loads(_code(frame_cell))
    frame = parse(_code(example_cell), lexicon).to_json()
    assert frame["ok"], frame
    assert contains(frame, part), f"{json.dumps(part)} not in {json.dumps(frame)}"


@pytest.mark.parametrize("row", REFUSED, ids=lambda r: r[0])
def test_a_refused_construction_is_refused_with_a_reason(row: list[str],
                                                         lexicon: Lexicon) -> None:
    frame = parse(_code(row[2]), lexicon)
    assert not frame.ok and frame.error and len(frame.error) > 20, frame.to_json()


def test_contains_is_a_real_match() -> None:
    tree = {"steps": [{"object": {"type": "Nut", "quantity": 1, "relation": {"relation": "in"}}}]}
    assert contains(tree, {"type": "Nut", "relation": {"relation": "in"}})
    assert not contains(tree, {"type": "Nut", "relation": {"relation": "on"}})
    assert not contains(tree, {"type": "Nut", "color": "red"})


def _listed() -> dict[str, set[str]]:
    out: dict[str, set[str]] = {}
    for line in _section("Words of the grammar").splitlines():
        match = re.fullmatch(r"- `([^`]+)`: (.*)", line)
        if match:
            out[match.group(1)] = {p.strip() for p in match.group(2).split(", ")}
    return out


def _group(kind: str, value: Any) -> str:
    if kind == "rel":
        return f"rel {value[0]} {value[1]}"
    if kind == "side":
        return f"side {value[0]} {value[1]}"
    if kind in ("extreme", "fromside", "rowend"):
        return f"{kind} {value[0] if isinstance(value, tuple) else value}"
    if kind == "prox":
        return f"prox {value[0]}"
    return kind


def test_every_function_phrase_is_listed_under_its_kind() -> None:
    listed = _listed()
    table = function_phrases()
    relations = {" ".join(k): v for k, (kind, v) in table.items() if kind == "rel"}
    missing = []
    for key, (kind, value) in table.items():
        phrase = " ".join(key)
        if kind == "rel":  # the two generated families (docs/language.md)
            rest = " ".join(key[1:])
            if key[0] in INTENSIFIERS and relations.get(rest) == value:
                continue
            if key[0] == "from" and value[1] == "src" and relations.get(rest) == (value[0], "at"):
                continue
        if phrase not in listed.get(_group(kind, value), set()):
            missing.append(f"{phrase!r} ({_group(kind, value)})")
    assert not missing, "not in docs/language.md: " + ", ".join(missing)
    extra = {(g, p) for g, phrases in listed.items() for p in phrases} - {
        (_group(kind, value), " ".join(key)) for key, (kind, value) in table.items()}
    assert not extra, f"listed but not in the grammar: {sorted(extra)}"
