"""The parser on the paper's sentences, the docs/interfaces.md example and its edge rules."""

from __future__ import annotations

import json

import pytest

from semmem.language.lexicon import Lexicon
from semmem.language.normalize import MAX_CHARS
from semmem.language.parser import Parser, parse


def _steps(text: str, lexicon: Lexicon) -> list[dict]:
    frame = parse(text, lexicon)
    assert frame.ok, frame.error
    return frame.to_json()["steps"]


@pytest.mark.parametrize(
    ("text", "obj"),
    [
        ("YuMi, pick the screw!", {"type": "Screw", "quantity": 1}),
        ("YuMi, pick the green nut!", {"type": "Nut", "color": "green", "quantity": 1}),
        ("YuMi, pick the big clip!", {"type": "Clip", "size": "big", "quantity": 1}),
        ("YuMi, pick the blue clip!", {"type": "Clip", "color": "blue", "quantity": 1}),
        ("YuMi, pick the new object!", {"type": "NewObject", "quantity": 1}),
    ],
)
def test_paper_sentences(text: str, obj: dict, lexicon: Lexicon) -> None:
    frame = parse(text, lexicon).to_json()
    assert frame == {
        "instruction": text,
        "ok": True,
        "actor": "YuMi",
        "steps": [{"action": "pick", "object": obj, "destination": None}],
        "unknown": [],
    }


def test_interfaces_example(lexicon: Lexicon) -> None:
    text = "YuMi, pick the green nut and put it in the box!"
    expected = json.loads(
        '{"instruction": "YuMi, pick the green nut and put it in the box!", "ok": true,'
        ' "actor": "YuMi", "steps": ['
        '{"action": "pick", "object": {"type": "Nut", "color": "green", "quantity": 1},'
        ' "destination": null},'
        '{"action": "place", "object": {"pronoun": "it"}, "destination": {"relation": "in",'
        ' "object": {"type": "Box", "quantity": 1}}}], "unknown": []}'
    )
    assert parse(text, lexicon).to_json() == expected


def test_unknown_noun_keeps_the_word(lexicon: Lexicon) -> None:
    frame = parse("pick the sprocket", lexicon)
    assert frame.ok
    assert frame.unknown == ["sprocket"]
    obj = frame.steps[0].object
    assert obj is not None and obj.type is None and obj.noun == "sprocket"
    assert frame.to_json()["steps"][0]["object"] == {"type": None, "quantity": 1}


def test_unknown_plural_noun_is_reported_singular(lexicon: Lexicon) -> None:
    frame = parse("pick all the sprockets", lexicon)
    assert frame.unknown == ["sprocket"]
    assert frame.to_json()["steps"][0]["object"] == {"type": None, "quantity": "all"}


@pytest.mark.parametrize("text", ["", "   ", "\n\t"])
def test_empty_instruction_is_not_ok(text: str, lexicon: Lexicon) -> None:
    frame = parse(text, lexicon)
    assert not frame.ok
    assert frame.error is not None and "empty" in frame.error


def test_too_long_instruction_is_not_ok(lexicon: Lexicon) -> None:
    text = "pick the nut " * (MAX_CHARS // 13 + 1)
    frame = parse(text, lexicon)
    assert not frame.ok
    assert frame.error is not None and str(MAX_CHARS) in frame.error
    assert parse(text[:MAX_CHARS], lexicon).ok


def test_no_verb_is_not_ok_and_names_unknown_words(lexicon: Lexicon) -> None:
    frame = parse("polish the nut", lexicon)
    assert not frame.ok
    assert frame.unknown == ["polish"]
    assert frame.error is not None and "polish" in frame.error


def test_not_text_is_not_ok(lexicon: Lexicon) -> None:
    frame = Parser(lexicon).parse(b"pick the nut")
    assert not frame.ok
    assert frame.error is not None and "bytes" in frame.error


def test_same_text_same_frame(lexicon: Lexicon) -> None:
    text = "could you grab the small grey washer next to the box and drop it in the tray"
    first = parse(text, lexicon).to_json()
    for _ in range(3):
        assert parse(text, lexicon).to_json() == first
    assert Parser(lexicon).parse(text).to_json() == first


def test_correction(lexicon: Lexicon) -> None:
    frame = parse("not that one, the red one", lexicon).to_json()
    assert frame["correction"] is True
    assert frame["steps"] == [
        {
            "action": None,
            "destination": None,
            "object": {
                "type": None,
                "color": "red",
                "quantity": 1,
                "negated": {"pronoun": "that one"},
            },
        }
    ]


def test_operator_left(lexicon: Lexicon) -> None:
    steps = _steps("pick the nut on my left", lexicon)
    assert steps[0]["object"]["relation"] == {
        "relation": "left_of",
        "object": {"pronoun": "me"},
        "frame": "operator",
    }


@pytest.mark.parametrize(("text", "key", "expected"), [
    ("pick the leftmost nut from my point of view", "ordinal",
     {"rank": 1, "from": "left", "frame": "operator"}),
    ("pick the second nut from the right from my point of view", "ordinal",
     {"rank": 2, "from": "right", "frame": "operator"}),
    ("pick the top clip from my point of view", "ordinal", {"rank": 1, "from": "top"}),
    ("pick the nut that is not left of the box from my point of view", "negated",
     {"relation": {"relation": "left_of", "object": {"type": "Box", "quantity": 1},
                   "frame": "operator"}}),
])
def test_from_my_point_of_view_turns_rows_and_negated_relations(
        text: str, key: str, expected: dict, lexicon: Lexicon) -> None:
    """Regression: "from my point of view" turned only the relation of a phrase round; a row
    counted from a side and a negated relation stayed the robot's, so the robot picked the
    nut on the operator's right for "the leftmost nut from my point of view". Top and bottom
    are the same from either side."""
    (step,) = _steps(text, lexicon)
    assert step["object"][key] == expected
