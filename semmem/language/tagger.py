"""Word tokens to tagged phrases, with spelling correction, against one lexicon.

A ``Vocabulary`` is compiled once from a ``Lexicon``: the domain phrases (types with their
regular and irregular plurals, robots, colours, sizes with their comparatives, superlatives
built from the size terms, shapes, action verbs with their -ing forms), the function
phrases of ``grammar``, and a ``SpellingCorrector`` over all their words. ``Vocabulary.tag``
then turns tokens into ``Tag`` records by longest match; on equal length a domain phrase
wins over a function phrase, so that what the ontology says comes first.
"""

from __future__ import annotations

import re
from collections.abc import Collection
from dataclasses import dataclass
from typing import Any

from semmem.language import morphology
from semmem.language.grammar import function_phrases
from semmem.language.lexicon import Lexicon
from semmem.language.normalize import FINAL_MARKS, INNER_MARKS, tokenize
from semmem.language.spelling import SpellingCorrector, common_english_words

#: Longest number written in digits that is read as a quantity (longer: a word not understood).
MAX_DIGITS = 9

#: An ordinal written with digits: "3rd", "2nd", "21st".
_DIGIT_ORDINAL = re.compile(r"(\d{1,3})(?:st|nd|rd|th)")

#: Tags that continue a noun phrase after its determiner: "on the left tray" is "on" + "the
#: left tray", not the side "on the left" followed by a stray noun.
_NOUN_CONTINUES = frozenset({"type", "color", "size", "shape", "one", "ones", "super"})
#: Words for the front and back of a row that the grammar also reads as other words
#: ("back" is a particle, "front" a filler): before a noun they name the end of a row.
_ROW_WORDS = {"front": "front", "back": "back", "rear": "back"}

#: Kinds of function words that turn an instruction's meaning around: no misspelt word is
#: corrected into one of them (it stays unknown, and is asked about).
_LOGIC_KINDS = frozenset({"neg", "but", "corr", "except", "or", "nor", "either", "neither"})
#: Words after which a word is a noun: possessives and articles ("my hand", "the lift").
_BEFORE_NOUNS = frozenset({"my", "your", "his", "her", "its", "our", "their", "the", "a", "an"})

#: Words of multi-word fillers that carry meaning alone ("turn", "arm", "place"): met outside
#: their phrase they are words like any other, never silently dropped.
_CONTENT_WORDS = frozenset({
    "hand", "hands", "arm", "arms", "side", "place", "position", "favour", "favor", "way",
    "work", "surface", "look", "turn", "step", "search", "spot", "straight", "forward",
    "closer", "point", "view", "top", "bottom", "left", "right", "front", "back",
})


@dataclass(frozen=True)
class Tag:
    """One tagged phrase of an instruction.

    Attributes:
        kind: ``type``, ``robot``, ``color``, ``size``, ``shape``, ``super``, ``action``,
            ``unknown``, ``comma``, ``end``, or a function kind of ``grammar``.
        value: the term or grammatical value: a class name, a colour term, ``(class,
            plural)`` for types, a relation tuple, an int for numbers.
        words: the words matched, after spelling correction.
    """

    kind: str
    value: Any
    words: tuple[str, ...]

    @property
    def text(self) -> str:
        """The words matched, joined by spaces."""
        return " ".join(self.words)


class Vocabulary:
    """Every phrase the parser knows, compiled from one lexicon.

    Args:
        lexicon: the domain words, from the ontology.
    """

    def __init__(self, lexicon: Lexicon) -> None:
        self.lexicon = lexicon
        domain: dict[tuple[str, ...], tuple[str, Any]] = {}

        def add(phrase: str, kind: str, value: Any) -> None:
            # the same tokenizer as the instruction's, so "O'Ring" or "M8 nut (hex)" match
            key = tuple(
                t for t in tokenize(phrase)
                if t not in INNER_MARKS and t not in FINAL_MARKS and t not in ("(", ")")
            )
            if key:
                domain.setdefault(key, (kind, value))

        for noun, cls in lexicon.types.items():
            add(noun, "type", (cls, False))
        for noun, cls in lexicon.types.items():
            add(morphology.plural(noun), "type", (cls, True))
        for plural_word, singular_word in lexicon.plurals.items():
            plural_cls = lexicon.types.get(singular_word)
            if plural_cls is not None:
                add(plural_word, "type", (plural_cls, True))
        for name, robot in lexicon.robots.items():
            add(name, "robot", robot)
        for word, color in lexicon.colors.items():
            add(word, "color", color)
        for word, size in lexicon.sizes.items():
            add(word, "size", size)
        for word, size in lexicon.sizes.items():
            if " " not in word and not word.endswith("er"):
                add(morphology.comparative(word), "size", size)
                add(morphology.superlative(word), "super", morphology.superlative(size))
        for word, shape in lexicon.shapes.items():
            add(word, "shape", shape)
        for verb, action in lexicon.actions.items():
            add(verb, "action", action)
        plain_words = {w for key in domain for w in key}
        gerunds: set[str] = set()
        for verb, action in lexicon.actions.items():
            gerund = morphology.gerund(verb)
            add(gerund, "action", action)
            gerunds.update(w for w in gerund.split()[:1] if w not in plain_words)
        self.domain = domain
        self.function = function_phrases()
        self._dropped = _without_article(self.function, domain)
        self._dropped_first = frozenset(k[0] for k in self._dropped)
        self._dropped_longest = max((len(k) for k in self._dropped), default=0)
        self.max_len = max(len(k) for k in (*domain, *self.function))
        domain_words = {w for key in domain for w in key} - gerunds
        function_words = {w for key in self.function for w in key}
        # the short words of negation, choice and correction turn an instruction's meaning
        # around: a misspelt word is never read as one ("abut" is no "but", "nto" no "not")
        logic = {w for key, (kind, _) in self.function.items()
                 if kind in _LOGIC_KINDS and len(key) == 1 for w in key if len(w) <= 4}
        logic -= domain_words
        self.speller = SpellingCorrector(domain_words, function_words - logic, gerunds | logic,
                                         common_english_words())
        filler_words = {w for key, (kind, _) in self.function.items()
                        if kind in ("filler", "cop", "relpron", "opframe") for w in key}
        self._function_words = frozenset(filler_words - domain_words - _CONTENT_WORDS)

    def normalise_words(self, tokens: list[str]) -> tuple[list[str], list[str]]:
        """Split unknown hyphenated words and correct misspelt ones.

        Args:
            tokens: output of ``normalize.tokenize``.

        Returns:
            The words (each known word kept, each misspelt word replaced by its correction,
            each unknown word kept as it is) and, in the same positions, the words as
            written.
        """
        out: list[str] = []
        written: list[str] = []
        for token in tokens:
            if "-" in token and not self.speller.is_known(token):
                parts = [p for p in token.split("-") if p]
            else:
                parts = [token]
            for part in parts:
                written.append(part)
                if self.speller.is_known(part) or not part.isalpha():
                    out.append(part)
                else:
                    out.append(self.speller.correct(part) or part)
        return out, written

    def _domain_across_parens(self, words: list[str], i: int) -> Tag | None:
        """A domain phrase whose label has parentheses ("M8 nut (hex)"), typed with them."""
        if "(" not in words[i + 1 : i + self.max_len + 2]:
            return None
        plain: list[str] = []
        j = i
        best: Tag | None = None
        while j < len(words) and len(plain) < self.max_len:
            if words[j] not in ("(", ")"):
                plain.append(words[j])
                entry = self.domain.get(tuple(plain))
                if entry is not None and len(plain) > 1:
                    end = j + 1
                    if end < len(words) and words[end] == ")":
                        end += 1
                    best = Tag(entry[0], entry[1], tuple(words[i:end]))
            j += 1
        return best if best is not None and "(" in best.words else None

    def _article_dropped(self, words: list[str], i: int) -> Tag | None:
        """A side, an end of a row or a relation said without its "the" ("put the nut on
        left side", "pick nut on far right", "put nut to left of box", "the nut farthest to
        right"): the phrase with "the" after its preposition, over the words as written.
        Without it, "on far right" was "on" the rightmost object, and "farthest to right"
        the nut right of the robot and furthest from it."""
        if words[i] not in self._dropped_first:
            return None
        for length in range(min(self._dropped_longest, len(words) - i), 1, -1):
            entry = self._dropped.get(tuple(words[i:i + length]))
            if entry is not None:
                return Tag(entry[0], entry[1], tuple(words[i:i + length]))
        return None

    def tag(self, words: list[str], written: list[str] | None = None) -> list[Tag]:
        """Tag words by longest match over the domain and function phrases.

        A corrected word that still matches no phrase is given back as written: a
        correction is kept only where it makes a phrase the parser knows.

        Args:
            words: corrected tokens (``normalise_words``).
            written: the same tokens as written; defaults to ``words``.

        Returns:
            Tags in order; a word that no phrase covers is a ``num`` (digits), ``comma``,
            ``end`` or ``unknown`` tag; a word of a filler phrase met outside it (unless it
            carries meaning alone, ``_CONTENT_WORDS``), and a single letter, is a ``filler``.
        """
        tags: list[Tag] = []
        i, n = 0, len(words)
        while i < n:
            word = words[i]
            if word in INNER_MARKS:
                tags.append(Tag("comma", None, (word,)))
                i += 1
                continue
            if word in FINAL_MARKS:
                tags.append(Tag("end", None, (word,)))
                i += 1
                continue
            found: Tag | None = None
            for length in range(min(self.max_len, n - i), 0, -1):
                key = tuple(words[i : i + length])
                entry = self.domain.get(key) or self.function.get(key)
                if entry is not None:
                    found = Tag(entry[0], entry[1], key)
                    break
            dropped = self._article_dropped(words, i)
            if dropped is not None and (found is None or len(dropped.words) > len(found.words)):
                found = dropped
            span = self._domain_across_parens(words, i)
            if span is not None and (found is None or len(span.words) > len(found.words)):
                found = span
            if found is None:
                ordinal = _DIGIT_ORDINAL.fullmatch(word)
                if ordinal is not None and int(ordinal.group(1)) > 0:
                    found = Tag("ordnum", int(ordinal.group(1)), (word,))
                elif word.isdecimal():
                    if len(word) <= MAX_DIGITS:
                        found = Tag("num", int(word), (word,))
                    else:
                        found = Tag("unknown", word, (word,))
                else:
                    original = written[i] if written is not None else word
                    if original in self._function_words or len(original) < 2:
                        found = Tag("filler", None, (original,))
                    else:
                        found = Tag("unknown", original, (original,))
            tags.append(found)
            i += len(found.words)
        return _in_context(tags, self.lexicon.placing)


def _in_context(tags: list[Tag], placing: Collection[str] = ()) -> list[Tag]:
    """Re-read the tags whose kind depends on their neighbours.

    - number words in a row are one number ("twenty one", "one hundred");
    - "on the left" / "to the right" followed by a noun is the preposition and "the left
      tray" ("put the washer on the left tray");
    - "front", "back", "rear" between a determiner or an adjective and a noun name the end of
      a row ("the back black nut"), and so right after a verb ("pick front nut"; not "back"
      after a placing verb, ``placing``: "put back nut" puts the nut back);
    - a verb of the lexicon after a possessive or an article is a noun nobody defined ("put
      it in my hand");
    - "wait" opening an instruction (after the robot's name too) before a comma is a
      correction marker ("wait, not the nut, the washer");
    - a shade before a colour is that colour ("dark red", "light blue"); "in" a colour with no
      noun after it is the object's colour ("the nut in red");
    - "next" right between two objects is asked about ("the nut next the box": "next to",
      or "then"?);
    - "the same" before a noun or an adjective is ``same`` ("the same box"), else the pronoun
      "it" ("do the same", "pick the same");
    - "and next to …" is "and" and the relation "next to", not "and next" (then) and "to";
    - "right" of a relation after "top", "bottom", "front", "back" is the direction "top
      right" (refused), not "right above".
    """
    out: list[Tag] = []
    i = 0
    while i < len(tags):
        tag = tags[i]
        nxt = tags[i + 1] if i + 1 < len(tags) else None
        number = _number_in_words(tags, i)
        if number is not None:
            value, length = number
            out.append(Tag("num", value, tuple(w for t in tags[i:i + length] for w in t.words)))
            i += length
            continue
        if (tag.kind == "side" and len(tag.words) == 3 and tag.words[1] == "the"
                and tag.words[0] in ("on", "to") and nxt is not None
                and nxt.kind in _NOUN_CONTINUES):
            relation = ("on", "at") if tag.words[0] == "on" else ("to", "dest")
            side = tag.words[2]
            out.extend((Tag("rel", relation, tag.words[:1]), Tag("det", "def", ("the",)),
                        Tag("extreme", side, (side,))))
            i += 1
            continue
        if (len(tag.words) == 1 and tag.words[0] in _ROW_WORDS and out and nxt is not None
                and (out[-1].kind in ("det", "quant", "num", "color", "size", "shape", "dem")
                     # "pick front nut"; not "put back nut": a placing verb's "back"
                     or (out[-1].kind == "action"
                         and (tag.words[0] != "back" or out[-1].value not in placing)))
                and nxt.kind in _NOUN_CONTINUES):
            out.append(Tag("extreme", _ROW_WORDS[tag.words[0]], tag.words))
            i += 1
            continue
        if (len(tag.words) == 1 and tag.words[0] in _SHADES and tag.kind in ("color", "unknown")
                and nxt is not None and nxt.kind == "color"):
            # "dark red" is red (it was black or red), "light blue" blue: a shade of a colour
            out.append(Tag("color", nxt.value, (*tag.words, *nxt.words)))
            i += 2
            continue
        if (tag.kind == "conj" and tag.words == ("next",) and out
                and out[-1].kind in ("type", "one", "ones") and nxt is not None
                and nxt.kind in ("det", "num", "type", "color", "size", "shape")):
            # "pick the nut next the box": "next to the box", or "then the box"? (it picked
            # the box too)
            out.append(Tag("nextwhich", None, tag.words))
            i += 1
            continue
        if (tag.kind == "rel" and tag.words == ("in",) and nxt is not None
                and nxt.kind == "color" and out and out[-1].kind in ("type", "one", "ones")
                and (i + 2 >= len(tags) or tags[i + 2].kind not in _NOUN_CONTINUES)):
            # "the nut in red" is red (it was a nut inside a red object): "in" and a colour
            # with no noun after it say what colour the object is
            out.append(Tag("relpron", None, tag.words))
            i += 1
            continue
        if tag.kind == "action" and out and out[-1].words[-1] in _BEFORE_NOUNS:
            # "my hand", "the lift": a verb of the lexicon used as a noun is not understood
            out.append(Tag("unknown", tag.words[-1], tag.words))
            i += 1
            continue
        if (all(t.kind in ("robot", "comma", "filler") for t in out)  # "YuMi, wait, …"
                and tag.kind == "unknown" and tag.value == "wait" and nxt is not None
                and nxt.kind == "comma"):
            out.append(Tag("corr", None, tag.words))
            i += 1
            continue
        if (tag.kind == "rel" and len(tag.words) > 1 and tag.words[0] == "right" and out
                and out[-1].kind in ("extreme", "rowend")
                and out[-1].value in ("top", "bottom", "front", "back")):
            # "at the very top right above the washer": "top right" is two directions, not
            # the top and "right above"
            out.append(Tag("compound", f"{out[-1].words[-1]} right", tag.words[:1]))
            out.append(Tag("rel", tag.value, tag.words[1:]))
            i += 1
            continue
        if (tag.kind == "conj" and tag.words[-1] == "next" and nxt is not None
                and nxt.kind == "rel" and nxt.words[0] == "to"):
            # "… and next to the washer": "and" and the relation "next to", not "and next"
            out.append(Tag("conj", "and", tag.words[:-1]))
            out.append(Tag("rel", ("next_to", "at"), ("next", *nxt.words)))
            i += 2
            continue
        if tag.kind == "same" and (nxt is None or nxt.kind not in _NOUN_CONTINUES):
            # "the same" alone is "it"; "the same box" keeps its noun (grounding: the box
            # mentioned last)
            out.append(Tag("pron", "it", tag.words))
            i += 1
            continue
        out.append(tag)
        i += 1
    return out


_UNIT_KINDS = ("num", "one")

#: Words for a shade of the colour after them ("dark" alone is the colour black).
_SHADES = frozenset({"dark", "light", "bright", "pale", "deep"})

#: Prepositions whose "the" telegraphic instructions leave out before a side or an end of a
#: row ("on left", "at back", "to left of"); not "in": "in front" is not "in the front".
_DROPS_ITS_ARTICLE = frozenset({"on", "at", "to", "from"})
_DROPPED_KINDS = frozenset({"side", "rowend", "rel", "fromside", "extreme"})


def _without_article(function: dict[tuple[str, ...], Any],
                     domain: dict[tuple[str, ...], Any]) -> dict[tuple[str, ...], Any]:
    """The phrases of sides, row ends and relations with the "the" after a preposition left
    out ("on far right" for "on the far right"), to their entries; a phrase that is a phrase
    of its own without it is not among them."""
    out: dict[tuple[str, ...], Any] = {}
    for key, entry in function.items():
        if entry[0] not in _DROPPED_KINDS:
            continue
        for at in range(min(3, len(key) - 1)):
            if key[at] in _DROPS_ITS_ARTICLE and key[at + 1] == "the":
                short = (*key[:at + 1], *key[at + 2:])
                if len(short) > 1 and short not in function and short not in domain:
                    out.setdefault(short, entry)
    return out


def _number_in_words(tags: list[Tag], i: int) -> tuple[int, int] | None:
    """The value and tag count of a number of several words starting at ``i`` ("twenty
    one", "one hundred", "two thousand five hundred"), or None for a single word."""
    total = current = 0
    j = i
    last: str | None = None  # "unit", "ten", "mult"
    while j < len(tags):
        tag = tags[j]
        if tag.kind in _UNIT_KINDS and isinstance(tag.value, int) and tag.words[0].isalpha():
            value = tag.value
            if 20 <= value <= 90 and value % 10 == 0:
                if last in ("unit", "ten"):
                    break
                current += value
                last = "ten"
            elif 1 <= value <= 19:
                if last == "unit" or (last == "ten" and value > 9):
                    break
                current += value
                last = "unit"
            else:
                break
        elif tag.kind == "mult" and last in ("unit", "ten"):
            if tag.value == 100:
                current *= 100
            else:
                total, current = (total + current) * tag.value, 0
            last = "mult"
        elif (tag.kind == "conj" and tag.value == "and" and last == "mult"
              and j + 1 < len(tags) and tags[j + 1].kind in _UNIT_KINDS):
            pass  # "one hundred and five"
        else:
            break
        j += 1
    if j - i < 2 or last is None:
        return None
    return total + current, j - i
