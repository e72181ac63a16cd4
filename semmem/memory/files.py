"""Files of semmem: where the packaged ontology and shapes lie, atomic replacement, and
writing the files a command is asked for (``write_output``: exports, saved demonstrations,
scene files), with failures diagnosed.

The prior knowledge (``base.owl``) and the SHACL shapes (``shapes.ttl``) are edited in the
checkout's top-level ``ontology/`` folder (the source of truth, opened in Protégé). An
installed wheel carries a copy as package data, ``semmem/ontology/`` (put there by the build
step in ``setup.py``), found through ``importlib.resources``. An editable install or a plain
checkout has no such copy and reads the checkout's ``ontology/`` beside the package, so what
is edited there is used at once. ``$SEMMEM_ONTOLOGY_DIR`` overrides both.
"""

from __future__ import annotations

import contextlib
import os
import stat
import tempfile
from importlib.resources import files
from pathlib import Path

from semmem.errors import BadInputError, InstallationError, diagnose_os_error

EXPORT_MODE = 0o644


def ontology_dir() -> Path:
    """The folder with ``base.owl`` and ``shapes.ttl``.

    Raises:
        InstallationError: neither the package data nor a checkout's ``ontology/`` holds them
            (a broken installation).
    """
    override = os.environ.get("SEMMEM_ONTOLOGY_DIR")
    if override:
        folder = Path(override)
        missing = [n for n in ("base.owl", "shapes.ttl") if not (folder / n).is_file()]
        if missing:
            raise InstallationError(f"SEMMEM_ONTOLOGY_DIR is {override!r}, which holds no "
                                    f"{' and no '.join(missing)}",
                                    hint="point it at a folder with base.owl and shapes.ttl, "
                                         "or unset it to use the packaged ones")
        return folder
    package = files("semmem")
    packaged = package / "ontology"
    if packaged.joinpath("base.owl").is_file():
        return Path(str(packaged))
    checkout = Path(str(package)).parent / "ontology"
    if (checkout / "base.owl").is_file():
        return checkout
    raise InstallationError(f"semmem's ontology files are missing: neither {packaged} nor "
                          f"{checkout} holds base.owl",
                          hint="reinstall semmem (pip install --force-reinstall semmem-*.whl) "
                               "or set SEMMEM_ONTOLOGY_DIR to a folder with base.owl and "
                               "shapes.ttl")


def packaged_ontology() -> Path:
    """The shipped prior knowledge, ``base.owl``."""
    return ontology_dir() / "base.owl"


def packaged_shapes() -> Path:
    """The shipped SHACL shapes, ``shapes.ttl``."""
    return ontology_dir() / "shapes.ttl"


def default_memory_path() -> Path:
    """``$SEMMEM_HOME/memory.sqlite3``; ``SEMMEM_HOME`` defaults to ``$XDG_DATA_HOME/semmem``
    (``~/.local/share/semmem``)."""
    home = os.environ.get("SEMMEM_HOME")
    if home:
        return Path(home).expanduser() / "memory.sqlite3"
    data = os.environ.get("XDG_DATA_HOME") or str(Path.home() / ".local" / "share")
    return Path(data) / "semmem" / "memory.sqlite3"


def atomic_write_bytes(path: Path, data: bytes, mode: int | None = None) -> None:
    """Replace ``path`` by ``data`` atomically: write a temporary file beside it, fsync, rename.

    A reader sees the old file or the new one, never a part; a crash leaves the old one.

    Args:
        path: the file to replace.
        data: its new content.
        mode: permission bits of the new file; None keeps the temporary file's private 0600
            (memory files), ``EXPORT_MODE`` (0644) for files written for others to read.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
            handle.flush()
            if mode is not None:
                os.fchmod(handle.fileno(), mode)
            os.fsync(handle.fileno())
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(OSError):
            os.unlink(tmp)
        raise
    dir_fd = os.open(path.parent, os.O_RDONLY)
    try:
        os.fsync(dir_fd)
    finally:
        os.close(dir_fd)


def write_output(path: str | Path, data: bytes, *, what: str) -> Path:
    """Write a file a user asked for (``-o FILE``), whole or not at all.

    A regular file (new or existing) is replaced atomically with mode 0644; a symbolic link's
    target is replaced, not the link; a character device or FIFO that exists
    (``/dev/stdout``, ``/dev/full``, a named pipe) is written to as a stream, never replaced.

    Args:
        path: where to write.
        data: the content.
        what: what is written, for messages (``"export"``).

    Returns:
        The path written.

    Raises:
        BadInputError: ``path`` is a folder.
        FileSystemError: it cannot be written (no space, read-only, permissions), diagnosed;
            an existing file is then as it was.
    """
    path = Path(path)
    try:
        info = os.stat(path)
    except FileNotFoundError:
        info = None
    except OSError as exc:
        raise diagnose_os_error(exc, path, f"write the {what}") from None
    if info is not None and stat.S_ISDIR(info.st_mode):
        raise BadInputError(f"cannot write the {what} to {str(path)!r}: it is a folder; "
                            "expected a file name")
    try:
        if info is not None and not stat.S_ISREG(info.st_mode):
            with open(path, "wb") as stream:  # a device or a FIFO: a stream
                stream.write(data)
            return path
        target = path.resolve() if path.is_symlink() else path
        atomic_write_bytes(target, data, mode=EXPORT_MODE)
    except OSError as exc:
        raise diagnose_os_error(exc, path, f"write the {what}") from None
    return target


def file_state(path: Path) -> tuple[int, int, int] | None:
    """A file's identity, size and modification time as the file system tells them (None:
    there is none): what changes when the file is replaced or written."""
    try:
        st = os.stat(path)
    except OSError:
        return None
    return (st.st_ino, st.st_size, st.st_mtime_ns)
