"""Recognition signatures learned from named objects: what the camera measured of an object
when the operator said what it is, kept with its type in the ontology file.

A signature holds the footprint (long and short side), the height, the colour and shape the
object was seen with, and — when the camera saw it — one measured view (``semmem.view_format``)
that perception adds to its recognition database. Each object named gives one more signature
of its type (at most ``MAX_OBSERVED`` per type: the first ones; more examples refine nothing
further), so several examples refine what the type looks like. The part models' nominal
signatures (``signatureSource "model"``) are in the base ontology.
"""

from __future__ import annotations

import datetime as dt
import re

from semmem.memory.vocabulary import Vocabulary
from semmem.records import SceneObject, Signature, seen_geometry

__all__ = ["MAX_OBSERVED", "observed_signature", "seen_geometry", "signature_label",
           "supports_signatures"]

MAX_OBSERVED = 8
SIGNATURE_CLASS = "RecognitionSignature"


def signature_label(sig: Signature) -> str:
    """``signature of a sprocket seen 28 x 28 x 12 mm``."""
    size = " x ".join(f"{v * 1000:.0f}" for v in sig.features)
    return f"signature of a {sig.type} seen {size} mm"


def supports_signatures(vocab: Vocabulary) -> bool:
    """Whether the memory's ontology declares recognition signatures (an ontology file made
    before them does not: learning then keeps no signature)."""
    return SIGNATURE_CLASS in vocab.parents


def observed_signature(vocab: Vocabulary, type_name: str, obj: SceneObject, *,
                       view: str | None = None, view_extents: tuple[float, float, float] | None
                       = None, shape: str | None = None, taken: frozenset[str] = frozenset(),
                       ) -> Signature | None:
    """The signature an object named as ``type_name`` gives its type, or None when nothing
    was measured of it (no dimensions), the type has ``MAX_OBSERVED`` already, or the
    ontology has no signatures.

    Args:
        vocab: the prior knowledge (before the step that names the object).
        type_name: the type the object is (an existing one or one learned in the same step).
        obj: the scene individual as memory holds it.
        view: the camera's measured view of it (JSON), when it was perceived now.
        view_extents: the extents measured in that view (they win over the individual's).
        shape: the shape perception estimated, else the individual's shape.
        taken: names other terms of the same step use.
    """
    if not supports_signatures(vocab):
        return None
    dims = view_extents or obj.dimensions
    if dims is None or min(dims) <= 0:
        return None
    if len(vocab.signatures_of(type_name, observed_only=True)) >= MAX_OBSERVED:
        return None
    long_side, short_side = sorted((float(dims[0]), float(dims[1])), reverse=True)
    used = {s.name for sigs in vocab.signatures.values() for s in sigs} | set(taken)
    stem = "signature_" + re.sub(r"(?<!^)(?=[A-Z])", "_", type_name).lower()
    number = 1
    while f"{stem}_{number}" in used:
        number += 1
    stamp = dt.datetime.now(dt.UTC).replace(microsecond=0).isoformat()
    how = "measured by the camera" if view is not None else "read from the scene record"
    return Signature(
        name=f"{stem}_{number}", type=type_name, long_side=round(long_side, 5),
        short_side=round(short_side, 5), height=round(float(dims[2]), 5),
        color=obj.color, shape=shape or obj.shape, source="observed", view=view,
        note=f"learned {stamp}: {obj.name} named a {type_name}; {how}")

