"""What the clause reader makes of what follows a clause's objects (found by the mutation run
of semmem/language): a deictic "there" before more, where an object comes from, a side as a
destination, "not X but Y", recipients and "closer to". Whole steps, or the whole refusal."""

from __future__ import annotations

from typing import Any

import pytest

from semmem.language.lexicon import Lexicon
from semmem.language.parser import parse

NUT = {"type": "Nut", "quantity": 1}
BOX = {"type": "Box", "quantity": 1}
TRAY = {"type": "Tray", "quantity": 1}
IN_BOX = {"relation": "in", "object": BOX}
IN_TRAY = {"relation": "in", "object": TRAY}
LEFT = {"relation": "left_of", "object": {"pronoun": "you"}}
TO_ME = {"relation": "to", "object": {"pronoun": "me"}}


def _step(action: str | None, obj: dict[str, Any], destination: dict[str, Any] | None = None
          ) -> dict[str, Any]:
    return {"action": action, "object": obj, "destination": destination}


STEPS: list[tuple[str, list[dict[str, Any]]]] = [
    # "there" says no place; what follows it is read on
    ("put it there and pick the nut",
     [_step("place", {"pronoun": "it"}), _step("pick", NUT)]),
    ("put the nut there, not the red one",
     [_step("place", {**NUT, "negated": {"color": "red"}})]),
    ("pick it from the box", [_step("pick", {"pronoun": "it"})]),
    # a side is a destination, and the clause goes on after it
    ("put the nut to the left", [_step("place", NUT, LEFT)]),
    ("put the nut to the left and pick the screw",
     [_step("place", NUT, LEFT), _step("pick", {"type": "Screw", "quantity": 1})]),
    ("put the nut to the left, not the red one",
     [_step("place", {**NUT, "negated": {"color": "red"}}, LEFT)]),
    ("put the nut to the left from my point of view",
     [_step("place", NUT, {**LEFT, "frame": "operator"})]),
    ("put the nut left of the box from my point of view",
     [_step("place", NUT, {"relation": "left_of", "object": BOX, "frame": "operator"})]),
    # "not X but Y": X left out, Y what it is
    ("pick the nut not in the box but in the tray",
     [_step("pick", {**NUT, "relation": IN_TRAY, "negated": {"relation": IN_BOX}})]),
    ("pick the nuts not in the box but on the tray",
     [_step("pick", {"type": "Nut", "quantity": "all",
                     "relation": {"relation": "on", "object": TRAY},
                     "negated": {"relation": IN_BOX}})]),
    ("put the nut not in the box but in the tray",
     [_step("place", {**NUT, "negated": {"relation": IN_BOX}}, IN_TRAY)]),
    ("pick the nut not on the left but in the box",
     [_step("pick", {**NUT, "relation": IN_BOX, "negated": {"relation": LEFT}})]),
    ("pick the nut not in the box but the red one",
     [_step("pick", {"type": "Nut", "color": "red", "quantity": 1,
                     "negated": {"relation": IN_BOX}})]),
    ("pick the nuts, not the red ones but the blue ones",
     [_step("pick", {"type": "Nut", "color": "blue", "quantity": "all",
                     "negated": {"color": "red"}})]),
    ("pick the nut not red but blue",
     [_step("pick", {"type": "Nut", "color": "blue", "quantity": 1,
                     "negated": {"color": "red"}})]),
    # "but" with nothing negated before it is "except"
    ("pick all nuts but the red one",
     [_step("pick", {"type": "Nut", "quantity": "all", "negated": {"color": "red"}})]),
    ("put all nuts except the red one in the box",
     [_step("place", {"type": "Nut", "quantity": "all", "negated": {"color": "red"}}, IN_BOX)]),
    # after "except … and": a phrase with no head is left out too, one with a head is taken
    ("pick the nuts except the red one and the screw",
     [_step("pick", {"type": "Nut", "quantity": "all", "negated": {"color": "red"}}),
      _step("pick", {"type": "Screw", "quantity": 1})]),
    ("pick the nuts except the red one and those",
     [_step("pick", {"type": "Nut", "quantity": "all",
                     "negated": {"color": "red", "pronoun": "them"}})]),
    # a phrase without a head takes the type of the nearest one before it
    ("pick the red nut, the screw and the blue one",
     [_step("pick", {"type": "Nut", "color": "red", "quantity": 1}),
      _step("pick", {"type": "Screw", "quantity": 1}),
      _step("pick", {"type": "Screw", "color": "blue", "quantity": 1})]),
    # after a colon or a comma: the same object with more said, unless it says otherwise
    ("pick the clip: the yellow one", [_step("pick", {"type": "Clip", "color": "yellow",
                                                       "quantity": 1})]),
    ("pick the clip, the yellow one", [_step("pick", {"type": "Clip", "color": "yellow",
                                                       "quantity": 1})]),
    ("pick the clips: the yellow ones", [_step("pick", {"type": "Clip", "color": "yellow",
                                                         "quantity": "all"})]),
    ("pick the clip: the biggest one", [_step("pick", {"type": "Clip", "quantity": 1,
                                                        "superlative": "biggest"})]),
    ("pick the red clip: the yellow one",
     [_step("pick", {"type": "Clip", "color": "red", "quantity": 1}),
      _step("pick", {"type": "Clip", "color": "yellow", "quantity": 1})]),
    ("pick the clip: the two yellow ones",
     [_step("pick", {"type": "Clip", "quantity": 1}),
      _step("pick", {"type": "Clip", "color": "yellow", "quantity": 2})]),
    ("pick the clip: the yellow screw",
     [_step("pick", {"type": "Clip", "quantity": 1}),
      _step("pick", {"type": "Screw", "color": "yellow", "quantity": 1})]),
    ("pick the clip: the one not red",
     [_step("pick", {"type": "Clip", "quantity": 1}),
      _step("pick", {"type": "Clip", "quantity": 1, "negated": {"color": "red"}})]),
    ("pick the clip: the red and blue one",
     [_step("pick", {"type": "Clip", "quantity": 1}),
      _step("pick", {"type": "Clip", "colors": ["red", "blue"], "quantity": 1})]),
    # an object without a destination goes where the next one with one goes
    ("put the nut and the screw in the box and the washer on the tray",
     [_step("place", NUT, IN_BOX), _step("place", {"type": "Screw", "quantity": 1}, IN_BOX),
      _step("place", {"type": "Washer", "quantity": 1}, {"relation": "on", "object": TRAY})]),
    ("put the red nut and the blue nut in the box and the washer on the tray",
     [_step("place", {**NUT, "color": "red"}, IN_BOX),
      _step("place", {**NUT, "color": "blue"}, IN_BOX),
      _step("place", {"type": "Washer", "quantity": 1}, {"relation": "on", "object": TRAY})]),
    # the recipient is the destination
    ("give me the nut", [_step("place", NUT, TO_ME)]),
    ("give me: a red nut", [_step("place", {**NUT, "color": "red"}, TO_ME)]),
    ("give me: one nut, one screw",
     [_step("place", NUT, TO_ME), _step("place", {"type": "Screw", "quantity": 1}, TO_ME)]),
    ("bring me my red clip", [_step("place", {"type": "Clip", "color": "red", "quantity": 1},
                                    TO_ME)]),
    # "take off": a particle before the object
    ("take off the red clip", [_step("pick", {"type": "Clip", "color": "red", "quantity": 1})]),
    ("take off the top clip", [_step("pick", {"type": "Clip", "quantity": 1,
                                              "ordinal": {"rank": 1, "from": "top"}})]),
    ("give me the nut in the box", [_step("place", {**NUT, "relation": IN_BOX}, TO_ME)]),
    # after "from …", a further place is where it goes
    ("put the object left of the nut from the tray in the box",
     [_step("place", {"type": "PhysicalObject", "quantity": 1,
                      "relation": {"relation": "left_of", "object": NUT},
                      "relations": [IN_TRAY]}, IN_BOX)]),
    ("pick the object left of the nut from the tray",
     [_step("pick", {"type": "PhysicalObject", "quantity": 1,
                     "relation": {"relation": "left_of", "object": NUT},
                     "relations": [IN_TRAY]})]),
    ("pick the screw next to the nut from the box and the washer",
     [_step("pick", {"type": "Screw", "quantity": 1,
                     "relation": {"relation": "next_to", "object": NUT}, "relations": [IN_BOX]}),
      _step("pick", {"type": "Washer", "quantity": 1})]),
    # a place said before a placing verb whose object has its own destination: where the
    # object is
    ("under the clip, put the nut in the box",
     [_step("place", {**NUT, "relation": {"relation": "under", "object": {"type": "Clip",
                                                                           "quantity": 1}}},
            IN_BOX)]),
    ("in the tray, put the nut next to the box",
     [_step("place", {**NUT, "relation": IN_TRAY}, {"relation": "next_to", "object": BOX})]),
    ("on the tray, put the nut from the box",
     [_step("place", {**NUT, "relation": IN_BOX}, {"relation": "on", "object": TRAY})]),
    ("underneath the clip, place the nut",
     [_step("place", NUT, {"relation": "under", "object": {"type": "Clip", "quantity": 1}})]),
    ("put these parts in the box: a nut, a washer",
     [_step("place", NUT, IN_BOX), _step("place", {"type": "Washer", "quantity": 1}, IN_BOX)]),
]


@pytest.mark.parametrize(("text", "steps"), STEPS, ids=[t for t, _ in STEPS])
def test_the_steps(text: str, steps: list[dict[str, Any]], lexicon: Lexicon) -> None:
    frame = parse(text, lexicon).to_json()
    assert frame["ok"] and frame["unknown"] == [], frame
    assert frame["steps"] == steps


REFUSED = [
    ("pick it in the box",
     "I cannot attach a place to 'it', 'them', 'me', 'you' or 'the table' ('them in the box', "
     "'the table to the right'): name the objects instead, e.g. 'the nuts in the box'"),
    ("pick the object left of the nut from",
     "I could not place 'from' in the instruction: a relation without its object: say what it "
     "is said of ('in the box')"),
    ("pick the nut from",
     "I could not place 'from' in the instruction: a relation without its object: say what it "
     "is said of ('in the box')"),
    ("put the nut in",
     "I could not place 'in' in the instruction: a relation without its object: say what it "
     "is said of ('in the box')"),
    ("hand me the nut into the box",
     "two destinations for the same objects ('me' and another place): say where they go"),
    ("move the nut closer to the box",
     "'closer to …' / 'further from …' says which way, not where: name the place it goes "
     "('next to the box', 'in the tray')"),
    ("pick the nut not in the box but the screw",
     "I cannot tell what 'but …' says about the object after 'not …': say it again as one "
     "phrase"),
    ("pick the nuts except the red one and it",
     "'… and it' after 'except' or 'not': left out too, or taken? name what to leave out "
     "('except the red one and the blue one')"),
    ("pick the nuts, not the red one and it",
     "'… and it' after 'except' or 'not': left out too, or taken? name what to leave out "
     "('except the red one and the blue one')"),
    ("pick the nut and not the screw but the washer",
     "I cannot tell what 'but …' says about the object after 'not …': say it again as one "
     "phrase"),
]


@pytest.mark.parametrize(("text", "error"), REFUSED, ids=[t for t, _ in REFUSED])
def test_the_refusal(text: str, error: str, lexicon: Lexicon) -> None:
    frame = parse(text, lexicon).to_json()
    assert (frame["ok"], frame["steps"], frame["error"]) == (False, [], error)
