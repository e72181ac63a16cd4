"""``semmem serve``: one memory kept open and answered over HTTP/JSON, as the commands answer.

Each test starts a real service (a process of its own, loopback, any free port) and talks to it
with the standard library's HTTP client, as another program would.
"""

from __future__ import annotations

import contextlib
import json
import signal
import socket
import subprocess
import sys
import threading
import time
from pathlib import Path

import pytest

from tests.conftest import SCENES
from tests.service.conftest import ROOT, Service, start_service


def semmem(*args: str, env: dict[str, str] | None = None, stdin: str | None = None
           ) -> subprocess.CompletedProcess[str]:
    import os

    return subprocess.run([sys.executable, "-m", "semmem", *args], capture_output=True,
                          text=True, cwd=ROOT, env={**os.environ, **(env or {})},
                          input=stdin, timeout=300)


def test_a_run_answers_what_semmem_run_json_prints(service: Service, tmp_path: Path) -> None:
    served = service.json("POST", "/run", {"instruction": "YuMi, pick the green nut!"})
    local = semmem("run", "YuMi, pick the green nut!", "--no-sim", "--json",
                   "--memory", str(tmp_path / "local.sqlite3"))
    assert served == json.loads(local.stdout)   # the same object, field for field
    assert served["status"] == "done" and served["steps"][0]["target"] == "nut_1"
    several = service.json("POST", "/run", {"instructions": ["pick the sprocket",
                                                             "pick the screw"]})
    assert [r["status"] for r in several] == ["unknown_concept", "skipped"]
    status, headers, _ = service.request("POST", "/run", {"instruction": "pick the sprocket"})
    assert status == 200 and headers["x-semmem-exit-code"] == "1"   # as semmem run exits


def test_the_commands_told_to_use_the_service_print_what_they_print_alone(
        service: Service, tmp_path: Path) -> None:
    local = ["--memory", str(tmp_path / "local.sqlite3")]
    remote = {"SEMMEM_SERVER": service.url}
    for args in (["run", "pick the green nut", "--no-sim"],
                 ["run", "pick the blue screw", "--no-sim", "--json", "--explain"],
                 ["run", "pick the sprocket", "--no-sim"],
                 ["parse", "could you grab the small grey washer next to the box"],
                 ["parse", "--json", "pick the red nut"],
                 ["scene", "show"], ["scene", "show", "--json"],
                 ["scene", "load", str(SCENES / "experiment2.yaml")],
                 ["scene", "load", str(SCENES / "experiment2.yaml"), "--json"],
                 ["export", "--graph", "scene", "--format", "nt"]):
        alone, served = semmem(*args, *local), semmem(*args, env=remote)
        if args[0] == "export":  # the same triples (N-Triples come in no fixed order)
            assert sorted(served.stdout.splitlines()) == sorted(alone.stdout.splitlines())
            continue
        assert (served.stdout, served.returncode) == (alone.stdout, alone.returncode), args
    history = semmem("history", "--json", env=remote)
    episodes = json.loads(history.stdout)["episodes"]
    assert [e["instruction"] for e in episodes] == [
        "pick the green nut", "pick the blue screw", "pick the sprocket"]


def test_bad_input_is_the_commands_error(service: Service) -> None:
    status, headers, data = service.request("POST", "/run", {"instruction": "pick {the} nut"})
    result = json.loads(data)   # the run's result, as semmem run --json prints it (exit 2)
    assert (status, result["status"], headers["x-semmem-exit-code"]) == (400, "error", "2")
    assert "not part of a spoken instruction" in result["message"]
    status, _, data = service.request("POST", "/run", {"instructions": []})
    assert status == 400 and "at least one instruction" in json.loads(data)["message"]
    status, _, data = service.request("POST", "/run", {"instruction": "x", "bogus": 1})
    assert status == 400 and json.loads(data)["error"] == "BadRequest"
    status, _, data = service.request("PUT", "/scene", raw=b"objects: [{position: [1]}]",
                                      headers={"Content-Type": "application/yaml"})
    assert status == 400 and json.loads(data)["error"] == "SceneFileError"
    remote = semmem("run", "pick {the} nut", "--no-sim", env={"SEMMEM_SERVER": service.url})
    alone = semmem("run", "pick {the} nut", "--no-sim", "--memory",
                   str(service.memory.with_name("alone.sqlite3")))
    assert (remote.returncode, remote.stdout) == (2, alone.stdout)
    missing = semmem("scene", "load", "/nonexistent.yaml", env={"SEMMEM_SERVER": service.url})
    assert missing.returncode == 2 and "error:" in missing.stderr
    refused = semmem("run", "pick the nut", "--no-sim", "--memory", "x.sqlite3",
                     env={"SEMMEM_SERVER": service.url})
    assert refused.returncode == 2 and "exclude each other" in refused.stderr


def test_a_command_for_a_service_that_is_not_there_says_so() -> None:
    out = semmem("run", "pick the nut", "--no-sim",
                 env={"SEMMEM_SERVER": "http://127.0.0.1:9"})
    assert out.returncode == 2
    assert "no semmem service answers at http://127.0.0.1:9" in out.stderr


def test_four_clients_at_once_get_what_one_alone_gets(service: Service) -> None:
    service.json("PUT", "/scene", raw=(SCENES / "experiment2.yaml").read_bytes(),
                 headers={"Content-Type": "application/yaml"})
    instructions = ["pick the big clip", "pick the blue clip", "pick the red clip",
                    "pick the clip", "pick the sprocket"]
    alone = {t: _plan(service.json("POST", "/run", {"instruction": t})) for t in instructions}
    failures: list[str] = []

    def client(n: int) -> None:
        for i in range(60):
            text = instructions[(n + i) % len(instructions)]
            try:
                got = _plan(service.json("POST", "/run", {"instruction": text}))
            except AssertionError as exc:
                failures.append(str(exc))
                return
            if got != alone[text]:
                failures.append(f"{text}: {got} != {alone[text]}")

    threads = [threading.Thread(target=client, args=(n,)) for n in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join(timeout=240)
    assert failures == []
    episodes = service.json("GET", "/history")["episodes"]
    assert len(episodes) == 5 + 4 * 60   # every request kept, none lost


def _plan(result: dict) -> tuple:
    return (result["status"], tuple(s["target"] for s in result["steps"]), result["question"])


def test_a_question_waits_for_any_clients_answer(service: Service) -> None:
    service.json("PUT", "/scene", raw=(SCENES / "experiment3.yaml").read_bytes(),
                 headers={"Content-Type": "application/yaml"})
    done: dict = {}

    def run() -> None:
        done["result"] = service.json("POST", "/run", {
            "instruction": "YuMi, pick the new object!", "ask": True, "run_id": "r1"})

    runner = threading.Thread(target=run)
    runner.start()
    (question,) = _wait_for(lambda: service.json("GET", "/questions?run=r1"))
    assert question["run"] == "r1" and "what" in question["question"].lower()
    assert service.json("GET", "/health")["status"] == "ok"   # the memory serves meanwhile
    status, _, data = service.request("POST", f"/questions/{question['id']}",
                                      {"answer": "sprocket is a part"})
    assert status == 200, data
    (action,) = _wait_for(lambda: service.json("GET", "/questions?run=r1"))
    assert action["kind"] == "missing_action"
    service.json("POST", f"/questions/{action['id']}", {"answer": "pick_nut"})
    runner.join(timeout=120)
    result = done["result"]
    assert result["status"] == "done" and result["steps"][0]["target"] == "new_obj_1"
    assert any("Sprocket" in fact for fact in result["learned"])
    status, _, data = service.request("POST", f"/questions/{action['id']}", {"answer": "x"})
    assert status == 400 and "no open question" in json.loads(data)["message"]


def test_an_unanswered_question_ends_the_run_as_no_input_does(service: Service) -> None:
    service.json("PUT", "/scene", raw=(SCENES / "experiment3.yaml").read_bytes(),
                 headers={"Content-Type": "application/yaml"})
    started = time.monotonic()
    result = service.json("POST", "/run", {"instruction": "pick the new object", "ask": True,
                                           "answer_timeout": 0.5})
    assert time.monotonic() - started < 30
    assert result["status"] == "needs_answer" and "no client answered" in result["message"]
    assert service.json("GET", "/questions") == []


def _wait_for(read, timeout: float = 60.0):  # type: ignore[no-untyped-def]
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        found = read()
        if found:
            return found
        time.sleep(0.05)
    raise AssertionError("nothing came")


def test_the_event_stream_tells_scene_changes_and_runs(service: Service) -> None:
    sock = socket.create_connection(("127.0.0.1", service.port), timeout=30)
    sock.sendall(b"GET /events HTTP/1.1\r\nHost: 127.0.0.1\r\nAccept: text/event-stream\r\n\r\n")
    stream = sock.makefile("rb")
    events = _events(stream)
    first = next(events)
    assert first[0] == "scene" and first[1]["initial"] is True
    service.json("PUT", "/scene", raw=(SCENES / "experiment2.yaml").read_bytes(),
                 headers={"Content-Type": "application/yaml"})
    scene = next(e for e in events if e[0] == "scene")
    assert "Clip" in {o["type"] for o in scene[1]["objects"]}   # the first change: the load
    service.json("POST", "/run", {"instruction": "pick the big clip"})
    run = next(e for e in events if e[0] == "run")
    assert run[1]["instruction"] == "pick the big clip" and run[1]["status"] == "done"
    sock.close()


def _events(stream):  # type: ignore[no-untyped-def]
    kind, data = None, None
    while True:
        line = stream.readline()
        if not line:
            return
        text = line.decode("utf-8").rstrip("\r\n")
        if text.startswith("event: "):
            kind = text[7:]
        elif text.startswith("data: "):
            data = json.loads(text[6:])
        elif text == "" and kind is not None:
            yield kind, data
            kind, data = None, None


def test_another_process_changing_the_memory_reaches_the_stream(service: Service) -> None:
    sock = socket.create_connection(("127.0.0.1", service.port), timeout=30)
    sock.sendall(b"GET /events HTTP/1.1\r\nHost: localhost\r\n\r\n")
    events = _events(sock.makefile("rb"))
    next(events)
    out = semmem("scene", "load", str(SCENES / "experiment2.yaml"), "--memory",
                 str(service.memory))
    assert out.returncode == 0, out.stderr
    scene = next(e for e in events if e[0] == "scene")
    assert any(o["type"] == "Clip" for o in scene[1]["objects"])
    sock.close()


def test_writes_from_another_sites_page_are_refused(service: Service) -> None:
    body = {"instruction": "pick the green nut"}
    status, _, data = service.request("POST", "/run", body,
                                      headers={"Origin": "http://evil.example"})
    assert status == 403 and json.loads(data)["error"] == "CrossOriginRefused"
    status, _, _ = service.request("POST", "/run", body,
                                   headers={"Sec-Fetch-Site": "cross-site"})
    assert status == 403
    status, _, _ = service.request("POST", "/run", body,
                                   headers={"Origin": f"http://127.0.0.1:{service.port}",
                                            "Host": f"127.0.0.1:{service.port}"})
    assert status == 200   # the service's own page
    status, _, data = service.request("GET", "/health", headers={"Host": "evil.example"})
    assert status == 421 and "127.0.0.1 or localhost" in json.loads(data)["message"]
    assert service.json("GET", "/scene")   # reads from anywhere on loopback stay possible


def test_another_address_needs_a_token(tmp_path: Path) -> None:
    refused = semmem("serve", "--host", "0.0.0.0", "--port", "0", "--memory",
                     str(tmp_path / "m.sqlite3"))
    assert refused.returncode == 2 and "needs a token" in refused.stderr
    assert not (tmp_path / "m.sqlite3").exists()   # refused before the memory was opened
    token = "t" * 24
    srv = start_service(tmp_path, "--token", token)
    try:
        status, _, data = srv.request("GET", "/health")
        assert status == 401 and json.loads(data)["error"] == "TokenRequired"
        assert srv.json("GET", "/health", headers={"Authorization": f"Bearer {token}"})
        ok = semmem("parse", "pick the nut", env={"SEMMEM_SERVER": srv.url,
                                                  "SEMMEM_TOKEN": token})
        assert ok.returncode == 0, ok.stderr
        status, _, _ = srv.request("GET", "/health", headers={"Authorization": "Bearer x"})
        assert status == 401
    finally:
        srv.stop()


def test_garbage_on_the_socket_does_not_stop_the_service(service: Service) -> None:
    for junk in (b"\x00\xff" * 2000, b"GET / HTTP/9.9\r\n\r\n", b"POST /run HTTP/1.1\r\n"
                 b"Host: 127.0.0.1\r\nContent-Length: 99999999999\r\n\r\n{",
                 b"GARBAGE\r\n\r\n"):
        with socket.create_connection(("127.0.0.1", service.port), timeout=10) as sock:
            sock.sendall(junk)
            sock.settimeout(5)
            with contextlib.suppress(TimeoutError, ConnectionResetError):
                sock.recv(1000)
    status, _, _ = service.request("POST", "/run", raw=b"{not json",
                                      headers={"Content-Type": "application/json"})
    assert status == 400
    assert service.json("GET", "/health")["status"] == "ok"


def test_a_client_that_goes_away_mid_run_loses_nothing(service: Service) -> None:
    body = json.dumps({"instruction": "pick the green nut"}).encode()
    with socket.create_connection(("127.0.0.1", service.port), timeout=10) as sock:
        sock.sendall(b"POST /run HTTP/1.1\r\nHost: 127.0.0.1\r\nContent-Type: "
                     b"application/json\r\nContent-Length: " + str(len(body)).encode()
                     + b"\r\n\r\n" + body)
    # closed at once: the run goes on to its end and is kept
    episodes = _wait_for(lambda: service.json("GET", "/history")["episodes"])
    assert [(e["instruction"], e["status"]) for e in episodes] == [
        ("pick the green nut", "done")]


def test_sigterm_ends_the_service_cleanly_and_the_memory_opens_after(service: Service,
                                                                     tmp_path: Path) -> None:
    service.json("POST", "/run", {"instruction": "pick the green nut"})
    sock = socket.create_connection(("127.0.0.1", service.port), timeout=30)
    sock.sendall(b"GET /events HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n")   # a stream held open
    started = time.monotonic()
    assert service.stop(signal.SIGTERM) == 0
    assert time.monotonic() - started < 15
    sock.close()
    out = semmem("history", "--json", "--memory", str(service.memory))
    assert out.returncode == 0
    assert [e["instruction"] for e in json.loads(out.stdout)["episodes"]] == [
        "pick the green nut"]


def test_the_openapi_description_names_every_route(service: Service) -> None:
    spec = service.json("GET", "/openapi.json")
    assert {"/run", "/parse", "/scene", "/history", "/export", "/forget", "/questions",
            "/questions/{question_id}", "/events", "/health"} <= set(spec["paths"])
    assert spec["info"]["title"] == "semmem"
    status, _, _ = service.request("GET", "/docs")   # no page that loads scripts from a CDN
    assert status == 404


@pytest.mark.parametrize("accept", ["text/plain"])
def test_text_answers_are_the_commands_text(service: Service, accept: str) -> None:
    status, headers, data = service.request("POST", "/run", {"instruction": "pick the green nut"},
                                            headers={"Accept": accept})
    assert status == 200 and headers["content-type"].startswith("text/plain")
    assert data.decode().splitlines()[0] == "pick the green nut: done"
