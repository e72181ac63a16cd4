"""Constructions of the noun-phrase reader that no other test read (found by the mutation run
of semmem/language): ranks counted from a side, two ranks or two directions at once, what a
negation can and cannot leave out, partitives over a pronoun, parenthesised appositions and
anchors said after the head. Each asserts the whole object of the frame, or the whole refusal.
"""

from __future__ import annotations

from typing import Any

import pytest

from semmem.language.lexicon import Lexicon
from semmem.language.parser import parse

BOX = {"type": "Box", "quantity": 1}
TRAY = {"type": "Tray", "quantity": 1}

OBJECTS: list[tuple[str, dict[str, Any]]] = [
    # a side with no rank is the first from it
    ("pick the nut from the left", {"type": "Nut", "quantity": 1,
                                    "ordinal": {"rank": 1, "from": "left"}}),
    ("pick the nut from the back", {"type": "Nut", "quantity": 1,
                                    "ordinal": {"rank": 1, "from": "back"}}),
    # the last from one side is the first from the other
    ("pick the last nut from the left", {"type": "Nut", "quantity": 1,
                                         "ordinal": {"rank": 1, "from": "right"}}),
    ("pick the last screw from the front", {"type": "Screw", "quantity": 1,
                                            "ordinal": {"rank": 1, "from": "back"}}),
    ("pick the nut third from the front", {"type": "Nut", "quantity": 1,
                                           "ordinal": {"rank": 3, "from": "front"}}),
    ("pick the second leftmost nut", {"type": "Nut", "quantity": 1,
                                      "ordinal": {"rank": 2, "from": "left"}}),
    # a rank before the head counts from the side said after it
    ("pick the second nut furthest to the left",
     {"type": "Nut", "quantity": 1, "ordinal": {"rank": 2, "from": "left"}}),
    ("pick the third screw furthest to your right",
     {"type": "Screw", "quantity": 1, "ordinal": {"rank": 3, "from": "right"}}),
    ("pick the nut furthest to the left",
     {"type": "Nut", "quantity": 1, "ordinal": {"rank": 1, "from": "left"}}),
    ("pick the nut far left", {"type": "Nut", "quantity": 1,
                               "ordinal": {"rank": 1, "from": "left"}}),
    ("pick the second nut from the back",
     {"type": "Nut", "quantity": 1, "ordinal": {"rank": 2, "from": "back"}}),
    # an ordinal before a distance is the distance's rank
    ("pick the second closest clip",
     {"type": "Clip", "quantity": 1,
      "proximity": {"relation": "nearest", "object": {"pronoun": "you"}, "rank": 2}}),
    ("pick the nut that is red", {"type": "Nut", "color": "red", "quantity": 1}),
    ("pick the nut which is in the box",
     {"type": "Nut", "quantity": 1, "relation": {"relation": "in", "object": BOX}}),
    # "except the nut in the box": what is in the box is left out
    ("pick the nuts except the nut in the box",
     {"type": "Nut", "quantity": "all",
      "negated": {"relation": {"relation": "in", "object": BOX}}}),
    ("pick the nuts except the one on the tray",
     {"type": "Nut", "quantity": "all",
      "negated": {"relation": {"relation": "on", "object": TRAY}}}),
    ("pick everything except those in the box",
     {"type": "PhysicalObject", "quantity": "all",
      "negated": {"relation": {"relation": "in", "object": BOX}}}),
    ("pick the nuts except them in the box",
     {"type": "Nut", "quantity": "all",
      "negated": {"relation": {"relation": "in", "object": BOX}}}),
    # an anchor's own relation stays with the anchor
    ("pick the nuts except the nut in the box next to the tray",
     {"type": "Nut", "quantity": "all",
      "negated": {"relation": {"relation": "in", "object": {
          "type": "Box", "quantity": 1,
          "relation": {"relation": "next_to", "object": TRAY}}}}}),
    # all of them is them
    ("pick all of them", {"pronoun": "them"}),
    ("pick each of them", {"pronoun": "them"}),
    # parentheses that say more about the object
    ("pick the nut (the green one)", {"type": "Nut", "color": "green", "quantity": 1}),
    ("pick the nut (the one in the box)",
     {"type": "Nut", "quantity": 1, "relation": {"relation": "in", "object": BOX}}),
    ("pick the nut (please)", {"type": "Nut", "quantity": 1}),
    ("pick the (green) nut", {"type": "Nut", "color": "green", "quantity": 1}),
    ("pick the nut (please) next to the box",
     {"type": "Nut", "quantity": 1, "relation": {"relation": "next_to", "object": BOX}}),
    ("pick the nut (, the green one)", {"type": "Nut", "color": "green", "quantity": 1}),
    ("pick the nut (please,)", {"type": "Nut", "quantity": 1}),
    ("pick the nut (that one)", {"type": "Nut", "quantity": 1}),
    ("pick the nut (it)", {"type": "Nut", "quantity": 1}),
    ("pick the green nut (the green one)", {"type": "Nut", "color": "green", "quantity": 1}),
    ("pick them all", {"pronoun": "them"}),
    ("pick the nut closest", {"type": "Nut", "quantity": 1,
                              "proximity": {"relation": "nearest", "object": {"pronoun": "you"}}}),
    ("pick the nut furthest away from the box",
     {"type": "Nut", "quantity": 1, "proximity": {"relation": "furthest", "object": BOX}}),
    ("pick the nuts, not the red one and the blue one",
     {"type": "Nut", "quantity": "all", "negated": {"colors": ["red", "blue"]}}),
    # the anchor of a distance said after the head: only a participant
    ("pick the farthest clip from you",
     {"type": "Clip", "quantity": 1,
      "proximity": {"relation": "furthest", "object": {"pronoun": "you"}}}),
    ("pick the nearest nut to me",
     {"type": "Nut", "quantity": 1,
      "proximity": {"relation": "nearest", "object": {"pronoun": "me"}}}),
    ("pick all two nuts", {"type": "Nut", "quantity": 2}),
    ("pick the nuts that are not red and not in the box",
     {"type": "Nut", "quantity": "all",
      "negated": {"color": "red", "relation": {"relation": "in", "object": BOX}}}),
    ("pick the nuts except the red one and those in the box",
     {"type": "Nut", "quantity": "all",
      "negated": {"color": "red", "relation": {"relation": "in", "object": BOX}}}),
    # a phrase without a head rests on an adjective, a rank or a distance
    ("pick the blue", {"type": None, "color": "blue", "quantity": 1}),
    ("pick the small", {"type": None, "size": "small", "quantity": 1}),
    ("pick the round", {"type": None, "shape": "cylindrical", "quantity": 1}),
    ("pick the biggest", {"type": None, "quantity": 1, "superlative": "biggest"}),
    ("pick the closest", {"type": None, "quantity": 1,
                          "proximity": {"relation": "nearest", "object": {"pronoun": "you"}}}),
    ("pick the leftmost", {"type": None, "quantity": 1, "ordinal": {"rank": 1, "from": "left"}}),
    ("pick the far left nut", {"type": "Nut", "quantity": 1,
                               "ordinal": {"rank": 1, "from": "left"}}),
    # extremes after the head: "farthest", "most", "far"
    ("pick the nut farthest to the right", {"type": "Nut", "quantity": 1,
                                            "ordinal": {"rank": 1, "from": "right"}}),
    ("pick the screw most to the left", {"type": "Screw", "quantity": 1,
                                         "ordinal": {"rank": 1, "from": "left"}}),
    ("pick the nut far right", {"type": "Nut", "quantity": 1,
                                "ordinal": {"rank": 1, "from": "right"}}),
    ("pick the parts except the nuts",
     {"type": "Part", "quantity": "all", "negated": {"type": "Nut"}}),
    ("pick all nuts except the big one",
     {"type": "Nut", "quantity": "all", "negated": {"size": "big"}}),
    ("pick all except the red ones", {"type": None, "quantity": "all",
                                      "negated": {"color": "red"}}),
    ("pick twenty one nuts", {"type": "Nut", "quantity": 21}),
    ("pick the nut that is not blue nor red",
     {"type": "Nut", "quantity": 1, "negated": {"colors": ["blue", "red"]}}),
]


@pytest.mark.parametrize(("text", "obj"), OBJECTS, ids=[t for t, _ in OBJECTS])
def test_the_object_read(text: str, obj: dict[str, Any], lexicon: Lexicon) -> None:
    frame = parse(text, lexicon).to_json()
    assert frame["ok"] and frame["unknown"] == [], frame
    assert frame["steps"] == [{"action": "pick", "object": obj, "destination": None}]


PART = ("I cannot pick out part of what was mentioned before; name the ones you mean ('the red "
        "nut', 'the two nuts on the left'), or say 'all of them'")
NOT_LEFT_OUT = ": say which ones to take instead ('the nuts on the tray')"

REFUSED = [
    ("pick the leftmost frontmost nut",
     "'leftmost frontmost': two directions at once; say one ('the leftmost nut', 'the nut at "
     "the back')"),
    ("pick the leftmost rightmost nut",
     "'leftmost rightmost': two directions at once; say one ('the leftmost nut', 'the nut at "
     "the back')"),
    ("pick the leftmost nut second from the right",
     "two ranks for one object ('the leftmost … second from the right'): say one"),
    ("pick the nut closest to you furthest from the box",
     "two distances for one object ('closest to you … furthest from the box'): say one"),
    ("pick the nuts except the screw in the box",
     "I cannot leave out an object by a type and a place together" + NOT_LEFT_OUT),
    ("pick the nuts except the one closest to you",
     "I cannot leave out an object by a distance" + NOT_LEFT_OUT),
    ("pick the nuts except the leftmost one", "I cannot leave out an object by a rank"
     + NOT_LEFT_OUT),
    # a number left out does not say which; a type with its colour cannot be left out as one
    ("pick the nuts except one", "I cannot leave out an object by a number" + NOT_LEFT_OUT),
    ("pick all nuts except two", "I cannot leave out an object by a number" + NOT_LEFT_OUT),
    ("pick everything except two nuts", "I cannot leave out an object by a number"
     + NOT_LEFT_OUT),
    ("pick all but the red nut", "I cannot leave out an object by a type and its colour "
     "together" + NOT_LEFT_OUT),
    ("pick everything but the red nut", "I cannot leave out an object by a type and its "
     "colour together" + NOT_LEFT_OUT),
    ("pick the screws except the red nut", "I cannot leave out an object by a type and its "
     "colour together" + NOT_LEFT_OUT),
    ("pick the parts except the big nut", "I cannot leave out an object by a type and its "
     "size together" + NOT_LEFT_OUT),
    ("pick the nuts except the red one in the box", "I cannot leave out an object by its "
     "colour and a place together" + NOT_LEFT_OUT),
    ("pick the nuts not red and not in the box", "I cannot leave out an object by a second "
     "'not' inside the first" + NOT_LEFT_OUT),
    ("pick the last nut furthest to the left",
     "'last' and 'furthest to the left': two ranks for one object; say one ('the nut "
     "furthest to the left')"),
    ("pick the leftmost nut furthest to the right",
     "two ranks for one object ('the leftmost … second from the right'): say one"),
    ("pick the leftmost closest nut",
     "two ranks for one object ('the leftmost nut closest to you'): say one, and the other as "
     "a place ('the nut closest to you on the left')"),
    ("pick the nut closest to", "'closest to' what? say 'closest to you', 'furthest from the "
     "box'"),
    ("pick the closest nut to the box",
     "'nearest … to …': the anchor, or where it goes? say 'the nut closest to the box'"),
    # parentheses that contradict the phrase, or say no phrase
    ("pick the nut (green)", "I could not place 'green' in the instruction: expected one action "
     "per clause, such as 'pick the green nut' or 'put it in the box'"),
    ("pick the nut (the screw)", "I could not place 'the screw' in the instruction: expected "
     "one action per clause, such as 'pick the green nut' or 'put it in the box'"),
    ("pick the green nut (the blue one)", "I could not place 'the blue one' in the instruction: "
     "expected one action per clause, such as 'pick the green nut' or 'put it in the box'"),
    ("pick the nut (them)", "I could not place 'them' in the instruction: expected one action "
     "per clause, such as 'pick the green nut' or 'put it in the box'"),
    ("pick the second", "'the second' names no object: say which one ('the top nut', 'the "
     "leftmost one')"),
    ("pick the top", "'the top' names no object: say which one ('the top nut', 'the leftmost "
     "one')"),
    ("pick the most left nut", "'most' says no number: say how many (or 'all')"),
    ("pick the last nut", "'last' of which row? say from which side ('the last nut from the "
     "left')"),
    ("pick different nuts", "'different' parts: different in what? name them ('a red nut and a "
     "blue nut')"),
    # part of what was mentioned before: "one of them" must not become all of them
    ("pick one of them", "'one of them': " + PART),
    ("Pick Two of Them please", "'two of them': " + PART),
    ("pick the two of them", "'the two of them': " + PART),
    ("pick the biggest of them", "'the biggest of them': " + PART),
    ("pick the smallest of it", "'the smallest of it': " + PART),
    ("pick the biggest one of them", "'the biggest one of them': " + PART),
    # two numbers for one object: neither is taken
    ("pick 5 20 nuts", "'5 20': two numbers for one object; say one ('two nuts', 'all three "
     "nuts')"),
    ("pick five twenty nuts", "'five twenty': two numbers for one object; say one ('two nuts', "
     "'all three nuts')"),
    ("pick two of the three nuts", "'two of the three': two numbers for one object; say one "
     "('two nuts', 'all three nuts')"),
    ("pick one of the two nuts", "'one of the two': two numbers for one object; say one ('two "
     "nuts', 'all three nuts')"),
]


@pytest.mark.parametrize(("text", "error"), REFUSED, ids=[t for t, _ in REFUSED])
def test_the_refusal(text: str, error: str, lexicon: Lexicon) -> None:
    frame = parse(text, lexicon).to_json()
    assert (frame["ok"], frame["steps"], frame["error"]) == (False, [], error)


def test_a_rank_among_named_objects_is_still_read(lexicon: Lexicon) -> None:
    # "of the clips" names them: not part of what was mentioned before
    frame = parse("pick the biggest of the clips", lexicon).to_json()
    assert frame["ok"]
    assert frame["steps"][0]["object"] == {"type": "Clip", "quantity": 1,
                                           "superlative": "biggest"}
    frame = parse("pick one of the nuts", lexicon).to_json()
    assert frame["steps"][0]["object"] == {"type": "Nut", "quantity": 1}


def _pick(obj: dict[str, Any]) -> dict[str, Any]:
    return {"action": "pick", "object": obj, "destination": None}


SCREW = {"type": "Screw", "quantity": 1}

# each construction of a phrase's opening, with more after it (what follows is read on)
STEPS: list[tuple[str, list[dict[str, Any]]]] = [
    ("pick the same box and the nut",
     [_pick({"pronoun": "same", "type": "Box"}), _pick({"type": "Nut", "quantity": 1})]),
    ("pick them both and the screw", [_pick({"pronoun": "them"}), _pick(SCREW)]),
    ("pick these three nuts and the screw",
     [_pick({"pronoun": "them", "type": "Nut", "quantity": 3}), _pick(SCREW)]),
    ("pick this nut and the screw", [_pick({"pronoun": "that one", "type": "Nut"}),
                                     _pick(SCREW)]),
    ("pick a nut and a screw", [_pick({"type": "Nut", "quantity": 1}), _pick(SCREW)]),
    ("pick all the nuts and the screw", [_pick({"type": "Nut", "quantity": "all"}),
                                         _pick(SCREW)]),
    ("pick each nut in the box",
     [_pick({"type": "Nut", "quantity": "all", "relation": {"relation": "in", "object": BOX}})]),
    ("pick everything on the tray",
     [_pick({"type": "PhysicalObject", "quantity": "all",
             "relation": {"relation": "on", "object": TRAY}})]),
    ("pick the biggest of the clips next to the box",
     [_pick({"type": "Clip", "quantity": 1, "superlative": "biggest",
             "relation": {"relation": "next_to", "object": BOX}})]),
    ("pick the biggest of the clips and the nut",
     [_pick({"type": "Clip", "quantity": 1, "superlative": "biggest"}),
      _pick({"type": "Nut", "quantity": 1})]),
    ("pick the biggest one of the clips",
     [_pick({"type": "Clip", "quantity": 1, "superlative": "biggest"})]),
    ("pick the red one of the nuts", [_pick({"type": "Nut", "color": "red", "quantity": 1})]),
    ("pick the grasped object", [_pick({"pronoun": "it", "type": "PhysicalObject"})]),
    ("put the held part in the box",
     [{"action": "place", "object": {"pronoun": "it", "type": "Part"},
       "destination": {"relation": "in", "object": BOX}}]),
    ("put the nut in my box",
     [{"action": "place", "object": {"type": "Nut", "quantity": 1},
       "destination": {"relation": "in", "object": BOX}}]),
    ("put the nut on my left",
     [{"action": "place", "object": {"type": "Nut", "quantity": 1},
       "destination": {"relation": "left_of", "object": {"pronoun": "me"},
                       "frame": "operator"}}]),
    ("put the nut on the table and pick the screw",
     [{"action": "place", "object": {"type": "Nut", "quantity": 1},
       "destination": {"relation": "on", "object": {"pronoun": "table"}}}, _pick(SCREW)]),
]


@pytest.mark.parametrize(("text", "steps"), STEPS, ids=[t for t, _ in STEPS])
def test_the_steps(text: str, steps: list[dict[str, Any]], lexicon: Lexicon) -> None:
    frame = parse(text, lexicon).to_json()
    assert frame["ok"] and frame["unknown"] == [], frame
    assert frame["steps"] == steps


def test_a_robot_name_not_known_is_asked_about(lexicon: Lexicon) -> None:
    frame = parse("robbie, pick the nut", lexicon).to_json()
    assert frame["unknown"] == ["robbie"] and frame["actor"] is None
    assert frame["steps"] == [_pick({"type": "Nut", "quantity": 1})]
