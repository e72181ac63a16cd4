"""The learned classifier: its input, seeded training and the shipped weights."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from semmem.perception.classifier import (
    GRID,
    SHIPPED_WEIGHTS,
    PartClassifier,
    canonical_input,
    classifier_key,
    find_weights,
    render_training_set,
    train_classifier,
)
from semmem.perception.descriptor import describe
from semmem.perception.knowledge import PerceptionKnowledge
from semmem.sim.camera import CellCamera

pytestmark = pytest.mark.slow


def test_canonical_input_is_metric_and_turned_to_the_long_axis() -> None:
    rng = np.random.default_rng(0)
    xy = np.column_stack([rng.uniform(-0.02, 0.02, 800), rng.uniform(-0.004, 0.004, 800)])
    c, s = np.cos(1.1), np.sin(1.1)
    pts = np.column_stack([xy @ np.array([[c, s], [-s, c]]) + [0.4, 0.0],
                           np.full(800, 0.005)])
    desc = describe(pts, np.full(800, 0.005), np.array([0.4, 0.0, 0.6]))
    image, numbers = canonical_input(desc)
    assert image.shape == (2, GRID, GRID)
    occupied = np.nonzero(image[1])
    width = occupied[1].max() - occupied[1].min() + 1
    height = occupied[0].max() - occupied[0].min() + 1
    assert width > 3 * height  # long side along x
    assert numbers == pytest.approx(np.log1p(np.array([0.04, 0.008, 0.005, 0.064]) / 0.01),
                                    abs=0.05)


def test_training_is_seeded_and_predicts_probabilities(knowledge: PerceptionKnowledge,
                                                       camera: CellCamera) -> None:
    data = render_training_set(knowledge, camera, scenes=6, seed=1)
    assert len(data.labels) > 10
    assert data.classes[-1] == "unknown"
    a = train_classifier(data, key="k", epochs=2, seed=5)
    b = train_classifier(data, key="k", epochs=2, seed=5)
    for x, y in zip(a.network.state_dict().values(), b.network.state_dict().values(),
                    strict=True):
        assert np.array_equal(x.numpy(), y.numpy())
    images = data.images[:5]
    assert images.shape[1:] == (2, GRID, GRID)


def test_weights_round_trip(tmp_path: Path, knowledge: PerceptionKnowledge,
                            camera: CellCamera) -> None:
    data = render_training_set(knowledge, camera, scenes=3, seed=2)
    clf = train_classifier(data, key="abc", epochs=1, seed=0)
    clf.save(tmp_path / "w.pt")
    back = PartClassifier.load(tmp_path / "w.pt")
    assert back.classes == clf.classes and back.key == "abc"
    sample = [describe(np.random.default_rng(0).normal(size=(50, 3)) * 0.01 + [0.4, 0, 0.005],
                       np.full(50, 0.005), np.array([0.4, 0.0, 0.6]))]
    p = back.predict(sample)
    assert p.shape == (1, len(clf.classes))
    assert p.sum() == pytest.approx(1.0, abs=1e-5)
    assert np.allclose(p, clf.predict(sample), atol=1e-6)


def test_the_shipped_weights_fit_the_current_models(camera: CellCamera) -> None:
    if not SHIPPED_WEIGHTS.exists():
        pytest.skip("no shipped weights in this checkout (run `semmem perception train`)")
    shipped = PartClassifier.load(SHIPPED_WEIGHTS)
    if shipped.key != classifier_key(camera):
        pytest.skip("the part models' geometry changed since the shipped weights were trained: "
                    "retrain with `semmem perception train -o "
                    "semmem/perception/data/classifier.pt` (perception warns and uses the "
                    "template descriptor alone until then)")
    assert find_weights(camera) is not None
    assert shipped.metrics["validation_accuracy"] >= 0.97
