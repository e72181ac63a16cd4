"""The one interface to knowledge: ``KnowledgeStore``.

A store holds the prior knowledge (shared by every cell) and one scene graph per cell. It
answers the SPARQL queries of ``semmem/reasoner/queries`` with bound parameters and applies
changes as transactions. Everything above it (add-object, grounding, learning) is written
once against this interface, so the embedded store and a remote SPARQL server are
interchangeable.
"""

from __future__ import annotations

import contextlib
from abc import ABC, abstractmethod
from collections.abc import Iterator, Mapping, Sequence
from dataclasses import replace
from types import MappingProxyType
from typing import TYPE_CHECKING, Any

from semmem.language.lexicon import Lexicon
from semmem.memory.changes import Learning, SceneChange
from semmem.memory.history_changes import HistoryChange, Unlearning
from semmem.memory.scene_index import natural_key
from semmem.memory.snapshot import SceneSnapshot, most_specific, quality_term
from semmem.memory.terms import IRI, base, local_name, scene_iri
from semmem.memory.vocabulary import Vocabulary
from semmem.memory.vocabulary_cache import VocabularyCache
from semmem.reasoner.properties import property_axioms
from semmem.reasoner.realise import definitions
from semmem.reasoner.server import HermitServer
from semmem.records import SceneObject

if TYPE_CHECKING:
    import rdflib

    from semmem.reasoner.classification import Classification

Param = IRI | str | float | int | bool
Row = tuple[Any, ...]


class KnowledgeStore(ABC):
    """Prior knowledge plus the scene graph of one cell.

    Subclasses implement ``select`` and the transactional writes; the reads that build on
    queries live here.
    """

    cell: str
    # vocabularies kept between processes, by prior version; only for a store whose prior
    # version is a content key (the embedded store's: the ontology file's SHA-256)
    vocabulary_cache: VocabularyCache | None = None

    def __init__(self, cell: str, hermit: HermitServer | None = None) -> None:
        self.cell = cell
        # the reasoner's JVM, started when first needed; one given is shared, not closed here
        self.hermit = hermit if hermit is not None else HermitServer()
        self._owns_hermit = hermit is None
        self._vocabulary: Vocabulary | None = None
        self._scene_cache: SceneSnapshot | None = None
        # the history's settings and size as last counted (``semmem.history.held_episodes``)
        self.held_episodes: object = None
        self._prior_as_checked: tuple[str, rdflib.Graph] | None = None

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

    def apply_with_history(self, change: SceneChange | None, history: HistoryChange) -> bool:
        """Apply a scene change and a history change together: in one transaction where the
        store can (the embedded store), else one after the other.

        Returns:
            False when a subject the history change requires is gone: the history is not
            written (nor, in one transaction, the scene change; one after the other, the
            scene change is; a retry applies it again).
        """
        if change is not None and not change.is_empty():
            self.apply_scene_change(change)
        return self.update_history(history)

    @abstractmethod
    def apply_unlearning(self, unlearning: Unlearning) -> None:
        """Undo learning steps (prior knowledge, ontology file, scene re-links) and record it
        in the history, all or nothing."""

    @abstractmethod
    def history_graph(self) -> rdflib.Graph:
        """The history graph (episodes, summaries, settings) as an rdflib graph."""

    def history_token(self) -> object:
        """A token that stays the same exactly while the history does not change (None: this
        store cannot tell), so that what was read of it can be kept."""
        return None

    def history_select(self, query: str, params: Sequence[Param] = ()) -> list[Row]:
        """Run a query of ``queries/`` that reads the history graph (``GRAPH <…/history>``)."""
        return self.select(query, params)

    def may_hold_instances(self, cls: str) -> bool:
        """False when the store knows at once that nothing is of the class ``cls`` (an IRI):
        a fast path for a look at every opening; True when it may be (then ask a query)."""
        return True
    def _number_as_read(self, value: float) -> float:
        """A number written to the scene graph as this store reads it back (for the snapshot
        kept in place): exactly, unless a store says otherwise."""
        return value

    def close(self) -> None:
        """Release files and connections (subclasses call this last)."""
        if self._owns_hermit:
            self.hermit.close()

    @contextlib.contextmanager
    def _reasoner_stopped_on_failure(self) -> Iterator[None]:
        """For a constructor: a store that fails to open stops the JVM it started."""
        try:
            yield
        except BaseException:
            if self._owns_hermit:
                self.hermit.close()
            raise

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
        """The prior knowledge as a ``Vocabulary`` (cached per prior version: in this
        process, and, where the version is a content key, on disk in
        ``vocabulary_cache``)."""
        version = self.prior_version()
        if self._vocabulary is None or self._vocabulary.version != version:
            cache = self.vocabulary_cache
            vocab = cache.load(version) if cache is not None and version else None
            if vocab is None:
                vocab = self._build_vocabulary(version)
                if cache is not None and version:
                    cache.save(vocab)
            self._vocabulary = vocab
        return self._vocabulary

    def lexicon(self) -> Lexicon:
        """The words for the ontology's terms (labels and synonyms)."""
        return self.vocabulary().lexicon

    def _build_vocabulary(self, version: str) -> Vocabulary:
        checked, self._prior_as_checked = self._prior_as_checked, None
        graph = checked[1] if checked is not None and checked[0] == version else (
            self.export("prior"))
        classification = self.classification(graph, version)
        rows = [(str(kind), local_name(term), str(word))
                for query in ("lexicon", "lexicon_extra")
                for kind, term, word in self.select(query)]
        vocab = Vocabulary.from_rows(
            class_rows=self.select("class_tree"),
            quality_rows=self.select("qualities"),
            restriction_rows=self.select("type_values"),
            action_rows=self.select("actions"),
            lexicon=Lexicon.from_rows(rows),
            version=version,
            classification=classification,
            definitions=definitions(graph),
            property_axioms=property_axioms(graph),
            signature_rows=self.select("signatures"),
        )
        inferred = inferred_class_words(vocab, self.select("class_words"), rows)
        if not inferred:
            return vocab
        return replace(vocab, lexicon=Lexicon.from_rows([*rows, *inferred]))

    def remember_checked_prior(self, graph: rdflib.Graph, result: Classification) -> None:
        """The current prior as a check (a learning step's, a forgetting's) saw it before it
        became the prior — the same axioms as the prior, as an rdflib graph — and what HermiT
        found it to entail: the next vocabulary reads its class expressions and property
        axioms from that graph instead of serialising and parsing the prior again, and (where
        the prior version is a content key: the embedded store) takes the classification."""
        self._prior_as_checked = (self.prior_version(), graph)

    def classification(self, graph: rdflib.Graph, version: str) -> Classification:
        """What HermiT entails about the prior ``graph`` (of prior version ``version``),
        cached by content."""
        from semmem.reasoner.classification import classify_cached, content_key

        return classify_cached(graph, content_key(graph), server=self.hermit)

    def read_scene_objects(self) -> list[SceneObject]:
        """Every object of this cell's scene graph, read from the store now, sorted by name
        (``scene_objects()`` answers the same from the snapshot)."""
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
            objects.append(SceneObject(
                name=name,
                type=most_specific(types, vocab),
                position=e["position"],
                color=quality_term(e["color"]), size=quality_term(e["size"]),
                shape=quality_term(e["shape"]),
                orientation=e["orientation"], dimensions=e["dimensions"],
                confidence=e["confidence"], label=e["label"],
                types=tuple(sorted(types)),
            ))
        return sorted(objects, key=lambda o: natural_key(o.name))

    def scene(self) -> SceneSnapshot:
        """This cell's scene at its current revision, indexed (``SceneSnapshot``).

        Read from the store when this process holds no snapshot of the current revision (at
        first, or after another process changed the scene); otherwise the snapshot kept
        current from this process's own changes, at the cost of one revision check.
        """
        version = self.scene_version()
        snap = self._scene_cache
        vocab = self._vocabulary
        if (snap is None or version is None or snap.version != version
                or vocab is None or snap.prior != vocab.version):
            snap = self._read_scene()
            self._scene_cache = snap if snap.version is not None else None
        return snap

    def _read_scene(self) -> SceneSnapshot:
        """Objects, counters and robots read as one consistent state, with its revision."""
        for _ in range(10):
            before = self.scene_version()
            vocab = self.vocabulary()
            objects = self.read_scene_objects()
            counters = {local_name(t): int(n)
                        for t, n in self.select("scene_counters", [self.scene_node])}
            robots = self._read_robots()
            referents = self._read_last_referents()
            if before is None or self.scene_version() == before:
                break
        return SceneSnapshot(before, {o.name: o for o in objects}, counters, robots,
                             prior=vocab.version, last_referents=tuple(referents))

    def _commit_to_snapshot(self, change: SceneChange, before: object, after: object) -> None:
        """Keep the snapshot current after this store committed ``change``, which took the
        scene from revision ``before`` to ``after``; drop it when it held another revision
        (or ``before`` is not known): the next read takes the scene afresh."""
        snap = self._scene_cache
        if snap is None:
            return
        if before is None or snap.version != before or self._vocabulary is None:
            self._scene_cache = None
            return
        snap.apply(change, self._vocabulary, self._number_as_read)
        snap.version = after

    def _note_seen(self, change: SceneChange) -> None:
        """A frame that changed nothing: its records still teach the snapshot what they are."""
        snap = self._scene_cache
        if (change.seen is not None and snap is not None and change.basis is not None
                and snap.version == change.basis and self._vocabulary is not None):
            snap.apply(change, self._vocabulary, self._number_as_read)

    def scene_objects(self) -> list[SceneObject]:
        """Every object of this cell's scene graph, sorted by name."""
        return self.scene().sorted_objects()

    def scene_snapshot(self) -> Mapping[str, SceneObject]:
        """The scene's objects by name (a read-only view of the current snapshot)."""
        return MappingProxyType(self.scene().objects)

    def scene_state(self) -> tuple[list[SceneObject], dict[str, int], dict[str, str], object]:
        """Objects, counters and robots of this cell's scene read as one consistent state,
        with the scene version they belong to (the basis of a change planned on them)."""
        snap = self.scene()
        return snap.sorted_objects(), dict(snap.counters), dict(snap.robots), snap.version

    def robots(self) -> dict[str, str]:
        """Robot individuals of this cell: name -> most specific robot class."""
        return dict(self.scene().robots)

    def _read_robots(self) -> dict[str, str]:
        vocab = self.vocabulary()
        found: dict[str, set[str]] = {}
        for robot, typ in self.select("scene_robots", [self.scene_node]):
            found.setdefault(local_name(robot), set()).add(local_name(typ))
        return {name: most_specific(types, vocab) for name, types in found.items()}

    def counters(self) -> dict[str, int]:
        """Type -> the last number given to an individual of that type in this scene."""
        return dict(self.scene().counters)

    def last_referents(self) -> list[str]:
        """The objects the previous instruction acted on."""
        return list(self.scene().last_referents)

    def _read_last_referents(self) -> list[str]:
        return sorted(local_name(o) for (o,) in self.select("last_referents", [self.scene_node]))

    def action_parameters(self, action: str) -> dict[str, float | int | str]:
        """The parameters of an action individual (``openWidth`` …, ``demonstration``)."""
        out: dict[str, float | int | str] = {}
        for param, value in self.select("action_parameters", [base(action)]):
            out[local_name(param)] = value
        return out


def inferred_class_words(vocab: Vocabulary, class_rows: Sequence[Row],
                         told_rows: Sequence[tuple[str, str, str]]) -> list[tuple[str, str, str]]:
    """Lexicon rows for the classes that are types, robots or actions only by inference
    (``Fastener ≡ Screw ⊔ Bolt`` is a kind of Part by HermiT, not by a told subClassOf)."""
    told = set(told_rows)
    out = []
    for term_iri, word in class_rows:
        term = local_name(term_iri)
        if vocab.is_a(term, "PhysicalObject"):
            kind = "type"
        elif vocab.is_a(term, "Robot"):
            kind = "robot"
        elif term != "Action" and vocab.is_a(term, "Action"):
            kind = "action"
        else:
            continue
        row = (kind, term, str(word))
        if row not in told:
            out.append(row)
    return out

