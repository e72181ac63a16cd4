"""Helpers of the skill tests: scene objects from what the cell shows, the ontology's parameters."""

from __future__ import annotations

from semmem.records import PerceivedObject, SceneObject

# The parameters of the ontology's action individuals (ontology/base.owl, version 0.1.0).
PICK_PARAMETERS = {
    "Nut": {
        "openWidth": 0.03,
        "graspForce": 10.0,
        "approachHeight": 0.08,
        "graspOffset": 0.4,
        "liftHeight": 0.1,
    },
    "Screw": {
        "openWidth": 0.03,
        "graspForce": 10.0,
        "approachHeight": 0.08,
        "graspOffset": 0.3,
        "liftHeight": 0.1,
    },
    "Bolt": {
        "openWidth": 0.034,
        "graspForce": 10.0,
        "approachHeight": 0.08,
        "graspOffset": 0.3,
        "liftHeight": 0.1,
    },
    "Clip": {
        "openWidth": 0.04,
        "graspForce": 10.0,
        "approachHeight": 0.08,
        "graspOffset": 0.4,
        "liftHeight": 0.1,
    },
    "Washer": {
        "openWidth": 0.03,
        "graspForce": 5.0,
        "approachHeight": 0.08,
        "graspOffset": 0.1,
        "liftHeight": 0.1,
    },
}
PLACE_IN_CONTAINER = {
    "graspForce": 10.0,
    "approachHeight": 0.08,
    "liftHeight": 0.1,
    "releaseHeight": 0.03,
}
PLACE_PART = {"graspForce": 10.0, "approachHeight": 0.08, "liftHeight": 0.1, "releaseHeight": 0.02}


def scene_object(
    record: PerceivedObject, name: str, *, dx: float = 0.0, dy: float = 0.0
) -> SceneObject:
    """The scene object memory would make of a record (optionally displaced, as a bad percept)."""
    x, y, z = record.position
    return SceneObject(
        name=name,
        type=str(record.type),
        position=(x + dx, y + dy, z),
        color=record.color,
        orientation=record.orientation,
        dimensions=record.dimensions,
    )


def by_type(records: list[PerceivedObject]) -> dict[str, PerceivedObject]:
    """The records keyed by type (one of each in these tests)."""
    return {str(r.type): r for r in records}
