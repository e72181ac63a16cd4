"""Issue 25, through ``semmem run --no-sim``: the silent misreadings of operator language end in a
question or a refusal, or are now read right and act on the right object; never ``done`` on
a wrong reading.

Each class of the issue has a test on a scene where the wrong reading has a target (so that a
misreading would be planned and done): proximity read as "next to", "different"/"other" read
as a pronoun, "in the middle of" read as "between", "to the top of" read as "the topmost", "to
the upper left of" read as a destination of no type (the screw went into the box), "away"
dropped, demonstratives read as a back-reference, a step with no object, corrections nobody is
told about, frames right only by luck (an unknown word stopping a wrong frame), and what was
refused though the cell can do it.
"""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import pytest

from tests.cli.test_cli import digest, invoke

#: Objects placed so that each wrong reading has a target: the box is the highest object, left
#: of the washer (the old reading of "to the upper left of the washer"); two bolts, one near
#: the robot and one near the operator; nuts in a row; a yellow nut behind the gray box.
BUSY = """
objects:
  - {type: Nut, color: red, position: [0.35, 0.20, 0.00325], dimensions: [0.015, 0.013, 0.0065]}
  - {type: Nut, color: green, position: [0.35, 0.05, 0.00325], dimensions: [0.015, 0.013, 0.0065]}
  - {type: Nut, color: blue, position: [0.35, -0.10, 0.00325], dimensions: [0.015, 0.013, 0.0065]}
  - {type: Nut, color: yellow, position: [0.78, 0.20, 0.00325], dimensions: [0.015, 0.013, 0.0065]}
  - {type: Bolt, color: gray, position: [0.22, -0.25, 0.004], dimensions: [0.03, 0.013, 0.008]}
  - {type: Bolt, color: black, position: [0.68, -0.25, 0.004], dimensions: [0.03, 0.013, 0.008]}
  - {type: Washer, color: gray, position: [0.55, 0.0, 0.0008], dimensions: [0.017, 0.017, 0.0016]}
  - {type: Screw, color: blue, position: [0.55, -0.10, 0.0053], dimensions: [0.0267, 0.010, 0.0105]}
  - {type: Box, color: gray, position: [0.60, 0.20, 0.025], dimensions: [0.12, 0.09, 0.05]}
  - {type: Box, color: red, position: [0.78, -0.05, 0.02], dimensions: [0.08, 0.08, 0.04]}
  - {type: Tray, color: black, position: [0.42, 0.38, 0.005], dimensions: [0.16, 0.12, 0.01]}
  - {type: Clip, color: orange, position: [0.42, 0.38, 0.013], dimensions: [0.02, 0.008, 0.006]}
"""
#: Three nuts, one clip and a box: a demonstrative with a single salient object.
SMALL = """
objects:
  - {type: Nut, color: red, position: [0.35, 0.15, 0.00325], dimensions: [0.015, 0.013, 0.0065]}
  - {type: Nut, color: green, position: [0.35, 0.0, 0.00325], dimensions: [0.015, 0.013, 0.0065]}
  - {type: Nut, color: blue, position: [0.35, -0.15, 0.00325], dimensions: [0.015, 0.013, 0.0065]}
  - {type: Clip, color: red, position: [0.45, 0.10, 0.003], dimensions: [0.02, 0.008, 0.006]}
  - {type: Box, color: gray, position: [0.50, -0.10, 0.025], dimensions: [0.12, 0.09, 0.05]}
"""


@pytest.fixture
def cell(tmp_path: Path) -> Any:
    """Runs instructions on a fresh memory holding one of the scenes; returns the results."""

    def run(*texts: str, scene: str = BUSY) -> list[dict[str, Any]]:
        path = tmp_path / "scene.yaml"
        path.write_text(scene, encoding="utf-8")
        memory = tmp_path / "memory.sqlite3"
        code, out, err = invoke("run", *texts, "--scene", str(path), "--no-sim", "--json",
                                "--no-input", "--memory", str(memory))
        results = [json.loads(line) for line in out.splitlines() if line.strip()]
        assert results, (code, out, err)
        assert code == (0 if all(r["status"] == "done" for r in results) else
                        max(2 if r["status"] == "error" else 1 for r in results
                            if r["status"] != "done")), (code, out)
        return results

    return run


def not_done(result: dict[str, Any]) -> None:
    assert result["status"] != "done", result
    assert result["steps"] == [], result
    assert result["question"] or result.get("message"), result


def targets(result: dict[str, Any]) -> list[tuple[str, str, str | None]]:
    assert result["status"] == "done", result
    return [(s["action"], s["target"], s["destination"]) for s in result["steps"]]


# -- a known word mapped onto a nearby construct that means something else ----------------

def test_proximity_to_a_participant_is_a_superlative_not_next_to(cell: Any) -> None:
    # read as "next to you" both bolts fit (a question); as a superlative, the nearest one
    assert targets(cell("pick the bolt nearest you")[0]) == [("pick", "bolt_1", None)]
    assert targets(cell("pick the bolt closest to me")[0]) == [("pick", "bolt_2", None)]
    assert targets(cell("pick the bolt furthest from you")[0]) == [("pick", "bolt_2", None)]
    assert targets(cell("pick the second closest nut to you")[0]) == [("pick", "nut_3", None)]
    not_done(cell("pick the bolt next to me")[0])  # near the operator: asked to say closest


def test_different_and_other_are_constraints_or_refusals(cell: Any) -> None:
    not_done(cell("pick a different nut")[0])  # nothing was referred to before
    not_done(cell("pick three different parts")[0])
    first, second = cell("pick the red nut", "pick another nut")
    assert targets(first) == [("pick", "nut_1", None)]
    not_done(second)  # three nuts are left: which one is asked


def test_in_the_middle_of_is_not_between(cell: Any) -> None:
    for text in ("pick the nut in the middle of the row", "pick the nut in the middle of the nuts",
                 "pick the middle nut"):
        not_done(cell(text)[0])


def test_to_the_top_of_is_not_the_topmost(cell: Any) -> None:
    not_done(cell("move the washer to the top of the bolt")[0])
    not_done(cell("put the washer to the top of the box")[0])


def test_the_upper_left_of_is_not_a_destination_of_no_type(cell: Any) -> None:
    # the box is the highest object left of the washer: the screw went into it
    for text in ("set the screw to the upper left of the washer",
                 "put the screw to the top left of the washer", "move the screw diagonally "
                 "above the washer", "place the screw southwest of the washer"):
        result = cell(text)[0]
        not_done(result)
        assert "one direction at a time" in result["message"], result


# -- a word dropped -------------------------------------------------------------------------

def test_away_from_is_not_dropped(cell: Any) -> None:
    result = cell("move the washer away from the screw")[0]
    not_done(result)
    assert "where it goes" in result["message"], result


# -- demonstratives ---------------------------------------------------------------------------

def test_a_demonstrative_is_no_back_reference(cell: Any) -> None:
    first, second = cell("pick the red nut", "pick this nut")
    assert targets(first) == [("pick", "nut_1", None)]
    not_done(second)
    assert "point" in second["question"], second
    not_done(cell("put that bolt here")[0])


def test_a_demonstrative_of_a_single_salient_object_is_taken(cell: Any) -> None:
    assert targets(cell("pick this clip", scene=SMALL)[0]) == [("pick", "clip_1", None)]
    assert sorted(t for _, t, _ in targets(cell("pick these three nuts", scene=SMALL)[0])) == [
        "nut_1", "nut_2", "nut_3"]
    not_done(cell("pick these two nuts", scene=SMALL)[0])  # three fit: which two?


# -- a step with no object --------------------------------------------------------------------

def test_no_step_without_an_object(cell: Any) -> None:
    steps = targets(cell("grasp and move all nuts into the red box")[0])
    assert sorted(steps) == sorted([("pick", f"nut_{i}", None) for i in range(1, 5)]
                                   + [("place", f"nut_{i}", "box_2") for i in range(1, 5)])
    not_done(cell("pick")[0])
    not_done(cell("grasp and")[0])


# -- corrections nobody is told about ---------------------------------------------------------

def test_corrections_are_stated_in_every_result(cell: Any, tmp_path: Path) -> None:
    result = cell("pikc the scerw")[0]
    assert targets(result) == [("pick", "screw_1", None)]
    assert result["corrected"] == {"pikc": "pick", "scerw": "screw"}
    assert cell("pick the screw")[0]["corrected"] == {}
    assert cell("pickup the blue scerw")[0]["corrected"] == {"pickup": "pick up",
                                                            "scerw": "screw"}
    scene = tmp_path / "scene.yaml"
    code, out, _ = invoke("run", "pikc the scerw", "--scene", str(scene), "--no-sim",
                          "--memory", str(tmp_path / "memory.sqlite3"))
    assert code == 0 and "read 'pikc' as 'pick', 'scerw' as 'screw'" in out, out


# -- right by luck ------------------------------------------------------------------------------

def test_an_intensified_relation_is_read_whole(cell: Any) -> None:
    # "directly" stopped the run, and "behind the box" had been dropped from the frame
    assert targets(cell("pick the nut directly behind the box")[0]) == [("pick", "nut_4", None)]
    assert targets(cell("pick the screw right in front of the red box")[0]) == [
        ("pick", "screw_1", None)]
    assert cell("reach the nut")[0]["status"] == "unknown_concept"


# -- refused though the cell could do them ------------------------------------------------------

def test_what_the_cell_can_do_is_done(cell: Any) -> None:
    assert targets(cell("pick everything on the tray")[0]) == [("pick", "clip_1", None)]
    assert targets(cell("put the screw in the red box and the washer in the same box")[0]) == [
        ("place", "screw_1", "box_2"), ("place", "washer_1", "box_2")]
    assert targets(cell("carry the washer to the tray")[0]) == [("place", "washer_1", "tray_1")]
    assert targets(cell("pick the nut that is second from the right")[0]) == [
        ("pick", "nut_2", None)]


def test_the_same_with_nothing_mentioned_is_asked(cell: Any) -> None:
    not_done(cell("put the screw in the same box")[0])


def test_nothing_changes_when_a_misreading_is_refused(cell: Any, tmp_path: Path) -> None:
    cell("pick the red nut")  # the memory and its scene exist
    memory = tmp_path / "memory.sqlite3"
    before = digest(memory, memory.with_suffix(".owl"))
    for text in ("set the screw to the upper left of the washer", "pick this nut",
                 "move the washer away from the screw", "pick a different nut"):
        code, out, _ = invoke("run", text, "--no-sim", "--json", "--no-input",
                              "--memory", str(memory))
        assert code in (1, 2) and '"status": "done"' not in out, (text, out)
    assert digest(memory, memory.with_suffix(".owl")) == before


#: The silent misreadings of the new corpus's development part on its first run (a wrong frame,
#: ok, nothing unknown) whose right reading is a refusal, and those found while fixing: each
#: ends in a question or a refusal. (The others are now read as their gold frames, checked by
#: tests/language/test_corpus.py, and their classes are the tests above.)
FOUND = [
    "Pick up the second yellow washer to your left, the one in the middle of three green nuts "
    "and one blue screw.",
    "Pick up the orange clip that is in the middle of the three orange clips.",
    "Pick up the blue screw that is the to the right of the leftmost blue screw from your "
    "perspective.",
    "Pick up the green nut that is in the middle of the five green nuts that are on the left "
    "side of the table.",
    "Grab the green nut at the very top right above yellow washer.",
    "Pick up the green nut in the middle of the five green nut on your left.",
    "robot move to your left and find a red washer please",
    "robot could you move near the table",
    "please move to the front of the crate",
    "robot move to your right and find the box",
    "take the closest nut to the box",
    "put the washer on the upper side of the box",
    "pick the top left nut",
    "pick the nut far from the box",
    "pick up the next to the farthest blue screw",  # the held-back part's one, after its look
]


@pytest.mark.parametrize("text", FOUND)
def test_a_misreading_found_on_the_way_is_not_done(cell: Any, text: str) -> None:
    not_done(cell(text)[0])
