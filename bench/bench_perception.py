"""Benchmark of perception against the simulator's ground truth (issue 5).

Seeded random cells (the simulator's ``random_scene``: 3-8 parts of the known types, random
poses, colours and sizes, plus 0-2 unknown solids), each perceived from a clean frame and from
a noisy one (``CameraNoise``: depth noise 1 mm at 0.62 m, dropouts, colour gain/offset/pixel
jitter, a random light direction). Prints, per type and noise setting: recognition accuracy
under each fusion rule, colour accuracy, position and orientation errors (median, p95;
orientation modulo the part's symmetry), the unknown-object detection and false "known" rates,
and the times of the descriptor, the match, the classifier and the whole frame (without
rendering).

    .venv/bin/python bench/bench_perception.py --scenes 200 --seed 0

With ``--real DIR [DIR ...]`` it scores labelled real frames instead (``bench/real_frames.py``):
every ``*.pcd`` (an organised, labelled cloud such as mOSD's) and every RGB-D ``*.json`` with a
``labels`` image in each DIR (a data set, one table each), perceived twice by two perceivers:
labelled objects found, false parts, merged objects, detections off every labelled object,
size errors, refused frames and whether the two runs gave the same records; ``--pose given``
hands each frame over as RGB-D files with the pose of its labelled table.

    .venv/bin/python bench/bench_perception.py --real /tmp/mosd/learn
    .venv/bin/python bench/bench_perception.py --real /tmp/mosd/learn --pose given

With ``--learned`` it scores the recognition of types learned from named objects
(``bench/learned_types.py``): unknown solids named once (or three times, or from a scene
record only), then shown in new seeded cells at new poses.

    .venv/bin/python bench/bench_perception.py --learned --types 20 --trials 5 --seed 0
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import time
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from perception_scenes import benchmark_scene, truth_of

from semmem.memory.files import packaged_ontology
from semmem.perception.descriptor import describe
from semmem.perception.knowledge import PerceptionKnowledge
from semmem.perception.noise import CameraNoise
from semmem.perception.pipeline import FrameResult, Perceiver, PerceptionConfig
from semmem.perception.pose import yaw_error
from semmem.perception.scoring import TYPE_SYMMETRY, is_unknown, pair
from semmem.sim.cell import SimCell

FUSIONS = ("descriptor", "classifier", "product")


@dataclass
class Row:
    """Figures of one true type under one noise setting."""

    count: int = 0
    missed: int = 0
    typed: dict[str, int] = field(default_factory=lambda: dict.fromkeys(FUSIONS, 0))
    colour: int = 0
    position_mm: list[float] = field(default_factory=list)
    yaw_deg: list[float] = field(default_factory=list)
    flagged_unknown: int = 0


@dataclass
class Times:
    """Seconds of each stage."""

    render: list[float] = field(default_factory=list)
    frame: list[float] = field(default_factory=list)
    descriptor: list[float] = field(default_factory=list)
    descriptor_small: list[float] = field(default_factory=list)
    match: list[float] = field(default_factory=list)
    classify: list[float] = field(default_factory=list)
    objects: list[int] = field(default_factory=list)


def score(perceiver: Perceiver, result: FrameResult, truth: list, rows: dict[str, Row],  # type: ignore[type-arg]
          extra: list[int]) -> None:
    """Pair a frame's detections with the truth and add them to the rows."""
    records = [d.record for d in result.detections]
    pairs, left = pair(truth, records)
    extra.append(len(left))
    by_record = {id(d.record): d for d in result.detections}
    for pairing in pairs:
        t, p = pairing.truth, pairing.perceived
        key = "unknown" if is_unknown(t) else str(t.type)
        row = rows[key]
        row.count += 1
        if p is None:
            row.missed += 1
            continue
        det = by_record[id(p)]
        row.colour += int(p.color == t.color)
        row.flagged_unknown += int(p.type is None)
        for rule in FUSIONS:
            if rule != "descriptor" and det.classifier_probs is None:
                continue
            decided, _ = perceiver.decide(det.type_distances, det.classifier_probs, rule)
            if "not typed:" in str(p.label):  # refused for want of evidence, whatever the rule
                decided = None
            row.typed[rule] += int(decided == (None if key == "unknown" else key))
        if key != "unknown" and p.type == t.type:
            row.position_mm.append(1000.0 * math.dist(p.position, t.position))
            row.yaw_deg.append(math.degrees(yaw_error(p.orientation[2], t.orientation[2],
                                                      TYPE_SYMMETRY.get(key, 1))))


def pct(values: list[float], q: float) -> str:
    return f"{np.percentile(values, q):6.2f}" if values else "     -"


def report(title: str, rows: dict[str, Row], extra: list[int], has_classifier: bool) -> None:
    print(f"\n## {title}")
    rules = FUSIONS if has_classifier else ("descriptor",)
    head = " ".join(f"{'type/' + r[:5]:>11}" for r in rules)
    print(f"| {'type':8} | {'n':>4} | {'miss':>4} | {head} | {'colour':>6} | "
          f"{'pos med':>7} | {'pos p95':>7} | {'yaw med':>7} | {'yaw p95':>7} | "
          f"{'->unkn':>6} |")
    total = Row()
    for key in sorted(rows, key=lambda k: (k == "unknown", k)):
        r = rows[key]
        acc = " ".join(f"{r.typed[rule] / r.count:11.3f}" for rule in rules)
        print(f"| {key:8} | {r.count:4d} | {r.missed:4d} | {acc} | {r.colour / r.count:6.3f} | "
              f"{pct(r.position_mm, 50):>7} | {pct(r.position_mm, 95):>7} | "
              f"{pct(r.yaw_deg, 50):>7} | {pct(r.yaw_deg, 95):>7} | "
              f"{r.flagged_unknown / r.count:6.3f} |")
        if key != "unknown":
            total.count += r.count
            total.missed += r.missed
            total.colour += r.colour
            total.flagged_unknown += r.flagged_unknown
            total.position_mm += r.position_mm
            total.yaw_deg += r.yaw_deg
            for rule in rules:
                total.typed[rule] += r.typed[rule]
    acc = " ".join(f"{total.typed[rule] / max(total.count, 1):11.3f}" for rule in rules)
    print(f"| {'parts':8} | {total.count:4d} | {total.missed:4d} | {acc} | "
          f"{total.colour / max(total.count, 1):6.3f} | {pct(total.position_mm, 50):>7} | "
          f"{pct(total.position_mm, 95):>7} | {pct(total.yaw_deg, 50):>7} | "
          f"{pct(total.yaw_deg, 95):>7} | {total.flagged_unknown / max(total.count, 1):6.3f} |")
    u = rows.get("unknown")
    if u is not None and u.count:
        seen = u.count - u.missed
        print(f"unknown solids: {u.count}, flagged unknown {u.flagged_unknown / u.count:.3f}, "
              f"given a known type {(seen - u.flagged_unknown) / u.count:.3f}, "
              f"missed {u.missed / u.count:.3f}")
    print(f"false detections (no true object within 2 cm): {sum(extra)}")


def times_report(title: str, t: Times) -> None:
    ms = 1000.0
    per_obj_match = [m / max(n, 1) for m, n in zip(t.match, t.objects, strict=True)]
    print(f"\n## times, {title} (ms; median / p95)")
    for name, values in (("render (not counted)", t.render), ("frame without rendering", t.frame),
                         ("descriptor per object (<=1200 pts)", t.descriptor),
                         ("descriptor per object (<=300 pts)", t.descriptor_small),
                         ("descriptor match per object", per_obj_match),
                         ("classifier per frame", t.classify)):
        if values:
            print(f"| {name:36} | {np.median(values) * ms:8.2f} | "
                  f"{np.percentile(values, 95) * ms:8.2f} |")
    eight = [f for f, n in zip(t.frame, t.objects, strict=True) if n >= 8]
    if eight:
        print(f"| {'frame with >= 8 objects':36} | {np.median(eight) * ms:8.2f} | "
              f"{np.percentile(eight, 95) * ms:8.2f} |")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--scenes", type=int, default=200)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--fusion", choices=FUSIONS, default="product",
                        help="the rule whose types drive pose, colour and size")
    parser.add_argument("--no-classifier", action="store_true")
    parser.add_argument("--depth-sigma", type=float, default=CameraNoise().depth_sigma,
                        help="depth noise (m at 0.62 m) of the noisy frames")
    parser.add_argument("--real", type=Path, nargs="+", default=None, metavar="DIR",
                        help="score the labelled real frames in these folders instead (one "
                        "table per folder: a data set)")
    parser.add_argument("--pose", choices=("fitted", "given"), default="fitted",
                        help="real frames: the pose semmem fits (default), or the pose of "
                        "each frame's labelled table, handed over in RGB-D files")
    parser.add_argument("--verbose", action="store_true", help="one line per real frame")
    parser.add_argument("--learned", action="store_true",
                        help="score the recognition of types learned from named objects "
                             "instead (bench/learned_types.py)")
    parser.add_argument("--types", type=int, default=20,
                        help="with --learned: unknown solids named")
    parser.add_argument("--trials", type=int, default=5,
                        help="with --learned: new cells each learned solid is shown in")
    args = parser.parse_args()
    if args.learned:
        from learned_types import run_learned

        run_learned(types=args.types, trials=args.trials, seed=args.seed, fusion=args.fusion)
        return
    if args.real is not None:
        from real_frames import run_real

        run_real(args.real, fusion=args.fusion, seed=args.seed, verbose=args.verbose,
                 route=args.pose)
        return

    knowledge = PerceptionKnowledge.from_ontology_file(packaged_ontology())
    perceiver = Perceiver.load(knowledge, config=PerceptionConfig(fusion=args.fusion,
                                                                  seed=args.seed),
                               classifier=not args.no_classifier)
    has_classifier = perceiver.classifier is not None
    noise = CameraNoise(depth_sigma=args.depth_sigma)
    rng = np.random.default_rng(args.seed)
    rows = {name: defaultdict(Row) for name in ("clean", "noisy")}
    extra: dict[str, list[int]] = {"clean": [], "noisy": []}
    times = {"clean": Times(), "noisy": Times()}
    with SimCell.from_scene(benchmark_scene(np.random.default_rng(-1 % 2**32), 4, 1)) as cell:
        perceiver.perceive(perceiver.camera.render(cell.client_id))  # warm-up: imports, caches
    started = time.perf_counter()
    for index in range(args.scenes):
        spec = benchmark_scene(rng, int(rng.integers(3, 9)), int(rng.integers(0, 3)))
        with SimCell.from_scene(spec, seed=args.seed + index) as cell:
            truth = truth_of(cell)
            for name in ("clean", "noisy"):
                light = noise.light_direction(rng) if name == "noisy" else None
                t0 = time.perf_counter()
                frame = perceiver.camera.render(cell.client_id, light_direction=light)
                times[name].render.append(time.perf_counter() - t0)
                if name == "noisy":
                    frame = noise.apply(frame, rng)
                result = perceiver.perceive(frame)
                tm = times[name]
                tm.frame.append(result.timings["total"])
                tm.match.append(result.timings["match"])
                tm.objects.append(len(result.detections))
                if has_classifier:
                    tm.classify.append(result.timings["classify"])
                for det in result.detections:
                    tm.descriptor.append(det.descriptor_s)
                    c = det.cluster
                    t1 = time.perf_counter()
                    describe(c.points, c.heights, frame.camera_position, limit=300)
                    tm.descriptor_small.append(time.perf_counter() - t1)
                score(perceiver, result, truth, rows[name], extra[name])
        if (index + 1) % 20 == 0:
            print(f"{index + 1}/{args.scenes} scenes, {time.perf_counter() - started:.0f} s",
                  file=sys.stderr)
    print(f"# perception benchmark: {args.scenes} scenes, seed {args.seed}, "
          f"pose/colour from fusion '{args.fusion}', camera {perceiver.camera.width}x"
          f"{perceiver.camera.height}, {len(perceiver.templates)} templates, classifier "
          f"{'loaded' if has_classifier else 'not loaded'}, noisy frames: {noise}")
    print(f"load average at the end: {' '.join(f'{v:.2f}' for v in os.getloadavg())} "
          f"on {os.cpu_count()} CPUs (other work on the machine slows the times)")
    for name in ("clean", "noisy"):
        report(f"{name} frames", rows[name], extra[name], has_classifier)
    for name in ("clean", "noisy"):
        times_report(name, times[name])


if __name__ == "__main__":
    main()
