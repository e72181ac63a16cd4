"""The perception pipeline: RGB-D frame in, validated-ready ``PerceivedObject`` records out.

``Perceiver`` segments the frame, describes each candidate, recognises it against the
template database (and, when loaded, the learned classifier), estimates its pose on the
table, names its colour and size, and returns records with ``source="perception"``. It never
reads the simulator's ground truth: ``perceive_cell`` only renders the cell's camera.
"""

from __future__ import annotations

import math
import time
import warnings
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any, Literal

import numpy as np

from semmem.errors import BadInputError
from semmem.perception.colour import ColourNamer, srgb255_to_lab, srgb_to_linear
from semmem.perception.descriptor import Description, describe
from semmem.perception.evidence import EvidenceConfig, missing_evidence
from semmem.perception.frame import RGBDFrame
from semmem.perception.knowledge import PerceptionKnowledge
from semmem.perception.recognition import MatchConfig, PoseEstimate, TemplateMatcher
from semmem.perception.segmentation import Cluster, SegmentationConfig, TablePlane, segment
from semmem.perception.templates import TemplateDB, load_or_build
from semmem.records import PerceivedObject

if TYPE_CHECKING:
    from semmem.perception.accounting import Unseen
    from semmem.perception.classifier import PartClassifier
    from semmem.sim.camera import CellCamera

Fusion = Literal["descriptor", "classifier", "product"]


@dataclass(frozen=True)
class PerceptionConfig:
    """Settings of the pipeline.

    Attributes:
        segmentation: segmentation thresholds (``min_extent`` is raised from the models).
        match: template-matching weights and thresholds.
        fusion: how the type is decided: ``descriptor`` (nearest template only),
            ``classifier`` (the network only) or ``product`` (both probabilities multiplied;
            the default: in ``bench/bench_perception.py`` with 3 mm depth noise it kept
            every part and unknown solid right where each alone did not).
        temperature: scale turning template distances into probabilities.
        seed: seed of the pipeline's random draws (RANSAC subsample).
        position: where a recognised part's position comes from: ``box``, the centre of
            the seen points' bounding box along the part's own axes (the yaw from ICP), or
            ``icp``, the fitted template's body frame.
        white_balance: balance colours against the table, whose appearance in the clean
            template renders is the cell's white reference (undoes a sensor's gain and
            offset drift and a change of light).
        evidence: what a detection must show before it is given a part type (``evidence``).
    """

    segmentation: SegmentationConfig = field(default_factory=SegmentationConfig)
    match: MatchConfig = field(default_factory=MatchConfig)
    fusion: Fusion = "product"
    temperature: float = 0.1
    seed: int = 0
    position: Literal["box", "icp"] = "box"
    white_balance: bool = True
    evidence: EvidenceConfig = field(default_factory=EvidenceConfig)


@dataclass(frozen=True)
class Detection:
    """One perceived object with what led to it.

    Attributes:
        record: the record handed on.
        cluster: its pixels and points.
        description: its descriptor.
        template_distance: distance of the nearest template.
        template_type: type of the nearest template.
        classifier_type: the classifier's best class (``None`` = unknown), if it ran.
        pose: the ICP pose, for recognised parts.
        descriptor_s: seconds spent describing it.
        type_distances: the nearest template distance of every type.
        classifier_probs: the classifier's probabilities (its ``classes``), if it ran.
    """

    record: PerceivedObject
    cluster: Cluster
    description: Description
    template_distance: float
    template_type: str
    classifier_type: str | None
    pose: PoseEstimate | None
    descriptor_s: float
    type_distances: dict[str, float] = field(default_factory=dict)
    classifier_probs: np.ndarray | None = None


@dataclass(frozen=True)
class FrameResult:
    """Everything one frame gave.

    Attributes:
        detections: one per object, largest first.
        plane: the table plane.
        timings: seconds per stage (``segment``, ``describe``, ``match``, ``classify``,
            ``pose``, ``total``).
        frame: the frame the detections were cut from (depth-smoothed when noisy).
    """

    detections: tuple[Detection, ...]
    plane: TablePlane
    timings: dict[str, float]
    frame: RGBDFrame | None = None

    @property
    def objects(self) -> list[PerceivedObject]:
        """The records."""
        return [d.record for d in self.detections]


class Perceiver:
    """Perceives RGB-D frames.

    Args:
        knowledge: colours, sizes and types from the ontology.
        templates: the template database.
        classifier: the learned classifier, or None (then ``fusion`` must be ``descriptor``).
        config: pipeline settings.
        camera: the cell camera used by ``perceive_cell``.
    """

    def __init__(
        self,
        knowledge: PerceptionKnowledge,
        templates: TemplateDB,
        classifier: PartClassifier | None = None,
        config: PerceptionConfig | None = None,
        camera: CellCamera | None = None,
    ) -> None:
        from semmem.sim.camera import CellCamera

        self.knowledge = knowledge
        self.templates = templates
        self.classifier = classifier
        cfg = config or PerceptionConfig()
        if classifier is None and cfg.fusion != "descriptor":
            raise BadInputError(
                f"expected a classifier for fusion {cfg.fusion!r}, got none",
                hint="pass fusion='descriptor' or load weights (`semmem perception train`)")
        smallest = float(np.min(np.max(templates.extents[:, :2], axis=1)))
        seg = cfg.segmentation
        if seg.min_extent < 0.5 * smallest:
            from dataclasses import replace

            seg = replace(seg, min_extent=0.5 * smallest)
            cfg = replace(cfg, segmentation=seg)
        self.config = cfg
        self.camera = camera or CellCamera()
        self.matcher = TemplateMatcher(templates, cfg.match)
        kinds = np.array(templates.types)
        self._type_features = {t: templates.features[kinds == t].astype(np.float64)
                               for t in set(templates.types)}
        self.namer = ColourNamer(knowledge.colors)

    @classmethod
    def load(
        cls,
        knowledge: PerceptionKnowledge,
        *,
        config: PerceptionConfig | None = None,
        camera: CellCamera | None = None,
        cache_dir: str | Path | None = None,
        classifier: bool | str | Path = True,
        progress: Any = None,
    ) -> Perceiver:
        """Load (or build and cache) the template database and the classifier.

        Args:
            knowledge: from ``PerceptionKnowledge.from_ontology_file``.
            config: pipeline settings.
            camera: the cell camera (the default cell camera when None).
            cache_dir: where template databases are cached.
            classifier: True to load the shipped or cached classifier if one matches the
                models, False for none, or a weights file. Without weights the fusion falls
                back to ``descriptor`` (with a warning when weights were asked for).
            progress: called with ``(done, total)`` while templates are built.

        Returns:
            The perceiver.
        """
        from semmem.sim.camera import CellCamera

        cam = camera or CellCamera()
        db = load_or_build(cam, cache_dir=cache_dir, progress=progress)
        if knowledge.signatures:
            # types learned from named objects: their solids' views and the measured views
            from semmem.perception.learned import learned_templates, merge_templates

            db = merge_templates(db, learned_templates(knowledge.signatures, cam,
                                                       cache_dir=cache_dir, progress=progress))
        net = None
        if classifier is not False:
            from semmem.perception.classifier import PartClassifier, find_weights

            path = find_weights(cam, cache_dir) if classifier is True else Path(str(classifier))
            if path is not None:
                net = PartClassifier.load(path)
            else:
                warnings.warn(
                    "no classifier weights match the current part models; "
                    "perceiving with the template descriptor only "
                    "(run `semmem perception train`)",
                    stacklevel=2,
                )
        cfg = config or PerceptionConfig()
        if net is None and cfg.fusion != "descriptor":
            from dataclasses import replace

            cfg = replace(cfg, fusion="descriptor")
        return cls(knowledge, db, net, cfg, cam)

    def perceive_cell(
        self, cell: Any, *, light_direction: tuple[float, float, float] | None = None
    ) -> list[PerceivedObject]:
        """Render the cell's camera and perceive the frame.

        Args:
            cell: anything with a PyBullet ``client_id`` (``semmem.sim.cell.SimCell``).
            light_direction: direction towards the light, for robustness runs.
        """
        frame = self.camera.render(int(cell.client_id), light_direction=light_direction)
        return self.perceive_frame(frame)

    def perceive_points(
        self, points: np.ndarray, colours: np.ndarray | None = None
    ) -> list[PerceivedObject]:
        """Perceive a point cloud in the base frame, seen from the cell camera's viewpoint.

        Args:
            points: ``(N, 3)`` base-frame points.
            colours: ``(N, 3)`` sRGB 0..255, or None.
        """
        from semmem.perception.io import frame_from_points

        return self.perceive_frame(frame_from_points(points, colours, self.camera))

    def perceive_frame(self, frame: RGBDFrame) -> list[PerceivedObject]:
        """Perceive one RGB-D frame (see ``perceive``)."""
        return self.perceive(frame).objects

    def perceive(self, frame: RGBDFrame) -> FrameResult:
        """Perceive one frame, keeping the details and timings.

        Args:
            frame: the RGB-D frame.

        Returns:
            The detections, the table plane and per-stage timings.
        """
        t_start = time.perf_counter()
        timings = {"segment": 0.0, "describe": 0.0, "match": 0.0, "classify": 0.0, "pose": 0.0}
        rng = np.random.default_rng(self.config.seed)  # per frame: same frame, same records
        plane, clusters, used = segment(frame, self.config.segmentation, rng)
        t = time.perf_counter()
        timings["segment"] = t - t_start
        viewpoint = used.camera_position
        descs, desc_times = [], []
        for cluster in clusters:
            t0 = time.perf_counter()
            # what stands in a box or on a tray is described as if on the table
            points = (cluster.points if cluster.support_height == 0.0
                      else cluster.points - cluster.support_height * plane.normal)
            descs.append(describe(points, cluster.heights, viewpoint))
            desc_times.append(time.perf_counter() - t0)
        timings["describe"] = float(sum(desc_times))
        t = time.perf_counter()
        dists = [self.matcher.distances(d) for d in descs]
        matches = [self.matcher.match(d, dist) for d, dist in zip(descs, dists, strict=True)]
        timings["match"] = time.perf_counter() - t
        probs = None
        if self.classifier is not None:
            t = time.perf_counter()
            probs = self.classifier.predict(descs) if descs else None
            timings["classify"] = time.perf_counter() - t
        detections = []
        for i, (cluster, desc, match) in enumerate(zip(clusters, descs, matches, strict=True)):
            cls_probs = None if probs is None else probs[i]
            type_name, confidence = self.decide(match.type_distances, cls_probs)
            classifier_type = None
            if cls_probs is not None and self.classifier is not None:
                classifier_type = self.classifier.classes[int(np.argmax(cls_probs))]
                classifier_type = None if classifier_type == "unknown" else classifier_type
            pose, refused = None, None
            if type_name is not None:
                # what needs no pose is checked first: a pose is fitted (ICP, the slow step)
                # only for a detection that can still be of the type
                refused = self._evidence(cluster, desc, plane, used, type_name, None)
                if refused is None:
                    t = time.perf_counter()
                    pose = self.matcher.estimate_pose(desc, type_name, dists[i])
                    timings["pose"] += time.perf_counter() - t
                    refused = self._evidence(cluster, desc, plane, used, type_name, pose)
                if refused is not None:
                    type_name, pose = None, None
            record = self._record(
                cluster, desc, plane, type_name, confidence, pose, match.distance, viewpoint,
                colour_known=used.has_color, refused=refused)
            detections.append(
                Detection(
                    record=record,
                    cluster=cluster,
                    description=desc,
                    template_distance=match.distance,
                    template_type=match.type,
                    classifier_type=classifier_type,
                    pose=pose,
                    descriptor_s=desc_times[i],
                    type_distances=match.type_distances,
                    classifier_probs=cls_probs,
                )
            )
        timings["total"] = time.perf_counter() - t_start
        return FrameResult(detections=tuple(detections), plane=plane, timings=timings,
                           frame=used)

    def _evidence(self, cluster: Cluster, desc: Description, plane: TablePlane,
                  frame: RGBDFrame, type_name: str, pose: PoseEstimate | None) -> str | None:
        """Why the detection may not be of ``type_name`` (``evidence``), or None; with no
        pose, only what needs none is checked."""
        return missing_evidence(
            self.config.evidence, cluster=cluster, description=desc, plane=plane,
            camera_position=frame.camera_position, focal=frame.intrinsics.fx,
            expected=self._type_features[type_name], pose=pose,
            icp_points=self.config.match.icp_points)

    def unseen(self, stated: Sequence[PerceivedObject], result: FrameResult) -> list[Unseen]:
        """The stated objects (a scene file's) that no detection of ``result`` stands for,
        each with its reason (``accounting``)."""
        from semmem.perception.accounting import account
        from semmem.perception.segmentation import height_image
        from semmem.perception.workspace import workspace

        frame = result.frame
        if frame is None:
            raise BadInputError("expected a frame result from Perceiver.perceive, got one "
                                "without its frame")
        mask = workspace(frame, result.plane, height_image(frame, result.plane),
                         self.config.segmentation)
        return account(stated, result.objects,
                       [(d.cluster.rows, d.cluster.cols) for d in result.detections],
                       frame, mask)

    def decide(
        self,
        type_distances: dict[str, float],
        cls_probs: np.ndarray | None,
        fusion: Fusion | None = None,
    ) -> tuple[str | None, float]:
        """The type (None = unknown) and its probability.

        Template distances become probabilities by ``exp(-(d - d_min) / temperature)`` over
        the types and an ``unknown`` entry at ``unknown_distance``; the classifier gives its
        own (for a learned type, which it never saw, its ``unknown`` probability); ``product``
        multiplies the two and renormalises.

        Args:
            type_distances: nearest template distance of every type.
            cls_probs: the classifier's probabilities, or None.
            fusion: the rule (the configured one when None).
        """
        cfg = self.config
        rule = fusion or cfg.fusion
        names = [*type_distances, None]
        d = np.array([*type_distances.values(), cfg.match.unknown_distance])
        p_desc = np.exp(-(d - d.min()) / cfg.temperature)
        p_desc /= p_desc.sum()
        if cls_probs is None or rule == "descriptor":
            p = p_desc
        else:
            assert self.classifier is not None
            lookup = {c: float(cls_probs[j]) for j, c in enumerate(self.classifier.classes)}
            # a learned type is one the network never saw: to it, it is an unknown object,
            # so the descriptor alone decides between the learned type and unknown
            unseen = lookup.get("unknown", 0.0)
            p_cls = np.array([lookup.get(n if n is not None else "unknown", unseen)
                              for n in names])
            p_cls = np.maximum(p_cls, 1e-6)
            p = p_cls if rule == "classifier" else p_desc * p_cls
            p = p / p.sum()
        best = int(np.argmax(p))
        return names[best], float(p[best])

    def _record(
        self,
        cluster: Cluster,
        desc: Description,
        plane: TablePlane,
        type_name: str | None,
        confidence: float,
        pose: PoseEstimate | None,
        distance: float,
        viewpoint: np.ndarray,
        *,
        colour_known: bool = True,
        refused: str | None = None,
    ) -> PerceivedObject:
        fp = desc.footprint
        if pose is not None:
            x, y, yaw = pose.x, pose.y, pose.yaw
            height = float(self.templates.extents[pose.template][2])
            variant = self.templates.variants[pose.template]
        else:
            x, y = fp.centre
            yaw = fp.angle if fp.angle <= math.pi / 2 else fp.angle - math.pi
            height = fp.height
            variant = "unrecognised"
        c, s = math.cos(yaw), math.sin(yaw)
        axes = np.array([[c, -s], [s, c]])  # columns: the object's x and y in the base frame
        local = (desc.points[:, :2] - np.array([x, y])) @ axes
        lo, hi = local.min(axis=0), local.max(axis=0)
        dims = (float(hi[0] - lo[0]), float(hi[1] - lo[1]), float(fp.height))
        if self.config.position == "box" or pose is None:
            # the bounding-box centre of what is seen, along the object's own axes
            x, y = (np.array([x, y]) + axes @ ((lo + hi) / 2.0)).tolist()
        z_table = -(plane.offset + plane.normal[0] * x + plane.normal[1] * y) / plane.normal[2]
        colour = None
        if colour_known:
            sample = colour_sample(cluster, desc, viewpoint, plane.lab)
            if self.config.white_balance:
                sample = white_balance(sample, plane.rgb, self.templates.table_rgb)
            colour = self.namer.name(sample)[0]
        size = self.knowledge.size_term(max(dims))
        label = (
            f"{variant}, template distance {distance:.2f}"
            if type_name is not None
            else f"unrecognised object {dims[0] * 1000:.0f} x {dims[1] * 1000:.0f} x "
            f"{dims[2] * 1000:.0f} mm, template distance {distance:.2f}"
        )
        if refused is not None:
            label += f"; not typed: {refused}"
        if cluster.support_height > 0:
            label += f"; stands on a surface {cluster.support_height * 1000:.0f} mm high"
        z = float(z_table + cluster.support_height + height / 2)
        return PerceivedObject(
            position=(round(float(x), 5), round(float(y), 5), round(z, 5)),
            type=type_name,
            color=colour,
            size=size,
            orientation=(0.0, 0.0, round(float(yaw), 5)),
            dimensions=tuple(round(v, 5) for v in dims),  # type: ignore[arg-type]
            confidence=round(confidence, 4),
            label=label,
            source="perception",
        )


def white_balance(sample: np.ndarray, table_seen: np.ndarray,
                  table_reference: np.ndarray) -> np.ndarray:
    """Scale a colour per channel (in linear RGB) by the table's reference / seen colour.

    Args:
        sample: sRGB 0..255 to balance.
        table_seen: the table's sRGB in this frame.
        table_reference: the table's sRGB under the reference camera and light.

    Returns:
        The balanced sRGB 0..255.
    """
    lin = srgb_to_linear(np.asarray(sample, dtype=np.float64) / 255.0)
    seen = np.maximum(srgb_to_linear(np.asarray(table_seen) / 255.0), 1e-4)
    gain = srgb_to_linear(np.asarray(table_reference) / 255.0) / seen
    out = np.clip(lin * gain, 0.0, 1.0)
    return 255.0 * np.where(out <= 0.0031308, 12.92 * out, 1.055 * out ** (1 / 2.4) - 0.055)


def colour_sample(
    cluster: Cluster,
    desc: Description,
    viewpoint: np.ndarray,
    table_lab: np.ndarray,
    table_delta_e: float = 12.0,
) -> np.ndarray:
    """The colour of a cluster's best-lit surfaces that face the camera (sRGB 0..255).

    Points of the table's own colour (fringe pixels of a thin part) are left out unless
    nearly all are; faces seen at a grazing angle or turned from the light are darker in any
    rendering or photograph: of the points whose normal is within about 30 degrees of the
    viewing ray (all points when too few are), the brightest 30 % are taken and their median
    returned.
    """
    colours = cluster.colors[desc.index]
    off_table = np.linalg.norm(srgb255_to_lab(colours) - table_lab, axis=1) > table_delta_e
    keep = off_table if off_table.sum() >= max(5, 0.2 * len(colours)) else np.ones_like(off_table)
    view = viewpoint - desc.points
    view /= np.linalg.norm(view, axis=1)[:, None]
    facing = (np.einsum("ij,ij->i", desc.normals, view) > 0.85) & keep
    use = colours[facing] if facing.sum() >= 5 else colours[keep]
    luminance = use.mean(axis=1)
    bright = use[luminance >= np.percentile(luminance, 70)]
    return np.asarray(np.median(bright, axis=0))
