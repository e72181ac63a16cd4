"""The ``place`` skill: put a part in or on a container, or next to / left of … an object.

``request.destination`` is the scene object (its pose as memory holds it) and
``request.relation`` says where: ``in`` / ``on`` (onto its top, dropped from
``releaseHeight`` above it: a box's or tray's inside), ``next_to`` (the free side nearest to
where the part came from), ``left_of`` (+y, the robot's left), ``right_of`` (-y), ``behind``
(+x, further from the robot), ``in_front_of`` (-x), and ``to`` (``in`` for a container,
``next_to`` otherwise).

If no gripper holds the part, it is picked first (see ``semmem.actions.grasping``), with an
arm that reaches both the part and the destination. Then the part is carried at a safe
height, lowered straight down to ``releaseHeight`` above its resting height there, and let go.
The outcome is checked in the cell: a part that did not come to rest where it was asked is a
failure (``missed_destination``); other causes are those of the grasp (``unreachable``,
``collision``, ``no_grasp``, ``slipped``, ``wrong_object``).
"""

from __future__ import annotations

import math
from typing import TYPE_CHECKING, ClassVar

import numpy as np

from semmem.actions.base import SkillOutcome, SkillRequest
from semmem.actions.grasping import (
    CLEAR_Z,
    GraspParameters,
    arm_order,
    carry,
    grasp,
    holding_arm,
    ik_seeds,
    outcome_reporter,
    release,
    retreat,
    set_down,
    target_dimensions,
)
from semmem.errors import SkillError
from semmem.records import SceneObject
from semmem.sim.faults import SkillPhase
from semmem.sim.geometry import quat_to_matrix
from semmem.sim.kinematics import solve_ik
from semmem.sim.motion import follow_line, grasp_pose, move_joints, move_linear, plan_linear
from semmem.sim.robot import READY

if TYPE_CHECKING:
    from semmem.sim.cell import CellObject, SimCell

CONTAINER_TYPES = ("Box", "Tray", "Bin", "Container")
SIDES = {
    "left_of": (0.0, 1.0),
    "right_of": (0.0, -1.0),
    "behind": (1.0, 0.0),
    "in_front_of": (-1.0, 0.0),
}
RELATIONS = ("in", "on", "next_to", "to", *SIDES)
SIDE_GAP = 0.02
"""Free space between the destination's footprint and the part's, metres."""
SIDE_TOLERANCE = 0.05
"""How far from the planned spot a part may come to rest beside an object, metres."""


def _footprint_radius(dims: tuple[float, float, float]) -> float:
    return 0.5 * math.hypot(dims[0], dims[1])


def _resolve_relation(request: SkillRequest) -> str:
    relation = request.relation or "to"
    if relation not in RELATIONS:
        raise SkillError(f"expected a relation of {', '.join(RELATIONS)}, got {relation!r}")
    if relation == "to":
        dest = request.destination
        return "in" if dest is not None and dest.type in CONTAINER_TYPES else "next_to"
    return relation


def release_spots(
    destination: SceneObject,
    relation: str,
    part_dims: tuple[float, float, float],
    origin_xy: tuple[float, float],
) -> list[tuple[str, np.ndarray]]:
    """Candidate places where the part's bounding-box bottom should come to rest, best first.

    Returns:
        ``(relation, point)`` pairs; ``point`` is x, y and the height of the part's bottom.
    """
    dest_dims = target_dimensions(destination)
    centre = np.asarray(destination.position, dtype=float)
    if relation in ("in", "on"):
        top = centre[2] + dest_dims[2] / 2
        return [(relation, np.array([centre[0], centre[1], top]))]
    distance = _footprint_radius(dest_dims) + _footprint_radius(part_dims) + SIDE_GAP
    sides = (
        [relation]
        if relation in SIDES
        else sorted(
            SIDES,
            key=lambda s: math.hypot(
                centre[0] + SIDES[s][0] * distance - origin_xy[0],
                centre[1] + SIDES[s][1] * distance - origin_xy[1],
            ),
        )
    )
    return [
        (
            side,
            np.array(
                [centre[0] + SIDES[side][0] * distance, centre[1] + SIDES[side][1] * distance, 0.0]
            ),
        )
        for side in sides
    ]


class PlaceSkill:
    """Place a part in, on or beside a destination, picking it first if it is not held."""

    name: ClassVar[str] = "place"

    def run(self, cell: SimCell, request: SkillRequest) -> SkillOutcome:
        """Execute the place in the cell and report what happened.

        Raises:
            SkillError: the request has no destination or an unknown relation.
        """
        if request.destination is None:
            raise SkillError("expected a destination for 'place', got none")
        relation = _resolve_relation(request)

        outcome = outcome_reporter(cell)

        target = request.target
        dims = target_dimensions(target)
        params = GraspParameters.from_parameters(request.parameters, dims)
        origin_xy = (float(target.position[0]), float(target.position[1]))
        spots = release_spots(request.destination, relation, dims, origin_xy)
        grasp_height = max(0.0002, params.grasp_offset * dims[2])

        arm = holding_arm(cell)
        details: dict[str, object] = {"relation": relation}
        if arm is not None:
            held = cell.objects[str(cell.held[arm])]
            if target.type not in (None, "NewObject") and held.type_name not in (
                "NewObject",
                target.type,
            ):
                return outcome(
                    False,
                    f"the gripper holds a {held.type_name}, not {target.name}",
                    "wrong_object",
                    **details,
                )
        if arm is None:
            arms = [
                a
                for a in arm_order(target.position[1])
                if self._reaches(a, spots, grasp_height, params)
            ]
            if not arms:
                return outcome(
                    False,
                    f"no arm reaches both {target.name} and {request.destination.name}",
                    "unreachable",
                )
            result = grasp(cell, target, params, arms)
            details.update(result.details)
            if not result.ok or result.arm is None:
                return outcome(
                    False,
                    f"could not pick {target.name}: {result.message}",
                    result.cause,
                    **details,
                )
            arm = result.arm
        key = cell.held[arm]
        assert key is not None
        details["arm"] = arm

        pose = cell.robot.chains[arm].tcp(cell.robot.arm_q(arm))
        if pose[2, 3] < CLEAR_Z:
            up = pose.copy()
            up[2, 3] = CLEAR_Z
            move_linear(cell, arm, up, speed=0.08, watch=False)
        yaw = math.atan2(pose[1, 0], pose[0, 0]) - math.pi / 2.0
        held_body = cell.objects[key].body
        plan = None
        for side, spot in spots:
            release_z = spot[2] + grasp_height + params.release_height
            for candidate in (yaw, yaw + math.pi):
                high = grasp_pose(
                    (spot[0], spot[1], max(release_z + params.approach_height, CLEAR_Z)), candidate
                )
                low = grasp_pose((spot[0], spot[1], release_z), candidate)
                q_low = solve_ik(arm, low, cell.robot.arm_q(arm), extra_seeds=ik_seeds(arm))
                if q_low is None:
                    continue
                rise = plan_linear(cell, arm, high, start_q=q_low)
                if rise is not None:
                    plan = (side, spot, rise[-1], [*reversed(rise[:-1]), q_low])
                    break
            if plan is not None:
                break
        if plan is None:
            return outcome(
                False,
                f"arm {arm} cannot reach {request.destination.name}",
                "unreachable",
                **details,
            )
        side, spot, q_high, path = plan
        details["relation"] = side
        high_point = cell.robot.chains[arm].tcp(q_high)[:3, 3]
        cell.reached(SkillPhase.CARRYING, arm)
        moved = carry(cell, arm, high_point.tolist())
        lowered = None
        if moved.ok:
            low_now = cell.robot.chains[arm].tcp(cell.robot.arm_q(arm))
            low_now[2, 3] = spot[2] + grasp_height + params.release_height
            lowered = move_linear(cell, arm, low_now, speed=0.06, allowed={held_body})
            if lowered.cause == "unreachable":
                lowered = None
        elif moved.cause != "unreachable":
            set_down(cell, arm, params, dims)
            return outcome(
                False, f"could not carry {target.name}: {moved.message}; set it down",
                moved.cause, **details
            )
        if lowered is None:  # the planned way: a joint motion above the spot, then down
            moved = move_joints(cell, arm, q_high, allowed={held_body})
            if not moved.ok:
                set_down(cell, arm, params, dims)
                return outcome(
                    False, f"could not carry {target.name}: {moved.message}; set it down",
                    moved.cause, **details
                )
            lowered = follow_line(cell, arm, path, speed=0.06, allowed={held_body})
        if not lowered.ok:
            release(cell, arm, params.opening_for(dims), params.grasp_force)
            retreat(cell, arm)
            return outcome(
                False, f"could not lower {target.name}: {lowered.message}", lowered.cause, **details
            )
        if holding_arm(cell, key) != arm:
            retreat(cell, arm)
            return outcome(
                False, f"{target.name} slipped out of the gripper on the way", "slipped", **details
            )
        cell.reached(SkillPhase.RELEASING, arm)
        release(cell, arm, params.opening_for(dims), params.grasp_force)
        retreat(cell, arm)
        cell.run(0.3)
        if not _arrived(cell, cell.objects[key], request.destination, side, spot):
            return outcome(
                False,
                f"{target.name} did not come to rest "
                f"{side.replace('_', ' ')} {request.destination.name}",
                "missed_destination",
                **details,
            )
        return outcome(
            True,
            f"put {target.name} {side.replace('_', ' ')} {request.destination.name}",
            None,
            **details,
        )

    @staticmethod
    def _reaches(
        arm: str, spots: list[tuple[str, np.ndarray]], grasp_height: float, params: GraspParameters
    ) -> bool:
        for _, spot in spots:
            z = spot[2] + grasp_height + params.release_height
            for yaw in (0.0, math.pi / 2):
                pose = grasp_pose((spot[0], spot[1], z), yaw)
                if (
                    solve_ik(arm, pose, np.asarray(READY[arm]), extra_seeds=ik_seeds(arm))
                    is not None
                ):
                    return True
        return False


def _nearest_object(cell: SimCell, destination: SceneObject, exclude: str) -> CellObject | None:
    """The cell object that stands for the destination (its type, nearest to its pose)."""
    best, best_d = None, 0.1
    for obj in cell.objects.values():
        if obj.key == exclude or (destination.type and obj.type_name != destination.type):
            continue
        position, _ = cell.object_pose(obj.key)
        d = float(np.linalg.norm(position[:2] - np.asarray(destination.position[:2])))
        if d < best_d:
            best, best_d = obj, d
    return best


def _arrived(
    cell: SimCell, part: CellObject, destination: SceneObject, relation: str, spot: np.ndarray
) -> bool:
    """Whether the part rests where the relation asked (checked on the simulator's state)."""
    position, _ = cell.object_pose(part.key)
    dest = _nearest_object(cell, destination, part.key)
    if dest is None:
        return False
    dest_position, dest_quat = cell.object_pose(dest.key)
    local = quat_to_matrix(dest_quat).T @ (position - dest_position)
    ex, ey, ez = dest.model.extents
    if relation in ("in", "on"):
        inside = abs(local[0]) < ex / 2 and abs(local[1]) < ey / 2
        return bool(inside and -ez / 2 < local[2] < ez / 2 + part.model.extents[2] + 0.01)
    direction = np.array([*SIDES[relation], 0.0])
    offset = position - dest_position
    on_side = float(offset @ direction) > _footprint_radius(dest.model.extents)
    near = float(np.linalg.norm(position[:2] - spot[:2])) < SIDE_TOLERANCE
    on_table = cell.lowest_point(part.key) < 0.003  # resting on the table, in any attitude
    return bool(on_side and near and on_table)
