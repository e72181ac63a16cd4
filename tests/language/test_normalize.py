"""Characters to tokens."""

from __future__ import annotations

import pytest

from semmem.language.normalize import tokenize, unspoken_characters


@pytest.mark.parametrize(
    ("text", "tokens"),
    [
        ("YuMi, pick the green nut!", ["yumi", ",", "pick", "the", "green", "nut", "!"]),
        ("I'd like you to", ["i", "would", "like", "you", "to"]),
        ("the nut that isn\u2019t blue", ["the", "nut", "that", "is", "not", "blue"]),
        ("the ring-shaped washer", ["the", "ring-shaped", "washer"]),
        ("  pick\tthe\nnut  ", ["pick", "the", "nut"]),
        ("the robot's nut", ["the", "robot", "nut"]),
        ("pick the ｇｒｅｅｎ nut", ["pick", "the", "green", "nut"]),
        ("pick 2 nuts; then stop.", ["pick", "2", "nuts", ";", "then", "stop", "."]),
        ("{?x a :Nut}", ["?", "x", "a", ":", "nut"]),
        ("", []),
    ],
)
def test_tokenize(text: str, tokens: list[str]) -> None:
    assert tokenize(text) == tokens


_EXPECTED = "expected words, numbers and the punctuation , . ; : ! ? - ' \" ( )"


def test_unspoken_characters_are_named_control_and_code_together() -> None:
    said = "the instruction contains characters that are not part of a spoken instruction: "
    assert unspoken_characters("pick\x07 the {nut}", code=True) == (
        f"{said}'\\x07' '{{' '}}'; {_EXPECTED}")
    assert unspoken_characters("pick the {nut}", code=True) == f"{said}'{{' '}}'; {_EXPECTED}"
    assert unspoken_characters("pick the {nut}") is None  # code characters only when asked
    assert unspoken_characters("pick\x07 the nut") == f"{said}'\\x07'; {_EXPECTED}"
    assert unspoken_characters("pick the nut, please!", code=True) is None
