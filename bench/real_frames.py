"""``bench_perception.py --real DIR [DIR ...]``: perception scored on labelled real frames.

Each DIR is one data set. Every ``*.pcd`` (an organised cloud with a ``label`` field, mOSD's
convention: see ``semmem.perception.labelled``) and every RGB-D ``*.json`` naming a ``labels``
image in it is perceived by one perceiver, then again by a second one loaded afresh. One table
per data set gives, over its frames: the labelled segments and objects found (a detection's
centre within max(2 cm, half the shorter side) of the labelled object's), the detections given
a part type (false parts: nothing labelled is one of the cell's parts), the labelled objects
merged into another's detection, the detections standing on no labelled object, the size errors
of what was found, the frames refused (with their reasons, the run goes on), the frames whose
two runs gave exactly the same records, and the time of ``Perceiver.perceive`` per frame, wall
and the process's CPU time (the first frame is perceived once before timing, so that open3d's
import is not frame time; on a loaded machine the CPU time is the steadier figure).

Two routes read the same frames:

- ``fitted`` (the default): the files as they are; a frame without a pose gets one fitted to
  its support plane by semmem (``semmem perceive FILE`` does the same).
- ``given``: the camera pose is computed from the frame's own labelled table pixels (labels
  1-9: a least-squares plane, the pose of ``support.pose_from_plane``), the frame is written as
  RGB-D files with that ``camera_to_base`` (depth in 0.1 mm steps) and read back: what a user
  who knows the camera's pose hands to ``semmem perceive STEM.json``.
"""

from __future__ import annotations

import os
import sys
import tempfile
import time
from collections.abc import Sequence
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

from semmem.errors import BadInputError, SemmemError
from semmem.memory.files import packaged_ontology
from semmem.perception.frame import PoseSource, RGBDFrame
from semmem.perception.knowledge import PerceptionKnowledge
from semmem.perception.labelled import (
    FrameScore,
    GoldBox,
    gold_boxes,
    labelled_objects,
    score_boxes,
    score_frame,
)
from semmem.perception.pipeline import Perceiver, PerceptionConfig
from semmem.perception.sources import LoadedFrame, frame_from_files

ROUTES = ("fitted", "given")


def frames_in(folder: Path) -> list[Path]:
    """The labelled frames of a folder: clouds and RGB-D JSON files (with a label image or
    gold boxes), in name order."""
    clouds = sorted(folder.glob("*.pcd"))
    rgbd = sorted(p for p in folder.glob("*.json")
                  if '"labels"' in (text := p.read_text("utf-8")) or '"boxes"' in text)
    return sorted(clouds + rgbd, key=lambda p: (len(p.stem), p.stem))


def table_pose(frame: RGBDFrame, labels: np.ndarray) -> np.ndarray:
    """The camera pose of the frame's labelled table (labels 1-9), in camera coordinates.

    Raises:
        BadInputError: fewer than 500 table pixels are labelled.
    """
    from semmem.perception.support import pose_from_plane

    table = (labels >= 1) & (labels <= 9) & frame.valid_mask()
    if int(table.sum()) < 500:
        raise BadInputError(f"expected at least 500 labelled table pixels to give the pose "
                            f"from, got {int(table.sum())}")
    rows, cols = np.nonzero(table)
    k = frame.intrinsics
    z = frame.depth[rows, cols].astype(np.float64)
    cam = np.stack([(cols - k.cx) / k.fx * z, (rows - k.cy) / k.fy * z, z], axis=1)
    centre = cam.mean(axis=0)
    normal = np.linalg.svd(cam - centre, full_matrices=False)[2][2]
    offset = float(-(normal @ centre))
    if offset < 0:
        normal, offset = -normal, -offset
    return pose_from_plane(normal, offset)


def load_given(path: Path, camera: object, scratch: Path) -> LoadedFrame:
    """The frame of ``path`` with its pose given by its labelled table, as RGB-D files."""
    from semmem.perception.clouds import frame_from_organised, read_cloud
    from semmem.perception.io import read_rgbd, with_pose, write_rgbd

    if path.suffix.lower() == ".pcd":
        cloud = read_cloud(path)
        if cloud.shape is None:  # saved without its grid: put back on it, as perceive does
            from semmem.perception.organise import organise

            keep = np.all(np.isfinite(cloud.points), axis=1)
            grid = organise(cloud.points[keep],
                            None if cloud.colours is None else cloud.colours[keep])
            if grid is None or cloud.labels is None:
                raise BadInputError(f"expected a labelled camera cloud in {path}, got none")
            frame = grid.frame
            labels = np.zeros(frame.depth.shape, np.int64)
            labels[grid.rows, grid.cols] = cloud.labels[keep]
        else:
            frame = frame_from_organised(cloud, str(path))
            labels = None if cloud.labels is None else cloud.labels.reshape(frame.depth.shape)
    else:
        loaded = frame_from_files([path], camera)  # type: ignore[arg-type]
        frame, labels = loaded.frame, loaded.labels
        from dataclasses import replace

        frame = replace(frame, camera_to_base=np.eye(4), pose_source=PoseSource.FITTED)
    if labels is None:
        raise BadInputError(f"expected labels in {path}, got none")
    given = with_pose(frame, table_pose(frame, labels), PoseSource.GIVEN)
    stem = scratch / path.stem
    write_rgbd(given, stem, labels=labels)
    frame = read_rgbd([stem.with_suffix(".json")], camera)  # type: ignore[arg-type]
    return LoadedFrame(frame=frame, labels=labels, source=str(path))


def _boxes_of(path: Path) -> list[GoldBox] | None:
    """The gold boxes an RGB-D JSON file carries (``boxes``), or None."""
    if path.suffix.lower() != ".json":
        return None
    from semmem.inputs.structured import read_json_file

    meta = read_json_file(path, "RGB-D file")
    entries = meta.get("boxes") if isinstance(meta, dict) else None
    return gold_boxes(entries) if isinstance(entries, list) else None


@dataclass
class DataSetScore:
    """What one data set gave."""

    folder: Path
    route: str
    segments: list[FrameScore] = field(default_factory=list)
    objects: list[FrameScore] = field(default_factory=list)
    refused: list[tuple[str, str]] = field(default_factory=list)
    stable: int = 0
    times: list[float] = field(default_factory=list)
    cpu_times: list[float] = field(default_factory=list)


def score_folder(folder: Path, first: Perceiver, second: Perceiver, *, route: str,
                 verbose: bool) -> DataSetScore:
    """Perceive and score every labelled frame of ``folder`` (one data set)."""
    out = DataSetScore(folder=folder, route=route)
    files = frames_in(folder)
    warmed = False
    with tempfile.TemporaryDirectory(prefix="semmem-real-") as tmp:
        for path in files:
            try:
                loaded = (load_given(path, first.camera, Path(tmp)) if route == "given"
                          else frame_from_files([path], first.camera))
                boxes = _boxes_of(path)
                if loaded.labels is None and boxes is None:
                    out.refused.append((path.name, "no labels"))
                    continue
                if not warmed:  # imports (open3d) and first-call costs are not frame time
                    first.perceive(loaded.frame)
                    warmed = True
                t0, c0 = time.perf_counter(), time.process_time()
                result = first.perceive(loaded.frame)
                out.times.append(time.perf_counter() - t0)
                out.cpu_times.append(time.process_time() - c0)
                again = second.perceive(loaded.frame)
            except SemmemError as exc:
                out.refused.append((path.name, str(exc).splitlines()[0]))
                if verbose:
                    print(f"{path.name:16} refused: {exc}", file=sys.stderr)
                continue
            same = result.objects == again.objects
            out.stable += int(same)
            pixels = [(d.cluster.rows, d.cluster.cols) for d in result.detections]
            if loaded.labels is None:
                assert boxes is not None
                out.objects.append(score_boxes(boxes, result.objects, pixels))
                if verbose:
                    o = out.objects[-1]
                    print(f"{path.name:16} objects {o.found}/{o.objects} detections "
                          f"{o.detections} typed {o.false_parts} merged {o.merged} off "
                          f"{o.off_object} extra {o.extra} {'same' if same else 'DIFFERENT'} "
                          f"{out.times[-1] * 1000:.0f} ms", file=sys.stderr)
                continue
            for key, merge in (("segments", False), ("objects", True)):
                truth = labelled_objects(loaded.frame, loaded.labels, result.plane,
                                         merge_segments=merge)
                getattr(out, key).append(score_frame(truth, result.objects, labels=loaded.labels,
                                                     pixels=pixels, merge_segments=merge))
            if verbose:
                s, o = out.segments[-1], out.objects[-1]
                print(f"{path.name:16} segments {s.found}/{s.objects} objects {o.found}/"
                      f"{o.objects} detections {o.detections} typed {o.false_parts} merged "
                      f"{o.merged} off {o.off_object} extra {o.extra} "
                      f"{'same' if same else 'DIFFERENT'} "
                      f"{out.times[-1] * 1000:.0f} ms", file=sys.stderr)
    return out


def print_table(score: DataSetScore) -> None:
    """One data set's table."""
    perceived = len(score.objects)
    print(f"# {score.folder}: {perceived + len(score.refused)} frames, route '{score.route}', "
          f"{len(score.refused)} refused")
    print("| labelled  |   n | found |  rate | detections | false parts | merged       | "
          "off labels   | extra        | long mm | short mm | height mm |")
    for key in ("segments", "objects"):
        scores: list[FrameScore] = getattr(score, key)
        if not scores and key == "segments":
            continue  # gold boxes: objects only
        n = sum(s.objects for s in scores)
        found = sum(s.found for s in scores)
        dets = sum(s.detections for s in scores)
        merged = sum(s.merged for s in scores)
        off = sum(s.off_object for s in scores)
        extra = sum(s.extra for s in scores)
        errs = np.array([e for s in scores for e in s.size_errors]).reshape(-1, 3) * 1000
        med = np.median(errs, axis=0) if len(errs) else np.full(3, np.nan)
        print(f"| {key:9} | {n:3d} | {found:5d} | {found / max(n, 1):5.3f} | {dets:10d} | "
              f"{sum(s.false_parts for s in scores):11d} | {merged:4d} {merged / max(n, 1):6.1%} "
              f"| {off:4d} {off / max(dets, 1):6.1%} | {extra:4d} {extra / max(dets, 1):6.1%} "
              f"| {med[0]:7.1f} | {med[1]:8.1f} | {med[2]:9.1f} |")
    print("(merged: labelled objects under another's detection, share of objects; off labels: "
          "detections with less than half their pixels on labelled objects, share of "
          "detections; extra: detections mostly on an object a larger detection is mostly on, "
          "share of detections; size errors: medians of found objects' seen extents)")
    for name, reason in score.refused:
        print(f"refused {name}: {reason}")
    print(f"run-to-run: {score.stable}/{perceived} frames gave exactly the same records from "
          "two perceivers")
    if score.times:
        t = np.array(score.times) * 1000
        c = np.array(score.cpu_times) * 1000
        print(f"frame time (Perceiver.perceive, in-process): median {np.median(t):.0f} ms, "
              f"p95 {np.percentile(t, 95):.0f} ms, max {t.max():.0f} ms; the process's CPU "
              f"time: median {np.median(c):.0f} ms, p95 {np.percentile(c, 95):.0f} ms "
              f"(load average {os.getloadavg()[0]:.2f})")
    print()


def run_real(folders: Sequence[Path], *, fusion: str, seed: int, verbose: bool,
             route: str = "fitted") -> None:
    """Perceive and score every labelled frame of each folder; print a table per folder."""
    missing = [f for f in folders if not frames_in(f)]
    if missing:
        sys.exit(f"no labelled frames (*.pcd, RGB-D *.json with labels) in {missing[0]}")
    knowledge = PerceptionKnowledge.from_ontology_file(packaged_ontology())
    config = PerceptionConfig(fusion=fusion, seed=seed)  # type: ignore[arg-type]
    first = Perceiver.load(knowledge, config=config)
    second = Perceiver.load(knowledge, config=config)
    print(f"# real frames, fusion '{fusion}', seed {seed}; load average "
          f"{' '.join(f'{v:.2f}' for v in os.getloadavg())} on {os.cpu_count()} CPUs")
    for folder in folders:
        print_table(score_folder(folder, first, second, route=route, verbose=verbose))
