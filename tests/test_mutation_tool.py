"""The mutation runner's choices of tests (docs/mutation.md): the test that killed a mutant
last time first, the parsing tests for code that fills a cache, and code no test runs left
with none. The runner itself (forking, pytest) is exercised by ``scripts/mutation.py``."""

from __future__ import annotations

import sys
from pathlib import Path

SCRIPTS = Path(__file__).resolve().parents[1] / "scripts"
sys.path.insert(0, str(SCRIPTS))

from mutation import Result, killer_first  # noqa: E402
from mutation import tests_for as chosen_tests  # noqa: E402
from mutation_coverage import CoverageMap  # noqa: E402
from mutation_mutants import Mutant  # noqa: E402

TAGGER = "semmem/language/tagger.py"


def _mutant(function: str, lines: tuple[int, ...] = (20,)) -> Mutant:
    return Mutant(name=f"semmem.language.tagger.{function}__mutmut_1", path=TAGGER,
                  function=function, lines=lines, body=(10, 30), fingerprint="f")


def _coverage() -> CoverageMap:
    return CoverageMap(
        lines={TAGGER: {20: {"tests/language/test_parser.py::test_first"}}},
        durations={"tests/language/test_parser.py::test_first": 0.5,
                   "tests/language/test_corpus.py::test_case[a]": 0.1,
                   "tests/language/test_corpus.py::test_case[b]": 0.2,
                   "tests/language/test_corpus.py::test_broken": 0.1,
                   "tests/grounding/test_decisions.py::test_other": 0.1},
        failed={"tests/language/test_corpus.py::test_broken"})


def test_code_that_fills_a_cache_runs_the_parsing_tests_too_quickest_first() -> None:
    tests = chosen_tests(_mutant("xǁVocabularyǁ__init__"), _coverage())
    assert tests == ("tests/language/test_corpus.py::test_case[a]",
                     "tests/language/test_corpus.py::test_case[b]",
                     "tests/language/test_parser.py::test_first")


def test_other_code_runs_the_tests_that_ran_it() -> None:
    assert chosen_tests(_mutant("x__in_context"), _coverage()) == (
        "tests/language/test_parser.py::test_first",)


def test_code_that_fills_a_cache_but_no_test_runs_has_no_tests() -> None:
    assert chosen_tests(_mutant("xǁVocabularyǁ__init__", lines=(99,)), _coverage()) == ()


def test_the_test_that_killed_it_last_time_runs_first() -> None:
    tests = ("a", "b", "c")
    kept = Result("m", "killed", "c", 1.0, 3, "k")
    assert killer_first(tests, kept) == ("c", "a", "b")
    assert killer_first(tests, None) == tests
    assert killer_first(tests, Result("m", "survived", None, 1.0, 3, "k")) == tests
    assert killer_first(tests, Result("m", "killed", "gone", 1.0, 3, "k")) == tests
