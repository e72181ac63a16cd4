"""Real-frame perception of another revision and of this checkout, side by side in one process.

    python bench/perception_side_by_side.py REV DIR [DIR ...] [--given DIR ...] [--rounds N]

REV (a commit, a branch) is taken out of this repository with ``git archive`` into a scratch
folder as the package ``semmem_rev`` (every ``semmem`` import in it renamed), so that both
perceptions live in one process on one machine load. Every frame of each DIR (``*.pcd`` and
RGB-D ``*.json``, as ``bench_perception.py --real`` reads them; the folders after ``--given``
with the camera pose of their labelled table, its ``--pose given`` route) is perceived by both,
alternating frame by frame, the order swapped every round. It prints how many frames gave the
same records (``PerceivedObject`` for ``PerceivedObject``) and, per folder, the process's CPU
time per frame (the fastest of the rounds; median / p95 ms) of each and the median of the
per-frame ratios this / REV. A first frame is perceived by both before timing (open3d's import).
"""

from __future__ import annotations

import argparse
import os
import re
import subprocess
import sys
import tarfile
import tempfile
import time
from io import BytesIO
from pathlib import Path
from typing import Any

import numpy as np
from real_frames import frames_in, load_given

from semmem.errors import SemmemError
from semmem.memory.files import packaged_ontology
from semmem.perception.knowledge import PerceptionKnowledge
from semmem.perception.pipeline import Perceiver, PerceptionConfig
from semmem.perception.sources import frame_from_files

ROOT = Path(__file__).resolve().parent.parent
RENAMED = "semmem_rev"
_IMPORT = re.compile(r"\b(from|import) semmem(?=[ .])")


def export_revision(rev: str, scratch: Path) -> None:
    """Write ``semmem/`` of ``rev`` under ``scratch`` as the package ``semmem_rev``."""
    archive = subprocess.run(["git", "-C", str(ROOT), "archive", "--format=tar", rev, "semmem"],
                             check=True, capture_output=True).stdout
    with tarfile.open(fileobj=BytesIO(archive)) as tar:
        tar.extractall(scratch, filter="data")
    (scratch / "semmem").rename(scratch / RENAMED)
    for path in (scratch / RENAMED).rglob("*.py"):
        text = path.read_text("utf-8")
        path.write_text(_IMPORT.sub(rf"\1 {RENAMED}", text), encoding="utf-8")


def load_frames(folders: list[tuple[Path, str]], camera: object,
                scratch: Path) -> list[tuple[str, str, Any]]:
    """``(folder label, file name, frame)`` of every frame read; refused files are left out
    (``bench_perception.py --real`` lists them)."""
    out = []
    for folder, route in folders:
        label = f"{folder} ({route})"
        for path in frames_in(folder):
            try:
                loaded = (load_given(path, camera, scratch) if route == "given"
                          else frame_from_files([path], camera))
            except SemmemError:
                continue
            out.append((label, path.name, loaded.frame))
    return out


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("rev")
    parser.add_argument("folders", type=Path, nargs="*", metavar="DIR")
    parser.add_argument("--given", type=Path, nargs="+", default=[], metavar="DIR")
    parser.add_argument("--rounds", type=int, default=2)
    args = parser.parse_args()
    if not args.folders and not args.given:
        parser.error("expected at least one folder of frames")
    scratch = Path(tempfile.mkdtemp(prefix="semmem-side-by-side-"))
    export_revision(args.rev, scratch)
    sys.path.insert(0, str(scratch))
    rev_knowledge = __import__(f"{RENAMED}.perception.knowledge", fromlist=["x"])
    rev_pipeline = __import__(f"{RENAMED}.perception.pipeline", fromlist=["x"])

    ontology = packaged_ontology()
    perceivers = {
        "this": Perceiver.load(PerceptionKnowledge.from_ontology_file(ontology),
                               config=PerceptionConfig()),
        "rev": rev_pipeline.Perceiver.load(
            rev_knowledge.PerceptionKnowledge.from_ontology_file(ontology),
            config=rev_pipeline.PerceptionConfig()),
    }
    folders = [(f, "fitted") for f in args.folders] + [(f, "given") for f in args.given]
    frames = load_frames(folders, perceivers["this"].camera, scratch)
    if not frames:
        sys.exit("expected frames in the folders, found none that could be read")
    for p in perceivers.values():
        p.perceive(frames[0][2])
    cpu: dict[tuple[str, int], list[float]] = {}
    same = 0
    for r in range(args.rounds):
        for i, (_, _, frame) in enumerate(frames):
            order = ("this", "rev") if (r + i) % 2 == 0 else ("rev", "this")
            records = {}
            for who in order:
                start = time.process_time()
                try:
                    records[who] = repr(perceivers[who].perceive(frame).objects)
                except Exception as exc:  # either side's refusal (their error classes differ)
                    records[who] = f"refused: {type(exc).__name__}: {exc}"
                cpu.setdefault((who, i), []).append(time.process_time() - start)
            if r == 0:
                same += records["this"] == records["rev"]
    load = " ".join(f"{x:.2f}" for x in os.getloadavg())
    print(f"# {len(frames)} frames x {args.rounds} rounds, alternating; records the same on "
          f"{same}/{len(frames)}; this checkout vs {args.rev}; load average {load} on "
          f"{os.cpu_count()} CPUs")
    print("| frames | n | rev: median / p95 ms | this: median / p95 ms | this / rev (median) |")
    for label in dict.fromkeys(f[0] for f in frames):
        idx = [i for i, f in enumerate(frames) if f[0] == label]
        old = np.array([min(cpu[("rev", i)]) for i in idx]) * 1000
        new = np.array([min(cpu[("this", i)]) for i in idx]) * 1000
        print(f"| {label} | {len(idx)} | {np.median(old):.0f} / {np.percentile(old, 95):.0f} | "
              f"{np.median(new):.0f} / {np.percentile(new, 95):.0f} | "
              f"{np.median(new / old):.2f} |")


if __name__ == "__main__":
    main()
