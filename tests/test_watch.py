"""The perception-to-memory loop: it keeps to the rate the work allows, reports the rate it held,
goes on past a refused frame, and leaves the memory holding what the cell shows."""

from __future__ import annotations

import json
import math
from dataclasses import replace
from pathlib import Path

import pytest
from click.testing import CliRunner

from semmem.cli import main
from semmem.errors import BadInputError
from semmem.memory.embedded import EmbeddedStore
from semmem.memory.validation import Validator
from semmem.records import PerceivedObject, SceneSpec
from semmem.watch import FrameOutcome, SceneWatcher
from tests.conftest import SCENES, SKILLS


class FakeTime:
    """A clock that moves only when the loop sleeps or a frame does its work."""

    def __init__(self) -> None:
        self.now = 0.0

    def clock(self) -> float:
        return self.now

    def sleep(self, seconds: float) -> None:
        assert seconds >= 0
        self.now += seconds


def nuts(x: float, color: str = "green") -> SceneSpec:
    return SceneSpec(objects=(PerceivedObject(position=(x, 0.0, 0.003), type="Nut", color=color),
                              PerceivedObject(position=(0.3, 0.2, 0.003), type="Screw")),
                     origin="camera")


def test_the_loop_keeps_the_rate_and_the_memory_follows(store: EmbeddedStore,
                                                         validator: Validator) -> None:
    time = FakeTime()
    seen = iter([nuts(0.40), nuts(0.41), nuts(0.41), nuts(0.42, "red"), nuts(0.42, "red")])

    def observe() -> SceneSpec:
        time.now += 0.02  # the camera takes 20 ms
        return next(seen)

    watcher = SceneWatcher(store, validator, observe, rate_hz=10, clock=time.clock,
                           sleep=time.sleep)
    report = watcher.run(frames=5)
    assert [f.at_s for f in report.frames] == pytest.approx([0.0, 0.1, 0.2, 0.3, 0.4])
    assert report.held_hz == pytest.approx(10.0) and report.late_frames == 0
    assert [(f.added, f.updated, f.removed) for f in report.frames] == [
        (2, 0, 0), (0, 1, 0), (0, 0, 0), (0, 1, 0), (0, 0, 0)]
    nut = {o.name: o for o in store.scene_objects()}["nut_1"]
    assert nut.position == (0.42, 0.0, 0.003) and nut.color == "red"
    assert report.to_json()["changes"] == 4


def test_frames_slower_than_the_period_are_late_and_the_held_rate_says_so(
        store: EmbeddedStore, validator: Validator) -> None:
    time = FakeTime()

    def observe() -> SceneSpec:
        time.now += 0.25  # slower than the 0.1 s period
        return nuts(0.40)

    report = SceneWatcher(store, validator, observe, rate_hz=10, clock=time.clock,
                          sleep=time.sleep).run(duration_s=1.0)
    assert len(report.frames) == 4
    assert report.held_hz == pytest.approx(4 / 1.0, rel=0.01)
    assert report.late_frames == 3
    assert report.possible_hz == pytest.approx(4.0)  # the work of a frame takes 0.25 s


def test_a_frame_that_fails_the_shapes_changes_nothing_and_the_loop_goes_on(
        store: EmbeddedStore, validator: Validator) -> None:
    frames = iter([nuts(0.40), replace(nuts(0.40), objects=(
        PerceivedObject(position=(0.40, math.nan, 0.0), type="Nut"),)), nuts(0.41)])
    report = SceneWatcher(store, validator, lambda: next(frames), rate_hz=1000).run(frames=3)
    assert [f.outcome for f in report.frames] == [FrameOutcome.MERGED, FrameOutcome.REFUSED,
                                                  FrameOutcome.MERGED]
    assert "position[1]" in report.frames[1].message
    assert report.to_json()["refused"] == 1
    assert {o.name: o.position[0] for o in store.scene_objects()}["nut_1"] == 0.41


@pytest.mark.parametrize(("kwargs", "run"), [
    ({"rate_hz": 0}, {}), ({"rate_hz": -1}, {}), ({"rate_hz": math.nan}, {}),
    ({"rate_hz": 5}, {"frames": 0}), ({"rate_hz": 5}, {"duration_s": 0.0}),
])
def test_a_rate_or_length_that_makes_no_sense_is_refused(
        store: EmbeddedStore, validator: Validator, kwargs: dict[str, float],
        run: dict[str, float]) -> None:
    with pytest.raises(BadInputError, match="expected"):
        SceneWatcher(store, validator, lambda: nuts(0.4), **kwargs).run(**run)  # type: ignore


def test_semmem_watch_follows_the_simulated_cell(tmp_path: Path) -> None:
    pytest.importorskip("pybullet")
    memory = tmp_path / "mem.sqlite3"
    result = CliRunner().invoke(main, [
        "watch", "--scene", str(SCENES / "experiment2.yaml"), "--memory", str(memory),
        "--rate", "20", "--frames", "6", "--ground-truth", "--disturb", "2", "--json"],
        catch_exceptions=False)
    assert result.exit_code == 0, result.stderr
    lines = [json.loads(line) for line in result.stdout.splitlines()]
    frames, summary = lines[:-1], lines[-1]
    assert [f["kind"] for f in frames] == ["frame"] * 6 and summary["kind"] == "summary"
    assert summary["merged"] == 6 and summary["held_hz"] > 0
    assert sum(f["updated"] for f in frames[1:]) >= 8  # two parts moved before each frame
    assert all(f["added"] == 0 and f["removed"] == 0 for f in frames[1:])  # names kept
    # the memory holds what the cell (saved beside it) shows now
    from semmem.sim.cell import SimCell

    state = memory.with_name(f"{memory.name}.default.simstate")
    with SimCell.load_state(state) as cell:
        truth = sorted(r.position for r in cell.observe_ground_truth())
    with EmbeddedStore(memory, skill_names=SKILLS) as store:
        held = sorted(o.position for o in store.scene_objects())
    assert held == truth


def test_the_python_api_watches_as_the_command_does(tmp_path: Path) -> None:
    pytest.importorskip("pybullet")
    import semmem

    with semmem.Memory.open(tmp_path / "cell.sqlite3") as memory:
        seen: list[int] = []
        report = memory.watch(50, frames=3, scene=SCENES / "experiment1.yaml",
                              ground_truth=True, disturb=1, on_frame=lambda f: seen.append(f.index))
        assert seen == [0, 1, 2]
        assert [f.outcome for f in report.frames] == [FrameOutcome.MERGED] * 3
        assert sorted(o.name for o in memory.objects()) == ["box_1", "nut_1", "screw_1"]
        assert report.held_hz > 0 and "Hz" in report.describe()


def test_ctrl_c_stops_the_loop_with_the_frames_so_far(store: EmbeddedStore,
                                                      validator: Validator) -> None:
    frames = iter([nuts(0.40), nuts(0.41)])

    def observe() -> SceneSpec:
        frame = next(frames, None)
        if frame is None:
            raise KeyboardInterrupt
        return frame

    report = SceneWatcher(store, validator, observe, rate_hz=1000).run()
    assert report.interrupted and len(report.frames) == 2
    assert report.to_json()["interrupted"] is True


def test_semmem_watch_quiet_prints_the_summary_only(tmp_path: Path) -> None:
    pytest.importorskip("pybullet")
    result = CliRunner().invoke(main, [
        "watch", "--memory", str(tmp_path / "m.sqlite3"), "--frames", "2", "--rate", "50",
        "--ground-truth", "-q"], catch_exceptions=False)
    assert result.exit_code == 0, result.stderr
    assert result.stdout.splitlines() == [result.stdout.strip()]
    assert result.stdout.startswith("held ") and "over 2 frames" in result.stdout
