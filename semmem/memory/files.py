"""Files of semmem: where the packaged ontology and shapes lie, and atomic replacement."""

from __future__ import annotations

import contextlib
import os
import tempfile
from pathlib import Path

_REPO = Path(__file__).resolve().parents[2]


def ontology_dir() -> Path:
    """The folder with ``base.owl`` and ``shapes.ttl`` (``$SEMMEM_ONTOLOGY_DIR`` overrides)."""
    override = os.environ.get("SEMMEM_ONTOLOGY_DIR")
    return Path(override) if override else _REPO / "ontology"


def packaged_ontology() -> Path:
    """The shipped prior knowledge, ``ontology/base.owl``."""
    return ontology_dir() / "base.owl"


def packaged_shapes() -> Path:
    """The shipped SHACL shapes, ``ontology/shapes.ttl``."""
    return ontology_dir() / "shapes.ttl"


def atomic_write_bytes(path: Path, data: bytes) -> None:
    """Replace ``path`` by ``data`` atomically: write a temporary file beside it, fsync, rename.

    A reader sees the old file or the new one, never a part; a crash leaves the old one.
    """
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=f".{path.name}.", suffix=".tmp", dir=path.parent)
    try:
        with os.fdopen(fd, "wb") as handle:
            handle.write(data)
            handle.flush()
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

