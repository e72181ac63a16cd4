"""Instruction text to lowercase word and punctuation tokens.

Owns what is done to the raw characters before any word is looked up: Unicode
normalisation (NFKC), case folding, typographic apostrophes, English contractions
("I'd" -> "i would", "isn't" -> "is not"), chat abbreviations ("u" -> "you", "pickup" ->
"pick up"; ``normalise`` also says which it expanded), and
splitting into words and the punctuation marks the grammar uses as boundaries (``,`` and
``;`` and ``:`` inside a sentence, ``.``, ``!`` and ``?`` at its end, and parentheses).
Every other character (quotes included) separates words and is otherwise ignored.
"""

from __future__ import annotations

import re
import unicodedata

#: Longest instruction, in characters, that is parsed; longer text gives ``ok: false``.
MAX_CHARS = 2000

#: Characters that are no text at all (controls but tab, line feed and carriage return, which
#: are white space; lone surrogates; non-characters): an instruction holding one is refused on
#: every path (parse, run, the shell, the service), as answers files and piped answers are.
CONTROL_CHARACTERS = re.compile("[\x00-\x08\x0b\x0c\x0e-\x1f\x7f-\x9f\ud800-\udfff"
                                "\ufffe\uffff]")
#: Characters of code, not of speech (braces, brackets, ``$`` …): refused by ``semmem run``
#: before the parser (values are bound parameters, so this is care, not the defence).
CODE_CHARACTERS = re.compile("[`{}<>\\[\\]\\\\$|&^~*=#@%]")

#: Punctuation tokens: clause-inner and sentence-final marks.
INNER_MARKS = frozenset({",", ";", ":"})
FINAL_MARKS = frozenset({".", "!", "?"})

def unspoken_characters(text: str, *, code: bool = False) -> str | None:
    """Why ``text`` cannot be a spoken instruction (it holds control characters, or with
    ``code`` characters of code), naming them; None when it can."""
    bad = set(CONTROL_CHARACTERS.findall(text))
    if code:
        bad |= set(CODE_CHARACTERS.findall(text))
    if not bad:
        return None
    shown = " ".join(repr(c) for c in sorted(bad))
    return (f"the instruction contains characters that are not part of a spoken instruction: "
            f"{shown}; expected words, numbers and the punctuation , . ; : ! ? - ' \" ( )")


_TOKEN = re.compile(r"[^\W_]+(?:['\-][^\W_]+)*|[,;:.!?()]")
_APOSTROPHES = str.maketrans(
    {
        "\u2019": "'",
        "\u2018": "'",
        "\u02bc": "'",
        "`": "'",
        "\u2010": "-",
        "\u2011": "-",
        "\u2013": "-",
    }
)

_CONTRACTIONS: dict[str, tuple[str, ...]] = {
    "i'd": ("i", "would"),
    "i'm": ("i", "am"),
    "i'll": ("i", "will"),
    "i've": ("i", "have"),
    "you'd": ("you", "would"),
    "you'll": ("you", "will"),
    "we'd": ("we", "would"),
    "let's": ("let", "us"),
    "that's": ("that", "is"),
    "it's": ("it", "is"),
    "what's": ("what", "is"),
    "there's": ("there", "is"),
    "here's": ("here", "is"),
    "isn't": ("is", "not"),
    "aren't": ("are", "not"),
    "don't": ("do", "not"),
    "doesn't": ("does", "not"),
    "can't": ("can", "not"),
    "won't": ("will", "not"),
    "wouldn't": ("would", "not"),
    "couldn't": ("could", "not"),
    "shouldn't": ("should", "not"),
    "wasn't": ("was", "not"),
    "weren't": ("were", "not"),
    "didn't": ("did", "not"),
}


#: Chat abbreviations and run-together spellings read as the words they stand for; each one
#: a reading uses is stated in the frame (``Frame.corrections``), like a spelling correction.
ABBREVIATIONS: dict[str, tuple[str, ...]] = {
    "u": ("you",),
    "ur": ("your",),
    "thx": ("thanks",),
    "pls": ("please",),
    "plz": ("please",),
    "pickup": ("pick", "up"),
}


def tokenize(text: str) -> list[str]:
    """Split an instruction into lowercase word tokens and punctuation tokens.

    Args:
        text: the instruction as typed; any string.

    Returns:
        Tokens in order: words (letters and digits, with inner hyphens kept, e.g.
        ``ring-shaped``) and the marks ``, ; : . ! ?``. A word with a possessive ``'s`` loses
        it; other apostrophes are expanded as contractions or dropped.
    """
    return normalise(text)[0]


def normalise(text: str) -> tuple[list[str], list[tuple[str, str]]]:
    """``tokenize``, and the abbreviations it expanded: ``(as written, read as)`` pairs, in
    order ("u" -> "you", "pickup" -> "pick up"), for the frame to state them."""
    folded = unicodedata.normalize("NFKC", text).translate(_APOSTROPHES).lower()
    tokens: list[str] = []
    expanded: list[tuple[str, str]] = []
    for match in _TOKEN.finditer(folded):
        token = match.group(0)
        if "'" in token:
            expansion = _CONTRACTIONS.get(token)
            if expansion is not None:
                tokens.extend(expansion)
                continue
            if token.endswith("'s"):
                token = token[:-2]
            token = token.replace("'", "")
            if not token:
                continue
        words = ABBREVIATIONS.get(token)
        if words is None:
            tokens.append(token)
        else:
            tokens.extend(words)
            expanded.append((token, " ".join(words)))
    return tokens, expanded
