"""How much what was measured of an object says it is of a type: the evidence behind the types
proposed for an unknown object, and the actions proposed when none applies.

An object's measurements (footprint, height, colour and shape, as memory holds them) are
compared with what the type's has-structure fixes (its shape, a colour) and with the type's
recognition signatures (the part models' nominal ones, and those learned from named objects):

- dimensions: for the signature nearest the object, the worst of the three sides' errors in
  units of the tolerance perception uses for a part's evidence (20 %, as a ratio either way,
  or 2 mm, whichever forgives more): ``exp(-excess² / 2)`` — 1 when they agree, 0.61 at the
  edge of the tolerance, 0.14 at twice it;
- shape: the type's fixed (or seen) shape against the object's: agreeing keeps the score,
  differing multiplies it by ``SHAPE_MISMATCH``;
- colour: a colour the type fixes, or that its learned examples all had, against the
  object's: differing multiplies the score by ``COLOUR_MISMATCH`` (parts come in colours, so
  this weighs little).

Without dimensions to compare, only the shape speaks, and never above ``WEAK``. The score is
in 0..1, higher is stronger; ``STRONG_EVIDENCE`` is the threshold below which ``--yes`` makes
no permanent change (no re-typing, no new type, no action link) on a proposal.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import dataclass

from semmem.memory.vocabulary import Vocabulary
from semmem.records import SceneObject, Signature

STRONG_EVIDENCE = 0.75
"""The evidence a proposal needs before ``--yes`` accepts it for a permanent change."""
REL_TOLERANCE = 0.2
ABS_TOLERANCE = 0.002
SHAPE_MISMATCH = 0.3
COLOUR_MISMATCH = 0.85
WEAK = 0.4
"""The most a shape alone (no dimensions to compare) can give."""
UNKNOWN_TYPES = ("NewObject", "PhysicalObject")


@dataclass(frozen=True)
class TypeEvidence:
    """What the measurements say of one type.

    Attributes:
        type: the type.
        score: 0..1, higher is stronger.
        reasons: why, in words (what agrees, what does not).
        rank: the natural logarithm of the unrounded score (orders types whose scores are
            all about 0).
    """

    type: str
    score: float
    reasons: tuple[str, ...]
    rank: float = 0.0

    @property
    def reason(self) -> str:
        """The reasons in one phrase, with the score."""
        return "; ".join((*self.reasons, f"evidence {self.score:.2f}"))


def candidate_types(vocab: Vocabulary) -> list[str]:
    """The types an unknown object may be: every leaf type of physical object."""
    return [c for c in vocab.physical_types()
            if c not in UNKNOWN_TYPES and not vocab.children(c)]


def type_evidence(obj: SceneObject, cls: str, vocab: Vocabulary) -> TypeEvidence:
    """How strongly the measurements of ``obj`` say it is a ``cls``."""
    label = vocab.labels.get(cls, cls)
    signatures = [s for c in _with_descendants(cls, vocab) for s in vocab.signatures_of(c)]
    reasons: list[str] = []
    log_score = 0.0
    if obj.dimensions is not None and signatures:
        log_score, nearest, worst = _dimension_score(obj.dimensions, signatures)
        score = math.exp(log_score)
        seen = _mm(nearest.features)
        measured = _mm(_features(obj.dimensions))
        if worst is None:
            reasons.append(f"{measured} mm like a {label} ({seen} mm"
                           f"{', seen' if nearest.observed else ''})")
        else:
            reasons.append(f"{measured} mm, a {label} is {seen} mm ({worst} differs)")
    elif obj.dimensions is None:
        score = WEAK
        reasons.append("no dimensions measured to compare")
    else:
        score = WEAK / 2
        reasons.append(f"nothing known of a {label}'s size")
    factor = 1.0
    shapes = _type_shapes(cls, vocab, signatures)
    if obj.shape and shapes:
        if obj.shape in shapes:
            reasons.append(f"{obj.shape} like it")
            if obj.dimensions is None:
                score = WEAK
        else:
            factor *= SHAPE_MISMATCH
            reasons.append(f"{obj.shape}, a {label} is {' or '.join(sorted(shapes))}")
    elif obj.dimensions is None:
        factor *= 0.5
    colours = _type_colours(cls, vocab, signatures)
    if obj.color and colours:
        if obj.color in colours:
            reasons.append(f"{obj.color} like it")
        else:
            factor *= COLOUR_MISMATCH
            reasons.append(f"{obj.color}, the {label}s known are {' or '.join(sorted(colours))}")
    rank = (log_score if obj.dimensions is not None and signatures else math.log(score)) \
        + math.log(factor)
    return TypeEvidence(type=cls, score=round(min(1.0, score * factor), 3),
                        reasons=tuple(reasons), rank=rank)


def rank_types(obj: SceneObject, vocab: Vocabulary, types: Sequence[str] | None = None
               ) -> list[TypeEvidence]:
    """The candidate types of ``obj``, strongest evidence first (ties by name)."""
    found = [type_evidence(obj, cls, vocab) for cls in (types or candidate_types(vocab))]
    return sorted(found, key=lambda e: (-e.rank, e.type))


# ---------------------------------------------------------------------- pieces
def _features(dimensions: Sequence[float]) -> tuple[float, float, float]:
    long_side, short_side = sorted((float(dimensions[0]), float(dimensions[1])), reverse=True)
    return long_side, short_side, float(dimensions[2])


def _dimension_score(dimensions: Sequence[float], signatures: Sequence[Signature]
                     ) -> tuple[float, Signature, str | None]:
    """The log score of the nearest signature, it, and the side that differs most (None when
    every side is within the tolerance)."""
    measured = _features(dimensions)
    best: tuple[float, Signature, int] | None = None
    for sig in signatures:
        excess = [_excess(m, s) for m, s in zip(measured, sig.features, strict=True)]
        worst = max(range(3), key=lambda i: excess[i])
        if best is None or excess[worst] < best[0]:
            best = (excess[worst], sig, worst)
    assert best is not None
    most, sig, worst = best
    side = None if most <= 1.0 else ("long side", "short side", "height")[worst]
    return -most * most / 2, sig, side


def _excess(measured: float, nominal: float) -> float:
    """A side's error in units of the tolerance: the ratio's logarithm over that of 1.2; a
    difference within 2 mm is within the tolerance (at most 1)."""
    ratio = abs(math.log(max(measured, 1e-4) / max(nominal, 1e-4))) / math.log(1 + REL_TOLERANCE)
    return min(ratio, 1.0) if abs(measured - nominal) <= ABS_TOLERANCE else ratio


def _type_shapes(cls: str, vocab: Vocabulary, signatures: Sequence[Signature]) -> set[str]:
    fixed = vocab.fixed(cls).get("shape")
    if fixed:
        return {fixed}
    return {s.shape for s in signatures if s.shape}


def _type_colours(cls: str, vocab: Vocabulary, signatures: Sequence[Signature]) -> set[str]:
    fixed = vocab.fixed(cls).get("color")
    if fixed:
        return {fixed}
    seen = {s.color for s in signatures if s.observed and s.color}
    return seen if len(seen) == 1 else set()  # several colours seen: colour says nothing


def _with_descendants(cls: str, vocab: Vocabulary) -> list[str]:
    return [c for c in vocab.parents if vocab.is_a(c, cls)]


def _mm(features: Sequence[float]) -> str:
    return " x ".join(f"{v * 1000:.0f}" for v in features)
