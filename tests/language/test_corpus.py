"""Every instruction of the evaluation corpus gives exactly its expected frame."""

from __future__ import annotations

import json
from pathlib import Path

import pytest

from semmem.language.corpus import CorpusCase, compare, frame_json, load_corpus
from semmem.language.lexicon import Lexicon
from semmem.language.parser import parse

CORPUS = load_corpus(Path(__file__).resolve().parents[1] / "data" / "corpus")


def test_corpus_is_large_and_covers_every_category() -> None:
    assert len(CORPUS) >= 300
    categories = {case.category for case in CORPUS}
    assert {
        "paper",
        "addressee",
        "polite",
        "verbs",
        "attributes",
        "quantity",
        "superlative",
        "relation",
        "destination",
        "multistep",
        "pronoun",
        "negation",
        "correction",
        "spelling",
        "formatting",
        "viewpoint",
        "unknown",
        "garbage",
    } <= categories
    texts = [case.text for case in CORPUS]
    assert len(texts) == len(set(texts)), "an instruction is in the corpus twice"


@pytest.mark.parametrize("case", CORPUS, ids=lambda c: f"{c.category}:{c.text[:40]}")
def test_corpus_case(case: CorpusCase, lexicon: Lexicon) -> None:
    frame = parse(case.text, lexicon)
    assert compare(case, frame), (
        f"{case.source}\n got:      {json.dumps(frame_json(frame))}\n"
        f" expected: {json.dumps(case.expected)}"
    )
