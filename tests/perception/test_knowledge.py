"""What perception reads from the ontology."""

from __future__ import annotations

from pathlib import Path

import pytest

from semmem.errors import OntologyError
from semmem.perception.knowledge import PerceptionKnowledge, parse_hex


def test_colours_sizes_and_types_come_from_the_ontology(knowledge: PerceptionKnowledge) -> None:
    assert knowledge.colors["green"] == (0x2D, 0x9B, 0x37)
    assert len(knowledge.colors) >= 10
    assert [b.term for b in knowledge.sizes] == ["small", "big"]
    assert {"Nut", "Screw", "Bolt", "Washer", "Clip", "Box"} <= set(knowledge.part_types)
    assert "Part" not in knowledge.part_types


@pytest.mark.parametrize(("extent", "term"), [(0.0, "small"), (0.0349, "small"),
                                              (0.035, "big"), (0.5, "big"), (2.0, None)])
def test_size_term_applies_the_bounds(knowledge: PerceptionKnowledge, extent: float,
                                      term: str | None) -> None:
    assert knowledge.size_term(extent) == term


def test_a_file_that_does_not_parse_is_an_ontology_error(tmp_path: Path) -> None:
    bad = tmp_path / "bad.owl"
    bad.write_text("<rdf:RDF", encoding="utf-8")
    with pytest.raises(OntologyError, match="parses"):
        PerceptionKnowledge.from_ontology_file(bad)


def test_an_ontology_without_colours_is_refused(tmp_path: Path) -> None:
    empty = tmp_path / "empty.ttl"
    empty.write_text("@prefix : <https://w3id.org/semmem/base#> .\n:x a :Thing .\n")
    with pytest.raises(OntologyError, match="colour individuals"):
        PerceptionKnowledge.from_ontology_file(empty)


@pytest.mark.parametrize("text", ["2D9B37", "#2D9B3", "#GG0000"])
def test_bad_hex_colours_are_refused(text: str) -> None:
    with pytest.raises(OntologyError, match="#RRGGBB"):
        parse_hex(text)


def test_a_missing_heavy_package_names_the_extra() -> None:
    from semmem.errors import MissingDependencyError
    from semmem.perception.deps import require

    assert require("numpy").__name__ == "numpy"
    with pytest.raises(MissingDependencyError, match=r"\.\[perception\]"):
        require("no_such_package_semmem")


def test_memorys_vocabulary_gives_the_same_knowledge(knowledge: PerceptionKnowledge,
                                                     store: object) -> None:
    from_memory = PerceptionKnowledge.from_vocabulary(store.vocabulary())  # type: ignore[attr-defined]
    assert dict(from_memory.colors) == dict(knowledge.colors)
    assert from_memory.sizes == knowledge.sizes
    assert set(knowledge.part_types) <= set(from_memory.part_types)
