"""Regular English inflection: plurals of nouns, comparatives, superlatives and gerunds.

Only rules live here, no words: the words come from the lexicon (the ontology), and
irregular plurals from ``Lexicon.plurals``. Each function returns the regular form; the
parser builds its tables by applying them to the lexicon's words.
"""

from __future__ import annotations

_VOWELS = frozenset("aeiou")


def plural(noun: str) -> str:
    """The regular plural of a noun (of the last word of a phrase).

    ``box`` -> ``boxes``, ``nut`` -> ``nuts``, ``assembly`` -> ``assemblies``,
    ``tray`` -> ``trays``, ``hex nut`` -> ``hex nuts``.
    """
    head, sep, last = noun.rpartition(" ")
    if last.endswith(("s", "x", "z", "ch", "sh")):
        last = last + "es"
    elif len(last) > 1 and last.endswith("y") and last[-2] not in _VOWELS:
        last = last[:-1] + "ies"
    else:
        last = last + "s"
    return f"{head}{sep}{last}"


def singular(word: str) -> str | None:
    """Undo a regular plural ending, or None when ``word`` does not look plural.

    Used for nouns the lexicon does not know ("sprockets" -> "sprocket"), so that the
    unknown word is reported as the singular a person would teach.
    """
    if len(word) < 4 or not word.isalpha() or word.endswith(("ss", "us", "is", "ous")):
        return None
    if word.endswith("ies"):
        return word[:-3] + "y"
    if word.endswith(("sses", "xes", "zes", "ches", "shes")):
        return word[:-2]
    if word.endswith("s"):
        return word[:-1]
    return None


def _doubles_final_consonant(word: str) -> bool:
    """True for one-syllable words ending consonant-vowel-consonant (``big``, ``thin``)."""
    if len(word) < 3 or not word.isalpha():
        return False
    last, vowel, before = word[-1], word[-2], word[-3]
    if last in _VOWELS or last in "wxy" or vowel not in _VOWELS or before in _VOWELS:
        return False
    return (
        sum(
            1 for i, c in enumerate(word) if c in _VOWELS and (i == 0 or word[i - 1] not in _VOWELS)
        )
        == 1
    )


def _graded(adjective: str, suffix: str) -> str:
    if adjective.endswith("e"):
        return adjective + suffix[1:]
    if len(adjective) > 2 and adjective.endswith("y") and adjective[-2] not in _VOWELS:
        return adjective[:-1] + "i" + suffix
    if _doubles_final_consonant(adjective):
        return adjective + adjective[-1] + suffix
    return adjective + suffix


def superlative(adjective: str) -> str:
    """``big`` -> ``biggest``, ``large`` -> ``largest``, ``tiny`` -> ``tiniest``."""
    return _graded(adjective, "est")


def comparative(adjective: str) -> str:
    """``big`` -> ``bigger``, ``large`` -> ``larger``, ``tiny`` -> ``tinier``."""
    return _graded(adjective, "er")


def gerund(verb: str) -> str:
    """The -ing form of a verb, or of the first word of a phrasal verb.

    ``pick up`` -> ``picking up``, ``take`` -> ``taking``, ``put`` -> ``putting``.
    """
    first, sep, rest = verb.partition(" ")
    if first.endswith("ie"):
        first = first[:-2] + "ying"
    elif first.endswith("e") and not first.endswith("ee") and len(first) > 2:
        first = first[:-1] + "ing"
    elif _doubles_final_consonant(first):
        first = first + first[-1] + "ing"
    else:
        first = first + "ing"
    return f"{first}{sep}{rest}"
