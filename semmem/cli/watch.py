"""``semmem watch``: perceive the simulated cell at a rate and keep the memory current,
reporting the rate held."""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

import click

from semmem.cli.conventions import epilog, quiet
from semmem.cli.errors import INTERRUPTED
from semmem.cli.options import memory_options, memory_options_from


@click.command(epilog=epilog(
    "semmem watch --rate 10 --duration 30",
    "semmem watch --ground-truth --disturb 2 --frames 100 --json",
    "semmem watch --scene tests/data/scenes/experiment2.yaml --rate 4 -q")
    + " A frame refused (it fails the shapes, or another process kept changing the scene) "
      "changes nothing; the run exits 1 if there was one; Ctrl-C stops the watch, prints the "
      "summary and exits 130.")
@click.option("--rate", "rate_hz", type=float, default=10.0, show_default=True,
              help="Frames per second wanted.")
@click.option("--frames", type=click.IntRange(min=1),
              help="Stop after this many frames.")
@click.option("--duration", "duration_s", type=float,
              help="Stop after this many seconds (neither: run until Ctrl-C).")
@click.option("--scene", type=click.Path(dir_okay=False, path_type=Path),
              help="Scene file (YAML/JSON) to load first; resets the simulated cell.")
@memory_options
@click.option("--ground-truth", is_flag=True,
              help="Observe the cell through the simulator's object states, not perception.")
@click.option("--disturb", type=click.IntRange(min=0), default=0, show_default=True,
              help="Move this many parts of the cell before each frame (a stand-in for a "
                   "person moving parts), so that the memory has something to follow.")
@click.option("--step", "step_m", type=float, default=0.01, show_default=True,
              help="How far (metres, at most) --disturb moves a part.")
@click.option("--seed", type=int, default=0, show_default=True,
              help="Seed of the simulated cell and of the disturbances.")
@click.option("--json", "as_json", is_flag=True,
              help="Print one JSON object per frame and a summary object (JSON lines).")
def watch(rate_hz: float, frames: int | None, duration_s: float | None, scene: Path | None,
          ground_truth: bool, disturb: int, step_m: float, seed: int, as_json: bool,
          **kw: Any) -> None:
    """Perceive the simulated cell at --rate frames per second and keep the memory current;
    report the rate held (-q: the summary only)."""
    from semmem.errors import BadInputError
    from semmem.watch import CellWatch, FrameReport, watch_memory

    if not step_m >= 0:
        raise BadInputError(f"expected --step of 0 metres or more; got {step_m}")

    silent = quiet()

    def show(frame: FrameReport) -> None:
        if as_json:
            click.echo(json.dumps(frame.to_json()))
        elif not silent:
            click.echo(frame.describe())

    report = watch_memory(memory_options_from(kw), CellWatch(
        rate_hz=rate_hz, frames=frames, duration_s=duration_s, ground_truth=ground_truth,
        seed=seed, disturb=disturb, step_m=step_m), scene=scene, on_frame=show)
    summary = report.to_json()
    click.echo(json.dumps(summary) if as_json else report.describe())
    if report.interrupted:
        sys.exit(INTERRUPTED)
    sys.exit(1 if summary["refused"] or summary["conflicts"] else 0)
