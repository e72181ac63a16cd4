"""Benchmark of taught tasks replayed wherever the part lies (issue 27).

Protocol (fixed before the first run; the figures in the README are from ``--seed 27``, a seed
not used while the replay was developed, which used seeds 1 and 2):

1. Four learned types, built by the cell as the solids memory learned them (no model of their
   own): ``Sprocket`` (a square block 28 x 28 x 12 mm, the issue's part), ``Spacer`` (a round
   spacer standing up, 22 mm across, 18 mm high), ``Bracket`` (a bar 45 x 14 x 10 mm) and
   ``Capnut`` (a hexagonal cap 25.4 mm across corners, 22 mm across flats, 16 mm high).
2. Each type's ``pick`` and ``place`` are taught once, by the scripted demonstrations that
   ``semmem teach`` and the answer "show me" record (``semmem.actions.scripted``), at one
   pose: the part at (0.38, -0.10) m, yaw 0; for the place, into a box at (0.44, 0.08), yaw 0.
3. ``--poses`` seeded cases per type and task: the part at a random pose of the work area
   (x 0.30-0.48 m, y -0.24-0.24 m, any yaw) beside 0-2 random parts of the part models; for
   a place, a box at a random pose as well. Memory holds each pose with perception-like noise
   (``--noise-mm``, ``--noise-yaw``, as ``bench_pick.py``).
4. Each case runs twice, each in a fresh cell built from the same scene: the built-in skill
   for a part of that size (``pick``, or ``place`` in the box, with the grasp parameters the
   skill derives from the part's dimensions) and the replay of the taught action (given the
   other objects memory holds, to keep clear of them).
5. Checked on the cell afterwards: a pick has succeeded when the part lies in the output bin
   and no gripper holds anything; a place when the part rests in the box. A success that the
   cell denies is a *false success*.

Reported per type and task: the built-in's successes, the replay's, the replay's among the
cases where the built-in succeeded (the issue's target: at least 95 %), the replay's failures
by cause (refusals before any motion counted apart), false successes (must be 0), and wall
seconds per replay. ``--faults N`` runs N faulted replays instead (a slip while lifting or
carrying, a release beside the target, one finger, an obstacle on the way, the wrong object
where memory says the part is, a pose out of reach; as ``bench_pick.py --faults``) and prints
how they ended; false successes must be 0 there too.

    .venv/bin/python bench/bench_teach.py --poses 20
    .venv/bin/python bench/bench_teach.py --faults 60
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from collections import Counter
from dataclasses import dataclass, replace
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from bench_pick import perceived

from semmem.actions.base import SkillOutcome, SkillRequest
from semmem.actions.pick import PickSkill
from semmem.actions.place import PlaceSkill
from semmem.actions.recording import Pose
from semmem.actions.replay import ReplaySkill
from semmem.actions.scripted import on_destination, scripted_demonstration
from semmem.records import PerceivedObject, SceneObject, SceneSpec
from semmem.sim.cell import SimCell
from semmem.sim.colors import ontology_colors
from semmem.sim.parts import part_model
from semmem.sim.scenes import CLEARANCE, WORK_AREA_X, WORK_AREA_Y, random_scene

TASKS = ("pick", "place")
TAUGHT_AT = (0.38, -0.10, 0.0)
BOX_AT = (0.44, 0.08, 0.0)
NEIGHBOURS = 2


@dataclass(frozen=True)
class LearnedType:
    """A type memory learned, and the solid it was seen as."""

    name: str
    shape: str
    dimensions: tuple[float, float, float]


LEARNED = (
    LearnedType("Sprocket", "rectangular", (0.028, 0.028, 0.012)),
    LearnedType("Spacer", "cylindrical", (0.022, 0.022, 0.018)),
    LearnedType("Bracket", "rectangular", (0.045, 0.014, 0.010)),
    LearnedType("Capnut", "hexagonal", (0.0254, 0.022, 0.016)),
)


def record(kind: LearnedType, x: float, y: float, yaw: float) -> PerceivedObject:
    """The learned part as a scene record at a pose."""
    return PerceivedObject(position=(x, y, kind.dimensions[2] / 2), type=kind.name,
                           color="orange", shape=kind.shape, orientation=(0.0, 0.0, yaw),
                           dimensions=kind.dimensions)


def box_record(x: float, y: float, yaw: float) -> PerceivedObject:
    model = part_model("Box")
    return PerceivedObject(position=(x, y, model.extents[2] / 2), type="Box", color="gray",
                           orientation=(0.0, 0.0, yaw), dimensions=model.extents)


def as_memory(rec: PerceivedObject, name: str) -> SceneObject:
    return SceneObject(name=name, type=str(rec.type), position=rec.position,
                       color=rec.color, shape=rec.shape, orientation=rec.orientation,
                       dimensions=rec.dimensions)


def teach(kind: LearnedType, task: str) -> str:
    """The demonstration of ``task`` recorded once, at the taught pose."""
    part = record(kind, *TAUGHT_AT)
    objects = (part, box_record(*BOX_AT)) if task == "place" else (part,)
    with SimCell.from_scene(SceneSpec(objects=objects)) as cell:
        destination = as_memory(objects[1], "box_1") if task == "place" else None
        demo = scripted_demonstration(task, cell, as_memory(part, "part_1"), destination)
    return demo.to_json()


def recorded(path: Path) -> dict[tuple[str, str], str]:
    """A recording's demonstration, by the type and task it names."""
    from semmem.actions.recording import Recording, to_demonstration

    recording = Recording.from_json(path.read_text(encoding="utf-8"))
    kind = next(k for k in LEARNED if k.name == recording.object_type)
    if recording.object is None or recording.task is None:
        raise SystemExit(f"{path}: a benchmark recording names its task and object pose")
    box = as_memory(box_record(*BOX_AT), "box_1")
    destination = Pose(tuple(box.position), BOX_AT[2]) if recording.task == "place" else None
    demo = to_demonstration(recording, recording.task, object_pose=recording.object,
                            object_extents=kind.dimensions,
                            destination=recording.destination or destination)
    return {(kind.name, recording.task): demo.to_json()}


def _fits(x: float, y: float, radius: float, taken: list[tuple[float, float, float]]) -> bool:
    return all(math.hypot(x - px, y - py) > radius + pr + CLEARANCE for px, py, pr in taken)


def case_scene(kind: LearnedType, task: str, seed: int) -> SceneSpec:
    """One seeded case: the learned part (first), the box for a place (second), neighbours."""
    rng = np.random.default_rng(seed)
    radius = 0.5 * math.hypot(*kind.dimensions[:2])
    objects: list[PerceivedObject] = []
    taken: list[tuple[float, float, float]] = []
    wanted = [("part", radius)]
    if task == "place":
        box = part_model("Box").extents
        wanted.append(("box", 0.5 * math.hypot(box[0], box[1])))
    for what, r in wanted:
        for _ in range(500):
            x = float(rng.uniform(WORK_AREA_X[0] + r, WORK_AREA_X[1] - r))
            y = float(rng.uniform(WORK_AREA_Y[0] + r, WORK_AREA_Y[1] - r))
            if _fits(x, y, r, taken):
                break
        taken.append((x, y, r))
        yaw = float(rng.uniform(-math.pi, math.pi))
        objects.append(record(kind, x, y, yaw) if what == "part" else box_record(x, y, yaw))
    for other in random_scene(rng, 6).objects:
        r = 0.5 * math.hypot(*(other.dimensions or (0.03, 0.03))[:2])
        if len(objects) < len(wanted) + int(rng.integers(0, NEIGHBOURS + 1)) and _fits(
                other.position[0], other.position[1], r, taken):
            taken.append((other.position[0], other.position[1], r))
            objects.append(other)
    return SceneSpec(objects=tuple(objects), robot="YuMi", origin="<bench_teach>")


def run_case(kind: LearnedType, task: str, seed: int, demo: str | None,
             args: argparse.Namespace, colors: dict, fault: str | None = None) -> dict:
    """Run the built-in skill (``demo`` None) or the replay on one case, checked on the cell;
    with ``fault``, one of ``pick_faults.FAULTS`` is injected."""
    from pick_faults import fault_plan

    spec = case_scene(kind, task, seed)
    rng = np.random.default_rng(seed + 7)
    faults = fault_plan(fault, rng) if fault is not None else None
    meant = spec.objects[0]
    if fault == "wrong_object":  # a nut lies where memory believes the learned part is
        nut = part_model("Nut").extents
        spec = replace(spec, objects=(replace(meant, type="Nut", shape=None, dimensions=nut,
                                              position=(*meant.position[:2], nut[2] / 2)),
                                      *spec.objects[1:]))
    cell = SimCell.from_scene(spec, seed=seed, colors=colors, faults=faults)
    try:
        seen = cell.observe_ground_truth()
        names = [f"obj_{i + 1}" for i in range(len(seen))]
        held = [perceived(r, n, rng, args.noise_mm, args.noise_yaw) for r, n in zip(seen, names,
                                                                                  strict=True)]
        target = replace(held[0], type=kind.name, shape=kind.shape,
                         dimensions=kind.dimensions)
        if fault == "out_of_reach":
            target = replace(target, position=(float(rng.uniform(0.75, 0.95)),
                                               *target.position[1:]))
        destination = held[1] if task == "place" else None
        others = tuple(held[2 if task == "place" else 1:])
        request = SkillRequest(
            action=task, action_individual=f"{task}_{kind.name.lower()}_taught",
            actor="yumi_1", target=target, destination=destination,
            relation="in" if task == "place" else None,
            parameters={"demonstration": demo} if demo is not None else {},
            obstacles=others)
        skill = ReplaySkill() if demo is not None else (PickSkill() if task == "pick"
                                                        else PlaceSkill())
        outcome: SkillOutcome = skill.run(cell, request)
        if task == "pick":
            truly = cell.in_output_bin("obj_1") and fault != "wrong_object"
        else:
            assert destination is not None
            box = replace(destination, position=tuple(cell.object_pose("obj_2")[0]))
            truly = on_destination(cell, "obj_1", box) and not cell.in_output_bin("obj_1")
        truly = truly and all(h is None for h in cell.held.values())
        return {"type": kind.name, "task": task, "seed": seed, "replay": demo is not None,
                "success": outcome.success, "cause": outcome.cause,
                "message": outcome.message, "false_success": outcome.success and not truly,
                "refused_before_motion": outcome.details.get("moved") is False,
                "fired": faults is None or bool(faults.fired),
                "neighbours": len(spec.objects) - (2 if task == "place" else 1),
                "wall": outcome.wall_time}
    finally:
        cell.close()


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--poses", type=int, default=20, help="seeded cases per type and task")
    parser.add_argument("--types", default=",".join(k.name for k in LEARNED),
                        help="comma-separated learned types")
    parser.add_argument("--tasks", default=",".join(TASKS))
    parser.add_argument("--seed", type=int, default=27)
    parser.add_argument("--noise-mm", type=float, default=1.0,
                        help="std. dev. of the x, y memory holds")
    parser.add_argument("--noise-yaw", type=float, default=0.03,
                        help="std. dev. of the yaw memory holds (rad)")
    parser.add_argument("--faults", type=int, default=0,
                        help="run this many faulted replays instead (false successes must be 0)")
    parser.add_argument("--recording", type=Path, action="append", default=[],
                        help="replay this recording (docs/formats.md, Recordings; it names "
                             "its object_type, task and object pose) instead of the scripted "
                             "demonstration of its type and task (repeatable)")
    parser.add_argument("--json", type=Path, help="also write every case to this JSON file")
    args = parser.parse_args()
    colors = ontology_colors()
    kinds = [k for k in LEARNED if k.name in args.types.split(",")]
    tasks = [t for t in args.tasks.split(",") if t]
    started = time.perf_counter()
    demos = {(k.name, t): teach(k, t) for k in kinds for t in tasks}
    for path in args.recording:
        demos.update(recorded(path))
    if args.faults:
        sys.exit(faults_main(args, colors, kinds, demos))
    cases: list[dict] = []
    total = len(kinds) * len(tasks) * args.poses
    for kind in kinds:
        for t_index, task in enumerate(tasks):
            for i in range(args.poses):
                seed = args.seed * 100000 + 1000 * LEARNED.index(kind) + 100 * t_index + i
                built_in = run_case(kind, task, seed, None, args, colors)
                replayed = run_case(kind, task, seed, demos[(kind.name, task)], args, colors)
                cases += [built_in, replayed]
                print(f"\r{len(cases) // 2}/{total}: {kind.name} {task} case {i}: built-in "
                      f"{'ok' if built_in['success'] else built_in['cause']}, replay "
                      f"{'ok' if replayed['success'] else replayed['cause']}          ",
                      end="", file=sys.stderr, flush=True)
    print(file=sys.stderr)
    print_table(cases, kinds, tasks, args, time.perf_counter() - started)
    if args.json:
        args.json.write_text(json.dumps({"cases": cases}, indent=1))
    sys.exit(1 if any(c["false_success"] for c in cases) else 0)


def print_table(cases: list[dict], kinds: list[LearnedType], tasks: list[str],
                args: argparse.Namespace, wall: float) -> None:
    print(f"taught tasks replayed at {args.poses} seeded poses per type and task "
          f"(taught once at x {TAUGHT_AT[0]}, y {TAUGHT_AT[1]}, yaw 0), noise {args.noise_mm} "
          f"mm / {args.noise_yaw} rad, seed {args.seed}")
    print("| type | task | n | built-in ok | replay ok | replay ok where built-in ok | "
          "false+ | refused before motion | replay failures by cause | wall s/replay |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    rows = []
    for kind in kinds:
        for task in tasks:
            rows.append((kind.name, task, [c for c in cases
                                           if c["type"] == kind.name and c["task"] == task]))
    rows.append(("all", "", cases))
    for name, task, group in rows:
        built = {c["seed"]: c for c in group if not c["replay"]}
        replays = [c for c in group if c["replay"]]
        key = [(c, built[c["seed"]]) for c in replays]
        both = [c for c, b in key if b["success"]]
        ok_both = sum(c["success"] for c in both)
        causes = Counter(c["cause"] for c in replays if not c["success"])
        print(f"| {name} | {task} | {len(replays)} | {sum(b['success'] for b in built.values())}"
              f" | {sum(c['success'] for c in replays)} | {ok_both}/{len(both)} "
              f"({ok_both / max(1, len(both)):.0%}) | {sum(c['false_success'] for c in group)} "
              f"| {sum(c['refused_before_motion'] for c in replays)} | "
              f"{dict(causes) or '-'} | {np.mean([c['wall'] for c in replays]):.2f} |")
    print(f"total wall time {wall:.0f} s")


def faults_main(args: argparse.Namespace, colors: dict, kinds: list[LearnedType],
                demos: dict[tuple[str, str], str]) -> int:
    """``--faults N``: faulted replays of the taught picks; exit 1 when a success was false."""
    from pick_faults import EXPECTED_CAUSE, FAULTS

    trials = []
    started = time.perf_counter()
    for index in range(args.faults):
        fault = FAULTS[index % len(FAULTS)]
        kind = kinds[(index // len(FAULTS)) % len(kinds)]
        seed = args.seed * 100000 + 50000 + index
        trial = run_case(kind, "pick", seed, demos[(kind.name, "pick")], args, colors,
                         fault=fault)
        trial.update(fault=fault, expected_cause=trial["cause"] == EXPECTED_CAUSE[fault])
        trials.append(trial)
        print(f"\rfaulted replay {index + 1}/{args.faults}      ", end="", file=sys.stderr,
              flush=True)
    print(file=sys.stderr)
    print(f"faulted replays of taught picks: {len(trials)}, noise {args.noise_mm} mm / "
          f"{args.noise_yaw} rad, seed {args.seed}")
    print("| fault | n | failed | with the expected cause | true ok | false+ | outcomes |")
    print("| --- | --- | --- | --- | --- | --- | --- |")
    for fault in FAULTS:
        rows = [t for t in trials if t["fault"] == fault]
        if rows:
            causes = Counter(t["cause"] or "success" for t in rows)
            print(f"| {fault} | {len(rows)} | {sum(not t['success'] for t in rows)} | "
                  f"{sum(t['expected_cause'] for t in rows)} | "
                  f"{sum(t['success'] and not t['false_success'] for t in rows)} | "
                  f"{sum(t['false_success'] for t in rows)} | {dict(causes)} |")
    false = sum(t["false_success"] for t in trials)
    print(f"false successes: {false}; total wall time {time.perf_counter() - started:.0f} s")
    if args.json:
        args.json.write_text(json.dumps({"faulted_replays": trials}, indent=1))
    return 1 if false else 0


if __name__ == "__main__":
    main()
