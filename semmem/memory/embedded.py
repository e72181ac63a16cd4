"""The embedded store: an owlready2 World on one SQLite file.

The prior knowledge is an ontology of the World, loaded from the memory's ontology file (an
RDF/XML file that Protégé opens; created from the packaged ``ontology/base.owl`` at first use)
and reloaded whenever that file changes. Each cell's scene graph is another ontology of the
same World (``https://w3id.org/semmem/scene/<cell>``). Queries run on owlready2's native SPARQL
engine with bound parameters; writes go through owlready2's API inside one SQLite
transaction, serialised between processes by a lock file, and are rolled back whole on error.

Several processes may share one memory file: a write first re-reads the World if another
process committed since (so that nothing it wrote is lost), and a change planned on a scene
that another process changed meanwhile (a name or counter number it gives is taken) is
refused whole with ``StoreError``; ``prior_version()`` changes when another process learns.

Learned knowledge is also written to the ontology file, crash-safely and together with the
SQLite transaction (``semmem.memory.ontology_file``): the new file replaces the old one before
the transaction commits, the old one is kept until it has, and a file that cannot be replaced
fails the step before anything is committed; so memory and ontology file are always both from
before or both from after a learning step, also after a crash (the next opening completes or
undoes it).

A new memory is built whole in a temporary file and renamed into place
(``semmem.memory.memory_file``); SQLite's and the file system's failures are diagnosed
(``semmem.errors``: read-only, no space, busy, corrupt).
"""

from __future__ import annotations

import contextlib
import errno
import fcntl
import io
import json
import sqlite3
import time
import types
from collections.abc import Collection, Iterator, Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import owlready2

from semmem.errors import (
    BusyError,
    MemoryFileError,
    OntologyError,
    ReadOnlyError,
    SceneConflictError,
    SemmemError,
    diagnose_os_error,
    diagnose_sqlite_error,
)
from semmem.inputs.limits import MAX_ONTOLOGY_BYTES
from semmem.inputs.reading import read_input
from semmem.memory.changes import Learning, SceneChange
from semmem.memory.episodes import HISTORY_GRAPH
from semmem.memory.files import default_memory_path, file_state, packaged_ontology
from semmem.memory.history_changes import HistoryChange, Unlearning
from semmem.memory.memory_file import (
    MemoryFileState,
    check_memory_place,
    create_memory_file,
    inspect_memory_file,
)
from semmem.memory.ontology_file import OntologyFile, digest
from semmem.memory.signatures import signature_label
from semmem.memory.sparql_parser import import_sparql_engine
from semmem.memory.store import KnowledgeStore, Param, Row
from semmem.memory.terms import BASE, IRI, SCENE_ROOT, SKOS_ALT, scene_graph, scene_iri
from semmem.memory.vocabulary_cache import VocabularyCache
from semmem.noise import prints_logged
from semmem.reasoner.queries import load_query
from semmem.reasoner.server import HermitServer
from semmem.records import SceneObject, Signature

if TYPE_CHECKING:
    from semmem.reasoner.classification import Classification

FORMAT_VERSION = "1"
TURTLE_SUFFIXES = (".ttl", ".turtle")
LOCK_WAIT_S = 30.0  # how long a command waits for another process's write
__all__ = ["EmbeddedStore", "default_memory_path"]
_META_DDL = "CREATE TABLE IF NOT EXISTS semmem_meta (key TEXT PRIMARY KEY, value TEXT)"
XSD_DOUBLE = "http://www.w3.org/2001/XMLSchema#double"
PAGE_SIZE = 4096  # bytes, of a new memory's SQLite pages (``_new_memory``)
SYNCHRONOUS = "NORMAL"  # of a scene or history commit (use_write_ahead_log)


class EmbeddedStore(KnowledgeStore):
    """Prior knowledge and scene graphs in one SQLite file (owlready2 quadstore).

    Args:
        memory_path: the memory file (created if missing).
        ontology_path: the ontology file holding the prior knowledge; default: the memory
            file with the suffix ``.owl``. Created from the packaged base ontology if missing.
        cell: the cell whose scene graph this store reads and writes.
        skill_names: the registered skills; an ontology naming any other skill is refused.
        hermit: a HermiT JVM to share with other stores (default: one of this store's own,
            started when the reasoner is first needed and stopped by ``close``).
    """

    def __init__(
        self,
        memory_path: str | Path,
        ontology_path: str | Path | None = None,
        *,
        cell: str = "default",
        skill_names: Collection[str] | None = None,
        hermit: HermitServer | None = None,
    ) -> None:
        super().__init__(cell, hermit)
        scene_graph(cell)  # validates the cell name
        self.vocabulary_cache = VocabularyCache()
        self.memory_path = Path(memory_path).expanduser().resolve()
        self.ontology_path = (
            Path(ontology_path).expanduser().resolve() if ontology_path is not None
            else self.memory_path.with_suffix(".owl")
        )
        self.skill_names = skill_names
        self._revision_key = f"scene_revision:{cell}"
        self.ontology = OntologyFile(self.ontology_path)
        self.pending_path = self.ontology.pending
        self._prepared: dict[str, Any] = {}
        self._property_ids: dict[str, int] = {}  # property IRI -> the World's number for it
        self._generation = 0  # how many times the World was opened
        self._sources_seen: tuple[tuple[int, int, int] | None, ...] | None = None
        self._refused: tuple[object, OntologyError] | None = None
        self._writes = 0
        self._version = ""
        self._lock_depth = 0
        self._closed = True
        check_memory_place(self.memory_path, self.ontology_path)  # before its lock is made
        try:
            self.memory_path.parent.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise diagnose_os_error(exc, self.memory_path.parent,
                                    "create the folder of the memory") from None
        with self._process_lock(), self._reasoner_stopped_on_failure():
            if inspect_memory_file(self.memory_path) is not MemoryFileState.MEMORY:
                create_memory_file(self.memory_path, _new_memory)
            self._open_world()
            try:
                self.ontology.recover(self._meta("ontology_sha256"))
                if not self.ontology.exists():
                    self.ontology.create(packaged_ontology().read_bytes())
                self._sync_prior()
            except BaseException:
                # a memory that fails to open lets its file go at once (its write-ahead log
                # folded in and removed), not when the garbage collector gets to it
                with contextlib.suppress(Exception):
                    self.world.close()
                self._closed = True
                raise

    # ------------------------------------------------------------------ opening
    def _open_world(self) -> None:
        try:
            self.world = owlready2.World(filename=str(self.memory_path), exclusive=False)
            version = self._meta("format_version")
            if version is None:  # a memory of a semmem that set it only at first use
                self._set_meta("format_version", FORMAT_VERSION)
                self.world.graph.db.commit()
            elif version != FORMAT_VERSION:
                raise MemoryFileError(
                    f"memory file {str(self.memory_path)!r} has format {version}; "
                    f"this semmem reads format {FORMAT_VERSION}"
                )
            self._generation += 1
            self._prepared.clear()
            self._property_ids.clear()  # a new World may number them anew
            self.scene_onto = self.world.get_ontology(scene_graph(self.cell) + "#")
            # the history's graph exists from the start: reading it (GRAPH <…/history>) would
            # otherwise create it, a write in a read
            self.world.get_ontology(HISTORY_GRAPH)
            if self.world.graph.db.in_transaction:
                # a new cell's (or the history's) ontology row: commit it now, or the open
                # write transaction would lock every other process out of the file for as
                # long as this store lives
                self.world.graph.db.commit()
            use_write_ahead_log(self.world.graph.db)
            self._seen_data_version = self._data_version()
        except sqlite3.Error as exc:
            with contextlib.suppress(Exception):
                self.world.close()
            self._closed = True
            error = diagnose_sqlite_error(exc, self.memory_path)
            if isinstance(error, ReadOnlyError):  # owlready2 writes at every opening
                error.message = (f"the memory file {str(self.memory_path)!r} is read-only, and "
                                 f"semmem opens a memory for writing even to read it ({exc})")
            raise error from None
        self._closed = False

    def _ensure_open(self) -> None:
        """Reopen the World if a failed rollback left it closed (a full disk at that moment):
        the store stays usable once the cause is gone."""
        if self._closed:
            self._open_world()

    def _data_version(self) -> int:
        """SQLite's count of commits by other connections, as this connection sees it."""
        return int(self.world.graph.db.execute("PRAGMA data_version").fetchone()[0])

    def _refresh(self) -> None:
        """Re-read the World if another process committed since we last looked (under the
        lock), so that owlready2's caches hold nothing stale."""
        self._ensure_open()
        if self._data_version() != self._seen_data_version:
            self.world.close()
            self._open_world()
            self._version = self._meta("ontology_sha256") or self._version

    def sync_prior(self) -> None:
        """Take an edit of the ontology file (or of a file it imports) made since the store
        last looked, e.g. in Protégé: the files are looked at (``os.stat``) and, only when
        they changed, read, hashed and, only when the content changed, checked and reloaded
        as at opening (``_sync_prior``).

        Raises:
            OntologyError: the edited file does not pass the checks; the memory keeps the
                knowledge it had, and the same file is refused again at once.
        """
        state = self._source_state()
        if state == self._sources_seen:
            return
        refused = self._refused
        if refused is not None and refused[0] == state:
            raise refused[1]
        with self._process_lock():
            self._refresh()
            try:
                self._sync_prior()
            except OntologyError as exc:
                self._refused = (state, exc)
                raise
        self._refused = None

    def _sync_prior(self) -> None:
        """Load the ontology file into the World if it changed since it was last loaded.

        The file's bytes (and those of the files it imports, which the memory records) are
        hashed first: the same content as the memory loaded is not parsed again; other
        content is parsed, checked (``check_prior_source``) and loaded.
        """
        state = self._source_state()
        data = self.ontology.read()  # bounded (semmem.inputs)
        origin = str(self.ontology_path)
        unchanged = self._unchanged_digest(data)
        if unchanged is not None and self._prior() is not None:
            self._version = unchanged
            self._sources_seen = state
            return
        # read safely with the input layer's limits; local imports merged in
        from semmem.reasoner.owl_files import read_ontology

        source = read_ontology(data, origin, self.ontology_path.parent)
        sha = digest(b"".join([data, *source.imported_bytes]))  # the file's when no imports
        sources = _sources_record(source.imported, self.ontology_path.parent)
        if self._meta("ontology_sha256") == sha and self._prior() is not None:
            self._set_meta("ontology_sources", sources)  # a memory of an older semmem
            self.world.graph.db.commit()
            self._version = sha
            self._sources_seen = self._source_state()
            return
        from semmem.memory.prior_check import check_prior_source

        check_prior_source(source, origin, self.skill_names, key=sha, server=self.hermit)
        # owlready2 loads what was checked, as N-Triples (Turtle and OWL/XML too): entities
        # expanded, empty language tags dropped, the imports merged in and no owl:imports
        # left for it to fetch
        triples = source.graph.serialize(format="nt", encoding="utf-8")
        try:
            old = self._prior()
            if old is not None:
                old.destroy()
            onto = self.world.get_ontology(self.ontology_path.as_uri())
            onto.load(fileobj=io.BytesIO(triples), reload=True, format="ntriples")
            self._set_meta("ontology_sha256", sha)
            self._set_meta("ontology_sources", sources)
            self.world.save()
        except SemmemError:
            self._rollback()
            raise
        except sqlite3.Error as exc:
            self._rollback()
            raise diagnose_sqlite_error(exc, self.memory_path) from None
        except Exception as exc:  # owlready2 raises many kinds on a bad file
            self._rollback()
            raise OntologyError(
                f"ontology file {origin!r} could not be loaded: {exc}"
            ) from None
        # Python-side caches of owlready2 may hold the old classes: start afresh.
        self.world.close()
        self._open_world()
        self._version = sha
        self._sources_seen = state

    def _imports_recorded(self) -> list[Path] | None:
        """The files the loaded ontology file imports, as the memory recorded them (None:
        not recorded, by an older semmem)."""
        text = self._meta("ontology_sources")
        if text is None:
            return None
        try:
            names = json.loads(text)["imports"]
            return [self.ontology_path.parent / str(n) for n in names]
        except (ValueError, KeyError, TypeError):
            return None

    def _unchanged_digest(self, data: bytes) -> str | None:
        """The memory's digest of its prior when ``data`` and the imported files it recorded
        hash to it (the content it loaded); else None."""
        imports = self._imports_recorded()
        if imports is None:
            return None
        try:
            imported = [read_input(p, "ontology file", MAX_ONTOLOGY_BYTES) for p in imports]
        except SemmemError:
            return None  # gone or unreadable: parsed again, and refused with the reason
        sha = digest(b"".join([data, *imported]))
        return sha if sha == self._meta("ontology_sha256") else None

    def _source_state(self) -> tuple[tuple[int, int, int] | None, ...]:
        """The ontology file's and its recorded imports' identity, size and modification
        time (a few ``stat`` calls): what ``sync_prior`` compares."""
        paths = [self.ontology_path, *(self._imports_recorded() or [])]
        if len(paths) > 1:
            from semmem.reasoner.owl_files import CATALOG

            paths.append(self.ontology_path.parent / CATALOG)
        return tuple(file_state(p) for p in paths)

    def _prior(self) -> Any:
        return self.world.ontologies.get(BASE)

    def _meta(self, key: str) -> str | None:
        row = self.world.graph.db.execute(
            "SELECT value FROM semmem_meta WHERE key = ?", (key,)).fetchone()
        return None if row is None else str(row[0])

    def _set_meta(self, key: str, value: str) -> None:
        self.world.graph.db.execute(
            "INSERT OR REPLACE INTO semmem_meta (key, value) VALUES (?, ?)", (key, value))

    # ------------------------------------------------------------------ reads
    def prior_version(self) -> str:
        self._ensure_open()
        committed = self._meta("ontology_sha256")
        if committed is not None and committed != self._version:
            with self._process_lock():  # another process learned: take its prior
                self._refresh()
                self._version = self._meta("ontology_sha256") or self._version
        return self._version

    def classification(self, graph: Any, version: str) -> Classification:
        # the version is the SHA-256 of the ontology file (and its imports) the prior was
        # loaded from or saved to: a content key, checked at entry under the same key
        if version:
            from semmem.reasoner.classification import classify_cached

            return classify_cached(graph, version, server=self.hermit)
        return super().classification(graph, version)

    def remember_checked_prior(self, graph: Any, result: Classification) -> None:
        from semmem.reasoner.classification import store_classification

        super().remember_checked_prior(graph, result)
        version = self.prior_version()
        if version:  # the prior's content key: what HermiT entails of it, kept
            store_classification(version, result)

    def scene_version(self) -> object:
        # a revision of this cell's scene, replaced by every transaction that changes it (by
        # any process), so that it can also serve as the basis of a planned change
        self._ensure_open()
        return self._meta(self._revision_key) or "0"

    def select(self, query: str, params: Sequence[Param] = ()) -> list[Row]:
        self._ensure_open()
        prepared = self._prepared.get(query) or self._prepare(query)
        bound = []
        for p in params:
            if isinstance(p, IRI):
                entity = self.world[str(p)]
                if entity is None:
                    return []  # a resource the store does not hold matches nothing
                bound.append(entity)
            else:
                bound.append(p)
        with prints_logged("owlready2"):  # its warnings (a cyclic subclass) go to the log
            return [tuple(_value(v) for v in row) for row in prepared.execute(bound)]

    def _prepare(self, query: str) -> Any:
        """Prepare a query once per store.

        A term the store does not hold yet (one the ontology file lacks, such as recognition
        signatures in a file made before them, or the history's nodes before any is written)
        matches nothing; but owlready2 gives it a resource row while preparing, which is a
        write. So preparing is done under the process lock and that row committed at once
        (inside a transaction, the transaction commits it): processes that prepare at once do
        not race for the row, and no write stays open to lock the others out.
        """
        import_sparql_engine()  # its parse table from the cache
        db = self.world.graph.db
        with self._process_lock():
            was_open = db.in_transaction
            prepared = self.world.prepare_sparql(load_query(query),
                                                 error_on_undefined_entities=False)
            if db.in_transaction and not was_open:
                db.commit()
        self._prepared[query] = prepared
        return prepared

    # ------------------------------------------------------------------ writes
    @contextlib.contextmanager
    def _process_lock(self) -> Iterator[None]:
        if self._lock_depth:  # held already by this store (flock would wait on itself)
            self._lock_depth += 1
            try:
                yield
            finally:
                self._lock_depth -= 1
            return
        lock_path = self.memory_path.with_name(self.memory_path.name + ".lock")
        try:
            handle = open(lock_path, "a+")  # noqa: SIM115 - closed below
        except OSError as exc:
            if exc.errno not in (errno.EROFS, errno.EACCES, errno.EPERM):
                raise diagnose_os_error(exc, lock_path, "open the memory's lock file") from None
            # a read-only folder: nobody can write this memory (SQLite could not create its
            # journal), so reading it needs no lock; a write fails with ReadOnlyError
            self._lock_depth = 1
            try:
                yield
            finally:
                self._lock_depth = 0
            return
        with handle:
            _lock(handle, lock_path)
            self._lock_depth = 1
            try:
                yield
            finally:
                self._lock_depth = 0
                fcntl.flock(handle, fcntl.LOCK_UN)

    @contextlib.contextmanager
    def _transaction(self, *, durable: bool = False) -> Iterator[None]:
        """One write transaction under the process lock; ``durable``: its commit is synced
        to disk before it returns (learning and forgetting, whose ontology file is replaced
        with it), where a scene or history change is synced at the next checkpoint
        (``use_write_ahead_log``)."""
        with self._process_lock(), prints_logged("owlready2"):
            self._refresh()
            if durable:
                _synchronous(self.world.graph.db, "FULL")
            try:
                yield
                self.ontology.swap()  # before the commit: a file that cannot be replaced
                self.world.save()     # fails the step while it can still be rolled back
                self._writes += 1
            except BaseException as exc:
                self._rollback()
                self.ontology.restore()
                if isinstance(exc, sqlite3.Error):
                    raise diagnose_sqlite_error(exc, self.memory_path) from None
                if isinstance(exc, OSError):
                    raise diagnose_os_error(exc, self.memory_path, "write the memory") from None
                raise
            finally:
                if durable:
                    with contextlib.suppress(sqlite3.Error):
                        _synchronous(self.world.graph.db, SYNCHRONOUS)
            self.ontology.finish()

    def _rollback(self) -> None:
        self._writes += 1
        with contextlib.suppress(Exception):
            self.world.graph.db.rollback()
        with contextlib.suppress(Exception):
            self.world.close()
        self._closed = True
        with contextlib.suppress(SemmemError):  # else reopened at the next call
            self._open_world()

    def _bump_scene_revision(self, basis: object = None) -> tuple[str, str]:
        """Refuse a change planned on another revision of the scene; start a new revision.

        Returns:
            The revision before and the new one.
        """
        current = self._meta(self._revision_key) or "0"
        if basis is not None and basis != current:
            raise SceneConflictError(
                f"the scene of cell {self.cell!r} was changed by another process while this "
                "change was planned; nothing was written", hint="run it again: it is planned "
                "afresh")
        revision = str(int(current) + 1)
        self._set_meta(self._revision_key, revision)
        return current, revision

    def apply_scene_change(self, change: SceneChange) -> None:
        if change.is_empty():
            self._note_seen(change)
            return
        with self._transaction():
            before, after = self._bump_scene_revision(change.basis)
            snap = self._scene_cache
            held = snap.objects if snap is not None and snap.version == before else {}
            self._write_scene_change(change, held)
        self._commit_to_snapshot(change, before, after)

    def apply_with_history(self, change: SceneChange | None, history: HistoryChange) -> bool:
        if change is None or change.is_empty():
            return self.update_history(history)
        try:
            with self._transaction():
                before, after = self._bump_scene_revision(change.basis)
                snap = self._scene_cache
                held = snap.objects if snap is not None and snap.version == before else {}
                self._write_scene_change(change, held)
                if not self._write_history(history):
                    raise _HistoryGone
        except _HistoryGone:
            return False
        self._commit_to_snapshot(change, before, after)
        return True

    def _write_scene_change(self, change: SceneChange, held: Mapping[str, SceneObject]
                            ) -> None:
        """The writes of one scene change (inside its transaction); ``held``: the objects as
        the scene graph holds them now (empty when not known), so that an update writes only
        what differs."""
        if change.clear:
            self._clear_scene()
        else:
            self._check_unchanged(change)
        scene = self._scene_node()
        for name in change.remove:
            self._destroy(name)
        for obj in change.add:
            self._write_object(obj, scene, new=True)
        for obj in change.update:
            self._write_object(obj, scene, new=False, old=held.get(obj.name))
        for name, robot_class in change.robots.items():
            if self.world[scene_iri(self.cell, name)] is None:
                robot = self._entity(robot_class)(name, namespace=self.scene_onto)
                robot.inScene = scene
                robot.hasPose = self._pose(name, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0))
        for type_name, number in change.counters.items():
            counter = self.world[scene_iri(self.cell, f"Counter_{type_name}")]
            if counter is None:
                counter = self._entity("NameCounter")(
                    f"Counter_{type_name}", namespace=self.scene_onto)
                counter.inScene = scene
                counter.countsType = self._entity(type_name)
            counter.lastNumber = int(number)
        if change.last_referents is not None:
            scene.lastReferent = [
                e for e in (self.world[scene_iri(self.cell, n)] for n in change.last_referents)
                if e is not None
            ]

    def _check_unchanged(self, change: SceneChange) -> None:
        """Refuse a change whose names or counter numbers another process gave meanwhile."""
        taken = [o.name for o in change.add if self.world[scene_iri(self.cell, o.name)]]
        for type_name, number in change.counters.items():
            counter = self.world[scene_iri(self.cell, f"Counter_{type_name}")]
            if counter is not None and (counter.lastNumber or 0) >= number:
                taken.append(f"number {number} of {type_name}")
        if taken:
            raise SceneConflictError(
                f"the scene of cell {self.cell!r} was changed by another process while this "
                f"change was planned ({', '.join(taken)} taken); nothing was written",
                hint="run it again: it is planned afresh")

    def _scene_node(self) -> Any:
        node = self.world[self.scene_node]
        if node is None:
            node = self._entity("Scene")("Scene", namespace=self.scene_onto)
        return node

    def _clear_scene(self) -> None:
        self.scene_onto.destroy()
        self.scene_onto = self.world.get_ontology(scene_graph(self.cell) + "#")

    def _entity(self, local: str) -> Any:
        entity = self.world[BASE + local]
        if entity is None:
            raise OntologyError(f"the ontology has no term {local!r}")
        return entity

    def _destroy(self, name: str) -> None:
        for suffix in ("", "_pose", "_dims"):
            entity = self.world[scene_iri(self.cell, name + suffix)]
            if entity is not None:
                owlready2.destroy_entity(entity)

    def _pose(self, name: str, position: Sequence[float], orientation: Sequence[float]) -> Any:
        pose = self.world[scene_iri(self.cell, name + "_pose")]
        if pose is None:
            pose = self._entity("Pose")(name + "_pose", namespace=self.scene_onto)
        pose.x, pose.y, pose.z = (float(v) for v in position)
        pose.roll, pose.pitch, pose.yaw = (float(v) for v in orientation)
        return pose

    def _write_object(self, obj: SceneObject, scene: Any, *, new: bool,
                      old: SceneObject | None = None) -> None:
        """Write one individual; ``old``: what the scene graph holds of it now (from the
        snapshot of this revision), so that only what differs is written."""
        iri = scene_iri(self.cell, obj.name)
        ind = self.world[iri]
        cls = self._entity(obj.type)
        if new or ind is None:
            if ind is not None:
                raise MemoryFileError(f"scene individual {obj.name!r} exists already")
            ind = cls(obj.name, namespace=self.scene_onto)
            old = None
        elif cls not in ind.is_a:
            ind.is_a = [cls]
        if old is None:
            ind.inScene = scene
            ind.hasPose = self._pose(obj.name, obj.position, obj.orientation)
        elif (obj.position, obj.orientation) != (old.position, old.orientation):
            self._move_pose(obj, old)
        for prop, attr in (("hasColor", "color"), ("hasSize", "size"), ("hasShape", "shape")):
            value = getattr(obj, attr)
            if old is None or value != getattr(old, attr):
                setattr(ind, prop, self._entity(value) if value else None)
        if old is None or obj.dimensions != old.dimensions:
            self._write_dimensions(ind, obj)
        confidence = float(obj.confidence) if obj.confidence is not None else None
        if old is None or confidence != old.confidence:
            ind.confidence = confidence
        if old is None or obj.label != old.label:
            ind.detectorLabel = obj.label

    def _move_pose(self, obj: SceneObject, old: SceneObject) -> None:
        """Write the pose values that changed (the pose individual exists)."""
        pose = self.world[scene_iri(self.cell, obj.name + "_pose")]
        if pose is None:
            self.world[scene_iri(self.cell, obj.name)].hasPose = self._pose(
                obj.name, obj.position, obj.orientation)
            return
        for attr, value, before in zip(("x", "y", "z", "roll", "pitch", "yaw"),
                                       (*obj.position, *obj.orientation),
                                       (*old.position, *old.orientation), strict=True):
            if float(value) != before:
                setattr(pose, attr, float(value))

    def _write_dimensions(self, ind: Any, obj: SceneObject) -> None:
        if obj.dimensions is not None:
            dims = self.world[scene_iri(self.cell, obj.name + "_dims")]
            if dims is None:
                dims = self._entity("Dimensions")(obj.name + "_dims", namespace=self.scene_onto)
            dims.extentX, dims.extentY, dims.extentZ = (float(v) for v in obj.dimensions)
            ind.hasDimensions = dims
        else:
            old = self.world[scene_iri(self.cell, obj.name + "_dims")]
            if old is not None:
                owlready2.destroy_entity(old)

    def apply_learning(self, learning: Learning) -> None:
        with self._transaction(durable=True):
            prior = self._prior()
            learned = self._entity("learned")
            alt = self.world[SKOS_ALT]
            with _namespaces_kept(), prior:
                for c in learning.classes:
                    if self.world[BASE + c.name] is not None:
                        raise OntologyError(f"the ontology already has a term {c.name!r}")
                    new: Any = types.new_class(c.name, (self._entity(c.parent),))
                    new.label = [owlready2.locstr(c.label, "en")]
                    for word in c.synonyms:
                        alt[new].append(owlready2.locstr(word, "en"))
                    if c.note:
                        learned[new] = [c.note]
                for cls_name, word in learning.synonyms:
                    alt[self._entity(cls_name)].append(owlready2.locstr(word, "en"))
                for a in learning.actions:
                    if self.world[BASE + a.name] is not None:
                        raise OntologyError(f"the ontology already has a term {a.name!r}")
                    act = self._entity(a.action_class)(a.name, namespace=prior)
                    act.label = [owlready2.locstr(a.name.replace("_", " "), "en")]
                    act.actorType = [self._entity(a.actor_type)]
                    act.objectType = [self._entity(a.object_type)]
                    if a.destination_type:
                        act.destinationType = [self._entity(a.destination_type)]
                    act.skillName = a.skill
                    for key, value in a.parameters.items():
                        if isinstance(value, str):
                            setattr(act, key, value)
                        else:
                            self._set_double(prior, act, key, value)
                    if a.note:
                        learned[act] = [a.note]
                for sig in learning.signatures:
                    self._write_signature(sig, prior, learned)
            if learning.relinks:
                self._bump_scene_revision()
                self._scene_cache = None
            for relink in learning.relinks:
                ind = self.world[scene_iri(self.cell, relink.individual)]
                if ind is None:
                    raise MemoryFileError(f"no scene individual {relink.individual!r}")
                ind.is_a = [self._entity(relink.new_type)]
                for attr, value in relink.values.items():
                    prop = {"color": "hasColor", "size": "hasSize", "shape": "hasShape"}[attr]
                    setattr(ind, prop, self._entity(value))
            if learning.history is not None and not self._write_history(learning.history):
                raise SceneConflictError("the history changed while this was learned; "
                                         "nothing was learned", hint="ask again")
            if learning.touches_prior():
                self._save_prior_file(prior)

    def _write_signature(self, sig: Signature, prior: Any, learned: Any) -> None:
        """One recognition signature individual of the prior (``RecognitionSignature``)."""
        if self.world[BASE + sig.name] is not None:
            raise OntologyError(f"the ontology already has a term {sig.name!r}")
        node = self._entity("RecognitionSignature")(sig.name, namespace=prior)
        node.label = [owlready2.locstr(signature_label(sig), "en")]
        node.signatureOf = self._entity(sig.type)
        for prop, value in zip(("longSide", "shortSide", "seenHeight"), sig.features,
                               strict=True):
            self._set_double(prior, node, prop, value)
        if sig.color:
            node.seenColor = self._entity(sig.color)
        if sig.shape:
            node.seenShape = self._entity(sig.shape)
        node.signatureSource = sig.source
        if sig.view is not None:
            node.viewDescriptor = sig.view
        if sig.note:
            learned[node] = [sig.note]

    def _set_double(self, onto: Any, node: Any, prop: str, value: float) -> None:
        """``node prop value^^xsd:double`` (owlready2 writes a Python float as xsd:decimal,
        which the shapes' ``sh:datatype xsd:double`` refuse when the file is read again)."""
        onto._set_data_triple_spod(node.storid, self._entity(prop).storid, float(value),
                                   self.world._abbreviate(XSD_DOUBLE))

    def _save_prior_file(self, prior: Any) -> None:
        buffer = io.BytesIO()
        prior.save(file=buffer, format="rdfxml")
        data = _tidy_rdfxml(buffer.getvalue())
        if self.ontology_path.suffix.lower() in TURTLE_SUFFIXES:  # keep the file's syntax
            import rdflib

            graph = rdflib.Graph().parse(data=data, format="xml")
            graph.bind("", BASE)
            graph.bind("skos", "http://www.w3.org/2004/02/skos/core#")
            data = graph.serialize(format="turtle", encoding="utf-8")
        self.ontology.stage(data)  # renamed over the file by the transaction, before it commits
        self._set_meta("ontology_sha256", digest(data))
        self._set_meta("ontology_sources", _sources_record([], self.ontology_path.parent))
        self._version = digest(data)

    # ------------------------------------------------------------------ history
    def may_hold_instances(self, cls: str) -> bool:
        # owlready2's tables: no resource of that IRI, or no rdf:type triple naming it
        self._ensure_open()
        storid = self.world._abbreviate(cls, False)
        if storid is None:
            return False
        row = self.world.graph.db.execute("SELECT 1 FROM objs WHERE p = ? AND o = ? LIMIT 1",
                                          (owlready2.rdf_type, storid)).fetchone()
        return row is not None

    def history_token(self) -> object:
        # this store's own writes, and SQLite's count of other connections' commits
        self._ensure_open()
        return (self._generation, self._writes, self._data_version())

    def update_history(self, change: HistoryChange) -> bool:
        if change.is_empty():
            return True
        with self._transaction():
            return self._write_history(change)

    def history_graph(self) -> Any:
        import rdflib

        out = rdflib.Graph()
        onto = self.world.ontologies.get(HISTORY_GRAPH + "#")
        if onto is not None:
            buffer = io.BytesIO()
            onto.save(file=buffer, format="ntriples")
            out.parse(data=buffer.getvalue().decode("utf-8"), format="nt")
        return out

    def _write_history(self, change: HistoryChange) -> bool:
        """Apply a history change inside the open transaction; False (nothing written) when
        a subject it requires is gone."""
        onto = self.world.get_ontology(HISTORY_GRAPH)
        sid = self.world._abbreviate
        known = self._property_ids

        def pid(prop: str) -> int:  # properties are never destroyed: their numbers are kept
            number = known.get(prop)
            if number is None:
                number = known[prop] = sid(prop)
            return int(number)

        for node in change.require:
            if not onto._has_obj_triple_spo(sid(node), None, None):
                return False
        for node in change.drop:
            onto._del_obj_triple_spo(sid(node), None, None)
            onto._del_data_triple_spod(sid(node), None, None, None)
        for subject, prop, _ in change.replace:
            onto._del_obj_triple_spo(sid(subject), pid(prop), None)
            onto._del_data_triple_spod(sid(subject), pid(prop), None, None)
        subjects: dict[str, int] = {}
        for subject, prop, value in (*change.replace, *change.add):
            s_id = subjects.get(subject)
            if s_id is None:
                s_id = subjects[subject] = sid(subject)
            if isinstance(value, IRI):
                onto._add_obj_triple_spo(s_id, pid(prop), sid(value))
            else:
                literal, datatype = owlready2.base.to_literal(value)
                onto._add_data_triple_spod(s_id, pid(prop), literal, datatype)
        return True

    def apply_unlearning(self, unlearning: Unlearning) -> None:
        with self._transaction(durable=True):
            if not self._write_history(unlearning.history):
                raise SceneConflictError("another process changed the history while this was "
                                         "forgotten; nothing was forgotten", hint="try again")
            touched = self._restore_individuals(unlearning)
            for cell in sorted(touched):
                key = f"scene_revision:{cell}"
                self._set_meta(key, str(int(self._meta(key) or "0") + 1))
            prior = self._prior()
            alt = self.world[SKOS_ALT]
            with prior:
                for cls_name, word in unlearning.synonyms:
                    cls = self.world[BASE + cls_name]
                    if cls is not None:
                        alt[cls] = [w for w in alt[cls] if str(w) != word]
                for name in (*unlearning.signatures, *unlearning.actions, *unlearning.classes):
                    entity = self.world[BASE + name]
                    if entity is not None:
                        owlready2.destroy_entity(entity)
            if unlearning.touches_prior():
                self._save_prior_file(prior)
        if touched:
            self._scene_cache = None  # individuals changed behind the snapshot: read it afresh

    def _restore_individuals(self, unlearning: Unlearning) -> set[str]:
        """Put re-linked individuals back; make those of removed classes unknown objects.

        Returns:
            The cells whose scene graphs changed.
        """
        touched = set()
        for r in unlearning.restores:
            ind = self.world[scene_iri(r.cell, r.individual)]
            if ind is None:
                continue  # gone from the scene since: nothing to put back
            ind.is_a = [self._entity(r.type)]
            for attr, value in r.values.items():
                prop = {"color": "hasColor", "size": "hasSize", "shape": "hasShape"}[attr]
                setattr(ind, prop, self._entity(value) if value else None)
            touched.add(r.cell)
        unknown = self._entity("NewObject")
        for name in unlearning.retype:
            cls = self.world[BASE + name]
            if cls is None:
                continue
            for ind in list(cls.instances()):
                iri = str(ind.iri)
                if not iri.startswith(SCENE_ROOT):
                    continue
                ind.is_a = [unknown]
                touched.add(iri[len(SCENE_ROOT):].split("#", 1)[0])
        return touched

    # ------------------------------------------------------------------ export
    def export(self, graph: str) -> Any:
        import rdflib

        self._ensure_open()
        out = rdflib.Graph()
        out.bind("semmem", BASE)
        out.bind("skos", "http://www.w3.org/2004/02/skos/core#")
        sources = {"prior": [self._prior()], "scene": [self.scene_onto],
                   "all": [self._prior(), self.scene_onto]}[graph]
        for onto in sources:
            buffer = io.BytesIO()
            onto.save(file=buffer, format="ntriples")
            text = buffer.getvalue().decode("utf-8")
            if onto is self.scene_onto:
                text = _scene_doubles(text)
            out.parse(data=text, format="nt")
        return out

    def close(self) -> None:
        with contextlib.suppress(Exception):
            self.world.close()
        super().close()


class _HistoryGone(Exception):
    """A history change's required subject is gone: its transaction is rolled back."""


def _sources_record(imported: Sequence[Path], folder: Path) -> str:
    """What the memory records of the files an ontology file imports (JSON: their names,
    relative to the ontology's folder, where imports must lie)."""
    return json.dumps({"imports": [str(p.relative_to(folder.resolve())) for p in imported]})


_DECIMAL = "^^<http://www.w3.org/2001/XMLSchema#decimal>"
_DOUBLE = "^^<http://www.w3.org/2001/XMLSchema#double>"


def _scene_doubles(ntriples: str) -> str:
    """The scene graph's numbers as the ontology types them. owlready2 writes a Python float
    as ``xsd:decimal``; every number the scene graph holds (pose, extents, confidence) has
    the range ``xsd:double``, whose value space OWL 2 keeps apart from decimal's, and the
    remote store writes doubles. A decimal's lexical form is a double's too."""
    return ntriples.replace(_DECIMAL, _DOUBLE)


def _value(v: Any) -> Any:
    if v is None or isinstance(v, bool | int | float):
        return v
    iri = getattr(v, "iri", None)
    if iri is not None:
        return IRI(iri)
    return str(v)


def _tidy_rdfxml(data: bytes) -> bytes:
    """owlready2 names the SKOS namespace ``core``; Protégé users expect ``skos``."""
    text = data.decode("utf-8")
    text = text.replace("xmlns:core=", "xmlns:skos=").replace("<core:", "<skos:")
    return text.replace("</core:", "</skos:").encode("utf-8")


@contextlib.contextmanager
def _namespaces_kept() -> Iterator[None]:
    """Undo what a failed ``with onto:`` leaves in owlready2's stack of current namespaces
    (its ``__enter__`` writes to the database: on a full disk it fails after pushing, and
    every later ontology of the process would be refused)."""
    stack = owlready2.namespace.CURRENT_NAMESPACES
    depth = len(stack.get() or [])
    try:
        yield
    finally:
        current = stack.get()
        if current is not None and len(current) > depth:
            del current[depth:]


def _lock(handle: Any, lock_path: Path) -> None:
    """Take the memory's process lock, waiting at most ``LOCK_WAIT_S`` for another process.

    Raises:
        BusyError: another process held it all that time.
    """
    deadline = time.monotonic() + LOCK_WAIT_S
    while True:
        try:
            fcntl.flock(handle, fcntl.LOCK_EX | fcntl.LOCK_NB)
            return
        except BlockingIOError:
            if time.monotonic() > deadline:
                raise BusyError(f"the memory is busy: another process has held its lock "
                                f"({str(lock_path)!r}) for more than {LOCK_WAIT_S:g} s",
                                hint="wait for the other semmem command to end (or stop it) "
                                     "and run it again; nothing was changed") from None
            time.sleep(0.02)


def use_write_ahead_log(db: sqlite3.Connection) -> None:
    """Put a memory's connection in SQLite's write-ahead-log mode, commits synced at
    checkpoints (``synchronous = NORMAL``).

    A commit then costs about 10 µs instead of the 0.8 ms of a rollback journal synced at
    every commit (measured here), which an instruction pays twice (its history episode, the
    scene's last referents). A committed transaction survives a crash of the process; a power
    loss may undo the last scene and history changes before the next checkpoint, but never
    leaves the file corrupt. Learning and forgetting are synced at their commit
    (``EmbeddedStore._transaction(durable=True)``). The mode is kept in the file; the WAL and
    its index (``-wal``, ``-shm``) lie beside it while it is open.
    """
    if db.in_transaction:
        db.commit()  # owlready2's own rows of a new or reopened World
    mode = db.execute("PRAGMA journal_mode").fetchone()[0]
    if str(mode).lower() != "wal":
        db.execute("PRAGMA journal_mode = WAL")  # stays "delete" while another process reads
    _synchronous(db, SYNCHRONOUS)


def _synchronous(db: sqlite3.Connection, level: str) -> None:
    """Set when commits are synced; only between transactions (SQLite refuses it inside
    one), so a transaction opened implicitly by a read is ended first (it wrote nothing)."""
    if db.in_transaction:
        db.commit()
    db.execute(f"PRAGMA synchronous = {level}")


def _new_memory(path: Path) -> None:
    """Make an empty memory in ``path`` (owlready2's tables and semmem's, and the format)."""
    world = owlready2.World(filename=str(path), exclusive=False)
    try:
        db = world.graph.db
        db.execute(_META_DDL)
        db.execute("INSERT OR REPLACE INTO semmem_meta (key, value) VALUES (?, ?)",
                   ("format_version", FORMAT_VERSION))
        db.commit()
    finally:
        world.close()
    # owlready2 makes 32 KiB pages; a memory's transactions are small (an instruction's
    # history episode: about 20 triples), and each writes every page it touches to the WAL
    con = sqlite3.connect(str(path), isolation_level=None)
    try:
        con.execute(f"PRAGMA page_size = {PAGE_SIZE}")
        con.execute("VACUUM")  # rebuilt with that page size (the file is still empty)
        use_write_ahead_log(con)
    finally:
        con.close()
