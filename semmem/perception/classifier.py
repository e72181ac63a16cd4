"""A small learned classifier of object candidates (torch), trained on simulator renders.

The network sees a canonical, metric height map of a candidate — its points turned so that
the footprint's long side lies along x, binned into a ``GRID`` x ``GRID`` image whose scale is
at least 64 mm (larger objects are shrunk to fit, the scale being one of the inputs) — with an
occupancy channel, and four numbers: footprint long and short side, height and the scale.
It outputs the known types and ``unknown``. Training data are seeded synthetic layouts
(``semmem.perception.synthetic``) rendered in PyBullet, clean and through ``CameraNoise``;
labels come from the layout, which the training command knows because it placed the objects.
"""

from __future__ import annotations

import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from semmem.errors import BadInputError, MissingDependencyError
from semmem.perception.deps import require
from semmem.perception.descriptor import Description, describe
from semmem.perception.frame import FloatArray

if TYPE_CHECKING:
    from semmem.perception.knowledge import PerceptionKnowledge
    from semmem.sim.camera import CellCamera

GRID = 32
MIN_SCALE = 0.064
CLASSIFIER_VERSION = 1
SHIPPED_WEIGHTS = Path(__file__).parent / "data" / "classifier.pt"


def _torch() -> Any:
    try:
        import torch
    except ImportError as exc:  # pragma: no cover - depends on the installation
        raise MissingDependencyError("torch", "perception") from exc
    return torch


def canonical_input(desc: Description) -> tuple[np.ndarray, np.ndarray]:
    """The network's input of one description.

    Returns:
        ``(image, numbers)``: a ``(2, GRID, GRID)`` height map and occupancy, and
        ``[long, short, height, scale]`` as ``log(1 + value / 1 cm)``.
    """
    fp = desc.footprint
    c, s = math.cos(-fp.angle), math.sin(-fp.angle)
    rel = desc.points[:, :2] - np.array(fp.centre)
    local = rel @ np.array([[c, s], [-s, c]])
    scale = max(MIN_SCALE, 1.15 * fp.long_side)
    ij = np.floor((local / scale + 0.5) * GRID).astype(np.intp)
    ok = (ij >= 0).all(axis=1) & (ij < GRID).all(axis=1)
    image = np.zeros((2, GRID, GRID), dtype=np.float32)
    top = max(fp.height, 1e-4)
    np.maximum.at(image[0], (ij[ok, 1], ij[ok, 0]), (desc.heights[ok] / top).astype(np.float32))
    image[1][ij[ok, 1], ij[ok, 0]] = 1.0
    numbers = np.log1p(np.array([fp.long_side, fp.short_side, fp.height, scale]) / 0.01)
    return image, numbers.astype(np.float32)


def _network(classes: int) -> Any:
    torch = _torch()
    nn = torch.nn

    class PartNet(nn.Module):  # type: ignore[name-defined]
        """Three small convolutions on the height map, then two dense layers with the numbers."""

        def __init__(self) -> None:
            super().__init__()
            self.conv = nn.Sequential(
                nn.Conv2d(2, 16, 3, padding=1), nn.ReLU(), nn.MaxPool2d(2),
                nn.Conv2d(16, 32, 3, padding=1), nn.ReLU(), nn.MaxPool2d(2),
                nn.Conv2d(32, 32, 3, padding=1), nn.ReLU(), nn.AdaptiveAvgPool2d(4))
            self.head = nn.Sequential(nn.Linear(32 * 16 + 4, 64), nn.ReLU(),
                                      nn.Linear(64, classes))

        def forward(self, image: Any, numbers: Any) -> Any:
            return self.head(torch.cat([self.conv(image).flatten(1), numbers], dim=1))

    return PartNet()


@dataclass
class PartClassifier:
    """The trained network and its classes.

    Attributes:
        classes: class names, the known types and ``unknown``.
        network: the torch module.
        key: what it was trained for (part models, camera, version).
        metrics: training and validation figures.
    """

    classes: tuple[str, ...]
    network: Any
    key: str
    metrics: dict[str, float]

    def predict(self, descs: Sequence[Description]) -> FloatArray:
        """Class probabilities ``(len(descs), len(classes))``."""
        torch = _torch()
        inputs = [canonical_input(d) for d in descs]
        image = torch.from_numpy(np.stack([i for i, _ in inputs]))
        numbers = torch.from_numpy(np.stack([n for _, n in inputs]))
        self.network.eval()
        threads = torch.get_num_threads()
        torch.set_num_threads(1)  # a batch of a few 32 x 32 maps: threads only contend
        try:
            with torch.no_grad():
                probs = torch.softmax(self.network(image, numbers), dim=1)
        finally:
            torch.set_num_threads(threads)
        return np.asarray(probs.numpy(), dtype=np.float64)

    def save(self, path: str | Path) -> None:
        """Write the weights, classes and key (a small ``.pt`` file), through the output
        layer (``semmem.outputs``: whole or not at all, never over a memory's files)."""
        import io

        from semmem.outputs import write_output

        torch = _torch()
        buffer = io.BytesIO()
        torch.save({"state_dict": self.network.state_dict(), "classes": list(self.classes),
                    "key": self.key, "metrics": self.metrics}, buffer)
        write_output(path, buffer.getvalue(), what="classifier weights")

    @classmethod
    def load(cls, path: str | Path) -> PartClassifier:
        """Read weights written by ``save``.

        Raises:
            BadInputError: the file is not such a file.
        """
        torch = _torch()
        try:
            data = torch.load(path, map_location="cpu", weights_only=True)
            net = _network(len(data["classes"]))
            net.load_state_dict(data["state_dict"])
        except (OSError, KeyError, RuntimeError) as exc:
            raise BadInputError(
                f"expected classifier weights written by `semmem perception train` at {path}, "
                f"got: {exc}") from exc
        return cls(tuple(data["classes"]), net, str(data["key"]), dict(data["metrics"]))


def classifier_key(camera: CellCamera) -> str:
    """What trained weights depend on: the part models, the camera and this module's version."""
    import hashlib
    import json
    from dataclasses import asdict

    from semmem.perception.templates import models_key

    text = json.dumps({"models": models_key(), "camera": asdict(camera),
                       "version": CLASSIFIER_VERSION, "grid": GRID}, sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def find_weights(camera: CellCamera, cache_dir: str | Path | None = None) -> Path | None:
    """Weights trained for the current models and camera: cached first, then shipped."""
    from semmem.perception.templates import default_cache_dir

    key = classifier_key(camera)
    cached = (Path(cache_dir) if cache_dir else default_cache_dir()) / f"classifier-{key}.pt"
    for path in (cached, SHIPPED_WEIGHTS):
        if path.exists():
            try:
                if PartClassifier.load(path).key == key:
                    return path
            except BadInputError:
                continue
    return None


@dataclass(frozen=True)
class TrainingSet:
    """Inputs and labels rendered from synthetic layouts."""

    images: FloatArray
    numbers: FloatArray
    labels: np.ndarray
    classes: tuple[str, ...]


def render_training_set(knowledge: PerceptionKnowledge, camera: CellCamera, *, scenes: int,
                        seed: int, noisy_fraction: float = 0.5,
                        progress: Callable[[int, int], None] | None = None) -> TrainingSet:
    """Render seeded synthetic layouts and cut labelled candidates from them.

    Args:
        knowledge: colours and the known types.
        camera: the cell camera.
        scenes: layouts rendered.
        seed: seed of the layouts, noise and subsamples.
        noisy_fraction: share of the frames taken through ``CameraNoise``.
        progress: called with ``(done, total)`` after each scene.

    Returns:
        The training set.
    """
    p = require("pybullet")

    from semmem.perception.noise import CameraNoise
    from semmem.perception.segmentation import SegmentationConfig, segment
    from semmem.perception.synthetic import random_layout, spawn_layout
    from semmem.sim import parts

    rng = np.random.default_rng(seed)
    noise = CameraNoise()
    classes = (*sorted(parts.PART_TYPES + parts.CONTAINER_TYPES), "unknown")
    images, numbers, labels = [], [], []
    client = p.connect(p.DIRECT)
    try:
        for done in range(1, scenes + 1):
            p.resetSimulation(physicsClientId=client)
            types = list(parts.PART_TYPES)
            if rng.random() < 0.3:
                types = list(parts.CONTAINER_TYPES)
            layout = random_layout(rng, knowledge.colors, int(rng.integers(3, 8)), types,
                                   int(rng.integers(1, 4)), sizes=(None, "small", "big"))
            spawn_layout(client, layout)
            noisy = rng.random() < noisy_fraction
            frame = camera.render(client, light_direction=noise.light_direction(rng)
                                  if noisy else None)
            if noisy:
                frame = noise.apply(frame, rng)
            _, clusters, used = segment(frame, SegmentationConfig(), rng)
            for cluster in clusters:
                desc = describe(cluster.points, cluster.heights, used.camera_position)
                cx, cy = desc.footprint.centre
                near = min(layout, key=lambda o: math.hypot(o.x - cx, o.y - cy))
                if math.hypot(near.x - cx, near.y - cy) > 0.02:
                    continue
                image, nums = canonical_input(desc)
                images.append(image)
                numbers.append(nums)
                labels.append(classes.index(near.type if near.type else "unknown"))
            if progress is not None:
                progress(done, scenes)
    finally:
        p.disconnect(physicsClientId=client)
    return TrainingSet(np.stack(images), np.stack(numbers), np.array(labels, dtype=np.int64),
                       classes)


def train_classifier(data: TrainingSet, *, key: str, epochs: int = 40, seed: int = 0,
                     validation: float = 0.2,
                     progress: Callable[[int, int, float, float], None] | None = None
                     ) -> PartClassifier:
    """Train the network on a training set (seeded; the global torch RNG is left untouched).

    Args:
        data: inputs and labels.
        key: ``classifier_key`` of the camera and models the data came from.
        epochs: passes over the training share.
        seed: seed of the initial weights, split and batches.
        validation: share of samples held out for the validation accuracy.
        progress: called with ``(epoch, epochs, train loss, validation accuracy)``.

    Returns:
        The trained classifier; ``metrics`` holds the final figures.
    """
    torch = _torch()
    rng = np.random.default_rng(seed)
    order = rng.permutation(len(data.labels))
    n_val = int(len(order) * validation)
    val, train = order[:n_val], order[n_val:]
    images = torch.from_numpy(data.images)
    numbers = torch.from_numpy(data.numbers)
    labels = torch.from_numpy(data.labels)
    t0 = time.perf_counter()
    with torch.random.fork_rng():
        torch.manual_seed(seed)
        net = _network(len(data.classes))
        opt = torch.optim.Adam(net.parameters(), lr=2e-3, weight_decay=1e-4)
        loss_fn = torch.nn.CrossEntropyLoss()
        val_acc, loss_value = 0.0, 0.0
        for epoch in range(1, epochs + 1):
            net.train()
            perm = train[rng.permutation(len(train))]
            losses = []
            for start in range(0, len(perm), 64):
                idx = torch.from_numpy(perm[start:start + 64])
                img = images[idx]
                # augmentation: the footprint's long axis has no sign, nor its short one
                if rng.random() < 0.5:
                    img = torch.flip(img, dims=[3])
                if rng.random() < 0.5:
                    img = torch.flip(img, dims=[2])
                opt.zero_grad()
                loss = loss_fn(net(img, numbers[idx]), labels[idx])
                loss.backward()
                opt.step()
                losses.append(float(loss.detach()))
            loss_value = float(np.mean(losses))
            if n_val:
                net.eval()
                with torch.no_grad():
                    vi = torch.from_numpy(val)
                    pred = net(images[vi], numbers[vi]).argmax(dim=1)
                    val_acc = float((pred == labels[vi]).float().mean())
            if progress is not None:
                progress(epoch, epochs, loss_value, val_acc)
    metrics = {"train_loss": loss_value, "validation_accuracy": val_acc,
               "samples": float(len(data.labels)), "train_seconds": time.perf_counter() - t0}
    return PartClassifier(data.classes, net, key, metrics)
