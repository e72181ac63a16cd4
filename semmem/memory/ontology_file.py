"""The memory's ontology file, replaced together with the SQLite transaction of a learning
step: both from before the step or both from after it, never one of each.

The order, inside the SQLite transaction (under the memory's process lock):

1. ``stage``: the new file is written beside the old one, ``<file>.pending`` (write, fsync,
   rename), and its digest recorded in the (uncommitted) transaction;
2. ``swap``: the old file is kept as ``<file>.previous`` (a hard link, else a copy), and the
   new one renamed over it. A file that cannot be replaced (read-only, immutable, a full
   disk) fails here, before anything is committed: the transaction is rolled back and the
   step reported as not learned;
3. the transaction commits; if that fails, ``restore`` puts the old file back;
4. ``finish`` removes ``<file>.previous``.

``recover`` (at every opening, under the lock) completes what a killed process left: with a
``.previous`` beside the file, the committed digest says whether the step committed (keep the
new file) or not (put the previous one back); a ``.pending`` alone was never renamed, so it
never committed (an older semmem renamed it after committing: then its digest is the
committed one and it is rolled forward). Failures of the file system are diagnosed
(``semmem.errors.diagnose_os_error``).
"""

from __future__ import annotations

import contextlib
import hashlib
import logging
import os
from pathlib import Path

from semmem.errors import BadInputError, FileSystemError, OntologyError, diagnose_os_error
from semmem.inputs.limits import MAX_ONTOLOGY_BYTES
from semmem.inputs.reading import read_input
from semmem.memory.files import atomic_write_bytes

log = logging.getLogger("semmem")

NOT_LEARNED = "nothing was learned: memory and ontology file are as they were"


def digest(data: bytes) -> str:
    """The digest that the memory records of its ontology file."""
    return hashlib.sha256(data).hexdigest()


class OntologyFile:
    """One memory's ontology file and its companions ``.pending`` and ``.previous``."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.pending = path.with_name(path.name + ".pending")
        self.previous = path.with_name(path.name + ".previous")
        self.staged = False

    # ------------------------------------------------------------------ reading
    def exists(self) -> bool:
        return self.path.exists() or self.path.is_symlink()

    def read(self) -> bytes:
        """The file's bytes (at most ``MAX_ONTOLOGY_BYTES``).

        Raises:
            OntologyError: it cannot be read (missing, a folder, too large, a FIFO …).
            FileSystemError: permissions or I/O, diagnosed.
        """
        try:
            return read_input(self.path, "ontology file", MAX_ONTOLOGY_BYTES)
        except FileSystemError:
            raise
        except BadInputError as exc:
            raise OntologyError(exc.message, hint=exc.hint) from None

    def create(self, data: bytes) -> None:
        """Write the file afresh (a new memory's copy of the packaged ontology)."""
        try:
            atomic_write_bytes(self.path, data)
        except OSError as exc:
            raise diagnose_os_error(exc, self.path, "create the ontology file") from None

    # ------------------------------------------------------------------ a learning step
    def stage(self, data: bytes) -> None:
        """Step 1: write the new file as ``.pending``."""
        try:
            atomic_write_bytes(self.pending, data)
        except OSError as exc:
            raise self._failed(exc, "write the new ontology file") from None
        self.staged = True

    def swap(self) -> None:
        """Step 2: keep the old file as ``.previous`` and rename the new one over it."""
        if not self.staged:
            return
        try:
            self._keep_previous()
            os.replace(self.pending, self.path)
        except OSError as exc:
            with contextlib.suppress(OSError):
                self.previous.unlink()
            raise self._failed(exc, "replace the ontology file") from None

    def _keep_previous(self) -> None:
        with contextlib.suppress(FileNotFoundError):
            self.previous.unlink()
        try:
            os.link(self.path, self.previous)
        except FileNotFoundError:
            return  # no old file: nothing to put back
        except OSError:  # a file system without hard links, or an immutable file
            atomic_write_bytes(self.previous, self.path.read_bytes())

    def restore(self) -> None:
        """After a failed commit: put the old file back (or leave ``.previous`` for
        ``recover`` when even that fails)."""
        if not self.staged:
            return
        self.staged = False
        try:
            if self.previous.exists():
                os.replace(self.previous, self.path)
            _fsync_dir(self.path.parent)
        except OSError as exc:
            log.warning("could not put the ontology file %s back (%s); the next command "
                        "does", self.path, exc)
        with contextlib.suppress(OSError):
            self.pending.unlink()

    def finish(self) -> None:
        """Step 4, after the commit: the step is done."""
        if not self.staged:
            return
        self.staged = False
        with contextlib.suppress(OSError):
            self.previous.unlink()
        with contextlib.suppress(OSError):
            _fsync_dir(self.path.parent)

    def _failed(self, exc: OSError, doing: str) -> Exception:
        self.staged = False
        with contextlib.suppress(OSError):
            self.pending.unlink()
        error = diagnose_os_error(exc, self.path, doing)
        error.hint = f"{error.hint}; {NOT_LEARNED}" if error.hint else NOT_LEARNED
        return error

    # ------------------------------------------------------------------ recovery
    def recover(self, committed: str | None) -> None:
        """Complete or undo a step whose process died (see the module's docstring).

        Args:
            committed: the digest of the ontology file that the memory committed.

        Raises:
            FileSystemError: the file cannot be put right (a read-only file system …).
        """
        try:
            if self.previous.exists():
                self._recover_swap(committed)
            if self.pending.exists():
                if digest(self.pending.read_bytes()) == committed:
                    os.replace(self.pending, self.path)  # committed by an older semmem
                    _fsync_dir(self.path.parent)
                else:
                    self.pending.unlink()  # never committed: the old file stands
        except OSError as exc:
            error = diagnose_os_error(exc, self.path, "complete the learning step that an "
                                      "interrupted semmem left")
            error.hint = (f"{error.hint}; then run the command again" if error.hint
                          else "run the command again once it can be written")
            raise error from None

    def _recover_swap(self, committed: str | None) -> None:
        current = digest(self.path.read_bytes()) if self.path.exists() else None
        if current == committed or committed is None:
            self.previous.unlink()  # the step committed: the new file stands
        elif digest(self.previous.read_bytes()) == committed:
            os.replace(self.previous, self.path)  # it did not: the old file comes back
            log.warning("a learning step was interrupted before it was committed; the "
                        "ontology file %s is as before it", self.path)
        else:  # the file was edited since (Protégé): it is read as edited
            self.previous.unlink()
        _fsync_dir(self.path.parent)


def _fsync_dir(folder: Path) -> None:
    fd = os.open(folder, os.O_RDONLY)
    try:
        os.fsync(fd)
    finally:
        os.close(fd)
