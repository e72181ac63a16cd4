"""Characters to tokens."""

from __future__ import annotations

import pytest

from semmem.language.normalize import tokenize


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
