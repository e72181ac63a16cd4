"""Spatial relations, sizes and positions in words, from poses and dimensions.

All in the robot base frame (x forward, y left, z up). "left"/"right" are the robot's unless
the relation's frame is ``operator``: the operator faces the robot, so the operator's left is
the robot's right and the operator's "behind" is closer to the robot.
"""

from __future__ import annotations

import math
from collections.abc import Iterable

from semmem.records import SceneObject

DEFAULT_EXTENT = 0.02  # metres, for objects whose dimensions are not known
NEXT_TO_GAP = 0.06     # metres between the footprints that still counts as "next to"
MARGIN = 0.005         # metres: "left of" needs at least this much offset
SHALLOW = 0.03         # metres: what rests inside an anchor this low (a tray) is "on" it too


def half_extents(obj: SceneObject) -> tuple[float, float, float]:
    """Half the bounding box along the base frame's axes (yaw taken into account)."""
    ex, ey, ez = obj.dimensions or (DEFAULT_EXTENT, DEFAULT_EXTENT, DEFAULT_EXTENT)
    yaw = obj.orientation[2]
    c, s = abs(math.cos(yaw)), abs(math.sin(yaw))
    return ((c * ex + s * ey) / 2, (s * ex + c * ey) / 2, ez / 2)


def largest_extent(obj: SceneObject) -> float | None:
    """The object's largest extent, or None when its dimensions are not known."""
    return max(obj.dimensions) if obj.dimensions else None


def volume(obj: SceneObject) -> float | None:
    if not obj.dimensions:
        return None
    x, y, z = obj.dimensions
    return x * y * z


_OPERATOR_VIEW = {"left_of": "right_of", "right_of": "left_of", "behind": "in_front_of",
                  "in_front_of": "behind"}


def robot_relation(relation: str, frame: str | None) -> str:
    """The relation seen from the robot: the operator faces it, so the operator's "left of" is
    the robot's "right of" and the operator's "behind" is nearer the robot."""
    return _OPERATOR_VIEW.get(relation, relation) if frame == "operator" else relation


def holds(relation: str, a: SceneObject, b: SceneObject, frame: str | None = None) -> bool:
    """Whether ``a`` stands in ``relation`` to ``b``.

    Args:
        relation: ``in``, ``on``, ``next_to``, ``left_of``, ``right_of``, ``behind``,
            ``in_front_of``, ``to``, ``above``, ``under`` (``between`` has two anchors:
            ``between``).
        a: the object described.
        b: the anchor.
        frame: None for the robot's point of view, ``operator`` for the operator's.
    """
    if a.name == b.name:
        return False
    relation = robot_relation(relation, frame)
    ax, ay, az = a.position
    bx, by, bz = b.position
    hax, hay, haz = half_extents(a)
    hbx, hby, hbz = half_extents(b)
    inside_xy = abs(ax - bx) <= hbx and abs(ay - by) <= hby
    if relation == "in":  # within the footprint, its bottom below the rim
        return inside_xy and (bz - hbz - 0.005) <= az and (az - haz) < (bz + hbz - 0.002)
    if relation == "on":  # resting on its top; on a shallow anchor (a tray), on its floor too
        top, bottom = bz + hbz, az - haz
        if inside_xy and abs(bottom - top) <= 0.01:
            return True
        return inside_xy and 2 * hbz <= SHALLOW and (bz - hbz - 0.005) <= bottom <= top
    if relation in ("above", "under"):
        upper, lower = (a, b) if relation == "above" else (b, a)
        (ux, uy, uz), (lx, ly, lz) = upper.position, lower.position
        hu, hl = half_extents(upper), half_extents(lower)
        over = abs(ux - lx) <= hl[0] + hu[0] and abs(uy - ly) <= hl[1] + hu[1]
        return over and (uz - hu[2]) >= (lz + hl[2]) - 0.005
    if relation in ("next_to", "to"):
        gap_x = abs(ax - bx) - hax - hbx
        gap_y = abs(ay - by) - hay - hby
        return max(gap_x, gap_y) <= NEXT_TO_GAP and not inside_xy
    dx, dy = ax - bx, ay - by
    # directions: a cone of about 127 degrees around the axis, clear of a small margin
    if relation == "left_of":
        return dy > MARGIN and dy >= 0.5 * abs(dx)
    if relation == "right_of":
        return -dy > MARGIN and -dy >= 0.5 * abs(dx)
    if relation == "behind":
        return dx > MARGIN and dx >= 0.5 * abs(dy)
    if relation == "in_front_of":
        return -dx > MARGIN and -dx >= 0.5 * abs(dy)
    raise ValueError(f"unknown relation {relation!r}")


#: Where the participants are, in the table plane (robot base frame): the robot at its base;
#: the operator across the table, facing the robot (docs/interfaces.md, conventions), taken
#: 0.25 m beyond the far edge of the cell's table (x = 0.95 m).
ROBOT_XY = (0.0, 0.0)
OPERATOR_XY = (1.2, 0.0)


def plane_distance(obj: SceneObject, xy: tuple[float, float]) -> float:
    """Distance in the table plane from ``obj``'s centre to the point ``xy``."""
    return math.hypot(obj.position[0] - xy[0], obj.position[1] - xy[1])


PLACE_GAP = 0.02
"""Metres between the footprints of a part placed beside an object and the object (expected)."""
_DIRECTIONS = {"left_of": (0, 1), "right_of": (0, -1), "behind": (1, 0), "in_front_of": (-1, 0)}


def placed_position(obj: SceneObject, destination: SceneObject,
                    relation: str) -> tuple[float, float, float]:
    """Where ``obj`` is expected to lie once placed in ``relation`` to ``destination`` (robot
    base frame): on the floor of a container for ``in``, on its top for ``on``, beside it on
    the table, ``PLACE_GAP`` apart, for the directions; ``next_to`` on the side ``obj`` is on.
    """
    dx, dy, dz = destination.position
    hx, hy, hz = half_extents(destination)
    ox, oy, oz = half_extents(obj)
    if relation == "in":
        return (dx, dy, dz - hz + oz)
    if relation in ("on", "above"):
        return (dx, dy, dz + hz + oz)
    if relation in _DIRECTIONS:
        ux, uy = _DIRECTIONS[relation]
    else:  # next_to: the side of the destination the object comes from
        ax, ay = obj.position[0] - dx, obj.position[1] - dy
        ux, uy = ((1 if ax >= 0 else -1), 0) if abs(ax) > abs(ay) else (0, (1 if ay >= 0 else -1))
    return (dx + ux * (hx + ox + PLACE_GAP), dy + uy * (hy + oy + PLACE_GAP), oz)


def between(a: SceneObject, b: SceneObject, c: SceneObject) -> bool:
    """Whether ``a`` lies between ``b`` and ``c`` in the table plane: its centre projects
    inside the segment from ``b`` to ``c`` (clear of both ends) and lies near that segment.
    Anchors less than 0.1 mm apart are one place: nothing lies between them."""
    if a.name in (b.name, c.name) or b.name == c.name:
        return False
    (ax, ay, _), (bx, by, _), (cx, cy, _) = a.position, b.position, c.position
    dx, dy = cx - bx, cy - by
    length2 = dx * dx + dy * dy
    if length2 < 1e-8:
        return False
    t = ((ax - bx) * dx + (ay - by) * dy) / length2
    off = abs((ax - bx) * dy - (ay - by) * dx) / math.sqrt(length2)
    return 0.1 < t < 0.9 and off <= max(0.03, 0.35 * math.sqrt(length2))


def on_table(obj: SceneObject, containers: Iterable[SceneObject] = ()) -> bool:
    """Whether an object rests on the table surface (z = 0), not on something nor in one of
    ``containers`` (a box's floor lies on the table too: a part in it is not on the table)."""
    return obj.position[2] - half_extents(obj)[2] <= 0.005 and not any(
        holds("in", obj, c) for c in containers)


#: Sort keys of the sides a row is counted from (robot's view): larger first.
ROW_AXES = {"left": (1, 1.0), "right": (1, -1.0), "back": (0, 1.0), "front": (0, -1.0),
            "top": (2, 1.0), "bottom": (2, -1.0)}
OPERATOR_SIDE = {"left": "right", "right": "left", "front": "back", "back": "front"}


def row_key(obj: SceneObject, side: str, frame: str | None = None) -> float:
    """How far ``obj`` lies towards ``side`` (larger: nearer that side's end of the row)."""
    if frame == "operator":
        side = OPERATOR_SIDE.get(side, side)
    axis, sign = ROW_AXES[side]
    return sign * obj.position[axis]


def place_words(obj: SceneObject) -> str:
    """Where an object lies, in words a person at the cell understands."""
    x, y, _ = obj.position
    side = "left" if y > 0.03 else "right" if y < -0.03 else "middle"
    depth = "far" if x > 0.45 else "near" if x < 0.3 else "centre"
    return f"{depth} {side}, at ({x:.2f}, {y:.2f})"


def side_of_table(relation: str, obj: SceneObject, who: str) -> bool:
    """"on my left" (who = ``me``: the operator, facing the robot) or "on your left" (who =
    ``you``: the robot): which half of the table the object lies in."""
    _, y, _ = obj.position
    robot_left = y > MARGIN
    robot_right = y < -MARGIN
    if who == "me":
        robot_left, robot_right = robot_right, robot_left
    if relation == "left_of":
        return robot_left
    if relation == "right_of":
        return robot_right
    return relation in ("next_to", "in_front_of")
