"""``parse`` never raises and says why it refuses (docs/language.md, "How a sentence is read"):
text that is no string, too long, holds control characters, is empty, a lexicon that cannot be
used, and a fault inside the parser. Each refusal is asserted whole."""

from __future__ import annotations

from typing import Any

import pytest

from semmem.language import parser as parser_module
from semmem.language.lexicon import Lexicon
from semmem.language.parser import parse


def test_text_that_is_no_string_is_refused(lexicon: Lexicon) -> None:
    for value, kind in ((None, "NoneType"), (42, "int"), (b"pick the nut", "bytes")):
        frame = parse(value, lexicon)  # type: ignore[arg-type]
        assert frame.to_json() == {
            "instruction": "", "ok": False, "actor": None, "steps": [], "unknown": [],
            "error": f"expected the instruction as text (str), got {kind}"}


def test_an_instruction_of_2000_characters_is_read_and_one_more_is_refused(
        lexicon: Lexicon) -> None:
    text = "pick the nut" + " " * (2000 - len("pick the nut"))
    assert len(text) == 2000 and parse(text, lexicon).ok
    longer = text + " "
    frame = parse(longer, lexicon)
    assert frame.to_json() == {
        "instruction": longer, "ok": False, "actor": None, "steps": [], "unknown": [],
        "error": "instruction too long: 2001 characters, at most 2000 are accepted"}


def test_control_characters_are_named(lexicon: Lexicon) -> None:
    frame = parse("pick\x07 the\x00 nut\x1b", lexicon)
    assert frame.to_json() == {
        "instruction": "pick\x07 the\x00 nut\x1b", "ok": False, "actor": None, "steps": [],
        "unknown": [],
        "error": "the instruction contains characters that are not part of a spoken "
                 "instruction: '\\x00' '\\x07' '\\x1b'; expected words, numbers and the "
                 "punctuation , . ; : ! ? - ' \" ( )"}


@pytest.mark.parametrize("text", ["", "   ", " \n "])
def test_an_empty_instruction_is_refused(text: str, lexicon: Lexicon) -> None:
    frame = parse(text, lexicon)
    assert (frame.ok, frame.instruction, frame.steps, frame.error) == (
        False, text, [],
        "empty instruction: expected a sentence such as 'YuMi, pick the green nut!'")


def test_a_lexicon_that_cannot_be_used_is_said_not_raised() -> None:
    broken = Lexicon(types=5)  # type: ignore[arg-type]
    frame = parse("pick the nut", broken)
    assert frame.to_json() == {
        "instruction": "pick the nut", "ok": False, "actor": None, "steps": [], "unknown": [],
        "error": "the lexicon cannot be used (AttributeError: 'int' object has no attribute "
                 "'items')"}
    frame = parse(7, broken)  # type: ignore[arg-type]
    assert frame.instruction == "" and frame.ok is False


def test_a_fault_inside_the_parser_is_reported_not_raised(
        lexicon: Lexicon, monkeypatch: pytest.MonkeyPatch) -> None:
    def fail(self: Any, text: str) -> None:
        raise ValueError("boom")

    monkeypatch.setattr(parser_module.Parser, "_parse", fail)
    frame = parse("pick the nut", lexicon)
    assert frame.to_json() == {
        "instruction": "pick the nut", "ok": False, "actor": None, "steps": [], "unknown": [],
        "error": "internal parser error (ValueError: boom); please report this instruction"}
