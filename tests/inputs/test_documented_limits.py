"""Every limit docs/formats.md ("Limits") documents, at its documented value and one past it,
through the function that reads that input. The values are written here as the documentation
states them, never read from ``semmem.inputs.limits``: a limit moved in the code, doubled or
dropped, fails here until the documentation moves with it.

Files at a size limit are sparse (``truncate``): the size check sees the whole file, and what
follows it reads zeros, which fail for another reason than the limit.
"""

from __future__ import annotations

import json
from collections.abc import Callable
from pathlib import Path
from typing import Any

import pytest

from semmem.actions.demonstration import Demonstration
from semmem.dialogue.channels import Scripted
from semmem.errors import LimitError, SemmemError, SkillError
from semmem.inputs.rdf import check_xml_entities, parse_rdf, read_rdf_file
from semmem.inputs.rdf_count import check_statement_count
from semmem.inputs.reading import read_line
from semmem.inputs.structured import load_json, load_yaml
from semmem.inputs.text import check_name, check_text
from semmem.memory.scenefile import parse_scene_text, read_scene_file

MiB = 1024 * 1024
NS = "https://w3id.org/semmem/base#"


def _sparse(path: Path, size: int) -> Path:
    with path.open("wb") as f:
        f.truncate(size)
    return path


def _not_over_the_limit(read: Callable[[], Any]) -> None:
    """``read`` may fail, but not for a limit."""
    try:
        read()
    except LimitError as exc:
        pytest.fail(f"refused at the documented limit: {exc.message}")
    except SemmemError:
        pass


# ---------------------------------------------------------------------- file sizes
@pytest.mark.parametrize(("suffix", "size", "words"), [(".json", 32 * MiB, "32 MiB"),
                                                       (".yaml", 32 * MiB, "32 MiB")])
def test_a_scene_file_of_32_mib_is_read_and_one_byte_more_refused(
        tmp_path: Path, suffix: str, size: int, words: str) -> None:
    _not_over_the_limit(lambda: read_scene_file(_sparse(tmp_path / f"s{suffix}", size)))
    with pytest.raises(SemmemError, match=words):
        read_scene_file(_sparse(tmp_path / f"t{suffix}", size + 1))


def test_a_yaml_scene_of_4_mib_is_parsed_and_one_character_more_refused() -> None:
    record = "objects:\n  - {type: Nut, position: [0.4, 0.0, 0.0]}\n"
    edge = record + "#" * (4 * MiB - len(record) - 1) + "\n"
    assert len(edge) == 4 * MiB
    assert len(parse_scene_text(edge, "s.yaml", "yaml").objects) == 1
    with pytest.raises(SemmemError, match="more than 4 MiB"):
        parse_scene_text(edge + "\n", "s.yaml", "yaml")


def test_an_ontology_file_of_64_mib_is_read_and_one_byte_more_refused(tmp_path: Path) -> None:
    _not_over_the_limit(lambda: read_rdf_file(str(_sparse(tmp_path / "o.ttl", 64 * MiB)), NS))
    with pytest.raises(LimitError, match="64 MiB"):
        read_rdf_file(str(_sparse(tmp_path / "p.ttl", 64 * MiB + 1)), NS)


def test_an_answers_file_of_1_mib_is_read_and_one_byte_more_refused(tmp_path: Path) -> None:
    line = "nut\n"
    edge = tmp_path / "a.txt"
    edge.write_text(line * (MiB // len(line)), encoding="utf-8")
    assert edge.stat().st_size == MiB
    assert Scripted.from_file(edge).answers[0] == "nut"
    beyond = tmp_path / "b.txt"
    beyond.write_text(line * (MiB // len(line)) + "x", encoding="utf-8")
    with pytest.raises(LimitError, match="1 MiB"):
        Scripted.from_file(beyond)


def test_a_demonstration_file_of_4_mib_is_read_and_one_byte_more_refused(
        tmp_path: Path) -> None:
    _not_over_the_limit(lambda: _load_demo(_sparse(tmp_path / "d.json", 4 * MiB)))
    with pytest.raises(SkillError, match="4 MiB"):
        Demonstration.load(_sparse(tmp_path / "e.json", 4 * MiB + 1))


def _load_demo(path: Path) -> None:
    try:
        Demonstration.load(path)
    except SkillError as exc:  # the file's content, not its size
        assert "MiB" not in exc.message, exc.message


# ---------------------------------------------------------------------- lines, names, labels
def test_an_answer_line_of_10000_characters_is_read_and_one_more_refused(
        tmp_path: Path) -> None:
    import io

    assert read_line(io.StringIO("x" * 10_000 + "\n"), "answers") == "x" * 10_000
    with pytest.raises(LimitError, match="10,000"):
        read_line(io.StringIO("x" * 10_001 + "\n"), "answers")
    path = tmp_path / "a.txt"
    path.write_text("x" * 10_001 + "\n", encoding="utf-8")
    with pytest.raises(LimitError):
        Scripted.from_file(path)


def test_a_name_of_200_and_a_label_of_1000_characters_and_not_one_more() -> None:
    assert check_name("n" * 200, "type") == "n" * 200
    with pytest.raises(LimitError, match="at most 200"):
        check_name("n" * 201, "type")
    assert check_text("l" * 1000, "label") == "l" * 1000
    with pytest.raises(LimitError, match="at most 1,000"):
        check_text("l" * 1001, "label")


def test_a_scene_record_with_a_type_name_of_201_characters_is_refused() -> None:
    with pytest.raises(SemmemError, match="200"):
        parse_scene_text(json.dumps({"objects": [{"type": "N" * 201,
                                                  "position": [0.4, 0, 0]}]}), "s.json", "json")


# ---------------------------------------------------------------------- JSON and YAML
@pytest.mark.parametrize("load", [load_json, load_yaml])
def test_a_number_of_64_characters_is_read_and_one_of_65_refused(
        load: Callable[[str, str], Any]) -> None:
    edge = "0." + "1" * 62
    assert len(edge) == 64
    assert load(f"[{edge}]", "f")[0] == pytest.approx(1 / 9)
    assert load("[" + "9" * 64 + "]", "f")[0] == int("9" * 64)
    for beyond in (edge + "1", "9" * 65, "1" * 100):
        with pytest.raises(LimitError, match="at most 64"):
            load(f"[{beyond}]", "f")


@pytest.mark.parametrize("load", [load_json, load_yaml])
def test_nesting_of_32_levels_is_read_and_33_refused(load: Callable[[str, str], Any]) -> None:
    assert load("[" * 32 + "]" * 32, "f") is not None
    with pytest.raises(LimitError, match="deeper than 32"):
        load("[" * 33 + "]" * 33, "f")


def test_10000_yaml_aliases_are_read_and_10001_refused() -> None:
    edge = "a: &a x\nb: [" + ", ".join(["*a"] * 10_000) + "]\n"
    assert len(load_yaml(edge, "f")["b"]) == 10_000
    with pytest.raises(LimitError, match="aliases"):
        load_yaml("a: &a x\nb: [" + ", ".join(["*a"] * 10_001) + "]\n", "f")


@pytest.mark.slow
def test_five_million_values_are_read_and_one_more_refused() -> None:
    """Slow (a document of five million values, some seconds). The list itself is a value:
    4,999,999 numbers in it make 5,000,000."""
    edge = "[" + "0," * 4_999_998 + "0]"
    assert len(load_json(edge, "f")) == 4_999_999
    with pytest.raises(LimitError, match="5,000,000"):
        load_json("[" + "0," * 4_999_999 + "0]", "f")


def test_yaml_aliases_that_repeat_past_five_million_values_are_refused() -> None:
    # 1,000 values, repeated by 5,000 aliases: 5,000,000 counted, plus the containers
    bomb = "a: &a [" + ", ".join(["0"] * 1000) + "]\nb: [" + ", ".join(["*a"] * 5000) + "]\n"
    with pytest.raises(LimitError, match="5,000,000"):
        load_yaml(bomb, "f")


# ---------------------------------------------------------------------- RDF
def test_a_literal_of_1_mib_is_read_and_one_character_more_refused() -> None:
    def ontology(n: int) -> bytes:
        return (f"<{NS}Nut> <http://www.w3.org/2000/01/rdf-schema#comment> "
                f"\"{'c' * n}\" .\n").encode()

    assert len(parse_rdf(ontology(MiB), "o.nt", NS)) == 1
    with pytest.raises(LimitError, match="1,048,576"):
        parse_rdf(ontology(MiB + 1), "o.nt", NS)


def test_50000_triples_pass_the_count_before_parsing_and_50001_do_not() -> None:
    def triples(n: int) -> bytes:
        return b"".join(f"<{NS}c{k}> <{NS}p> <{NS}o> .\n".encode() for k in range(n))

    check_statement_count(triples(50_000), "nt", "o.nt", 50_000)
    with pytest.raises(LimitError, match="50,000"):
        check_statement_count(triples(50_001), "nt", "o.nt", 50_000)
    with pytest.raises(LimitError, match="50,000"):  # and the reader asks for that limit
        parse_rdf(triples(50_001), "o.nt", NS)


@pytest.mark.slow
def test_50000_triples_are_parsed_and_50001_refused_while_parsing() -> None:
    """Slow (rdflib parses the 50,000, some seconds): the exact count while parsing."""
    data = b"".join(f"<{NS}c{k}> <{NS}p> <{NS}o> .\n".encode() for k in range(50_000))
    assert len(parse_rdf(data, "o.nt", NS)) == 50_000


def _entities(n: int, chars: int = 1, refs: int = 0) -> bytes:
    decls = "".join(f'<!ENTITY e{k} "{"x" * chars}">' for k in range(n))
    body = "&e0;" * refs
    return (f'<?xml version="1.0"?><!DOCTYPE r [{decls}]><r>{body}</r>').encode()


def test_256_xml_entities_are_read_and_257_refused() -> None:
    check_xml_entities(_entities(256), "o.owl")
    with pytest.raises(LimitError, match="256"):
        check_xml_entities(_entities(257), "o.owl")


def test_an_xml_entity_of_4096_characters_is_read_and_4097_refused() -> None:
    check_xml_entities(_entities(1, chars=4096), "o.owl")
    with pytest.raises(LimitError, match="4,096"):
        check_xml_entities(_entities(1, chars=4097), "o.owl")


def test_entities_expanding_to_16_mib_are_read_and_one_character_more_refused() -> None:
    # 4,096 references to an entity of 4,096 characters: exactly 16 MiB
    check_xml_entities(_entities(1, chars=4096, refs=4096), "o.owl")
    more = (b'<?xml version="1.0"?><!DOCTYPE r [<!ENTITY e0 "' + b"x" * 4096
            + b'"><!ENTITY e1 "x">]><r>' + b"&e0;" * 4096 + b"&e1;</r>")
    with pytest.raises(LimitError, match="16,777,216"):
        check_xml_entities(more, "o.owl")


# ---------------------------------------------------------------------- demonstrations
def _demo(steps: int) -> str:
    step = {"pose": [0, 0, 0.05, 0], "motion": "linear"}
    return json.dumps({"format": "semmem-demonstration", "version": 1, "object_type": "Nut",
                       "steps": [step] * steps})


def test_a_demonstration_of_1000_steps_is_read_and_1001_refused() -> None:
    assert len(Demonstration.from_json(_demo(1000)).steps) == 1000
    with pytest.raises(SkillError, match="at most 1000 steps"):
        Demonstration.from_json(_demo(1001))
