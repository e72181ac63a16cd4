"""The changes a store applies, each as one transaction: to a scene graph, or learned knowledge.

The logic that decides a change (the add-object procedure, identity keeping, learning) is
written once, above the stores; a store only applies the change it is given, all or nothing.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass, field

from semmem.memory.history_changes import HistoryChange
from semmem.records import PerceivedObject, SceneObject, Signature

ParameterValue = float | int | str


@dataclass(frozen=True)
class SeenRecords:
    """The perceived records a scene change was planned from, for the store's snapshot to
    recognise when a later frame repeats them (``SceneSnapshot.recognise``).

    Attributes:
        key: what the records were checked against: the prior knowledge's version and the
            shapes' fingerprint (``semmem.memory.scene_update.records_key``).
        records: individual -> the record that now describes it exactly.
        types: individual -> the type that record resolved to; a record is remembered only
            while the individual has that type (a record of another type is matched anew).
    """

    key: str
    records: Mapping[str, PerceivedObject] = field(default_factory=dict)
    types: Mapping[str, str] = field(default_factory=dict)


@dataclass(frozen=True)
class SceneChange:
    """One transaction on a cell's scene graph.

    Attributes:
        add: new individuals, already named.
        update: existing individuals (by name) with their new values.
        remove: names of individuals no longer seen.
        counters: type -> last number given (only the counters that changed).
        robots: robot individuals present: name -> robot class.
        last_referents: the objects the instruction acted on (None: leave as is).
        clear: empty the scene graph first (counters included).
        basis: the scene version (``KnowledgeStore.scene_version()``) the change was planned
            on; when set, the store refuses the change (``SceneConflictError``) if the scene
            changed since. None: no such check.
        seen: the records the change was planned from (None: not from a perceived frame);
            the store writes nothing for them, its snapshot remembers them.
    """

    add: tuple[SceneObject, ...] = ()
    update: tuple[SceneObject, ...] = ()
    remove: tuple[str, ...] = ()
    counters: Mapping[str, int] = field(default_factory=dict)
    robots: Mapping[str, str] = field(default_factory=dict)
    last_referents: tuple[str, ...] | None = None
    clear: bool = False
    basis: object = None
    seen: SeenRecords | None = field(default=None, compare=False)

    def is_empty(self) -> bool:
        return not (self.add or self.update or self.remove or self.counters or self.robots
                    or self.clear or self.last_referents is not None)


@dataclass(frozen=True)
class NewClass:
    """A type learned in dialogue: ``name`` is a kind of ``parent``."""

    name: str
    label: str
    parent: str
    synonyms: tuple[str, ...] = ()
    note: str = ""


@dataclass(frozen=True)
class NewAction:
    """An action individual learned in dialogue or taught by demonstration."""

    name: str
    action_class: str
    actor_type: str
    object_type: str
    skill: str
    parameters: Mapping[str, ParameterValue] = field(default_factory=dict)
    destination_type: str | None = None
    note: str = ""


@dataclass(frozen=True)
class Relink:
    """Re-link a scene individual to another type (``new_obj_1`` instance-of ``Sprocket``).

    ``values`` are attribute values (``{"shape": "ring"}``) the new type fixes and the
    individual takes with it.
    """

    individual: str
    new_type: str
    values: Mapping[str, str] = field(default_factory=dict)


@dataclass(frozen=True)
class Learning:
    """One learning step: new prior knowledge and the scene re-links it implies."""

    classes: tuple[NewClass, ...] = ()
    actions: tuple[NewAction, ...] = ()
    relinks: tuple[Relink, ...] = ()
    synonyms: tuple[tuple[str, str], ...] = ()  # (class local name, new word)
    signatures: tuple[Signature, ...] = ()  # what named objects looked like (recognition)
    history: HistoryChange | None = None  # the episode recording it, in the same transaction

    def touches_prior(self) -> bool:
        return bool(self.classes or self.actions or self.synonyms or self.signatures)
