"""Recordings made outside the simulator, turned into demonstrations that replay can follow.

A recording is what another system can write while a person leads a real arm through a task
(a lead-through recording) or a motion-capture rig follows the tool: the tool's pose in the
robot base frame and the gripper's state, sample by sample, with units. The format
(docs/formats.md, "Recordings"):

```json
{"format": "semmem-recording", "version": 1,
 "units": {"length": "mm", "angle": "deg"}, "orientation": "quaternion_wxyz",
 "tool": "fingertips", "object_type": "Sprocket", "task": "pick",
 "object": {"position": [380, -100, 6], "yaw": 0},
 "samples": [
   {"t": 0.0, "position": [380, -100, 90], "orientation": [0, 0.7071, 0.7071, 0],
    "gripper": 40},
   {"t": 1.5, "position": [380, -100, 3.6], "orientation": [0, 0.7071, 0.7071, 0],
    "gripper": 40},
   {"t": 2.0, "position": [380, -100, 3.6], "orientation": [0, 0.7071, 0.7071, 0],
    "gripper": 27.5}]}
```

``units.length`` is ``m`` or ``mm``, ``units.angle`` ``rad`` or ``deg`` (times are seconds);
``orientation`` says how each sample's orientation is written: ``quaternion_xyzw`` (ROS),
``quaternion_wxyz`` (ABB RAPID's q1..q4) or ``rpy`` (roll, pitch, yaw about the base frame's
fixed x, y, z). ``tool`` is the frame the poses are of: ``fingertips`` (the point midway
between the fingertips, z pointing from the gripper towards the part) or ``flange`` (the
arm's mounting flange; the YuMi gripper's offset is added). ``gripper`` is the opening
between the fingers (a length) or ``open`` / ``closed``. ``object`` (optional) is the part's
bounding-box centre and yaw when the recording began, ``destination`` (optional) that of the
object a place put it in or on; without them, memory's scene is asked (``semmem teach``).

What is kept (``to_demonstration``): the approach to the part, the grasp and the lift while
the tool stays near the part, in the part's frame; the lowering, the release and the rise
while it stays near where it let go, in the destination's frame (a place), the robot base
frame (a pick: the output bin is a fixture) or the part's frame (any other task); each run
simplified to the poses a straight line between them follows to within 2 mm. The path between
the two is not kept: replay plans the carry anew for the poses at hand. What replay cannot
follow is refused with the reason: a tool tilted more than ``MAX_TILT`` from pointing
straight down near the part or the destination, fingertips below the table, an opening wider
than the gripper's, no grasp or more than one, a pick that does not let go over the output bin.
"""

from __future__ import annotations

import itertools
import math
from collections.abc import Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
from numpy.typing import NDArray

from semmem.actions.demonstration import Demonstration, DemoStep, to_object
from semmem.errors import BadInputError, SkillError
from semmem.inputs.structured import load_json
from semmem.inputs.text import shorten

FORMAT = "semmem-recording"
VERSION = 1
MAX_SAMPLES = 100_000
"""Samples of one recording (100 s at 1 kHz)."""
MAX_TILT = math.radians(15.0)
"""How far the tool may lean from pointing straight down where replay follows it."""
EVENT_WIDTH = 0.003
"""How much the opening must change for the gripper to count as closing or opening, m."""
NEAR = 0.03
"""How far (horizontally, beyond the part's own size) the tool may be from the grasp or the
release and still be at the part or the destination, metres."""
SIMPLIFY = 0.002
"""Largest distance of a dropped sample from the line between the poses kept, metres."""
YAW_SCALE = 0.04
"""Metres that a radian of the tool's yaw counts as when simplifying."""
BELOW_TABLE = -0.002
"""The lowest fingertip height accepted, metres."""
DEFAULT_FORCE = 10.0
_LENGTHS = {"m": 1.0, "mm": 0.001}
_ANGLES = {"rad": 1.0, "deg": math.pi / 180.0}
_ORIENTATIONS = ("quaternion_xyzw", "quaternion_wxyz", "rpy")
_TOOLS = ("fingertips", "flange")
_TOP = {"format", "version", "units", "orientation", "tool", "object_type", "task", "object",
        "destination", "samples", "grip_force"}
_SAMPLE = {"t", "position", "orientation", "gripper"}


@dataclass(frozen=True)
class Pose:
    """A part's (or a destination's) bounding-box centre (m) and yaw (rad), base frame."""

    position: tuple[float, float, float]
    yaw: float


@dataclass(frozen=True)
class Sample:
    """One recorded instant: time (s), fingertip frame (4x4, m), opening (m) or None when
    only ``open``/``closed`` was recorded, and whether the gripper is closed."""

    t: float
    tcp: NDArray[np.float64]
    opening: float | None
    closed: bool


@dataclass(frozen=True)
class Recording:
    """A recording read and converted to metres, radians and fingertip frames."""

    samples: tuple[Sample, ...]
    object_type: str | None
    task: str | None
    object: Pose | None
    destination: Pose | None
    grip_force: float

    @classmethod
    def from_json(cls, text: str) -> Recording:
        """Read a recording.

        Raises:
            SkillError: it is not a valid recording (says what was expected).
        """
        try:
            data = load_json(text, "the recording")
        except BadInputError as err:
            raise SkillError(err.message) from None
        if not isinstance(data, dict) or data.get("format") != FORMAT:
            raise SkillError(f'expected a JSON object with "format": "{FORMAT}", got '
                             f"{shorten(text, 60)}")
        if data.get("version") != VERSION:
            raise SkillError(f"expected a recording of version {VERSION}, got "
                             f"{shorten(data.get('version'))}")
        extra = set(data) - _TOP
        if extra:
            raise SkillError(f"expected only the fields {', '.join(sorted(_TOP))} in a "
                             f"recording, got {shorten(sorted(extra))}")
        units = data.get("units", {})
        if not isinstance(units, dict) or set(units) - {"length", "angle"}:
            raise SkillError('expected "units" as {"length": "m" or "mm", "angle": "rad" or '
                             f'"deg"}}, got {shorten(units)}')
        length = _choice(units.get("length", "m"), _LENGTHS, "units.length")
        angle = _choice(units.get("angle", "rad"), _ANGLES, "units.angle")
        orientation = _choice(data.get("orientation", "quaternion_xyzw"),
                              {o: o for o in _ORIENTATIONS}, "orientation")
        tool = _choice(data.get("tool", "fingertips"), {t: t for t in _TOOLS}, "tool")
        raw = data.get("samples")
        if not isinstance(raw, list) or len(raw) < 2:
            raise SkillError("expected a list of at least 2 samples in the recording")
        if len(raw) > MAX_SAMPLES:
            raise SkillError(f"expected at most {MAX_SAMPLES} samples in a recording, got "
                             f"{len(raw)}")
        samples = tuple(_sample(i, s, length, angle, str(orientation), str(tool))
                        for i, s in enumerate(raw))
        for before, after in itertools.pairwise(samples):
            if not after.t > before.t:
                raise SkillError(f"expected the samples' times to increase, got {after.t} s "
                                 f"after {before.t} s")
        force = data.get("grip_force", DEFAULT_FORCE)
        if not _number(force) or not 0.5 <= float(force) <= 40.0:
            raise SkillError(f"expected grip_force in newtons within [0.5, 40], got "
                             f"{shorten(force)}")
        object_type, task = data.get("object_type"), data.get("task")
        for name, value in (("object_type", object_type), ("task", task)):
            if value is not None and not isinstance(value, str):
                raise SkillError(f"expected the recording's {name} as text or null, got "
                                 f"{shorten(value)}")
        return cls(samples, object_type, task, _pose(data.get("object"), "object", length,
                                                     angle),
                   _pose(data.get("destination"), "destination", length, angle), float(force))


def is_recording(text: str) -> bool:
    """Whether a JSON text says it is a recording (not a demonstration)."""
    head = text.lstrip()[:4000]
    return head.startswith("{") and f'"{FORMAT}"' in head.replace(" ", "")


def _choice(value: Any, allowed: dict[str, Any], what: str) -> Any:
    if not isinstance(value, str) or value not in allowed:
        raise SkillError(f"expected {what} to be one of {', '.join(allowed)}, got "
                         f"{shorten(value)}")
    return allowed[value]


def _number(value: Any) -> bool:
    return isinstance(value, int | float) and not isinstance(value, bool) and math.isfinite(
        value)


def _numbers(value: Any, n: int) -> bool:
    return isinstance(value, list) and len(value) == n and all(_number(v) for v in value)


def _pose(raw: Any, what: str, length: float, angle: float) -> Pose | None:
    if raw is None:
        return None
    if (not isinstance(raw, dict) or set(raw) - {"position", "yaw"}
            or not _numbers(raw.get("position"), 3) or not _number(raw.get("yaw", 0.0))):
        raise SkillError(f'expected "{what}" as {{"position": [x, y, z], "yaw": a}} (the '
                         f"bounding-box centre and yaw, in the recording's units), got "
                         f"{shorten(raw)}")
    x, y, z = (float(v) * length for v in raw["position"])
    return Pose((x, y, z), float(raw.get("yaw", 0.0)) * angle)


def _sample(index: int, raw: Any, length: float, angle: float, orientation: str,
            tool: str) -> Sample:
    from semmem.sim.geometry import quat_to_matrix, rpy_to_matrix, transform
    from semmem.sim.kinematics import ArmChain

    if not isinstance(raw, dict) or set(raw) - _SAMPLE:
        raise SkillError(f"expected sample {index} as an object with the fields "
                         f"{', '.join(sorted(_SAMPLE))}, got {shorten(raw)}")
    t: Any = raw.get("t")
    position: Any = raw.get("position")
    turn: Any = raw.get("orientation")
    gripper: Any = raw.get("gripper")
    if not _number(t):
        raise SkillError(f"expected sample {index}'s t in seconds, got {shorten(t)}")
    if not _numbers(position, 3):
        raise SkillError(f"expected sample {index}'s position as [x, y, z], got "
                         f"{shorten(position)}")
    size = 3 if orientation == "rpy" else 4
    if not _numbers(turn, size):
        raise SkillError(f"expected sample {index}'s orientation as {size} numbers "
                         f"({orientation}), got {shorten(turn)}")
    if orientation == "rpy":
        rotation = rpy_to_matrix([float(v) * angle for v in turn])
    else:
        q = [float(v) for v in turn]
        if orientation == "quaternion_wxyz":
            q = [q[1], q[2], q[3], q[0]]
        if not 0.9 <= math.sqrt(sum(v * v for v in q)) <= 1.1:
            raise SkillError(f"expected sample {index}'s orientation as a unit quaternion "
                             f"({orientation}), got {shorten(turn)}")
        rotation = quat_to_matrix(q)
    frame = transform([float(v) * length for v in position], rotation)
    if tool == "flange":
        frame = frame @ ArmChain.of("r").tool
    if isinstance(gripper, str) and gripper in ("open", "closed"):
        opening, closed = None, gripper == "closed"
    elif _number(gripper) and 0.0 <= float(gripper) * length <= 0.05:
        opening, closed = float(gripper) * length, False
    else:
        raise SkillError(f"expected sample {index}'s gripper as the opening (0 to 50 mm, in "
                         f"the recording's length unit) or open / closed, got "
                         f"{shorten(gripper)}")
    return Sample(float(t), frame, opening, closed)


# ------------------------------------------------------------------ to a demonstration
@dataclass(frozen=True)
class _Events:
    grasp: int
    release: int | None
    approach_width: float
    release_width: float


def to_demonstration(recording: Recording, task: str, *, object_pose: Pose,
                     object_extents: Sequence[float],
                     destination: Pose | None = None) -> Demonstration:
    """The demonstration replay follows, from a recording (see the module's docstring).

    Args:
        recording: the recording.
        task: what it demonstrates (``pick``, ``place`` or a verb).
        object_pose: the part's pose when the recording began.
        object_extents: the part's extents (m): how near the tool must stay to be at it.
        destination: for a place, the pose of what it put the part in or on.

    Raises:
        SkillError: replay cannot follow it (says what and where).
    """
    from semmem.sim.cell import OUTPUT_BIN_CENTER, OUTPUT_BIN_EXTENTS

    if recording.task is not None and recording.task != task:
        raise SkillError(f"expected a recording of the task {task!r}; it shows "
                         f"{recording.task!r}")
    samples = recording.samples
    events = _events(samples)
    if task == "place" and destination is None:
        raise SkillError("expected the destination's pose for a recorded place: give "
                         '"destination" in the recording, or teach it where the destination '
                         "lies in the scene")
    if events.release is None:
        raise SkillError(f"expected the recording to let go of the part after the grasp at "
                         f"t = {samples[events.grasp].t:g} s; the gripper never opens again")
    grasp_at, release_at = samples[events.grasp].tcp, samples[events.release].tcp
    if task == "pick":
        off = np.abs(release_at[:2, 3] - np.asarray(OUTPUT_BIN_CENTER))
        if off[0] > OUTPUT_BIN_EXTENTS[0] / 2 or off[1] > OUTPUT_BIN_EXTENTS[1] / 2:
            raise SkillError(f"expected a recorded pick to let go over the output bin "
                             f"(centre {OUTPUT_BIN_CENTER}); it lets go at "
                             f"{_xy(release_at)} at t = {samples[events.release].t:g} s")
    near = NEAR + 0.5 * math.hypot(float(object_extents[0]), float(object_extents[1]))
    approach = _around(samples, events.grasp, grasp_at, near, backwards=True)
    if _horizontal(grasp_at, release_at) <= near:  # put down near where it was picked up
        held = list(range(events.grasp, events.release + 1))
        lowering: list[int] = []
    else:
        held = _around(samples, events.grasp, grasp_at, near, backwards=False)
        lowering = _around(samples, events.release, release_at, near, backwards=True)
    rising = _around(samples, events.release, release_at, near, backwards=False)
    release_frame = {"pick": "base", "place": "destination"}.get(task, "object")
    reference = destination if release_frame == "destination" else (
        Pose((0.0, 0.0, 0.0), 0.0) if release_frame == "base" else object_pose)
    assert reference is not None
    steps: list[DemoStep] = []
    runs = [(approach, "object", object_pose), (held, "object", object_pose),
            (lowering, release_frame, reference), (rising, release_frame, reference)]
    kept: set[int] = set()
    for indices, frame, pose in runs:
        for i in _simplified(samples, indices):
            if i in kept:
                continue
            kept.add(i)
            _check_follows(samples[i])
            steps.append(_step(samples[i], i, events, frame, pose, recording.grip_force,
                               first=not steps))
    demo = Demonstration(recording.object_type, tuple(steps), task)
    return Demonstration.from_json(demo.to_json())  # the ranges every demonstration meets


def grasp_and_release(recording: Recording) -> tuple[NDArray[np.float64],
                                                     NDArray[np.float64] | None]:
    """The fingertip frames where the recording grasps and where it lets go (None: never).

    Raises:
        SkillError: it grasps never or more than once.
    """
    events = _events(recording.samples)
    release = recording.samples[events.release].tcp if events.release is not None else None
    return recording.samples[events.grasp].tcp, release


def _events(samples: Sequence[Sample]) -> _Events:
    """Where the gripper closes on the part and where it opens again."""
    closes: list[int] = []
    opens: list[int] = []
    closed = False
    extreme = samples[0].opening
    last = 0  # the sample where the present state was last at its extreme
    for i, s in enumerate(samples):
        if s.opening is None:
            if s.closed != closed:
                (closes if s.closed else opens).append(i)
                closed = s.closed
            extreme, last = None, i
            continue
        if extreme is None:
            extreme, last = s.opening, i
        if not closed:
            if s.opening >= extreme:
                extreme, last = s.opening, i
            elif extreme - s.opening >= EVENT_WIDTH:
                closes.append(last)
                closed, extreme, last = True, s.opening, i
        else:
            if s.opening <= extreme:
                extreme, last = s.opening, i
            elif s.opening - extreme >= EVENT_WIDTH:
                opens.append(last)
                closed, extreme, last = False, s.opening, i
    if not closes:
        raise SkillError("expected the recording to grasp the part (the gripper closing by "
                         f"{EVENT_WIDTH * 1000:g} mm or more, or 'closed'); it never closes")
    if len(closes) > 1:
        raise SkillError(f"expected one grasp in a recording, got {len(closes)} (at t = "
                         f"{', '.join(f'{samples[i].t:g}' for i in closes)} s); record "
                         "one task at a time")
    release = next((i for i in opens if i > closes[0]), None)
    widths_before = [s.opening for s in samples[:closes[0] + 1] if s.opening is not None]
    widths_after = [s.opening for s in samples[release:] if s.opening is not None] \
        if release is not None else []
    from semmem.actions.grasping import MAX_OPENING

    return _Events(closes[0], release, max(widths_before, default=MAX_OPENING),
                   max(widths_after, default=MAX_OPENING))


def _around(samples: Sequence[Sample], start: int, point: NDArray[np.float64], near: float,
            *, backwards: bool) -> list[int]:
    """The samples next to ``start`` (before or after it) while the tool stays within
    ``near`` of ``point``, in time order, ``start`` included."""
    out = [start]
    step = -1 if backwards else 1
    i = start + step
    while 0 <= i < len(samples) and _horizontal(samples[i].tcp, point) <= near:
        out.append(i)
        i += step
    return sorted(out)


def _horizontal(a: NDArray[np.float64], b: NDArray[np.float64]) -> float:
    return float(np.hypot(*(a[:2, 3] - b[:2, 3])))


def _simplified(samples: Sequence[Sample], indices: list[int]) -> list[int]:
    """The samples to keep of a run: its ends, and those farther than ``SIMPLIFY`` from the
    straight line between the kept ones (Douglas-Peucker on position and yaw)."""
    if len(indices) <= 2:
        return indices
    points = np.array([[*samples[i].tcp[:3, 3], YAW_SCALE * _yaw(samples[i].tcp)]
                       for i in indices])
    points[:, 3] = np.unwrap(points[:, 3] / YAW_SCALE) * YAW_SCALE
    keep = {0, len(indices) - 1}
    stack = [(0, len(indices) - 1)]
    while stack:
        lo, hi = stack.pop()
        if hi - lo < 2:
            continue
        a, b = points[lo], points[hi]
        span = b - a
        inner = points[lo + 1:hi]
        if float(np.dot(span, span)) < 1e-18:
            distance = np.linalg.norm(inner - a, axis=1)
        else:
            share = np.clip((inner - a) @ span / float(np.dot(span, span)), 0.0, 1.0)
            distance = np.linalg.norm(inner - (a + share[:, None] * span), axis=1)
        worst = int(np.argmax(distance))
        if float(distance[worst]) > SIMPLIFY:
            mid = lo + 1 + worst
            keep.add(mid)
            stack += [(lo, mid), (mid, hi)]
    return [indices[k] for k in sorted(keep)]


def _yaw(tcp: NDArray[np.float64]) -> float:
    """The gripper's yaw of a fingertip frame (``grasp_pose``'s yaw)."""
    return math.atan2(float(tcp[1, 0]), float(tcp[0, 0])) - math.pi / 2.0


def _check_follows(sample: Sample) -> None:
    tilt = math.acos(max(-1.0, min(1.0, -float(sample.tcp[2, 2]))))
    if tilt > MAX_TILT:
        raise SkillError(f"expected the tool to point down (within "
                         f"{math.degrees(MAX_TILT):.0f} degrees) near the part and where it "
                         f"lets go: replay grasps from above; at t = {sample.t:g} s it leans "
                         f"{math.degrees(tilt):.0f} degrees")
    if float(sample.tcp[2, 3]) < BELOW_TABLE:
        raise SkillError(f"expected the fingertips above the table (z >= 0); at t = "
                         f"{sample.t:g} s they are {float(sample.tcp[2, 3]) * 1000:.1f} mm "
                         "below it")


def _step(sample: Sample, index: int, events: _Events, frame: str, pose: Pose, force: float,
          *, first: bool) -> DemoStep:
    origin = np.asarray(pose.position, dtype=float)
    yaw = pose.yaw if frame != "base" else 0.0
    relative = to_object(sample.tcp[:3, 3], _yaw(sample.tcp), origin, yaw)
    gripper, width = None, 0.03
    if index == events.grasp:
        gripper, width = "close", events.approach_width
    elif index == events.release:
        gripper, width = "open", events.release_width
    elif first:
        gripper, width = "open", events.approach_width
    return DemoStep(tuple(round(v, 5) for v in relative),  # type: ignore[arg-type]
                    "joint" if first else "linear", gripper, round(width, 5), force, frame)


def _xy(tcp: NDArray[np.float64]) -> str:
    return f"({float(tcp[0, 3]):.3f}, {float(tcp[1, 3]):.3f})"
