"""The template database: descriptors of views rendered from the project's own part models.

Each template is one view of one part model (``semmem.sim.parts``) lying on the table at a
known position and yaw, seen by the cell's camera: its VFH-style histogram, footprint, CRH and
its points (centred on the part's body frame, for ICP). The database is built by rendering
(``build_templates``), saved as one ``.npz`` file, and carries a key made of the part models'
source, the camera and the descriptor version: ``load_or_build`` rebuilds it when that key
changes.
"""

from __future__ import annotations

import hashlib
import json
import math
import os
from collections.abc import Callable
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from semmem.errors import BadInputError
from semmem.perception.deps import require
from semmem.perception.descriptor import DESCRIPTOR_VERSION, Description, describe
from semmem.perception.frame import FloatArray, RGBDFrame
from semmem.perception.noise import CameraNoise
from semmem.perception.segmentation import Cluster, SegmentationConfig, TablePlane, segment

if TYPE_CHECKING:
    from semmem.sim.camera import CellCamera
    from semmem.sim.parts import PartModel

Progress = Callable[[int, int], None]

SMALL_GRID_X = (0.30, 0.39, 0.48, 0.57)
SMALL_GRID_Y = (-0.22, -0.11, 0.0, 0.11, 0.22)
LARGE_GRID = ((0.36, -0.16), (0.36, 0.16), (0.55, -0.16), (0.55, 0.16))
TEMPLATE_RGBA = (0.2, 0.3, 0.75, 1.0)
MAX_TEMPLATE_POINTS = 400
LARGE_EXTENT = 0.07
"""Models wider than this (metres) are rendered on the sparse grid of the containers."""
TEMPLATE_FORMAT = 3


@dataclass(frozen=True)
class TemplateDB:
    """All templates, as parallel arrays (one row per template).

    Attributes:
        types: ontology class local name of each template's part.
        variants: the part model's variant name.
        yaws: the part's yaw in the view, radians.
        positions: the part's x, y in the view.
        extents: the part model's bounding-box extents.
        symmetry: n-fold symmetry about z of the part (0 = full).
        histograms: VFH-style histograms.
        features: footprint long, short side and height, metres.
        crhs: camera-roll histograms.
        points: all templates' points, centred on their part's body frame (x, y).
        offsets: template i owns ``points[offsets[i]:offsets[i + 1]]``.
        key: what the database was built from (see ``template_key``).
        table_rgb: the table's median sRGB colour in the clean renders: the cell's white
            reference (``pipeline`` balances a frame's colours against it).
    """

    types: tuple[str, ...]
    variants: tuple[str, ...]
    yaws: FloatArray
    positions: FloatArray
    extents: FloatArray
    symmetry: NDArray[np.int64]
    histograms: NDArray[np.float32]
    features: NDArray[np.float32]
    crhs: NDArray[np.float32]
    points: NDArray[np.float32]
    offsets: NDArray[np.int64]
    key: str
    table_rgb: FloatArray

    def __len__(self) -> int:
        return len(self.types)

    def template_points(self, index: int) -> FloatArray:
        """The points of template ``index``, centred on its part's body frame."""
        return self.points[self.offsets[index]:self.offsets[index + 1]].astype(np.float64)

    def save(self, path: str | Path) -> None:
        """Write the database to one ``.npz`` file (atomically: write, then rename)."""
        target = Path(path)
        target.parent.mkdir(parents=True, exist_ok=True)
        tmp = target.with_suffix(".tmp.npz")
        np.savez_compressed(
            tmp, types=np.array(self.types), variants=np.array(self.variants), yaws=self.yaws,
            positions=self.positions, extents=self.extents, symmetry=self.symmetry,
            histograms=self.histograms, features=self.features, crhs=self.crhs,
            points=self.points, offsets=self.offsets, key=np.array(self.key),
            table_rgb=self.table_rgb)
        os.replace(tmp, target)

    @classmethod
    def load(cls, path: str | Path) -> TemplateDB:
        """Read a database written by ``save``.

        Raises:
            BadInputError: the file is missing or not a template database.
        """
        try:
            with np.load(path, allow_pickle=False) as data:
                return cls(
                    types=tuple(str(t) for t in data["types"]),
                    variants=tuple(str(v) for v in data["variants"]),
                    yaws=data["yaws"], positions=data["positions"], extents=data["extents"],
                    symmetry=data["symmetry"], histograms=data["histograms"],
                    features=data["features"], crhs=data["crhs"], points=data["points"],
                    offsets=data["offsets"], key=str(data["key"]),
                    table_rgb=data["table_rgb"])
        except (OSError, KeyError, ValueError) as exc:
            raise BadInputError(
                f"expected a template database (.npz written by build-templates) at {path}, "
                f"got: {exc}") from exc


def model_symmetry(model: PartModel) -> int:
    """The n-fold symmetry about z of a part model (0 for full rotational symmetry)."""
    pieces = model.primitives
    ex, ey, _ = model.extents
    if len(pieces) == 1:
        kind = pieces[0].kind
        if kind == "hexprism":
            return 6
        if kind in ("cylinder", "sphere"):
            return 0
        if kind == "box":
            return 4 if abs(ex - ey) < 1e-6 else 2
    if model.container is not None:
        return 4 if abs(ex - ey) < 1e-6 else 2
    return 1


def template_models(types: tuple[str, ...] | None = None) -> list[PartModel]:
    """The distinct part models (every size variant) of the given types, from the simulator."""
    from semmem.sim import parts

    names = types if types is not None else parts.PART_TYPES + parts.CONTAINER_TYPES
    models: list[PartModel] = []
    seen: set[str] = set()
    for name in names:
        for size in (None, "small", "big"):
            model = parts.part_model(name, size)
            if model.variant not in seen:
                seen.add(model.variant)
                models.append(model)
    return models


def models_key() -> str:
    """A hash of what a render of the part models shows: their pieces and the table's colour
    (not their mass or friction)."""
    from semmem.sim import parts

    shapes = [[m.type_name, repr(m.primitives), m.ring_hole] for m in template_models()]
    text = json.dumps({"models": shapes, "table": list(parts.TABLE_RGBA)})
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def template_key(camera: CellCamera, renders_per_model: int) -> str:
    """A hash of what a database depends on: part models, camera, descriptor, build grid."""
    text = json.dumps({"models": models_key(), "camera": asdict(camera),
                       "descriptor": DESCRIPTOR_VERSION, "renders": renders_per_model,
                       "noise": asdict(CameraNoise()), "noisy_copies": 1,
                       "format": TEMPLATE_FORMAT,
                       "grid": [SMALL_GRID_X, SMALL_GRID_Y, LARGE_GRID]}, sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:16]


def _match_cluster(clusters: list[Cluster], xy: tuple[float, float],
                   radius: float) -> Cluster | None:
    best, best_d = None, radius
    for cluster in clusters:
        c = cluster.points[:, :2].mean(axis=0)
        d = float(np.hypot(c[0] - xy[0], c[1] - xy[1]))
        if d < best_d:
            best, best_d = cluster, d
    return best


def _add_views(rows: dict[str, list[Any]], model: PartModel, sym: int,
               placed: list[tuple[tuple[float, float], float]], frame: RGBDFrame,
               cfg: SegmentationConfig, rng: np.random.Generator,
               radius: float) -> TablePlane:
    """Describe every placed part of one rendered frame and append its template rows.

    Returns:
        The frame's table plane.
    """
    plane, clusters, used = segment(frame, cfg, rng)
    for xy, yaw in placed:
        cluster = _match_cluster(clusters, xy, radius)
        if cluster is None:
            continue
        desc: Description = describe(cluster.points, cluster.heights, used.camera_position)
        local = desc.points - np.array([xy[0], xy[1], 0.0])
        keep = np.linspace(0, len(local) - 1, min(len(local), MAX_TEMPLATE_POINTS))
        rows["types"].append(model.type_name)
        rows["variants"].append(model.variant)
        rows["yaws"].append(yaw)
        rows["positions"].append(xy)
        rows["extents"].append(model.extents)
        rows["symmetry"].append(sym)
        rows["hist"].append(desc.histogram)
        rows["feat"].append(desc.footprint.as_features())
        rows["crh"].append(desc.crh)
        rows["points"].append(local[keep.astype(np.intp)])
    return plane


def build_templates(camera: CellCamera, *, renders_per_model: int = 3, seed: int = 0,
                    progress: Progress | None = None,
                    config: SegmentationConfig | None = None,
                    noisy_copies: int = 1,
                    models: list[PartModel] | None = None) -> TemplateDB:
    """Render every part model on a grid of positions and yaws and describe each view.

    Args:
        camera: the cell camera whose viewpoint the templates are for.
        renders_per_model: renders of each small model (each shows it at 20 positions);
            containers get four renders of four positions.
        seed: seed of the yaw offsets and the segmentation's subsample.
        progress: called with ``(done, total)`` after each render.
        config: segmentation thresholds.
        noisy_copies: views of every render that are also taken through the default
            ``CameraNoise`` (depth noise, colour jitter), so that a noisy sensor's views have
            templates of their own.
        models: the part models to render (default: every model of the cell's part and
            container types).

    Returns:
        The database.
    """
    p = require("pybullet")

    from semmem.sim import parts

    rng = np.random.default_rng(seed)
    cfg = config or SegmentationConfig()
    noise = CameraNoise()
    models = template_models() if models is None else models
    jobs: list[tuple[PartModel, list[tuple[float, float]], int]] = []
    for model in models:
        large = model.container is not None or max(model.extents[:2]) > LARGE_EXTENT
        grid = list(LARGE_GRID) if large else [(x, y) for x in SMALL_GRID_X for y in SMALL_GRID_Y]
        for _ in range(4 if large else renders_per_model):
            jobs.append((model, grid, model_symmetry(model)))
    names = ("types", "variants", "yaws", "positions", "extents", "symmetry", "hist", "feat",
             "crh", "points", "table")
    rows: dict[str, list[Any]] = {k: [] for k in names}
    golden = math.pi * (3.0 - math.sqrt(5.0))
    counter = 0
    client = p.connect(p.DIRECT)
    try:
        for done, (model, grid, sym) in enumerate(jobs, start=1):
            p.resetSimulation(physicsClientId=client)
            parts.spawn_table(client)
            placed = []
            for xy in grid:
                yaw = float((counter * golden + rng.uniform(0, 0.05)) % (2 * math.pi))
                counter += 1
                pos = (xy[0], xy[1], model.extents[2] / 2)
                parts.spawn_model(client, model, TEMPLATE_RGBA, pos, (0.0, 0.0, yaw))
                placed.append((xy, yaw))
            clean = camera.render(client)
            views = [clean] + [noise.apply(clean, rng) for _ in range(noisy_copies)]
            for k, frame in enumerate(views):
                plane = _add_views(rows, model, sym, placed, frame, cfg, rng,
                                   0.03 if len(grid) > 4 else 0.06)
                if k == 0:
                    rows["table"].append(plane.rgb)
            if progress is not None:
                progress(done, len(jobs))
    finally:
        p.disconnect(physicsClientId=client)
    sizes = [len(pts) for pts in rows["points"]]
    return TemplateDB(
        types=tuple(rows["types"]), variants=tuple(rows["variants"]),
        yaws=np.array(rows["yaws"]), positions=np.array(rows["positions"]),
        extents=np.array(rows["extents"]), symmetry=np.array(rows["symmetry"], dtype=np.int64),
        histograms=np.array(rows["hist"], dtype=np.float32),
        features=np.array(rows["feat"], dtype=np.float32),
        crhs=np.array(rows["crh"], dtype=np.float32),
        points=np.vstack(rows["points"]).astype(np.float32),
        offsets=np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64),
        key=template_key(camera, renders_per_model),
        table_rgb=np.median(np.array(rows["table"]), axis=0))


def default_cache_dir() -> Path:
    """Where built databases and weights are cached: ``$SEMMEM_CACHE_DIR`` or
    ``~/.cache/semmem/perception``."""
    env = os.environ.get("SEMMEM_CACHE_DIR")
    return Path(env) if env else Path.home() / ".cache" / "semmem" / "perception"


def load_or_build(camera: CellCamera, *, cache_dir: str | Path | None = None,
                  renders_per_model: int = 3, progress: Progress | None = None) -> TemplateDB:
    """The cached database for ``camera``, rebuilt when the models, camera or descriptor changed.

    Args:
        camera: the cell camera.
        cache_dir: the cache folder (``default_cache_dir()`` when None).
        renders_per_model: see ``build_templates``.
        progress: called with ``(done, total)`` while building.

    Returns:
        The database.
    """
    key = template_key(camera, renders_per_model)
    path = Path(cache_dir) if cache_dir is not None else default_cache_dir()
    file = path / f"templates-{key}.npz"
    if file.exists():
        db = TemplateDB.load(file)
        if db.key == key:
            return db
    db = build_templates(camera, renders_per_model=renders_per_model, progress=progress)
    db.save(file)
    return db
