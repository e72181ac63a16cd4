"""Planning the replay of a demonstration anew for the pose at hand, before anything moves.

A demonstration (``semmem.actions.demonstration``) keeps gripper poses relative to the part,
to the destination or to the robot base, and gripper events. Replaying it on a part lying
elsewhere is planning: the poses are turned into the robot base frame from the poses memory
holds now, and a motion of one arm is searched that passes through them, within the joint
limits and clear of what the cell is known to hold (``semmem.sim.clearance``). Only a motion
planned whole is executed; otherwise the replay is refused with the reason, nothing moved.

The steps are read in **runs**: steps reached one from the other by straight lines in one
frame (an approach, the grasp and the lift in the part's frame; the lowering, the release and
the rise in the destination's). The run that grasps is planned from the grasp outwards (the
grasp, low over the table, is the hardest pose: it is solved first, then the straight lines up
from it), any other run from where the arm enters it or, when that fails, from its gripper
event outwards. Runs are joined by **transits**, planned anew for the poses at hand: a joint
motion while the hand is empty; while it holds the part, the demonstrated straight line, else
a rise to the clear height and a level line, else a joint motion high above the table. What a
demonstration recorded between the part and the destination belongs to the poses it was
recorded at and is not followed.

The part's symmetries choose among grasps that grip it the same way: the gripper's half turn
for every part, the flats of a hexagon, any turn of a round part standing up, a quarter turn
of a square one (``replay_turns``). Both arms are tried, the one on the part's side first, and
of a part's equivalent grasps the ones nearest the arm's present pose first (at most
``MAX_TURNS``). The arm that does not move is checked where it stands; when only it is in the
way, the plan is made again with it moved aside (``PARK``), which the replay does first.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

import numpy as np
from numpy.typing import NDArray

from semmem.actions.base import SkillRequest
from semmem.actions.demonstration import Demonstration, DemoStep, object_frame, to_world
from semmem.actions.grasping import (
    CLEAR_Z,
    HIGH_Z,
    arm_order,
    grasp_yaws,
    ik_seeds,
    target_dimensions,
)
from semmem.errors import SkillError
from semmem.records import SceneObject
from semmem.sim.clearance import TABLE, Clearance, HeldPart, Solid, cell_fixtures, open_box
from semmem.sim.geometry import wrap_angle
from semmem.sim.kinematics import solve_ik
from semmem.sim.motion import grasp_pose, plan_linear
from semmem.sim.robot import PARK
from semmem.sim.yumi_model import ARMS

if TYPE_CHECKING:
    from semmem.sim.cell import SimCell

Joints = NDArray[np.float64]
MIN_FINGERTIP_Z = 0.0002
"""The fingertips never aim lower than this above the table, metres."""
ROUND = 0.1
"""A footprint whose sides differ by at most this share is round (or square)."""
IK_SOLUTIONS = 3
"""Distinct joint solutions tried for the pose a run is planned from."""
MAX_TURNS = 6
"""Of a part's equivalent grasps, how many each arm tries (the nearest to its joints)."""
CONTAINER_TYPES = frozenset({"Box", "Tray", "Bin", "Container"})
CONTAINER_WALL = 0.004
"""Wall thickness assumed for a container destination when checking clearance, metres."""


@dataclass(frozen=True)
class Move:
    """One motion of the plan: a joint motion to ``path[-1]`` or a straight line along
    ``path``; ``step`` is the demonstration step reached at its end (None: a transit)."""

    kind: str
    path: list[Joints]
    step: int | None
    what: str


@dataclass(frozen=True)
class ReplayPlan:
    """A motion of one arm through every step, checked before anything moves; ``parked``:
    the other arm, when it has to move out of the way (to ``PARK``) first."""

    arm: str
    moves: tuple[Move, ...]
    poses: tuple[NDArray[np.float64], ...]
    turn: float
    parked: str | None = None


@dataclass(frozen=True)
class Refusal:
    """Why no arm can follow the demonstration here (``cause``: ``unreachable`` or
    ``collision``); ``other_arm``: some way was blocked only by the arm that stood still."""

    message: str
    cause: str
    other_arm: bool = False


@dataclass
class _Attempt:
    """How far one arm and grasp got, for the refusal's reason."""

    arm: str
    reached: int = -1
    failed_at: int = -1
    reason: str = ""
    collision: bool = False
    other_arm: bool = False


@dataclass(frozen=True)
class _Run:
    start: int
    end: int  # inclusive

    def indices(self) -> range:
        return range(self.start, self.end + 1)


@dataclass
class _Context:
    cell: SimCell
    arm: str
    demo: Demonstration
    poses: list[NDArray[np.float64]]
    clearance: Clearance
    target: SceneObject
    attempt: _Attempt
    openings: list[float] = field(default_factory=list)
    holding: list[bool] = field(default_factory=list)
    held: HeldPart | None = None
    names: list[str] = field(default_factory=list)


# ------------------------------------------------------------------------------ reading
def phases(demo: Demonstration) -> list[str]:
    """What each step is for, in words: approach, grasp, lift, carry, lower, release,
    retreat (or move, in a demonstration that grips nothing)."""
    out: list[str] = []
    closed = opened = False
    for step in demo.steps:
        if step.gripper == "close" and not closed:
            out.append("grasp")
            closed = True
        elif step.gripper == "open" and closed and not opened:
            out.append("release")
            opened = True
        elif not closed:
            out.append("approach" if any(s.gripper == "close" for s in demo.steps) else "move")
        elif opened:
            out.append("retreat")
        elif step.frame == "object":
            out.append("lift")
        else:
            previous = out[-1]
            out.append("carry" if previous in ("lift", "grasp") else "lower")
    return out


def runs(demo: Demonstration) -> list[_Run]:
    """The steps in runs: each step after a run's first is reached by a straight line in the
    same frame as the one before."""
    out: list[_Run] = []
    start = 0
    for i in range(1, len(demo.steps)):
        step, before = demo.steps[i], demo.steps[i - 1]
        if step.motion == "joint" or step.frame != before.frame:
            out.append(_Run(start, i - 1))
            start = i
    out.append(_Run(start, len(demo.steps) - 1))
    return out


def replay_turns(target: SceneObject) -> list[float]:
    """Turns of the demonstrated grasp about the table normal that grip the part the same
    way: the part's symmetries (``grasp_yaws``), and any turn in steps of 30° of a round part
    standing up (cylinder, sphere, ring), a quarter turn of a square one."""
    dims = target_dimensions(target)
    long_side, short_side = max(dims[0], dims[1]), min(dims[0], dims[1])
    round_footprint = long_side - short_side <= ROUND * long_side
    turns = grasp_yaws(target, 0.0)
    step = None
    if round_footprint and (target.shape or "") in ("cylindrical", "spherical", "ring"):
        step = math.pi / 6
    elif round_footprint and len(turns) <= 2:
        step = math.pi / 2
    if step is not None:
        turns = [k * step for k in range(round(2 * math.pi / step))]
    return turns


def step_in_base(step: DemoStep, request: SkillRequest) -> tuple[np.ndarray, float]:
    """A step's fingertip position and gripper yaw in the robot base frame.

    Raises:
        SkillError: the step is relative to a destination and the request names none.
    """
    if step.frame == "base":
        return np.asarray(step.pose[:3], dtype=float), float(step.pose[3])
    if step.frame == "destination":
        if request.destination is None:
            raise SkillError(f"expected a destination for '{request.action_individual}': its "
                             "demonstration puts the part somewhere")
        origin, yaw = object_frame(request.destination)
    else:
        origin, yaw = object_frame(request.target)
    return to_world(step.pose, origin, yaw)


def step_poses(demo: Demonstration, request: SkillRequest, turn: float,
               flip: float = 0.0) -> list[NDArray[np.float64]]:
    """The fingertip poses of every step in the base frame: the gripper turned by ``turn`` in
    the part's frame; in the other frames, of two yaws half a turn apart the one nearer the
    step before, turned by ``flip`` more."""
    poses = []
    previous: float | None = None
    for step in demo.steps:
        point, gripper_yaw = step_in_base(step, request)
        point[2] = max(point[2], MIN_FINGERTIP_Z)
        if step.frame == "object":
            gripper_yaw += turn
        else:
            if previous is not None:
                gripper_yaw = previous + wrap_angle(gripper_yaw - previous + math.pi / 2) \
                    - math.pi / 2
            gripper_yaw += flip
        previous = gripper_yaw
        poses.append(grasp_pose(point.tolist(), gripper_yaw))
    return poses


# ------------------------------------------------------------------------------ planning
def known_solids(request: SkillRequest) -> list[Solid]:
    """What the planner keeps clear of: the cell's fixtures, the part, the destination (an
    open box when it is a container) and the other objects memory holds."""
    solids = list(cell_fixtures())
    solids.append(_solid(request.target))
    if request.destination is not None:
        if (request.destination.type or "") in CONTAINER_TYPES:
            dims = target_dimensions(request.destination)
            solids.extend(open_box(request.destination.name,
                                   tuple(float(v) for v in request.destination.position),
                                   float(request.destination.orientation[2]), dims,
                                   CONTAINER_WALL))
        else:
            solids.append(_solid(request.destination))
    solids.extend(_solid(o) for o in request.obstacles
                  if o.name not in (request.target.name,
                                    request.destination.name if request.destination else None))
    return solids


def _solid(obj: SceneObject) -> Solid:
    dims = target_dimensions(obj)
    return Solid(obj.name, tuple(float(v) for v in obj.position),  # type: ignore[arg-type]
                 float(obj.orientation[2]), dims)


def plan_replay(cell: SimCell, demo: Demonstration, request: SkillRequest,
                clearance: Clearance) -> ReplayPlan | Refusal:
    """Plan the whole replay for one arm (either, the part's side first), or say why none;
    when the arm that stands still is in the way, with that arm moved out of it.

    Raises:
        SkillError: a step is relative to a destination and the request names none.
    """
    first = _plan_arms(cell, demo, request, clearance, park=False)
    if isinstance(first, ReplayPlan) or not first.other_arm:
        return first
    parked = _plan_arms(cell, demo, request, clearance, park=True)
    return parked if isinstance(parked, ReplayPlan) else first


def _plan_arms(cell: SimCell, demo: Demonstration, request: SkillRequest,
               clearance: Clearance, *, park: bool) -> ReplayPlan | Refusal:
    target = request.target
    origin, _ = object_frame(target)
    attempts: list[_Attempt] = []
    turns = replay_turns(target)
    for arm in arm_order(float(origin[1])):
        other = next(a for a in ARMS if a != arm)
        standing = cell.robot.arm_q(other)
        clearance.rest(arm, cell.robot.arm_q(arm))
        clearance.rest(other, standing)
        if park:
            blocked = clearance.path_collision(other, [np.asarray(PARK[other])],
                                               start=standing, opening=0.0)
            if blocked is not None:
                attempts.append(_Attempt(arm, reason=f"arm {other} cannot move out of its way: "
                                         f"{blocked.text}", collision=True))
                continue
            clearance.rest(other, PARK[other])
        ranked = _ranked_turns(cell, arm, demo, request, turns)
        if not ranked:
            attempts.append(_Attempt(arm, reason=f"it reaches no grasp of {target.name} that "
                                     "the demonstration shows, within its joint limits"))
            continue
        for turn in ranked:
            for flip in (0.0, math.pi):
                poses = step_poses(demo, request, turn, flip)
                attempt = _Attempt(arm)
                attempts.append(attempt)
                context = _Context(cell, arm, demo, poses, clearance, target, attempt)
                moves = _plan_arm(context)
                if moves is not None:
                    clearance.rest(other, standing)
                    return ReplayPlan(arm, tuple(moves), tuple(poses), turn,
                                      other if park else None)
                if not any(s.frame != "object" for s in demo.steps):
                    break  # the flip turns nothing
        clearance.rest(other, standing)
    return _refusal(demo, target, attempts)


def _ranked_turns(cell: SimCell, arm: str, demo: Demonstration, request: SkillRequest,
                  turns: Sequence[float]) -> list[float]:
    """The turns whose anchor pose the arm reaches, nearest to its present joints first."""
    anchor = _anchor(demo, runs(demo)[0])
    q_now = cell.robot.arm_q(arm)
    ranked = []
    for turn in turns:
        pose = step_poses(demo, request, turn)[anchor]
        q = solve_ik(arm, pose, q_now, extra_seeds=ik_seeds(arm))
        if q is not None:
            ranked.append((float(np.sum(np.abs(q - q_now))), turn))
    return [turn for _, turn in sorted(ranked)][:MAX_TURNS]


def _plan_arm(ctx: _Context) -> list[Move] | None:
    """Every move of the replay for one arm and one set of poses, or None (``ctx.attempt``
    says why)."""
    demo = ctx.demo
    _gripper_states(ctx)
    q = ctx.cell.robot.arm_q(ctx.arm)
    moves: list[Move] = []
    for index, run in enumerate(runs(demo)):
        holding = ctx.holding[run.start - 1] if run.start > 0 else False
        planned = (_enter_first(ctx, run, q) if index == 0
                   else _enter(ctx, run, q, holding))
        if planned is None:
            return None
        moves.extend(planned)
        q = planned[-1].path[-1]
    return moves


def _gripper_states(ctx: _Context) -> None:
    """The fingers' opening and whether a part is held after each step."""
    opening = ctx.cell.robot.opening(ctx.arm)
    width = min(target_dimensions(ctx.target)[:2])
    holding = False
    for step in ctx.demo.steps:
        if step.gripper == "open":
            opening, holding = step.width, False
        elif step.gripper == "close":
            opening, holding = width, True
        ctx.openings.append(opening)
        ctx.holding.append(holding)


def _anchor(demo: Demonstration, run: _Run) -> int:
    """The step a run is planned from: its grasp, else its release, else its lowest pose."""
    for event in ("close", "open"):
        for i in run.indices():
            if demo.steps[i].gripper == event:
                return i
    return min(run.indices(), key=lambda i: demo.steps[i].pose[2])


def _enter_first(ctx: _Context, run: _Run, q_now: Joints) -> list[Move] | None:
    """The first run, planned from its anchor, entered by a joint motion from rest."""
    return _enter_free(ctx, run, q_now, ctx.cell.robot.opening(ctx.arm))


def _enter_free(ctx: _Context, run: _Run, q_now: Joints, opening: float) -> list[Move] | None:
    """A run entered with an empty hand: planned from its anchor, reached by a joint motion."""
    for lines in _anchored(ctx, run, None):
        transit = Move("joint", lines[0].path, run.start, _phase(ctx, run.start))
        if _clear(ctx, transit, q_now, holding=False, opening=opening):
            _reached(ctx, run.start)
            return [transit, *lines[1:]]
    return None


def _enter(ctx: _Context, run: _Run, q_now: Joints, holding: bool) -> list[Move] | None:
    """A later run: entered the demonstrated way, or by a transit planned anew."""
    first = run.start
    pose = ctx.poses[first]
    opening = ctx.openings[first - 1]
    if not holding:
        return _enter_free(ctx, run, q_now, opening)
    for way in _carries(ctx, q_now, pose, first):
        if not _clear_all(ctx, way, q_now, holding=True, opening=opening):
            continue
        _reached(ctx, first)
        rest = _forward(ctx, run, way[-1].path[-1])
        if rest is not None:
            return [*way, *rest]
    for lines in _anchored(ctx, run, None):
        high = _high_transit(ctx, q_now, lines[0].path[0], first)
        if high is not None and _clear_all(ctx, high, q_now, holding=True, opening=opening):
            _reached(ctx, first)
            return [*high, *lines[1:]]
    _failed(ctx, first, f"no way to carry the part to the {_phase(ctx, first)} pose "
            f"{_where(pose)} was found")
    return None


def _carries(ctx: _Context, q_now: Joints, pose: NDArray[np.float64],
             step: int) -> Iterator[list[Move]]:
    """Ways to carry the part to a run's first pose, each planned only when the one before
    did not work: the demonstrated straight line, then a level carry at the clear height."""
    if ctx.demo.steps[step].motion == "linear":
        line = plan_linear(ctx.cell, ctx.arm, pose, start_q=q_now)
        if line is not None:
            yield [Move("line", line, step, _phase(ctx, step))]
    level = _level_carry(ctx, q_now, pose, step)
    if level is not None:
        yield level


def _forward(ctx: _Context, run: _Run, q_start: Joints) -> list[Move] | None:
    """Straight lines from the run's first step (reached at ``q_start``) to its last."""
    moves: list[Move] = []
    q = q_start
    for i in range(run.start + 1, run.end + 1):
        path = plan_linear(ctx.cell, ctx.arm, ctx.poses[i], start_q=q)
        if path is None:
            _failed(ctx, i, f"no straight line reaches the {_phase(ctx, i)} pose "
                    f"{_where(ctx.poses[i])}")
            return None
        move = Move("line", path, i, _phase(ctx, i))
        if not _clear(ctx, move, q, holding=ctx.holding[i - 1], opening=ctx.openings[i - 1]):
            return None
        _reached(ctx, i)
        moves.append(move)
        q = path[-1]
    return moves


def _anchored(ctx: _Context, run: _Run, q_near: Joints | None) -> Iterator[list[Move]]:
    """The run planned from its anchor outwards, for each of a few joint solutions there that
    works (planned as they are asked for): a ``start`` move holding the joints of the run's
    first step, then its lines."""
    anchor = _anchor(ctx.demo, run)
    seeds = [ctx.cell.robot.arm_q(ctx.arm)] if q_near is None else [q_near]
    solutions = _ik_solutions(ctx.arm, ctx.poses[anchor], seeds)
    if not solutions:
        _failed(ctx, anchor, f"the {_phase(ctx, anchor)} pose {_where(ctx.poses[anchor])} is "
                "out of reach within the joint limits")
        return
    for q_anchor in solutions:
        joints = {anchor: q_anchor}
        lines: dict[int, list[Joints]] = {}
        for i in range(anchor - 1, run.start - 1, -1):
            path = plan_linear(ctx.cell, ctx.arm, ctx.poses[i], start_q=joints[i + 1])
            if path is None:
                _failed(ctx, i + 1, f"no straight line reaches the {_phase(ctx, i + 1)} pose "
                        f"{_where(ctx.poses[i + 1])} from the {_phase(ctx, i)} pose")
                break
            joints[i] = path[-1]
            lines[i + 1] = [*reversed(path[:-1]), joints[i + 1]]
        else:
            moves = [Move("start", [joints[run.start]], run.start, _phase(ctx, run.start))]
            for i in range(run.start + 1, anchor + 1):
                move = Move("line", lines[i], i, _phase(ctx, i))
                if not _clear(ctx, move, joints[i - 1], holding=ctx.holding[i - 1],
                              opening=ctx.openings[i - 1]):
                    break
                _reached(ctx, i)
                moves.append(move)
            else:
                rest = _forward(ctx, _Run(anchor, run.end), q_anchor)
                if rest is not None:
                    yield [*moves, *rest]


def _level_carry(ctx: _Context, q_now: Joints, pose: NDArray[np.float64],
                 step: int) -> list[Move] | None:
    """Rise straight to the clear height, travel level above ``pose``, go straight to it."""
    chain = ctx.cell.robot.chains[ctx.arm]
    now = chain.tcp(q_now)
    height = max(CLEAR_Z, float(now[2, 3]), float(pose[2, 3]))
    moves = _rise(ctx, q_now, height)
    if moves is None:
        return None
    q = moves[-1].path[-1] if moves else q_now
    above = pose.copy()
    above[2, 3] = height
    path = plan_linear(ctx.cell, ctx.arm, above, start_q=q)
    if path is None:
        return None
    moves.append(Move("line", path, None, "carry the part"))
    q = path[-1]
    if height - float(pose[2, 3]) > 1e-3:
        path = plan_linear(ctx.cell, ctx.arm, pose, start_q=q)
        if path is None:
            return None
        moves.append(Move("line", path, step, _phase(ctx, step)))
    else:
        moves[-1] = Move("line", moves[-1].path, step, _phase(ctx, step))
    return moves


def _rise(ctx: _Context, q: Joints, height: float) -> list[Move] | None:
    """A straight rise with the part to ``height`` (no move when it is that high already;
    None when no straight line goes up)."""
    now = ctx.cell.robot.chains[ctx.arm].tcp(q)
    if float(now[2, 3]) >= height - 1e-3:
        return []
    up = now.copy()
    up[2, 3] = height
    path = plan_linear(ctx.cell, ctx.arm, up, start_q=q)
    return None if path is None else [Move("line", path, None, "rise with the part")]


def _high_transit(ctx: _Context, q_now: Joints, q_goal: Joints,
                  step: int) -> list[Move] | None:
    """Rise straight to ``HIGH_Z``, a joint motion to high above the goal, straight down."""
    chain = ctx.cell.robot.chains[ctx.arm]
    goal = chain.tcp(q_goal)
    moves = _rise(ctx, q_now, HIGH_Z)
    if moves is None:
        return None
    above = goal.copy()
    above[2, 3] = max(HIGH_Z, float(goal[2, 3]))
    rise = plan_linear(ctx.cell, ctx.arm, above, start_q=q_goal)
    if rise is None:
        return None
    moves.append(Move("joint", [rise[-1]], None, "carry the part"))
    moves.append(Move("line", [*reversed(rise[:-1]), q_goal], step, _phase(ctx, step)))
    return moves


def _ik_solutions(arm: str, pose: NDArray[np.float64], seeds: Sequence[Joints]) -> list[Joints]:
    """A few distinct joint solutions for ``pose``: from the given seeds first, then from
    the ready pose and a fixed spread over the joints."""
    found: list[Joints] = []
    for seed in (*seeds, *ik_seeds(arm)):
        q = solve_ik(arm, pose, seed)
        if q is None or any(float(np.max(np.abs(q - f))) < 0.3 for f in found):
            continue
        found.append(q)
        if len(found) >= IK_SOLUTIONS:
            break
    return found


# ------------------------------------------------------------------------------ checking
def _clear(ctx: _Context, move: Move, q_from: Joints, *, holding: bool, opening: float) -> bool:
    """Whether the move is clear of what the cell holds (else ``ctx.attempt`` says what).

    The part, once held, moves with the fingers: its solid where it lay is left out, and a
    part being lifted may touch the table it rests on."""
    if move.kind == "start":
        return True
    held = _held_part(ctx) if holding else None
    ignore = {ctx.target.name} if holding else set()
    held_ignore = {ctx.target.name} | ({TABLE} if move.what == "lift" else set())
    problem = ctx.clearance.path_collision(ctx.arm, move.path, start=q_from, opening=opening,
                                           held=held, ignore=ignore, held_ignore=held_ignore)
    if problem is None:
        return True
    ctx.attempt.other_arm = ctx.attempt.other_arm or problem.other_arm
    _failed(ctx, move.step if move.step is not None else ctx.attempt.reached + 1,
            f"{problem.text} on the way to the {move.what} pose", collision=True)
    return False


def _clear_all(ctx: _Context, moves: Sequence[Move], q_from: Joints, *, holding: bool,
               opening: float) -> bool:
    q = q_from
    for move in moves:
        if not _clear(ctx, move, q, holding=holding, opening=opening):
            return False
        q = move.path[-1]
    return True


def _held_part(ctx: _Context) -> HeldPart:
    """The part as the fingers hold it after the grasp (planned, not felt)."""
    if ctx.held is None:
        grasp = next(i for i, s in enumerate(ctx.demo.steps) if s.gripper == "close")
        origin, yaw = object_frame(ctx.target)
        ctx.held = HeldPart.gripped(target_dimensions(ctx.target), ctx.poses[grasp],
                                    origin, yaw)
    return ctx.held


# ------------------------------------------------------------------------------ reasons
def _phase(ctx: _Context, index: int) -> str:
    if not ctx.names:
        ctx.names = phases(ctx.demo)
    return ctx.names[index]


def _where(pose: NDArray[np.float64]) -> str:
    x, y, z = (float(v) for v in pose[:3, 3])
    return f"({x:.3f}, {y:.3f}, {z:.3f})"


def _reached(ctx: _Context, index: int) -> None:
    ctx.attempt.reached = max(ctx.attempt.reached, index)


def _failed(ctx: _Context, index: int, reason: str, *, collision: bool = False) -> None:
    """Keep the reason of the failure that came furthest (the first one given there)."""
    if not ctx.attempt.reason or index > ctx.attempt.failed_at:
        ctx.attempt.reason = reason
        ctx.attempt.collision = collision
        ctx.attempt.failed_at = index


def _refusal(demo: Demonstration, target: SceneObject, attempts: list[_Attempt]) -> Refusal:
    by_arm: dict[str, _Attempt] = {}
    for attempt in attempts:
        best = by_arm.get(attempt.arm)
        if best is None or attempt.failed_at > best.failed_at:
            by_arm[attempt.arm] = attempt
    reasons = "; ".join(f"arm {a.arm}: {a.reason or 'no plan'}" for a in by_arm.values())
    furthest = max(by_arm.values(), key=lambda a: a.failed_at)
    cause = "collision" if furthest.collision else "unreachable"
    return Refusal(f"no arm can follow the demonstration{f' of {demo.task}' if demo.task else ''}"
                   f" at {target.name}: {reasons}", cause,
                   other_arm=any(a.other_arm for a in attempts))
