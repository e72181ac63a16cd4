"""The indexes of a scene snapshot, kept current object by object.

- ``OrderedNames``: a set of object names that is also a list in the scene's natural order
  (``nut_2`` before ``nut_10``), kept sorted as names come and go (``bisect``), so that a
  candidate query never sorts;
- by asserted type, by colour, size and shape, and all objects: ``OrderedNames`` each;
- a grid of ``GRID`` metre cells per most specific type, for "which individuals lie near this
  position", and the exact positions, for "does another object lie exactly here".

``SceneIndex.candidates`` is the answer of ``candidates.rq`` (the 'is' closure over the
asserted types, then the colour, size and shape): it walks the smallest of the index lists
that apply, in order, and keeps the names that the others hold.
"""

from __future__ import annotations

import bisect
import math
from collections.abc import Callable, Iterable, Iterator
from typing import TYPE_CHECKING, TypeVar

from semmem.records import SceneObject, Vector3

if TYPE_CHECKING:
    from semmem.memory.vocabulary import Vocabulary

GRID = 0.03  # metres: the cell size of the spatial index (the identity match distance)
MAX_CELLS = 4096  # a ``near`` query that would visit more cells lists every object instead
QUALITIES = ("color", "size", "shape")
_Cell = tuple[int, int, int]
K = TypeVar("K")


def natural_key(name: str) -> tuple[str, int]:
    """``nut_10`` after ``nut_9``: the order in which the scene's objects are listed."""
    prefix, _, number = name.rpartition("_")
    return (prefix, int(number)) if number.isdigit() else (name, 0)


def order_key(name: str) -> tuple[str, int, str]:
    """A total order: the natural order, then the name."""
    return (*natural_key(name), name)


class OrderedNames:
    """Names kept as a set and as a list in natural order (``key``: a name's ``order_key``)."""

    __slots__ = ("key", "members", "names")

    def __init__(self, key: Callable[[str], tuple[str, int, str]]) -> None:
        self.key = key
        self.members: set[str] = set()
        self.names: list[str] = []

    def __len__(self) -> int:
        return len(self.names)

    def add(self, name: str) -> None:
        if name in self.members:
            return
        self.members.add(name)
        names, key = self.names, self.key
        if not names or key(names[-1]) < key(name):
            names.append(name)  # in order already (a snapshot is built in order)
        else:
            bisect.insort(names, name, key=key)

    def discard(self, name: str) -> None:
        if name in self.members:
            self.members.discard(name)
            del self.names[bisect.bisect_left(self.names, self.key(name), key=self.key)]


class SceneIndex:
    """Type, quality and spatial indexes over a scene's objects."""

    def __init__(self) -> None:
        self._keys: dict[str, tuple[str, int, str]] = {}
        self.key = self._keys.__getitem__
        self.all = OrderedNames(self.key)
        self._by_type: dict[str, OrderedNames] = {}
        self._by_quality: dict[tuple[str, str], OrderedNames] = {}
        self._cells: dict[str, dict[_Cell, set[str]]] = {}
        self._at: dict[Vector3, set[str]] = {}
        self._crowded: set[Vector3] = set()

    # ------------------------------------------------------------------ keeping
    def add(self, obj: SceneObject, *, place: bool = True, kinds: bool = True) -> None:
        """Index an object: its kinds (types and qualities) and its place (grid, position)."""
        name = obj.name
        if kinds:
            self._keys[name] = order_key(name)
            self.all.add(name)
            for t in obj.types or (obj.type,):
                self._by_type.setdefault(t, OrderedNames(self.key)).add(name)
            for kind in QUALITIES:
                value = getattr(obj, kind)
                if value:
                    self._by_quality.setdefault((kind, value), OrderedNames(self.key)).add(name)
        if place:
            if all(math.isfinite(v) for v in obj.position):
                grid = self._cells.setdefault(obj.type, {})
                grid.setdefault(_cell(obj.position), set()).add(name)
            sharing = self._at.setdefault(obj.position, set())
            sharing.add(name)
            if len(sharing) > 1:
                self._crowded.add(obj.position)

    def remove(self, obj: SceneObject, *, place: bool = True, kinds: bool = True) -> None:
        """Forget an object as ``add`` indexed it."""
        name = obj.name
        if kinds:
            self.all.discard(name)
            for t in obj.types or (obj.type,):
                _drop(self._by_type, t, name)
            for kind in QUALITIES:
                value = getattr(obj, kind)
                if value:
                    _drop(self._by_quality, (kind, value), name)
            self._keys.pop(name, None)
        if place:
            grid = self._cells.get(obj.type)
            if grid is not None and all(math.isfinite(v) for v in obj.position):
                _drop(grid, _cell(obj.position), name)
                if not grid:
                    del self._cells[obj.type]
            _drop(self._at, obj.position, name)
            if len(self._at.get(obj.position, ())) < 2:
                self._crowded.discard(obj.position)

    def replace(self, old: SceneObject, new: SceneObject) -> None:
        """Re-index an object that changed: only the indexes whose keys changed."""
        kinds = (old.types, old.type, old.color, old.size, old.shape) != (
            new.types, new.type, new.color, new.size, new.shape)
        place = kinds or old.position != new.position
        self.remove(old, place=place, kinds=kinds)
        self.add(new, place=place, kinds=kinds)

    # ------------------------------------------------------------------ asking
    def candidates(self, vocab: Vocabulary, objects: dict[str, SceneObject], type_name: str,
                   color: str | None = None, size: str | None = None,
                   shape: str | None = None) -> list[str]:
        """The objects with an asserted type that is ``type_name`` or below it, and the
        colour, size and shape given (None or empty: any), in natural order."""
        matching = [t for t in self._by_type if vocab.is_a(t, type_name)]
        if not matching:
            return []
        pools = []
        for kind, value in zip(QUALITIES, (color, size, shape), strict=True):
            if value:
                pool = self._by_quality.get((kind, value))
                if pool is None:
                    return []
                pools.append(pool)
        if len(matching) == 1:
            pools.append(self._by_type[matching[0]])
        driver = min(pools, key=len) if pools else self.all
        names = driver.names
        for pool in pools:
            if pool is not driver:
                members = pool.members
                names = [n for n in names if n in members]
        if len(matching) > 1:
            wanted = set(matching)
            names = [n for n in names if not wanted.isdisjoint(objects[n].types)]
        return list(names) if names is driver.names else names

    def near(self, position: Vector3, radius: float,
             types: Iterable[str] | None = None) -> Iterator[str]:
        """The objects of ``types`` (None: of any type; an object's most specific type) that
        may lie within ``radius`` of ``position``: a superset, the caller measures. An object
        at a position that is not finite is never near anything."""
        if not all(math.isfinite(v) for v in position) or not radius >= 0:
            return iter(())
        span = int(radius // GRID) + 1  # one more cell: rounding never hides a neighbour
        grids = [self._cells[t] for t in (self._cells if types is None else types)
                 if t in self._cells]
        if (2 * span + 1) ** 3 > MAX_CELLS:
            return iter([n for grid in grids for names in grid.values() for n in names])
        return _scan(grids, _cell(position), span)

    def at(self, position: Vector3) -> Iterable[str]:
        """The objects at exactly ``position``."""
        return self._at.get(position, ())

    def crowded(self) -> set[str]:
        """The objects that share their exact position with another object."""
        return {n for position in self._crowded for n in self._at.get(position, ())}


def _scan(grids: list[dict[_Cell, set[str]]], centre: _Cell, span: int) -> Iterator[str]:
    cx, cy, cz = centre
    for grid in grids:
        for ix in range(cx - span, cx + span + 1):
            for iy in range(cy - span, cy + span + 1):
                for iz in range(cz - span, cz + span + 1):
                    names = grid.get((ix, iy, iz))
                    if names:
                        yield from names


def _cell(position: Vector3) -> _Cell:
    x, y, z = position
    return (math.floor(x / GRID), math.floor(y / GRID), math.floor(z / GRID))


def _drop(index: dict[K, OrderedNames] | dict[K, set[str]], key: K, name: str) -> None:
    names = index.get(key)
    if names is not None:
        names.discard(name)
        if not names:
            del index[key]
