"""The tactile check of a grasp (``held_contact``) on contacts given by a stand-in for the cell:
both fingers must press on the same part, above the holding force, within the touch window."""

from __future__ import annotations

from dataclasses import dataclass

import pytest

pytest.importorskip("pybullet")  # semmem.actions.grasping imports the simulator's kinematics

from semmem.actions.grasping import HOLD_FORCE_MIN, TOUCH_WINDOW, held_contact


@dataclass
class Contact:
    body: int
    force_a: float
    force_b: float


class FeltCell:
    """A cell whose fingers feel the given contacts at each physics step (the last repeats)."""

    table, output_bin = 0, 1

    def __init__(self, *steps: list[Contact]) -> None:
        self.steps = list(steps)
        self.stepped = 0
        self.robot = self

    def step(self) -> None:
        self.stepped += 1

    def finger_contacts(self, arm: str) -> list[Contact]:
        return self.steps[min(self.stepped, len(self.steps) - 1)]


def test_both_fingers_must_press_on_the_same_part() -> None:
    assert held_contact(FeltCell([Contact(7, 2.0, 2.0)]), "l") == 7  # type: ignore[arg-type]
    one_finger = FeltCell([Contact(7, 2.0, 0.0)])
    assert held_contact(one_finger, "l") is None  # type: ignore[arg-type]
    assert one_finger.stepped == TOUCH_WINDOW - 1        # felt over the whole window
    other_finger = FeltCell([Contact(7, 0.0, 2.0)])
    assert held_contact(other_finger, "l") is None  # type: ignore[arg-type]
    two_parts = FeltCell([Contact(7, 2.0, 0.0), Contact(8, 0.0, 2.0)])
    assert held_contact(two_parts, "l") is None  # type: ignore[arg-type]


def test_a_press_counts_above_the_holding_force_only() -> None:
    just = HOLD_FORCE_MIN + 1e-6
    assert held_contact(FeltCell([Contact(7, just, just)]), "r") == 7  # type: ignore[arg-type]
    at = FeltCell([Contact(7, HOLD_FORCE_MIN, 5.0)])
    assert held_contact(at, "r") is None  # type: ignore[arg-type]
    assert held_contact(FeltCell([Contact(7, 5.0, HOLD_FORCE_MIN)]), "r") is None  # type: ignore[arg-type]


def test_fixtures_are_not_parts_and_a_flicker_is_waited_for() -> None:
    on_table = FeltCell([Contact(0, 5.0, 5.0), Contact(1, 5.0, 5.0)])
    assert held_contact(on_table, "l") is None  # type: ignore[arg-type]
    flicker = FeltCell([], [], [Contact(7, 0.1, 3.0)], [Contact(7, 3.0, 3.0)])
    assert held_contact(flicker, "l") == 7  # type: ignore[arg-type]
    assert flicker.stepped == 3                          # felt at once when it is there
    late = FeltCell(*([[]] * (TOUCH_WINDOW - 1)), [Contact(7, 3.0, 3.0)])
    assert held_contact(late, "l") == 7  # type: ignore[arg-type]
    too_late = FeltCell(*([[]] * TOUCH_WINDOW), [Contact(7, 3.0, 3.0)])
    assert held_contact(too_late, "l") is None  # type: ignore[arg-type]
