"""``semmem check --store``: the prior knowledge a SPARQL server's cells share, checked as a
cell opening it would check it, writing nothing (issue 29: check did not work on a server
cell)."""

from __future__ import annotations

import pytest
from click.testing import CliRunner

from semmem.cli import main
from semmem.memory.remote import RemoteStore, server_prior
from semmem.memory.terms import BASE_ONTOLOGY
from tests.conftest import SKILLS
from tests.remote.server import OxigraphServer

pytestmark = pytest.mark.server


def _check(server: OxigraphServer) -> tuple[int, str]:
    result = CliRunner().invoke(main, ["check", "--store", server.query_url, "--update-url",
                                       server.update_url])
    said = result.stdout + result.stderr
    assert "internal error" not in said and "Traceback" not in said, said
    return result.exit_code, said


def _everything(server: OxigraphServer) -> bytes:
    return server.query("CONSTRUCT { ?s ?p ?o } WHERE { { ?s ?p ?o } UNION "
                        "{ GRAPH ?g { ?s ?p ?o } } }", accept="application/n-triples")


@pytest.fixture
def opened(oxigraph_server: OxigraphServer) -> OxigraphServer:
    oxigraph_server.reset()
    RemoteStore(oxigraph_server.query_url, update_url=oxigraph_server.update_url,
                skill_names=SKILLS).close()
    return oxigraph_server


def test_an_empty_server_is_said_to_hold_no_prior(oxigraph_server: OxigraphServer) -> None:
    oxigraph_server.reset()
    code, said = _check(oxigraph_server)
    assert code == 2
    assert "holds no prior knowledge yet" in said


def test_the_prior_a_cell_put_there_passes_and_nothing_is_written(opened: OxigraphServer
                                                                 ) -> None:
    before = sorted(_everything(opened).splitlines())
    code, said = _check(opened)
    assert code == 0, said
    assert ": ok" in said and "consistent: yes" in said
    assert sorted(_everything(opened).splitlines()) == before


def test_a_verb_given_to_a_type_on_the_server_is_refused_by_name(opened: OxigraphServer
                                                                 ) -> None:
    opened.update(f"INSERT DATA {{ GRAPH <{BASE_ONTOLOGY}> {{ <{BASE_ONTOLOGY}#Nut> "
                  "<http://www.w3.org/2000/01/rdf-schema#label> \"pick\" } }")
    assert b'"pick"' in server_prior(opened.query_url)
    code, said = _check(opened)
    assert code == 2, said
    assert "'pick'" in said and "Nut" in said, said
