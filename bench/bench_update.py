"""Benchmark: scene updates at camera rate - the cost follows the change, not the scene.

For scenes of 100, 1,000, 10,000 and 100,000 objects (``--sizes``), on the embedded store and
on the server (the remote store on Oxigraph's server on loopback, started as
``bench/bench_store.py`` starts it, with its default result cache), prints

- ``build s``: the scene written (``plan_scene_load`` + ``apply_scene_change``, no SHACL; on
  the server in requests of ``--chunk`` objects);
- ``frame s``: the same scene perceived once more through ``load_scene`` (SHACL, identity
  matching against every individual: what a first camera frame costs);
- ``upd k ms``: the median time of ``load_scene`` for a frame that repeats the scene with k
  of its objects moved by 1 cm (k = 1, 10, 100; ``--repeats`` frames each), every record of
  the frame a new object, as perception makes them; ``cpu 10 ms``: the processor time of this
  process in it for k = 10 (what the work costs, whatever else runs on the machine; the
  wall time adds the disk's fsync and, on the server, the server's work);
- ``1st plan ms``: parse + ground of an instruction right after each update (median), and
  the warm median and p95 of the instructions of ``bench_store.py`` on the updated scene;
- the fitted growth exponents of the update time: in the scene's size (k = 10) and in the
  number of objects changed (at the largest size), by least squares on the logarithms.

Run: ``.venv/bin/python bench/bench_update.py`` (``--sizes 100,1000,10000`` to leave out the
largest scene; ``--stores embedded`` for one store; ``--quick`` for a short run).
"""

from __future__ import annotations

import argparse
import math
import os
import statistics
import sys
import tempfile
import time
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

from bench.bench_store import INSTRUCTIONS, build_scene, open_store, scene_spec  # noqa: E402
from semmem.grounding.planner import PlanContext, ground  # noqa: E402
from semmem.language.parser import parse  # noqa: E402
from semmem.memory.files import packaged_shapes  # noqa: E402
from semmem.memory.scene_update import load_scene  # noqa: E402
from semmem.memory.store import KnowledgeStore  # noqa: E402
from semmem.memory.validation import Validator  # noqa: E402
from semmem.records import PerceivedObject, SceneSpec  # noqa: E402
from tests.remote.server import OxigraphServer, oxigraph_executable  # noqa: E402

CHANGES = (1, 10, 100)
STEP = 0.01  # metres each moved object moves per frame


@dataclass
class Row:
    """The figures of one store and scene size."""

    store: str
    objects: int
    build_s: float = math.nan
    frame_s: float = math.nan
    update_ms: dict[int, float] = field(default_factory=dict)
    update_cpu_ms: dict[int, float] = field(default_factory=dict)
    first_plan_ms: float = math.nan
    warm_median_ms: float = math.nan
    warm_p95_ms: float = math.nan


def anew(record: PerceivedObject) -> PerceivedObject:
    """An equal record made anew, its vectors new tuples (as perception makes every frame)."""
    return replace(record, position=(*record.position,), orientation=(*record.orientation,),
                   dimensions=None if record.dimensions is None else (*record.dimensions,))


def moved_frame(frame: SceneSpec, count: int, rng: np.random.Generator) -> SceneSpec:
    """The frame again, every record a new object, ``count`` of them moved by ``STEP``."""
    records = [anew(r) for r in frame.objects]
    for index in rng.choice(len(records), size=min(count, len(records)), replace=False):
        r = records[index]
        angle = float(rng.uniform(0.0, 2 * math.pi))
        x, y, z = r.position
        records[index] = replace(r, position=(x + STEP * math.cos(angle),
                                              y + STEP * math.sin(angle), z))
    return replace(frame, objects=tuple(records))


def plan_ms(store: KnowledgeStore, text: str) -> float:
    started = time.perf_counter()
    ground(parse(text, store.lexicon()), store, PlanContext())
    return (time.perf_counter() - started) * 1000


def measure(store: KnowledgeStore, n: int, args: argparse.Namespace, row: Row,
            validator: Validator) -> None:
    """Fill ``row`` for a store holding the scene of ``n`` objects."""
    rng = np.random.default_rng(n)
    frame = scene_spec(n, n)
    started = time.perf_counter()
    load_scene(store, frame, validator)
    row.frame_s = time.perf_counter() - started
    firsts = []
    for k in CHANGES:
        if k > n:
            continue
        times, cpu = [], []
        for i in range(args.repeats):
            frame = moved_frame(frame, k, rng)
            started, used = time.perf_counter(), time.process_time()
            change = load_scene(store, frame, validator)
            times.append((time.perf_counter() - started) * 1000)
            cpu.append((time.process_time() - used) * 1000)
            assert not change.add and not change.remove, "a moved object lost its name"
            firsts.append(plan_ms(store, INSTRUCTIONS[(len(firsts) + i) % len(INSTRUCTIONS)]))
        row.update_ms[k] = statistics.median(times)
        row.update_cpu_ms[k] = statistics.median(cpu)
    warm = [plan_ms(store, text) for _ in range(args.plan_repeats) for text in INSTRUCTIONS]
    row.first_plan_ms = statistics.median(firsts)
    row.warm_median_ms = statistics.median(warm)
    row.warm_p95_ms = float(np.percentile(warm, 95))


def slope(xs: list[float], ys: list[float]) -> float:
    """Least-squares slope of log(y) on log(x)."""
    lx, ly = np.log(xs), np.log(ys)
    return float(np.polyfit(lx, ly, 1)[0]) if len(xs) > 1 else math.nan


def print_table(rows: list[Row]) -> None:
    print()
    print("scene updates (load_scene of a repeated frame, k objects moved by 1 cm) and plans "
          "after them")
    print(f"{'store':<9} {'objects':>8} {'build s':>8} {'frame s':>8} "
          + " ".join(f"{f'upd {k} ms':>10}" for k in CHANGES) + f" {'cpu 10 ms':>9}"
          + f" {'1st plan ms':>12} {'warm med ms':>12} {'warm p95 ms':>12}")
    for r in rows:
        updates = " ".join(f"{r.update_ms.get(k, math.nan):>10.1f}" for k in CHANGES)
        print(f"{r.store:<9} {r.objects:>8} {r.build_s:>8.1f} {r.frame_s:>8.2f} {updates} "
              f"{r.update_cpu_ms.get(10, math.nan):>9.1f} "
              f"{r.first_plan_ms:>12.2f} {r.warm_median_ms:>12.2f} {r.warm_p95_ms:>12.2f}")
    print()
    for store in dict.fromkeys(r.store for r in rows):
        mine = [r for r in rows if r.store == store and 10 in r.update_ms]
        if len(mine) > 1:
            a = slope([r.objects for r in mine], [r.update_ms[10] for r in mine])
            print(f"{store}: update of 10 objects ~ objects^{a:.2f} "
                  f"({mine[0].objects:,} to {mine[-1].objects:,} objects)")
        largest = max((r for r in rows if r.store == store), key=lambda r: r.objects)
        ks = sorted(largest.update_ms)
        if len(ks) > 1:
            b = slope([float(k) for k in ks], [largest.update_ms[k] for k in ks])
            print(f"{store}: update at {largest.objects:,} objects ~ changes^{b:.2f} "
                  f"({ks[0]} to {ks[-1]} objects moved)")
    by = {(r.store, r.objects): r for r in rows}
    emb = by.get(("embedded", 10000))
    if emb is not None and 10 in emb.update_ms:
        print(f"10 of 10,000 moved, embedded: update {emb.update_ms[10]:.1f} ms (target <= 30); "
              f"first plan after it {emb.first_plan_ms / emb.warm_median_ms:.2f} x the warm "
              "median (target <= 3)")
        srv = by.get(("server", 10000))
        if srv is not None and 10 in srv.update_ms:
            print(f"10 of 10,000 moved, server / embedded update: "
                  f"{srv.update_ms[10] / emb.update_ms[10]:.2f} (target <= 3)")
    for n, target in ((10000, 10.0), (100000, 100.0)):
        r = by.get(("embedded", n))
        if r is not None:
            print(f"warm plan p95 at {n:,} objects, embedded: {r.warm_p95_ms:.1f} ms "
                  f"(target <= {target:g})")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--sizes", default="100,1000,10000,100000")
    parser.add_argument("--stores", default="embedded,server")
    parser.add_argument("--repeats", type=int, default=7, help="frames per number of changes")
    parser.add_argument("--plan-repeats", type=int, default=5,
                        help="rounds of the instructions for the warm figures")
    parser.add_argument("--chunk", type=int, default=2000)
    parser.add_argument("--quick", action="store_true")
    args = parser.parse_args()
    if args.quick:
        args.sizes, args.repeats, args.plan_repeats = "100,1000", 3, 2
    sizes = [int(s) for s in args.sizes.split(",")]
    stores = args.stores.split(",")
    validator = Validator(packaged_shapes())
    rows: list[Row] = []
    with tempfile.TemporaryDirectory() as folder:
        server = None
        if "server" in stores:
            executable = oxigraph_executable()
            if executable is None:
                sys.exit("the Oxigraph server is not installed: pip install -e '.[server]'")
            server = OxigraphServer(executable, location=Path(folder) / "oxigraph")
        try:
            for n in sizes:
                for kind in stores:
                    where = (str(Path(folder) / f"mem-{n}.sqlite3") if kind == "embedded"
                             else server.query_url if server else "")
                    store = open_store(kind if kind == "embedded" else "server+cache", where,
                                       f"update{n}")
                    row = Row(kind, n)
                    row.build_s = build_scene(store, n, n, n if kind == "embedded"
                                              else args.chunk)
                    measure(store, n, args, row, validator)
                    store.close()
                    rows.append(row)
                    print(f"{kind} {n}: update {row.update_ms} ms, first plan "
                          f"{row.first_plan_ms:.2f} ms, warm p95 {row.warm_p95_ms:.2f} ms",
                          flush=True)
        finally:
            if server is not None:
                server.stop()
    print_table(rows)
    if hasattr(os, "getloadavg"):
        print("load average of the machine (1, 5, 15 min) at the end: "
              + " ".join(f"{v:.2f}" for v in os.getloadavg()))


if __name__ == "__main__":
    main()
