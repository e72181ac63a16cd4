"""Benchmark: instruction-to-plan latency of the embedded store, scene loading, memory size.

Prints a table of
- instruction-to-plan latency (parse + grounding + action lookup; median and p95 over the
  instructions below, repeated) with 10, 100, 1,000 and 10,000 scene objects (20 types), and
  with 20, 200 and 2,000 types (1,000 objects);
- the time to add 100 validated objects (SHACL + add-object + one transaction);
- the size of the memory file.

Run: ``.venv/bin/python bench/bench_plan.py`` (``--quick`` for a short run).
The latency is measured in a warm session (as in ``semmem shell``): the scene snapshot and the
vocabulary are cached between instructions; the first instruction's time is reported apart.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import rdflib
from rdflib import OWL, RDF, RDFS, Literal

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from semmem.grounding.planner import PlanContext, ground
from semmem.language.parser import parse
from semmem.memory.embedded import EmbeddedStore
from semmem.memory.files import packaged_ontology, packaged_shapes
from semmem.memory.scene_update import load_scene, plan_scene_load
from semmem.memory.validation import Validator
from semmem.records import PerceivedObject, SceneSpec

BASE = rdflib.Namespace("https://w3id.org/semmem/base#")
KNOWN = ["Nut", "Screw", "Bolt", "Washer", "Clip"]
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
SKILLS = {"pick", "place", "replay"}


def ontology_with_types(n_types: int, folder: Path) -> Path:
    """base.owl plus synthetic part types, so that the ontology has ``n_types`` part types."""
    g = rdflib.Graph().parse(packaged_ontology())
    extra = max(0, n_types - len(KNOWN))
    for i in range(extra):
        cls = BASE[f"Part{i:04d}"]
        parent = BASE[KNOWN[i % len(KNOWN)]] if i % 3 == 0 else BASE.Part
        g.add((cls, RDF.type, OWL.Class))
        g.add((cls, RDFS.subClassOf, parent))
        g.add((cls, RDFS.label, Literal(f"part {i:04d}", lang="en")))
    path = folder / f"onto-{n_types}.owl"
    g.serialize(path, format="xml")
    return path


def scene(n_objects: int, types: list[str], rng: np.random.Generator) -> SceneSpec:
    records = []
    for i in range(n_objects):
        kind = types[i % len(types)] if i >= 1 else "Box"
        size = 0.12 if kind == "Box" else float(rng.uniform(0.01, 0.05))
        records.append(PerceivedObject(
            position=(float(rng.uniform(0.2, 0.7)), float(rng.uniform(-0.5, 0.5)), 0.005),
            type=kind, color=str(rng.choice(COLOURS)),
            dimensions=(size, size * 0.6, 0.01)))
    return SceneSpec(objects=tuple(records), origin="bench")


def measure(n_objects: int, n_types: int, folder: Path, repeats: int) -> dict[str, float]:
    rng = np.random.default_rng(n_objects * 7 + n_types)
    onto = ontology_with_types(n_types, folder)
    memory = folder / f"mem-{n_objects}-{n_types}.sqlite3"
    store = EmbeddedStore(memory, onto, skill_names=SKILLS)
    vocab = store.vocabulary()
    types = [*KNOWN, *[c for c in vocab.parents if c.startswith("Part0")]]
    change = plan_scene_load(scene(n_objects, types, rng), [], {}, {}, vocab)
    store.apply_scene_change(change)
    lexicon = store.lexicon()
    started = time.perf_counter()
    ground(parse(INSTRUCTIONS[0], lexicon), store, PlanContext())
    first = time.perf_counter() - started
    times = []
    for _ in range(repeats):
        for text in INSTRUCTIONS:
            t0 = time.perf_counter()
            frame = parse(text, store.lexicon())
            ground(frame, store, PlanContext())
            times.append(time.perf_counter() - t0)
    store.close()
    return {"objects": n_objects, "types": n_types, "first_ms": first * 1000,
            "median_ms": statistics.median(times) * 1000,
            "p95_ms": float(np.percentile(times, 95)) * 1000,
            "file_mb": memory.stat().st_size / 1e6}


def add_100(folder: Path, runs: int) -> tuple[float, float]:
    validator = Validator(packaged_shapes())
    times = []
    for run in range(runs):
        store = EmbeddedStore(folder / f"add-{run}.sqlite3", skill_names=SKILLS)
        rng = np.random.default_rng(run)
        spec = scene(100, KNOWN, rng)
        store.vocabulary()
        validator.check_records(spec.objects[:1], store.vocabulary())  # warm the shapes
        t0 = time.perf_counter()
        load_scene(store, spec, validator)
        times.append(time.perf_counter() - t0)
        store.close()
    return statistics.median(times) * 1000, max(times) * 1000


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--quick", action="store_true", help="fewer sizes and repeats")
    args = parser.parse_args()
    repeats = 3 if args.quick else 10
    sizes = [(10, 20), (100, 20), (1000, 20)] if args.quick else [
        (10, 20), (100, 20), (1000, 20), (10000, 20), (1000, 200), (1000, 2000)]
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        rows = [measure(n, t, folder, repeats) for n, t in sizes]
        add_median, add_max = add_100(folder, 3 if args.quick else 5)
    print("instruction-to-plan latency (parse + grounding + action lookup), embedded store")
    print(f"{'objects':>8} {'types':>6} {'first ms':>9} {'median ms':>10} {'p95 ms':>8} "
          f"{'file MB':>8}")
    for r in rows:
        print(f"{r['objects']:>8} {r['types']:>6} {r['first_ms']:>9.1f} {r['median_ms']:>10.2f} "
              f"{r['p95_ms']:>8.2f} {r['file_mb']:>8.2f}")
    print(f"add 100 validated objects (SHACL + add-object + commit): median {add_median:.0f} ms, "
          f"max {add_max:.0f} ms")
    print("targets: p95 <= 10 ms at 1,000 objects, <= 50 ms at 10,000; 100 objects <= 100 ms")


if __name__ == "__main__":
    main()
