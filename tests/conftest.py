"""Shared fixtures: a fresh memory in a temporary folder, the validator, scene files, and two
real SPARQL servers for the remote store (Oxigraph and Virtuoso, each on loopback)."""

from __future__ import annotations

from collections.abc import Callable, Iterator
from pathlib import Path

import pytest
from hypothesis import settings

from semmem.memory.embedded import EmbeddedStore
from semmem.memory.files import packaged_ontology, packaged_shapes
from semmem.memory.scene_update import load_scene
from semmem.memory.scenefile import read_scene_file
from semmem.memory.store import KnowledgeStore
from semmem.memory.validation import Validator
from tests.remote.server import (
    OxigraphServer,
    SparqlServer,
    VirtuosoServer,
    oxigraph_executable,
    virtuoso_executables,
)

# Property-based tests draw the same examples on every run, so CI cannot go red by chance;
# ``pytest --hypothesis-profile=explore`` draws new ones (and finds what the fixed set misses).
settings.register_profile("deterministic", derandomize=True)
settings.register_profile("explore", derandomize=False)
settings.load_profile("deterministic")

DATA = Path(__file__).parent / "data"
SCENES = DATA / "scenes"
SKILLS = {"pick", "place", "replay"}


def with_fragment(fragment: str, text: str | None = None) -> str:
    """The base ontology's RDF/XML (or ``text``, an edited copy of it) with ``fragment``
    (axioms as Protégé writes them) added before its closing ``</rdf:RDF>``."""
    text = packaged_ontology().read_text(encoding="utf-8") if text is None else text
    end = text.rindex("</rdf:RDF>")
    return text[:end] + fragment + text[end:]
SERVER_KINDS = [pytest.param("oxigraph", marks=pytest.mark.server),
                pytest.param("virtuoso", marks=[pytest.mark.server, pytest.mark.virtuoso])]
STORE_KINDS = ["embedded", *SERVER_KINDS]

StoreOpener = Callable[..., KnowledgeStore]


@pytest.fixture(scope="session")
def validator() -> Validator:
    return Validator(packaged_shapes())


@pytest.fixture
def memory_path(tmp_path: Path) -> Path:
    return tmp_path / "memory.sqlite3"


@pytest.fixture
def store(memory_path: Path) -> Iterator[EmbeddedStore]:
    s = EmbeddedStore(memory_path, skill_names=SKILLS)
    yield s
    s.close()


@pytest.fixture
def demo_store(store: EmbeddedStore, validator: Validator) -> EmbeddedStore:
    """A memory holding the paper's Experiment 1 table."""
    load_scene(store, read_scene_file(SCENES / "experiment1.yaml"), validator)
    return store


@pytest.fixture(scope="session")
def oxigraph_server() -> Iterator[OxigraphServer]:
    """One Oxigraph server (in memory, 127.0.0.1, a free port) for the whole test run."""
    executable = oxigraph_executable()
    if executable is None:
        pytest.skip("the Oxigraph server is not installed (pip install -e '.[server]')")
    server = OxigraphServer(executable)
    yield server
    server.stop()


@pytest.fixture(scope="session")
def virtuoso_server() -> Iterator[VirtuosoServer]:
    """One Virtuoso server (its own database in a temporary folder, 127.0.0.1, free ports)
    for the whole test run."""
    executables = virtuoso_executables()
    if executables is None:
        pytest.skip("Virtuoso is not installed: virtuoso-t and isql-vt are not on PATH "
                    "(scripts/setup.sh installs Debian's virtuoso-opensource as root; else "
                    "run: sudo apt-get install -y virtuoso-opensource)")
    server = VirtuosoServer(*executables)
    yield server
    server.stop()


def fresh_server(request: pytest.FixtureRequest, kind: str) -> SparqlServer:
    """The session's server of ``kind`` (``oxigraph`` or ``virtuoso``), emptied."""
    srv: SparqlServer = request.getfixturevalue(f"{kind}_server")
    srv.reset()
    return srv


@pytest.fixture(params=SERVER_KINDS)
def server(request: pytest.FixtureRequest) -> SparqlServer:
    """A real SPARQL server, emptied for this test: once Oxigraph, once Virtuoso."""
    return fresh_server(request, request.param)


@pytest.fixture(params=STORE_KINDS)
def open_store(request: pytest.FixtureRequest, tmp_path: Path) -> StoreOpener:
    """A function that opens (and reopens) one memory: embedded, or on a SPARQL server
    (Oxigraph, Virtuoso).

    ``open_store(cell="a")`` gives that cell's view of the same memory.
    """
    if request.param == "embedded":
        memory = tmp_path / "memory.sqlite3"

        def embedded(cell: str = "default") -> KnowledgeStore:
            return EmbeddedStore(memory, cell=cell, skill_names=SKILLS)

        return embedded
    srv = fresh_server(request, request.param)
    from semmem.memory.remote import RemoteStore

    def remote(cell: str = "default") -> KnowledgeStore:
        return RemoteStore(srv.query_url, update_url=srv.update_url, cell=cell,
                           skill_names=SKILLS)

    return remote
