"""Recognition and pose by the paper's pipeline: nearest template, roll from CRH, ICP.

A cluster's description is compared with every template: the L1 distance of the VFH-style
histograms (scaled to 0..1) weighted by ``hist_weight``, plus the mean relative difference of
the metric footprint and height. The nearest template names the type and the viewpoint (its
yaw); candidate rolls come from correlating the CRHs and are refined by planar ICP of the
template's points onto the cluster. A cluster whose nearest template is farther than
``unknown_distance`` is not any known part.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from semmem.perception.deps import require
from semmem.perception.descriptor import Description, footprint, roll_candidates
from semmem.perception.pose import PlanarFit, icp_planar, wrap_angle
from semmem.perception.templates import TemplateDB


@dataclass(frozen=True)
class MatchConfig:
    """Weights and thresholds of template matching.

    Attributes:
        hist_weight: weight of the histogram distance against the footprint distance.
        shape_abs_tol: absolute tolerance of footprint and height, metres.
        shape_rel_tol: relative tolerance of footprint and height.
        unknown_distance: a nearest distance above this is an unrecognised object.
        pose_templates: templates of the winning type tried for the pose.
        roll_peaks: CRH peaks tried per template (each also turned by half a turn).
        icp_points: template points used by ICP.
        coarse_iterations: ICP iterations of the best-scoring starts.
        coarse_starts: how many starts (template, roll), ranked by their fit before any
            iteration, get ``coarse_iterations``.
        fine_iterations: ICP iterations of the best start.
        half_turn_check: settle the half-turn of a part without symmetry (clip, screw,
            bolt) by its profile along the long axis (``_half_turn``).
        score_points: observed points used to score a fit from the observation's side.
        start_separation: starts closer than this (radians, modulo the part's symmetry) to
            one already tried are skipped.
    """

    hist_weight: float = 0.5
    shape_abs_tol: float = 0.0015
    shape_rel_tol: float = 0.08
    unknown_distance: float = 0.6
    pose_templates: int = 1
    roll_peaks: int = 2
    icp_points: int = 128
    coarse_iterations: int = 4
    coarse_starts: int = 3
    score_points: int = 250
    start_separation: float = 0.15
    fine_iterations: int = 12
    half_turn_check: bool = True


@dataclass(frozen=True)
class TemplateMatch:
    """The outcome of matching one description.

    Attributes:
        index: the nearest template.
        type: its type.
        distance: its distance.
        type_distances: the nearest distance of every type.
        known: whether the distance is within ``unknown_distance``.
    """

    index: int
    type: str
    distance: float
    type_distances: dict[str, float]
    known: bool


@dataclass(frozen=True)
class PoseEstimate:
    """A part's pose on the table from ICP.

    Attributes:
        x: body-frame centre x, base frame.
        y: body-frame centre y.
        yaw: rotation about z, radians.
        template: the template whose points were fitted.
        fit: the ICP fit.
    """

    x: float
    y: float
    yaw: float
    template: int
    fit: PlanarFit


class TemplateMatcher:
    """Nearest-neighbour matching and pose estimation against a template database.

    Args:
        db: the template database.
        config: weights and thresholds.
    """

    def __init__(self, db: TemplateDB, config: MatchConfig | None = None) -> None:
        self.db = db
        self.config = config or MatchConfig()
        self._hist = db.histograms.astype(np.float32)
        self._feat = db.features.astype(np.float32)
        self._tol = self.config.shape_abs_tol + self.config.shape_rel_tol * self._feat
        self._types = np.array(db.types)
        self.type_names = tuple(sorted(set(db.types)))

    def distances(self, desc: Description) -> np.ndarray:
        """Distance of a description to every template."""
        dh = np.abs(self._hist - desc.histogram.astype(np.float32)).sum(axis=1) / 10.0
        feat = desc.footprint.as_features().astype(np.float32)
        ds = (np.abs(self._feat - feat) / self._tol).mean(axis=1)
        return np.asarray(self.config.hist_weight * dh + ds)

    def match(self, desc: Description, distances: np.ndarray | None = None) -> TemplateMatch:
        """The nearest template and the nearest distance of every type.

        Args:
            desc: the cluster's description.
            distances: its template distances, when already computed.
        """
        d = self.distances(desc) if distances is None else distances
        best = int(np.argmin(d))
        per_type = {t: float(d[self._types == t].min()) for t in self.type_names}
        dist = float(d[best])
        return TemplateMatch(index=best, type=self.db.types[best], distance=dist,
                             type_distances=per_type,
                             known=dist <= self.config.unknown_distance)

    def estimate_pose(self, desc: Description, type_name: str,
                      distances: np.ndarray | None = None) -> PoseEstimate:
        """The pose of a part of ``type_name`` seen as ``desc``.

        Args:
            desc: the cluster's description.
            type_name: the type decided for it.
            distances: the template distances, when already computed.

        Returns:
            The best ICP fit over the nearest templates of the type and their CRH rolls.
        """
        cKDTree = require("scipy.spatial").cKDTree

        cfg = self.config
        d = self.distances(desc) if distances is None else distances
        of_type = np.flatnonzero(self._types == type_name)
        nearest = of_type[np.argsort(d[of_type])[: cfg.pose_templates]]
        target = desc.points
        tree = cKDTree(target)
        centroid = target[:, :2].mean(axis=0)
        check = target[np.linspace(0, len(target) - 1,
                                   min(len(target), cfg.score_points)).astype(np.intp)]
        starts: list[tuple[float, int, float, tuple[float, float]]] = []
        sources: dict[int, np.ndarray] = {}
        for index in nearest:
            src_all = self.db.template_points(int(index))
            src = src_all[np.linspace(0, len(src_all) - 1,
                                      min(len(src_all), cfg.icp_points)).astype(np.intp)]
            sources[int(index)] = src
            src_centroid = src[:, :2].mean(axis=0)
            rolls = roll_candidates(desc.crh, self.db.crhs[index].astype(np.float64),
                                    cfg.roll_peaks)
            # the minimum-area rectangles give starts too (strong for boxes, trays, bins)
            tpl_angle = footprint(src_all, src_all[:, 2]).angle
            rolls = rolls + [desc.footprint.angle - tpl_angle + k * math.pi / 2
                             for k in range(2)]
            tried: list[float] = []
            angles = [a for roll in rolls for a in (roll, roll + math.pi)]
            sym = int(self.db.symmetry[index])
            if sym == 0:  # a washer: any roll is the same
                angles = angles[:1]
            period = 2 * math.pi / max(sym, 1)
            for angle in angles:
                if any(_periodic_gap(angle, a, period) < cfg.start_separation for a in tried):
                    continue
                tried.append(angle)
                c, s = math.cos(angle), math.sin(angle)
                rotated = np.array([c * src_centroid[0] - s * src_centroid[1],
                                    s * src_centroid[0] + c * src_centroid[1]])
                t0 = centroid - rotated
                screen = icp_planar(src, target, angle, (float(t0[0]), float(t0[1])),
                                    iterations=0, target_tree=tree, score_points=check)
                starts.append((screen.score, int(index), angle, screen.translation))
        starts.sort(key=lambda item: item[0])
        coarse_fits = []
        for _, index, angle, trans in starts[: cfg.coarse_starts]:
            coarse = icp_planar(sources[index], target, angle, trans,
                                iterations=cfg.coarse_iterations, target_tree=tree,
                                score_points=check)
            coarse_fits.append((coarse.score, index, coarse.angle, coarse.translation))
        _, index, angle, trans = min(coarse_fits)
        fit = icp_planar(sources[index], target, angle, trans, iterations=cfg.fine_iterations,
                         target_tree=tree, score_points=check)
        yaw = wrap_angle(float(self.db.yaws[index]) + fit.angle)
        if int(self.db.symmetry[index]) == 1 and cfg.half_turn_check:
            yaw = self._half_turn(desc, index, fit.translation, yaw)
        return PoseEstimate(x=fit.translation[0], y=fit.translation[1], yaw=yaw,
                            template=index, fit=fit)

    def _half_turn(self, desc: Description, index: int, centre: tuple[float, float],
                   yaw: float) -> float:
        """``yaw`` or ``yaw + pi``: whichever makes the points along the part's long axis
        look like the template's.

        A clip's closed end or a screw's head is a few points of the outline, too few to
        steer ICP; the share of points in a band around the long axis, binned along it,
        tells the two ends apart.
        """
        ext = self.db.extents[index]
        along_x = ext[0] >= ext[1]
        length, width = (ext[0], ext[1]) if along_x else (ext[1], ext[0])
        tpl = _axis_profile(self.db.template_points(index), (0.0, 0.0),
                            float(self.db.yaws[index]), along_x, length, width)
        keep = _axis_profile(desc.points, centre, yaw, along_x, length, width)
        turn = _axis_profile(desc.points, centre, yaw + math.pi, along_x, length, width)
        if np.abs(turn - tpl).sum() < np.abs(keep - tpl).sum():
            return wrap_angle(yaw + math.pi)
        return yaw


def _axis_profile(points: np.ndarray, centre: tuple[float, float], yaw: float, along_x: bool,
                  length: float, width: float, bins: int = 8) -> np.ndarray:
    """A part's profile along its long axis: in each of ``bins`` bins, the share of the
    points near the axis and the mean height of all points (over the highest)."""
    c, s = math.cos(yaw), math.sin(yaw)
    rel = points[:, :2] - np.asarray(centre)
    u = rel @ np.array([c, s])
    v = rel @ np.array([-s, c])
    if not along_x:
        u, v = v, -u
    band = np.abs(v) < 0.25 * width
    span = (-length / 2, length / 2)
    counts, _ = np.histogram(u[band], bins=bins, range=span)
    n_all, _ = np.histogram(u, bins=bins, range=span)
    z_sum, _ = np.histogram(u, bins=bins, range=span, weights=points[:, 2])
    top = max(float(points[:, 2].max()), 1e-6)
    heights = np.where(n_all > 0, z_sum / np.maximum(n_all, 1), 0.0) / top
    return np.concatenate([counts / max(1, int(counts.sum())), heights])


def _periodic_gap(a: float, b: float, period: float) -> float:
    """The distance between two angles modulo ``period``."""
    d = (a - b) % period
    return min(d, period - d)
