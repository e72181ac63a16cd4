"""The remote store against a real SPARQL server (Oxigraph): the same answers as the embedded
store on the same data, bound parameters, versions, errors, guarded changes."""

from __future__ import annotations

import base64
from pathlib import Path

import pytest
import rdflib
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st
from rdflib.compare import isomorphic

from semmem.errors import OntologyError, StoreError
from semmem.memory.changes import SceneChange
from semmem.memory.embedded import EmbeddedStore
from semmem.memory.files import packaged_ontology
from semmem.memory.remote import RemoteStore, bind_params, default_update_url, iri_term
from semmem.memory.scene_update import load_scene, plan_scene_load
from semmem.memory.scenefile import read_scene_file
from semmem.memory.terms import BASE_ONTOLOGY, IRI, base
from semmem.memory.validation import Validator
from semmem.records import PerceivedObject, SceneObject
from tests.conftest import SCENES, SERVER_KINDS, SKILLS
from tests.remote.server import SparqlServer, free_port
from tests.remote.stubs import stub_server

pytestmark = pytest.mark.server

ANY = base("anyValue")


def _remote(server: SparqlServer, cell: str = "default", **kw: object) -> RemoteStore:
    return RemoteStore(server.query_url, update_url=server.update_url, cell=cell,
                       skill_names=SKILLS, **kw)  # type: ignore[arg-type]


def _queries(node: IRI) -> list[tuple[str, list[object]]]:
    return [
        ("scene_objects", [node]), ("scene_counters", [node]), ("scene_robots", [node]),
        ("last_referents", [node]), ("qualities", []), ("lexicon", []), ("class_tree", []),
        ("type_values", []), ("actions", []), ("action_parameters", [base("pick_nut")]),
        ("candidates", [node, base("Part"), ANY, ANY, ANY]),
        ("candidates", [node, base("Clip"), base("red"), base("small"), ANY]),
        ("candidates", [node, base("PhysicalObject"), base("blue"), ANY, ANY]),
        ("applicable_actions", [base("Pick"), base("YuMi"), base("Nut")]),
        ("applicable_actions", [base("Place"), base("YuMi"), base("Clip")]),
    ]


@pytest.mark.parametrize("scene", ["experiment1.yaml", "experiment2.yaml", "workbench.yaml"])
def test_every_query_answers_as_on_the_embedded_store(
        server: SparqlServer, tmp_path: Path, validator: Validator, scene: str) -> None:
    remote = _remote(server)
    embedded = EmbeddedStore(tmp_path / "m.sqlite3", skill_names=SKILLS)
    try:
        for store in (remote, embedded):
            load_scene(store, read_scene_file(SCENES / scene), validator)
            store.apply_scene_change(SceneChange(last_referents=("nut_1", "clip_1")))
        for name, params in _queries(remote.scene_node):
            got, want = remote.select(name, params), embedded.select(name, params)
            assert sorted(map(repr, got)) == sorted(map(repr, want)), name
        assert remote.scene_objects() == embedded.scene_objects()
        assert remote.counters() == embedded.counters()
        assert remote.robots() == embedded.robots()
    finally:
        remote.close()
        embedded.close()


@pytest.mark.parametrize("kind", SERVER_KINDS)
@settings(max_examples=60, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(text=st.text(max_size=40))
def test_a_literal_parameter_comes_back_exactly(request: pytest.FixtureRequest, kind: str,
                                                text: str) -> None:
    if kind == "virtuoso":
        assume("\x00" not in text)  # Virtuoso ends a string at U+0000 (docs/servers.md)
    store = _remote(request.getfixturevalue(f"{kind}_server"))
    try:
        query = bind_params("SELECT ?x WHERE { BIND(??1 AS ?x) }", [text])
        assert store._rows(query) == [(text,)]
    finally:
        store.close()


@pytest.mark.parametrize("value", [1, 2.5, True, False, -7])
def test_typed_parameters_come_back_typed(server: SparqlServer, value: object) -> None:
    store = _remote(server)
    rows = store._rows(bind_params("SELECT ?x WHERE { BIND(??1 AS ?x) }", [value]))
    if server.name == "virtuoso" and isinstance(value, bool):
        value = int(value)  # Virtuoso keeps xsd:boolean as an integer (docs/servers.md)
    assert rows == [(value,)] and type(rows[0][0]) is type(value)
    store.close()


@pytest.mark.parametrize("bad", ["https://x> } ; DROP ALL ; <a", "a b", 'x:"', "x:{}",
                                 "no-scheme", "x:\n", "x:\\"])
def test_an_iri_that_could_break_out_is_refused(bad: str) -> None:
    with pytest.raises(StoreError, match="expected an IRI"):
        iri_term(bad)


def test_a_missing_parameter_is_an_error() -> None:
    with pytest.raises(StoreError, match="uses \\?\\?2"):
        bind_params("SELECT * WHERE { ??1 ?p ??2 }", [IRI("x:a")])


def test_update_url_beside_the_query_url() -> None:
    assert default_update_url("http://h:7878/query") == "http://h:7878/update"
    assert default_update_url("http://h:3030/ds/query") == "http://h:3030/ds/update"
    assert default_update_url("http://h:8890/sparql") == "http://h:8890/sparql"


def test_the_prior_is_loaded_once_and_exported_whole(server: SparqlServer) -> None:
    first = _remote(server)
    restrictions = first.select("type_values")
    second = _remote(server, cell="other")
    assert sorted(map(repr, second.select("type_values"))) == sorted(map(repr, restrictions))
    packaged = rdflib.Graph().parse(packaged_ontology(), format="xml")
    exported = first.export("prior")
    from rdflib.compare import graph_diff, to_isomorphic

    _, extra, lacking = graph_diff(to_isomorphic(exported), to_isomorphic(packaged))
    assert (sorted(extra), sorted(lacking)) == ([], [])
    assert isomorphic(exported, packaged)
    first.close()
    second.close()


def test_versions_change_when_another_cell_changes_memory(
        server: SparqlServer, validator: Validator) -> None:
    a, a_again, b = _remote(server, "a"), _remote(server, "a"), _remote(server, "b")
    prior, scene_a, scene_b = a.prior_version(), a.scene_version(), b.scene_version()
    load_scene(a_again, read_scene_file(SCENES / "experiment1.yaml"), validator)
    assert a.scene_version() != scene_a and b.scene_version() == scene_b
    assert {o.name for o in a.scene_snapshot().values()} == {"nut_1", "screw_1", "box_1"}
    assert "gizmo" not in a.lexicon().all_words()
    from semmem.memory.changes import Learning

    b.apply_learning(Learning(synonyms=(("Screw", "gizmo"),)))
    assert a.prior_version() != prior
    assert "gizmo" in a.lexicon().all_words()
    for s in (a, a_again, b):
        s.close()


def test_a_server_that_is_down_is_a_clear_error() -> None:
    url = f"http://127.0.0.1:{free_port()}/query"
    with pytest.raises(StoreError, match="cannot reach the SPARQL server"):
        RemoteStore(url, skill_names=SKILLS)


def test_a_server_that_refuses_is_a_clear_error_and_credentials_are_sent() -> None:
    with stub_server(status=401) as stub:
        url = stub["url"].replace("http://", "http://robot:s%3Acret@")
        with pytest.raises(StoreError, match="refused the request: 401"):
            RemoteStore(url, skill_names=SKILLS)
        # no challenge came: the credentials were offered once as Basic, then refused
        assert "Authorization" not in stub["headers"][0]
        sent = stub["headers"][1]["Authorization"]
        assert sent == "Basic " + base64.b64encode(b"robot:s:cret").decode()
        assert len(stub["headers"]) == 2


def test_a_server_that_hangs_times_out() -> None:
    with stub_server(status=200, delay_s=3.0) as stub, pytest.raises(
            StoreError, match=r"did not answer within 0\.3 s"):
        RemoteStore(stub["url"], skill_names=SKILLS, timeout=0.3)


def test_a_change_naming_an_unknown_term_writes_nothing(
        server: SparqlServer, validator: Validator) -> None:
    store = _remote(server)
    load_scene(store, read_scene_file(SCENES / "experiment1.yaml"), validator)
    before = store.export("scene")
    bad = SceneObject(name="nut_9", type="Nut", position=(0.1, 0.1, 0.0), color="plaid")
    with pytest.raises(OntologyError, match="plaid"):
        store.apply_scene_change(SceneChange(add=(bad,), remove=("nut_1",)))
    assert isomorphic(store.export("scene"), before)
    store.close()


def test_a_change_planned_on_a_scene_that_changed_meanwhile_is_refused_whole(
        server: SparqlServer, validator: Validator) -> None:
    a, b = _remote(server), _remote(server)
    load_scene(a, read_scene_file(SCENES / "experiment1.yaml"), validator)
    spec = read_scene_file(SCENES / "experiment2.yaml")
    plans = [plan_scene_load(spec, s.scene_objects(), s.counters(), s.robots(), s.vocabulary())
             for s in (a, b)]
    a.apply_scene_change(plans[0])
    after_a = a.export("scene")
    with pytest.raises(StoreError, match="changed by another process"):
        b.apply_scene_change(plans[1])
    assert isomorphic(b.export("scene"), after_a)
    a.close()
    b.close()


@pytest.mark.parametrize(("skill", "says"), [("os.system", "never a code path"),
                                             ("semmem.actions:Evil", "never a code path"),
                                             ("shutdown", "not registered")])
def test_a_prior_graph_naming_an_unregistered_skill_or_code_is_refused(
        server: SparqlServer, skill: str, says: str) -> None:
    _remote(server).close()
    g, act, prop = f"<{BASE_ONTOLOGY}>", f"<{base('pick_nut')}>", f"<{base('skillName')}>"
    server.update(f"DELETE WHERE {{ GRAPH {g} {{ {act} {prop} ?s }} }} ; "
                  f'INSERT DATA {{ GRAPH {g} {{ {act} {prop} "{skill}" }} }}')
    with pytest.raises(OntologyError, match=says):
        _remote(server)


def test_a_prior_graph_changed_to_name_code_is_refused_while_open(
        server: SparqlServer) -> None:
    store = _remote(server)
    g, act, prop = f"<{BASE_ONTOLOGY}>", f"<{base('pick_nut')}>", f"<{base('skillName')}>"
    rev = "<https://w3id.org/semmem/meta>"
    server.update(f"DELETE WHERE {{ GRAPH {g} {{ {act} {prop} ?s }} }} ; "
                  f'INSERT DATA {{ GRAPH {g} {{ {act} {prop} "subprocess.run" }} }} ; '
                  f"DELETE WHERE {{ GRAPH {rev} {{ {g} ?p ?o }} }} ; "
                  f'INSERT DATA {{ GRAPH {rev} {{ {g} <{base("revision")}> "edited" }} }}')
    with pytest.raises(OntologyError, match="pick_nut"):
        store.vocabulary()
    store.close()


@pytest.mark.parametrize("cache_size", [0, 256])
def test_cached_answers_follow_changes_made_by_another_process(
        server: SparqlServer, validator: Validator, cache_size: int) -> None:
    a = _remote(server, cache_size=cache_size)
    b = _remote(server)
    load_scene(a, read_scene_file(SCENES / "experiment1.yaml"), validator)
    nuts = [a.scene_node, base("Nut"), ANY, ANY, ANY]
    assert a.select("candidates", nuts) == [(IRI(a.scene_node.replace("Scene", "nut_1")),)]
    assert a.select("candidates", nuts) == a.select("candidates", nuts)
    b.apply_scene_change(SceneChange(remove=("nut_1",)))
    assert a.select("candidates", nuts) == []
    a.close()
    b.close()


def test_own_learning_is_not_checked_again_but_another_cells_is(
        server: SparqlServer, monkeypatch: pytest.MonkeyPatch) -> None:
    from semmem.memory.changes import Learning

    a, b = _remote(server, "a"), _remote(server, "b")
    checks: list[str] = []
    check = a._check_prior
    monkeypatch.setattr(a, "_check_prior", lambda v: (checks.append(v), check(v)))
    before = a.prior_version()
    a.apply_learning(Learning(synonyms=(("Screw", "gizmo"),)))
    # its own step, applied to the prior it checked: the new revision is taken as checked
    assert a.prior_version() != before and checks == []
    assert "gizmo" in a.lexicon().all_words()
    b.apply_learning(Learning(synonyms=(("Nut", "doohickey"),)))
    assert "doohickey" in a.lexicon().all_words()
    assert len(checks) == 1  # another cell's step: read and checked
    # another cell changes the prior between this store's check and its own step: the step
    # applies (it is guarded on its terms only), and the prior is checked again after it
    guarded = a._guarded_update

    def after_b(*args: object, **kw: object) -> object:
        b.apply_learning(Learning(synonyms=(("Nut", "whatsit"),)))
        return guarded(*args, **kw)  # type: ignore[arg-type]

    monkeypatch.setattr(a, "_guarded_update", after_b)
    a.apply_learning(Learning(synonyms=(("Screw", "thingamajig"),)))
    monkeypatch.setattr(a, "_guarded_update", guarded)
    words = a.lexicon().all_words()
    assert {"thingamajig", "whatsit"} <= set(words) and len(checks) == 2
    for s in (a, b):
        s.close()


@pytest.mark.parametrize("scene", ["experiment1.yaml", "workbench.yaml"])
def test_a_loaded_scene_exports_the_same_graph_as_on_the_embedded_store(
        server: SparqlServer, validator: Validator, tmp_path: Path, scene: str) -> None:
    """The same scene, loaded into both stores, is the same scene graph: its objects, their
    qualities and poses, and the robot with its pose (x, y, z, roll, pitch, yaw)."""
    remote = _remote(server)
    embedded = EmbeddedStore(tmp_path / "m.sqlite3", skill_names=SKILLS)
    try:
        for store in (remote, embedded):
            load_scene(store, read_scene_file(SCENES / scene), validator)
        there, here = (_by_value(s.export("scene")) for s in (remote, embedded))
        assert isomorphic(there, here), sorted(set(there) ^ set(here))[:6]
    finally:
        remote.close()
        embedded.close()


def _by_value(graph: rdflib.Graph) -> rdflib.Graph:
    """The graph with every double literal to a nanometre (a moved pose read back from a
    server came as 0.026 where the embedded store kept the sum it computed,
    0.026000000000000002). Both stores type them xsd:double, the ontology's range."""
    xsd = rdflib.namespace.XSD
    out = rdflib.Graph()
    for s, p, o in graph:
        assert not (isinstance(o, rdflib.Literal) and o.datatype == xsd.decimal), (s, p, o)
        if isinstance(o, rdflib.Literal) and o.datatype == xsd.double:
            o = rdflib.Literal(round(float(o.toPython()), 9), datatype=xsd.double)
        out.add((s, p, o))
    return out


def test_a_scene_seen_again_with_every_pose_value_changed_exports_the_same_graph(
        server: SparqlServer, validator: Validator, tmp_path: Path) -> None:
    """The scene seen again with each object a few millimetres away and turned about every
    axis, the nut's extents larger and the screw's not known: both stores update the same
    individuals to the same six pose values each (a change of roll or pitch alone is
    written, not only of position and yaw) and the same extents."""
    from dataclasses import replace

    remote = _remote(server)
    embedded = EmbeddedStore(tmp_path / "m.sqlite3", skill_names=SKILLS)
    first = read_scene_file(SCENES / "experiment1.yaml")

    def extents(o: PerceivedObject) -> tuple[float, float, float] | None:
        if o.type == "Screw" or o.dimensions is None:
            return None
        return (o.dimensions[0] * 1.1, o.dimensions[1] * 1.1, o.dimensions[2]) \
            if o.type == "Nut" else o.dimensions

    moved = replace(first, objects=tuple(
        replace(o, position=(o.position[0] + 0.004, o.position[1] - 0.003,
                             o.position[2] + 0.001),
                orientation=(o.orientation[0] + 0.05, o.orientation[1] - 0.04,
                             o.orientation[2] + 0.2), dimensions=extents(o))
        for o in first.objects))
    try:
        for store in (remote, embedded):
            load_scene(store, first, validator)
            load_scene(store, moved, validator)
        assert sorted(o.name for o in remote.scene_objects()) == ["box_1", "nut_1", "screw_1"]
        nut, screw = (next(o for o in remote.scene_objects() if o.name == name)
                      for name in ("nut_1", "screw_1"))
        assert nut.orientation == pytest.approx((0.05, -0.04, 0.5))
        assert nut.dimensions == pytest.approx((0.0165, 0.0143, 0.0065))
        assert screw.dimensions is None
        there, here = (_by_value(s.export("scene")) for s in (remote, embedded))
        assert isomorphic(there, here), sorted(set(there) ^ set(here))[:6]
    finally:
        remote.close()
        embedded.close()
