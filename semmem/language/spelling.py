"""Spelling correction of single words against a vocabulary.

Owns the edit distance (optimal string alignment: insertions, deletions, substitutions and
transpositions of neighbours) and the policy of what counts as a safe correction:

- words shorter than 3 letters, words with digits, and words longer than any vocabulary
  word by more than two letters are never corrected;
- a 3-letter word is corrected only by a transposition ("teh" -> "the") or one missing
  letter ("nxt" -> "next");
- 4 to 7 letters: one edit; 8 letters and more: up to two edits;
- a function word (grammar, not domain) is reached only by a transposition or a missing or
  extra letter, never by a substitution, so that an unknown word such as "gear" or "paint"
  is not turned into "near" or "point";
- among candidates at the same distance the one with the same first letter wins ("evry" ->
  "every", not "very"); then a transposition wins over a missing letter, which wins over an
  extra letter ("bing" -> "bring", not "bin"), which wins over a substitution ("plase" ->
  "please", not "place"); then domain words before function words, then alphabetical
  order, so the result never depends on set iteration order;
- the -ing forms of verbs are known but never proposed;
- a word of the common English word list (``common_english_words``) is never corrected: it is
  a word of its own, and a correction into a lexicon word would change its meaning ("pack" is
  not "pick", "slide" is not "side"); ``suggest`` gives that lexicon word for a question.

Candidates are found with a symmetric-deletion index (every vocabulary word with one and
two letters deleted), so a look-up costs a few dictionary probes, not a scan.
"""

from __future__ import annotations

import functools
import gzip
from collections.abc import Iterable, Mapping
from functools import lru_cache
from importlib import resources
from types import MappingProxyType


@lru_cache(maxsize=1)
def common_english_words() -> frozenset[str]:
    """The common English words shipped with semmem (``semmem/data/english_words.txt.gz``,
    from wordfreq, CC BY-SA 4.0): words that are never corrected into another word."""
    data = resources.files("semmem").joinpath("data/english_words.txt.gz").read_bytes()
    return frozenset(gzip.decompress(data).decode("ascii").split())


def edit_distance(a: str, b: str) -> int:
    """Optimal-string-alignment distance between ``a`` and ``b``."""
    if a == b:
        return 0
    la, lb = len(a), len(b)
    prev2: list[int] = []
    prev = list(range(lb + 1))
    for i in range(1, la + 1):
        cur = [i] + [0] * lb
        for j in range(1, lb + 1):
            cost = 0 if a[i - 1] == b[j - 1] else 1
            cur[j] = min(prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + cost)
            if i > 1 and j > 1 and a[i - 1] == b[j - 2] and a[i - 2] == b[j - 1]:
                cur[j] = min(cur[j], prev2[j - 2] + 1)
        prev2, prev = prev, cur
    return prev[lb]


def _is_transposition(a: str, b: str) -> bool:
    if len(a) != len(b):
        return False
    diff = [i for i in range(len(a)) if a[i] != b[i]]
    return (
        len(diff) == 2
        and diff[1] == diff[0] + 1
        and a[diff[0]] == b[diff[1]]
        and a[diff[1]] == b[diff[0]]
    )


def _deletions(word: str, depth: int) -> set[str]:
    out = {word}
    frontier = {word}
    for _ in range(depth):
        nxt: set[str] = set()
        for w in frontier:
            for i in range(len(w)):
                nxt.add(w[:i] + w[i + 1 :])
        out |= nxt
        frontier = nxt
    return out


@lru_cache(maxsize=8)
def _deletion_index(words: frozenset[str]) -> Mapping[str, frozenset[str]]:
    """Every string two deletions or fewer away from a word -> those words (a pure function of
    the words, kept for the few word sets a process uses)."""
    index: dict[str, set[str]] = {}
    for word in words:
        if len(word) < 2 or not word.isalpha():
            continue
        for key in _deletions(word, 2):
            index.setdefault(key, set()).add(word)
    return MappingProxyType({k: frozenset(v) for k, v in index.items()})


class SpellingCorrector:
    """Corrects words against the domain words and the function words.

    Args:
        domain_words: words of the lexicon (and their inflected forms).
        function_words: the grammar's words.
        known_only: words that are correct as typed but never proposed as a correction
            (the -ing forms of verbs: "stting" must not become the verb "setting").
    """

    def __init__(
        self,
        domain_words: Iterable[str],
        function_words: Iterable[str],
        known_only: Iterable[str] = (),
        common_words: Iterable[str] = (),
    ) -> None:
        self._domain = frozenset(domain_words)
        self._function = frozenset(function_words) - self._domain
        targets = self._domain | self._function
        self._known = targets | frozenset(known_only)
        self._common = frozenset(common_words)
        self._longest = max((len(w) for w in self._known), default=0)

    @functools.cached_property
    def _indexes(self) -> tuple[Mapping[str, frozenset[str]], ...]:
        """The deletion indexes, made when a word first needs correcting (an instruction of
        known words needs none); the grammar's words are the same for every lexicon, so
        their index is made once per process."""
        return (_deletion_index(self._domain), _deletion_index(self._function))

    def is_known(self, word: str) -> bool:
        """True when ``word`` is in the vocabulary as it stands."""
        return word in self._known

    def is_common_word(self, word: str) -> bool:
        """True when ``word`` is a common English word (never corrected)."""
        return word in self._common

    def suggest(self, word: str) -> str | None:
        """The vocabulary word closest to ``word`` by the policy of ``correct``, even when
        ``word`` is a common word (for a question: "did you mean …?")."""
        return self._closest(word)

    def correct(self, word: str) -> str | None:
        """The vocabulary word ``word`` is a misspelling of, or None.

        Args:
            word: a lowercase word that is not in the vocabulary.

        Returns:
            The correction, or None when no candidate is close enough by the policy of this
            module, or when ``word`` is a common English word.
        """
        if word in self._common:
            return None
        return self._closest(word)

    def _closest(self, word: str) -> str | None:
        n = len(word)
        if n < 3 or n > self._longest + 2 or not word.isalpha():
            return None
        limit = 1 if n < 8 else 2
        candidates: set[str] = set()
        for key in _deletions(word, limit):
            for index in self._indexes:
                found = index.get(key)
                if found:
                    candidates |= found
        best: tuple[int, int, int, int, str] | None = None
        for cand in candidates:
            if abs(len(cand) - n) > limit:
                continue
            transposed = _is_transposition(word, cand)
            dist = 1 if transposed else edit_distance(word, cand)
            if dist > limit:
                continue
            if transposed:
                edit = 0
            elif dist == 1 and len(cand) > n:
                edit = 1
            elif dist == 1 and len(cand) < n:
                edit = 2
            else:
                edit = 3
            if n == 3 and not (transposed or len(cand) == 4):
                continue
            is_function = cand in self._function
            if is_function and not (dist == 1 and edit < 3):
                continue
            rank = (dist, 0 if cand[0] == word[0] else 1, edit, 1 if is_function else 0, cand)
            if best is None or rank < best:
                best = rank
        return best[4] if best is not None else None
