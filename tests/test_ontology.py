"""The prior knowledge: it loads in owlready2 and in the OWL API (HermiT), is consistent, and
models the paper's relations; and so is every ontology file semmem writes."""

from __future__ import annotations

from pathlib import Path

import owlready2
import pytest
import rdflib

from semmem.memory.files import packaged_ontology
from semmem.reasoner.hermit import check_file

BASE = "https://w3id.org/semmem/base#"


def test_base_loads_in_owlready2_with_the_papers_relations() -> None:
    world = owlready2.World()
    onto = world.get_ontology(packaged_ontology().as_uri()).load()
    nut = onto.Nut
    assert onto.Part in nut.is_a                                   # 'is'
    assert onto.PhysicalObject in onto.Part.is_a
    assert {c.name for c in onto.Container.subclasses()} >= {"Box", "Tray", "Bin"}
    assert onto.YuMi in onto.Robot.subclasses()
    restrictions = [r for r in nut.is_a if isinstance(r, owlready2.Restriction)]
    assert any(r.property is onto.hasShape and r.value is onto.hexagonal for r in restrictions)
    assert onto.hasColor in onto.has.subclasses()                  # 'has' family
    colours = {c.name for c in onto.Color.instances()}
    assert colours >= {"red", "green", "blue", "yellow", "orange", "gray", "black", "white"}
    assert all(c.srgb and c.srgb.startswith("#") for c in onto.Color.instances())
    assert onto.small.maxExtent == onto.big.minExtent
    pick_nut = onto.pick_nut
    assert onto.Pick in pick_nut.is_a and pick_nut.skillName == "pick"
    assert pick_nut.objectType == [onto.Nut] and pick_nut.actorType == [onto.YuMi]  # punning
    world.close()


def test_labels_and_synonyms_for_what_a_person_says() -> None:
    g = rdflib.Graph().parse(packaged_ontology())
    words = {str(o) for o in g.objects(None, rdflib.URIRef(
        "http://www.w3.org/2004/02/skos/core#altLabel"))}
    assert {"grey", "large", "hex nut", "grab", "pick up", "put down"} <= words


def test_base_is_consistent_in_the_owl_api() -> None:
    report = check_file(packaged_ontology())
    assert report.consistent, report.message


def test_the_reasoner_finds_an_inconsistent_ontology(tmp_path: Path) -> None:
    text = packaged_ontology().read_text()
    bad = tmp_path / "bad.owl"
    bad.write_text(text.replace("</rdf:RDF>", f"""
<owl:NamedIndividual rdf:about="{BASE}nut_and_screw">
  <rdf:type rdf:resource="{BASE}Nut"/>
  <rdf:type rdf:resource="{BASE}Screw"/>
</owl:NamedIndividual>
</rdf:RDF>"""))
    assert not check_file(bad).consistent


def test_the_owl_api_refuses_a_file_that_is_not_rdf(tmp_path: Path) -> None:
    from semmem.errors import OntologyError

    broken = tmp_path / "broken.owl"
    broken.write_text("<rdf:RDF this is broken")
    with pytest.raises(OntologyError, match="could not load"):
        check_file(broken)
