"""The records that cross module boundaries: what perception saw and what memory holds.

``PerceivedObject`` is one record of a scene file (docs/interfaces.md), as perception or a person
wrote it. ``SceneObject`` is one individual of the scene graph, named and typed by memory.
Both use the robot base frame (x forward, y left, z up, metres; orientation roll, pitch, yaw
in radians, extrinsic x-y-z).
"""

from __future__ import annotations

import statistics
from collections import Counter
from collections.abc import Sequence
from dataclasses import asdict, dataclass, field
from typing import Any

Vector3 = tuple[float, float, float]


@dataclass(frozen=True)
class PerceivedObject:
    """One perceived object, before memory has named it.

    Attributes:
        position: centre of the object in the robot base frame, metres.
        type: ontology class name or label as given; None for an unrecognised object.
        color: colour term or synonym as given.
        size: size term as given.
        shape: shape term as given.
        orientation: roll, pitch, yaw in radians.
        dimensions: bounding-box extents along the object's own x, y, z, metres.
        confidence: detector confidence in 0..1.
        label: free text from the detector.
        source: who produced the record: ``file``, ``perception`` or ``sim_ground_truth``.
    """

    position: Vector3
    type: str | None = None
    color: str | None = None
    size: str | None = None
    shape: str | None = None
    orientation: Vector3 = (0.0, 0.0, 0.0)
    dimensions: Vector3 | None = None
    confidence: float | None = None
    label: str | None = None
    source: str = "file"

    def to_dict(self) -> dict[str, Any]:
        """The record as a scene-file mapping (fields that are not set are left out)."""
        out: dict[str, Any] = {}
        for key, value in asdict(self).items():
            if key == "source" or value is None:
                continue
            out[key] = list(value) if isinstance(value, tuple) else value
        return out


@dataclass(frozen=True)
class SceneSpec:
    """A whole scene file: the robot present and the objects perceived."""

    objects: tuple[PerceivedObject, ...]
    robot: str = "YuMi"
    origin: str = "<memory>"


@dataclass(frozen=True)
class SceneObject:
    """One individual of the scene graph.

    Attributes:
        name: the individual's name (``nut_1``).
        type: local name of its most specific asserted class (``Nut``).
        color: lowercase local name of its colour individual, or None.
        size: size term, or None.
        shape: shape term, or None.
        position: centre in the robot base frame.
        orientation: roll, pitch, yaw.
        dimensions: extents, or None when not known.
        confidence: detector confidence, or None.
        label: free text from the detector, or None.
    """

    name: str
    type: str
    position: Vector3
    color: str | None = None
    size: str | None = None
    shape: str | None = None
    orientation: Vector3 = (0.0, 0.0, 0.0)
    dimensions: Vector3 | None = None
    confidence: float | None = None
    label: str | None = None
    types: tuple[str, ...] = field(default=(), compare=False)

    def to_json(self) -> dict[str, Any]:
        """The JSON form used by ``semmem scene show --json`` and ``run --json``."""
        out: dict[str, Any] = {
            "name": self.name,
            "type": self.type,
            "color": self.color,
            "position": [round(v, 4) for v in self.position],
        }
        if self.size is not None:
            out["size"] = self.size
        if self.shape is not None:
            out["shape"] = self.shape
        if any(self.orientation):
            out["orientation"] = [round(v, 4) for v in self.orientation]
        if self.dimensions is not None:
            out["dimensions"] = [round(v, 4) for v in self.dimensions]
        if self.label is not None:
            out["label"] = self.label
        return out

    def to_perceived(self) -> PerceivedObject:
        """The record that would make memory keep this individual as it is."""
        return PerceivedObject(
            position=self.position,
            type=self.type,
            color=self.color,
            size=self.size,
            shape=self.shape,
            orientation=self.orientation,
            dimensions=self.dimensions,
            confidence=self.confidence,
            label=self.label,
        )


@dataclass(frozen=True)
class Signature:
    """What an object of a type looks like to the camera (an individual of the ontology's
    ``RecognitionSignature``): kept with the type, in the ontology file.

    Attributes:
        name: the signature individual (``signature_sprocket_1``).
        type: the class it describes (``Sprocket``).
        long_side: the footprint's longer side on the table, metres.
        short_side: its shorter side, metres.
        height: the height above the table, metres.
        color: the colour term it was seen with, or None.
        shape: the shape term it was seen (or estimated) with, or None.
        source: ``model`` (a part model's nominal signature) or ``observed`` (an object the
            operator named).
        view: one measured view as JSON text (format ``semmem-view``), or None when the
            signature was read from a scene record rather than measured by the camera.
        note: when and from what it was learned.
    """

    name: str
    type: str
    long_side: float
    short_side: float
    height: float
    color: str | None = None
    shape: str | None = None
    source: str = "observed"
    view: str | None = None
    note: str = ""

    @property
    def features(self) -> tuple[float, float, float]:
        """``(long side, short side, height)``, metres."""
        return (self.long_side, self.short_side, self.height)

    @property
    def observed(self) -> bool:
        """Whether it was learned from an object (not a part model's nominal one)."""
        return self.source == "observed"


def seen_geometry(signatures: Sequence[Signature]
                  ) -> tuple[str | None, tuple[float, float, float]]:
    """The shape and extents a type was seen with over its examples: the most frequent shape
    (of the measured views first; None when none was seen), the median long side, short side
    and height. The simulated cell builds a learned type, and perception renders its
    templates, as this solid.

    Raises:
        ValueError: ``signatures`` is empty.
    """
    if not signatures:
        raise ValueError("expected at least one signature")
    shapes = [s.shape for s in signatures if s.view is not None and s.shape] or \
        [s.shape for s in signatures if s.shape]
    shape = Counter(shapes).most_common(1)[0][0] if shapes else None
    long_side, short_side, height = (statistics.median(s.features[i] for s in signatures)
                                     for i in range(3))
    return shape, (long_side, short_side, height)
