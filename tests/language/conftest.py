"""Fixtures of the language tests: the lexicon read from the project's ontology."""

from __future__ import annotations

from pathlib import Path

import pytest

from semmem.language.lexicon import Lexicon, lexicon_from_ontology_file

ROOT = Path(__file__).resolve().parents[2]


@pytest.fixture(scope="session")
def lexicon() -> Lexicon:
    """The lexicon of ``ontology/base.owl`` (read once per test session)."""
    return lexicon_from_ontology_file(ROOT / "ontology" / "base.owl")
