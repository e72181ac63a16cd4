"""What the parser refuses rather than guesses, and the constructions of the held-out corpora
(issue 9, second round): each refusal says why, each construction gives its roles."""

from __future__ import annotations

import pytest

from semmem.language.lexicon import Lexicon
from semmem.language.parser import parse
from semmem.language.tagger import Vocabulary


@pytest.mark.parametrize(
    ("text", "reason"),
    [
        ("don't pick the nut", "negated"),
        ("never put the screw in the box", "negated"),
        ("please do not grab the washer", "negated"),
        ("pick some nuts", "'some' says no number"),
        ("put a few washers in the bin", "'a few' says no number"),
        ("grab several clips", "'several' says no number"),
        ("pick the three leftmost nuts", "one object by rank or size"),
        ("take the two biggest screws", "one object by rank or size"),
        ("pick them in the box", "attach a place"),
        ("pick the nut on the table to the right", "attach a place"),
        ("bring me the nut to the tray", "two destinations"),
        ("pick the last washer", "'last' of which row"),
    ],
)
def test_refused_with_the_reason(text: str, reason: str, lexicon: Lexicon) -> None:
    frame = parse(text, lexicon)
    assert not frame.ok
    assert frame.error is not None and reason in frame.error, frame.error
    assert frame.steps == []


@pytest.mark.parametrize(
    "text",
    [
        "remove whatever you find in the box",
        "pick anything on the tray",
        "pick the one over there",
        "place the washers on top of each other",
        "pick the nut or the screw",
        "pick the washer and let go",
    ],
)
def test_refused(text: str, lexicon: Lexicon) -> None:
    frame = parse(text, lexicon)
    assert not frame.ok or frame.unknown, frame.to_json()


def test_negation_after_the_verb_is_no_negated_command(lexicon: Lexicon) -> None:
    frame = parse("pick a nut, not the blue one", lexicon)
    assert frame.ok
    assert frame.to_json()["steps"][0]["object"]["negated"] == {"color": "blue"}


def test_there_as_a_destination_says_none(lexicon: Lexicon) -> None:
    step = parse("put it over there", lexicon).to_json()["steps"][0]
    assert step == {"action": "place", "object": {"pronoun": "it"}, "destination": None}


def test_there_after_a_motion_clause_is_that_place(lexicon: Lexicon) -> None:
    frame = parse("go to the tray, find a nut there and bring it to me", lexicon)
    assert frame.ok, frame.error
    assert frame.to_json()["steps"] == [
        {"action": "place", "object": {"type": "Nut", "quantity": 1},
         "destination": {"relation": "to", "object": {"pronoun": "me"}}}]


def _object(text: str, lexicon: Lexicon, index: int = 0) -> dict:
    frame = parse(text, lexicon)
    assert frame.ok, frame.error
    return frame.to_json()["steps"][index]["object"]


@pytest.mark.parametrize(
    ("text", "ordinal"),
    [
        ("pick the washer at the back", {"rank": 1, "from": "back"}),
        ("pick the nut at the front", {"rank": 1, "from": "front"}),
        ("pick the back black nut", {"rank": 1, "from": "back"}),
        ("take the front one", {"rank": 1, "from": "front"}),
        ("pick the nut on the far left", {"rank": 1, "from": "left"}),
        ("pick the 3rd nut from the right", {"rank": 3, "from": "right"}),
        ("pick the 2nd clip", {"rank": 2}),
    ],
)
def test_row_ends_and_ordinals(text: str, ordinal: dict, lexicon: Lexicon) -> None:
    assert _object(text, lexicon)["ordinal"] == ordinal


def test_on_the_left_before_a_noun_is_the_left_one(lexicon: Lexicon) -> None:
    step = parse("put the washer on the left tray", lexicon).to_json()["steps"][0]
    assert step["destination"] == {
        "relation": "on",
        "object": {"type": "Tray", "quantity": 1, "ordinal": {"rank": 1, "from": "left"}}}
    # without a noun after it, "on the left" stays a side of the robot
    assert _object("pick the nut on the left", lexicon)["relation"] == {
        "relation": "left_of", "object": {"pronoun": "you"}}


@pytest.mark.parametrize(
    ("text", "quantity"),
    [("pick twenty one nuts", 21), ("pick one hundred screws", 100),
     ("pick one hundred and five clips", 105), ("pick both nuts", 2)],
)
def test_numbers_in_words(text: str, quantity: int, lexicon: Lexicon) -> None:
    assert _object(text, lexicon)["quantity"] == quantity


def test_both_x_and_y_is_one_of_each(lexicon: Lexicon) -> None:
    steps = parse("put both the nut and the washer in the box", lexicon).to_json()["steps"]
    assert [s["object"] for s in steps] == [{"type": "Nut", "quantity": 1},
                                            {"type": "Washer", "quantity": 1}]


def test_each_object_its_own_destination(lexicon: Lexicon) -> None:
    steps = parse("put the screw in the box and the clip in the tray", lexicon).to_json()["steps"]
    assert [(s["object"]["type"], s["destination"]["object"]["type"]) for s in steps] == [
        ("Screw", "Box"), ("Clip", "Tray")]
    steps = parse("put the nut in the box and the screw", lexicon).to_json()["steps"]
    assert steps[1]["destination"] is None  # asked, not guessed


def test_colon_list_spells_out_the_plural_object(lexicon: Lexicon) -> None:
    steps = parse("put these parts in the box: one nut, one washer and one bolt",
                  lexicon).to_json()["steps"]
    assert [s["object"]["type"] for s in steps] == ["Nut", "Washer", "Bolt"]
    assert all(s["destination"]["object"]["type"] == "Box" for s in steps)


def test_apposition_and_shared_heads(lexicon: Lexicon) -> None:
    assert _object("pick the clip: the yellow one", lexicon) == {
        "type": "Clip", "color": "yellow", "quantity": 1}
    steps = parse("pick up the red and the blue nut", lexicon).to_json()["steps"]
    assert [(s["object"]["type"], s["object"]["color"]) for s in steps] == [
        ("Nut", "red"), ("Nut", "blue")]


def test_where_it_comes_from_after_a_particle(lexicon: Lexicon) -> None:
    assert _object("pick the bolt up from the crate", lexicon)["relation"] == {
        "relation": "in", "object": {"type": "Box", "quantity": 1}}
    assert _object("pick up the washer from the left side of the box", lexicon)["relation"] == {
        "relation": "left_of", "object": {"type": "Box", "quantity": 1}}


def test_not_x_but_y_turns_back_to_what_is_meant(lexicon: Lexicon) -> None:
    obj = _object("pick up the nut, not from the tray but from the box", lexicon)
    assert obj["relation"]["object"]["type"] == "Box"
    assert obj["negated"]["relation"]["object"]["type"] == "Tray"


def test_participle_keeps_its_relation_out_of_the_destination(lexicon: Lexicon) -> None:
    step = parse("put the washers found inside the box on the table", lexicon).to_json()["steps"][0]
    assert step["object"]["relation"]["object"]["type"] == "Box"
    assert step["destination"] == {"relation": "on", "object": {"pronoun": "table"}}


def test_a_verb_after_a_possessive_is_a_noun(lexicon: Lexicon) -> None:
    tags = Vocabulary(lexicon).tag(["put", "it", "in", "my", "hand"])
    assert tags[-1].kind == "unknown"
