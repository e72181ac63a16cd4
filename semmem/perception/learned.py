"""Learned types in perception: what the camera measured of a named object, and the templates
that let the next frame recognise its type.

When the operator names an object the camera saw (a new type, or an existing one the
templates did not recognise), ``measure`` keeps its measured view (``semmem.view_format``)
and estimates its shape by analysis by synthesis: the solid of each candidate shape, with the
measured extents, is rendered where the object lies, and the one whose description is nearest
wins. Memory stores both in the type's recognition signature.

``learned_templates`` turns the signatures of every learned type into template rows, so that
the matcher, the fusion and the evidence rules treat a learned type as they treat a part
model: the rendered views of the solid the type was seen as (its median extents and most
frequent shape over its examples, on the template grid, cached by geometry) and each measured
view itself. More examples refine the geometry and add views. A learned type then needs the
evidence of ``evidence`` like any part: a speck or an object of another size is not it.
"""

from __future__ import annotations

import hashlib
import json
import math
from collections.abc import Callable, Sequence
from dataclasses import asdict, dataclass
from pathlib import Path
from typing import TYPE_CHECKING

import numpy as np

from semmem.errors import BadInputError
from semmem.perception.deps import require
from semmem.perception.descriptor import DESCRIPTOR_VERSION, Description, describe, subsample
from semmem.perception.segmentation import SegmentationConfig, segment
from semmem.perception.templates import (
    TEMPLATE_FORMAT,
    TEMPLATE_RGBA,
    TemplateDB,
    build_templates,
    default_cache_dir,
    model_symmetry,
)
from semmem.records import Signature, seen_geometry
from semmem.view_format import MeasuredView

if TYPE_CHECKING:
    from semmem.perception.pipeline import Detection, FrameResult, Perceiver
    from semmem.sim.camera import CellCamera
    from semmem.sim.parts import PartModel

CANDIDATE_SHAPES = ("rectangular", "cylindrical", "spherical", "hexagonal")
VIEW_POINTS = 160
LEARNED_FORMAT = 1


@dataclass(frozen=True)
class Measurement:
    """What the camera measured of one object just now.

    Attributes:
        view: the measured view.
        shape: the shape term estimated for it.
        extents: its extents along its own axes and its height, metres.
    """

    view: MeasuredView
    shape: str
    extents: tuple[float, float, float]


def nearest_detection(result: FrameResult, position: Sequence[float],
                      radius: float = 0.02) -> Detection | None:
    """The detection whose record lies nearest ``position`` (x, y) within ``radius``."""
    best, best_d = None, radius
    for detection in result.detections:
        rx, ry = detection.record.position[:2]
        d = math.hypot(rx - float(position[0]), ry - float(position[1]))
        if d <= best_d:
            best, best_d = detection, d
    return best


def view_of(detection: Detection) -> MeasuredView:
    """The measured view of a detection (points as the template database keeps them)."""
    record = detection.record
    desc = detection.description
    x, y = float(record.position[0]), float(record.position[1])
    keep = subsample(desc.points, VIEW_POINTS)
    local = desc.points[keep] - np.array([x, y, 0.0])
    dims = record.dimensions or (desc.footprint.long_side, desc.footprint.short_side,
                                 desc.footprint.height)
    return MeasuredView(
        yaw=float(record.orientation[2]), position=(x, y),
        extents=(float(dims[0]), float(dims[1]), float(dims[2])),
        histogram=tuple(float(v) for v in desc.histogram),
        crh=tuple(float(v) for v in desc.crh),
        points=tuple((float(p[0]), float(p[1]), float(p[2])) for p in local))


def measure(perceiver: Perceiver, result: FrameResult, position: Sequence[float],
            radius: float = 0.02) -> Measurement | None:
    """Measure the object perceived at ``position`` in ``result``: its view and its shape.

    Returns:
        None when no detection lies there.
    """
    detection = nearest_detection(result, position, radius)
    if detection is None:
        return None
    view = view_of(detection)
    shape = estimate_shape(perceiver, detection)
    return Measurement(view=view, shape=shape, extents=view.extents)


def estimate_shape(perceiver: Perceiver, detection: Detection,
                   shapes: Sequence[str] = CANDIDATE_SHAPES) -> str:
    """The shape term whose solid, rendered with the detection's extents where it lies,
    looks most like it (its histogram of surface normals is nearest)."""
    from semmem.sim import parts

    p = require("pybullet")
    record = detection.record
    dims = record.dimensions or (0.03, 0.03, 0.03)
    x, y = float(record.position[0]), float(record.position[1])
    yaw = float(record.orientation[2])
    scores: dict[str, float] = {}
    client = p.connect(p.DIRECT)
    try:
        for shape in shapes:
            model = parts.learned_solid("Shape", shape, dims)
            p.resetSimulation(physicsClientId=client)
            parts.spawn_table(client)
            parts.spawn_model(client, model, TEMPLATE_RGBA, (x, y, model.extents[2] / 2),
                              (0.0, 0.0, yaw))
            frame = perceiver.camera.render(client)
            rendered = _described_at(frame, (x, y), np.random.default_rng(0))
            if rendered is not None:
                scores[shape] = _distance(detection.description, rendered)
    finally:
        p.disconnect(physicsClientId=client)
    if not scores:
        return "rectangular"
    return min(scores, key=lambda s: (scores[s], shapes.index(s)))


def _described_at(frame: object, xy: tuple[float, float],
                  rng: np.random.Generator) -> Description | None:
    _plane, clusters, used = segment(frame, SegmentationConfig(), rng)  # type: ignore[arg-type]
    best, best_d = None, 0.03
    for cluster in clusters:
        cx, cy = cluster.points[:, :2].mean(axis=0)
        d = math.hypot(cx - xy[0], cy - xy[1])
        if d < best_d:
            best, best_d = cluster, d
    if best is None:
        return None
    return describe(best.points, best.heights, used.camera_position)


def _distance(a: Description, b: Description) -> float:
    """How unlike two views' shapes are: the L1 distance of their VFH-style histograms (the
    solids are built with the measured extents, so their footprints say nothing more)."""
    return float(np.abs(a.histogram - b.histogram).sum())


# ---------------------------------------------------------------------- templates
def learned_geometry(signatures: Sequence[Signature]) -> tuple[str, tuple[float, float, float]]:
    """The shape and extents a type was seen with over its examples (``seen_geometry``; a
    shape no solid has is rendered as a box, as the simulated cell builds it)."""
    shape, dims = seen_geometry(signatures)
    return (shape if shape in CANDIDATE_SHAPES else "rectangular"), dims


def learned_models(signatures: Sequence[Signature]) -> list[PartModel]:
    """One solid per type of ``signatures``, of the geometry it was seen with."""
    from semmem.sim import parts

    by_type: dict[str, list[Signature]] = {}
    for sig in signatures:
        by_type.setdefault(sig.type, []).append(sig)
    models = []
    for type_name in sorted(by_type):
        shape, dims = learned_geometry(by_type[type_name])
        models.append(parts.learned_solid(type_name, shape, dims))
    return models


def view_templates(signatures: Sequence[Signature]) -> TemplateDB | None:
    """Template rows of the measured views of ``signatures`` (those that have a valid one)."""
    rows: dict[str, list[object]] = {k: [] for k in ("types", "variants", "yaws", "positions",
                                                     "extents", "symmetry", "hist", "feat",
                                                     "crh", "points")}
    for sig in signatures:
        if sig.view is None:
            continue
        try:
            view = MeasuredView.from_json(sig.view)
        except BadInputError:
            continue  # a hand-edited signature: its numbers still count, its view not
        from semmem.sim import parts

        shape = sig.shape if sig.shape in CANDIDATE_SHAPES else "rectangular"
        sym = model_symmetry(parts.learned_solid(sig.type, shape, view.extents))
        rows["types"].append(sig.type)
        rows["variants"].append(f"observed view ({sig.name})")
        rows["yaws"].append(view.yaw)
        rows["positions"].append(view.position)
        rows["extents"].append(view.extents)
        rows["symmetry"].append(sym)
        rows["hist"].append(view.histogram)
        rows["feat"].append(sig.features)
        rows["crh"].append(view.crh)
        rows["points"].append(np.array(view.points, dtype=np.float32))
    if not rows["types"]:
        return None
    return _db(rows, key="views")


def learned_templates(signatures: Sequence[Signature], camera: CellCamera, *,
                      cache_dir: str | Path | None = None,
                      progress: Callable[[int, int], None] | None = None) -> TemplateDB | None:
    """The template rows of every learned type: rendered views of the solids the types were
    seen as (cached by geometry), and the measured views themselves.

    Returns:
        None when ``signatures`` is empty.
    """
    if not signatures:
        return None
    models = learned_models(signatures)
    key = _geometry_key(models, camera)
    folder = Path(cache_dir) if cache_dir is not None else default_cache_dir()
    file = folder / f"learned-{key}.npz"
    rendered = None
    if file.exists():
        try:
            rendered = TemplateDB.load(file)
        except BadInputError:
            rendered = None
    if rendered is None or rendered.key != key:
        rendered = build_templates(camera, models=models, progress=progress)
        rendered = _rekeyed(rendered, key)
        rendered.save(file)
    views = view_templates(signatures)
    return rendered if views is None else merge_templates(rendered, views)


def merge_templates(base: TemplateDB, extra: TemplateDB | None) -> TemplateDB:
    """One database of the rows of both (``base``'s key and table colour)."""
    if extra is None or not len(extra):
        return base
    offsets = np.concatenate([base.offsets, extra.offsets[1:] + base.offsets[-1]])
    return TemplateDB(
        types=base.types + extra.types, variants=base.variants + extra.variants,
        yaws=np.concatenate([base.yaws, extra.yaws]),
        positions=np.concatenate([base.positions, extra.positions]),
        extents=np.concatenate([base.extents, extra.extents]),
        symmetry=np.concatenate([base.symmetry, extra.symmetry]).astype(np.int64),
        histograms=np.concatenate([base.histograms, extra.histograms]).astype(np.float32),
        features=np.concatenate([base.features, extra.features]).astype(np.float32),
        crhs=np.concatenate([base.crhs, extra.crhs]).astype(np.float32),
        points=np.concatenate([base.points, extra.points]).astype(np.float32),
        offsets=offsets.astype(np.int64), key=base.key, table_rgb=base.table_rgb)


def _db(rows: dict[str, list[object]], key: str) -> TemplateDB:
    sizes = [len(p) for p in rows["points"]]  # type: ignore[arg-type]
    return TemplateDB(
        types=tuple(str(t) for t in rows["types"]),
        variants=tuple(str(v) for v in rows["variants"]),
        yaws=np.array(rows["yaws"], dtype=np.float64),
        positions=np.array(rows["positions"], dtype=np.float64),
        extents=np.array(rows["extents"], dtype=np.float64),
        symmetry=np.array(rows["symmetry"], dtype=np.int64),
        histograms=np.array(rows["hist"], dtype=np.float32),
        features=np.array(rows["feat"], dtype=np.float32),
        crhs=np.array(rows["crh"], dtype=np.float32),
        points=np.vstack([np.asarray(p) for p in rows["points"]]).astype(np.float32),
        offsets=np.concatenate([[0], np.cumsum(sizes)]).astype(np.int64), key=key,
        table_rgb=np.zeros(3))


def _rekeyed(db: TemplateDB, key: str) -> TemplateDB:
    from dataclasses import replace

    return replace(db, key=key)


def _geometry_key(models: Sequence[PartModel], camera: CellCamera) -> str:
    text = json.dumps({"models": [[m.type_name, repr(m.primitives)] for m in models],
                       "camera": asdict(camera), "descriptor": DESCRIPTOR_VERSION,
                       "format": [TEMPLATE_FORMAT, LEARNED_FORMAT]}, sort_keys=True)
    return hashlib.sha256(text.encode()).hexdigest()[:16]
