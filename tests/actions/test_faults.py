"""Faults while a skill runs: each pick that goes wrong ends ``failed`` with its cause, and the
scene graph is re-perceived afterwards, so memory holds where things really are.

The physical faults are injected by a ``FaultPlan`` given to the cell (``semmem.sim.faults``);
the faults of belief (the wrong object where memory says the part is, a pose out of reach) are
a memory that disagrees with the cell. Each test runs one instruction through a session in the
demo cell, observed through the simulator's object states (seconds each). The large sweep is
``bench/bench_pick.py --faults``.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from semmem.actions.registry import SkillRegistry
from semmem.dialogue.channels import NoInput
from semmem.memory.embedded import EmbeddedStore
from semmem.memory.scene_update import load_scene
from semmem.memory.validation import Validator
from semmem.records import PerceivedObject, SceneSpec
from semmem.session import RunResult, Session
from semmem.sim.faults import FaultKind, FaultPlan, SkillPhase
from semmem.sim.scenes import demo_scene

pybullet = pytest.importorskip("pybullet")
pytestmark = pytest.mark.slow  # each test runs a pick in a simulated cell (seconds)


def run_with(tmp_path: Path, validator: Validator, store: EmbeddedStore, instruction: str, *,
             faults: FaultPlan | None = None, belief: SceneSpec | None = None
             ) -> tuple[RunResult, list[PerceivedObject], EmbeddedStore]:
    """Run one instruction in the demo cell; memory starts from ``belief`` (default: what the
    cell shows). Returns the result, what the cell shows afterwards, and the store."""
    from semmem.execution import SimExecutor

    executor = SimExecutor(tmp_path / "cell.json", scene=demo_scene(),
                           fallback_scene=demo_scene(),
                           registry=SkillRegistry.from_entry_points(), faults=faults)
    try:
        load_scene(store, belief or executor.observe(), validator)
        result = Session(store, validator, NoInput(), executor=executor).run(instruction)
        truth = executor.cell.observe_ground_truth()
        if faults is not None:
            assert faults.fired == list(faults.faults), "the fault was injected"
    finally:
        executor.close()
    return result, truth, store


def assert_failed_and_reperceived(result: RunResult, truth: list[PerceivedObject],
                                  store: EmbeddedStore, cause: str) -> None:
    assert result.status == "failed", result.to_json()
    (step,) = result.steps
    assert step.executed and step.success is False and step.cause == cause, step.message
    assert any(line.startswith("re-perceived (simulator object states") for line in
               result.explanation)
    remembered = sorted((o.type, o.position) for o in store.scene_objects())
    seen = sorted((str(r.type), r.position) for r in truth)
    assert remembered == seen   # memory holds what the cell shows now


def nut_of(objects: list) -> tuple[float, float, float]:  # type: ignore[type-arg]
    (nut,) = [o.position for o in objects if o.type == "Nut"]
    return nut


def test_a_part_that_slips_while_carried_is_reported_as_slipped(
        tmp_path: Path, validator: Validator, store: EmbeddedStore) -> None:
    result, truth, store = run_with(tmp_path, validator, store, "pick the green nut",
                                    faults=FaultPlan.single(FaultKind.SLIP, SkillPhase.CARRYING))
    assert_failed_and_reperceived(result, truth, store, "slipped")
    assert nut_of(truth)[2] < 0.01                                    # it fell on the table
    names = {o.name for o in store.scene_objects()}
    assert "nut_1" in names                                           # and is still nut_1


def test_a_part_that_slips_while_lifted_is_reported_as_slipped(
        tmp_path: Path, validator: Validator, store: EmbeddedStore) -> None:
    result, truth, store = run_with(tmp_path, validator, store, "pick the green nut",
                                    faults=FaultPlan.single(FaultKind.SLIP, SkillPhase.LIFTING))
    assert_failed_and_reperceived(result, truth, store, "slipped")
    assert "while lifting" in (result.steps[0].message or "")


def test_a_release_beside_the_output_bin_is_a_missed_destination(
        tmp_path: Path, validator: Validator, store: EmbeddedStore) -> None:
    plan = FaultPlan.single(FaultKind.MISSED_RELEASE, SkillPhase.RELEASING,
                            offset=(0.0, 0.15, 0.0))
    result, truth, store = run_with(tmp_path, validator, store, "pick the green nut",
                                    faults=plan)
    assert_failed_and_reperceived(result, truth, store, "missed_destination")
    _, y, z = nut_of(truth)
    assert y > 0.08 and z < 0.01       # on the table beside the bin, and memory knows it


def test_a_grasp_felt_by_one_finger_only_is_no_grasp(
        tmp_path: Path, validator: Validator, store: EmbeddedStore) -> None:
    result, truth, store = run_with(tmp_path, validator, store, "pick the green nut",
                                    faults=FaultPlan.single(FaultKind.ONE_FINGER,
                                                            SkillPhase.CLOSING))
    assert_failed_and_reperceived(result, truth, store, "no_grasp")
    assert nut_of(truth)[2] < 0.01


def test_a_collision_on_the_way_to_the_bin_stops_the_arm(
        tmp_path: Path, validator: Validator, store: EmbeddedStore) -> None:
    result, truth, store = run_with(tmp_path, validator, store, "pick the green nut",
                                    faults=FaultPlan.single(FaultKind.OBSTACLE,
                                                            SkillPhase.CARRYING))
    assert_failed_and_reperceived(result, truth, store, "collision")
    assert "touched body" in (result.steps[0].message or "")
    # regression: the part stayed in the gripper and memory said held; it is set down
    assert not [r.label for r in truth if r.label and r.label.startswith("held by")]
    assert nut_of(truth)[2] < 0.02
    assert not any((o.label or "").startswith("held by") for o in store.scene_objects())


def test_the_wrong_object_where_memory_says_the_nut_is_is_put_back(
        tmp_path: Path, validator: Validator, store: EmbeddedStore) -> None:
    """Memory holds a stale scene: the nut where the screw lies (and no screw)."""
    cell = demo_scene()
    nut, screw, box = cell.objects
    stale = SceneSpec(objects=(PerceivedObject(position=screw.position, type="Nut",
                                               color="green", orientation=screw.orientation,
                                               dimensions=nut.dimensions), box),
                      origin="stale memory")
    result, truth, store = run_with(tmp_path, validator, store, "pick the nut", belief=stale)
    assert_failed_and_reperceived(result, truth, store, "wrong_object")
    seen = {str(r.type): r.position for r in truth}
    assert np.allclose(seen["Screw"][:2], screw.position[:2], atol=0.01)  # put back


def test_a_target_memory_places_out_of_reach_is_not_attempted(
        tmp_path: Path, validator: Validator, store: EmbeddedStore) -> None:
    """Memory holds the nut 85 cm away; it lies at 36 cm. Nothing moves; memory is corrected."""
    nut, screw, box = demo_scene().objects
    far = PerceivedObject(position=(0.85, 0.10, nut.position[2]), type="Nut", color="green",
                          dimensions=nut.dimensions)
    result, truth, store = run_with(tmp_path, validator, store, "pick the nut",
                                    belief=SceneSpec(objects=(far, screw, box), origin="stale"))
    assert_failed_and_reperceived(result, truth, store, "unreachable")
    assert np.allclose(nut_of(truth), nut.position, atol=2e-3)   # untouched
    assert {o.name: o.position[0] for o in store.scene_objects()}["nut_1"] == pytest.approx(
        0.36, abs=2e-3)


def test_a_fixed_post_felt_by_one_finger_only_is_no_grasp(
        tmp_path: Path, validator: Validator, store: EmbeddedStore) -> None:
    """Memory says a nut lies where a fixed post stands (it appears as the fingers close): the
    geared fingers cannot centre on it, one presses with 20 N, the other feels nothing."""
    nut, screw, box = demo_scene().objects
    post = (0.36, 0.20, 0.0)
    believed = PerceivedObject(position=(0.36, 0.20, nut.position[2]), type="Nut", color="green",
                               dimensions=nut.dimensions)
    plan = FaultPlan.single(FaultKind.OBSTACLE, SkillPhase.CLOSING, offset=post,
                            size=(0.008, 0.008, 0.03), absolute=True)
    result, truth, store = run_with(tmp_path, validator, store, "pick the nut", faults=plan,
                                    belief=SceneSpec(objects=(believed, screw, box)))
    assert_failed_and_reperceived(result, truth, store, "no_grasp")
    assert "the fingers closed on nothing" in (result.steps[0].message or "")
