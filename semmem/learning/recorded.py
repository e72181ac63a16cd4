"""A recording made outside the simulator (``semmem.actions.recording``) taught as a task.

A recording gives the tool's poses in the robot base frame; a demonstration keeps them
relative to the part and the destination. The part's pose when the recording began is the
recording's ``object``, else the object of the taught type that memory's scene holds nearest
to where the gripper closed (within ``FIND_RADIUS``), else the grasp itself: the part centred
between the fingertips, its yaw the gripper's, standing on the table with the height memory
knows for its type. A place's destination is the recording's ``destination``, else the object
of the scene under the point where the gripper let go.
"""

from __future__ import annotations

import math

import numpy as np

from semmem.actions.demonstration import Demonstration
from semmem.actions.recording import (
    Pose,
    Recording,
    grasp_and_release,
    to_demonstration,
)
from semmem.errors import BadInputError, SkillError
from semmem.memory.store import KnowledgeStore
from semmem.records import SceneObject, seen_geometry

FIND_RADIUS = 0.05
"""How far from the grasp an object of the scene may lie to be the recorded part, metres."""
UNDER_MARGIN = 0.02
"""How far outside an object's footprint the release may be and still be over it, metres."""


def recorded_demonstration(store: KnowledgeStore, text: str, object_type: str,
                           task: str) -> Demonstration:
    """The demonstration of ``task`` on ``object_type`` that a recording shows.

    Raises:
        BadInputError: it is no valid recording, replay cannot follow it, or the part's (or
            the destination's) pose is neither in it nor in memory.
    """
    try:
        recording = Recording.from_json(text)
        grasp, release = grasp_and_release(recording)
        objects = store.scene_objects()
        vocab = store.vocabulary()
        seen = _nearest(grasp, [o for o in objects if vocab.is_a(o.type, object_type)])
        extents = (tuple(float(v) for v in seen.dimensions)
                   if seen is not None and seen.dimensions is not None
                   else _type_extents(store, object_type))
        pose = recording.object or (_pose(seen) if seen is not None
                                    else _grasped_pose(grasp, extents))  # type: ignore[arg-type]
        destination = recording.destination
        if destination is None and task == "place" and release is not None:
            under = _under([o for o in objects if o is not seen], release)
            destination = _pose(under) if under is not None else None
        return to_demonstration(recording, task, object_pose=pose,
                                object_extents=extents, destination=destination)
    except SkillError as exc:
        raise BadInputError(f"the recording cannot be taught: {exc.message}; nothing was "
                            "learned", hint="see docs/formats.md (Recordings)") from None


def _nearest(grasp: np.ndarray, candidates: list[SceneObject]) -> SceneObject | None:
    """The candidate nearest the grasp, within ``FIND_RADIUS``."""
    near = [(float(np.hypot(*(np.asarray(o.position[:2]) - grasp[:2, 3]))), o)
            for o in candidates]
    near = [(d, o) for d, o in near if d <= FIND_RADIUS]
    return min(near, key=lambda pair: pair[0])[1] if near else None


def _pose(obj: SceneObject) -> Pose:
    return Pose(tuple(float(v) for v in obj.position),  # type: ignore[arg-type]
                float(obj.orientation[2]))


def _type_extents(store: KnowledgeStore, object_type: str) -> tuple[float, float, float]:
    """The extents memory holds for a type (its, or its nearest ancestor's, signatures).

    Raises:
        SkillError: memory knows no size for the type.
    """
    vocab = store.vocabulary()
    for cls in vocab.ancestors(object_type):
        signatures = vocab.signatures_of(cls)
        if signatures:
            return seen_geometry(signatures)[1]
    raise SkillError(f"expected memory to know the size of a {object_type} (a recognition "
                     "signature), or the part's pose in the recording (\"object\")")


def _grasped_pose(grasp: np.ndarray, extents: tuple[float, float, float]) -> Pose:
    """The part as the grasp holds it: centred between the fingertips, on the table, turned
    with the gripper."""
    yaw = math.atan2(float(grasp[1, 0]), float(grasp[0, 0])) - math.pi / 2.0
    return Pose((float(grasp[0, 3]), float(grasp[1, 3]), extents[2] / 2), yaw)


def _under(objects: list[SceneObject], release: np.ndarray) -> SceneObject | None:
    """The scene object whose footprint the release point is over (the smallest such)."""
    found = []
    for obj in objects:
        if obj.dimensions is None:
            continue
        dx, dy = release[0, 3] - obj.position[0], release[1, 3] - obj.position[1]
        yaw = float(obj.orientation[2])
        u = math.cos(yaw) * dx + math.sin(yaw) * dy
        v = -math.sin(yaw) * dx + math.cos(yaw) * dy
        if (abs(u) <= obj.dimensions[0] / 2 + UNDER_MARGIN
                and abs(v) <= obj.dimensions[1] / 2 + UNDER_MARGIN):
            found.append((obj.dimensions[0] * obj.dimensions[1], obj))
    return min(found, key=lambda pair: pair[0])[1] if found else None
