"""The files no output may replace: a memory's own.

A memory is its SQLite file and the files SQLite and semmem keep beside it: the write-ahead log
(``-wal``) and its index (``-shm``), a rollback journal (``-journal``), the process lock
(``.lock``) and the simulated cells' state (``.<cell>.simstate``); and its ontology file (the
memory file with the suffix ``.owl`` unless ``--ontology`` names another) with that file's
``.pending`` and ``.previous`` of a learning step. Replacing any of them loses the memory or
breaks it for every other process (a renamed lock file locks nothing).

``protected_role`` says which of them a path is, by three means, so that no path that names
one gets through: the memory files a command was given (compared by their real path and by
their inode, so a symbolic link, ``./`` or a hard link is seen through); by content, an SQLite
database (an export never needs to replace one); and by name, a companion of an SQLite
database beside it (``m.sqlite3-wal``, ``m.sqlite3.lock``, ``m.owl`` beside ``m.sqlite3``).
"""

from __future__ import annotations

import contextlib
import glob
import os
from collections.abc import Iterable, Iterator, Sequence
from dataclasses import dataclass
from pathlib import Path

SQLITE_MAGIC = b"SQLite format 3\x00"
MEMORY_COMPANIONS = (("-wal", "write-ahead log"), ("-shm", "write-ahead log index"),
                     ("-journal", "journal"), (".lock", "lock"))
ONTOLOGY_COMPANIONS = ((".pending", "new ontology file of a learning step"),
                       (".previous", "previous ontology file of a learning step"))
SIM_STATE_SUFFIX = ".simstate"


@dataclass(frozen=True)
class MemoryFiles:
    """A memory's file and its ontology file (either may be None: not known)."""

    memory: Path | None = None
    ontology: Path | None = None

    def named(self) -> Iterator[tuple[Path, str]]:
        """Each protected file (whether it exists or not) with what it is."""
        if self.memory is not None:
            memory = _real(self.memory)
            yield memory, f"the memory file {str(memory)!r}"
            for suffix, what in MEMORY_COMPANIONS:
                yield memory.with_name(memory.name + suffix), \
                    f"the {what} of the memory {str(memory)!r}"
            for state in sorted(glob.glob(glob.escape(str(memory)) + ".*" + SIM_STATE_SUFFIX)):
                yield Path(state), f"the simulated cell's state of the memory {str(memory)!r}"
            ontology: Path | None = self.ontology or memory.with_suffix(".owl")
        else:
            ontology = self.ontology
        if ontology is not None:
            ontology = _real(ontology)
            yield ontology, f"the ontology file {str(ontology)!r} of the memory"
            for suffix, what in ONTOLOGY_COMPANIONS:
                yield ontology.with_name(ontology.name + suffix), \
                    f"the {what} ({str(ontology)!r})"


def default_memory_files() -> list[MemoryFiles]:
    """The memory a command uses without options, and those ``SEMMEM_MEMORY`` and
    ``SEMMEM_ONTOLOGY`` name: protected by every output, whatever the command."""
    from semmem.memory.files import default_memory_path

    env_memory = os.environ.get("SEMMEM_MEMORY")
    env_ontology = os.environ.get("SEMMEM_ONTOLOGY")
    out = [MemoryFiles(default_memory_path(), Path(env_ontology) if env_ontology else None)]
    if env_memory:
        out.append(MemoryFiles(Path(env_memory).expanduser(),
                               Path(env_ontology) if env_ontology else None))
    return out


def protected_role(path: str | Path, keep: Sequence[MemoryFiles] = ()) -> str | None:
    """What memory file ``path`` is (``"the lock of the memory '/x/m.sqlite3'"``), or None
    when it is none: of the memories ``keep`` names, or, by content and name, of any."""
    real = _real(Path(path))
    identity = _identity(real)
    for files in keep:
        for protected, what in files.named():
            if real == protected or (identity is not None and identity == _identity(protected)):
                return what
    if _is_sqlite(real):
        return (f"an SQLite database ({str(real)!r}: a semmem memory, or another program's "
                "data)")
    return _companion_role(real)


def _companion_role(real: Path) -> str | None:
    name = real.name
    for suffix, what in MEMORY_COMPANIONS:
        if name.endswith(suffix) and len(name) > len(suffix):
            base = real.with_name(name[:-len(suffix)])
            if _is_sqlite(base):
                return f"the {what} of the memory {str(base)!r}"
    if name.endswith(SIM_STATE_SUFFIX):
        for base in _prefixes(real, name[:-len(SIM_STATE_SUFFIX)]):
            if _is_sqlite(base):
                return f"the simulated cell's state of the memory {str(base)!r}"
    for suffix, what in ONTOLOGY_COMPANIONS:
        if name.endswith(suffix) and len(name) > len(suffix):
            base = real.with_name(name[:-len(suffix)])
            memory = _memory_beside(base)
            if memory is not None:
                return f"the {what} of the memory {str(memory)!r}"
    memory = _memory_beside(real)
    if memory is not None:
        return f"the ontology file of the memory {str(memory)!r}"
    return None


def _memory_beside(ontology: Path) -> Path | None:
    """The memory whose default ontology file ``ontology`` is (``m.owl`` beside
    ``m.sqlite3``), or None."""
    if ontology.suffix.lower() != ".owl":
        return None
    pattern = glob.escape(str(ontology.with_suffix(""))) + ".*"
    for candidate in sorted(glob.glob(pattern))[:50]:
        path = Path(candidate)
        if path != ontology and path.with_suffix(".owl") == ontology and _is_sqlite(path):
            return path
    return None


def _prefixes(real: Path, stem: str) -> Iterable[Path]:
    """``m.sqlite3`` for ``m.sqlite3.default`` (a cell's state file without its suffix)."""
    head, _, _cell = stem.rpartition(".")
    if head:
        yield real.with_name(head)


def _is_sqlite(path: Path) -> bool:
    try:
        if not os.path.isfile(path):  # never opened: a FIFO would wait for a writer
            return False
        with open(path, "rb") as handle:
            return handle.read(len(SQLITE_MAGIC)) == SQLITE_MAGIC
    except OSError:
        return False


def _identity(path: Path) -> tuple[int, int] | None:
    with contextlib.suppress(OSError):
        info = os.stat(path)
        return info.st_dev, info.st_ino
    return None


def _real(path: Path) -> Path:
    return Path(os.path.realpath(os.path.expanduser(path)))
