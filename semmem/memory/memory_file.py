"""The memory file of the embedded store: what it is, and how a new one comes to be.

A file given as a memory is checked before owlready2 touches it (``inspect_memory_file``):
absent or empty (a new memory), a semmem memory, a memory whose creation failed half-way (an
empty owlready2 database without semmem's table, as an older semmem left on a full disk: it
holds nothing, and is made anew), or something else: not an SQLite database, an SQLite
database of another program, a corrupt one. Each failure is diagnosed
(``semmem.errors.diagnose_sqlite_error``): only a damaged database is called corrupt.

A new memory is built in a temporary file beside its place and renamed there only once it is
whole (``create_memory_file``), so that a full disk or a crash never leaves half a memory
under the memory's name.
"""

from __future__ import annotations

import contextlib
import logging
import os
import sqlite3
import stat
import tempfile
from collections.abc import Callable
from enum import StrEnum
from pathlib import Path

from semmem.errors import MemoryFileError, diagnose_os_error, diagnose_sqlite_error

log = logging.getLogger("semmem")

SQLITE_MAGIC = b"SQLite format 3\x00"
META_TABLE = "semmem_meta"
_OWLREADY_TABLES = {"store", "objs", "datas", "ontologies", "ontology_alias", "resources",
                    "last_numbered_iri", "prop_fts", "sqlite_stat1"}


class MemoryFileState(StrEnum):
    """What a memory file is, before it is opened."""

    NEW = "new"  # absent or empty: to be created
    FAILED_CREATION = "failed_creation"  # half-created, holds nothing: to be created anew
    MEMORY = "memory"  # a semmem memory


def check_memory_place(path: Path, ontology: Path) -> None:
    """Refuse a memory that is no file, or would be made among devices, before anything (its
    folder, its lock) is made for it: a memory, its lock and its ontology file are only ever
    made beside a regular memory file, never in ``/dev`` (``semmem.outputs.places``).

    Raises:
        MemoryFileError: the memory is a folder, a device, a FIFO, a socket, or would be made
            in ``/dev``.
        OntologyError: its ontology file is (a folder …).
    """
    from semmem.errors import BadInputError, OntologyError
    from semmem.outputs.places import refuse_among_devices

    for file, what in ((path, "memory file"), (ontology, "ontology file")):
        try:
            info = os.stat(file)
        except FileNotFoundError:
            try:
                refuse_among_devices(file, what)
            except BadInputError as exc:
                raise MemoryFileError(exc.message, hint="give a --memory PATH (and "
                                      "--ontology FILE) in an ordinary folder") from None
            continue
        except OSError as exc:
            raise diagnose_os_error(exc, file, f"read the {what}") from None
        if not stat.S_ISREG(info.st_mode):
            kind = ("a folder" if stat.S_ISDIR(info.st_mode)
                    else "a device, a FIFO or a socket")
            error = MemoryFileError if file == path else OntologyError
            raise error(f"{what} {str(file)!r} is not a file: it is {kind}",
                        hint="give a --memory PATH (and --ontology FILE) of a file; a new "
                             "one is made")


def inspect_memory_file(path: Path) -> MemoryFileState:
    """Say what ``path`` is, refusing what is not (and cannot become) a semmem memory.

    Raises:
        MemoryFileError: not an SQLite database, or an SQLite database of another program.
        CorruptMemoryError: an SQLite database that is damaged.
        FileSystemError: it cannot be read (a folder, permissions, I/O), diagnosed.
    """
    try:
        if not path.exists() or (path.is_file() and path.stat().st_size == 0):
            return MemoryFileState.NEW
        if not path.is_file():
            raise MemoryFileError(f"memory file {str(path)!r} is not a file (a folder or a "
                                  "device)", hint="give a --memory PATH of a file")
        with open(path, "rb") as handle:
            magic = handle.read(len(SQLITE_MAGIC))
    except OSError as exc:
        raise diagnose_os_error(exc, path, "read the memory file") from None
    if magic != SQLITE_MAGIC:
        raise MemoryFileError(
            f"memory file {str(path)!r} is not a semmem memory (not an SQLite database)",
            hint="give another --memory PATH, or move the file away to start a new memory",
        )
    tables, holds_data = _tables(path)
    if META_TABLE in tables:
        return MemoryFileState.MEMORY
    if tables <= _OWLREADY_TABLES and not holds_data:
        log.warning("memory file %s holds an empty database without semmem's table (a memory "
                    "whose creation failed, e.g. on a full disk): it is made anew", path)
        return MemoryFileState.FAILED_CREATION
    raise MemoryFileError(
        f"memory file {str(path)!r} is an SQLite database of another program "
        f"(it has no {META_TABLE} table)", hint="give another --memory PATH")


def _tables(path: Path) -> tuple[set[str], bool]:
    """The tables of the database, and whether it holds any triple."""
    uri = f"{path.as_uri()}?mode=rw"
    try:
        # read-write: after a crash SQLite rolls the hot journal back on this first read
        con = sqlite3.connect(uri, uri=True)
        try:
            tables = {r[0] for r in con.execute("SELECT name FROM sqlite_master "
                                                "WHERE type = 'table'")}
            holds = False
            for table in ("objs", "datas"):
                if table in tables:
                    holds = holds or con.execute(
                        f"SELECT EXISTS (SELECT 1 FROM {table})").fetchone()[0] == 1
        finally:
            con.close()
    except sqlite3.Error as exc:
        raise diagnose_sqlite_error(exc, path) from None
    return tables, holds


def create_memory_file(path: Path, build: Callable[[Path], None]) -> None:
    """Create the memory ``path`` whole, or not at all.

    Args:
        path: where the memory is to be.
        build: makes a complete memory in the file it is given (a temporary file beside
            ``path``) and closes it.

    Raises:
        NoSpaceError, ReadOnlyError, FileSystemError: the folder cannot hold it (diagnosed);
            nothing is left behind.
    """
    try:
        fd, name = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".creating", dir=path.parent)
        os.close(fd)
    except OSError as exc:
        raise diagnose_os_error(exc, path, "create the memory file") from None
    temp = Path(name)
    try:
        build(temp)
        _fsync(temp)
        # a write-ahead log (and its index) left beside a memory file that is gone would be
        # read as the new memory's: it belongs to no memory now
        for stale in (path.with_name(path.name + "-wal"), path.with_name(path.name + "-shm")):
            with contextlib.suppress(FileNotFoundError):
                stale.unlink()
        os.replace(temp, path)
        _fsync(path.parent)
    except sqlite3.Error as exc:
        raise diagnose_sqlite_error(exc, path) from None
    except OSError as exc:
        raise diagnose_os_error(exc, path, "create the memory file") from None
    finally:
        for leftover in (temp, *(temp.with_name(temp.name + suffix)
                                 for suffix in ("-journal", "-wal", "-shm"))):
            with contextlib.suppress(OSError):
                leftover.unlink()
    log.debug("created the memory %s", path)


def _fsync(path: Path) -> None:
    fd = os.open(path, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)
