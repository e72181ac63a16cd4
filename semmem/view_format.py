"""One measured view of an object, as JSON data (format ``semmem-view``).

When the operator names an object the camera saw, perception keeps what it measured of it —
the VFH-style histogram, the camera-roll histogram, the yaw, the extents and a subsample of the
points in the object's frame — and memory stores it, as a JSON string, in the type's
recognition signature (``semmem:viewDescriptor``). Perception adds such views to its template
database, so the next frame recognises the type. The format is data only: numbers in lists,
checked here before anything is stored or used.

```json
{"format": "semmem-view", "version": 1, "yaw": 0.42, "position": [0.33, -0.12],
 "extents": [0.028, 0.028, 0.012], "histogram": [244 numbers], "crh": [90 numbers],
 "points": [[dx, dy, z], ...]}
```

``points`` are offsets from the object's bounding-box centre in the base frame's x and y (not
turned by the yaw) and heights above the table, metres, as the template database keeps them.
"""

from __future__ import annotations

import json
import math
from collections.abc import Sequence
from dataclasses import dataclass

from semmem.errors import BadInputError

FORMAT = "semmem-view"
VERSION = 1
HISTOGRAM_LENGTH = 244
CRH_LENGTH = 90
MAX_POINTS = 256
MAX_TEXT = 20000


@dataclass(frozen=True)
class MeasuredView:
    """What perception measured of one object in one frame.

    Attributes:
        yaw: the object's yaw in the view, radians.
        position: its bounding-box centre, base-frame x and y.
        extents: its extents along its own x, y and its height, metres.
        histogram: the VFH-style histogram (``HISTOGRAM_LENGTH`` values).
        crh: the camera-roll histogram (``CRH_LENGTH`` values).
        points: offsets from the centre (base axes) and heights, metres.
    """

    yaw: float
    position: tuple[float, float]
    extents: tuple[float, float, float]
    histogram: tuple[float, ...]
    crh: tuple[float, ...]
    points: tuple[tuple[float, float, float], ...]

    def to_json(self) -> str:
        """The view as one line of JSON (what the ontology stores)."""
        return json.dumps({
            "format": FORMAT, "version": VERSION, "yaw": round(self.yaw, 4),
            "position": [round(v, 5) for v in self.position],
            "extents": [round(v, 5) for v in self.extents],
            "histogram": [round(v, 4) for v in self.histogram],
            "crh": [round(v, 4) for v in self.crh],
            "points": [[round(c, 5) for c in p] for p in self.points],
        }, separators=(",", ":"))

    @classmethod
    def from_json(cls, text: str) -> MeasuredView:
        """Read a view from its JSON text.

        Raises:
            BadInputError: the text is not a ``semmem-view`` of the expected lengths and
                ranges (the message says which field).
        """
        if not isinstance(text, str) or len(text) > MAX_TEXT:
            raise BadInputError(f"expected a measured view as JSON text of at most {MAX_TEXT} "
                                "characters")
        try:
            data = json.loads(text)
        except ValueError as exc:
            raise BadInputError(f"expected a measured view as JSON, got unparsable text: "
                                f"{exc}") from None
        if not isinstance(data, dict) or data.get("format") != FORMAT:
            raise BadInputError(f'expected a JSON object with "format": "{FORMAT}"')
        if data.get("version") != VERSION:
            raise BadInputError(f"expected a measured view of version {VERSION}, got "
                                f"{data.get('version')!r}")
        if isinstance(data.get("yaw"), list):
            raise BadInputError("expected 'yaw' of a measured view to be one number")
        yaw = _numbers(data.get("yaw"), "yaw", 1, bound=2 * math.pi + 1e-6)[0]
        position = _numbers(data.get("position"), "position", 2, bound=2.0)
        extents = _numbers(data.get("extents"), "extents", 3, bound=1.0)
        if min(extents) <= 0:
            raise BadInputError("expected positive 'extents' in a measured view")
        histogram = _numbers(data.get("histogram"), "histogram", HISTOGRAM_LENGTH, bound=1.0)
        crh = _numbers(data.get("crh"), "crh", CRH_LENGTH, bound=1.0)
        raw_points = data.get("points")
        if not isinstance(raw_points, list) or not 3 <= len(raw_points) <= MAX_POINTS:
            raise BadInputError(f"expected 3 to {MAX_POINTS} 'points' in a measured view")
        points = tuple(tuple(_numbers(p, "points", 3, bound=1.0)) for p in raw_points)
        return cls(yaw=yaw, position=(position[0], position[1]),
                   extents=(extents[0], extents[1], extents[2]), histogram=tuple(histogram),
                   crh=tuple(crh), points=points)  # type: ignore[arg-type]


def _numbers(value: object, name: str, length: int, *, bound: float) -> list[float]:
    """``value`` as ``length`` finite numbers of magnitude at most ``bound``."""
    items = [value] if length == 1 and not isinstance(value, list) else value
    if not isinstance(items, Sequence) or isinstance(items, str) or len(items) != length:
        raise BadInputError(f"expected {length} number(s) in '{name}' of a measured view")
    out = []
    for v in items:
        if isinstance(v, bool) or not isinstance(v, int | float) or not math.isfinite(v) \
                or abs(v) > bound:
            raise BadInputError(f"expected finite numbers within +-{bound} in '{name}' of a "
                                f"measured view, got {v!r}")
        out.append(float(v))
    return out
