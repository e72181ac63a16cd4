"""Faulted picks for ``bench_pick.py --faults``: every pick meets one fault, drawn at random.

The faults (``semmem.sim.faults``, and two of belief):

- ``slip_lift`` / ``slip_carry``: the part's friction drops while it is lifted / carried;
- ``missed_release``: the arm lets go 12-20 cm beside the output bin, in a random direction;
- ``one_finger``: one finger passes through the part when the gripper closes;
- ``obstacle``: a fixed block stands between the part and the output bin when the carry starts;
- ``wrong_object``: memory says a part of another type lies where this one is;
- ``out_of_reach``: memory holds the part 75-95 cm in front of the robot (or as far aside).

A pick that reports success is checked on the simulator's state: the part memory meant (of the
type it believes) lies in the output bin and no gripper holds anything. One that is not is a
*false success*. A fault the skill came through (the arm could not move aside, and let go
above the bin after all) is a true success and counted as such.
"""

from __future__ import annotations

import argparse
import math
from dataclasses import replace
from functools import cache

import numpy as np

from semmem.actions.base import SkillRequest
from semmem.actions.pick import PickSkill
from semmem.records import SceneObject
from semmem.sim.cell import SimCell
from semmem.sim.faults import FaultKind, FaultPlan, SkillPhase
from semmem.sim.parts import PART_TYPES, part_model
from semmem.sim.scenes import random_scene

FAULTS = ("slip_lift", "slip_carry", "missed_release", "one_finger", "obstacle",
          "wrong_object", "out_of_reach")
EXPECTED_CAUSE = {"slip_lift": "slipped", "slip_carry": "slipped",
                  "missed_release": "missed_destination", "one_finger": "no_grasp",
                  "obstacle": "collision", "wrong_object": "wrong_object",
                  "out_of_reach": "unreachable"}


@cache
def parameters(individual: str) -> dict[str, float]:
    from sim_params import action_parameters

    return action_parameters(individual)


def fault_plan(fault: str, rng: np.random.Generator) -> FaultPlan | None:
    """The cell's fault plan for a fault of the cell (None for a fault of belief)."""
    if fault in ("slip_lift", "slip_carry"):
        phase = SkillPhase.LIFTING if fault == "slip_lift" else SkillPhase.CARRYING
        return FaultPlan.single(FaultKind.SLIP, phase)
    if fault == "missed_release":
        angle, reach = float(rng.uniform(-math.pi, math.pi)), float(rng.uniform(0.12, 0.2))
        return FaultPlan.single(FaultKind.MISSED_RELEASE, SkillPhase.RELEASING,
                                offset=(reach * math.cos(angle), reach * math.sin(angle), 0.0))
    if fault == "one_finger":
        return FaultPlan.single(FaultKind.ONE_FINGER, SkillPhase.CLOSING)
    if fault == "obstacle":
        dx, dy = rng.uniform(-0.02, 0.02, 2)
        return FaultPlan.single(FaultKind.OBSTACLE, SkillPhase.CARRYING,
                                offset=(float(dx), float(dy), 0.0))
    return None


def believed_target(fault: str, target: SceneObject, rng: np.random.Generator) -> SceneObject:
    """What memory holds of the part: the truth, or a wrong belief for the faults of belief."""
    if fault == "wrong_object":
        other = str(rng.choice([t for t in PART_TYPES if t != target.type]))
        return replace(target, type=other, dimensions=part_model(other).extents)
    if fault == "out_of_reach":
        if rng.random() < 0.5:
            position = (float(rng.uniform(0.75, 0.95)), target.position[1], target.position[2])
        else:
            side = 1.0 if rng.random() < 0.5 else -1.0
            position = (target.position[0], side * float(rng.uniform(0.75, 0.95)),
                        target.position[2])
        return replace(target, position=position)
    return target


def run_faulted(index: int, args: argparse.Namespace, colors: dict) -> dict:
    """One faulted pick in a seeded random scene."""
    from bench_pick import perceived

    seed = args.seed + 50000 + index
    rng = np.random.default_rng(seed)
    fault = FAULTS[index % len(FAULTS)]
    type_name = str(PART_TYPES[int(rng.integers(len(PART_TYPES)))])
    spec = random_scene(rng, 1 + int(rng.integers(0, 5)), first=type_name,
                        size_probability=args.size_probability)
    plan = fault_plan(fault, rng)
    cell = SimCell.from_scene(spec, seed=seed, colors=colors, faults=plan)
    try:
        record = cell.observe_ground_truth()[0]
        truth = perceived(record, f"{type_name.lower()}_1", rng, args.noise_mm, args.noise_yaw)
        target = believed_target(fault, truth, rng)
        believed_type = str(target.type)
        request = SkillRequest(action="pick", action_individual=f"pick_{believed_type.lower()}",
                               actor="yumi_1", target=target,
                               parameters=parameters(f"pick_{believed_type.lower()}"))
        outcome = PickSkill().run(cell, request)
        meant_in_bin = (cell.in_output_bin("obj_1") and believed_type == type_name)
        truly = meant_in_bin and all(h is None for h in cell.held.values())
        return {
            "fault": fault,
            "type": type_name,
            "seed": seed,
            "fired": plan is None or bool(plan.fired),
            "success": outcome.success,
            "cause": outcome.cause,
            "expected_cause": outcome.cause == EXPECTED_CAUSE[fault],
            "false_success": outcome.success and not truly,
            "wall": outcome.wall_time,
        }
    finally:
        cell.close()
