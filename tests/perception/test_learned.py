"""Learned types in perception: an object the operator named is recognised as its type in the
next frames, at new poses, from its measured view and from the solid it was seen as; objects
of other sizes and specks stay unrecognised (a learned type needs evidence too)."""

from __future__ import annotations

import json
import math
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest

from semmem.errors import BadInputError
from semmem.perception.knowledge import PerceptionKnowledge
from semmem.perception.learned import learned_templates, measure, merge_templates
from semmem.perception.pipeline import Perceiver, PerceptionConfig
from semmem.perception.templates import TemplateDB
from semmem.records import Signature
from semmem.sim.camera import CellCamera
from semmem.view_format import MeasuredView

SOLID = ("cylindrical", (0.032, 0.032, 0.018))


def _spawn(client: int, objects: list[tuple[str | None, tuple[float, float, float] | None,
                                            float, float, float]]) -> None:
    """Table and objects: (shape or part type, dimensions or None, x, y, yaw)."""
    import pybullet as p

    from semmem.sim import parts

    p.resetSimulation(physicsClientId=client)
    parts.spawn_table(client)
    for what, dims, x, y, yaw in objects:
        model = (parts.part_model(None, shape=what, dimensions=dims) if dims is not None
                 else parts.part_model(what))
        parts.spawn_model(client, model, (0.9, 0.5, 0.1, 1.0), (x, y, model.extents[2] / 2),
                          (0.0, 0.0, yaw))


def _learner(perceiver: Perceiver, template_db: TemplateDB, camera: CellCamera,
             signatures: tuple[Signature, ...], cache: Path) -> Perceiver:
    extra = learned_templates(signatures, camera, cache_dir=cache)
    knowledge = replace(perceiver.knowledge, signatures=signatures)
    return Perceiver(knowledge, merge_templates(template_db, extra), None,
                     PerceptionConfig(fusion="descriptor", seed=0), camera)


def _signature(view: MeasuredView | None, shape: str,
               dims: tuple[float, float, float]) -> Signature:
    long_side, short_side = sorted(dims[:2], reverse=True)
    return Signature(name="signature_puck_1", type="Puck", long_side=long_side,
                     short_side=short_side, height=dims[2], color="orange", shape=shape,
                     view=view.to_json() if view is not None else None)


def _types_at(perceiver: Perceiver, client: int) -> dict[tuple[float, float], str | None]:
    frame = perceiver.camera.render(client)
    return {(round(o.position[0], 2), round(o.position[1], 2)): o.type
            for o in perceiver.perceive_frame(frame)}


@pytest.mark.slow
def test_a_type_named_once_is_recognised_at_new_poses_and_nothing_else_is(
        perceiver: Perceiver, template_db: TemplateDB, camera: CellCamera, client: int,
        tmp_path: Path) -> None:
    shape, dims = SOLID
    _spawn(client, [(shape, dims, 0.36, -0.12, 0.0), ("Nut", None, 0.45, 0.1, 0.3)])
    result = perceiver.perceive(camera.render(client))
    assert {o.type for o in result.objects} == {None, "Nut"}  # unknown before it is named
    seen = measure(perceiver, result, (0.36, -0.12))
    assert seen is not None and seen.shape == "cylindrical"
    assert seen.extents == pytest.approx(dims, abs=0.002)
    learner = _learner(perceiver, template_db, camera, (_signature(seen.view, shape, dims),),
                       tmp_path)
    rng = np.random.default_rng(3)
    for _ in range(3):
        x, y = float(rng.uniform(0.33, 0.55)), float(rng.uniform(-0.2, 0.2))
        other_y = -0.2 if y > 0 else 0.2
        _spawn(client, [(shape, dims, x, y, float(rng.uniform(-math.pi, math.pi))),
                        (shape, (0.045, 0.045, 0.018), 0.40, other_y, 0.0),  # another size
                        ("rectangular", (0.005, 0.005, 0.004), 0.52, other_y, 0.0),  # a speck
                        ("Washer", None, 0.58, 0.0, 0.0)])
        types = sorted(t or "-" for t in _types_at(learner, client).values())
        assert types == ["-", "Puck", "Washer"], types  # the speck is no object at all


@pytest.mark.slow
def test_a_signature_read_from_a_scene_record_is_recognised_too(
        perceiver: Perceiver, template_db: TemplateDB, camera: CellCamera, client: int,
        tmp_path: Path) -> None:
    dims = (0.030, 0.024, 0.014)
    learner = _learner(perceiver, template_db, camera,
                       (_signature(None, "rectangular", dims),), tmp_path)
    _spawn(client, [("rectangular", dims, 0.47, 0.08, 0.9), ("Nut", None, 0.36, -0.1, 0.0)])
    assert sorted(t or "-" for t in _types_at(learner, client).values()) == ["Nut", "Puck"]


def test_a_learned_type_takes_the_classifiers_unknown_probability(
        perceiver: Perceiver, template_db: TemplateDB, camera: CellCamera) -> None:
    class Net:
        classes = ("Nut", "unknown")

    fused = Perceiver(perceiver.knowledge, template_db, Net(),  # type: ignore[arg-type]
                      PerceptionConfig(fusion="product"), camera)
    probs = np.array([0.1, 0.9])
    assert fused.decide({"Nut": 0.5, "Puck": 0.05}, probs)[0] == "Puck"
    assert fused.decide({"Nut": 0.5, "Puck": 0.9}, probs)[0] is None  # too far: unknown


def test_measured_views_round_trip_and_bad_ones_are_refused() -> None:
    view = MeasuredView(yaw=0.5, position=(0.4, 0.1), extents=(0.03, 0.02, 0.01),
                        histogram=(0.01,) * 244, crh=(0.02,) * 90,
                        points=((0.001, 0.0, 0.01),) * 5)
    assert MeasuredView.from_json(view.to_json()) == view
    data = json.loads(view.to_json())
    for key, value, fragment in (("histogram", [0.1] * 3, "244"), ("format", "x", "format"),
                                 ("extents", [0, 1, 1], "positive"),
                                 ("points", [[1, 2, "x"]] * 3, "finite numbers"),
                                 ("yaw", [1], "one number")):
        with pytest.raises(BadInputError, match=fragment):
            MeasuredView.from_json(json.dumps({**data, key: value}))


def test_knowledge_reads_observed_signatures_from_an_ontology_file(tmp_path: Path) -> None:
    from semmem.memory.files import packaged_ontology

    base = PerceptionKnowledge.from_ontology_file(packaged_ontology())
    assert base.signatures == ()  # the part models' nominal signatures are not "observed"
