"""Spatial relations at their boundaries: the direction cones and their margin, "in" and "on" by
footprint and height, "next to" by the gap, "between", rows, and the words for places."""

from __future__ import annotations

import math

import pytest

from semmem.grounding import geometry
from semmem.grounding.geometry import MARGIN, NEXT_TO_GAP
from semmem.records import SceneObject

ANCHOR = SceneObject(name="anchor", type="Nut", position=(0.40, 0.0, 0.005),
                     dimensions=(0.02, 0.02, 0.01))


def at(dx: float, dy: float, dz: float = 0.0, name: str = "a",
       dims: tuple[float, float, float] | None = (0.02, 0.02, 0.01),
       yaw: float = 0.0) -> SceneObject:
    """An object offset from the anchor by (dx, dy, dz)."""
    x, y, z = ANCHOR.position
    return SceneObject(name=name, type="Nut", position=(x + dx, y + dy, z + dz),
                       dimensions=dims, orientation=(0.0, 0.0, yaw))


# each direction's cone: the offset along its axis must be at least half the offset across it
# (a half-angle of atan(2), 63.4 degrees) and more than MARGIN (5 mm)
@pytest.mark.parametrize(("relation", "along", "across"), [
    ("left_of", (0, 1), (1, 0)), ("right_of", (0, -1), (1, 0)),
    ("behind", (1, 0), (0, 1)), ("in_front_of", (-1, 0), (0, 1)),
])
@pytest.mark.parametrize(("distance", "sideways", "expected"), [
    (0.10, 0.0, True),
    (0.10, 0.199, True),      # just inside the cone's edge
    (0.10, -0.199, True),     # on either side
    (0.10, 0.201, False),     # just outside
    (0.10, -0.201, False),
    (0.0051, 0.0, True),      # just clear of the margin
    (0.0049, 0.0, False),     # within the margin: no direction
    (-0.10, 0.0, False),      # the opposite direction
])
def test_a_direction_holds_inside_its_cone_only(relation: str, along: tuple[int, int],
                                                across: tuple[int, int], distance: float,
                                                sideways: float, expected: bool) -> None:
    dx = along[0] * distance + across[0] * sideways
    dy = along[1] * distance + across[1] * sideways
    assert geometry.holds(relation, at(dx, dy), ANCHOR) is expected


def test_the_cone_edge_itself_counts() -> None:
    assert geometry.holds("left_of", at(0.1, 0.05), ANCHOR)        # dy == 0.5 * |dx|
    assert geometry.holds("behind", at(0.05, -0.025), ANCHOR)
    assert MARGIN == 0.005


@pytest.mark.parametrize(("relation", "seen_as"), [
    ("left_of", "right_of"), ("right_of", "left_of"), ("behind", "in_front_of"),
    ("in_front_of", "behind"), ("next_to", "next_to"), ("in", "in"),
])
def test_the_operator_faces_the_robot(relation: str, seen_as: str) -> None:
    offsets = {"left_of": (0, 0.1), "right_of": (0, -0.1), "behind": (0.1, 0),
               "in_front_of": (-0.1, 0), "next_to": (0.0, 0.05), "in": (0.0, 0.0)}
    a = at(*offsets[seen_as])
    box = SceneObject(name="box", type="Box", position=(0.40, 0.0, 0.025),
                      dimensions=(0.12, 0.09, 0.05))
    anchor = box if relation == "in" else ANCHOR
    if relation == "in":
        a = SceneObject(name="a", type="Nut", position=(0.40, 0.0, 0.01), dimensions=(0.02,) * 3)
    assert geometry.holds(relation, a, anchor, "operator")
    assert geometry.holds(seen_as, a, anchor)


def test_nothing_stands_in_a_relation_to_itself() -> None:
    for relation in ("left_of", "next_to", "in", "on", "above", "behind"):
        assert not geometry.holds(relation, ANCHOR, ANCHOR)


def test_an_unknown_relation_is_an_error() -> None:
    with pytest.raises(ValueError, match="unknown relation 'inside'"):
        geometry.holds("inside", at(0.1, 0), ANCHOR)


BOX = SceneObject(name="box", type="Box", position=(0.45, 0.0, 0.025),
                  dimensions=(0.12, 0.09, 0.05))   # footprint x 0.39-0.51, y -0.045-0.045


def part(x: float, y: float, z: float, height: float = 0.01) -> SceneObject:
    return SceneObject(name="p", type="Nut", position=(x, y, z), dimensions=(0.02, 0.02, height))


@pytest.mark.parametrize(("p", "expected"), [
    (part(0.45, 0.0, 0.01), True),           # on the box floor
    (part(0.509, 0.044, 0.01), True),        # within the footprint, at its corner
    (part(0.512, 0.0, 0.01), False),         # centre outside the footprint in x
    (part(0.45, 0.046, 0.01), False),        # ... in y
    (part(0.45, 0.0, 0.050), True),          # bottom 3 mm below the rim
    (part(0.45, 0.0, 0.0535), False),        # bottom 1.5 mm below the rim: on, not in
    (part(0.45, 0.0, -0.0049), True),        # centre 4.9 mm below the box's base
    (part(0.45, 0.0, -0.0051), False),       # 5.1 mm below: under the table, not in
])
def test_in_means_within_the_footprint_and_below_the_rim(p: SceneObject, expected: bool) -> None:
    assert geometry.holds("in", p, BOX) is expected


@pytest.mark.parametrize(("bottom", "expected"), [
    (0.05, True), (0.059, True), (0.041, True), (0.0611, False), (0.0389, False),
])
def test_on_means_resting_on_the_top_within_a_centimetre(bottom: float, expected: bool) -> None:
    assert geometry.holds("on", part(0.45, 0.0, bottom + 0.005), BOX) is expected
    assert not geometry.holds("on", part(0.53, 0.0, bottom + 0.005), BOX)  # beside it


@pytest.mark.parametrize(("gap", "expected"), [
    (0.0, True), (0.059, True), (0.061, False),
])
def test_next_to_is_a_gap_of_at_most_6_cm_either_way(gap: float, expected: bool) -> None:
    # the anchor's half width is 1 cm, the object's 1 cm: centres 2 cm + gap apart
    assert geometry.holds("next_to", at(0.0, 0.02 + gap), ANCHOR) is expected
    assert geometry.holds("next_to", at(-(0.02 + gap), 0.0), ANCHOR) is expected
    assert geometry.holds("to", at(0.02 + gap, 0.0), ANCHOR) is expected


def test_a_gap_of_exactly_6_cm_is_next_to() -> None:
    point = SceneObject(name="p", type="Nut", position=(0.0, 0.0, 0.0), dimensions=(0, 0, 0))
    other = SceneObject(name="q", type="Nut", position=(0.0, NEXT_TO_GAP, 0.0),
                        dimensions=(0, 0, 0))
    assert geometry.holds("next_to", other, point)


def test_an_object_inside_a_footprint_is_not_next_to_it() -> None:
    assert not geometry.holds("next_to", part(0.45, 0.0, 0.01), BOX)


def test_the_next_to_gap_uses_both_extents() -> None:
    big = SceneObject(name="b", type="Box", position=(0.40, 0.15, 0.025),
                      dimensions=(0.12, 0.2, 0.05))   # half width 0.1: its edge at y = 0.05
    assert geometry.holds("next_to", big, ANCHOR)     # gap 0.05 - 0.01 = 0.04
    small = SceneObject(name="s", type="Nut", position=(0.40, 0.15, 0.005),
                        dimensions=(0.02, 0.02, 0.01))
    assert not geometry.holds("next_to", small, ANCHOR)   # gap 0.13


@pytest.mark.parametrize(("upper_z", "dx", "expected"), [
    (0.03, 0.0, True), (0.0151, 0.0, True), (0.0099, 0.0, False), (0.03, 0.019, True),
    (0.03, 0.021, False),
])
def test_above_and_under(upper_z: float, dx: float, expected: bool) -> None:
    upper = at(dx, 0.0, upper_z - 0.005)
    assert geometry.holds("above", upper, ANCHOR) is expected
    assert geometry.holds("under", ANCHOR, upper) is expected


def test_half_extents_turn_with_the_yaw() -> None:
    long = at(0, 0, dims=(0.10, 0.02, 0.01))
    assert geometry.half_extents(long) == pytest.approx((0.05, 0.01, 0.005))
    turned = at(0, 0, dims=(0.10, 0.02, 0.01), yaw=math.pi / 2)
    assert geometry.half_extents(turned) == pytest.approx((0.01, 0.05, 0.005))
    diagonal = at(0, 0, dims=(0.10, 0.02, 0.01), yaw=math.pi / 4)
    h = (0.10 + 0.02) / 2 * math.sqrt(0.5)
    assert geometry.half_extents(diagonal) == pytest.approx((h, h, 0.005))
    assert geometry.half_extents(at(0, 0, dims=None)) == pytest.approx((0.01, 0.01, 0.01))


def test_sizes_from_dimensions() -> None:
    assert geometry.largest_extent(at(0, 0, dims=(0.01, 0.03, 0.02))) == 0.03
    assert geometry.largest_extent(at(0, 0, dims=None)) is None
    assert geometry.volume(at(0, 0, dims=(0.01, 0.03, 0.02))) == pytest.approx(6e-6)
    assert geometry.volume(at(0, 0, dims=None)) is None


def test_between_needs_the_segment_and_its_neighbourhood() -> None:
    b = SceneObject(name="b", type="Nut", position=(0.30, 0.0, 0.0))
    c = SceneObject(name="c", type="Nut", position=(0.50, 0.0, 0.0))

    def mid(x: float, y: float) -> SceneObject:
        return SceneObject(name="a", type="Nut", position=(x, y, 0.0))

    assert geometry.between(mid(0.40, 0.0), b, c)
    assert geometry.between(mid(0.321, 0.0), b, c)       # t = 0.105: clear of the end
    assert not geometry.between(mid(0.319, 0.0), b, c)   # t = 0.095
    assert not geometry.between(mid(0.481, 0.0), b, c)   # t = 0.905
    assert geometry.between(mid(0.479, 0.0), b, c)
    assert geometry.between(mid(0.40, 0.069), b, c)      # 35 % of 20 cm = 7 cm off the line
    assert not geometry.between(mid(0.40, 0.071), b, c)
    assert not geometry.between(mid(0.40, -0.071), b, c)
    near = SceneObject(name="n", type="Nut", position=(0.34, 0.0, 0.0))
    assert geometry.between(mid(0.32, 0.029), b, near)   # short segments: 3 cm off at least
    assert not geometry.between(mid(0.32, 0.031), b, near)
    assert not geometry.between(b, b, c) and not geometry.between(mid(0.4, 0), b, b)
    same_place = SceneObject(name="d", type="Nut", position=(0.30, 0.0, 0.0))
    assert not geometry.between(mid(0.3, 0.0), b, same_place)


@pytest.mark.parametrize(("z", "height", "expected"), [
    (0.005, 0.01, True), (0.0099, 0.01, True), (0.0101, 0.01, False), (0.03, 0.01, False),
])
def test_on_the_table(z: float, height: float, expected: bool) -> None:
    assert geometry.on_table(part(0.4, 0.0, z, height)) is expected


def test_rows_are_counted_from_the_side_named() -> None:
    a = SceneObject(name="a", type="Nut", position=(0.3, 0.1, 0.02))
    assert geometry.row_key(a, "left") == 0.1
    assert geometry.row_key(a, "right") == -0.1
    assert geometry.row_key(a, "back") == 0.3
    assert geometry.row_key(a, "front") == -0.3
    assert geometry.row_key(a, "top") == 0.02
    assert geometry.row_key(a, "bottom") == -0.02
    assert geometry.row_key(a, "left", "operator") == -0.1
    assert geometry.row_key(a, "front", "operator") == 0.3
    assert geometry.row_key(a, "top", "operator") == 0.02


@pytest.mark.parametrize(("x", "y", "words"), [
    (0.50, 0.10, "far left, at (0.50, 0.10)"),
    (0.25, -0.10, "near right, at (0.25, -0.10)"),
    (0.40, 0.0, "centre middle, at (0.40, 0.00)"),
    (0.45, 0.03, "centre middle, at (0.45, 0.03)"),
    (0.30, -0.03, "centre middle, at (0.30, -0.03)"),
    (0.451, 0.031, "far left, at (0.45, 0.03)"),
    (0.299, -0.031, "near right, at (0.30, -0.03)"),
])
def test_place_words(x: float, y: float, words: str) -> None:
    assert geometry.place_words(SceneObject(name="a", type="Nut", position=(x, y, 0.0))) == words


@pytest.mark.parametrize(("relation", "y", "who", "expected"), [
    ("left_of", 0.1, "you", True), ("left_of", -0.1, "you", False),
    ("left_of", 0.1, "me", False), ("left_of", -0.1, "me", True),
    ("right_of", -0.1, "you", True), ("right_of", 0.1, "you", False),
    ("right_of", 0.1, "me", True),
    ("left_of", 0.004, "you", False), ("right_of", -0.004, "you", False),
    ("left_of", 0.006, "you", True), ("right_of", -0.006, "you", True),
    ("next_to", 0.0, "you", True), ("in_front_of", 0.0, "me", True), ("behind", 0.0, "you", False),
])
def test_the_side_of_the_table(relation: str, y: float, who: str, expected: bool) -> None:
    obj = SceneObject(name="a", type="Nut", position=(0.4, y, 0.0))
    assert geometry.side_of_table(relation, obj, who) is expected


@pytest.mark.parametrize(("relation", "dx", "dy"), [
    ("left_of", 0.0, MARGIN), ("right_of", 0.0, -MARGIN), ("behind", MARGIN, 0.0),
    ("in_front_of", -MARGIN, 0.0),
])
def test_an_offset_of_exactly_the_margin_is_no_direction(relation: str, dx: float,
                                                          dy: float) -> None:
    origin = SceneObject(name="o", type="Nut", position=(0.0, 0.0, 0.0))
    a = SceneObject(name="a", type="Nut", position=(dx, dy, 0.0))
    assert not geometry.holds(relation, a, origin)
    beyond = SceneObject(name="b", type="Nut", position=(2 * dx, 2 * dy, 0.0))
    assert geometry.holds(relation, beyond, origin)


@pytest.mark.parametrize("relation", ["in", "on", "left_of", "right_of", "behind",
                                      "in_front_of", "next_to"])
def test_a_placed_part_is_expected_where_the_relation_holds(relation: str) -> None:
    part = SceneObject(name="p", type="Nut", position=(0.30, 0.10, 0.003),
                       dimensions=(0.014, 0.014, 0.0065))
    where = geometry.placed_position(part, BOX, relation)
    placed = SceneObject(name="p", type="Nut", position=where, dimensions=part.dimensions)
    assert geometry.holds(relation, placed, BOX)
    assert geometry.holds("in", placed, BOX) is (relation == "in")
    assert geometry.holds("on", placed, BOX) is (relation == "on")


def test_a_placed_part_lies_on_the_floor_or_the_top_or_the_table() -> None:
    part = SceneObject(name="p", type="Nut", position=(0.30, 0.10, 0.003),
                       dimensions=(0.014, 0.014, 0.0065))
    assert geometry.placed_position(part, BOX, "in") == pytest.approx((0.45, 0.0, 0.00325))
    assert geometry.placed_position(part, BOX, "on") == pytest.approx((0.45, 0.0, 0.05325))
    assert geometry.placed_position(part, BOX, "left_of") == pytest.approx(
        (0.45, 0.045 + 0.007 + 0.02, 0.00325))
    assert geometry.placed_position(part, BOX, "in_front_of") == pytest.approx(
        (0.45 - 0.06 - 0.007 - 0.02, 0.0, 0.00325))
    # next to: on the side it comes from (here more in front than to the left)
    assert geometry.placed_position(part, BOX, "next_to") == pytest.approx(
        (0.45 - 0.06 - 0.007 - 0.02, 0.0, 0.00325))
    beside = SceneObject(name="q", type="Nut", position=(0.46, -0.3, 0.003),
                         dimensions=(0.014, 0.014, 0.0065))
    assert geometry.placed_position(beside, BOX, "next_to") == pytest.approx(
        (0.45, -(0.045 + 0.007 + 0.02), 0.00325))
    for x, y, expected in ((0.70, 0.01, (0.45 + 0.06 + 0.007 + 0.02, 0.0)),
                           (0.46, 0.30, (0.45, 0.045 + 0.007 + 0.02))):
        far = SceneObject(name="f", type="Nut", position=(x, y, 0.003),
                          dimensions=(0.014, 0.014, 0.0065))
        assert geometry.placed_position(far, BOX, "next_to")[:2] == pytest.approx(expected)


def test_the_operators_view_of_a_relation() -> None:
    assert geometry.robot_relation("left_of", "operator") == "right_of"
    assert geometry.robot_relation("behind", "operator") == "in_front_of"
    assert geometry.robot_relation("in", "operator") == "in"
    assert geometry.robot_relation("left_of", None) == "left_of"
