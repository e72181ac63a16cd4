"""The changes a store applies to the memory's history (its episodic memory) and the undoing
of a learning step, each as one transaction.

The history is RDF in its own named graph (``episodes.HISTORY_GRAPH``). A ``HistoryChange``
adds triples, replaces the value of a (subject, property) pair, and drops every triple of some
subjects; it may require some subjects to exist still (a summary of old episodes is applied
only if no other process summarised them meanwhile). An ``Unlearning`` removes what one or more
learning steps added to the prior knowledge and puts the scene individuals they re-linked back
as they were; it carries the history change that records it, so that both are one
transaction.
"""

from __future__ import annotations

import datetime as dt
from collections.abc import Mapping
from dataclasses import dataclass, field

from semmem.memory.terms import IRI

Literal = str | int | float | bool | dt.datetime
HistoryTriple = tuple[IRI, IRI, IRI | Literal]


@dataclass(frozen=True)
class HistoryChange:
    """One transaction on the history graph.

    Attributes:
        add: triples to add.
        replace: triples whose subject and property lose every other value first.
        drop: subjects whose triples are all removed.
        require: subjects that must exist for the change to apply (else nothing is written).
    """

    add: tuple[HistoryTriple, ...] = ()
    replace: tuple[HistoryTriple, ...] = ()
    drop: tuple[IRI, ...] = ()
    require: tuple[IRI, ...] = ()

    def is_empty(self) -> bool:
        return not (self.add or self.replace or self.drop)

    def __add__(self, other: HistoryChange) -> HistoryChange:
        return HistoryChange(add=self.add + other.add, replace=self.replace + other.replace,
                             drop=self.drop + other.drop, require=self.require + other.require)


@dataclass(frozen=True)
class Restore:
    """A scene individual put back as it was before a learning step re-linked it.

    Attributes:
        cell: the cell whose scene graph holds it.
        individual: its name.
        type: the type it had.
        values: its colour, size and shape then (None: it had none).
    """

    cell: str
    individual: str
    type: str
    values: Mapping[str, str | None] = field(default_factory=dict)


@dataclass(frozen=True)
class Unlearning:
    """What undoing learning steps removes, and what it puts back.

    Attributes:
        classes: classes to remove (types or tasks the steps learned).
        actions: action individuals to remove.
        synonyms: (class, word) labels to remove.
        signatures: recognition signature individuals to remove.
        restores: scene individuals put back as they were.
        retype: classes removed whose remaining individuals (in any cell) become unknown
            objects (``NewObject``): those perception typed after the step.
        history: the history change that records the undoing.
    """

    classes: tuple[str, ...] = ()
    actions: tuple[str, ...] = ()
    synonyms: tuple[tuple[str, str], ...] = ()
    signatures: tuple[str, ...] = ()
    restores: tuple[Restore, ...] = ()
    retype: tuple[str, ...] = ()
    history: HistoryChange = field(default_factory=HistoryChange)

    def touches_prior(self) -> bool:
        return bool(self.classes or self.actions or self.synonyms or self.signatures)
