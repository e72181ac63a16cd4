"""What mutation testing covers: the core of semmem, per package (docs/mutation.md).

``SCOPE`` maps a package of the report to its source files, and each file to the names of the
functions in scope (mutmut's mangled names: ``x_name`` for a function, ``xǁClassǁname`` for a
method; ``*`` for every function of the file). Where a file is in scope only in part, the
functions named are those that *decide* (what the robot acts on, what memory holds, whether a
skill succeeded), not those that move an arm, read a file or speak HTTP.

``TESTS`` is the pytest marker expression of each package's tests: the fast suite, with the
Oxigraph tests for the memory package (its remote store is in scope, and only a real SPARQL
server exercises it), and the simulated cell's fault-injection tests for actions.
"""

from __future__ import annotations

ALL = ("*",)

SCOPE: dict[str, dict[str, tuple[str, ...]]] = {
    "semmem/grounding": {
        "semmem/grounding/actions.py": ALL,
        "semmem/grounding/evidence.py": ALL,
        "semmem/grounding/geometry.py": ALL,
        "semmem/grounding/model.py": ALL,
        "semmem/grounding/planner.py": ALL,
        "semmem/grounding/references.py": ALL,
    },
    "semmem/language": {
        "semmem/language/checks.py": ALL,
        "semmem/language/clause.py": ALL,
        "semmem/language/corpus.py": ALL,
        "semmem/language/frames.py": ALL,
        "semmem/language/grammar.py": ALL,
        "semmem/language/lexicon.py": ALL,
        "semmem/language/morphology.py": ALL,
        "semmem/language/normalize.py": ALL,
        "semmem/language/nounphrase.py": ALL,
        "semmem/language/parser.py": ALL,
        "semmem/language/spelling.py": ALL,
        "semmem/language/tagger.py": ALL,
    },
    "semmem/learning": {
        "semmem/learning/forgetting.py": ALL,
        "semmem/learning/learner.py": ALL,
        "semmem/learning/teaching.py": ALL,
        "semmem/learning/type_answers.py": ALL,
    },
    # what memory holds and answers: the scene (identity, updates, the snapshot and its
    # candidate index), the checks, the history (episodes, summaries, experience, unseen
    # marks) and how each store writes the history and undoes learning
    "semmem/memory": {
        "semmem/history.py": ALL,
        "semmem/memory/add_object.py": ALL,
        "semmem/memory/episodes.py": ALL,
        "semmem/memory/experience.py": ALL,
        "semmem/memory/history_changes.py": ALL,
        "semmem/memory/remote_outcomes.py": ALL,
        "semmem/memory/scene_index.py": ALL,
        "semmem/memory/scene_update.py": ALL,
        "semmem/memory/sightings.py": ALL,
        "semmem/memory/snapshot.py": ALL,
        "semmem/memory/terms.py": ALL,
        "semmem/memory/validation.py": ALL,
        "semmem/memory/embedded.py": (
            "xǁEmbeddedStoreǁapply_with_history", "xǁEmbeddedStoreǁ_write_history",
            "xǁEmbeddedStoreǁapply_unlearning", "xǁEmbeddedStoreǁ_restore_individuals",
            "xǁEmbeddedStoreǁ_write_scene_change", "xǁEmbeddedStoreǁ_check_unchanged"),
        "semmem/memory/remote.py": (
            "xǁRemoteStoreǁ_guarded_update", "xǁRemoteStoreǁ_applied",
            "xǁRemoteStoreǁ_settle_outcomes", "xǁRemoteStoreǁ_difference_triples",
            "xǁRemoteStoreǁ_update_ops", "xǁRemoteStoreǁapply_scene_change",
            "xǁRemoteStoreǁupdate_history", "xǁRemoteStoreǁapply_unlearning",
            "xǁRemoteStoreǁ_cells_with", "x__history_ops", "x__history_guards",
            "x__restore_ops"),
    },
    "semmem/reasoner": {
        "semmem/reasoner/checks.py": ALL,
        "semmem/reasoner/classification.py": ALL,
        "semmem/reasoner/properties.py": ALL,
        "semmem/reasoner/realise.py": ALL,
    },
    # perception's decisions: what counts as evidence for a type, which template a view
    # matches, and the thresholds that split the foreground into objects
    "semmem/perception": {
        "semmem/perception/evidence.py": ALL,
        "semmem/perception/recognition.py": ALL,
        "semmem/perception/segmentation.py": (
            "x_foreground", "x_segment", "x__at_border", "x__off_border", "x__jump",
            "x__resolvable", "x__rises", "x__distinct_colour"),
    },
    "semmem/inputs": {
        "semmem/inputs/rdf.py": ALL,
        "semmem/inputs/rdf_count.py": ALL,
        "semmem/inputs/reading.py": ALL,
        "semmem/inputs/structured.py": ALL,
        "semmem/inputs/text.py": ALL,
    },
    # outcome detection: the tactile check, the slip, wrong-object and output-bin checks, a
    # place's arrival; not the motions (the fault-injection tests run seconds each)
    "semmem/actions": {
        "semmem/actions/grasping.py": ("x_held_contact", "x_holding_arm", "x_grasp"),
        "semmem/actions/pick.py": ("xǁPickSkillǁrun", "x_carry_to_output_bin"),
        "semmem/actions/place.py": ("x__arrived", "x__nearest_object"),
    },
}

# The parser's words, compiled once per lexicon and kept (``parser_for``), and the tests'
# lexicon, read once per session: coverage names only the test that happened to fill the cache
# first, so a mutant of the code that fills it ran that one test (mutants that break how
# "smaller" is tagged survived although 1,973 corpus tests notice). Their mutants run these
# tests too (quickest first, until one fails).
_PARSES = ("tests/language/test_corpus.py", "tests/language/test_parser.py",
           "tests/language/test_tagger.py", "tests/language/test_spelling.py",
           "tests/language/test_robustness.py", "tests/language/test_lexicon.py")
FILLS_A_CACHE: dict[str, dict[str, tuple[str, ...]]] = {
    "semmem/language/tagger.py": {"xǁVocabularyǁ__init__": _PARSES},
    "semmem/language/parser.py": {"xǁParserǁ__init__": _PARSES, "x__fingerprint": _PARSES,
                                  "x_parser_for": _PARSES},
    "semmem/language/grammar.py": {"x_function_phrases": _PARSES},
    "semmem/language/lexicon.py": {"x_lexicon_from_ontology_file": _PARSES,
                                   "x_local_name": _PARSES},
    "semmem/language/spelling.py": {"x_common_english_words": _PARSES,
                                    "x__deletion_index": _PARSES,
                                    "xǁSpellingCorrectorǁ__init__": _PARSES},
}
"""Per source file, the functions whose results are cached, and the test files whose tests
use what they fill."""


def cache_tests_of(path: str, function: str) -> tuple[str, ...]:
    """The test files a mutant of ``function`` (of ``path``) runs as well: none unless the
    function fills a cache (``FILLS_A_CACHE``)."""
    return FILLS_A_CACHE.get(path, {}).get(function, ())


FAST = "not server and not slow"
TESTS: dict[str, str] = {
    "semmem/memory": "not slow and not virtuoso",
    "semmem/actions": "not server",
}
"""Each package's pytest marker expression (``FAST`` when not named)."""

_END_TO_END = ("tests/test_scenarios.py", "tests/test_refusals.py", "tests/test_misreadings.py",
               "tests/test_end_to_end.py", "tests/test_history.py", "tests/test_learning_lasts.py")
TEST_PATHS: dict[str, tuple[str, ...]] = {
    # the reasoner's grounding tests: defined classes, property characteristics and action
    # hierarchies in grounding
    "semmem/grounding": ("tests/grounding", "tests/dialogue", "tests/learning",
                         "tests/reasoner/test_owl_semantics.py",
                         "tests/reasoner/test_property_characteristics.py",
                         "tests/reasoner/test_action_hierarchy.py", *_END_TO_END),
    "semmem/language": ("tests/language", "tests/grounding", *_END_TO_END),
    "semmem/learning": ("tests/learning", "tests/dialogue", "tests/cli", *_END_TO_END),
    # the scene's index of entailed types (a defined class's members) is read only where a
    # phrase names a defined class: the reasoner's grounding tests
    "semmem/memory": ("tests/memory", "tests/remote", "tests/learning", "tests/grounding",
                      "tests/reasoner/test_owl_semantics.py", *_END_TO_END),
    "semmem/actions": ("tests/actions/test_faults.py", "tests/actions/test_tactile.py",
                       "tests/actions/test_skills.py"),
}
"""Each package's test files or folders (``tests`` when not named): those that exercise it
(the whole suite under coverage is an hour of the shared machine); the simulated cell's tests
run seconds each, so actions' mutants see only the outcome tests."""


def marker_of(package: str) -> str:
    return TESTS.get(package, FAST)


def test_paths_of(package: str) -> tuple[str, ...]:
    return TEST_PATHS.get(package, ("tests",))


def module_of(path: str) -> str:
    """``semmem/grounding/actions.py`` -> ``semmem.grounding.actions``."""
    return path.removesuffix(".py").replace("/", ".")


def package_of_path(path: str) -> str | None:
    for package, files in SCOPE.items():
        if path in files:
            return package
    return None


def function_of(mutant: str) -> str:
    """``semmem.x.y.x_f__mutmut_3`` -> ``x_f``."""
    return mutant.rsplit(".", 1)[1].rsplit("__mutmut_", 1)[0]


def in_scope(path: str, mutant: str) -> bool:
    """Whether a mutant of the source file ``path`` is in scope."""
    package = package_of_path(path)
    if package is None:
        return False
    functions = SCOPE[package][path]
    return functions == ALL or function_of(mutant) in functions


def core_files() -> list[str]:
    return [p for files in SCOPE.values() for p in files]
