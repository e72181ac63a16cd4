"""Writing the files a user asks for (``-o FILE``, ``--save FILE``, ``--save-frame STEM``,
``--url-file``, ``Memory.export(path=…)``): whole or not at all, never over a memory's files,
never replacing a device.

What a path names decides how it is written (``plan_output``):

- a regular file, or none yet: a temporary file beside it is written, synced and renamed over
  it (mode 0644): a reader sees the old file or the new one, a crash or a full disk leaves the
  old one; a symbolic link is followed, and the file it names is replaced, not the link; a
  hard link is a name like any other: the name given gets the new file, the file's other
  names keep the old one;
- standard output or error (``-``, ``/dev/stdout``, ``/dev/stderr``, ``/dev/fd/N``): written
  through the open descriptor, as the shell's redirection asks;
- a terminal, ``/dev/null``, ``/dev/zero`` or ``/dev/full`` (which reports a full disk): a
  stream, written through, never replaced;
- a FIFO: written through once a reader is there (refused when none comes within
  ``FIFO_WRITER_WAIT_S`` seconds, or when it stops reading that long);
- refused: a memory's file (``semmem.outputs.protected``), a folder, a socket, a block
  device, any other device (``/dev/mem``, ``/dev/sda``), and a new file among devices
  (``semmem.outputs.places``).
"""

from __future__ import annotations

import contextlib
import errno
import os
import re
import select
import stat
import sys
import tempfile
import time
from collections.abc import Sequence
from dataclasses import dataclass
from enum import StrEnum
from pathlib import Path

from semmem.errors import BadInputError, FileSystemError, diagnose_os_error
from semmem.inputs.limits import FIFO_WRITER_WAIT_S
from semmem.outputs.places import refuse_among_devices
from semmem.outputs.protected import MemoryFiles, default_memory_files, protected_role

OUTPUT_MODE = 0o644
"""Permission bits of a file written for a user (others may read it)."""
STREAM_DEVICES = {(1, 3): "/dev/null", (1, 5): "/dev/zero", (1, 7): "/dev/full"}
"""Character devices (major, minor) an output is written through besides terminals."""
TERMINAL_MAJORS = frozenset({4, 5, *range(136, 144)})
"""Device majors of terminals: virtual consoles and serial lines, /dev/tty, pseudo-terminals."""
_DESCRIPTOR = re.compile(r"/(?:dev|proc/self)/fd/(\d+)")
_NAMED_DESCRIPTORS = {"-": 1, "/dev/stdout": 1, "/dev/stderr": 2}
_CHUNK = 1 << 16


class OutputKind(StrEnum):
    """How an output is written."""

    FILE = "file"  # a regular file, existing or new: replaced atomically
    DESCRIPTOR = "descriptor"  # an open descriptor of this process (standard output)
    DEVICE = "device"  # a terminal or /dev/null, /dev/zero, /dev/full
    FIFO = "fifo"  # a named pipe


@dataclass(frozen=True)
class OutputTarget:
    """Where one output goes: the path as given, the file it names, and how it is written."""

    given: str
    real: Path
    kind: OutputKind
    descriptor: int | None = None


def plan_output(path: str | Path, what: str,
                keep: Sequence[MemoryFiles] = ()) -> OutputTarget:
    """Say how ``path`` is written, or refuse it (nothing is written here).

    Args:
        path: the path given (``-``: standard output).
        what: what is written, for messages (``"export"``).
        keep: the memories the command uses; with the default memory and those of
            ``SEMMEM_MEMORY``/``SEMMEM_ONTOLOGY`` their files are refused.

    Raises:
        BadInputError: a memory's file, a folder, a socket, a block or other device, a new
            file among devices, an empty name.
        FileSystemError: it cannot be looked at (a loop of links, permissions), diagnosed.
    """
    given = str(path)
    if not given:
        raise BadInputError(f"the {what}'s file name is empty; expected a path or '-'")
    try:
        os.fsencode(given)
    except UnicodeEncodeError as exc:
        raise BadInputError(f"the {what}'s file name {given!r} holds a character no file name "
                            f"can hold here (U+{ord(given[exc.start]):04X})",
                            hint="give another file name") from None
    if "\x00" in given:
        raise BadInputError(f"the {what}'s file name {given!r} holds a NUL character")
    descriptor = _NAMED_DESCRIPTORS.get(given)
    match = _DESCRIPTOR.fullmatch(given)
    if match is not None:
        descriptor = int(match.group(1))
    if descriptor is not None:
        try:
            os.fstat(descriptor)
        except OSError as exc:
            raise diagnose_os_error(exc, given, f"write the {what}") from None
        return OutputTarget(given, Path(given), OutputKind.DESCRIPTOR, descriptor)
    try:
        info: os.stat_result | None = os.stat(given)
    except FileNotFoundError:
        info = None
    except OSError as exc:
        raise diagnose_os_error(exc, given, f"write the {what}") from None
    real = Path(os.path.realpath(os.path.expanduser(given)))
    role = protected_role(real, [*keep, *default_memory_files()])
    if role is not None:
        raise BadInputError(f"cannot write the {what} to {given!r}: it is {role}, which no "
                            "output replaces (the memory would be lost)",
                            hint="give another file name")
    if info is None:
        refuse_among_devices(real, what)
        return OutputTarget(given, real, OutputKind.FILE)
    mode = info.st_mode
    if stat.S_ISREG(mode):
        return OutputTarget(given, real, OutputKind.FILE)
    if stat.S_ISDIR(mode):
        raise BadInputError(f"cannot write the {what} to {given!r}: it is a folder; expected "
                            "a file name")
    if stat.S_ISFIFO(mode):
        return OutputTarget(given, real, OutputKind.FIFO)
    if stat.S_ISCHR(mode) and _stream_device(info):
        return OutputTarget(given, real, OutputKind.DEVICE)
    kind = ("a socket" if stat.S_ISSOCK(mode) else "a block device (a disk)"
            if stat.S_ISBLK(mode) else "a device that is no terminal, /dev/null, /dev/zero "
            "or /dev/full")
    raise BadInputError(f"cannot write the {what} to {given!r}: it is {kind}; expected a "
                        "file", hint="give a file name (or - for standard output)")


def _stream_device(info: os.stat_result) -> bool:
    major, minor = os.major(info.st_rdev), os.minor(info.st_rdev)
    return (major, minor) in STREAM_DEVICES or major in TERMINAL_MAJORS


def write_output(path: str | Path, data: bytes, *, what: str,
                 keep: Sequence[MemoryFiles] = ()) -> Path:
    """Write ``data`` to ``path`` as ``plan_output`` says: whole or not at all.

    Args:
        path: where (``-``: standard output).
        data: the content.
        what: what is written, for messages (``"export"``).
        keep: the memories of the command, whose files are refused.

    Returns:
        The file written (the file a symbolic link names; the path itself for a stream).

    Raises:
        BadInputError: see ``plan_output``; a FIFO nobody reads.
        FileSystemError: no space, read-only, permissions, diagnosed; an existing file is
            then as it was.
    """
    return write_outputs([(path, data)], what=what, keep=keep)[0]


def write_outputs(items: Sequence[tuple[str | Path, bytes]], *, what: str,
                  keep: Sequence[MemoryFiles] = ()) -> list[Path]:
    """Write several files that belong together (an RGB-D frame's JSON and PNGs): every path
    is checked before any is written, the regular files are written beside their places and
    renamed only once all are written, then the streams.

    Returns:
        The files written, in the order given.

    Raises:
        BadInputError, FileSystemError: as ``write_output``; nothing was renamed into place.
    """
    targets = [plan_output(path, what, keep) for path, _ in items]
    reals = [t.real for t in targets if t.kind is OutputKind.FILE]
    if len(set(reals)) != len(reals):
        raise BadInputError(f"two of the {what}'s files are the same file: "
                            + ", ".join(repr(t.given) for t in targets))
    staged: list[tuple[OutputTarget, Path]] = []
    try:
        for target, (_, data) in zip(targets, items, strict=True):
            if target.kind is OutputKind.FILE:
                staged.append((target, _stage(target, data, what)))
        for target, temp in staged:
            try:
                os.replace(temp, target.real)
            except OSError as exc:
                raise diagnose_os_error(exc, target.given, f"write the {what}") from None
        for folder in dict.fromkeys(t.real.parent for t, _ in staged):
            _sync_folder(folder)
    finally:
        for _, temp in staged:
            with contextlib.suppress(OSError):
                temp.unlink()
    for target, (_, data) in zip(targets, items, strict=True):
        if target.kind is not OutputKind.FILE:
            _write_stream(target, data, what)
    return [t.real if t.kind is OutputKind.FILE else Path(t.given) for t in targets]


def _stage(target: OutputTarget, data: bytes, what: str) -> Path:
    """``data`` in a synced temporary file beside ``target`` (mode 0644)."""
    folder = target.real.parent
    try:
        folder.mkdir(parents=True, exist_ok=True)
        fd, name = tempfile.mkstemp(prefix=f".{target.real.name}.", suffix=".tmp", dir=folder)
    except OSError as exc:
        raise diagnose_os_error(exc, target.given, f"write the {what}") from None
    temp = Path(name)
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
            handle.flush()
            os.fchmod(handle.fileno(), OUTPUT_MODE)
            os.fsync(handle.fileno())
    except OSError as exc:
        with contextlib.suppress(OSError):
            temp.unlink()
        raise diagnose_os_error(exc, target.given, f"write the {what}") from None
    return temp


def _sync_folder(folder: Path) -> None:
    with contextlib.suppress(OSError):
        fd = os.open(folder, os.O_RDONLY)
        try:
            os.fsync(fd)
        finally:
            os.close(fd)


def _write_stream(target: OutputTarget, data: bytes, what: str) -> None:
    try:
        if target.kind is OutputKind.DESCRIPTOR:
            assert target.descriptor is not None
            for stream in (sys.stdout, sys.stderr):
                with contextlib.suppress(Exception):
                    stream.flush()  # what the command printed before comes first
            fd = os.dup(target.descriptor)
        elif target.kind is OutputKind.FIFO:
            fd = _open_fifo(target, what)
        else:
            fd = os.open(target.real, os.O_WRONLY | os.O_NOCTTY)
        try:
            _write_all(fd, data, target, what)
        finally:
            os.close(fd)
    except OSError as exc:
        raise diagnose_os_error(exc, target.given, f"write the {what}") from None


def _open_fifo(target: OutputTarget, what: str) -> int:
    """Open a FIFO for writing once a reader is there (``FIFO_WRITER_WAIT_S`` at most)."""
    deadline = time.monotonic() + FIFO_WRITER_WAIT_S
    while True:
        try:
            return os.open(target.real, os.O_WRONLY | os.O_NONBLOCK)
        except OSError as exc:
            if exc.errno != errno.ENXIO or time.monotonic() > deadline:  # ENXIO: no reader
                if exc.errno == errno.ENXIO:
                    raise BadInputError(
                        f"cannot write the {what} to {target.given!r}: it is a FIFO that no "
                        f"process read within {FIFO_WRITER_WAIT_S:g} s",
                        hint="start the reader first, or give a file") from None
                raise
        time.sleep(0.05)


def _write_all(fd: int, data: bytes, target: OutputTarget, what: str) -> None:
    """Write everything; a reader (a FIFO's, a pipe's) that takes nothing for
    ``FIFO_WRITER_WAIT_S`` seconds is an error, not a wait for ever."""
    view = memoryview(data)
    poller = select.poll()
    poller.register(fd, select.POLLOUT)
    while view:
        try:
            written = os.write(fd, view[:_CHUNK])
        except BlockingIOError:
            if not poller.poll(int(FIFO_WRITER_WAIT_S * 1000)):
                raise FileSystemError(f"cannot write the {what} to {target.given!r}: its "
                                      f"reader took nothing for {FIFO_WRITER_WAIT_S:g} s"
                                      ) from None
            continue
        view = view[written:]
