"""The scene as a process holds it: objects, counters and robots, indexed, kept current in place.

A store reads its cell's scene graph into a ``SceneSnapshot`` once, and from then on applies
each change it commits to the snapshot as well (``SceneSnapshot.apply``), so that neither the
next scene update nor the next plan reads the scene graph again. The snapshot is valid for one
scene revision (``version``); a store drops it when the revision moves on without it (another
process changed the scene) and reads it afresh.

The indexes serve the two hot paths:

- grounding: the objects of a type (the 'is' closure over their asserted types) with a colour,
  size and shape (``candidates``), in the scene's natural order (the answers of
  ``candidates.rq``, sorted as grounding sorts them), from ``semmem.memory.scene_index``;
- scene updates: the individuals near a position (``near``, a spatial grid) and, for each
  individual, the perceived record it was last written from (``recognised``): a frame that
  repeats a record unchanged needs no matching, no validation and no write.

The objects kept here are exactly what ``KnowledgeStore.read_scene_objects`` reads back from
the store (``stored_form``); a test compares the two after random changes on both stores.
"""

from __future__ import annotations

import operator
from collections.abc import Callable, Hashable, Iterable, Iterator, Mapping
from dataclasses import dataclass, field, fields
from typing import TYPE_CHECKING, Any

from semmem.memory.scene_index import EntailedIndex, SceneIndex, order_key
from semmem.memory.terms import local_name
from semmem.records import PerceivedObject, SceneObject, Vector3

if TYPE_CHECKING:
    from semmem.memory.changes import SceneChange
    from semmem.memory.vocabulary import Vocabulary

record_identity = operator.attrgetter(*(f.name for f in fields(PerceivedObject)))
"""A perceived record as a tuple of its fields: equal exactly when the records are equal, and
hashed several times faster than the record itself."""


def most_specific(types: Iterable[str], vocab: Vocabulary) -> str:
    """The most specific of an individual's asserted types (ties, equivalent classes among
    them: the first by name)."""
    pool = set(types)
    specific = [t for t in pool if not any(
        o != t and vocab.is_a(o, t) and not vocab.is_a(t, o) for o in pool)]
    return sorted(specific)[0]


def quality_term(value: object) -> str | None:
    """A colour, size or shape as the scene graph reads it: a lowercase local name."""
    return None if value is None else local_name(str(value)).lower()


def stored_form(obj: SceneObject, previous: SceneObject | None, vocab: Vocabulary,
                number: Callable[[float], float] = float) -> SceneObject:
    """The object as the store reads it back after writing ``obj`` over ``previous``.

    Both stores keep an individual's asserted types when they include the new one, and
    replace them by the new one otherwise; terms come back lowercase, numbers as ``number``
    gives them (a float as written; a server may answer with fewer digits).
    """
    if previous is not None and obj.type in previous.types:
        types: tuple[str, ...] = previous.types
    else:
        types = (obj.type,)

    def vector(values: Iterable[float]) -> Vector3:
        x, y, z = (number(float(v or 0.0)) for v in values)
        return (x, y, z)

    return SceneObject(
        name=obj.name,
        type=most_specific(types, vocab),
        position=vector(obj.position),
        color=quality_term(obj.color), size=quality_term(obj.size),
        shape=quality_term(obj.shape),
        orientation=vector(obj.orientation),
        dimensions=None if obj.dimensions is None else vector(obj.dimensions),
        confidence=None if obj.confidence is None else number(float(obj.confidence)),
        label=None if obj.label is None else str(obj.label),
        types=tuple(sorted(types)),
    )


@dataclass
class SceneSnapshot:
    """One cell's scene at one revision, with its indexes.

    Attributes:
        version: the scene revision (``KnowledgeStore.scene_version()``) it holds.
        objects: the scene's objects by name.
        counters: type -> the last number given to an individual of that type.
        robots: robot individual -> its most specific robot class.
        prior: the version of the prior knowledge the objects' types were decided with.
        records_key: what the remembered records were checked against (the prior knowledge's
            version and the shapes' fingerprint); records remembered under another key are
            not recognised.
        last_referents: the objects the previous instruction acted on, sorted (an object
            that leaves the scene leaves them).
    """

    version: object
    objects: dict[str, SceneObject] = field(default_factory=dict)
    counters: dict[str, int] = field(default_factory=dict)
    robots: dict[str, str] = field(default_factory=dict)
    prior: str = ""
    records_key: str | None = None
    last_referents: tuple[str, ...] = ()

    def __post_init__(self) -> None:
        objects, self.objects = self.objects, {}
        self._reset()
        for name in sorted(objects, key=order_key):  # in order: the index lists append
            self._put(objects[name])

    def _reset(self) -> None:
        self.objects.clear()
        self.index = SceneIndex()
        self._entailed: EntailedIndex | None = None
        self._records: dict[Hashable, str] = {}
        self._record_of: dict[str, Hashable] = {}
        self._rows: list[dict[str, Any]] | None = None
        self._rows_text: str | None = None

    # ------------------------------------------------------------------ reading
    def sorted_objects(self) -> list[SceneObject]:
        """Every object, in the scene's natural order."""
        return [self.objects[n] for n in self.index.all.names]

    def json_rows(self) -> list[dict[str, Any]]:
        """Every object's JSON form (``SceneObject.to_json``), in natural order: what ``scene``
        of ``run --json`` and ``scene show --json`` print. Kept until an object changes, so
        a run that moved nothing does not convert the scene again; do not change it."""
        if self._rows is None:
            self._rows = [self.objects[n].to_json() for n in self.index.all.names]
        return self._rows

    def json_text(self) -> str:
        """``json.dumps(json_rows())``, kept as long as the rows are."""
        rows = self.json_rows()
        if self._rows_text is None:
            import json

            self._rows_text = json.dumps(rows)
        return self._rows_text

    def order_key(self, name: str) -> tuple[str, int, str]:
        """Where ``name`` stands in the natural order (a sort key)."""
        return order_key(name)

    def candidates(self, vocab: Vocabulary, type_name: str, color: str | None = None,
                   size: str | None = None, shape: str | None = None) -> list[str]:
        """The objects with an asserted type that is ``type_name`` or below it, and the
        colour, size and shape given (None or empty: any), in natural order: the answer of
        ``candidates.rq`` for the same values, without a query."""
        return self.index.candidates(vocab, self.objects, type_name, color, size, shape)

    def entailed_candidates(self, vocab: Vocabulary, type_name: str, color: str | None = None,
                            size: str | None = None, shape: str | None = None) -> list[str]:
        """``candidates``, with the objects the ontology entails to be instances of
        ``type_name`` beyond the told 'is' closure (inferred subclasses, defined classes:
        ``Vocabulary.entailed_types``), in natural order. The index of entailed types is
        built on first use for ``vocab`` and kept current with every change after it."""
        told = self.candidates(vocab, type_name, color, size, shape)
        entailed = self._entailed
        if entailed is None or entailed.vocab is not vocab:
            entailed = self._entailed = EntailedIndex(vocab, self.sorted_objects())
        seen = set(told)
        wanted = [(k, v) for k, v in zip(("color", "size", "shape"), (color, size, shape),
                                         strict=True) if v]
        objects = self.objects
        extra = [n for n in entailed.members(type_name) if n not in seen
                 and all(getattr(objects[n], k) == v for k, v in wanted)]
        if not extra:
            return told
        return sorted([*told, *extra], key=order_key)

    def near(self, position: Vector3, radius: float,
             types: Iterable[str] | None = None) -> Iterator[str]:
        """The objects of ``types`` (None: any) that may lie within ``radius`` of
        ``position`` (``SceneIndex.near``)."""
        return self.index.near(position, radius, types)

    def recognised(self, key: str) -> Mapping[Hashable, str]:
        """``record_identity(record)`` -> the individual last written from exactly that
        record, checked under ``key`` and unchanged since (empty when the records were
        checked under another key)."""
        return self._records if key == self.records_key else {}

    def crowded(self) -> set[str]:
        """The objects that share their exact position with another object."""
        return self.index.crowded()

    def at(self, position: Vector3) -> Iterable[str]:
        """The objects at exactly ``position``."""
        return self.index.at(position)

    # ------------------------------------------------------------------ changing
    def apply(self, change: SceneChange, vocab: Vocabulary,
              number: Callable[[float], float] = float) -> None:
        """Apply a change the store has committed (see ``SceneChange``), in place; ``number``:
        how the store reads a number back (``stored_form``)."""
        if change.clear or change.add or change.update or change.remove:
            self._rows = None
            self._rows_text = None
        if change.clear:
            self._reset()
            self.counters.clear()
            self.robots.clear()
            self.last_referents = ()
        if change.remove:
            gone = set(change.remove)
            self.last_referents = tuple(n for n in self.last_referents if n not in gone)
        if change.seen is not None and change.seen.key != self.records_key:
            self._records.clear()
            self._record_of.clear()
            self.records_key = change.seen.key
        for name in change.remove:
            self._discard(name)
            self.robots.pop(name, None)
        for obj in change.add:
            self._discard(obj.name)
            self._put(stored_form(obj, None, vocab, number))
        for obj in change.update:
            previous = self.objects.get(obj.name)
            if previous is None:
                self._put(stored_form(obj, None, vocab, number))
            else:
                self._forget(obj.name)
                new = stored_form(obj, previous, vocab, number)
                self.objects[obj.name] = new
                self.index.replace(previous, new)
                if self._entailed is not None:
                    self._entailed.remove(previous)
                    self._entailed.add(new)
        for name, robot_class in change.robots.items():
            self.robots.setdefault(name, robot_class)
        if change.last_referents is not None:  # those the scene holds, as the stores keep
            self.last_referents = tuple(sorted(
                n for n in set(change.last_referents) if n in self.objects or n in self.robots))
        self.counters.update({t: int(n) for t, n in change.counters.items()})
        if change.seen is not None:
            for name, record in change.seen.records.items():
                stored = self.objects.get(name)
                if stored is not None and stored.type == change.seen.types.get(name):
                    self._remember(name, record)

    def _put(self, obj: SceneObject) -> None:
        self.objects[obj.name] = obj
        self.index.add(obj)
        if self._entailed is not None:
            self._entailed.add(obj)

    def _discard(self, name: str) -> None:
        self._forget(name)
        obj = self.objects.pop(name, None)
        if obj is not None:
            self.index.remove(obj)
            if self._entailed is not None:
                self._entailed.remove(obj)

    def _remember(self, name: str, record: PerceivedObject) -> None:
        self._forget(name)
        identity = record_identity(record)
        previous = self._records.get(identity)
        if previous is not None:  # two individuals from one record: recognise neither
            del self._records[identity]
            self._record_of.pop(previous, None)
            return
        self._records[identity] = name
        self._record_of[name] = identity

    def _forget(self, name: str) -> None:
        record = self._record_of.pop(name, None)
        if record is not None and self._records.get(record) == name:
            del self._records[record]
