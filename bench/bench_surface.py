"""Benchmark: what a user meets, beside the planner inside it (issue 23).

Prints one table, every ratio measured side by side in this one run (the two things timed
alternately, so that the machine's load falls on both alike):

- the planner (parse + ground of "pick the green nut", in this process) against a warm
  ``semmem.Memory.run(..., simulate=False)`` on the same open memory, at 10, 1,000 and 10,000
  scene objects (one green nut among them);
- ``semmem serve`` on loopback: a run request (``POST /run``, one kept-alive connection) at 10
  and 1,000 objects, and 4 clients at once x N requests each, checked against the results of
  the same requests one after another;
- cold commands (a new process each, as a user types them; bytecode caches written by a first
  run) against ``python -c "import rdflib"``: ``semmem parse``, ``semmem run --no-sim``, and
  ``semmem run --no-sim --server URL``;
- a learning step (a new type answered in dialogue, through ``Memory.learn``) and a
  ``forget``, each against ``python -c "import rdflib"``.

Run: ``.venv/bin/python bench/bench_surface.py`` (``--quick``: fewer repetitions). The load
average of the machine is printed with the table.
"""

from __future__ import annotations

import argparse
import http.client
import json
import os
import socket
import statistics
import subprocess
import sys
import tempfile
import threading
import time
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "bench"))

from bench_plan import KNOWN, scene  # noqa: E402

INSTRUCTION = "pick the green nut"


@dataclass
class Row:
    surface: str
    n: int
    median_ms: float
    p95_ms: float
    reference: str = ""
    ratio: float | None = None
    target: str = ""

    @property
    def met(self) -> str:
        """"yes"/"NO" against the target ("ratio <= 3x", "median <= 5 ms"), "" without one."""
        if not self.target:
            return ""
        what, _, limit = self.target.split()[:3]
        value = self.ratio if what == "ratio" else self.median_ms
        return "yes" if value is not None and value <= float(limit.rstrip("x")) else "NO"


def _ms(values: list[float]) -> tuple[float, float]:
    ordered = sorted(values)
    return (statistics.median(ordered) * 1e3,
            ordered[min(len(ordered) - 1, int(0.95 * len(ordered)))] * 1e3)


def one_green_nut(n: int, seed: int = 1):  # type: ignore[no-untyped-def]
    """``n`` objects of bench_plan's random scene, exactly one of them a green nut."""
    spec = scene(n, KNOWN, np.random.default_rng(seed))
    objects = [replace(o, color="red") if o.type == "Nut" and o.color == "green" else o
               for o in spec.objects]
    objects[-1] = replace(objects[-1], type="Nut", color="green")
    return replace(spec, objects=tuple(objects))


# ---------------------------------------------------------------------- in process
def api_against_planner(folder: Path, n: int, repeats: int) -> list[Row]:
    import semmem
    from semmem.grounding.planner import PlanContext, ground
    from semmem.language.parser import parse

    memory = semmem.Memory.open(folder / f"api-{n}.sqlite3")
    try:
        memory.load_scene(one_green_nut(n))
        store = memory.store
        first = memory.run(INSTRUCTION, simulate=False)
        assert first.status == "done", first.message or first.question
        planner: list[float] = []
        api: list[float] = []
        for _ in range(repeats):
            started = time.perf_counter()
            grounding = ground(parse(INSTRUCTION, store.lexicon()), store,
                               PlanContext(last_referents=store.last_referents()))
            planner.append(time.perf_counter() - started)
            started = time.perf_counter()
            result = memory.run(INSTRUCTION, simulate=False)
            api.append(time.perf_counter() - started)
            assert grounding.complete and result.status == "done"
    finally:
        memory.close()
    p_med, p_95 = _ms(planner)
    a_med, a_95 = _ms(api)
    return [Row(f"planner: parse + ground, {n:,} objects", repeats, p_med, p_95),
            Row(f"Memory.run(simulate=False), {n:,} objects", repeats, a_med, a_95,
                "planner", a_med / p_med, "ratio <= 3x")]


# ---------------------------------------------------------------------- the service
class Service:
    def __init__(self, folder: Path, memory: Path) -> None:
        url_file = folder / f"{memory.stem}.url"
        self.log = open(folder / f"{memory.stem}.log", "wb")  # noqa: SIM115
        self.process = subprocess.Popen(
            [sys.executable, "-m", "semmem", "serve", "--memory", str(memory), "--port", "0",
             "--url-file", str(url_file)], stdout=self.log, stderr=subprocess.STDOUT, cwd=ROOT,
            env=_env())
        deadline = time.monotonic() + 120
        while not url_file.exists():
            if self.process.poll() is not None or time.monotonic() > deadline:
                raise SystemExit("semmem serve did not start")
            time.sleep(0.05)
        self.url = url_file.read_text().strip()
        self.port = int(self.url.rsplit(":", 1)[1])

    def connection(self) -> http.client.HTTPConnection:
        c = http.client.HTTPConnection("127.0.0.1", self.port, timeout=120)
        c.connect()
        assert c.sock is not None
        c.sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        return c

    def stop(self) -> None:
        self.process.terminate()
        self.process.wait(timeout=60)
        self.log.close()


def post(c: http.client.HTTPConnection, path: str, body: object) -> tuple[int, dict]:
    c.request("POST", path, json.dumps(body), {"Content-Type": "application/json"})
    response = c.getresponse()
    data = response.read()
    return response.status, json.loads(data)


def service_rows(folder: Path, n: int, repeats: int) -> tuple[list[Row], Service]:
    import semmem

    memory = folder / f"service-{n}.sqlite3"
    with semmem.Memory.open(memory) as m:
        m.load_scene(one_green_nut(n))
    service = Service(folder, memory)
    c = service.connection()
    post(c, "/run", {"instruction": INSTRUCTION})
    times = []
    for _ in range(repeats):
        started = time.perf_counter()
        status, result = post(c, "/run", {"instruction": INSTRUCTION})
        times.append(time.perf_counter() - started)
        assert status == 200 and result["status"] == "done"
    c.close()
    med, p95 = _ms(times)
    return [Row(f"service POST /run, {n:,} objects", repeats, med, p95,
                target="median <= 5 ms" if n == 1000 else "")], service


def concurrent_rows(service: Service, clients: int, each: int) -> list[Row]:
    texts = ["pick the green nut", "pick the biggest bolt", "pick the blue screw",
             "pick the sprocket", "pick the nut that is not red"]
    c = service.connection()
    alone = {t: _outcome(post(c, "/run", {"instruction": t})[1]) for t in texts}
    c.close()
    errors: list[str] = []
    mismatches: list[str] = []
    times: list[float] = []
    lock = threading.Lock()

    def client(k: int) -> None:
        conn = service.connection()
        for i in range(each):
            text = texts[(k + i) % len(texts)]
            started = time.perf_counter()
            try:
                status, result = post(conn, "/run", {"instruction": text})
            except Exception as exc:  # a failed request is what this counts
                with lock:
                    errors.append(f"{type(exc).__name__}: {exc}")
                conn = service.connection()
                continue
            spent = time.perf_counter() - started
            with lock:
                times.append(spent)
                if status != 200:
                    errors.append(f"HTTP {status}")
                elif _outcome(result) != alone[text]:
                    mismatches.append(text)
        conn.close()

    threads = [threading.Thread(target=client, args=(k,)) for k in range(clients)]
    started = time.perf_counter()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    wall = time.perf_counter() - started
    med, p95 = _ms(times or [0.0])
    return [Row(f"service, {clients} clients x {each} requests at once: {len(errors)} errors, "
                f"{len(mismatches)} results not as one alone ({wall:.1f} s)",
                clients * each, med, p95)]


def _outcome(result: dict) -> tuple:
    return (result["status"], tuple(s["target"] for s in result["steps"]), result["question"])


# ---------------------------------------------------------------------- cold commands
def _env() -> dict[str, str]:
    env = dict(os.environ)
    env.pop("PYTHONDONTWRITEBYTECODE", None)  # as on a user's machine: bytecode is cached
    return env


def timed(command: list[str]) -> float:
    started = time.perf_counter()
    done = subprocess.run(command, cwd=ROOT, env=_env(), capture_output=True)
    spent = time.perf_counter() - started
    if done.returncode not in (0, 1):
        raise SystemExit(f"{' '.join(command)} failed: {done.stderr.decode()[-500:]}")
    return spent


def cold_rows(folder: Path, repeats: int, server_url: str) -> list[Row]:
    memory = ["--memory", str(folder / "cold.sqlite3")]
    semmem = [sys.executable, "-m", "semmem"]
    commands = {
        "semmem parse (cold)": [*semmem, "parse", "pick the nut", *memory],
        "semmem run --no-sim (cold)": [*semmem, "run", "pick all the nuts", "--no-sim",
                                       *memory],
        "semmem run --no-sim --server URL (cold)": [*semmem, "run", "pick the green nut",
                                                    "--no-sim", "--server", server_url],
    }
    rdflib = [sys.executable, "-c", "import rdflib"]
    for command in [rdflib, *commands.values(), *commands.values()]:
        timed(command)  # bytecode written, the memory made, the caches filled
    times: dict[str, list[float]] = {name: [] for name in ["import rdflib", *commands]}
    for _ in range(repeats):
        times["import rdflib"].append(timed(rdflib))
        for name, command in commands.items():
            times[name].append(timed(command))
    base, base95 = _ms(times["import rdflib"])
    rows = [Row('python -c "import rdflib"', repeats, base, base95)]
    targets = {"semmem parse (cold)": "ratio <= 2x", "semmem run --no-sim (cold)": "ratio <= 3x"}
    for name in commands:
        med, p95 = _ms(times[name])
        rows.append(Row(name, repeats, med, p95, "import rdflib", med / base,
                        targets.get(name, "")))
    return rows


# ---------------------------------------------------------------------- learning
NAMES = ["sprocket", "gizmo", "widget", "doohickey", "gadget", "bracket", "spacer", "flange",
         "grommet", "shim", "ferrule", "bushing", "clevis", "sleeve", "collet", "dowel"]
COLOURS = ["orange", "red", "blue", "yellow", "white", "black", "green", "gray"]


def learning_rows(folder: Path, steps: int) -> list[Row]:
    import semmem
    from semmem.records import PerceivedObject, SceneSpec

    rdflib = [sys.executable, "-c", "import rdflib"]
    timed(rdflib)
    base: list[float] = []
    learned: list[float] = []
    forgot: list[float] = []
    with semmem.Memory.open(folder / "learning.sqlite3") as memory:
        memory.parse("pick the nut")  # the memory's JVM and vocabulary ready, as in a session
        names = NAMES[:steps]
        for i, name in enumerate(names):
            size = 0.03 + 0.01 * i
            memory.clear_scene()
            memory.load_scene(SceneSpec(objects=(PerceivedObject(
                position=(0.33, -0.12, size / 4), color=COLOURS[i % len(COLOURS)],
                shape="irregular", dimensions=(size, size * 0.7, size / 2)),), robot="YuMi"))
            base.append(timed(rdflib))
            started = time.perf_counter()
            facts = memory.learn("pick the new object", [f"{name} is a part", "none"])
            learned.append(time.perf_counter() - started)
            assert any(name.title() in f for f in facts), facts
        for name in reversed(names):
            base.append(timed(rdflib))
            started = time.perf_counter()
            memory.forget(name)
            forgot.append(time.perf_counter() - started)
    b_med, b_95 = _ms(base)
    l_med, l_95 = _ms(learned)
    f_med, f_95 = _ms(forgot)
    return [Row('python -c "import rdflib" (beside the steps)', len(base), b_med, b_95),
            Row("a learning step: Memory.learn (new type, answered in dialogue)", steps,
                l_med, l_95, "import rdflib", l_med / b_med, "ratio <= 1.5x"),
            Row("a forget: Memory.forget", steps, f_med, f_95, "import rdflib", f_med / b_med,
                "ratio <= 1.5x")]


# ---------------------------------------------------------------------- the table
def table(rows: list[Row]) -> str:
    head = ("surface", "n", "median ms", "p95 ms", "against", "ratio", "target", "met")
    body = [(r.surface, str(r.n), f"{r.median_ms:.2f}", f"{r.p95_ms:.2f}", r.reference,
             "" if r.ratio is None else f"{r.ratio:.2f}", r.target, r.met) for r in rows]
    widths = [max(len(x[i]) for x in [head, *body]) for i in range(len(head))]
    line = "| " + " | ".join(h.ljust(w) for h, w in zip(head, widths, strict=True)) + " |"
    rule = "| " + " | ".join("-" * w for w in widths) + " |"
    out = [line, rule]
    out += ["| " + " | ".join(c.ljust(w) for c, w in zip(x, widths, strict=True)) + " |"
            for x in body]
    return "\n".join(out)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--quick", action="store_true", help="fewer repetitions")
    args = parser.parse_args()
    repeats = 60 if args.quick else 300
    cold = 5 if args.quick else 15
    steps = 6 if args.quick else 12
    clients_each = 100 if args.quick else 500
    from semmem.noise import silence_warnings

    silence_warnings()
    rows: list[Row] = []
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        os.environ.setdefault("SEMMEM_HOME", str(folder / "home"))
        for n in (10, 1000, 10000):
            rows += api_against_planner(folder, n, repeats if n < 10000 else repeats // 3)
            _progress(f"Memory.run at {n} objects")
        small, service_10 = service_rows(folder, 10, repeats)
        service_10.stop()
        big, service = service_rows(folder, 1000, repeats)
        rows += small + big
        _progress("service requests")
        rows += concurrent_rows(service, 4, clients_each)
        _progress("4 clients at once")
        try:
            rows += cold_rows(folder, cold, service.url)
        finally:
            service.stop()
        _progress("cold commands")
        rows += learning_rows(folder, steps)
    print(table(rows))
    load = os.getloadavg()
    print(f"\nload average {load[0]:.2f} {load[1]:.2f} {load[2]:.2f}; {os.cpu_count()} cores; "
          f"commit {_commit()}")
    return 0 if all(r.met != "NO" for r in rows) else 1


def _progress(what: str) -> None:
    print(f"bench_surface: {what} measured", file=sys.stderr, flush=True)


def _commit() -> str:
    done = subprocess.run(["git", "rev-parse", "--short", "HEAD"], cwd=ROOT,
                          capture_output=True, text=True)
    return done.stdout.strip() or "?"


if __name__ == "__main__":
    sys.exit(main())
