"""A SPARQL server that dies in the middle of an update: the outcome is checked, reported as
unknown when it cannot be, and settled (applied or not, as it really was) at the next call.

Played by a proxy in front of each real server (Oxigraph, Virtuoso) that loses the request
or the answer and can refuse connections for a while; and for real, by killing an Oxigraph
server (SIGKILL) during a large update and starting it again on the same data.
"""

from __future__ import annotations

import datetime as dt
import json
import logging
import signal
import threading
import time
from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest

from semmem.errors import OutcomeUnknownError, StoreError
from semmem.memory.remote import RemoteStore
from semmem.memory.scene_update import load_scene
from semmem.memory.scenefile import scene_from_data
from semmem.memory.validation import Validator
from semmem.records import SceneSpec
from tests.conftest import SKILLS
from tests.remote.proxy import DyingProxy, Sabotage
from tests.remote.server import OxigraphServer, SparqlServer, free_port, oxigraph_executable

pytestmark = pytest.mark.server


def _scene(count: int, color: str = "green") -> SceneSpec:
    return scene_from_data({"objects": [
        {"type": "Nut", "color": color,
         "position": [round(0.2 + 0.02 * (i % 40), 3), round(-0.4 + 0.02 * (i // 40), 3), 0.003]}
        for i in range(count)]}, "grid")


@pytest.fixture
def proxy(server: SparqlServer) -> Iterator[DyingProxy]:
    host, port = "127.0.0.1", int(server.query_url.split(":")[2].split("/")[0])
    p = DyingProxy(host, port)
    yield p
    p.close()


def _open(server: SparqlServer, proxy: DyingProxy, journal: Path) -> RemoteStore:
    return RemoteStore(proxy.url_for(server.query_url),
                       update_url=proxy.url_for(server.update_url), skill_names=SKILLS,
                       outcomes=journal)


def test_an_answer_lost_after_the_update_was_applied_is_success(
        server: SparqlServer, proxy: DyingProxy, validator: Validator, tmp_path: Path) -> None:
    store = _open(server, proxy, tmp_path / "outcomes.jsonl")
    proxy.sabotage = Sabotage.DROP_ANSWER
    load_scene(store, _scene(5), validator)  # the marker says it was applied: no error
    assert len(store.scene_objects()) == 5
    assert not (tmp_path / "outcomes.jsonl").exists()
    store.close()


@pytest.mark.parametrize(("sabotage", "applied"), [(Sabotage.DROP_ANSWER, True),
                                                   (Sabotage.DROP_REQUEST, False)])
def test_a_server_gone_mid_update_is_reported_unknown_and_settled_at_the_next_call(
        server: SparqlServer, proxy: DyingProxy, validator: Validator, tmp_path: Path,
        caplog: pytest.LogCaptureFixture, sabotage: Sabotage, applied: bool) -> None:
    journal = tmp_path / "outcomes.jsonl"
    store = _open(server, proxy, journal)
    load_scene(store, _scene(2, "blue"), validator)
    proxy.sabotage, proxy.then_down = sabotage, True  # and then the server is gone
    with pytest.raises(OutcomeUnknownError, match="may or may not have been applied") as info:
        load_scene(store, _scene(4), validator)
    assert "next call" in str(info.value)
    (noted,) = [json.loads(line) for line in journal.read_text().splitlines()]
    assert noted["what"] == "scene change of cell 'default'"
    assert (noted["cell"], noted["server"]) == ("default", proxy.url_for(server.update_url))
    sent = dt.datetime.fromisoformat(noted["sent"])  # UTC, to the second
    assert sent.utcoffset() == dt.timedelta(0) and sent.microsecond == 0
    assert abs((dt.datetime.now(dt.UTC) - sent).total_seconds()) < 120
    proxy.down = False
    with caplog.at_level(logging.WARNING, logger="semmem"):
        later = _open(server, proxy, journal)  # the next command
    assert [s.applied for s in later.settled] == [applied]
    assert ("was applied" if applied else "was NOT applied") in caplog.text
    assert not journal.exists()
    colors = {o.color for o in later.scene_objects()}
    assert colors == ({"green"} if applied else {"blue"})
    assert len(later.scene_objects()) == (4 if applied else 2)
    later.close()


def test_the_same_store_settles_at_its_next_call(server: SparqlServer, proxy: DyingProxy,
                                                 validator: Validator, tmp_path: Path) -> None:
    store = _open(server, proxy, None)  # type: ignore[arg-type]
    real = store._applied

    def unreachable(change: object) -> bool:
        raise StoreError("the server is away")

    store._applied = unreachable  # type: ignore[method-assign]
    proxy.sabotage = Sabotage.DROP_ANSWER
    with pytest.raises(OutcomeUnknownError):
        load_scene(store, _scene(3), validator)
    store._applied = real  # type: ignore[method-assign]
    load_scene(store, _scene(2, "blue"), validator)  # the next call asks first
    assert [s.applied for s in store.settled] == [True]
    assert {o.color for o in store.scene_objects()} == {"blue"}
    store.close()


def test_a_malformed_store_url_is_a_clear_error() -> None:
    for url in ("http://[::1", "http://host:99999/query", "ftp://host/query",
                "http://host name/query", "http://h:abc/q"):
        with pytest.raises(StoreError, match="expected an http:// or https:// SPARQL "
                                             "endpoint URL"):
            RemoteStore(url, skill_names=SKILLS)


# ---------------------------------------------------------------------- a real kill
@pytest.mark.slow
def test_an_oxigraph_server_killed_during_a_large_update(tmp_path: Path,
                                                         validator: Validator) -> None:
    executable = oxigraph_executable()
    if executable is None:
        pytest.skip("the Oxigraph server is not installed (pip install -e '.[server]')")
    journal, data = tmp_path / "outcomes.jsonl", tmp_path / "data"
    rng = np.random.default_rng(5)
    port = free_port()
    for _ in range(3):
        srv = OxigraphServer(executable, location=data, port=port)
        store = RemoteStore(srv.query_url, skill_names=SKILLS, outcomes=journal, timeout=20)
        load_scene(store, _scene(1, "blue"), validator)
        big = _scene(1500)
        started = time.monotonic()

        def kill_soon(victim: OxigraphServer, after: float) -> None:
            time.sleep(after)
            victim.process.send_signal(signal.SIGKILL)

        threading.Thread(target=kill_soon, args=(srv, float(rng.uniform(0.05, 1.5))),
                         daemon=True).start()
        try:
            load_scene(store, big, validator)
            finished = True
        except OutcomeUnknownError:
            finished = False
        except StoreError:  # killed before the update was sent: nothing unknown
            finished = False
        srv.process.wait()
        elapsed = time.monotonic() - started
        srv = OxigraphServer(executable, location=data, port=port)  # again, on the same data
        restarted = RemoteStore(srv.query_url, skill_names=SKILLS, outcomes=journal)
        count = len(restarted.scene_objects())
        assert count in (1, 1500)  # before or after, never half
        if restarted.settled:  # the kill came during the update: settled as it really was
            assert [s.applied for s in restarted.settled] == [count == 1500]
        elif finished:
            assert count == 1500
        assert not journal.exists()
        srv.update("DROP ALL")
        srv.stop()
        assert elapsed < 60


def test_a_lost_answer_does_not_make_a_stale_snapshot_current(
        server: SparqlServer, proxy: DyingProxy, validator: Validator, tmp_path: Path) -> None:
    """Another process removed an object since this store read the scene; this store then
    sends a change with no basis and its answer is lost. The change was applied, but
    whether the scene was still as read is not known: the next read is a fresh one, and
    sees the other process's removal."""
    from dataclasses import replace

    from semmem.memory.changes import SceneChange

    store = _open(server, proxy, tmp_path / "outcomes.jsonl")
    other = RemoteStore(server.query_url, update_url=server.update_url, skill_names=SKILLS)
    load_scene(store, _scene(3), validator)
    first, second, third = sorted(store.scene_objects(), key=lambda o: o.name)
    other.apply_scene_change(SceneChange(remove=(third.name,)))
    proxy.sabotage = Sabotage.DROP_ANSWER
    store.apply_scene_change(SceneChange(update=(replace(first, color="blue"),)))
    assert not (tmp_path / "outcomes.jsonl").exists()  # the marker says it was applied
    seen = {o.name: o.color for o in store.scene_objects()}
    assert seen == {first.name: "blue", second.name: "green"}
    other.close()
    store.close()
