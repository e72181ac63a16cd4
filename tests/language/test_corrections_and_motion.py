"""Verbless corrections ("no, not the red one but the blue one") and motion clauses ("go to the
box and …"), whole: the step a correction gives, what a motion gives the next clause, and the
refusals (found by the mutation run of semmem/language)."""

from __future__ import annotations

from typing import Any

import pytest

from semmem.language.lexicon import Lexicon
from semmem.language.parser import parse

CORRECTIONS: list[tuple[str, dict[str, Any]]] = [
    ("no, not the red one but the blue one",
     {"type": None, "color": "blue", "quantity": 1, "negated": {"color": "red"}}),
    ("not the red one, the blue one",
     {"type": None, "color": "blue", "quantity": 1, "negated": {"color": "red"}}),
    ("no, the blue one, not the red one",
     {"type": None, "color": "blue", "quantity": 1, "negated": {"color": "red"}}),
    # "one" takes the head of the phrase it is set against
    ("not the red nut but the blue one",
     {"type": "Nut", "color": "blue", "quantity": 1, "negated": {"color": "red"}}),
    ("no, not the nut, the red one", {"type": "Nut", "color": "red", "quantity": 1}),
    ("wait, not the nut, the washer",
     {"type": "Washer", "quantity": 1, "negated": {"type": "Nut"}}),
    # a list of what is not meant, joined by "or", "nor" or "and not"
    ("not the nut and not the screw, the washer",
     {"type": "Washer", "quantity": 1, "negated": {"types": ["Nut", "Screw"]}}),
    ("not the nut nor the screw, the washer",
     {"type": "Washer", "quantity": 1, "negated": {"types": ["Nut", "Screw"]}}),
    ("no, not that one", {"type": None, "quantity": 1, "negated": {"pronoun": "that one"}}),
    ("no, the blue one", {"type": None, "color": "blue", "quantity": 1}),
]


@pytest.mark.parametrize(("text", "obj"), CORRECTIONS, ids=[t for t, _ in CORRECTIONS])
def test_a_correction(text: str, obj: dict[str, Any], lexicon: Lexicon) -> None:
    frame = parse(text, lexicon).to_json()
    assert frame["ok"] and frame.get("correction") is True, frame
    assert frame["steps"] == [{"action": None, "object": obj, "destination": None}]


@pytest.mark.parametrize("text", ["no, not the red nut or the red screw, the blue one",
                                  "no, not the red nut and not the screw, the blue one"])
def test_a_correction_that_leaves_out_a_type_with_its_colour_is_refused(
        text: str, lexicon: Lexicon) -> None:
    # not red and not a nut would leave out every red object
    frame = parse(text, lexicon).to_json()
    assert (frame["ok"], frame["steps"], frame["error"]) == (
        False, [], "I cannot leave out an object by a type and its colour together: say which "
                   "ones to take instead ('the nuts on the tray')")


def test_a_correction_names_one_object(lexicon: Lexicon) -> None:
    frame = parse("no, the blue one, the green one", lexicon).to_json()
    assert (frame["ok"], frame["steps"], frame["error"]) == (
        False, [], "a correction names one object: say which one you mean ('no, the blue one')")


NUT = {"type": "Nut", "quantity": 1}
BOX = {"type": "Box", "quantity": 1}

MOTIONS: list[tuple[str, list[dict[str, Any]]]] = [
    # "here", "there": where the operator stands or points; the robot's base does not move
    ("come here and pick the nut", [{"action": "pick", "object": NUT, "destination": None}]),
    ("go over there and pick the nut", [{"action": "pick", "object": NUT, "destination": None}]),
    ("go and pick the nut", [{"action": "pick", "object": NUT, "destination": None}]),
    # where a motion goes is the next clause's "it", or its destination
    ("go to the box and pick it", [{"action": "pick", "object": BOX, "destination": None}]),
    ("go to the box and put the nut",
     [{"action": "place", "object": NUT, "destination": {"relation": "to", "object": BOX}}]),
    ("go to the box and then put the nut there",
     [{"action": "place", "object": NUT, "destination": {"relation": "to", "object": BOX}}]),
    ("find the washer and pick it up",
     [{"action": "pick", "object": {"type": "Washer", "quantity": 1}, "destination": None}]),
    # and the "it" of an anchor in the next clause
    ("find the box and pick the nut in it",
     [{"action": "pick", "object": {**NUT, "relation": {"relation": "in", "object": BOX}},
       "destination": None}]),
    ("go to the tray and pick the nut next to it",
     [{"action": "pick", "object": {**NUT, "relation": {
         "relation": "next_to", "object": {"type": "Tray", "quantity": 1}}},
       "destination": None}]),
    ("find the box and pick the nuts not in it",
     [{"action": "pick", "object": {"type": "Nut", "quantity": "all",
                                    "negated": {"relation": {"relation": "in", "object": BOX}}},
       "destination": None}]),
    ("go to the box and put the nut next to it",
     [{"action": "place", "object": NUT, "destination": {"relation": "next_to",
                                                          "object": BOX}}]),
    ("go to the tray, put the nut on it",
     [{"action": "place", "object": NUT,
       "destination": {"relation": "on", "object": {"type": "Tray", "quantity": 1}}}]),
    # two verbs sharing one object: the first on it, the second on "it"
    ("go to the box then pick and place the nut",
     [{"action": "pick", "object": NUT, "destination": None},
      {"action": "place", "object": {"pronoun": "it"},
       "destination": {"relation": "to", "object": BOX}}]),
    ("pick up and place the nut in the box",
     [{"action": "pick", "object": NUT, "destination": None},
      {"action": "place", "object": {"pronoun": "it"},
       "destination": {"relation": "in", "object": BOX}}]),
    ("grab and lift the nut", [{"action": "pick", "object": NUT, "destination": None}]),
    ("pick up and place two nuts in the box",
     [{"action": "pick", "object": {"type": "Nut", "quantity": 2}, "destination": None},
      {"action": "place", "object": {"pronoun": "them"},
       "destination": {"relation": "in", "object": BOX}}]),
    ("pick and place them in the box",
     [{"action": "pick", "object": {"pronoun": "them"}, "destination": None},
      {"action": "place", "object": {"pronoun": "them"},
       "destination": {"relation": "in", "object": BOX}}]),
    ("pick and place the red nuts",
     [{"action": "pick", "object": {"type": "Nut", "color": "red", "quantity": "all"},
       "destination": None},
      {"action": "place", "object": {"pronoun": "them"}, "destination": None}]),
    # a place before the verb, with politeness between
    ("in the tray, please pick the nut",
     [{"action": "pick", "object": {**NUT, "relation": {
         "relation": "in", "object": {"type": "Tray", "quantity": 1}}}, "destination": None}]),
    ("on the left side, pick the nut",
     [{"action": "pick", "object": {**NUT, "relation": {
         "relation": "left_of", "object": {"pronoun": "you"}}}, "destination": None}]),
    # after a motion that went somewhere, "find … there" is there
    ("walk over to the tray, find a nut there and pick it",
     [{"action": "pick", "object": NUT, "destination": None}]),
    ("go to the box, find a nut there and put it in the tray",
     [{"action": "place", "object": NUT,
       "destination": {"relation": "in", "object": {"type": "Tray", "quantity": 1}}}]),
]


@pytest.mark.parametrize(("text", "steps"), MOTIONS, ids=[t for t, _ in MOTIONS])
def test_a_motion_clause(text: str, steps: list[dict[str, Any]], lexicon: Lexicon) -> None:
    frame = parse(text, lexicon).to_json()
    assert frame["ok"], frame
    assert frame["steps"] == steps


def test_there_with_no_place_gone_to_is_refused(lexicon: Lexicon) -> None:
    frame = parse("find a nut there and pick it", lexicon).to_json()
    assert (frame["ok"], frame["error"]) == (
        False, "I could not place 'there' in the instruction: 'there'/'here' is a place only "
               "you see: name it ('in the box')")


def test_a_negated_verb_is_refused(lexicon: Lexicon) -> None:
    frame = parse("do not pick the nut", lexicon).to_json()
    assert (frame["ok"], frame["steps"], frame["error"]) == (
        False, [], "'pick' is negated ('do not …', 'never …'): I only carry out what is to be "
                   "done; say what to do instead")
