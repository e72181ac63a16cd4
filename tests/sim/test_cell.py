"""The simulated cell: building from scenes, ground truth, saving and loading, snapshots."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from semmem.errors import SimulationError
from semmem.records import PerceivedObject, SceneSpec
from semmem.sim.cell import OUTPUT_BIN_CENTER, SimCell
from semmem.sim.colors import ontology_colors
from semmem.sim.scenes import WORK_AREA_X, WORK_AREA_Y, demo_scene, random_scene

pytest.importorskip("pybullet")

COLORS = ontology_colors()


def test_demo_cell_is_observed_as_built() -> None:
    with SimCell.from_scene(demo_scene(), colors=COLORS) as cell:
        seen = {r.type: r for r in cell.observe_ground_truth()}
        assert set(seen) == {"Nut", "Screw", "Box"}
        assert seen["Nut"].color == "green" and seen["Screw"].color == "blue"
        assert all(r.source == "sim_ground_truth" for r in seen.values())
        for record in demo_scene().objects:
            got = seen[str(record.type)]
            assert np.allclose(got.position, record.position, atol=1e-3)
            assert got.orientation[2] == pytest.approx(record.orientation[2], abs=0.01)
        assert cell.sim_time > 0.0


def test_colour_of_a_part_is_the_ontology_srgb() -> None:
    import pybullet as p

    with SimCell.from_scene(demo_scene(), colors=COLORS) as cell:
        nut = next(o for o in cell.objects.values() if o.type_name == "Nut")
        visual = p.getVisualShapeData(nut.body, physicsClientId=cell.client_id)[0]
        assert visual[7] == pytest.approx(COLORS["green"], abs=1e-6)  # #2D9B37


def test_unknown_record_becomes_a_solid_and_a_bad_colour_is_an_error() -> None:
    spec = SceneSpec(
        objects=(
            PerceivedObject(
                position=(0.4, 0.0, 0.02), shape="cylindrical", dimensions=(0.03, 0.03, 0.04)
            ),
        )
    )
    with SimCell.from_scene(spec, colors=COLORS) as cell:
        (record,) = cell.observe_ground_truth()
        assert record.type == "NewObject"
        assert record.dimensions == pytest.approx((0.03, 0.03, 0.04), abs=1e-4)
    bad = SceneSpec(objects=(PerceivedObject(position=(0.4, 0.0, 0.0), type="Nut", color="grene"),))
    with pytest.raises(SimulationError, match="grene") as info:
        SimCell.from_scene(bad, colors=COLORS)
    assert info.value.hint == "did you mean 'green'?"


def test_state_survives_save_and_load(tmp_path: Path) -> None:
    path = tmp_path / "cell.json"
    with SimCell.from_scene(
        random_scene(np.random.default_rng(5), 5), colors=COLORS, seed=5
    ) as cell:
        before = cell.observe_ground_truth()
        cell.save_state(path)
        time_before = cell.sim_time
        q_before = cell.robot.arm_q("r")
    with SimCell.load_state(path) as again:
        after = again.observe_ground_truth()
        assert [(r.type, r.color) for r in after] == [(r.type, r.color) for r in before]
        for a, b in zip(after, before, strict=True):
            assert np.allclose(a.position, b.position, atol=1e-5)
        assert again.sim_time == pytest.approx(time_before)
        assert np.allclose(again.robot.arm_q("r"), q_before, atol=1e-9)
        again.run(0.2)
        for a, b in zip(again.observe_ground_truth(), before, strict=True):
            assert np.allclose(a.position, b.position, atol=5e-4)


def test_load_state_rejects_other_files(tmp_path: Path) -> None:
    path = tmp_path / "x.json"
    path.write_text('{"format": "other"}')
    with pytest.raises(SimulationError, match="format"):
        SimCell.load_state(path)


def test_load_state_refuses_json_nested_too_deep(tmp_path: Path) -> None:
    path = tmp_path / "cell.json"
    path.write_text("[" * 100_000 + "]" * 100_000)
    with pytest.raises(SimulationError, match="saved cell"):
        SimCell.load_state(path)


@pytest.mark.parametrize("name", ["billion_laughs.owl", "xxe_file.owl", "truncated.owl"])
def test_colours_are_read_from_a_hostile_ontology_safely(name: str) -> None:
    from semmem.errors import OntologyError

    corpus = Path(__file__).parents[1] / "data" / "fuzz" / "ontology"
    with pytest.raises(OntologyError, match="expected a readable RDF/XML ontology"):
        ontology_colors(corpus / name)


def test_snapshot_is_a_png(tmp_path: Path) -> None:
    with SimCell.from_scene(demo_scene(), colors=COLORS) as cell:
        cell.snapshot(tmp_path / "cell.png", width=160, height=120)
    data = (tmp_path / "cell.png").read_bytes()
    assert data.startswith(b"\x89PNG\r\n\x1a\n") and len(data) > 500


def test_random_scene_is_seeded_and_inside_the_work_area() -> None:
    a = random_scene(np.random.default_rng(11), 8)
    b = random_scene(np.random.default_rng(11), 8)
    c = random_scene(np.random.default_rng(12), 8)
    assert a == b and a != c
    for record in a.objects:
        assert WORK_AREA_X[0] <= record.position[0] <= WORK_AREA_X[1]
        assert WORK_AREA_Y[0] <= record.position[1] <= WORK_AREA_Y[1]
    positions = np.array([r.position[:2] for r in a.objects])
    distances = np.linalg.norm(positions[:, None] - positions[None], axis=2) + np.eye(
        len(positions)
    )
    assert distances.min() > 0.03
    assert np.linalg.norm(positions - OUTPUT_BIN_CENTER, axis=1).min() > 0.1


def test_random_scene_can_fix_the_first_type() -> None:
    spec = random_scene(np.random.default_rng(0), 3, first="Washer")
    assert spec.objects[0].type == "Washer"
