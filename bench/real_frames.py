"""``bench_perception.py --real DIR``: perception scored on labelled real frames.

Every ``*.pcd`` (an organised cloud with a ``label`` field, mOSD's convention: see
``semmem.perception.labelled``) and every RGB-D ``*.json`` naming a ``labels`` image in DIR is
perceived by one perceiver, then again by a second one loaded afresh; the table gives, over all
frames, the labelled segments and objects found (a detection's centre within max(2 cm, half the
shorter side) of the labelled object's), the detections given a part type (false parts: nothing
labelled is one of the cell's parts), the size errors of what was found, and the frames whose
two runs gave exactly the same records.
"""

from __future__ import annotations

import sys
import time
from pathlib import Path

import numpy as np

from semmem.memory.files import packaged_ontology
from semmem.perception.knowledge import PerceptionKnowledge
from semmem.perception.labelled import FrameScore, labelled_objects, score_frame
from semmem.perception.pipeline import Perceiver, PerceptionConfig
from semmem.perception.sources import frame_from_files


def frames_in(folder: Path) -> list[Path]:
    """The labelled frames of a folder: clouds and RGB-D JSON files, in name order."""
    clouds = sorted(folder.glob("*.pcd"))
    rgbd = sorted(p for p in folder.glob("*.json") if '"labels"' in p.read_text("utf-8"))
    return sorted(clouds + rgbd, key=lambda p: (len(p.stem), p.stem))


def run_real(folder: Path, *, fusion: str, seed: int, verbose: bool) -> None:
    """Perceive and score every labelled frame of ``folder``; print the table."""
    files = frames_in(folder)
    if not files:
        sys.exit(f"no labelled frames (*.pcd, RGB-D *.json with labels) in {folder}")
    knowledge = PerceptionKnowledge.from_ontology_file(packaged_ontology())
    config = PerceptionConfig(fusion=fusion, seed=seed)  # type: ignore[arg-type]
    first = Perceiver.load(knowledge, config=config)
    second = Perceiver.load(knowledge, config=config)
    totals: dict[str, list[FrameScore]] = {"segments": [], "objects": []}
    stable = 0
    times = []
    for path in files:
        loaded = frame_from_files([path], first.camera)
        if loaded.labels is None:
            continue
        t0 = time.perf_counter()
        result = first.perceive(loaded.frame)
        times.append(time.perf_counter() - t0)
        again = second.perceive(loaded.frame)
        same = result.objects == again.objects
        stable += int(same)
        for key, merge in (("segments", False), ("objects", True)):
            truth = labelled_objects(loaded.frame, loaded.labels, result.plane,
                                     merge_segments=merge)
            totals[key].append(score_frame(truth, result.objects))
        if verbose:
            s, o = totals["segments"][-1], totals["objects"][-1]
            print(f"{path.name:16} segments {s.found}/{s.objects} objects {o.found}/{o.objects} "
                  f"detections {o.detections} typed {o.false_parts} "
                  f"{'same' if same else 'DIFFERENT'} {times[-1] * 1000:.0f} ms",
                  file=sys.stderr)
    print(f"# real frames: {len(totals['objects'])} from {folder}, fusion '{fusion}', "
          f"seed {seed}")
    print("| labelled  |   n | found |  rate | detections | false parts | long mm | "
          "short mm | height mm |")
    for key, scores in totals.items():
        n = sum(s.objects for s in scores)
        found = sum(s.found for s in scores)
        errs = np.array([e for s in scores for e in s.size_errors]).reshape(-1, 3) * 1000
        med = np.median(errs, axis=0) if len(errs) else np.full(3, np.nan)
        print(f"| {key:9} | {n:3d} | {found:5d} | {found / max(n, 1):5.3f} | "
              f"{sum(s.detections for s in scores):10d} | "
              f"{sum(s.false_parts for s in scores):11d} | {med[0]:7.1f} | {med[1]:8.1f} | "
              f"{med[2]:9.1f} |")
    print("(size errors: medians of the absolute errors of found objects' seen extents)")
    print(f"run-to-run: {stable}/{len(totals['objects'])} frames gave exactly the same records "
          f"from two perceivers")
    print(f"frame time: median {np.median(times) * 1000:.0f} ms, "
          f"p95 {np.percentile(times, 95) * 1000:.0f} ms")
