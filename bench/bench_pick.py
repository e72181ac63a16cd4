"""Benchmark of the pick and place skills in seeded random scenes.

For every part type, ``--scenes`` random tables (positions, yaws, colours, sizes and 0–4
neighbouring parts drawn from a seeded generator) are built; the part under test is perceived
(the simulator's ground truth plus Gaussian noise of ``--noise-mm`` on x, y and
``--noise-yaw`` on the yaw, standing in for perception's error) and picked with the parameters
of its ontology action individual (``pick_nut`` …). Then ``--place-scenes`` tables with a box
or a tray get one part placed in the container or beside it (``place_in_container`` /
``place_part``).

Every reported success is checked again on the simulator's state (the part lies in the output
bin, or where the place asked); ``false successes`` counts the ones that are not.

    .venv/bin/python bench/bench_pick.py --scenes 100

prints pick success per type, place success, failures by cause, and wall and simulated time
per pick.

    .venv/bin/python bench/bench_pick.py --faults 210

runs faulted picks instead (``bench/pick_faults.py``: a slip while lifting or carrying, a
release beside the bin, one finger on the part, an obstacle on the way, the wrong object
where memory says the part is, a pose out of reach; one fault per pick, in turn) and prints,
per fault, how the picks ended and how many reported a success that the cell's state denies.
That count must be 0.
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from collections import Counter, defaultdict
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from sim_params import action_parameters

from semmem.actions.base import SkillRequest
from semmem.actions.pick import PickSkill
from semmem.actions.place import PlaceSkill, _arrived
from semmem.records import PerceivedObject, SceneObject, SceneSpec
from semmem.sim.cell import SimCell
from semmem.sim.colors import ontology_colors
from semmem.sim.parts import PART_TYPES, part_model
from semmem.sim.scenes import random_scene

PLACE_RELATIONS = ("in", "in", "left_of", "right_of", "in_front_of", "behind", "next_to")


def perceived(
    record: PerceivedObject, name: str, rng: np.random.Generator, noise_mm: float, noise_yaw: float
) -> SceneObject:
    """The scene object memory would hold: the record with perception-like noise."""
    x, y, z = record.position
    dx, dy = rng.normal(0.0, noise_mm / 1000.0, 2) if noise_mm else (0.0, 0.0)
    dyaw = float(rng.normal(0.0, noise_yaw)) if noise_yaw else 0.0
    roll, pitch, yaw = record.orientation
    return SceneObject(
        name=name,
        type=str(record.type),
        position=(x + float(dx), y + float(dy), z),
        color=record.color,
        size=record.size,
        orientation=(roll, pitch, yaw + dyaw),
        dimensions=record.dimensions,
    )


def run_pick(type_name: str, index: int, args: argparse.Namespace, colors: dict) -> dict:
    seed = args.seed + 1000 * (PART_TYPES.index(type_name) + 1) + index
    rng = np.random.default_rng(seed)
    spec = random_scene(
        rng, 1 + int(rng.integers(0, 5)), first=type_name, size_probability=args.size_probability
    )
    cell = SimCell.from_scene(spec, seed=seed, colors=colors)
    try:
        record = cell.observe_ground_truth()[0]
        target = perceived(record, f"{type_name.lower()}_1", rng, args.noise_mm, args.noise_yaw)
        request = SkillRequest(
            action="pick",
            action_individual=f"pick_{type_name.lower()}",
            actor="yumi_1",
            target=target,
            parameters=action_parameters(f"pick_{type_name.lower()}"),
        )
        started = cell.sim_time
        outcome = PickSkill().run(cell, request)
        truly = cell.in_output_bin("obj_1") and all(h is None for h in cell.held.values())
        return {
            "type": type_name,
            "seed": seed,
            "size": record.size,
            "neighbours": len(spec.objects) - 1,
            "success": outcome.success,
            "cause": outcome.cause,
            "false_success": outcome.success and not truly,
            "wall": outcome.wall_time,
            "sim": cell.sim_time - started,
        }
    finally:
        cell.close()


def run_place(index: int, args: argparse.Namespace, colors: dict) -> dict:
    seed = args.seed + 90000 + index
    rng = np.random.default_rng(seed)
    container = "Box" if rng.random() < 0.5 else "Tray"
    model = part_model(container)
    box = PerceivedObject(
        position=(
            float(rng.uniform(0.40, 0.44)),
            float(rng.uniform(-0.04, 0.04)),
            model.extents[2] / 2,
        ),
        type=container,
        color="gray",
        orientation=(0.0, 0.0, float(rng.uniform(-0.3, 0.3))),
        dimensions=model.extents,
    )
    part_type = str(PART_TYPES[int(rng.integers(len(PART_TYPES)))])
    part_model_ = part_model(part_type)
    side = -1.0 if rng.random() < 0.5 else 1.0
    part = PerceivedObject(
        position=(
            float(rng.uniform(0.32, 0.38)),
            side * float(rng.uniform(0.14, 0.2)),
            part_model_.extents[2] / 2,
        ),
        type=part_type,
        color=str(rng.choice(["red", "green", "blue", "yellow"])),
        orientation=(0.0, 0.0, float(rng.uniform(-math.pi, math.pi))),
        dimensions=part_model_.extents,
    )
    relation = str(PLACE_RELATIONS[int(rng.integers(len(PLACE_RELATIONS)))])
    cell = SimCell.from_scene(SceneSpec(objects=(part, box)), seed=seed, colors=colors)
    try:
        seen = cell.observe_ground_truth()
        target = perceived(seen[0], f"{part_type.lower()}_1", rng, args.noise_mm, args.noise_yaw)
        destination = perceived(
            seen[1], f"{container.lower()}_1", rng, args.noise_mm, args.noise_yaw
        )
        individual = "place_in_container" if relation == "in" else "place_part"
        request = SkillRequest(
            action="place",
            action_individual=individual,
            actor="yumi_1",
            target=target,
            destination=destination,
            relation=relation,
            parameters={
                **action_parameters(f"pick_{part_type.lower()}"),
                **action_parameters(individual),
            },
        )
        outcome = PlaceSkill().run(cell, request)
        side_done = str(outcome.details.get("relation", relation))
        truly = (
            outcome.success
            and _arrived(
                cell,
                cell.objects["obj_1"],
                destination,
                side_done,
                np.array([*destination.position[:2], 0.0]),
            )
            if side_done in ("in", "on")
            else outcome.success
        )
        return {
            "type": part_type,
            "relation": relation,
            "success": outcome.success,
            "cause": outcome.cause,
            "false_success": outcome.success and not truly,
            "wall": outcome.wall_time,
            "sim": outcome.sim_time,
        }
    finally:
        cell.close()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--scenes", type=int, default=100, help="random scenes per part type")
    parser.add_argument(
        "--place-scenes", type=int, default=None, help="place trials (default: --scenes)"
    )
    parser.add_argument("--types", default=",".join(PART_TYPES), help="comma-separated part types")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument(
        "--noise-mm", type=float, default=1.0, help="std. dev. of the perceived x, y"
    )
    parser.add_argument(
        "--noise-yaw", type=float, default=0.03, help="std. dev. of the perceived yaw (rad)"
    )
    parser.add_argument(
        "--size-probability", type=float, default=0.2, help="chance of a size variant"
    )
    parser.add_argument("--json", type=Path, help="also write every trial to this JSON file")
    parser.add_argument("--faults", type=int, default=0,
                        help="run this many faulted picks instead (false successes must be 0)")
    args = parser.parse_args()
    colors = ontology_colors()
    if args.faults:
        sys.exit(faults_main(args, colors))
    types = [t for t in args.types.split(",") if t]
    started = time.perf_counter()
    total = len(types) * args.scenes
    picks = []
    for k, (t, i) in enumerate(((t, i) for t in types for i in range(args.scenes)), 1):
        picks.append(run_pick(t, i, args, colors))
        print(f"\rpick {k}/{total}: {t} scene {i} "
              f"{'ok' if picks[-1].get('success') else 'failed'}      ", end="",
              file=sys.stderr, flush=True)
    print(file=sys.stderr)
    n_place = args.scenes if args.place_scenes is None else args.place_scenes
    places = []
    for i in range(n_place):
        places.append(run_place(i, args, colors))
        print(f"\rplace {i + 1}/{n_place}      ", end="", file=sys.stderr, flush=True)
    print(file=sys.stderr)
    total = time.perf_counter() - started

    by_type: dict[str, list[dict]] = defaultdict(list)
    for trial in picks:
        by_type[trial["type"]].append(trial)
    print(
        f"pick benchmark: {args.scenes} scenes per type, "
        f"noise {args.noise_mm} mm / {args.noise_yaw} rad, "
        f"size variants {args.size_probability:.0%}, seed {args.seed}"
    )
    print(
        f"{'type':<8} {'n':>4} {'success':>8} {'rate':>7} {'false+':>7} "
        f"{'wall s/pick':>12} {'sim s/pick':>11}  failures by cause"
    )
    for type_name in types:
        trials = by_type[type_name]
        ok = sum(t["success"] for t in trials)
        causes = Counter(t["cause"] for t in trials if not t["success"])
        print(
            f"{type_name:<8} {len(trials):>4} {ok:>8} {ok / max(1, len(trials)):>7.1%} "
            f"{sum(t['false_success'] for t in trials):>7} "
            f"{np.mean([t['wall'] for t in trials]):>12.2f} "
            f"{np.mean([t['sim'] for t in trials]):>11.2f}  {dict(causes) or '-'}"
        )
    if places:
        ok = sum(t["success"] for t in places)
        causes = Counter(t["cause"] for t in places if not t["success"])
        print(
            f"{'place':<8} {len(places):>4} {ok:>8} {ok / len(places):>7.1%} "
            f"{sum(t['false_success'] for t in places):>7} "
            f"{np.mean([t['wall'] for t in places]):>12.2f} "
            f"{np.mean([t['sim'] for t in places]):>11.2f}  {dict(causes) or '-'}"
        )
        by_relation = Counter((t["relation"], t["success"]) for t in places)
        print(
            "place by relation:",
            {
                r: f"{by_relation[(r, True)]}/{by_relation[(r, True)] + by_relation[(r, False)]}"
                for r in sorted(set(PLACE_RELATIONS))
            },
        )
    print(f"total wall time {total:.0f} s")
    if args.json:
        args.json.write_text(json.dumps({"picks": picks, "places": places}, indent=1))


def faults_main(args: argparse.Namespace, colors: dict) -> int:
    """``--faults N``: the faulted picks' table; exit status 1 when any success was false."""
    from pick_faults import FAULTS, run_faulted

    started = time.perf_counter()
    trials = [run_faulted(i, args, colors) for i in range(args.faults)]
    total = time.perf_counter() - started
    print(f"faulted picks: {len(trials)}, noise {args.noise_mm} mm / {args.noise_yaw} rad, "
          f"seed {args.seed}")
    print(f"{'fault':<15} {'n':>4} {'failed':>7} {'as expected':>12} {'true ok':>8} "
          f"{'false+':>7} {'wall s':>7}  outcomes by cause")
    for fault in FAULTS:
        rows = [t for t in trials if t["fault"] == fault]
        if not rows:
            continue
        causes = Counter(t["cause"] or "success" for t in rows)
        print(f"{fault:<15} {len(rows):>4} {sum(not t['success'] for t in rows):>7} "
              f"{sum(t['expected_cause'] for t in rows):>12} "
              f"{sum(t['success'] and not t['false_success'] for t in rows):>8} "
              f"{sum(t['false_success'] for t in rows):>7} "
              f"{np.mean([t['wall'] for t in rows]):>7.2f}  {dict(causes)}")
    false = sum(t["false_success"] for t in trials)
    print(f"{'all':<15} {len(trials):>4} {sum(not t['success'] for t in trials):>7} "
          f"{sum(t['expected_cause'] for t in trials):>12} "
          f"{sum(t['success'] and not t['false_success'] for t in trials):>8} {false:>7}")
    print(f"false successes: {false}; total wall time {total:.0f} s")
    if args.json:
        args.json.write_text(json.dumps({"faulted_picks": trials}, indent=1))
    return 1 if false else 0


if __name__ == "__main__":
    main()
