"""Spatial relations exactly at their edges, and away from the axes: positions and sizes are
powers of two (exact in binary), so that a boundary the code states with ``<=`` is met exactly
and a ``<`` in its place would show; segments and footprints lie off the x axis and are not
square, so that a coordinate or a side swapped for another would show."""

from __future__ import annotations

import pytest

from semmem.grounding import geometry
from semmem.records import SceneObject


def obj(x: float, y: float, z: float, dims: tuple[float, float, float] | None = None,
        name: str = "a") -> SceneObject:
    return SceneObject(name=name, type="Nut", position=(x, y, z), dimensions=dims)


# a flat plate 0.125 x 0.0625 x 0.015625 m centred at (0.5, 0.25): its half extents are
# 0.0625, 0.03125 and 0.0078125, its top at z = 0.015625
PLATE = obj(0.5, 0.25, 0.0078125, (0.125, 0.0625, 0.015625), name="plate")
# a flat part 0.0625 x 0.03125 and no height: half extents 0.03125 and 0.015625
FLAT = (0.0625, 0.03125, 0.0)


@pytest.mark.parametrize(("x", "y", "expected"), [
    (0.5 + 0.09375, 0.25, True),                  # x: exactly at the sum of the half extents
    (0.5 - 0.09375, 0.25, True),
    (0.5 + 0.09375 + 2 ** -10, 0.25, False),
    (0.5, 0.25 + 0.046875, True),                 # y: exactly at the sum of the half extents
    (0.5, 0.25 - 0.046875, True),
    (0.5, 0.25 + 0.046875 + 2 ** -10, False),
    (0.5 + 0.09375, 0.25 + 0.046875, True),       # the corner
])
def test_above_reaches_exactly_to_the_footprints_touching(x: float, y: float,
                                                          expected: bool) -> None:
    upper = obj(x, y, 0.03125, FLAT)
    assert geometry.holds("above", upper, PLATE) is expected
    assert geometry.holds("under", PLATE, upper) is expected


def test_above_holds_with_the_bottom_exactly_5_mm_into_the_top() -> None:
    bottom = (PLATE.position[2] + 0.0078125) - 0.005
    assert geometry.holds("above", obj(0.5, 0.25, bottom, FLAT), PLATE)
    assert not geometry.holds("above", obj(0.5, 0.25, bottom - 2 ** -12, FLAT), PLATE)


@pytest.mark.parametrize(("relation", "dx", "dy"), [
    ("left_of", -0.04, 0.02), ("left_of", 0.04, 0.02),
    ("right_of", 0.04, -0.02), ("right_of", -0.04, -0.02),
    ("behind", 0.02, 0.04), ("behind", 0.02, -0.04),
    ("in_front_of", -0.02, 0.04), ("in_front_of", -0.02, -0.04),
])
def test_every_directions_cone_edge_counts(relation: str, dx: float, dy: float) -> None:
    anchor = obj(0.0, 0.0, 0.0, (0.02, 0.02, 0.01), name="anchor")
    assert geometry.holds(relation, obj(dx, dy, 0.0, (0.02, 0.02, 0.01)), anchor)
    # one part in a thousand less along the axis: outside the cone
    along_y = relation in ("left_of", "right_of")
    closer = obj(dx if along_y else dx * 0.999, dy * 0.999 if along_y else dy, 0.0,
                 (0.02, 0.02, 0.01))
    assert not geometry.holds(relation, closer, anchor)


def test_a_part_whose_bottom_is_exactly_5_mm_up_is_on_the_table() -> None:
    assert geometry.on_table(obj(0.4, 0.0, 0.01, (0.02, 0.02, 0.01)))       # bottom at 5 mm
    assert not geometry.on_table(obj(0.4, 0.0, 0.0101, (0.02, 0.02, 0.01)))


# a segment off the axes: from (0.25, 0.125) to (0.75, 0.625), direction (0.5, 0.5)
B = obj(0.25, 0.125, 0.0, name="b")
C = obj(0.75, 0.625, 0.0, name="c")


def test_the_middle_of_a_diagonal_segment_is_between_its_ends() -> None:
    assert geometry.between(obj(0.5, 0.375, 0.0), B, C)
    assert geometry.between(obj(0.5, 0.375, 0.0), C, B)


def test_between_measures_the_offset_square_to_a_diagonal_segment() -> None:
    # the segment is 0.7071 m long: 35 % of it is 0.2475 m off the line, square to it
    def off(d: float) -> SceneObject:
        return obj(0.5 - d / 2 ** 0.5, 0.375 + d / 2 ** 0.5, 0.0)
    assert geometry.between(off(0.24), B, C) and geometry.between(off(-0.24), B, C)
    assert not geometry.between(off(0.255), B, C) and not geometry.between(off(-0.255), B, C)


def test_between_is_clear_of_both_ends_exactly_at_a_tenth() -> None:
    b, c = obj(0.0, 0.0, 0.0, name="b"), obj(1.0, 0.0, 0.0, name="c")
    assert not geometry.between(obj(0.1, 0.0, 0.0), b, c)       # t = 0.1 exactly
    assert not geometry.between(obj(0.9, 0.0, 0.0), b, c)       # t = 0.9 exactly
    assert geometry.between(obj(0.125, 0.0, 0.0), b, c)
    assert geometry.between(obj(0.875, 0.0, 0.0), b, c)


def test_between_reaches_exactly_35_percent_of_the_segment_off_it() -> None:
    b, c = obj(0.0, 0.0, 0.0, name="b"), obj(1.0, 0.0, 0.0, name="c")
    assert geometry.between(obj(0.5, 0.35, 0.0), b, c)
    assert not geometry.between(obj(0.5, 0.3501, 0.0), b, c)


def test_nothing_is_between_itself_and_another_nor_between_one_object_twice() -> None:
    # records of one individual (a name) at two places, as a stale record and a new one are
    assert not geometry.between(obj(0.5, 0.375, 0.0, name="b"), B, C)
    assert not geometry.between(obj(0.5, 0.375, 0.0, name="c"), B, C)
    assert not geometry.between(obj(0.5, 0.375, 0.0), B, obj(0.75, 0.625, 0.0, name="b"))


def test_anchors_less_than_a_tenth_of_a_millimetre_apart_are_one_place() -> None:
    b = obj(0.0, 0.0, 0.0, name="b")
    assert geometry.between(obj(0.00005, 0.0, 0.0), b, obj(0.0001, 0.0, 0.0, name="c"))
    assert not geometry.between(obj(0.00005, 0.0, 0.0), b, obj(0.0000999, 0.0, 0.0, name="c"))


# a box 0.125 x 0.0625 x 0.0625 m centred at (0.5, 0.25)
BOX = obj(0.5, 0.25, 0.03125, (0.125, 0.0625, 0.0625), name="box")
PART = (0.015625, 0.015625, 0.0078125)


@pytest.mark.parametrize(("x", "y", "side"), [
    (0.5, 0.375, (0, 1)),     # left of the box, however far it is from the x axis
    (0.5, 0.125, (0, -1)),    # right of it
    (0.75, 0.25, (1, 0)),     # behind it
    (0.25, 0.25, (-1, 0)),    # in front of it
    (0.625, 0.375, (0, 1)),   # exactly on the diagonal: the side across the robot's view
    (0.375, 0.125, (0, -1)),
    (0.5, 0.25, (0, 1)),      # at the box's very centre: its left
])
def test_next_to_puts_a_part_on_the_side_it_comes_from(x: float, y: float,
                                                       side: tuple[int, int]) -> None:
    part = obj(x, y, 0.00390625, PART)
    where = geometry.placed_position(part, BOX, "next_to")
    gap_x = 0.0625 + 0.0078125 + geometry.PLACE_GAP
    gap_y = 0.03125 + 0.0078125 + geometry.PLACE_GAP
    assert where == pytest.approx((0.5 + side[0] * gap_x, 0.25 + side[1] * gap_y, 0.00390625))


@pytest.mark.parametrize(("x", "y", "expected"), [
    (0.5625, 0.25, True), (0.4375, 0.25, True),         # exactly on the footprint's edge in x
    (0.5, 0.28125, True), (0.5, 0.21875, True),         # ... in y
    (0.5625 + 2 ** -12, 0.25, False), (0.5, 0.28125 + 2 ** -12, False),
])
def test_in_reaches_exactly_to_the_footprints_edge(x: float, y: float, expected: bool) -> None:
    assert geometry.holds("in", obj(x, y, 0.00390625, PART), BOX) is expected


def test_in_holds_from_5_mm_below_the_floor_to_2_mm_below_the_rim() -> None:
    low = BOX.position[2] - 0.0625 / 2 - 0.005            # the centre 5 mm below the base
    assert geometry.holds("in", obj(0.5, 0.25, low, PART), BOX)
    assert not geometry.holds("in", obj(0.5, 0.25, low - 2 ** -12, PART), BOX)
    rim = BOX.position[2] + 0.0625 / 2 - 0.002            # a flat part's bottom 2 mm below it
    assert not geometry.holds("in", obj(0.5, 0.25, rim, FLAT), BOX)
    assert geometry.holds("in", obj(0.5, 0.25, rim - 2 ** -12, FLAT), BOX)


def test_on_holds_with_the_bottom_exactly_a_centimetre_off_the_top() -> None:
    anchor = obj(0.5, 0.25, 0.005, (0.125, 0.0625, 0.01), name="anchor")   # its top at 1 cm
    assert geometry.holds("on", obj(0.5, 0.25, 0.02, FLAT), anchor)
    assert not geometry.holds("on", obj(0.5, 0.25, 0.0201, FLAT), anchor)


def test_a_tray_is_at_most_3_cm_deep_and_on_it_reaches_5_mm_below_its_floor() -> None:
    tray = obj(0.5, 0.25, 0.015, (0.125, 0.0625, 0.03), name="tray")     # exactly 3 cm deep
    assert geometry.holds("on", obj(0.5, 0.25, 0.0, FLAT), tray)          # on its floor
    assert geometry.holds("on", obj(0.5, 0.25, -0.005, FLAT), tray)       # 5 mm below it
    assert not geometry.holds("on", obj(0.5, 0.25, -0.0051, FLAT), tray)
    deeper = obj(0.5, 0.25, 0.01505, (0.125, 0.0625, 0.0301), name="tray")
    assert not geometry.holds("on", obj(0.5, 0.25, 0.0, FLAT), deeper)    # a box: in, not on
    assert geometry.holds("in", obj(0.5, 0.25, 0.0, FLAT), deeper)


def test_a_part_placed_above_lies_on_the_top() -> None:
    part = obj(0.25, 0.0, 0.00390625, PART)
    assert geometry.placed_position(part, BOX, "above") == pytest.approx(
        (0.5, 0.25, 0.0625 + 0.00390625))


@pytest.mark.parametrize(("relation", "who"), [("left_of", "you"), ("right_of", "me")])
def test_the_sides_of_the_table_begin_past_5_mm_from_its_middle(relation: str, who: str) -> None:
    assert not geometry.side_of_table(relation, obj(0.4, 0.005, 0.0), who)
    assert geometry.side_of_table(relation, obj(0.4, 0.00501, 0.0), who)
    other = "right_of" if relation == "left_of" else "left_of"
    assert not geometry.side_of_table(other, obj(0.4, -0.005, 0.0), who)
    assert geometry.side_of_table(other, obj(0.4, -0.00501, 0.0), who)
