"""The one interface to knowledge: ``KnowledgeStore``.

A store holds the prior knowledge (shared by every cell) and one scene graph per cell. It
answers the SPARQL queries of ``semmem/reasoner/queries`` with bound parameters and applies
changes as transactions. Everything above it (add-object, grounding, learning) is written
once against this interface, so the embedded store and a remote SPARQL server are
interchangeable.
"""

from __future__ import annotations

from abc import ABC, abstractmethod
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

from semmem.language.lexicon import Lexicon
from semmem.memory.changes import Learning, SceneChange
from semmem.memory.history_changes import HistoryChange, Unlearning
from semmem.memory.terms import IRI, base, local_name, scene_iri
from semmem.memory.vocabulary import Vocabulary
from semmem.records import SceneObject

if TYPE_CHECKING:
    import rdflib

Param = IRI | str | float | int | bool
Row = tuple[Any, ...]


class KnowledgeStore(ABC):
    """Prior knowledge plus the scene graph of one cell.

    Subclasses implement ``select`` and the transactional writes; the reads that build on
    queries live here.
    """

    cell: str

    def __init__(self, cell: str) -> None:
        self.cell = cell
        self._vocabulary: Vocabulary | None = None
        self._snapshot: dict[str, SceneObject] | None = None
        self._snapshot_version: object = None
        self._robots: dict[str, str] | None = None
        self._robots_version: object = None

    # ------------------------------------------------------------------ to implement
    @abstractmethod
    def select(self, query: str, params: Sequence[Param] = ()) -> list[Row]:
        """Run the query ``queries/<query>.rq`` with ``??1``, ``??2`` … bound to ``params``.

        Returns:
            Rows of values: ``IRI`` for resources, ``str``/``float``/``int``/``bool`` for
            literals, ``None`` for unbound variables.
        """

    @abstractmethod
    def prior_version(self) -> str:
        """A token that changes whenever the prior knowledge changes."""

    @abstractmethod
    def apply_scene_change(self, change: SceneChange) -> None:
        """Apply one change to this cell's scene graph, all or nothing."""

    @abstractmethod
    def apply_learning(self, learning: Learning) -> None:
        """Add learned knowledge to the prior (saved to the ontology file) and re-link scene
        individuals, all or nothing."""

    @abstractmethod
    def export(self, graph: str) -> rdflib.Graph:
        """The knowledge as an rdflib graph: ``prior``, ``scene`` or ``all``."""

    def scene_version(self) -> object:
        """A token that changes whenever this cell's scene graph changes (None: unknown)."""
        return None

    # ------------------------------------------------------------------ history
    @abstractmethod
    def update_history(self, change: HistoryChange) -> bool:
        """Apply one change to the history graph, all or nothing.

        Returns:
            False (and nothing written) when a subject the change requires is gone.
        """

    @abstractmethod
    def apply_unlearning(self, unlearning: Unlearning) -> None:
        """Undo learning steps (prior knowledge, ontology file, scene re-links) and record it
        in the history, all or nothing."""

    @abstractmethod
    def history_graph(self) -> rdflib.Graph:
        """The history graph (episodes, summaries, settings) as an rdflib graph."""

    def history_select(self, query: str, params: Sequence[Param] = ()) -> list[Row]:
        """Run a query of ``queries/`` that reads the history graph (``GRAPH <…/history>``)."""
        return self.select(query, params)

    def close(self) -> None:  # noqa: B027 - optional hook
        """Release files and connections."""

    def __enter__(self) -> KnowledgeStore:
        return self

    def __exit__(self, *exc: object) -> None:
        self.close()

    # ------------------------------------------------------------------ shared reads
    @property
    def scene_node(self) -> IRI:
        """The individual that stands for this cell's scene graph."""
        return scene_iri(self.cell, "Scene")

    def vocabulary(self) -> Vocabulary:
        """The prior knowledge as a ``Vocabulary`` (cached per prior version)."""
        version = self.prior_version()
        if self._vocabulary is None or self._vocabulary.version != version:
            self._vocabulary = self._build_vocabulary(version)
        return self._vocabulary

    def lexicon(self) -> Lexicon:
        """The words for the ontology's terms (labels and synonyms)."""
        return self.vocabulary().lexicon

    def _build_vocabulary(self, version: str) -> Vocabulary:
        lexicon = Lexicon.from_rows(
            (str(kind), local_name(term), str(word))
            for query in ("lexicon", "lexicon_extra")
            for kind, term, word in self.select(query)
        )
        return Vocabulary.from_rows(
            class_rows=self.select("class_tree"),
            quality_rows=self.select("qualities"),
            restriction_rows=self.select("type_values"),
            action_rows=self.select("actions"),
            lexicon=lexicon,
            version=version,
            signature_rows=self.select("signatures"),
        )

    def scene_objects(self) -> list[SceneObject]:
        """Every object of this cell's scene graph, sorted by name."""
        vocab = self.vocabulary()
        by_name: dict[str, dict[str, Any]] = {}
        for row in self.select("scene_objects", [self.scene_node]):
            (obj, typ, color, size, shape, x, y, z, roll, pitch, yaw,
             ex, ey, ez, conf, label) = row
            name = local_name(obj)
            entry = by_name.get(name)
            if entry is None:
                entry = by_name[name] = {
                    "types": set(), "color": color, "size": size, "shape": shape,
                    "position": (float(x), float(y), float(z)),
                    "orientation": (float(roll or 0.0), float(pitch or 0.0), float(yaw or 0.0)),
                    "dimensions": None if ex is None else (float(ex), float(ey), float(ez)),
                    "confidence": None if conf is None else float(conf),
                    "label": None if label is None else str(label),
                }
            entry["types"].add(local_name(typ))
        objects = []
        for name, e in by_name.items():
            types = e["types"]
            specific = [t for t in types if not any(o != t and vocab.is_a(o, t) for o in types)]
            objects.append(SceneObject(
                name=name,
                type=sorted(specific)[0],
                position=e["position"],
                color=_term(e["color"]), size=_term(e["size"]), shape=_term(e["shape"]),
                orientation=e["orientation"], dimensions=e["dimensions"],
                confidence=e["confidence"], label=e["label"],
                types=tuple(sorted(types)),
            ))
        return sorted(objects, key=_natural_key)

    def scene_snapshot(self) -> dict[str, SceneObject]:
        """The scene's objects by name, cached until the scene graph changes."""
        version = self.scene_version()
        if self._snapshot is None or version is None or version != self._snapshot_version:
            self._snapshot = {o.name: o for o in self.scene_objects()}
            self._snapshot_version = version
        return self._snapshot

    def scene_state(self) -> tuple[list[SceneObject], dict[str, int], dict[str, str], object]:
        """Objects, counters and robots of this cell's scene read as one consistent state,
        with the scene version they belong to (the basis of a change planned on them)."""
        for _ in range(10):
            before = self.scene_version()
            state = (self.scene_objects(), self.counters(), self.robots())
            if before is None or self.scene_version() == before:
                return (*state, before)
        return (*state, before)  # the scene keeps changing: the store's check will tell

    def robots(self) -> dict[str, str]:
        """Robot individuals of this cell: name -> most specific robot class (cached until the
        scene graph changes)."""
        version = self.scene_version()
        if self._robots is None or version is None or version != self._robots_version:
            self._robots = self._read_robots()
            self._robots_version = version
        return dict(self._robots)

    def _read_robots(self) -> dict[str, str]:
        vocab = self.vocabulary()
        found: dict[str, set[str]] = {}
        for robot, typ in self.select("scene_robots", [self.scene_node]):
            found.setdefault(local_name(robot), set()).add(local_name(typ))
        out = {}
        for name, types in found.items():
            specific = [t for t in types if not any(o != t and vocab.is_a(o, t) for o in types)]
            out[name] = sorted(specific)[0]
        return out

    def counters(self) -> dict[str, int]:
        """Type -> the last number given to an individual of that type in this scene."""
        return {local_name(t): int(n) for t, n in self.select("scene_counters", [self.scene_node])}

    def last_referents(self) -> list[str]:
        """The objects the previous instruction acted on."""
        return sorted(local_name(o) for (o,) in self.select("last_referents", [self.scene_node]))

    def action_parameters(self, action: str) -> dict[str, float | int | str]:
        """The parameters of an action individual (``openWidth`` …, ``demonstration``)."""
        out: dict[str, float | int | str] = {}
        for param, value in self.select("action_parameters", [base(action)]):
            out[local_name(param)] = value
        return out


def _term(value: object) -> str | None:
    return None if value is None else local_name(str(value)).lower()


def _natural_key(obj: SceneObject) -> tuple[str, int]:
    prefix, _, number = obj.name.rpartition("_")
    return (prefix, int(number)) if number.isdigit() else (obj.name, 0)
