"""The corpus format (tests/data/corpus/README.md) as ``load_corpus`` reads it, and how
``compare`` and ``silently_wrong`` score a frame: every key, every refusal of a bad file, in
full. The corpus is read inside the tests, so that what reads it is tested as it runs."""

from __future__ import annotations

from pathlib import Path

import pytest

from semmem.errors import BadInputError
from semmem.language.corpus import OWN_CORPUS, CorpusCase, compare, load_corpus, silently_wrong
from semmem.language.lexicon import Lexicon
from semmem.language.parser import parse

CORPUS = Path(__file__).resolve().parents[1] / "data" / "corpus"


def _write(folder: Path, name: str, text: str) -> Path:
    path = folder / name
    path.write_text(text, encoding="utf-8")
    return path


def test_the_projects_corpus_reads_in_file_order_with_its_sources() -> None:
    cases = load_corpus(CORPUS)
    files = sorted(p.name for p in CORPUS.glob("*.yaml"))
    seen = []
    for case in cases:
        name = case.source.split(":")[0]
        if not seen or seen[-1] != name:
            seen.append(name)
    assert seen == files  # every file, in name order, each once
    first = cases[0]
    assert first.source == f"{files[0]}:0"
    assert [c.source for c in cases if c.source.startswith(files[0] + ":")][:3] == [
        f"{files[0]}:0", f"{files[0]}:1", f"{files[0]}:2"]
    external = [c for c in cases if c.source.startswith("external_langtable.yaml:")]
    assert external and {c.corpus for c in external} == {"Language-Table"}
    assert {c.corpus for c in cases if c.source.startswith("addressee.yaml:")} == {OWN_CORPUS}


def test_a_case_reads_into_the_whole_expected_frame(tmp_path: Path) -> None:
    _write(tmp_path, "b.yaml", """\
category: relation
source: some-project
cases:
  - {text: "put the nut in the box", steps: [{action: place, object: {type: Nut, quantity: 1},
     destination: {relation: in, object: {type: Box, quantity: 1}}}]}
  - {text: "no, the red one", correction: true, steps: [{action: null, object: {color: red}}]}
  - {text: "zap the nut", steps: [], unknown: [zap], ok: false, refuse: unknown}
  - {text: "Robot, pick it", actor: Robot, steps: [{object: {pronoun: it}}], correction: false}
""")
    _write(tmp_path, "a.yaml", "category: paper\ncases:\n  - {text: pick the nut}\n")
    _write(tmp_path, "notes.txt", "not a corpus file")
    cases = load_corpus(tmp_path)
    assert [c.source for c in cases] == ["a.yaml:0", "b.yaml:0", "b.yaml:1", "b.yaml:2",
                                         "b.yaml:3"]
    assert cases[0] == CorpusCase(
        category="paper", text="pick the nut", source="a.yaml:0", corpus=OWN_CORPUS,
        refuse=None,
        expected={"instruction": "pick the nut", "ok": True, "actor": None, "steps": [],
                  "unknown": []})
    assert cases[1] == CorpusCase(
        category="relation", text="put the nut in the box", source="b.yaml:0",
        corpus="some-project", refuse=None,
        expected={"instruction": "put the nut in the box", "ok": True, "actor": None,
                  "unknown": [],
                  "steps": [{"action": "place", "object": {"type": "Nut", "quantity": 1},
                             "destination": {"relation": "in",
                                             "object": {"type": "Box", "quantity": 1}}}]})
    assert cases[2].expected == {
        "instruction": "no, the red one", "ok": True, "actor": None, "unknown": [],
        "correction": True,
        "steps": [{"action": None, "object": {"color": "red"}, "destination": None}]}
    assert cases[3].refuse == "unknown"
    assert cases[3].expected == {"instruction": "zap the nut", "ok": False, "actor": None,
                                 "steps": [], "unknown": ["zap"]}
    # correction: false is left out, as a frame that is no correction leaves it out
    assert cases[4].expected == {
        "instruction": "Robot, pick it", "ok": True, "actor": "Robot", "unknown": [],
        "steps": [{"action": None, "object": {"pronoun": "it"}, "destination": None}]}


@pytest.mark.parametrize(("text", "message"), [
    ("- just a list\n", "corpus file bad.yaml: expected a mapping with 'category' and 'cases', "
                        "got list"),
    ("cases: []\n", "corpus file bad.yaml: expected a mapping with 'category' and 'cases', "
                    "got dict"),
    ("category: paper\n", "corpus file bad.yaml: expected a mapping with 'category' and "
                          "'cases', got dict"),
    ("", "corpus file bad.yaml: expected a mapping with 'category' and 'cases', got NoneType"),
    ("category: paper\ncases: 3\n", "corpus file bad.yaml: expected 'cases' to be a list of "
                                     "cases, got int"),
])
def test_a_file_that_is_not_a_corpus_file_is_refused(tmp_path: Path, text: str,
                                                      message: str) -> None:
    _write(tmp_path, "bad.yaml", text)
    with pytest.raises(BadInputError) as caught:
        load_corpus(tmp_path)
    assert str(caught.value) == message


KEYS = "['actor', 'correction', 'ok', 'refuse', 'steps', 'text', 'unknown']"


@pytest.mark.parametrize(("case", "got"), [
    ("{text: pick the nut, colour: red}", "['colour', 'text']"),
    ("{steps: []}", "['steps']"),
    ("{text: pick the nut, refuse: always}", "['refuse', 'text']"),
])
def test_a_case_with_keys_the_format_does_not_define_is_refused(tmp_path: Path, case: str,
                                                                  got: str) -> None:
    _write(tmp_path, "c.yaml", f"category: paper\ncases:\n  - {{text: pick it}}\n  - {case}\n")
    with pytest.raises(BadInputError) as caught:
        load_corpus(tmp_path)
    assert str(caught.value) == (f"corpus case c.yaml:1: expected the keys {KEYS} with 'text' "
                                 f"required, got {got}")


@pytest.mark.parametrize("case", ["pick the nut", "[pick, the, nut]"])
def test_a_case_that_is_not_a_mapping_is_refused(tmp_path: Path, case: str) -> None:
    _write(tmp_path, "c.yaml", f"category: paper\ncases:\n  - {case}\n")
    with pytest.raises(BadInputError) as caught:
        load_corpus(tmp_path)
    kind = "str" if "[" not in case else "list"
    assert str(caught.value) == f"corpus case c.yaml:0: expected a mapping with 'text', got {kind}"


def _case(tmp_path: Path, line: str) -> CorpusCase:
    _write(tmp_path, "x.yaml", f"category: paper\ncases:\n  - {line}\n")
    return load_corpus(tmp_path)[0]


def test_compare_is_exact_and_a_refusal_case_needs_a_refusal(tmp_path: Path,
                                                             lexicon: Lexicon) -> None:
    right = _case(tmp_path, "{text: pick the red nut, steps: [{action: pick, object: "
                            "{type: Nut, color: red, quantity: 1}}]}")
    assert compare(right, parse("pick the red nut", lexicon))
    assert not silently_wrong(right, parse("pick the red nut", lexicon))
    wrong = _case(tmp_path, "{text: pick the red nut, steps: [{action: pick, object: "
                            "{type: Nut, color: blue, quantity: 1}}]}")
    frame = parse("pick the red nut", lexicon)
    assert not compare(wrong, frame)
    assert silently_wrong(wrong, frame)  # ok, nothing unknown, and not what was expected
    refuse = _case(tmp_path, "{text: zap the nut, steps: [], refuse: unknown}")
    assert compare(refuse, parse("zap the nut", lexicon))  # not ok: refused, as it must be
    assert not compare(refuse, parse("pick the nut", lexicon))  # acted on
    unknown_word = parse("pick the gizmo", lexicon)
    assert unknown_word.ok and unknown_word.unknown == ["gizmo"]
    assert compare(_case(tmp_path, "{text: pick the gizmo, refuse: unknown}"), unknown_word)
    # a refused frame is not silently wrong, whatever was expected
    assert not silently_wrong(wrong, parse("zap the nut", lexicon))
    assert not silently_wrong(wrong, unknown_word)


def test_a_frame_refused_without_a_reason_never_compares(tmp_path: Path,
                                                         lexicon: Lexicon) -> None:
    frame = parse("zap the nut", lexicon)
    assert not frame.ok and frame.error
    refuse = _case(tmp_path, "{text: zap the nut, refuse: unknown}")
    assert compare(refuse, frame)
    frame.error = ""  # a refusal that says nothing is never right
    assert not compare(refuse, frame)
    assert not compare(_case(tmp_path, "{text: zap the nut, ok: false, unknown: [zap]}"), frame)
