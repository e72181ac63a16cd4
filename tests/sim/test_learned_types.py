"""The simulated cell builds every type the memory knows: a learned type as the solid it was
seen as, else as its nearest ancestor with a model, else as a 30 mm solid; nothing learned
makes the cell refuse to start, and a saved cell comes back the same."""

from __future__ import annotations

from pathlib import Path

import pytest

from semmem.errors import SimulationError
from semmem.execution import buildable_scene
from semmem.learning.learner import Learner, new_type
from semmem.memory.changes import Learning
from semmem.memory.embedded import EmbeddedStore
from semmem.memory.validation import Validator
from semmem.records import PerceivedObject, SceneSpec, Signature
from semmem.sim.parts import part_model


def test_a_learned_type_is_the_solid_it_was_seen_as_or_its_stand_in() -> None:
    seen = part_model("Sprocket", shape="cylindrical", dimensions=(0.03, 0.03, 0.01))
    assert seen.type_name == "Sprocket" and seen.extents == pytest.approx((0.03, 0.03, 0.01))
    like_nut = part_model("Gadget", stand_in="Nut")
    assert like_nut.type_name == "Gadget" and like_nut.extents == part_model("Nut").extents
    with pytest.raises(SimulationError, match="Gadget"):
        part_model("Gadget")


def _learned(store: EmbeddedStore, validator: Validator) -> None:
    sprocket = new_type("sprocket", "Sprocket", "Part")
    signature = Signature(name="signature_sprocket_1", type="Sprocket", long_side=0.028,
                          short_side=0.026, height=0.012, color="orange", shape="cylindrical")
    Learner(store, validator).commit(Learning(
        classes=(sprocket, new_type("gadget", "Gadget", "Nut"), new_type("widget", "Widget",
                                                                          "Part")),
        signatures=(signature,)))


def test_every_learned_type_of_a_scene_is_buildable(store: EmbeddedStore,
                                                    validator: Validator) -> None:
    _learned(store, validator)
    spec = SceneSpec(objects=tuple(
        PerceivedObject(position=(0.35 + 0.07 * k, 0.1, 0.01), type=t)
        for k, t in enumerate(("Sprocket", "Gadget", "Widget", "Nut"))))
    built, stand_ins = buildable_scene(spec, store.vocabulary())
    assert stand_ins == {"Gadget": "Nut"}
    dims = [r.dimensions for r in built.objects]
    assert dims[0] == (0.028, 0.026, 0.012) and built.objects[0].shape == "cylindrical"
    assert dims[1] is None  # built as a nut
    assert dims[2] == (0.03, 0.03, 0.03) and dims[3] is None


@pytest.mark.slow
def test_the_cell_starts_with_learned_types_and_saves_them(
        store: EmbeddedStore, validator: Validator, tmp_path: Path) -> None:
    pytest.importorskip("pybullet")
    from semmem.sim.cell import SimCell

    _learned(store, validator)
    spec = SceneSpec(objects=tuple(
        PerceivedObject(position=(0.35 + 0.07 * k, 0.1, 0.01), type=t)
        for k, t in enumerate(("Sprocket", "Gadget", "Widget"))))
    built, stand_ins = buildable_scene(spec, store.vocabulary())
    with SimCell.from_scene(built, stand_ins=stand_ins) as cell:
        truth = {r.type: r.dimensions for r in cell.observe_ground_truth()}
        cell.save_state(tmp_path / "cell.json")
    assert truth["Gadget"] == pytest.approx(part_model("Nut").extents, abs=1e-4)
    seen_as = part_model("Sprocket", shape="cylindrical", dimensions=(0.028, 0.026, 0.012))
    assert truth["Sprocket"] == pytest.approx(seen_as.extents, abs=1e-4)  # a cylinder, 26 mm
    with SimCell.load_state(tmp_path / "cell.json") as again:
        assert {r.type: r.dimensions for r in again.observe_ground_truth()} == truth
        assert again.objects["obj_2"].built_as == "Nut"
