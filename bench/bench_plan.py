"""Benchmark: instruction-to-plan latency of the embedded store, scene loading, memory size.

Prints a table of
- instruction-to-plan latency (parse + grounding + action lookup; median and p95 over the
  instructions below, repeated) with 10, 100, 1,000 and 10,000 scene objects (20 types), and
  with 20, 200 and 2,000 types (1,000 objects);
- the time to add 100 validated objects (SHACL + add-object + one transaction);
- the size of the memory file.

``--defined N`` adds N defined classes to the ontology (``Fastener ≡ Screw ⊔ Bolt``,
``WarningPart ≡ Part ⊓ (hasColor value red)`` and others of union, intersection, hasValue,
someValuesFrom and min cardinality; one in five on a transitive property, ``hasTone``, with
``hasColor ⊑ hasTone`` and the colours' tones asserted in the prior, or on the inverse of its
inverse, ``toneOf``), classified by HermiT and realised on the scene, and three instructions
that refer to them.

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
from rdflib import OWL, RDF, RDFS, XSD, BNode, Literal
from rdflib.collection import Collection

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


DEFINED_INSTRUCTIONS = ["pick the biggest fastener", "pick the smallest hazard",
                        "pick the biggest flare"]
TONES = {"red": "warm", "orange": "warm", "yellow": "warm", "blue": "cool", "green": "cool"}


def _list(g: rdflib.Graph, items: list[object]) -> BNode:
    head = BNode()
    Collection(g, head, items)  # type: ignore[arg-type]
    return head


def _restriction(g: rdflib.Graph, prop: str, **kind: object) -> BNode:
    node = BNode()
    g.add((node, RDF.type, OWL.Restriction))
    g.add((node, OWL.onProperty, BASE[prop]))
    for key, value in kind.items():
        g.add((node, OWL[key], value))  # type: ignore[arg-type]
    return node


def add_tones(g: rdflib.Graph) -> None:
    """A transitive ``hasTone`` (``hasColor ⊑ hasTone``), its inverse ``toneOf``, and tones
    for the colours: ``red hasTone warm``, ``warm hasTone vivid`` …"""
    g.add((BASE.Tone, RDF.type, OWL.Class))
    g.add((BASE.hasTone, RDF.type, OWL.ObjectProperty))
    g.add((BASE.hasTone, RDF.type, OWL.TransitiveProperty))
    g.add((BASE.toneOf, RDF.type, OWL.ObjectProperty))
    g.add((BASE.toneOf, OWL.inverseOf, BASE.hasTone))
    g.add((BASE.hasColor, RDFS.subPropertyOf, BASE.hasTone))
    for tone in ("warm", "cool", "vivid", "calm"):
        g.add((BASE[tone], RDF.type, OWL.NamedIndividual))
        g.add((BASE[tone], RDF.type, BASE.Tone))
    for colour, tone in TONES.items():
        g.add((BASE[colour], BASE.hasTone, BASE[tone]))
    g.add((BASE.warm, BASE.hasTone, BASE.vivid))
    g.add((BASE.calm, BASE.toneOf, BASE.cool))


def _inverse_of(g: rdflib.Graph, prop: str) -> BNode:
    node = BNode()
    g.add((node, OWL.inverseOf, BASE[prop]))
    return node


def add_defined_classes(g: rdflib.Graph, n: int) -> None:
    """``n`` defined classes (equivalentClass to union, intersection, hasValue,
    someValuesFrom of a nominal, min cardinality on the has-properties, hasValue on a
    transitive property or an inverse expression)."""
    if n > 4:
        add_tones(g)
    for i in range(n):
        if i == 0:
            name, label = "Fastener", "fastener"
        elif i == 1:
            name, label = "WarningPart", "hazard"
        elif i == 4:
            name, label = "VividPart", "flare"
        else:
            name, label = f"Defined{i:02d}", f"defined kind {i:02d}"
        colour = BASE[COLOURS[i % len(COLOURS)]]
        kind = i % 4
        expr = BNode()
        g.add((expr, RDF.type, OWL.Class))
        if i % 5 == 4:  # on the transitive hasTone, or the inverse of toneOf
            tone = BASE.vivid if i % 10 == 4 else BASE.calm
            restriction = _restriction(g, "hasTone", hasValue=tone)
            if i % 10 == 9:
                g.set((restriction, OWL.onProperty, _inverse_of(g, "toneOf")))
            g.add((expr, OWL.intersectionOf, _list(g, [BASE.Part, restriction])))
        elif i == 0:
            g.add((expr, OWL.unionOf, _list(g, [BASE.Screw, BASE.Bolt])))
        elif kind == 0:
            g.add((expr, OWL.unionOf, _list(g, [BASE[KNOWN[i % 5]], BASE[KNOWN[(i + 1) % 5]]])))
        elif kind == 1:
            g.add((expr, OWL.intersectionOf, _list(g, [
                BASE.Part, _restriction(g, "hasColor", hasValue=colour)])))
        elif kind == 2:
            nominal = BNode()
            g.add((nominal, RDF.type, OWL.Class))
            g.add((nominal, OWL.oneOf, _list(g, [colour, BASE[COLOURS[(i + 1) % 8]]])))
            g.add((expr, OWL.intersectionOf, _list(g, [
                BASE[KNOWN[i % 5]], _restriction(g, "hasColor", someValuesFrom=nominal)])))
        else:
            g.add((expr, OWL.intersectionOf, _list(g, [
                BASE.Part, _restriction(g, "has", minQualifiedCardinality=Literal(
                    1, datatype=XSD.nonNegativeInteger), onClass=BASE.Color)])))
        cls = BASE[name]
        g.add((cls, RDF.type, OWL.Class))
        g.add((cls, OWL.equivalentClass, expr))
        g.add((cls, RDFS.label, Literal(label, lang="en")))


def ontology_with_types(n_types: int, folder: Path, n_defined: int = 0) -> Path:
    """base.owl plus synthetic part types, so that the ontology has ``n_types`` part types,
    and ``n_defined`` defined classes."""
    g = rdflib.Graph().parse(packaged_ontology())
    add_defined_classes(g, n_defined)
    extra = max(0, n_types - len(KNOWN))
    for i in range(extra):
        cls = BASE[f"Part{i:04d}"]
        parent = BASE[KNOWN[i % len(KNOWN)]] if i % 3 == 0 else BASE.Part
        g.add((cls, RDF.type, OWL.Class))
        g.add((cls, RDFS.subClassOf, parent))
        g.add((cls, RDFS.label, Literal(f"part {i:04d}", lang="en")))
    path = folder / f"onto-{n_types}-{n_defined}.owl"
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


def measure(n_objects: int, n_types: int, folder: Path, repeats: int,
            n_defined: int = 0) -> dict[str, float]:
    rng = np.random.default_rng(n_objects * 7 + n_types)
    onto = ontology_with_types(n_types, folder, n_defined)
    memory = folder / f"mem-{n_objects}-{n_types}-{n_defined}.sqlite3"
    instructions = INSTRUCTIONS + (DEFINED_INSTRUCTIONS if n_defined else [])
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
        for text in instructions:
            t0 = time.perf_counter()
            frame = parse(text, store.lexicon())
            ground(frame, store, PlanContext())
            times.append(time.perf_counter() - t0)
    store.close()
    return {"objects": n_objects, "types": n_types, "defined": n_defined,
            "first_ms": first * 1000,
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
    parser.add_argument("--defined", type=int, default=20, metavar="N",
                        help="defined classes in the ontology (default 20; 0 for none)")
    args = parser.parse_args()
    repeats = 3 if args.quick else 10
    sizes = [(10, 20), (100, 20), (1000, 20)] if args.quick else [
        (10, 20), (100, 20), (1000, 20), (10000, 20), (1000, 200), (1000, 2000)]
    with tempfile.TemporaryDirectory() as tmp:
        folder = Path(tmp)
        rows = [measure(n, t, folder, repeats, args.defined) for n, t in sizes]
        add_median, add_max = add_100(folder, 3 if args.quick else 5)
    print("instruction-to-plan latency (parse + grounding + action lookup), embedded store")
    print(f"{'objects':>8} {'types':>6} {'defined':>8} {'first ms':>9} {'median ms':>10} "
          f"{'p95 ms':>8} {'file MB':>8}")
    for r in rows:
        print(f"{r['objects']:>8} {r['types']:>6} {r['defined']:>8} {r['first_ms']:>9.1f} "
              f"{r['median_ms']:>10.2f} {r['p95_ms']:>8.2f} {r['file_mb']:>8.2f}")
    print(f"add 100 validated objects (SHACL + add-object + commit): median {add_median:.0f} ms, "
          f"max {add_max:.0f} ms")
    print("targets: p95 <= 10 ms at 1,000 objects, <= 50 ms at 10,000; 100 objects <= 100 ms")


if __name__ == "__main__":
    main()
