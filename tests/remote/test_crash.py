"""A cell process killed (SIGKILL) in the middle of a scene load or a learning step (which,
on the embedded store, saves the ontology file) leaves memory and ontology file as they were
before or after that step, never half: on the embedded store and on the server."""

from __future__ import annotations

import time
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import rdflib
import yaml

from semmem.memory.embedded import EmbeddedStore
from semmem.memory.remote import RemoteStore
from semmem.memory.store import KnowledgeStore
from semmem.memory.terms import BASE
from tests.conftest import SKILLS, STORE_KINDS, fresh_server
from tests.remote.cells import Cell

pytestmark = pytest.mark.slow

ROUNDS = 3


@pytest.fixture(params=STORE_KINDS)
def target(request: pytest.FixtureRequest, tmp_path: Path) -> dict[str, Any]:
    if request.param == "embedded":
        return {"kind": "embedded", "memory": str(tmp_path / "memory.sqlite3")}
    srv = fresh_server(request, request.param)
    return {"kind": "server", "url": srv.query_url}


def _fresh(target: dict[str, Any]) -> KnowledgeStore:
    if target["kind"] == "embedded":
        return EmbeddedStore(target["memory"], skill_names=SKILLS)
    return RemoteStore(target["url"], skill_names=SKILLS)


def _kill_mid_step(cell: Cell, command: dict[str, Any], rng: np.random.Generator) -> None:
    """Start a loop of steps; kill the process at a random moment inside one of them."""
    cell.send(command)
    assert cell.read() == {"begin": 0}
    started = time.monotonic()
    assert cell.read() == {"begin": 1}
    step_s = time.monotonic() - started
    for i in range(2, 2 + int(rng.integers(0, 2))):
        assert cell.read() == {"begin": i}
    time.sleep(float(rng.uniform(0.0, step_s)))
    cell.kill()


def _grid_scene(path: Path, type_name: str, color: str, count: int, x0: float) -> set[Any]:
    objects = [{"type": type_name, "color": color,
                "position": [round(x0 + 0.04 * (i % 10), 3), round(-0.4 + 0.04 * (i // 10), 3),
                             0.005]} for i in range(count)]
    path.write_text(yaml.safe_dump({"robot": "YuMi", "objects": objects}), encoding="utf-8")
    return {(type_name, color, tuple(o["position"])) for o in objects}


def _whole_scene(store: KnowledgeStore) -> set[Any]:
    """The scene's content; asserts that no individual is half written."""
    objects = store.scene_objects()
    graph = store.export("scene")
    in_scene = set(graph.subjects(rdflib.URIRef(BASE + "inScene"), None))
    assert len(in_scene) == len(objects) + len(store.robots()) + len(store.counters())
    numbers = store.counters()
    for o in objects:
        _, _, n = o.name.rpartition("_")
        assert int(n) <= numbers[o.type]
    return {(o.type, o.color, tuple(round(v, 3) for v in o.position)) for o in objects}


def test_killed_during_scene_loads(target: dict[str, Any], tmp_path: Path,
                                   request: pytest.FixtureRequest) -> None:
    if request.node.callspec.params["target"] == "virtuoso":
        # Seen twice in about six runs on the loaded 2-core machine: after a SIGKILL of the
        # client mid-load, Virtuoso 7.2 held the scene change's removals without its
        # additions (0 objects, the new counter advanced), although the change is one update
        # request: Virtuoso commits the operations of a request one by one (the test below).
        # Oxigraph and the embedded store keep it whole in every run. Not fixed yet: see
        # docs/servers.md (Virtuoso).
        request.applymarker(pytest.mark.xfail(
            reason="Virtuoso 7.2 can apply part of an update request whose client was killed",
            strict=False))
    rng = np.random.default_rng(7)
    nuts = _grid_scene(tmp_path / "nuts.yaml", "Nut", "green", 120, 0.2)
    screws = _grid_scene(tmp_path / "screws.yaml", "Screw", "blue", 80, 0.25)
    scenes = [str(tmp_path / "nuts.yaml"), str(tmp_path / "screws.yaml")]
    for _ in range(ROUNDS):
        cell = Cell(**target)
        _kill_mid_step(cell, {"op": "loop", "what": "load", "scenes": scenes}, rng)
        store = _fresh(target)
        try:
            assert _whole_scene(store) in (nuts, screws)
        finally:
            store.close()


def test_killed_during_learning(target: dict[str, Any]) -> None:
    rng = np.random.default_rng(11)
    for r in range(ROUNDS + 1):
        cell = Cell(**target)
        _kill_mid_step(cell, {"op": "loop", "what": "learn", "prefix": f"Crash{r}x"}, rng)
        store = _fresh(target)
        try:
            vocab = store.vocabulary()
        finally:
            store.close()
        learned = sorted(c for c in vocab.parents if c.startswith(f"Crash{r}x"))
        n = len(learned)
        assert n >= 1  # step 0 had ended when the kill came
        assert learned == sorted(f"Crash{r}x{i}" for i in range(n))  # none half, none lost
        for c in learned:
            assert vocab.labels[c] == c.lower().replace("x", "x ", 1)
        if target["kind"] == "embedded":
            owl = Path(target["memory"]).with_suffix(".owl")
            assert not owl.with_name(owl.name + ".pending").exists()
            graph = rdflib.Graph().parse(owl, format="xml")
            in_file = sorted(str(s).rsplit("#", 1)[-1] for s in graph.subjects(
                rdflib.RDFS.subClassOf, rdflib.URIRef(BASE + "Part"))
                if str(s).rsplit("#", 1)[-1].startswith(f"Crash{r}x"))
            assert in_file == learned


@pytest.mark.server
@pytest.mark.virtuoso
def test_virtuoso_applies_the_operations_of_one_request_one_by_one(
        request: pytest.FixtureRequest) -> None:
    """Why the scene-load crash test is an expected failure on Virtuoso: Virtuoso 7.2 commits
    each operation of an update request on its own, so when a later operation fails at run
    time (here a division by zero, which Virtuoso raises where SPARQL leaves a variable
    unbound; a client that went away mid-request is another such failure) the earlier ones stay
    applied, whatever ``DEFINE sql:log-enable`` says. A whole request that does not compile is
    refused before anything runs. Should this test start failing on a newer Virtuoso, requests
    have become atomic there: drop the xfail above and the note in docs/servers.md."""
    import json
    import urllib.error

    srv = fresh_server(request, "virtuoso")

    def triples(graph: str) -> int:
        raw = srv.query(f"SELECT (COUNT(*) AS ?n) WHERE {{ GRAPH <{graph}> {{ ?s ?p ?o }} }}")
        return int(json.loads(raw)["results"]["bindings"][0]["n"]["value"])

    first = "INSERT DATA { GRAPH <urn:semmem-test:%s> { <urn:a> <urn:b> <urn:c> } }"
    for pragma in ("", "DEFINE sql:log-enable 1 ", "DEFINE sql:log-enable 3 "):
        graph = f"runtime{len(pragma)}"
        with pytest.raises(urllib.error.HTTPError):
            srv.update(pragma + first % graph + " ; INSERT { GRAPH <urn:semmem-test:x> { "
                       "<urn:x> <urn:y> ?z } } WHERE { BIND(1/0 AS ?z) }")
        assert triples(f"urn:semmem-test:{graph}") == 1, pragma  # the first one stayed
    with pytest.raises(urllib.error.HTTPError):  # a syntax error: nothing runs
        srv.update(first % "syntax" + " ; INSERT { GRAPH <urn:x> { <urn:x> <urn:y> ?z } WHERE {")
    assert triples("urn:semmem-test:syntax") == 0
