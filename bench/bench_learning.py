"""What a learning step costs: HermiT in a Java process of its own per step, against one HermiT
JVM kept running for the memory (semmem.reasoner.server), side by side in one run.

    .venv/bin/python bench/bench_learning.py            # 20 demonstrations taught in a row
    .venv/bin/python bench/bench_learning.py --steps 80

Each step is ``semmem teach``'s: a demonstration of a new task for Nut, validated by the
shapes, checked by HermiT (the prior plus the new task and action), applied and saved to the
ontology file; the next step's vocabulary classifies the new prior (HermiT again). The
classification cache is empty for every run (each step's prior is new anyway), the two ways
alternate step by step on two memories, so load on the machine falls on both alike.
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

DEMONSTRATION = json.dumps({
    "format": "semmem-demonstration", "version": 1, "object_type": "Nut",
    "steps": [{"pose": [0.4, 0.0, 0.12, 0.0], "width": 0.03, "force": 10.0},
              {"pose": [0.4, 0.05, 0.08, 0.5], "width": 0.0, "force": 12.0}]})


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--steps", type=int, default=20, help="demonstrations taught per way")
    args = parser.parse_args()

    from semmem.learning.learner import Learner
    from semmem.learning.teaching import Lesson, lesson_learning
    from semmem.memory.embedded import EmbeddedStore
    from semmem.memory.files import packaged_shapes
    from semmem.memory.validation import Validator
    from semmem.noise import silence_warnings
    from semmem.reasoner.server import HermitServer

    silence_warnings()
    validator = Validator(packaged_shapes())
    with tempfile.TemporaryDirectory() as tmp:
        os.environ["SEMMEM_REASONER_CACHE"] = str(Path(tmp) / "cache")
        ways = {"a Java process per check": HermitServer(class_dir=Path(tmp)),  # no class
                "one JVM for the memory": HermitServer()}
        stores = {name: EmbeddedStore(Path(tmp) / f"{i}.sqlite3", hermit=server,
                                      skill_names={"pick", "place", "replay"})
                  for i, (name, server) in enumerate(ways.items())}
        times: dict[str, list[float]] = {name: [] for name in ways}
        for step in range(args.steps):
            for name, store in stores.items():
                started = time.perf_counter()
                learning = lesson_learning(store, Lesson(
                    object_type="Nut", task=_verb(step), demonstration=DEMONSTRATION))
                Learner(store, validator).commit(learning, source="teach")
                store.vocabulary()  # the new prior classified, as the next command would
                times[name].append(time.perf_counter() - started)
        for store in stores.values():
            store.close()
        started_jvms = {name: server.started for name, server in ways.items()}
        for server in ways.values():
            server.close()

    rows = [("HermiT", "steps", "JVMs started", "median s", "mean s", "first s", "last s")]
    for name, t in times.items():
        rows.append((name, str(len(t)), str(started_jvms[name]),
                     f"{statistics.median(t):.3f}", f"{statistics.fmean(t):.3f}",
                     f"{t[0]:.3f}", f"{t[-1]:.3f}"))
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    for n, row in enumerate(rows):
        print("| " + " | ".join(c.ljust(w) for c, w in zip(row, widths, strict=True)) + " |")
        if n == 0:
            print("| " + " | ".join("-" * w for w in widths) + " |")
    a, b = (statistics.median(t) for t in times.values())
    print(f"\none JVM: a learning step in {b / a:.2f} of the time (medians, side by side); "
          f"load average {os.getloadavg()[0]:.1f}")
    return 0


def _verb(step: int) -> str:
    """A new task name per step (a task is one lowercase word): nudgea, nudgeb, …"""
    letters = ""
    while True:
        step, digit = divmod(step, 26)
        letters = chr(ord("a") + digit) + letters
        if step == 0:
            return "nudge" + letters


if __name__ == "__main__":
    raise SystemExit(main())
