"""Reading the bytes of an input file, or of standard input for ``-``.

Regular files, pipes, FIFOs and character devices are read, at most ``limit`` bytes (one more
is an error that names the limit): ``/dev/zero`` is refused as too large, not read for ever. A
FIFO that no process writes to is refused after ``FIFO_WRITER_WAIT_S`` seconds instead of
hanging; once a writer is there it is read to its end, as standard input is (a pipe from a
slow ``semmem perceive`` is waited for). Folders, sockets and block devices are refused.
Every failure of the operating system is diagnosed (``semmem.errors.diagnose_os_error``).
"""

from __future__ import annotations

import os
import select
import stat
import sys
from pathlib import Path
from typing import BinaryIO, TextIO

from semmem.errors import BadInputError, LimitError, diagnose_os_error
from semmem.inputs.limits import FIFO_WRITER_WAIT_S, MAX_LINE_CHARS, MiB

STDIN = "-"
_CHUNK = 1 << 16


def read_input(path: str | Path, what: str, limit: int, *,
               stdin: BinaryIO | None = None) -> bytes:
    """The bytes of the file ``path`` (``-``: standard input), at most ``limit`` of them.

    Args:
        path: the file, or ``-``.
        what: what the file is, for messages (``"scene file"``).
        limit: the most bytes accepted.
        stdin: the stream ``-`` stands for (default: ``sys.stdin``'s bytes).

    Raises:
        BadInputError: the file does not exist, is a folder, a socket or a block device, is
            larger than ``limit``, or a FIFO nobody writes to.
        FileSystemError: it cannot be read (permissions, I/O error), diagnosed.
    """
    if str(path) == STDIN:
        stream = stdin if stdin is not None else _stdin_bytes()
        return _read_stream(stream, what, "standard input", limit)
    path = Path(path)
    try:
        info = os.stat(path)
    except FileNotFoundError:
        if path.is_symlink():
            raise BadInputError(f"cannot read {what} {str(path)!r}: it is a symbolic link to "
                                "a file that does not exist") from None
        raise BadInputError(f"cannot read {what} {str(path)!r}: it does not exist") from None
    except OSError as exc:
        raise diagnose_os_error(exc, path, f"read the {what}") from None
    mode = info.st_mode
    if stat.S_ISDIR(mode):
        raise BadInputError(f"cannot read {what} {str(path)!r}: it is a folder; expected a "
                            "file")
    if stat.S_ISSOCK(mode) or stat.S_ISBLK(mode):
        kind = "a socket" if stat.S_ISSOCK(mode) else "a block device"
        raise BadInputError(f"cannot read {what} {str(path)!r}: it is {kind}; expected a file")
    if stat.S_ISREG(mode) and info.st_size > limit:
        raise _too_large(what, str(path), limit)
    if stat.S_ISFIFO(mode) and not _anonymous_pipe(path):
        return _read_fifo(path, what, limit)
    try:
        with open(path, "rb") as handle:
            return _read_stream(handle, what, str(path), limit)
    except OSError as exc:
        raise diagnose_os_error(exc, path, f"read the {what}") from None


def file_kind(path: str | Path, what: str) -> os.stat_result:
    """What ``path`` is, for a reader that takes files, FIFOs and pipes but no device (a
    point cloud, an image: ``/dev/zero`` would be read to the size limit for nothing).

    Raises:
        BadInputError: missing (or a broken symbolic link), a folder, a socket, a device.
        FileSystemError: it cannot be looked at (permissions, a loop of links), diagnosed.
    """
    source = Path(path)
    try:
        info = os.stat(source)
    except FileNotFoundError:
        kind = ("it is a symbolic link to a file that does not exist" if source.is_symlink()
                else "it does not exist")
        raise BadInputError(f"cannot read {what} {str(source)!r}: {kind}") from None
    except OSError as exc:
        raise diagnose_os_error(exc, source, f"read the {what}") from None
    mode = info.st_mode
    refused: str | None = (
        "a folder" if stat.S_ISDIR(mode) else "a socket" if stat.S_ISSOCK(mode)
        else "a device" if stat.S_ISCHR(mode) or stat.S_ISBLK(mode) else None)
    if refused is not None:
        raise BadInputError(f"cannot read {what} {str(source)!r}: it is {refused}; expected a "
                            "file")
    return info


def _stdin_bytes() -> BinaryIO:
    buffer = getattr(sys.stdin, "buffer", None)
    if buffer is not None:
        return buffer
    import io

    return io.BytesIO(sys.stdin.read().encode("utf-8", "surrogateescape"))


def _read_stream(stream: BinaryIO, what: str, name: str, limit: int) -> bytes:
    chunks: list[bytes] = []
    size = 0
    while True:
        try:
            chunk = stream.read(min(_CHUNK, limit + 1 - size))
        except OSError as exc:
            raise diagnose_os_error(exc, name, f"read the {what}") from None
        if not chunk:
            return b"".join(chunks)
        chunks.append(chunk)
        size += len(chunk)
        if size > limit:
            raise _too_large(what, name, limit)


def _anonymous_pipe(path: Path) -> bool:
    """Whether ``path`` is a pipe the shell made for this process (``<(command)``, a
    ``/dev/fd/N``): its writer exists, and is waited for as standard input is."""
    return "pipe:[" in os.path.realpath(path)


def _read_fifo(path: Path, what: str, limit: int) -> bytes:
    """A FIFO: wait (a while) for a writer, then read to the end."""
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NONBLOCK)
    except OSError as exc:
        raise diagnose_os_error(exc, path, f"read the {what}") from None
    try:
        poller = select.poll()
        poller.register(fd, select.POLLIN | select.POLLHUP)
        if not poller.poll(int(FIFO_WRITER_WAIT_S * 1000)):
            raise BadInputError(
                f"cannot read {what} {str(path)!r}: it is a FIFO that no process wrote to "
                f"within {FIFO_WRITER_WAIT_S:g} s", hint="start the writer first, or give a "
                "file")
        os.set_blocking(fd, True)
        with os.fdopen(os.dup(fd), "rb") as handle:
            return _read_stream(handle, what, str(path), limit)
    finally:
        os.close(fd)


def _too_large(what: str, name: str, limit: int) -> LimitError:
    size = f"{limit / MiB:g} MiB" if limit >= MiB else f"{limit:,} bytes"
    return LimitError(f"cannot read {what} {name!r}: it is larger than {size}, the limit for "
                      f"a {what}",
                      hint="split it, or check that it is the file you meant")


def read_line(stream: TextIO, what: str) -> str | None:
    """The next line of a text stream (piped answers or instructions), without its line
    break; None at the end of the stream.

    Raises:
        LimitError: the line is longer than ``MAX_LINE_CHARS`` characters.
        BadInputError: the stream is not UTF-8 text.
    """
    try:
        line = stream.readline(MAX_LINE_CHARS + 1)
    except UnicodeDecodeError as exc:
        raise BadInputError(f"{what} is not UTF-8 text ({exc.reason} at byte "
                            f"0x{exc.object[exc.start]:02x})", hint="send UTF-8 text") from None
    except OSError as exc:
        raise diagnose_os_error(exc, "standard input", f"read {what}") from None
    if not line:
        return None
    text = line.rstrip("\r\n")
    if len(text) > MAX_LINE_CHARS:
        raise LimitError(f"a line of {what} is longer than {MAX_LINE_CHARS:,} characters")
    if any("\udc80" <= c <= "\udcff" for c in text):  # bytes Python could not decode
        raise BadInputError(f"{what} is not UTF-8 text", hint="send UTF-8 text")
    return text
