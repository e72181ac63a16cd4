"""Benchmark: the embedded store against a SPARQL server (Oxigraph on loopback).

Prints a table of
- instruction-to-plan latency (parse + ``semmem.grounding.planner.ground``; median and p95 over
  the instructions below, repeated, in a warm session) with 1,000, 10,000 and 100,000 scene
  objects, on the embedded store and on the server (``server``: the remote store without its
  result cache, so every query runs on the server; ``server+cache``: with it, as a cell runs
  by default - repeated instructions on an unchanged scene are answered from the cache after
  one revision check per query), and the time it took to build each scene
  (``plan_scene_load`` + ``apply_scene_change``, no SHACL; on the server in requests of
  ``--chunk`` objects; the cached store reuses the server's scene);
- the throughput of 8 cells (8 processes, each its own cell of ``--cell-objects`` objects)
  issuing instructions at once for ``--duration`` seconds, on each store.

Run: ``.venv/bin/python bench/bench_store.py`` (``--quick`` for a short run;
``--sizes 1000,10000`` to leave out the largest scene; ``--embedded-max N`` to skip the
embedded store above N objects).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from dataclasses import replace
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from semmem.grounding.planner import PlanContext, ground  # noqa: E402
from semmem.language.parser import parse  # noqa: E402
from semmem.memory.embedded import EmbeddedStore  # noqa: E402
from semmem.memory.remote import RemoteStore  # noqa: E402
from semmem.memory.scene_update import plan_scene_load  # noqa: E402
from semmem.memory.store import KnowledgeStore  # noqa: E402
from semmem.records import PerceivedObject, SceneSpec  # noqa: E402
from tests.remote.server import OxigraphServer, oxigraph_executable  # noqa: E402

SKILLS = {"pick", "place", "replay"}
KINDS = ("embedded", "server", "server+cache")  # server: RemoteStore with cache_size=0
TYPES = ["Nut", "Screw", "Bolt", "Washer", "Clip"]
COLOURS = ["red", "green", "blue", "yellow", "orange", "gray", "black", "white"]
INSTRUCTIONS = [
    "YuMi, pick the green nut!",
    "pick the blue screw",
    "could you grab the big clip",
    "pick the yellow washer left of the box",
    "take the biggest bolt",
    "pick the nut that is not red",
    "YuMi, pick the green nut and put it in the box!",
]


def scene_spec(n_objects: int, seed: int) -> SceneSpec:
    """A seeded table of ``n_objects`` parts (one of them a box)."""
    rng = np.random.default_rng(seed)
    records = []
    for i in range(n_objects):
        kind = "Box" if i == 0 else TYPES[i % len(TYPES)]
        size = 0.12 if kind == "Box" else float(rng.uniform(0.01, 0.05))
        records.append(PerceivedObject(
            position=(float(rng.uniform(0.2, 0.7)), float(rng.uniform(-0.5, 0.5)), 0.005),
            type=kind, color=str(rng.choice(COLOURS)), dimensions=(size, size * 0.6, 0.01)))
    return SceneSpec(objects=tuple(records), robot="YuMi", origin="bench")


def build_scene(store: KnowledgeStore, n_objects: int, seed: int, chunk: int) -> float:
    """Fill the store's scene; returns the seconds it took."""
    started = time.perf_counter()
    change = plan_scene_load(scene_spec(n_objects, seed), [], {}, {}, store.vocabulary())
    parts = [change.add[i:i + chunk] for i in range(0, len(change.add), chunk)] or [()]
    for index, adds in enumerate(parts):
        last = index == len(parts) - 1
        store.apply_scene_change(replace(
            change, add=tuple(adds), counters=change.counters if last else {},
            robots=change.robots if index == 0 else {}))
    return time.perf_counter() - started


def latency(store: KnowledgeStore, repeats: int) -> dict[str, float]:
    """Parse + ground every instruction ``repeats`` times in a warm session."""
    context = PlanContext()
    started = time.perf_counter()
    ground(parse(INSTRUCTIONS[0], store.lexicon()), store, context)
    first = time.perf_counter() - started
    times = []
    for _ in range(repeats):
        for text in INSTRUCTIONS:
            t0 = time.perf_counter()
            ground(parse(text, store.lexicon()), store, PlanContext())
            times.append(time.perf_counter() - t0)
    return {"first_ms": first * 1000, "median_ms": statistics.median(times) * 1000,
            "p95_ms": float(np.percentile(times, 95)) * 1000}


def open_store(kind: str, where: str, cell: str) -> KnowledgeStore:
    """``embedded``, ``server`` (no result cache) or ``server+cache``."""
    if kind == "embedded":
        return EmbeddedStore(Path(where), cell=cell, skill_names=SKILLS)
    return RemoteStore(where, cell=cell, skill_names=SKILLS,
                       cache_size=256 if kind == "server+cache" else 0)


# ---------------------------------------------------------------------- 8 cells at once
def worker(kind: str, where: str, cell: str, start_at: float, duration: float) -> None:
    """One cell process: wait for the common start, then plan instructions until the end."""
    store = open_store(kind, where, cell)
    store.lexicon()
    while time.time() < start_at:
        time.sleep(0.001)
    times, i = [], 0
    while time.time() < start_at + duration:
        t0 = time.perf_counter()
        ground(parse(INSTRUCTIONS[i % len(INSTRUCTIONS)], store.lexicon()), store, PlanContext())
        times.append(time.perf_counter() - t0)
        i += 1
    store.close()
    print(json.dumps({"count": len(times), "median_ms": statistics.median(times) * 1000}))


def throughput(kind: str, where: str, cells: int, objects: int, duration: float,
               chunk: int) -> dict[str, float]:
    for c in range(cells):
        store = open_store(kind, where, f"fleet{c}")
        if not store.scene_objects():
            build_scene(store, objects, 1000 + c, chunk)
        store.close()
    start_at = time.time() + 3.0 + 0.5 * cells  # time for every process to start and warm up
    env = dict(os.environ, PYTHONPATH=str(ROOT))
    procs = [subprocess.Popen(
        [sys.executable, __file__, "--worker", kind, where, f"fleet{c}", str(start_at),
         str(duration)], stdout=subprocess.PIPE, text=True, env=env) for c in range(cells)]
    results = [json.loads(p.communicate()[0].strip().splitlines()[-1]) for p in procs]
    total = sum(r["count"] for r in results)
    return {"instructions_per_s": total / duration,
            "median_ms": statistics.median(r["median_ms"] for r in results)}


# ---------------------------------------------------------------------- main
def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--sizes", default="1000,10000,100000")
    parser.add_argument("--embedded-max", type=int, default=100000)
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--chunk", type=int, default=2000)
    parser.add_argument("--cells", type=int, default=8)
    parser.add_argument("--cell-objects", type=int, default=1000)
    parser.add_argument("--duration", type=float, default=10.0)
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--no-fleet", action="store_true", help="leave out the 8-cell run")
    parser.add_argument("--worker", nargs=5, help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.worker:
        kind, where, cell, start_at, duration = args.worker
        worker(kind, where, cell, float(start_at), float(duration))
        return
    if args.quick:
        args.sizes, args.repeats, args.duration, args.cell_objects = "1000", 2, 3.0, 200
    executable = oxigraph_executable()
    if executable is None:
        sys.exit("the Oxigraph server is not installed: pip install -e '.[server]'")
    sizes = [int(s) for s in args.sizes.split(",")]
    rows: list[dict[str, Any]] = []
    with tempfile.TemporaryDirectory() as folder:
        server = OxigraphServer(executable, location=Path(folder) / "oxigraph")
        try:
            for n in sizes:
                for kind in KINDS:
                    if kind == "embedded" and n > args.embedded_max:
                        rows.append({"store": kind, "objects": n, "note": "skipped"})
                        continue
                    where = (str(Path(folder) / f"mem-{n}.sqlite3") if kind == "embedded"
                             else server.query_url)
                    store = open_store(kind, where, f"bench{n}")
                    build_s = (build_scene(store, n, n, args.chunk if kind != "embedded" else n)
                               if not store.scene_objects() else float("nan"))
                    row = {"store": kind, "objects": n, "build_s": build_s,
                           **latency(store, args.repeats)}
                    store.close()
                    rows.append(row)
                    print(_row(row), flush=True)
            fleet = []
            for kind in () if args.no_fleet else KINDS:
                where = (str(Path(folder) / "fleet.sqlite3") if kind == "embedded"
                         else server.query_url)
                fleet.append({"store": kind, **throughput(kind, where, args.cells,
                                                          args.cell_objects, args.duration,
                                                          args.chunk)})
        finally:
            server.stop()
    print()
    print("instruction-to-plan latency (parse + ground), warm session")
    print(f"{'store':<13} {'objects':>8} {'build s':>8} {'first ms':>9} {'median ms':>10} "
          f"{'p95 ms':>8}")
    for row in rows:
        print(_row(row))
    by = {(r["store"], r["objects"]): r for r in rows if "p95_ms" in r}
    for n in sizes:
        for kind in KINDS[1:]:
            if ("embedded", n) in by and (kind, n) in by:
                ratio = by[(kind, n)]["p95_ms"] / by[("embedded", n)]["p95_ms"]
                print(f"p95 {kind} / embedded at {n} objects: {ratio:.2f}")
    print()
    print(f"{args.cells} cells at once ({args.cell_objects} objects each, {args.duration:g} s)")
    print(f"{'store':<13} {'instr/s':>8} {'median ms':>10}")
    for row in fleet:
        print(f"{row['store']:<13} {row['instructions_per_s']:>8.1f} {row['median_ms']:>10.1f}")


def _row(row: dict[str, Any]) -> str:
    if "note" in row:
        return f"{row['store']:<13} {row['objects']:>8} {row['note']:>8}"
    return (f"{row['store']:<13} {row['objects']:>8} {row['build_s']:>8.1f} "
            f"{row['first_ms']:>9.1f} {row['median_ms']:>10.1f} {row['p95_ms']:>8.1f}")


if __name__ == "__main__":
    main()
