"""Loading perceived scenes into a scene graph, keeping identities, at the cost of what changed.

A record of the same type within ``match_distance`` of an existing individual keeps that
individual's name (nearest pairs first, one to one); an unrecognised record near a known
individual keeps the individual and what memory knows of its type (memory may know more than
perception, e.g. a type learned in dialogue); individuals no longer seen are removed; new
records get the next number. The whole file is one transaction.

A frame costs what changed in it, not the size of the scene:

1. **recognise**: a record equal to the one an individual was last written from (under the same
   prior knowledge and shapes), of an individual unchanged since, is that individual, unchanged
   (``SceneSnapshot.recognised``: one dictionary look-up per record). It is the pair the
   nearest-first matching takes first (distance 0, same type), unless another record or
   individual lies at exactly the same position: those are matched in step 3;
2. **validate** only the other records against the shapes, then resolve them (add-object);
3. **match** them to the individuals not yet taken, through the snapshot's spatial grid
   (``SceneSnapshot.near``), nearest pairs first; an individual the robot moved is followed
   to the nearest record of its type left over;
4. **write** the difference as one transaction (``KnowledgeStore.apply_scene_change``), which
   refuses it if the scene changed meanwhile (the change is then planned afresh); the store
   keeps its snapshot current from the change.

The decisions are those of matching every record against every individual (a test compares
the two on random frames); only the work is left out.
"""

from __future__ import annotations

import math
from collections import Counter
from collections.abc import Iterable, Sequence
from dataclasses import replace
from typing import TYPE_CHECKING, Any

from semmem.errors import SceneConflictError, ValidationError
from semmem.memory.add_object import UNKNOWN_TYPE, Namer, resolve_record, robot_individuals
from semmem.memory.changes import SceneChange, SeenRecords
from semmem.memory.snapshot import SceneSnapshot, record_identity
from semmem.memory.store import KnowledgeStore
from semmem.memory.vocabulary import Vocabulary
from semmem.records import SceneObject, SceneSpec

if TYPE_CHECKING:  # the validator is made by the caller; rdflib is imported with it
    from semmem.memory.validation import Validator

MATCH_DISTANCE = 0.03  # metres: a record this close to an individual of its type is the same
LOAD_ATTEMPTS = 3  # a load that lost a race with another process is planned afresh this often


def records_key(vocab: Vocabulary, validator: Validator) -> str:
    """What a record was checked against: the prior knowledge's version and the shapes."""
    return f"{vocab.version}|{validator.fingerprint}"


class FramePlanner:
    """Plans how one perceived frame changes a scene snapshot (the steps of the module doc).

    Args:
        spec: the perceived scene.
        snapshot: the scene now.
        vocab: the prior knowledge.
        key: ``records_key`` of the validator the records are checked with (None: recognise
            nothing, remember nothing).
        match_distance: how close a record must be to an individual to be the same object.
        moved: individuals the robot has just moved: each keeps its name for the nearest
            record of its type left unmatched, at any distance.
    """

    def __init__(self, spec: SceneSpec, snapshot: SceneSnapshot, vocab: Vocabulary, *,
                 key: str | None = None, match_distance: float = MATCH_DISTANCE,
                 moved: frozenset[str] = frozenset()) -> None:
        self.spec = spec
        self.snapshot = snapshot
        self.vocab = vocab
        self.key = key
        self.match_distance = match_distance
        self.moved = moved
        self.hits: dict[str, int] = {}  # individual -> the record recognised as it, unchanged
        self.fresh: list[int] = []  # records to validate, resolve and match
        self.matched: dict[int, str] = {}  # fresh record -> individual
        self.resolved: dict[int, SceneObject] = {}

    def recognise(self) -> list[int]:
        """Step 1; returns the records that were not recognised (to validate), in order."""
        records = self.spec.objects
        known = self.snapshot.recognised(self.key) if self.key is not None else {}
        names = list(map(known.get, map(record_identity, records))) if known else []
        hits = self.hits
        hits.update(zip(names, range(len(names)), strict=True))  # type: ignore[arg-type]
        hits.pop(None, None)  # type: ignore[call-overload]
        fresh = ([ri for ri, n in enumerate(names) if n is None] if names
                 else list(range(len(records))))
        contested: set[str] = set()
        if len(hits) < len(records) - len(fresh):  # the same record twice: match the long way
            counts = Counter(n for n in names if n is not None)
            contested.update(n for n, c in counts.items() if c > 1)
            fresh.extend(ri for ri, n in enumerate(names)
                         if n is not None and n in contested and hits[n] != ri)
        for ri in fresh:  # another record at exactly an individual's position
            contested.update(n for n in self.snapshot.at(records[ri].position) if n in hits)
        contested.update(n for n in self.snapshot.crowded() if n in hits)
        fresh.extend(hits.pop(n) for n in contested if n in hits)
        fresh.sort()
        self.fresh = fresh
        return list(fresh)

    def plan(self) -> SceneChange:
        """Steps 2 (resolution) and 3, after ``recognise``: the change, not yet applied.

        Raises:
            ValidationError: a record contradicts its type's has-structure.
        """
        origin = self.spec.origin
        for ri in self.fresh:
            self.resolved[ri] = resolve_record(self.spec.objects[ri], self.vocab, ri, origin)
        self._match_near()
        self._follow_moved()
        return self._change()

    def _match_exact(self) -> list[int]:
        """The pairs the nearest-first matching takes first for sure: a record at exactly the
        position of an individual of its type, each the only one there (a first frame of a
        known scene is all such pairs). Returns the records left to match."""
        objects, hits = self.snapshot.objects, self.hits
        keys = Counter((self.resolved[ri].type, self.resolved[ri].position) for ri in self.fresh)
        left = []
        for ri in self.fresh:
            obj = self.resolved[ri]
            there = [n for n in self.snapshot.at(obj.position)
                     if n not in hits and objects[n].type == obj.type]
            if len(there) == 1 and keys[(obj.type, obj.position)] == 1:
                self.matched[ri] = there[0]
            else:
                left.append(ri)
        return left

    def _match_near(self) -> None:
        """Nearest pairs first, one to one; the same type before a record perception could
        not type (or an individual memory could not)."""
        objects, hits, limit = self.snapshot.objects, self.hits, self.match_distance
        taken = set(self.matched.values())
        pairs = []
        for ri in self._match_exact():
            obj = self.resolved[ri]
            types = None if obj.type == UNKNOWN_TYPE else (obj.type, UNKNOWN_TYPE)
            for name in self.snapshot.near(obj.position, limit, types):
                if name in hits or name in taken:
                    continue
                old = objects[name]
                d = math.dist(obj.position, old.position)
                if d <= limit:
                    pairs.append((0 if obj.type == old.type else 1, d, ri,
                                  self.snapshot.order_key(name)))
        self._take(sorted(pairs))

    def _follow_moved(self) -> None:
        """What the robot moved is followed to where it went (the nearest record of its
        type left over)."""
        taken = set(self.matched.values())
        far = []
        for name in self.moved:
            old = self.snapshot.objects.get(name)
            if old is None or name in self.hits or name in taken:
                continue
            for ri in self.fresh:
                obj = self.resolved[ri]
                if ri not in self.matched and obj.type in (old.type, UNKNOWN_TYPE):
                    far.append((math.dist(obj.position, old.position), ri,
                                self.snapshot.order_key(name)))
        self._take(sorted(far))

    def _take(self, pairs: Iterable[tuple[Any, ...]]) -> None:
        taken = set(self.matched.values())
        for *_, ri, (_, _, name) in pairs:
            if ri in self.matched or name in taken:
                continue
            self.matched[ri] = name
            taken.add(name)

    def _change(self) -> SceneChange:
        namer = Namer(self.vocab, dict(self.snapshot.counters))
        add, update = [], []
        records, types = {}, {}
        for ri in self.fresh:
            obj = self.resolved[ri]
            name = self.matched.get(ri)
            if name is None:
                new = replace(obj, name=namer.next_name(obj.type))
                add.append(new)
            else:
                old = self.snapshot.objects[name]
                new = replace(obj, name=name, type=old.type if obj.type == UNKNOWN_TYPE
                              else obj.type)
                if obj.type == UNKNOWN_TYPE:
                    new = _keep_known_values(new, old)
                if new != old:
                    update.append(new)
            if new.type == obj.type:
                records[new.name] = self.spec.objects[ri]
                types[new.name] = obj.type
        robot_class = self.vocab.resolve_robot(self.spec.robot)
        robots = robot_individuals(robot_class, self.snapshot.robots, namer)
        seen = None if self.key is None else SeenRecords(self.key, records, types)
        return SceneChange(add=tuple(add), update=tuple(update), remove=self._unseen(),
                           counters=dict(namer.changed), robots=robots, seen=seen)

    def _unseen(self) -> tuple[str, ...]:
        objects = self.snapshot.objects
        if len(self.hits) + len(self.matched) == len(objects):
            return ()
        taken = set(self.hits) | set(self.matched.values())
        return tuple(sorted((n for n in objects if n not in taken),
                            key=self.snapshot.order_key))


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
    snapshot = SceneSnapshot(None, {o.name: o for o in existing}, dict(counters), dict(robots))
    return plan_on_snapshot(spec, snapshot, vocab, match_distance=match_distance,
                            keep_unseen=keep_unseen, moved=moved, keep=keep)


def plan_on_snapshot(spec: SceneSpec, snapshot: SceneSnapshot, vocab: Vocabulary, *,
                     key: str | None = None, match_distance: float = MATCH_DISTANCE,
                     keep_unseen: bool = False, moved: frozenset[str] = frozenset(),
                     keep: frozenset[str] = frozenset()) -> SceneChange:
    """``plan_scene_load`` on a snapshot (records already validated)."""
    planner = FramePlanner(spec, snapshot, vocab, key=key, match_distance=match_distance,
                           moved=moved)
    planner.recognise()
    change = planner.plan()
    return replace(change, remove=_removed(change, keep_unseen, keep))


def _removed(change: SceneChange, keep_unseen: bool, keep: frozenset[str]
             ) -> tuple[str, ...]:
    """The individuals a change removes, less those kept although unseen."""
    return () if keep_unseen else tuple(n for n in change.remove if n not in keep)


def _keep_known_values(new: SceneObject, old: SceneObject) -> SceneObject:
    return replace(new, color=new.color or old.color, size=new.size or old.size,
                   shape=new.shape or old.shape)


def validate_scene(spec: SceneSpec, vocab: Vocabulary, validator: Validator,
                   indices: Sequence[int] | None = None) -> None:
    """Check the records of a scene (those at ``indices``; None: all) against the SHACL shapes.

    Raises:
        ValidationError: one or more records fail; the error lists each problem.
    """
    chosen = range(len(spec.objects)) if indices is None else indices
    problems = validator.check_records([spec.objects[i] for i in chosen], vocab,
                                       origin=spec.origin, indices=chosen)
    if problems:
        raise ValidationError(
            f"{spec.origin}: {len({p.where for p in problems})} record(s) fail the shapes; "
            "nothing was written", [str(p) for p in problems])
    vocab.resolve_robot(spec.robot)
    for index in chosen:
        resolve_record(spec.objects[index], vocab, index, spec.origin)


def load_scene(store: KnowledgeStore, spec: SceneSpec, validator: Validator, *,
               keep_unseen: bool = False, moved: frozenset[str] = frozenset(),
               keep: frozenset[str] = frozenset()) -> SceneChange:
    """Validate a perceived scene and merge it into the store's scene graph (one transaction).

    Only the records that are not recognised as unchanged are validated (see the module doc).

    Returns:
        The change that was applied.
    """
    vocab = store.vocabulary()
    key = records_key(vocab, validator)
    checked: set[int] = set()
    for attempt in range(LOAD_ATTEMPTS):
        snapshot = store.scene()
        planner = FramePlanner(spec, snapshot, vocab, key=key, moved=moved)
        fresh = planner.recognise()
        if attempt == 0 or any(i not in checked for i in fresh):
            validate_scene(spec, vocab, validator, [i for i in fresh if i not in checked])
            checked.update(fresh)
        change = planner.plan()
        change = replace(change, remove=_removed(change, keep_unseen, keep),
                         basis=snapshot.version)
        try:
            store.apply_scene_change(change)
            return change
        except SceneConflictError:
            if attempt == LOAD_ATTEMPTS - 1:
                raise  # another process keeps changing this scene: say so
    raise AssertionError("unreachable")
