"""The tagger's re-reading of tags in context (``tagger._in_context``) and its numbers in words,
tag by tag: kind, value and the words each tag covers (the words are what refusals quote)."""

from __future__ import annotations

from typing import Any

import pytest

from semmem.language.lexicon import Lexicon
from semmem.language.tagger import Vocabulary

PICK = ("action", "pick", ("pick",))
THE = ("det", "def", ("the",))
NUTS = ("type", ("Nut", True), ("nuts",))
NUT = ("type", ("Nut", False), ("nut",))

TAGGED: list[tuple[str, list[tuple[str, Any, tuple[str, ...]]]]] = [
    ("pick twenty one nuts", [PICK, ("num", 21, ("twenty", "one")), NUTS]),
    ("pick ninety nine nuts", [PICK, ("num", 99, ("ninety", "nine")), NUTS]),
    ("pick one hundred nuts", [PICK, ("num", 100, ("one", "hundred")), NUTS]),
    ("pick three hundred twenty one nuts",
     [PICK, ("num", 321, ("three", "hundred", "twenty", "one")), NUTS]),
    ("pick one hundred and five nuts",
     [PICK, ("num", 105, ("one", "hundred", "and", "five")), NUTS]),
    ("pick one thousand nuts", [PICK, ("num", 1000, ("one", "thousand")), NUTS]),
    ("pick two thousand five hundred nuts",
     [PICK, ("num", 2500, ("two", "thousand", "five", "hundred")), NUTS]),
    # numbers that do not join are two numbers
    ("pick twenty twenty nuts", [PICK, ("num", 20, ("twenty",)), ("num", 20, ("twenty",)), NUTS]),
    ("pick five twenty nuts", [PICK, ("num", 5, ("five",)), ("num", 20, ("twenty",)), NUTS]),
    ("pick twenty nineteen nuts",
     [PICK, ("num", 20, ("twenty",)), ("num", 19, ("nineteen",)), NUTS]),
    ("pick ten five nuts", [PICK, ("num", 10, ("ten",)), ("num", 5, ("five",)), NUTS]),
    ("pick twenty ten nuts", [PICK, ("num", 20, ("twenty",)), ("num", 10, ("ten",)), NUTS]),
    ("pick twenty nine nuts", [PICK, ("num", 29, ("twenty", "nine")), NUTS]),
    ("pick ninety one nuts", [PICK, ("num", 91, ("ninety", "one")), NUTS]),
    ("pick nineteen hundred nuts", [PICK, ("num", 1900, ("nineteen", "hundred")), NUTS]),
    ("pick three thousand two hundred nuts",
     [PICK, ("num", 3200, ("three", "thousand", "two", "hundred")), NUTS]),
    ("pick one hundred thousand nuts",
     [PICK, ("num", 100, ("one", "hundred")), ("mult", 1000, ("thousand",)), NUTS]),
    # a number in words ends where the next word cannot continue it
    ("pick twenty one thirty nuts",
     [PICK, ("num", 21, ("twenty", "one")), ("num", 30, ("thirty",)), NUTS]),
    ("pick twenty one two nuts",
     [PICK, ("num", 21, ("twenty", "one")), ("num", 2, ("two",)), NUTS]),
    ("pick twenty one zero nuts",
     [PICK, ("num", 21, ("twenty", "one")), ("num", 0, ("zero",)), NUTS]),
    ("pick the 3rd nut", [PICK, THE, ("ordnum", 3, ("3rd",)), NUT]),
    ("pick the 1st nut", [PICK, THE, ("ordnum", 1, ("1st",)), NUT]),
    ("pick the 0th nut", [PICK, THE, ("unknown", "0th", ("0th",)), NUT]),
    ("pick the nut .", [PICK, THE, NUT, ("end", None, (".",))]),
    ("pick the x nut", [PICK, THE, ("filler", None, ("x",)), NUT]),
    ("put the washer on the left tray",
     [("action", "place", ("put",)), THE, ("type", ("Washer", False), ("washer",)),
      ("rel", ("on", "at"), ("on",)), THE, ("extreme", "left", ("left",)),
      ("type", ("Tray", False), ("tray",))]),
    ("put the washer to the right box",
     [("action", "place", ("put",)), THE, ("type", ("Washer", False), ("washer",)),
      ("rel", ("to", "dest"), ("to",)), THE, ("extreme", "right", ("right",)),
      ("type", ("Box", False), ("box",))]),
    ("pick the back black nut",
     [PICK, THE, ("extreme", "back", ("back",)), ("color", "black", ("black",)), NUT]),
    ("wait , not the nut",
     [("corr", None, ("wait",)), ("comma", None, (",",)), ("neg", None, ("not",)), THE, NUT]),
    ("pick the nut at the very top right above the washer",
     [PICK, THE, NUT, ("rowend", "top", ("at", "the", "very", "top")),
      ("compound", "top right", ("right",)), ("rel", ("above", "at"), ("above",)), THE,
      ("type", ("Washer", False), ("washer",))]),
    ("pick the nut and next to the box",
     [PICK, THE, NUT, ("conj", "and", ("and",)), ("rel", ("next_to", "at"), ("next", "to")),
      THE, ("type", ("Box", False), ("box",))]),
    ("pick the same", [PICK, ("pron", "it", ("the", "same"))]),
    ("pick the same box", [PICK, ("same", None, ("the", "same")), ("type", ("Box", False),
                                                                    ("box",))]),
    # after a re-read tag, the next one is read on
    ("put it in my hand and pick the same",
     [("action", "place", ("put",)), ("pron", "it", ("it",)), ("rel", ("in", "at"), ("in",)),
      ("filler", None, ("my",)), ("unknown", "hand", ("hand",)), ("conj", "and", ("and",)),
      PICK, ("pron", "it", ("the", "same"))]),
    ("pick the same and the screw",
     [PICK, ("pron", "it", ("the", "same")), ("conj", "and", ("and",)), THE,
      ("type", ("Screw", False), ("screw",))]),
    ("put it in my hand",
     [("action", "place", ("put",)), ("pron", "it", ("it",)), ("rel", ("in", "at"), ("in",)),
      ("filler", None, ("my",)), ("unknown", "hand", ("hand",))]),
]


@pytest.mark.parametrize(("text", "tags"), TAGGED, ids=[t for t, _ in TAGGED])
def test_the_tags(text: str, tags: list[tuple[str, Any, tuple[str, ...]]],
                  lexicon: Lexicon) -> None:
    got = [(t.kind, t.value, t.words) for t in Vocabulary(lexicon).tag(text.split())]
    assert got == tags


def test_digits_past_the_limit_are_an_unknown_word(lexicon: Lexicon) -> None:
    vocab = Vocabulary(lexicon)  # docs/language.md: a quantity has at most nine digits
    assert [(t.kind, t.value) for t in vocab.tag(["pick", "999999999", "nuts"])][1] == (
        "num", 999999999)
    assert [(t.kind, t.value, t.words) for t in vocab.tag(["pick", "1000000000", "nuts"])][1] \
        == ("unknown", "1000000000", ("1000000000",))


def test_comparatives_and_superlatives_of_one_word_sizes_only() -> None:
    # "bigger" is a size word of its own: no "biggerer"; "extra large" has no "extra larger"
    lex = Lexicon(types={"nut": "Nut"}, actions={"pick": "pick"},
                  sizes={"extra large": "big", "bigger": "big", "small": "small"})
    vocab = Vocabulary(lex)

    def tags(text: str) -> list[tuple[str, Any, tuple[str, ...]]]:
        return [(t.kind, t.value, t.words) for t in vocab.tag(text.split())][2:-1]

    assert tags("pick the smaller nut") == [("size", "small", ("smaller",))]
    assert tags("pick the smallest nut") == [("super", "smallest", ("smallest",))]
    assert tags("pick the bigger nut") == [("size", "big", ("bigger",))]
    assert tags("pick the extra large nut") == [("size", "big", ("extra", "large"))]
    assert tags("pick the biggerer nut") == [("unknown", "biggerer", ("biggerer",))]
    assert tags("pick the biggerest nut") == [("unknown", "biggerest", ("biggerest",))]
    assert tags("pick the extra larger nut") == [("unknown", "extra", ("extra",)),
                                                 ("unknown", "larger", ("larger",))]


def test_a_label_with_parentheses_is_one_tag_with_them() -> None:
    lex = Lexicon(types={"nut": "Nut", "pin (long)": "Pin"}, actions={"pick": "pick"})
    vocab = Vocabulary(lex)

    def tags(text: str) -> list[tuple[str, Any, tuple[str, ...]]]:
        return [(t.kind, t.value, t.words) for t in vocab.tag(text.split())][2:]

    # two words and the parentheses, the closing one included
    assert tags("pick the pin ( long ) now") == [
        ("type", ("Pin", False), ("pin", "(", "long", ")")), ("filler", None, ("now",))]
    # the label written without its opening parenthesis: a stray ")" after it is no part of it
    assert tags("pick the pin long ) and the nut ( x )")[:2] == [
        ("type", ("Pin", False), ("pin", "long")), ("paren", ")", (")",))]
    # an opening parenthesis before a one-word label is no part of it either
    assert tags("pick the ( nut ( x )")[:2] == [("paren", "(", ("(",)),
                                                ("type", ("Nut", False), ("nut",))]
    # parentheses around a one-word label are no part of it
    assert tags("pick the ( nut ) now") == [
        ("paren", "(", ("(",)), ("type", ("Nut", False), ("nut",)), ("paren", ")", (")",)),
        ("filler", None, ("now",))]
