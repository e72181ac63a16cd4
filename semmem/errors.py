"""The one error hierarchy of semmem.

Every error says what was expected and what came instead, and suggests a near miss where
one exists. ``exit_code`` is what the command line exits with (docs/interfaces.md: 2 for bad
usage or bad input, 1 for a valid run that did not succeed).

Failures of the file system, the disk and SQLite are diagnosed here, once
(``diagnose_os_error``, ``diagnose_sqlite_error``): a read-only file or folder, a full disk,
missing permissions, a memory busy in another process and a memory that really is corrupt
each get their own class and advice. Only ``CorruptMemoryError`` says to move a memory away.
"""

from __future__ import annotations

import difflib
import errno
import os
import sqlite3
from collections.abc import Iterable
from pathlib import Path
from typing import Any


class SemmemError(Exception):
    """Base class of every error semmem raises on purpose."""

    exit_code = 1

    def __init__(self, message: str, *, hint: str | None = None) -> None:
        super().__init__(message)
        self.message = message
        self.hint = hint

    def __str__(self) -> str:
        if self.hint:
            return f"{self.message}\n  hint: {self.hint}"
        return self.message


class BadInputError(SemmemError):
    """Input that cannot be used as given (exit status 2)."""

    exit_code = 2


class SceneFileError(BadInputError):
    """A scene file that cannot be read or parsed."""


class ValidationError(BadInputError):
    """Data that fails the SHACL shapes; ``problems`` lists each violation in plain words."""

    def __init__(self, message: str, problems: list[str], *, hint: str | None = None) -> None:
        super().__init__(message, hint=hint)
        self.problems = problems

    def __str__(self) -> str:
        lines = [self.message, *(f"  - {p}" for p in self.problems)]
        if self.hint:
            lines.append(f"  hint: {self.hint}")
        return "\n".join(lines)


class UnknownTermError(BadInputError):
    """A name that the ontology does not define (a type, colour, size, shape, action)."""


class InstructionError(BadInputError):
    """An instruction that cannot be processed at all (empty, too long, not text)."""


class LimitError(BadInputError):
    """Input beyond one of semmem's limits (a size, a depth, the length of a number or a
    text, entity expansion); the message names the limit (docs/formats.md, "Limits")."""


class MemoryFileError(BadInputError):
    """A memory file that is not a semmem memory, of another format or of another program."""


class CorruptMemoryError(MemoryFileError):
    """A memory file whose SQLite database is damaged (and only then: a full disk, a
    read-only file or a lock held by another process is none)."""


class OntologyError(BadInputError):
    """An ontology file that does not parse, is inconsistent or names unregistered skills."""


class StoreError(SemmemError):
    """A knowledge store that cannot be reached or refuses a request."""

    exit_code = 2


class OutcomeUnknownError(StoreError):
    """A change was sent to the SPARQL server and no answer came (the connection broke or
    timed out): it may or may not have been applied. The store checks on its next call which
    it was, and says so."""


class SceneConflictError(StoreError):
    """A scene change planned on a scene graph that another process changed meanwhile (a name
    or counter number it gives was taken); nothing was written, and it may be planned again."""


class FileSystemError(SemmemError):
    """A file or folder that cannot be used as it is (its place, not its content): the base
    of the diagnosed failures below."""

    exit_code = 2


class ReadOnlyError(FileSystemError):
    """A write to a read-only file, folder or file system."""


class NoSpaceError(FileSystemError):
    """The disk (or the user's quota) is full."""


class AccessDeniedError(FileSystemError):
    """The permissions do not allow reading or writing a file or folder."""


class BusyError(FileSystemError):
    """Another process holds the memory (a lock that was not released in time)."""


class MissingDependencyError(SemmemError):
    """An optional heavy dependency is not installed; the message names the extra."""

    exit_code = 2

    def __init__(self, package: str, extra: str) -> None:
        super().__init__(
            f"this feature needs the package '{package}', which is not installed",
            hint=f"install it with: pip install 'semmem[{extra}]' (in a checkout: "
                 f"pip install -e '.[{extra}]')",
        )
        self.package, self.extra = package, extra


class MissingProgramError(SemmemError):
    """A program that semmem runs (Graphviz's ``dot``) is not installed; the message names the
    system package."""

    exit_code = 2

    def __init__(self, program: str, package: str, feature: str) -> None:
        super().__init__(
            f"{feature} needs the program '{program}', which is not installed",
            hint=f"install the system package '{package}' (Debian/Ubuntu: sudo apt-get install "
                 f"{package}; scripts/setup.sh does it when run as root)",
        )
        self.program, self.package = program, package


class InstallationError(SemmemError):
    """semmem's own files (ontology, shapes, queries, weights) are missing: a broken install."""

    exit_code = 2


class SimulationError(SemmemError):
    """The simulated cell cannot be built or stepped."""


class SkillError(SemmemError):
    """A skill that is not registered or cannot run with the parameters given."""


class ServiceError(SemmemError):
    """An error that a semmem service (``semmem serve``) reported for a request: the
    service's error class, message, hint and exit status, as the command would have given
    them on the memory itself."""

    def __init__(self, name: str, message: str, *, hint: str | None = None,
                 exit_code: int = 2, problems: list[str] | None = None) -> None:
        super().__init__(message, hint=hint)
        self.name = name
        self.exit_code = exit_code
        self.problems = list(problems or [])


class ServiceUnreachableError(SemmemError):
    """No semmem service answers at the URL given (``--server``, ``SEMMEM_SERVER``)."""

    exit_code = 2


def error_json(exc: BaseException, exit_code: int) -> dict[str, Any]:
    """An error as the JSON object that ``--json`` commands print and the service answers:
    ``{"status": "error", "error": CLASS, "message": …, "hint": …, "exit_code": N}`` (and
    ``problems`` for SHACL violations); a service's error keeps the service's class name."""
    out: dict[str, Any] = {"status": "error",
                           "error": getattr(exc, "name", None) or type(exc).__name__,
                           "message": getattr(exc, "message", None) or str(exc),
                           "hint": getattr(exc, "hint", None), "exit_code": exit_code}
    problems = getattr(exc, "problems", None)
    if problems:
        out["problems"] = list(problems)
    return out


def did_you_mean(word: str, choices: Iterable[str]) -> str | None:
    """Return a hint naming the closest of ``choices`` to ``word``, or None.

    Args:
        word: what the user wrote.
        choices: the valid terms.

    Returns:
        ``"did you mean 'green'?"`` or None when nothing is close.
    """
    close = difflib.get_close_matches(word.lower(), sorted(set(choices)), n=1, cutoff=0.6)
    return f"did you mean '{close[0]}'?" if close else None


_READ_ONLY_HINT = ("make it writable (chmod u+w, or remount the file system read-write), or "
                   "give a --memory PATH in a writable folder; nothing was changed")


def diagnose_os_error(exc: OSError, path: str | Path, doing: str) -> SemmemError:
    """The semmem error for an ``OSError`` raised while ``doing`` something with ``path``.

    Args:
        exc: what the operating system said.
        path: the file or folder concerned.
        doing: what was being done, as words after "cannot": ``"write the export"``.

    Returns:
        A ``NoSpaceError``, ``ReadOnlyError``, ``AccessDeniedError`` or another
        ``FileSystemError`` whose message names the path, the operation and the cause.
    """
    where = str(path)
    reason = exc.strerror or str(exc)
    code = exc.errno
    if code in (errno.ENOSPC, errno.EDQUOT):
        return NoSpaceError(f"cannot {doing}: no space is left on the device holding {where!r} "
                            f"({reason})",
                            hint="free some space (or choose another place) and run it again; "
                                 "nothing was changed")
    if code == errno.EROFS:
        return ReadOnlyError(f"cannot {doing}: {where!r} is on a read-only file system",
                             hint=_READ_ONLY_HINT)
    if code in (errno.EACCES, errno.EPERM):
        what = _read_only_reason(Path(where))
        return (ReadOnlyError if what else AccessDeniedError)(
            f"cannot {doing}: {what or 'permission denied for'} {where!r} ({reason})",
            hint="check the permissions (ls -l, lsattr) or choose another place")
    if code == errno.EISDIR:
        return FileSystemError(f"cannot {doing}: {where!r} is a folder; expected a file")
    if code == errno.ENOTDIR:
        return FileSystemError(f"cannot {doing}: a part of the path {where!r} is a file, not "
                               "a folder", hint="check SEMMEM_HOME, --memory and --ontology")
    if code == errno.ENOENT:
        return FileSystemError(f"cannot {doing}: {where!r} does not exist")
    if code == errno.EEXIST:
        return FileSystemError(f"cannot {doing}: {where!r} exists and is not a folder",
                               hint="check SEMMEM_HOME, --memory and --ontology")
    if code == errno.ELOOP:
        return FileSystemError(f"cannot {doing}: {where!r} is a loop of symbolic links")
    if code == errno.EIO:
        return FileSystemError(f"cannot {doing}: the disk failed (I/O error) on {where!r}",
                               hint="check the disk (dmesg); nothing was changed")
    if code == errno.ENAMETOOLONG:
        return FileSystemError(f"cannot {doing}: the name {where[:80]!r}… is too long")
    return FileSystemError(f"cannot {doing} {where!r}: {reason}")


def _read_only_reason(path: Path) -> str | None:
    """Why ``path`` cannot be written, when the reason is that it (or its folder) is read-only:
    "the file … is read-only" / "the folder … is read-only"; None when that is not it."""
    try:
        if path.exists() and not os.access(path, os.W_OK):
            return "the file is read-only:" if path.is_file() else "read-only:"
        folder = path.parent
        if folder.exists() and not os.access(folder, os.W_OK):
            return "the folder holding it is read-only:"
    except OSError:
        return None
    return None


_SQLITE_FULL = {"SQLITE_FULL"}
_SQLITE_BUSY = {"SQLITE_BUSY", "SQLITE_LOCKED", "SQLITE_BUSY_TIMEOUT", "SQLITE_BUSY_SNAPSHOT",
                "SQLITE_BUSY_RECOVERY", "SQLITE_LOCKED_SHAREDCACHE"}
_SQLITE_CORRUPT = {"SQLITE_CORRUPT", "SQLITE_NOTADB", "SQLITE_CORRUPT_VTAB",
                   "SQLITE_CORRUPT_SEQUENCE", "SQLITE_CORRUPT_INDEX"}


def diagnose_sqlite_error(exc: sqlite3.Error, path: str | Path) -> SemmemError:
    """The semmem error for an SQLite error on the memory file ``path``.

    A damaged database is ``CorruptMemoryError`` (and only that is: "move it away" would
    discard a healthy memory); a full disk, a read-only file or folder, a lock held too long
    and an I/O error each get their own diagnosis.
    """
    where = str(path)
    name = str(getattr(exc, "sqlite_errorname", "") or "")
    text = str(exc)
    low = text.lower()
    if name in _SQLITE_FULL or "disk is full" in low:
        return NoSpaceError(f"cannot write the memory file {where!r}: the disk is full ({text})",
                            hint="free some space and run it again; the memory is as it was "
                                 "before this command")
    if name.startswith("SQLITE_READONLY") or "readonly database" in low:
        reason = _read_only_reason(Path(where)) or "read-only:"
        return ReadOnlyError(f"cannot write the memory file: {reason} {where!r} ({text})",
                             hint=_READ_ONLY_HINT)
    if name in _SQLITE_BUSY or "database is locked" in low:
        return BusyError(f"the memory file {where!r} is busy: another process holds it ({text})",
                         hint="wait for the other semmem command to end and run it again")
    if name in _SQLITE_CORRUPT or "malformed" in low or "not a database" in low:
        return CorruptMemoryError(
            f"memory file {where!r} is corrupt: {text}",
            hint="move it away (semmem creates a new one at the next command; what it held is "
                 "lost unless you repair it with `sqlite3 FILE .recover`) or give another "
                 "--memory PATH")
    if name.startswith("SQLITE_CANTOPEN") or "unable to open" in low:
        folder_reason = _read_only_reason(Path(where))
        if folder_reason:
            return ReadOnlyError(f"cannot open the memory file: {folder_reason} {where!r}",
                                 hint=_READ_ONLY_HINT)
        return FileSystemError(f"cannot open the memory file {where!r} ({text})",
                               hint="check that its folder exists and may be written")
    if name.startswith("SQLITE_PERM") or name.startswith("SQLITE_AUTH"):
        return AccessDeniedError(f"no permission to use the memory file {where!r} ({text})")
    if name.startswith("SQLITE_IOERR") or "disk i/o error" in low:
        return FileSystemError(f"the disk failed while the memory file {where!r} was used: "
                               f"{text}", hint="check the disk (dmesg); the memory is as it "
                               "was before this command")
    return MemoryFileError(f"the memory file {where!r} cannot be used: {text}")
