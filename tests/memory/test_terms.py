"""IRIs and names: local names, the prior's IRIs, cell names, scene IRIs and individual names,
with the names that are refused."""

from __future__ import annotations

import pytest

from semmem.errors import BadInputError
from semmem.memory import terms


def test_local_names_are_after_the_last_hash_or_slash() -> None:
    assert terms.local_name("https://w3id.org/semmem/base#Nut") == "Nut"
    assert terms.local_name("https://w3id.org/semmem/scene/default#nut_1") == "nut_1"
    assert terms.local_name("https://w3id.org/semmem/scene/cell-2") == "cell-2"
    assert terms.local_name("a#b/c") == "c" and terms.local_name("a/b#c") == "c"
    assert terms.local_name("plain") == "plain"
    assert terms.IRI("https://w3id.org/semmem/base#Box").local == "Box"


def test_prior_and_scene_iris() -> None:
    assert terms.base("Nut") == "https://w3id.org/semmem/base#Nut"
    assert isinstance(terms.base("Nut"), terms.IRI)
    assert terms.scene_graph("default") == "https://w3id.org/semmem/scene/default"
    assert terms.scene_namespace("cell-2") == "https://w3id.org/semmem/scene/cell-2#"
    iri = terms.scene_iri("a", "nut_1")
    assert iri == "https://w3id.org/semmem/scene/a#nut_1" and isinstance(iri, terms.IRI)


@pytest.mark.parametrize("cell", ["default", "A", "7", "cell_2", "cell-2", "x" * 64])
def test_valid_cell_names(cell: str) -> None:
    assert terms.check_cell(cell) == cell


@pytest.mark.parametrize("cell", ["", "-cell", "_cell", "cell 2", "cell/2", "x" * 65, "cel#l",
                                  "cell\n"])
def test_invalid_cell_names_are_refused_saying_what_is_expected(cell: str) -> None:
    with pytest.raises(BadInputError, match="expected 1-64 letters, digits, '_' or '-', "
                                            "starting with a letter or digit") as caught:
        terms.check_cell(cell)
    assert f"invalid cell name {cell!r}" in str(caught.value)
    with pytest.raises(BadInputError):
        terms.scene_graph(cell)


def test_individual_names_and_their_prefixes() -> None:
    assert terms.individual_name("nut", 3) == "nut_3"
    assert terms.name_prefix("hex nut") == "hex_nut"
    assert terms.name_prefix("  Lock-Washer  ") == "lock_washer"
    assert terms.name_prefix("new object") == "new_object"
    assert terms.name_prefix("3d part") == "obj_3d_part"
    assert terms.name_prefix("!!!") == "obj_"
    assert terms.name_prefix("é") == "obj_"


@pytest.mark.parametrize("name", ["nut_1", "a", "hex_nut_12", "x" * 80])
def test_valid_individual_names(name: str) -> None:
    assert terms.check_individual_name(name) == name


@pytest.mark.parametrize("name", ["", "Nut_1", "1nut", "_nut", "nut-1", "nut 1", "x" * 81,
                                  "nut_1\n"])
def test_invalid_individual_names_are_refused(name: str) -> None:
    with pytest.raises(BadInputError, match="expected lowercase letters, digits and '_'") as c:
        terms.check_individual_name(name)
    assert f"invalid individual name {name!r}" in str(c.value)


def test_the_namespaces() -> None:
    assert terms.BASE == "https://w3id.org/semmem/base#"
    assert terms.BASE_ONTOLOGY == "https://w3id.org/semmem/base"
    assert terms.SCENE_ROOT == "https://w3id.org/semmem/scene/"
    assert terms.RDF_TYPE == "http://www.w3.org/1999/02/22-rdf-syntax-ns#type"
    assert terms.RDFS_LABEL == "http://www.w3.org/2000/01/rdf-schema#label"
    assert terms.SKOS_ALT == "http://www.w3.org/2004/02/skos/core#altLabel"
