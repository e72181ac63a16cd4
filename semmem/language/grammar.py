"""The function words and phrases of instructions: grammar, never domain words.

Every entry maps a lowercase phrase (a tuple of words) to a ``(kind, value)`` pair; the
tagger matches them, longest first, beside the lexicon's domain phrases. Kinds:

``det``       articles: ``the`` (value ``"def"``), ``a``/``an``/``any`` (``"indef"``)
``quant``     ``all``, ``every``, ``each`` (value ``"all"``)
``num``       number words and ``both``, ``a couple of`` (an int)
``one``       "one", either a number or a head noun ("the red one")
``ones``      "ones" (a plural head noun)
``pron``      ``it``, ``them``, ``that one`` (value: the normalised pronoun)
``dem``       ``that``/``this`` (value ``"sg"``), ``those``/``these`` (``"pl"``)
``me``        the operator as an object: ``me``, ``us``
``you``       the robot as an anchor ("in front of you"); a filler elsewhere
``rel``       spatial prepositions; value ``(relation, mode)`` with mode ``at`` (where an
              object is), ``dest`` (where it goes: "into", "onto", "to") or ``src`` (where it
              comes from: "from" and "out of" read as ``in``, "off" as ``on``); after an
              intensifier ("directly", "right", "just" …) the same relation
``side``      a side without an anchor: value ``(relation, anchor pronoun, frame)``:
              "on the left" is left of the robot ("you"); "on my left" is left of the
              operator ("me") in the operator's frame
``opframe``   "from my point of view" and the like: left/right relations of the phrase are
              in the operator's frame
``cop``       ``is``, ``are``; ``relpron`` ``which``, ``who`` (``that`` is a ``dem``)
``neg``       ``not``; ``except`` "except (for)", "other than", "apart from"; ``but``: a
              negation after a clause ("all the nuts but the blue ones"), a turn back to
              what is meant after a negation in a correction ("not the small one but …")
``corr``      correction markers: "no", "nope", "I meant", "instead", "sorry", …
``conj``      ``and`` (value ``"and"``) and step sequencers ``then``, "and then", "after
              that", "afterwards", "next", "finally" (value ``"then"``)
``other``     "other", "another", "different": not the one referred to before, read as
              ``negated: {"pronoun": "that one"}`` ("different" with several: refused)
``participle`` "lying", "sitting", "located" … between a noun and its relation
``of``        ``of``
``particle``  verb particles left behind ("pick it up", "put the nut down")
``table``     the work table, a known referent that is no scene object
``motion``    verbs that only move the robot or set the scene ("go to the box and …",
              "turn around", "walk over to …"); ``find``: "find", "locate", "look for"
``held``      "grasped", "held" … before a noun: the object held ("the grasped object")
``ordnum``    ordinals: "first" … "tenth" (an int), "last" (value ``"last"``)
``extreme``   "leftmost", "left most", "rightmost", "top", "topmost", "bottom" …, and
              "left"/"right" before a noun (value: the side counted from)
``fromside``  "from the left", "from the right", "from the top" … after an ordinal (value:
              ``(side, frame)``)
``neither``   "neither"; ``nor``: "nor"; ``or``: "or"
``paren``     "(" and ")": a parenthesised phrase is read as an apposition
``rowend``    "at the back", "at the front", "at the top" … after a noun: the first of a row
              counted from that side (value: the side)
``vague``     "some", "several", "a few", "many" …: no number; the robot asks how many
``wh``        "what", "whatever", "anything", "where" …: objects or places nobody named
``deictic``   "there", "here", "over there": a place only the operator sees; read only as
              the destination of a placing verb (none said: asked) or as the place a motion
              clause went to
``exist``     "there is/are"; ``reciprocal`` "each other", "one another"; ``either``
``mult``      "hundred", "thousand" in a number written in words ("one hundred")
``prox``      "closest (to)", "nearest", "furthest (away) (from)", "closer", "farther" …:
              proximity, a superlative over distance; value ``(relation, preposition)``
``region``    "the top of", "in the middle of", "the corner of", "center" …: a part of
              an object or the middle of a group, no place (refused)
``compound``  "north", "southwest", "diagonally", "upper left", "top right" …: a board's
              directions or two at once (refused)
``away``      "away from", "far from": where a part must not be (refused)
``amount``    "a bit", "slightly", "a little": a distance nobody measured (refused)
``everything`` every object ("everything on the tray")
``same``      "the same" before a noun ("the same box"); alone it is the pronoun "it"
``filler``    politeness, greetings, adverbs and auxiliaries that carry no role ("could you",
              "please", "I'd like you to", "hey", "carefully", "for me")
"""

from __future__ import annotations

from typing import Any

Entry = tuple[str, Any]

_NUMBERS = (
    "one",
    "two",
    "three",
    "four",
    "five",
    "six",
    "seven",
    "eight",
    "nine",
    "ten",
    "eleven",
    "twelve",
    "thirteen",
    "fourteen",
    "fifteen",
    "sixteen",
    "seventeen",
    "eighteen",
    "nineteen",
    "twenty",
)

_FILLERS = """
please|kindly|pls|plz|could you|can you|would you|will you|could you please|can you please|
would you please|will you please|would you kindly|could you kindly|i need you to|
i would like you to|i want you to|i would love you to|i would like for you to|
i need you to please|we need you to|i would appreciate it if you could|go ahead and|
go and|now|right now|just|hey|hi|hello|ok|okay|alright|all right|yo|so|well|um|uh|
first|first of all|also|too|again|carefully|gently|quickly|slowly|for me|thanks|thank you|
thank|please do|do|try to|you|dear|buddy|mate|let us|lets|you should|you can|you could|
you need to|you must|be so kind as to|be a dear and|would you mind|do you mind|mind|
immediately|hey there|hi there|hello there|now then|then please|as well|
if you can|if possible|if you could|when you can|asap|with care|would|could|can|will|
need|want|like|i|we|to|yes|sure|great|good|fine|very|really|only|exactly|other|
same|hand side|front|back|mine|my|your|
our|its|their|oh|hmm|er|okay then|and please|please and|
of course|at once|straight away|maybe|perhaps|possibly|probably|possible|
do me a favour and|do me a favor and|if you would|if you do not mind|can i ask you to|
may i ask you to|i ask you to|ask|be careful and|be careful|careful|be quick and|
with your left hand|with your right hand|with the left hand|with the right hand|
with your left arm|with your right arm|with the left arm|with the right arm|
using your left arm|using your right arm|using the left arm|using the right arm|
with both hands|with both arms|left arm|right arm|left hand|right hand|with one hand|
in place|back in place|in its place|into place|back into place|in position|
from your point of view|from your perspective|from your side|from your view|as you see it|
from where you are|from the robot point of view|from the robot perspective|

""".replace("\n", "")

_RELATIONS: dict[str, tuple[str, str]] = {}


def _rel(relation: str, mode: str, phrases: str) -> None:
    for phrase in phrases.split("|"):
        _RELATIONS[phrase.strip()] = (relation, mode)


for _side, _rname in (("left", "left_of"), ("right", "right_of")):
    _rel(
        _rname,
        "at",
        "|".join(
            p.format(s=_side)
            for p in (
                "{s} of",
                "to the {s} of",
                "on the {s} of",
                "on the {s} side of",
                "to the {s} side of",
                "on the {s} hand side of",
                "to the {s} hand side of",
                "at the {s} of",
                "{s} side of",
                "to the {s}-hand side of",
                "on the {s}-hand side of",
                "on the {s}hand side of",
                "to the {s}hand side of",
                "{s}hand side of",
                "to the immediate {s} of",
                "on the immediate {s} of",
            )
        ),
    )
_rel(
    "next_to",
    "at",
    "next to|beside|by|near|near to|close to|nearby|alongside|"
    "by the side of|adjacent to|right next to|close by|at the side of|neighbouring|"
    "neighboring",
)
_rel("behind", "at", "behind|in back of|at the back of|back of|right behind|to the back of|"
     "at the rear of|to the rear of|in the back of|on the back side of")
_rel("in_front_of", "at", "in front of|right in front of|ahead of|to the front of|"
     "at the front of|in the front of|on the front side of")
_rel("in", "at", "in|inside|inside of|within|in the inside of")
_rel("between", "at", "between|in between|in the middle between|midway between")
_rel("under", "at", "under|below|beneath|underneath|under neath|right under|right below")
_rel("above", "at", "above|right above|over the top of|hovering above")
_rel("on", "at", "on|on top of|upon|atop|on the top of")
_rel("in", "dest", "into|in to|inside to")
_rel("on", "dest", "onto|on to|onto the top of")
_rel("to", "dest", "to|towards|toward|over to|across to|back to")
_rel("in", "dest", "back into|over into|back inside")
_rel("on", "dest", "back onto|back on top of")
_rel("in", "src", "from|out of|from inside|from within|from inside of|out from")
_rel("on", "src", "off|off of|from on top of|from the top of")
#: Words before a relation that only stress it: "directly behind the box" is behind the box.
INTENSIFIERS = ("directly", "right", "just", "immediately", "exactly", "straight")
for _phrase, (_relname, _mode) in list(_RELATIONS.items()):
    if _mode in ("at", "dest") and _phrase.split()[0] not in INTENSIFIERS:
        for _word in INTENSIFIERS:
            _RELATIONS.setdefault(f"{_word} {_phrase}", (_relname, _mode))
# "from" before a relation: where the object is taken from ("from the left side of the box",
# "from behind the tray"); the relation is the one of the phrase after "from"
for _phrase, (_relname, _mode) in list(_RELATIONS.items()):
    if _mode == "at" and _relname not in ("in", "on"):
        _RELATIONS.setdefault(f"from {_phrase}", (_relname, "src"))
for _side, _rname in (("left", "left_of"), ("right", "right_of")):
    for _tmpl in ("from the {s} of", "from the {s} side of", "from the {s} hand side of",
                  "from the {s}-hand side of"):
        _RELATIONS[_tmpl.format(s=_side)] = (_rname, "src")

_SIDES: dict[str, tuple[str, str, str | None]] = {}
for _side, _rname in (("left", "left_of"), ("right", "right_of")):
    for _tmpl in (
        "on the {s}",
        "to the {s}",
        "at the {s}",
        "on the {s} side",
        "on the {s} hand side",
        "on the {s}-hand side",
        "to the {s} side",
        "on your {s}",
        "to your {s}",
        "on your {s} side",
        "at your {s}",
        "on your {s} hand side",
        "on your {s}-hand side",
        "to your {s} side",
        "to your {s} hand side",
        "on the {s}hand side",
        "on your {s}hand side",
        "directly to your {s}",
        "directly on your {s}",
    ):
        _SIDES[_tmpl.format(s=_side)] = (_rname, "you", None)
    for _tmpl in (
        "on my {s}",
        "to my {s}",
        "at my {s}",
        "on my {s} side",
        "on my {s} hand side",
        "on my {s}-hand side",
        "to my {s} side",
        "by my {s}",
        "on my {s}-hand side",
    ):
        _SIDES[_tmpl.format(s=_side)] = (_rname, "me", "operator")

_OPFRAME = (
    "from my point of view|from my perspective|from my side|from where i stand|"
    "from where i am standing|as i see it|from my view|as seen from me|"
    "seen from me|from me|as i look at it|from my position|from my viewpoint"
)

_CORRECTIONS = (
    "no|nope|nah|i meant|i mean|i said|meant|instead|rather|sorry|wrong one|"
    "wrong|no no|oops|i meant to say|not quite|actually|hold on|hang on|no wait|oh wait|"
    "scratch that|forget that|strike that|"
    "wait a second|wait a moment"
)

_CONJ = {
    "and": "and",
    "plus": "and",
    "as well as": "and",
    "and also": "and",
    "then": "then",
    "and then": "then",
    "after that": "then",
    "and after that": "then",
    "afterwards": "then",
    "afterward": "then",
    "and afterwards": "then",
    "next": "then",
    "and next": "then",
    "finally": "then",
    "and finally": "then",
    "after which": "then",
    "once done": "then",
    "when done": "then",
    "when you are done": "then",
    "once that is done": "then",
    "and when done": "then",
    "subsequently": "then",
    "followed by": "then",
    "later": "then",
}


_ORDINALS = ("first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth",
             "ninth", "tenth")

#: Words for the side a row is counted from, and the words that name its first member.
_SIDES_OF_ROW = {
    "left": ("leftmost", "left most", "left-most", "furthest left", "far left", "farthest left",
             "furthest to the left", "farthest to the left", "furthest to your left",
             "farthest to your left", "most to the left"),
    "right": ("rightmost", "right most", "right-most", "furthest right", "far right",
              "farthest right", "furthest to the right", "farthest to the right",
              "furthest to your right", "farthest to your right", "most to the right"),
    "top": ("top", "topmost", "top most", "uppermost", "highest", "upper"),
    "bottom": ("bottom", "bottommost", "bottom most", "lowest", "lowermost", "lower"),
    "front": ("frontmost", "front most", "foremost"),
    "back": ("rearmost", "backmost", "back most", "hindmost"),
}

#: Proximity, a superlative over distance ("the nut closest to you", "the furthest clip"):
#: ``(relation, preposition)``, the preposition being what introduces the anchor (None: the
#: anchor, if any, follows as "to X" / "from X", or is the robot).
_PROXIMITY: dict[str, tuple[str, str | None]] = {}
for _word in ("closest", "nearest", "closer", "nearer", "most close"):
    _PROXIMITY[_word] = ("nearest", None)  # "the nut nearest the box": the anchor follows
    _PROXIMITY[f"{_word} to"] = ("nearest", "to")
for _word in ("furthest", "farthest", "further", "farther", "most far", "most distant",
              "fartherest", "furtherest"):
    for _tail in ("", " away"):
        _PROXIMITY[f"{_word}{_tail}"] = ("furthest", None)
        _PROXIMITY[f"{_word}{_tail} from"] = ("furthest", "from")

#: A part of an object, or the middle of a group: no place semmem can find ("the top of the
#: bolt", "in the middle of the row", "the corner of the table", "the center nut").
_REGIONS = (
    "the top of|the bottom of|top of|bottom of|the middle of|middle of|the middle|middle|"
    "the center of|the centre of|center of|centre of|the center|the centre|center|centre|"
    "central|the corner of|corner of|corner|the corners of|corners|the edge of|edge of|edge|"
    "the end of|end of|the side of|side of|at the top of|at the bottom of|at the end of|"
    "in the middle|in the center|in the centre|in the middle of|in the center of|"
    "in the centre of|to the top of|to the bottom of|the very middle|the exact center"
)
#: A distance nobody measured ("move the clip a bit to the left"): refused.
_AMOUNTS = ("a bit|a little|a little bit|little bit|slightly|a tad|a touch|somewhat|a bit more|"
            "a little more|a few centimeters|a few centimetres|a few cm")
#: Directions of a board, or two directions at once ("southwest of", "to the upper left of",
#: "diagonally"): one direction at a time, in the cell's words.
_COMPOUND = (
    "north|south|east|west|northeast|northwest|southeast|southwest|north-east|north-west|"
    "south-east|south-west|north east|north west|south east|south west|northern|southern|"
    "eastern|western|diagonally|diagonal|diagonally above|diagonally below|"
    "upper left|upper right|lower left|lower right|top left|top right|bottom left|"
    "bottom right|top-left|top-right|bottom-left|bottom-right|upper-left|upper-right|"
    "lower-left|lower-right"
)

#: "the washer at the back": the first of a row counted from that side (an ordinal).
_ROW_ENDS = {
    "front": ("at the front", "in the front", "at the very front"),
    "back": ("at the back", "in the back", "at the rear", "in the rear", "at the very back"),
    "top": ("at the top", "at the very top"),
    "bottom": ("at the bottom", "at the very bottom"),
    "left": ("on the far left", "at the far left", "to the far left", "on the very left",
             "at the very left", "on the extreme left", "on your far left", "to your far left",
             "at your far left"),
    "right": ("on the far right", "at the far right", "to the far right", "on the very right",
              "at the very right", "on the extreme right", "on your far right",
              "to your far right", "at your far right"),
}

#: Words that say no number ("some nuts"): the robot asks how many.
_VAGUE = (
    "some|several|a few|few|many|a lot of|lots of|a bunch of|a number of|a handful of|"
    "most|most of|plenty of|various|a couple|enough|more|less|fewer"
)
#: Words that stand for objects nobody named ("whatever you find"), or ask a question.
_WH = (
    "what|whatever|which one|whichever|anything|something|nothing|everything else|"
    "where|wherever|when|how|why|whoever|whom|whose"
)
#: Words that point at a place only the operator sees ("put it there").
_DEICTIC = "there|here|over there|over here|right there|right here|in there|in here|out there"

_MOTION = (
    "go|go over|navigate|walk|walk over|head|head over|come|drive|travel|proceed|"
    "turn around|turn left|turn right|turn to the left|turn to the right|turn back|"
    "move over|step over|approach|go back|walk back|head back|make your way|"
    "go straight|walk straight|walk forward|go forward|move forward|move closer"
)
_FIND = "find|locate|look for|search for|spot|identify|look at|go find|go look for"
_HELD = "grasped|held|picked|lifted|gripped|grabbed|carried|holding"
_TABLE = "table|tabletop|table top|workbench|work bench|work table|work surface|worktable"


def function_phrases() -> dict[tuple[str, ...], Entry]:
    """All function phrases, as word tuples, with their ``(kind, value)``."""
    table: dict[str, Entry] = {}
    for phrase in _FILLERS.split("|"):
        if phrase.strip():
            table[phrase.strip()] = ("filler", None)
    for word in ("up", "down", "away", "back", "out", "aside", "over"):
        table[word] = ("particle", None)
    table["zero"] = ("num", 0)
    for rank, word in enumerate(_ORDINALS, start=1):
        table[word] = ("ordnum", rank)
    table["last"] = ("ordnum", "last")
    table["final"] = ("ordnum", "last")
    for side, words in _SIDES_OF_ROW.items():
        for phrase in words:
            table[phrase] = ("extreme", side)
        table[f"from the {side}"] = ("fromside", (side, None))
        table[f"from {side}"] = ("fromside", (side, None))
        table[f"counting from the {side}"] = ("fromside", (side, None))
        table[f"from your {side}"] = ("fromside", (side, None))
        table[f"from my {side}"] = ("fromside", (side, "operator"))
    table["left"] = ("extreme", "left")
    table["right"] = ("extreme", "right")
    for phrase in _MOTION.split("|"):
        table[phrase] = ("motion", None)
    for phrase in _FIND.split("|"):
        table[phrase] = ("find", None)
    for phrase in _HELD.split("|"):
        table[phrase] = ("held", None)
    for phrase in _TABLE.split("|"):
        table[phrase] = ("table", None)
    for side, phrases in _ROW_ENDS.items():
        for phrase in phrases:
            table[phrase] = ("rowend", side)
    for phrase in _VAGUE.split("|"):
        table[phrase] = ("vague", phrase)
    for phrase in _WH.split("|"):
        table[phrase] = ("wh", phrase)
    for phrase in _DEICTIC.split("|"):
        table[phrase] = ("deictic", phrase)
    table["there is"] = table["there are"] = ("exist", None)
    table["each other"] = table["one another"] = ("reciprocal", None)
    table["either"] = ("either", None)
    for word, tens in (("thirty", 30), ("forty", 40), ("fifty", 50), ("sixty", 60),
                       ("seventy", 70), ("eighty", 80), ("ninety", 90)):
        table[word] = ("num", tens)
    table["hundred"] = ("mult", 100)
    table["thousand"] = ("mult", 1000)
    for phrase, entry in _PROXIMITY.items():
        table[phrase] = ("prox", entry)
    for phrase in _REGIONS.split("|"):
        table[phrase] = ("region", phrase)
    for phrase in _COMPOUND.split("|"):
        table[phrase] = ("compound", phrase)
    for phrase in ("away from", "far from", "far away from"):
        table[phrase] = ("away", phrase)
    for phrase in _AMOUNTS.split("|"):
        table[phrase] = ("amount", phrase)
    table["everything"] = ("everything", None)
    for phrase in ("the same", "same"):
        table[phrase] = ("same", None)
    for phrase in ("let go", "let go of", "let it go", "let them go"):
        table[phrase] = ("unknown", phrase)  # no skill of the lexicon: asked, never a motion
    table["neither"] = ("neither", None)
    table["nor"] = ("nor", None)
    table["or"] = ("or", None)
    table["("] = ("paren", "(")
    table[")"] = ("paren", ")")
    for i, word in enumerate(_NUMBERS, start=1):
        table[word] = ("num", i)
    table["one"] = ("one", 1)
    table["ones"] = ("ones", None)
    for phrase, n in (
        ("both", 2),
        ("a couple of", 2),
        ("a pair of", 2),
        ("couple of", 2),
        ("a dozen", 12),
        ("dozen", 12),
    ):
        table[phrase] = ("num", n)
    for phrase in ("the",):
        table[phrase] = ("det", "def")
    for phrase in ("a", "an", "any", "any one", "a single", "single", "just one"):
        table[phrase] = ("det", "indef")
    for phrase in (
        "all",
        "every",
        "each",
        "every single",
        "each and every",
        "all of",
        "every one of",
        "each one of",
        "every single one of",
    ):
        table[phrase] = ("quant", "all")
    for phrase, value in (
        ("it", "it"),
        ("them", "them"),
        ("that one", "that one"),
        ("this one", "that one"),
        ("the same one", "it"),
        ("the very same one", "it"),
        ("those ones", "them"),
        ("these ones", "them"),
        ("all of them", "them"),
        ("both of them", "them"),
        ("they", "them"),
    ):
        table[phrase] = ("pron", value)
    for phrase, value in (("that", "sg"), ("this", "sg"), ("those", "pl"), ("these", "pl")):
        table[phrase] = ("dem", value)
    for phrase in ("me", "us", "myself", "the operator", "operator", "ourselves"):
        table[phrase] = ("me", "me")
    table["you"] = ("you", "you")
    table["yourself"] = ("you", "you")
    for phrase, rel in _RELATIONS.items():
        table[phrase] = ("rel", rel)
    for phrase, side_entry in _SIDES.items():
        table[phrase] = ("side", side_entry)
    for phrase in _OPFRAME.split("|"):
        table[phrase] = ("opframe", None)
    for phrase in (
        "is",
        "are",
        "is colored",
        "is coloured",
        "are colored",
        "are coloured",
        "looks",
        "look",
        "is a",
        "is an",
    ):
        table[phrase] = ("cop", None)
    for phrase in ("which", "who", "which is", "that is", "that are", "which are"):
        table[phrase] = ("relpron", None)
    for phrase in ("not", "but not", "and not", "never", "non"):
        table[phrase] = ("neg", None)
    table["but"] = ("but", None)
    for phrase in ("other", "another", "different", "the other", "a different"):
        table[phrase] = ("other", None)
    for phrase in (
        "sitting",
        "lying",
        "located",
        "standing",
        "resting",
        "positioned",
        "situated",
        "placed",
        "seated",
        "kept",
        "found",
        "stored",
    ):
        table[phrase] = ("participle", None)
    for phrase in (
        "except",
        "except for",
        "other than",
        "apart from",
        "excluding",
        "save for",
        "with the exception of",
        "leave out",
        "leaving out",
        "not including",
        "but leave",
        "aside from",
    ):
        table[phrase] = ("except", None)
    for phrase in _CORRECTIONS.split("|"):
        table[phrase] = ("corr", None)
    for phrase, value in _CONJ.items():
        table[phrase] = ("conj", value)
    table["of"] = ("of", None)
    table["with"] = ("with", None)
    return {tuple(phrase.split()): entry for phrase, entry in table.items()}
