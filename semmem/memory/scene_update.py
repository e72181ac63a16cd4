"""Loading perceived scenes into a scene graph, keeping identities.

A record of the same type within ``match_distance`` of an existing individual keeps that
individual's name (nearest pairs first, one to one); an unrecognised record near a known
individual keeps the individual and what memory knows of its type (memory may know more than
perception, e.g. a type learned in dialogue); individuals no longer seen are removed; new
records get the next number. The whole file is one transaction.
"""

from __future__ import annotations

import math
from collections.abc import Sequence
from dataclasses import replace

from semmem.errors import SceneConflictError, ValidationError
from semmem.memory.add_object import UNKNOWN_TYPE, Namer, resolve_record, robot_individuals
from semmem.memory.changes import SceneChange
from semmem.memory.store import KnowledgeStore
from semmem.memory.validation import Validator
from semmem.memory.vocabulary import Vocabulary
from semmem.records import SceneObject, SceneSpec

MATCH_DISTANCE = 0.03  # metres: a record this close to an individual of its type is the same
LOAD_ATTEMPTS = 3  # a load that lost a race with another process is planned afresh this often


def plan_scene_load(
    spec: SceneSpec,
    existing: Sequence[SceneObject],
    counters: dict[str, int],
    robots: dict[str, str],
    vocab: Vocabulary,
    *,
    match_distance: float = MATCH_DISTANCE,
    keep_unseen: bool = False,
    moved: frozenset[str] = frozenset(),
    keep: frozenset[str] = frozenset(),
) -> SceneChange:
    """Decide how a perceived scene changes the scene graph.

    Args:
        spec: the perceived scene (records already validated).
        existing: the scene graph's objects now.
        counters: the scene's naming counters now.
        robots: the scene's robot individuals now (name -> class).
        vocab: the prior knowledge.
        match_distance: how close a record must be to an individual to be the same object.
        keep_unseen: keep individuals that no record matches (default: remove them).
        moved: individuals the robot has just moved: each keeps its name for the nearest
            record of its type left unmatched, at any distance.
        keep: individuals kept although no record matches them (perception stopped seeing
            them a short while ago: ``semmem.memory.sightings``).

    Returns:
        The change: kept individuals updated, unseen ones removed, new ones named.
    """
    resolved = [resolve_record(r, vocab, i, spec.origin) for i, r in enumerate(spec.objects)]
    pairs = []
    for ri, obj in enumerate(resolved):
        for ei, old in enumerate(existing):
            if not _compatible(obj, old, vocab):
                continue
            d = math.dist(obj.position, old.position)
            if d <= match_distance:
                # prefer the same type, then the nearest
                pairs.append((0 if obj.type == old.type else 1, d, ri, ei))
    pairs.sort()
    matched_r: dict[int, int] = {}
    matched_e: set[int] = set()
    for _, _, ri, ei in pairs:
        if ri in matched_r or ei in matched_e:
            continue
        matched_r[ri] = ei
        matched_e.add(ei)
    # what the robot moved is followed to where it went (the nearest record of its type)
    far = sorted(
        (math.dist(obj.position, old.position), ri, ei)
        for ei, old in enumerate(existing) if old.name in moved and ei not in matched_e
        for ri, obj in enumerate(resolved)
        if ri not in matched_r and (obj.type == old.type or obj.type == UNKNOWN_TYPE)
    )
    for _, ri, ei in far:
        if ri in matched_r or ei in matched_e:
            continue
        matched_r[ri] = ei
        matched_e.add(ei)
    namer = Namer(vocab, dict(counters))
    add, update = [], []
    for ri, obj in enumerate(resolved):
        if ri in matched_r:
            old = existing[matched_r[ri]]
            kept_type = old.type if obj.type == UNKNOWN_TYPE else obj.type
            new = replace(obj, name=old.name, type=kept_type)
            if obj.type == UNKNOWN_TYPE:
                new = _keep_known_values(new, old)
            if new != old:
                update.append(new)
        else:
            add.append(replace(obj, name=namer.next_name(obj.type)))
    remove = [] if keep_unseen else [
        old.name for ei, old in enumerate(existing) if ei not in matched_e
        and old.name not in keep]
    robot_class = vocab.resolve_robot(spec.robot)
    new_robots = robot_individuals(robot_class, robots, namer)
    return SceneChange(add=tuple(add), update=tuple(update), remove=tuple(remove),
                       counters=dict(namer.changed), robots=new_robots)


def _compatible(record: SceneObject, old: SceneObject, vocab: Vocabulary) -> bool:
    if record.type == old.type:
        return True
    if record.type == UNKNOWN_TYPE:
        return True  # perception did not recognise what memory has (maybe learned) typed
    return old.type == UNKNOWN_TYPE  # memory's new object, now recognised


def _keep_known_values(new: SceneObject, old: SceneObject) -> SceneObject:
    return replace(new, color=new.color or old.color, size=new.size or old.size,
                   shape=new.shape or old.shape)


def validate_scene(spec: SceneSpec, vocab: Vocabulary, validator: Validator) -> None:
    """Check every record of a scene against the SHACL shapes.

    Raises:
        ValidationError: one or more records fail; the error lists each problem.
    """
    problems = validator.check_records(spec.objects, vocab, origin=spec.origin)
    if problems:
        raise ValidationError(
            f"{spec.origin}: {len({p.where for p in problems})} record(s) fail the shapes; "
            "nothing was written", [str(p) for p in problems])
    vocab.resolve_robot(spec.robot)
    for index, record in enumerate(spec.objects):
        resolve_record(record, vocab, index, spec.origin)


def load_scene(store: KnowledgeStore, spec: SceneSpec, validator: Validator, *,
               keep_unseen: bool = False, moved: frozenset[str] = frozenset(),
               keep: frozenset[str] = frozenset()) -> SceneChange:
    """Validate a perceived scene and merge it into the store's scene graph (one transaction).

    Returns:
        The change that was applied.
    """
    vocab = store.vocabulary()
    validate_scene(spec, vocab, validator)
    for attempt in range(LOAD_ATTEMPTS):
        objects, counters, robots, basis = store.scene_state()
        change = replace(plan_scene_load(spec, objects, counters, robots, vocab,
                                         keep_unseen=keep_unseen, moved=moved, keep=keep),
                         basis=basis)
        try:
            store.apply_scene_change(change)
            return change
        except SceneConflictError:
            if attempt == LOAD_ATTEMPTS - 1:
                raise  # another process keeps changing this scene: say so
    raise AssertionError("unreachable")
