"""Demonstrations: gripper poses relative to an object and gripper events, as data.

A demonstration is what a taught skill stores in the ontology (the lead keeps it as a JSON
string in the data property ``demonstration`` of a data-only action individual whose skill
name is ``replay``). It is data only, never code:

```json
{"format": "semmem-demonstration", "version": 1, "object_type": "Nut",
 "steps": [
   {"pose": [0.0, 0.0, 0.083, 0.0], "motion": "joint", "gripper": "open", "width": 0.03},
   {"pose": [0.0, 0.0, 0.003, 0.0], "motion": "linear", "gripper": "close", "force": 10.0},
   {"pose": [0.0, 0.0, 0.103, 0.0], "motion": "linear"}
 ]}
```

Each step's ``pose`` is ``[dx, dy, dz, dyaw]``: the fingertips' position in the object's frame
at the start of the demonstration (origin at the object's bounding-box centre, x and y turned
by the object's yaw, z up) and the gripper's yaw relative to the object's (the gripper points
down; yaw 0 closes the fingers along the object's y axis). ``motion`` is how the step is
reached (``joint`` or ``linear``, default ``linear``); ``gripper`` is what happens once it is
reached (``open`` to ``width``, ``close`` with ``force``, or nothing). ``frame`` says what the
pose is relative to: ``object`` (the default, as above), ``base`` (the robot base frame: a
fixture of the cell such as the output bin; ``dyaw`` is then the gripper's yaw) or
``destination`` (the frame of the object a place puts the part in or on, built like the
object's). ``task`` (optional, top level) names what was demonstrated (``pick``, ``place`` or
a new verb); replay checks the task's effect (a pick ends in the output bin, a place in or on
the destination, any other task where the demonstration let go).

Demonstrations come from a JSON file (``Demonstration.from_json`` / ``load``) or from a
scripted run in the simulator (``DemonstrationRecorder``: drive the robot, ``mark`` each
pose; ``scripted_shift`` is such a script).
"""

from __future__ import annotations

import json
import math
import re
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from semmem.errors import BadInputError, SemmemError, SkillError
from semmem.inputs.limits import MAX_DEMONSTRATION_BYTES, MAX_DEMONSTRATION_STEPS
from semmem.inputs.reading import read_input
from semmem.inputs.structured import load_json
from semmem.inputs.text import decode, shorten
from semmem.sim.geometry import rot_z, wrap_angle

if TYPE_CHECKING:
    from semmem.records import SceneObject
    from semmem.sim.cell import SimCell

FORMAT = "semmem-demonstration"
VERSION = 1
MOTIONS = ("joint", "linear")
GRIPPER_EVENTS = ("open", "close")
FRAMES = ("object", "base", "destination")
_TASK = re.compile(r"[a-z][a-z-]{1,29}")
MAX_OFFSET = 1.0  # metres from the object
MAX_DYAW = 2 * math.pi
_STEP_FIELDS = {"pose", "motion", "gripper", "width", "force", "frame"}
_TYPE_NAME = re.compile(r"[A-Za-z_][A-Za-z0-9_-]{0,99}")


@dataclass(frozen=True)
class DemoStep:
    """One demonstrated gripper pose and what the gripper did there.

    Attributes:
        pose: dx, dy, dz (object frame, metres) and dyaw (radians) of the fingertips.
        motion: ``joint`` or ``linear``.
        gripper: ``open``, ``close`` or None.
        width: opening for ``open``, metres.
        force: grip force for ``close``, newtons per finger.
        frame: what ``pose`` is relative to: ``object``, ``base`` or ``destination``.
    """

    pose: tuple[float, float, float, float]
    motion: str = "linear"
    gripper: str | None = None
    width: float = 0.03
    force: float = 10.0
    frame: str = "object"


@dataclass(frozen=True)
class Demonstration:
    """A recorded demonstration for objects of one type (``task``: what it demonstrates)."""

    object_type: str | None
    steps: tuple[DemoStep, ...] = field(default_factory=tuple)
    task: str | None = None

    def to_json(self) -> str:
        """The demonstration as one line of JSON (what the ontology stores)."""
        data: dict[str, Any] = {
            "format": FORMAT,
            "version": VERSION,
            "object_type": self.object_type,
            "steps": [
                {k: (list(v) if isinstance(v, tuple) else v) for k, v in asdict(step).items()
                 if not (k == "frame" and v == "object")}
                for step in self.steps
            ],
        }
        if self.task is not None:
            data["task"] = self.task
        return json.dumps(data, separators=(",", ":"))

    @classmethod
    def from_json(cls, text: str) -> Demonstration:
        """Read a demonstration from its JSON text.

        Raises:
            SkillError: the text is not a valid demonstration (says what was expected).
        """
        if not isinstance(text, str):
            raise SkillError(f"expected a demonstration as JSON text, got {type(text).__name__}")
        try:
            data = load_json(text, "the demonstration")
        except BadInputError as err:
            raise SkillError(err.message) from None
        if not isinstance(data, dict) or data.get("format") != FORMAT:
            raise SkillError(
                f'expected a JSON object with "format": "{FORMAT}", got {shorten(text, 60)}'
            )
        if data.get("version") != VERSION:
            raise SkillError(
                f"expected a demonstration of version {VERSION}, got "
                f"{shorten(data.get('version'))}"
            )
        object_type = data.get("object_type")
        if object_type is not None and (not isinstance(object_type, str)
                                        or not _TYPE_NAME.fullmatch(object_type)):
            raise SkillError(f"expected the demonstration's object_type as a type name or "
                             f"null, got {shorten(object_type)}")
        raw_steps = data.get("steps")
        if not isinstance(raw_steps, list) or not raw_steps:
            raise SkillError("expected a non-empty list of steps in the demonstration")
        if len(raw_steps) > MAX_DEMONSTRATION_STEPS:
            raise SkillError(f"expected at most {MAX_DEMONSTRATION_STEPS} steps in the "
                             f"demonstration, got {len(raw_steps)}")
        task = data.get("task")
        if task is not None and (not isinstance(task, str) or not _TASK.fullmatch(task)):
            raise SkillError(f"expected the demonstration's task to be one verb (lowercase "
                             f"letters), got {task!r}")
        return cls(object_type, tuple(_step(i, s) for i, s in enumerate(raw_steps)), task)

    @classmethod
    def load(cls, path: Path) -> Demonstration:
        """Read a demonstration from a JSON file.

        Raises:
            SkillError: the file cannot be read or is not a demonstration.
        """
        try:
            text = decode(read_input(path, "demonstration", MAX_DEMONSTRATION_BYTES),
                          "demonstration", str(path))
        except SemmemError as err:
            raise SkillError(
                f"expected a readable demonstration file at {path}, got: {err.message}"
            ) from None
        return cls.from_json(text)

    def save(self, path: Path) -> None:
        """Write the demonstration to a JSON file."""
        from semmem.outputs import write_output

        write_output(path, (self.to_json() + "\n").encode("utf-8"), what="demonstration")


def _step(index: int, raw: Any) -> DemoStep:
    if not isinstance(raw, dict):
        raise SkillError(f"expected step {index} to be a JSON object, got {shorten(raw)}")
    extra = set(raw) - _STEP_FIELDS
    if extra:
        raise SkillError(f"expected step {index} to have only the fields "
                         f"{', '.join(sorted(_STEP_FIELDS))}, got {shorten(sorted(extra))}")
    pose = raw.get("pose")
    if (
        not isinstance(pose, list)
        or len(pose) != 4
        or not all(isinstance(v, int | float) and not isinstance(v, bool) for v in pose)
        or not all(math.isfinite(v) for v in pose)
    ):
        raise SkillError(
            f'expected step {index} to have "pose": [dx, dy, dz, dyaw] (finite numbers), got '
            f"{shorten(pose)}"
        )
    if max(abs(v) for v in pose[:3]) > MAX_OFFSET:
        raise SkillError(
            f"expected step {index}'s offsets within 1 m of the object, got {pose[:3]}"
        )
    if abs(pose[3]) > MAX_DYAW:
        raise SkillError(
            f"expected step {index}'s dyaw within ±2 pi rad, got {pose[3]}"
        )
    motion = raw.get("motion", "linear")
    if motion not in MOTIONS:
        raise SkillError(f"expected step {index}'s motion to be one of {MOTIONS}, got "
                         f"{shorten(motion)}")
    gripper = raw.get("gripper")
    if gripper is not None and gripper not in GRIPPER_EVENTS:
        raise SkillError(
            f"expected step {index}'s gripper event to be open, close or null, got "
            f"{shorten(gripper)}"
        )
    width, force = raw.get("width", 0.03), raw.get("force", 10.0)
    if not all(isinstance(v, int | float) and not isinstance(v, bool) for v in (width, force)):
        raise SkillError(f"expected numbers for step {index}'s width and force")
    width, force = float(width), float(force)
    if not (0.0 <= width <= 0.05 and 0.5 <= force <= 40.0):
        raise SkillError(
            f"expected width in [0, 0.05] m and force in [0.5, 40] N in step {index}, "
            f"got {width}, {force}"
        )
    frame = raw.get("frame", "object")
    if frame not in FRAMES:
        raise SkillError(f"expected step {index}'s frame to be one of {FRAMES}, got {frame!r}")
    return DemoStep(
        (float(pose[0]), float(pose[1]), float(pose[2]), float(pose[3])),
        motion,
        gripper,
        width,
        force,
        frame,
    )


def object_frame(target: SceneObject) -> tuple[np.ndarray, float]:
    """The origin and yaw of a target's frame (bounding-box centre, its yaw)."""
    return np.asarray(target.position, dtype=float), float(target.orientation[2])


def to_world(
    step_pose: Sequence[float], origin: np.ndarray, yaw: float
) -> tuple[np.ndarray, float]:
    """A step's fingertip position and gripper yaw in the robot base frame."""
    offset = rot_z(yaw) @ np.asarray(step_pose[:3], dtype=float)
    return origin + offset, yaw + float(step_pose[3])


def to_object(
    position: np.ndarray, gripper_yaw: float, origin: np.ndarray, yaw: float
) -> tuple[float, float, float, float]:
    """A fingertip position and gripper yaw as a step pose relative to the object's frame."""
    offset = rot_z(yaw).T @ (np.asarray(position, dtype=float) - origin)
    return (float(offset[0]), float(offset[1]), float(offset[2]), wrap_angle(gripper_yaw - yaw))


class DemonstrationRecorder:
    """Records a demonstration while a script drives the robot in the simulator.

    The object's frame is taken once, at the start, from the pose the script was given for
    it (as memory holds it); every ``mark`` stores the fingertips' current pose in that frame
    and the gripper event done there.
    """

    def __init__(self, cell: SimCell, arm: str, target: SceneObject) -> None:
        self.cell = cell
        self.arm = arm
        self.object_type = target.type
        self.origin, self.yaw = object_frame(target)
        self.steps: list[DemoStep] = []

    def mark(
        self,
        *,
        motion: str = "linear",
        gripper: str | None = None,
        width: float = 0.03,
        force: float = 10.0,
        frame: str = "object",
        reference: SceneObject | None = None,
    ) -> None:
        """Store the current fingertip pose (and the gripper event done there), relative to
        the object (``frame="object"``), the robot base (``"base"``) or ``reference``, the
        destination (``"destination"``)."""
        tcp = self.cell.robot.chains[self.arm].tcp(self.cell.robot.arm_q(self.arm))
        gripper_yaw = math.atan2(tcp[1, 0], tcp[0, 0]) - math.pi / 2.0
        if frame == "base":
            origin, yaw = np.zeros(3), 0.0
        elif frame == "destination" and reference is not None:
            origin, yaw = object_frame(reference)
        else:
            origin, yaw = self.origin, self.yaw
        pose = to_object(tcp[:3, 3], gripper_yaw, origin, yaw)
        self.steps.append(DemoStep(tuple(round(v, 5) for v in pose), motion, gripper, width,  # type: ignore[arg-type]
                                   force, frame))

    def demonstration(self, task: str | None = None) -> Demonstration:
        """What was recorded (``task``: what it demonstrates)."""
        return Demonstration(self.object_type, tuple(self.steps), task)


def scripted_shift(
    cell: SimCell,
    target: SceneObject,
    shift: tuple[float, float] = (0.0, 0.08),
    *,
    grasp_height: float = 0.003,
    width: float = 0.03,
    force: float = 10.0,
) -> Demonstration:
    """Demonstrate, by a scripted run, moving a part by ``shift`` (base-frame x, y) on the table.

    The script opens the gripper above the part, descends, closes, lifts 6 cm, moves by
    ``shift``, lowers the part to just above the table, lets go and rises again; every pose is
    recorded relative to the part.

    Raises:
        SkillError: the scripted run fails in this cell (unreachable, nothing gripped).
    """
    from semmem.actions.grasping import arm_order, held_contact, ik_seeds
    from semmem.sim.kinematics import solve_ik
    from semmem.sim.motion import grasp_pose, move_joints, move_linear, set_gripper

    x, y, z = (float(v) for v in target.position)
    height = float(target.dimensions[2]) if target.dimensions else 2 * z
    yaw = float(target.orientation[2])
    bottom = z - height / 2
    arm = None
    for candidate in arm_order(y):
        pose = grasp_pose((x, y, bottom + grasp_height), yaw)
        if (
            solve_ik(candidate, pose, cell.robot.arm_q(candidate), extra_seeds=ik_seeds(candidate))
            is not None
        ):
            arm = candidate
            break
    if arm is None:
        raise SkillError(
            "expected a part that an arm reaches for the scripted demonstration, "
            f"got {target.position}"
        )
    recorder = DemonstrationRecorder(cell, arm, target)
    sx, sy = shift
    seeds = ik_seeds(arm)
    plan = [
        ((x, y, bottom + grasp_height + 0.08), "joint", "open"),
        ((x, y, bottom + grasp_height), "linear", "close"),
        ((x, y, bottom + grasp_height + 0.06), "linear", None),
        ((x + sx, y + sy, bottom + grasp_height + 0.06), "linear", None),
        ((x + sx, y + sy, bottom + grasp_height + 0.004), "linear", "open"),
        ((x + sx, y + sy, bottom + grasp_height + 0.08), "linear", None),
    ]
    for point, motion, event in plan:
        pose = grasp_pose(point, yaw)
        if motion == "joint":
            q = solve_ik(arm, pose, cell.robot.arm_q(arm), extra_seeds=seeds)
            result = move_joints(cell, arm, q) if q is not None else None
        else:
            result = move_linear(cell, arm, pose, speed=0.05, watch=False)
        if result is None or not result.ok:
            raise SkillError(f"expected the scripted demonstration to reach {point}, it could not")
        if event == "open":
            set_gripper(cell, arm, width, force)
            cell.held[arm] = None
        elif event == "close":
            set_gripper(cell, arm, 0.0, force)
            body = held_contact(cell, arm)
            held = cell.object_of_body(body) if body is not None else None
            if held is None:
                raise SkillError(
                    "expected the scripted demonstration to grip the part, "
                    "the fingers closed on nothing"
                )
            cell.held[arm] = held.key
        recorder.mark(motion=motion, gripper=event, width=width, force=force)
    return recorder.demonstration("shift")
