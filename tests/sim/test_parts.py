"""The part models: real dimensions, resting poses, spawning in a client."""

from __future__ import annotations

import math

import numpy as np
import pytest

from semmem.errors import SimulationError
from semmem.sim.parts import CONTAINER_TYPES, PART_TYPES, part_model

# Reference dimensions from the standards (ISO 4032, ISO 4762, ISO 4017, ISO 7089), metres.
M8_NUT_ACROSS_FLATS = 0.013
M8_NUT_HEIGHT = 0.0065
M8_WASHER_OUTER, M8_WASHER_THICKNESS = 0.016, 0.0016


def test_nut_has_m8_dimensions() -> None:
    model = part_model("Nut")
    assert model.extents[1] == pytest.approx(M8_NUT_ACROSS_FLATS, abs=1e-6)
    assert model.extents[0] == pytest.approx(M8_NUT_ACROSS_FLATS * 2 / math.sqrt(3), abs=1e-6)
    assert model.extents[2] == pytest.approx(M8_NUT_HEIGHT, abs=1e-6)
    assert 0.004 < model.mass < 0.007  # an M8 nut weighs about 5 g
    assert model.size_term == "small"


def test_washer_has_m8_dimensions() -> None:
    model = part_model("Washer")
    assert model.extents == pytest.approx((M8_WASHER_OUTER, M8_WASHER_OUTER, M8_WASHER_THICKNESS))
    assert 0.0015 < model.mass < 0.0022


@pytest.mark.parametrize("type_name", ["Screw", "Bolt"])
def test_fastener_rests_on_head_and_tip(type_name: str) -> None:
    model = part_model(type_name)
    head, shank = model.primitives
    head_low = head.body_points()[:, 2].min()
    tip_low = shank.body_points()[:, 2].min()
    assert head_low == pytest.approx(-model.extents[2] / 2, abs=1e-6)
    assert tip_low == pytest.approx(head_low, abs=1e-5)


@pytest.mark.parametrize(
    ("type_name", "size"), [("Screw", "big"), ("Bolt", "small"), ("Clip", "big"), ("Washer", "big")]
)
def test_size_variants_match_the_ontology_bound(type_name: str, size: str) -> None:
    assert part_model(type_name, size).size_term == size
    assert part_model(type_name, size).extents != part_model(type_name).extents


def test_containers_have_an_inside() -> None:
    for type_name in CONTAINER_TYPES:
        model = part_model(type_name)
        assert model.is_container
        assert model.container is not None
        assert all(i < e for i, e in zip(model.container.inner_extents, model.extents, strict=True))
    assert not any(part_model(t).is_container for t in PART_TYPES)


def test_unknown_object_is_a_solid_of_its_dimensions() -> None:
    model = part_model(None, shape="cylindrical", dimensions=(0.02, 0.02, 0.05))
    assert model.type_name == "NewObject"
    assert model.extents == pytest.approx((0.02, 0.02, 0.05), abs=1e-6)


def test_unknown_type_name_is_an_error_with_a_hint() -> None:
    with pytest.raises(SimulationError, match="Nutt") as info:
        part_model("Nutt")
    assert info.value.hint == "did you mean 'Nut'?"


def test_every_part_rests_where_it_was_put() -> None:
    p = pytest.importorskip("pybullet")
    from semmem.sim.parts import spawn_part, spawn_table

    client = p.connect(p.DIRECT)
    try:
        p.setTimeStep(1 / 1000, physicsClientId=client)
        p.setPhysicsEngineParameter(numSolverIterations=200, physicsClientId=client)
        p.setGravity(0, 0, -9.81, physicsClientId=client)
        spawn_table(client)
        bodies = {}
        for i, type_name in enumerate((*PART_TYPES, *CONTAINER_TYPES)):
            xy = (0.25 + 0.2 * (i % 4), -0.3 + 0.2 * (i // 4))
            bodies[type_name] = (xy, spawn_part(client, type_name, (0.5, 0.5, 0.5, 1), xy, 0.4))
        for _ in range(500):
            p.stepSimulation(physicsClientId=client)
        for type_name, (xy, body) in bodies.items():
            position, quat = p.getBasePositionAndOrientation(body, physicsClientId=client)
            model = part_model(type_name)
            assert np.allclose(position[:2], xy, atol=5e-4), type_name
            assert position[2] == pytest.approx(model.extents[2] / 2, abs=3e-4), type_name
            roll, pitch, _ = p.getEulerFromQuaternion(quat)
            assert abs(roll) < 0.01 and abs(pitch) < 0.01, type_name
    finally:
        p.disconnect(physicsClientId=client)
