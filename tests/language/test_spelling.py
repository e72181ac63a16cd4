"""The spelling corrector: distances and the policy of safe corrections."""

from __future__ import annotations

import pytest
from hypothesis import given
from hypothesis import strategies as st

from semmem.language.spelling import SpellingCorrector, edit_distance

DOMAIN = {
    "green",
    "nut",
    "nuts",
    "screw",
    "washer",
    "box",
    "bin",
    "bring",
    "place",
    "pick",
    "blue",
    "gray",
}
FUNCTION = {"the", "and", "next", "near", "please", "point", "you"}
SPELLER = SpellingCorrector(DOMAIN, FUNCTION)


@pytest.mark.parametrize(
    ("a", "b", "d"),
    [
        ("nut", "nut", 0),
        ("nut", "nit", 1),
        ("teh", "the", 1),
        ("gren", "green", 1),
        ("scerw", "screw", 1),
        ("", "abc", 3),
        ("kitten", "sitting", 3),
        ("ca", "abc", 3),
    ],
)
def test_edit_distance(a: str, b: str, d: int) -> None:
    assert edit_distance(a, b) == d
    assert edit_distance(b, a) == d


@given(st.text(alphabet="abcde", max_size=8), st.text(alphabet="abcde", max_size=8))
def test_edit_distance_is_a_bounded_symmetric_measure(a: str, b: str) -> None:
    d = edit_distance(a, b)
    assert d == edit_distance(b, a)
    assert abs(len(a) - len(b)) <= d <= max(len(a), len(b))
    assert (d == 0) == (a == b)


@pytest.mark.parametrize(
    ("typed", "meant"),
    [
        ("teh", "the"),  # 3 letters, transposition
        ("nxt", "next"),  # 3 letters, a letter missing
        ("gren", "green"),  # missing letter
        ("greeen", "green"),  # extra letter
        ("scerw", "screw"),  # transposition
        ("wahser", "washer"),
        ("bing", "bring"),  # a missing letter wins over an extra one ("bin")
        ("plase", "please"),  # a missing letter wins over a substitution ("place")
        ("washre", "washer"),
    ],
)
def test_corrections(typed: str, meant: str) -> None:
    assert SPELLER.correct(typed) == meant


@pytest.mark.parametrize(
    "word",
    [
        "nit",  # 3 letters: substitutions are not trusted
        "gear",  # not turned into the function word "near" by a substitution
        "paint",  # nor into "point"
        "sprocket",  # nothing close
        "ab",  # too short
        "m8",  # has a digit
        "x" * 40,  # longer than any vocabulary word
    ],
)
def test_no_correction(word: str) -> None:
    assert SPELLER.correct(word) is None


def test_known_words() -> None:
    assert SPELLER.is_known("nut") and SPELLER.is_known("the")
    assert not SPELLER.is_known("gren")


def test_same_answer_whatever_the_set_order() -> None:
    # "bix" is one substitution from both "box" and "bin" (3 letters: not corrected) and
    # "nuts"/"nut" compete for "nuuts": the answer must not depend on iteration order
    answers = {
        SpellingCorrector(sorted(DOMAIN, key=hash), FUNCTION).correct("nuuts") for _ in range(5)
    }
    assert answers == {"nuts"}
    assert SPELLER.correct("bix") is None


def test_known_only_words_are_kept_but_never_proposed() -> None:
    speller = SpellingCorrector({"set", "nut"}, {"sitting"}, known_only={"setting"})
    assert speller.is_known("setting")
    assert speller.correct("stting") == "sitting"
    assert speller.correct("settin") is None


def test_two_letters_swapped_come_before_a_letter_left_out() -> None:
    # "crae" is "care" with two letters swapped, and "crate" with one left out: the swap wins
    speller = SpellingCorrector({"crate", "bolt", "farther"}, {"care", "lot", "rather"})
    assert speller.correct("crae") == "care"
    assert speller.correct("arther") == "rather"
    assert speller.correct("olt") == "lot"
