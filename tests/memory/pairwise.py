"""The reference for scene loads: the identity matching of every record against every
individual, as semmem did it before the frame planner (kept to test the planner against)."""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import replace

from semmem.memory.add_object import UNKNOWN_TYPE, Namer, resolve_record, robot_individuals
from semmem.memory.changes import SceneChange
from semmem.memory.vocabulary import Vocabulary
from semmem.records import SceneObject, SceneSpec

MATCH_DISTANCE = 0.03


def pairwise_plan(spec: SceneSpec, existing: Sequence[SceneObject], counters: dict[str, int],
                  robots: dict[str, str], vocab: Vocabulary, *,
                  moved: frozenset[str] = frozenset()) -> SceneChange:
    """Nearest pairs first over all record x individual pairs, one to one."""
    resolved = [resolve_record(r, vocab, i, spec.origin) for i, r in enumerate(spec.objects)]
    pairs = []
    for ri, obj in enumerate(resolved):
        for ei, old in enumerate(existing):
            if not (obj.type == old.type or UNKNOWN_TYPE in (obj.type, old.type)):
                continue
            d = math.dist(obj.position, old.position)
            if d <= MATCH_DISTANCE:
                pairs.append((0 if obj.type == old.type else 1, d, ri, ei))
    matched_r: dict[int, int] = {}
    matched_e: set[int] = set()
    for _, _, ri, ei in sorted(pairs):
        if ri not in matched_r and ei not in matched_e:
            matched_r[ri] = ei
            matched_e.add(ei)
    far = sorted(
        (math.dist(obj.position, old.position), ri, ei)
        for ei, old in enumerate(existing) if old.name in moved and ei not in matched_e
        for ri, obj in enumerate(resolved)
        if ri not in matched_r and (obj.type == old.type or obj.type == UNKNOWN_TYPE))
    for _, ri, ei in far:
        if ri not in matched_r and ei not in matched_e:
            matched_r[ri] = ei
            matched_e.add(ei)
    namer = Namer(vocab, dict(counters))
    add, update = [], []
    for ri, obj in enumerate(resolved):
        if ri in matched_r:
            old = existing[matched_r[ri]]
            new = replace(obj, name=old.name,
                          type=old.type if obj.type == UNKNOWN_TYPE else obj.type)
            if obj.type == UNKNOWN_TYPE:
                new = replace(new, color=new.color or old.color, size=new.size or old.size,
                              shape=new.shape or old.shape)
            if new != old:
                update.append(new)
        else:
            add.append(replace(obj, name=namer.next_name(obj.type)))
    remove = [old.name for ei, old in enumerate(existing) if ei not in matched_e]
    new_robots = robot_individuals(vocab.resolve_robot(spec.robot), robots, namer)
    return SceneChange(add=tuple(add), update=tuple(update), remove=tuple(remove),
                       counters=dict(namer.changed), robots=new_robots)
