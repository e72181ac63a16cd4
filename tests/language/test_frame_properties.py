"""Properties of the frames of generated instructions (issue 25).

Sentences are built from slots (verb, number, colour, size, head, a relation and its anchor, a
proximity and its anchor, a rank, a destination), each slot a choice among words of different
meaning, with some of the readings the parser must refuse mixed in (a verb with no object, two
verbs sharing one, parts of objects, two directions at once, "away from", phrases without a
head). For every sentence:

- no ``ok: true`` frame has a step without an object, a destination that names nothing, or any
  other problem of ``semmem.language.checks``;
- no word is unaccounted for: put another word of different meaning into any one slot of a
  sentence read ok, and the frame changes or the sentence is refused. A word whose meaning
  the reading dropped ("away" in "away from", "upper" in "the upper left", the superlative of
  "closest to you") leaves the frame as it was, and fails this.
"""

from __future__ import annotations

import random
from dataclasses import dataclass

from hypothesis import given, settings
from hypothesis import strategies as st

from semmem.language.checks import problems
from semmem.language.corpus import frame_json
from semmem.language.lexicon import Lexicon
from semmem.language.parser import parse

PICK_VERBS = ("pick", "grab", "take")
PLACE_VERBS = ("put", "place", "move")
NUMBERS = ("", "two", "three")
COLOURS = ("", "red", "blue", "green")
SIZES = ("", "small", "big")
HEADS = ("nut", "screw", "washer", "bolt", "clip")
RELATIONS = ("", "next to", "left of", "behind", "in front of", "on", "in", "directly behind")
PROXIMITIES = ("", "closest to", "furthest from", "nearest to")
PARTICIPANTS = ("you", "me", "the box", "the tray")
RANKS = ("", "second from the left", "third from the right")
ANCHORS = ("box", "tray", "bin", "nut", "washer")
DESTINATIONS = ("into", "onto", "next to", "left of", "behind")
#: Pieces the parser must not read as anything else (docs/language.md, "Refused").
TRAPS = ("", "away from the box", "to the upper left of the tray", "in the middle of the row",
         "to the top of the box", "southwest of the bin", "the upper")


@dataclass
class Sentence:
    """A generated instruction: a value per slot."""

    slots: dict[str, str]

    def text(self) -> str:
        s = self.slots
        plural = s["number"] != ""
        head = s["head"] + ("es" if s["head"].endswith("sh") else "s" if plural else "")
        words = [s["verb"]]
        if s["shared"]:
            words += ["and", s["shared"]]
        if s["object"] == "none":
            return " ".join(words)
        words += ["the", s["number"], s["colour"], s["size"], head]
        if s["relation"]:
            words += [s["relation"], "the", s["anchor"]]
        if s["proximity"]:
            words += [s["proximity"], s["participant"]]
        if s["rank"]:
            words += [s["rank"]]
        if s["verb"] in PLACE_VERBS or s["shared"] in PLACE_VERBS:
            words += [s["destination"], "the", s["container"]]
        if s["trap"]:
            words += [s["trap"]]
        return " ".join(w for w in words if w)


#: What each slot's words mean: two words of one slot with different meanings must give
#: different frames (synonyms, such as "closest to" and "nearest to", share a meaning).
MEANING: dict[str, dict[str, str]] = {
    "verb": {v: "pick" for v in PICK_VERBS} | {v: "place" for v in PLACE_VERBS},
    "number": {v: v for v in NUMBERS},
    "colour": {v: v for v in COLOURS},
    "size": {v: v for v in SIZES},
    "head": {v: v for v in HEADS},
    "relation": {v: v for v in RELATIONS} | {"directly behind": "behind"},
    "anchor": {v: v for v in ANCHORS},
    "proximity": {"": "", "closest to": "nearest", "nearest to": "nearest",
                  "furthest from": "furthest"},
    "participant": {v: v for v in PARTICIPANTS},
    "rank": {v: v for v in RANKS},
    "destination": {v: v for v in DESTINATIONS},
    "container": {v: v for v in ("box", "tray", "bin")},
}


_CHOICES = {
    "verb": PICK_VERBS + PLACE_VERBS,
    "shared": ("",) * 6 + PICK_VERBS[:1] + PLACE_VERBS[:1],
    "object": ("np",) * 9 + ("none",),
    "number": NUMBERS, "colour": COLOURS, "size": SIZES, "head": HEADS,
    "relation": RELATIONS, "anchor": ANCHORS, "proximity": PROXIMITIES,
    "participant": PARTICIPANTS, "rank": RANKS, "destination": DESTINATIONS,
        "container": ("box", "tray", "bin"), "trap": TRAPS[:1] * 8 + TRAPS[1:],
}


def sentences() -> st.SearchStrategy[Sentence]:
    """Sentences, a value drawn for every slot."""
    return st.builds(Sentence, st.fixed_dictionaries(
        {k: st.sampled_from(v) for k, v in _CHOICES.items()}))


def drawn(rng: random.Random) -> Sentence:
    """One sentence drawn with ``rng``."""
    return Sentence({k: rng.choice(v) for k, v in _CHOICES.items()})


def _check(sentence: Sentence, lexicon: Lexicon) -> bool:
    """Both properties for one sentence; returns whether it was read ok."""
    text = sentence.text()
    frame = parse(text, lexicon)
    if not frame.ok:
        assert frame.error, text
        return False
    assert problems(frame) == [], (text, frame.to_json())
    assert all(step.object is not None for step in frame.steps), text
    assert not sentence.slots["trap"], f"a trap was read: {text!r} -> {frame.to_json()}"
    got = frame_json(frame)
    for slot, meanings in MEANING.items():
        if not _said(sentence, slot):
            continue
        for value, meaning in meanings.items():
            if meaning == meanings[sentence.slots[slot]]:
                continue
            other = Sentence({**sentence.slots, slot: value})
            changed = parse(other.text(), lexicon)
            if changed.ok:
                assert frame_json(changed) | {"instruction": text} != got, (
                    f"{slot}={value!r}: {other.text()!r} reads as {text!r}: {got}")
    return True


def _said(sentence: Sentence, slot: str) -> bool:
    """Whether the slot's word is in the sentence at all."""
    s = sentence.slots
    if s["object"] == "none":
        return slot == "verb"
    needs = {"anchor": "relation", "participant": "proximity"}
    if slot in needs and not s[needs[slot]]:
        return False
    if slot in ("destination", "container"):
        return s["verb"] in PLACE_VERBS or s["shared"] in PLACE_VERBS
    return True


@settings(max_examples=150, deadline=None)
@given(sentence=sentences())
def test_generated_sentences_keep_the_properties(sentence: Sentence, lexicon: Lexicon) -> None:
    _check(sentence, lexicon)


def _readable(sentence: Sentence) -> bool:
    """Whether the grammar takes the sentence: an object, no trap, one rank at most."""
    s = sentence.slots
    return s["object"] == "np" and not s["trap"] and not (s["rank"] and s["proximity"]) \
        and not (s["proximity"] and s["number"])


def test_most_generated_sentences_are_read_and_keep_the_properties(lexicon: Lexicon) -> None:
    """A seeded sweep: the properties hold, and they are not kept by refusing everything:
    nearly all the sentences the grammar takes are read."""
    rng = random.Random(25)
    sweep = [drawn(rng) for _ in range(600)]
    read = {id(s) for s in sweep if _check(s, lexicon)}
    readable = [s for s in sweep if _readable(s)]
    taken = sum(id(s) in read for s in readable)
    assert len(readable) >= 60 and taken >= 0.9 * len(readable), (
        f"{taken} of {len(readable)} readable sentences read: "
        + "; ".join(s.text() for s in readable if id(s) not in read)[:2000])


def test_the_traps_are_refused(lexicon: Lexicon) -> None:
    for trap in TRAPS[1:]:
        frame = parse(f"put the red nut {trap}", lexicon)
        assert not frame.ok and frame.error, (trap, frame.to_json())
    for text in ("pick", "grasp and", "pick and place", "put the nut on the one"):
        assert not parse(text, lexicon).ok, text
