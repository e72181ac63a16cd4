"""The vocabulary of a prior, kept on disk between processes.

Building the ``Vocabulary`` of a prior (its class tree, lexicon, actions, signatures and what
the reasoner entails) reads the whole prior: a serialisation of it, rdflib's parse of that and
nine queries, about 0.1 s of every command (measured here) for what a command like ``semmem
parse`` then uses for a millisecond. The embedded store's prior version is the SHA-256 of the
ontology file it was loaded from (a content key), so the vocabulary built from one version is
the vocabulary of every memory at that version: it is kept in
``~/.cache/semmem/vocabulary/`` (``$SEMMEM_CACHE_DIR/vocabulary``) under that version and a
fingerprint of semmem's own code (the modules that build and hold it), and read back in
about a millisecond.

The cache holds pickles: a file is read only when it belongs to the user running semmem and
no one else may write to it (nor to its folder); anything else, or a file that does not load,
is ignored and the vocabulary built afresh.
"""

from __future__ import annotations

import contextlib
import hashlib
import os
import pickle
import stat
import tempfile
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from semmem.memory.vocabulary import Vocabulary

CACHE_FORMAT = 1
_CODE_FOLDERS = ("memory", "language", "reasoner", "reasoner/queries", "grounding")


def cache_dir() -> Path:
    """``$SEMMEM_CACHE_DIR/vocabulary`` or ``~/.cache/semmem/vocabulary``."""
    root = os.environ.get("SEMMEM_CACHE_DIR")
    return (Path(root) if root else Path.home() / ".cache" / "semmem") / "vocabulary"


class VocabularyCache:
    """Vocabularies by prior version (a content key), in one folder.

    Args:
        folder: where the pickles lie (default: ``cache_dir()``).
    """

    def __init__(self, folder: Path | None = None) -> None:
        self.folder = folder or cache_dir()
        self._code = code_fingerprint()

    def path(self, version: str) -> Path:
        key = hashlib.sha256(f"{CACHE_FORMAT}|{self._code}|{version}".encode()).hexdigest()
        return self.folder / f"{key[:40]}.pickle"

    def load(self, version: str) -> Vocabulary | None:
        """The vocabulary kept for ``version``, or None."""
        from semmem.memory.vocabulary import Vocabulary

        path = self.path(version)
        try:
            with open(path, "rb") as handle:
                if not _trusted(handle.fileno(), path.parent):
                    return None
                vocab = pickle.load(handle)
        except Exception:  # missing, damaged, of another semmem: built afresh
            return None
        if not isinstance(vocab, Vocabulary) or vocab.version != version:
            return None
        return vocab

    def save(self, vocab: Vocabulary) -> None:
        """Keep ``vocab`` under its version (nothing when the folder cannot be written)."""
        path = self.path(vocab.version)
        try:
            data = pickle.dumps(vocab, protocol=pickle.HIGHEST_PROTOCOL)
            path.parent.mkdir(parents=True, exist_ok=True, mode=0o700)
            fd, name = tempfile.mkstemp(dir=path.parent, suffix=".tmp")
        except Exception:
            return
        try:
            with os.fdopen(fd, "wb") as handle:
                handle.write(data)
            os.replace(name, path)
        except OSError:
            with contextlib.suppress(OSError):
                os.unlink(name)


def _trusted(fd: int, folder: Path) -> bool:
    """The file is the user's own and writable by no one else, nor is its folder."""
    uid = os.getuid()
    for st in (os.fstat(fd), os.stat(folder)):
        if st.st_uid != uid or st.st_mode & (stat.S_IWGRP | stat.S_IWOTH):
            return False
    return True


def code_fingerprint() -> str:
    """A digest of the names, sizes and modification times of semmem's modules that build
    and read a vocabulary: another semmem (or an edited one) does not read this one's."""
    import semmem

    root = Path(semmem.__file__).parent
    entries = [semmem.__version__]
    for folder in _CODE_FOLDERS:
        with contextlib.suppress(OSError):
            for entry in sorted(os.scandir(root / folder), key=lambda e: e.name):
                if entry.name.endswith((".py", ".rq")):
                    st = entry.stat()
                    entries.append(f"{folder}/{entry.name}:{st.st_size}:{st.st_mtime_ns}")
    for name in ("records.py",):
        with contextlib.suppress(OSError):
            st = (root / name).stat()
            entries.append(f"{name}:{st.st_size}:{st.st_mtime_ns}")
    return hashlib.sha256("\n".join(entries).encode("utf-8")).hexdigest()[:24]


__all__ = ["VocabularyCache", "cache_dir", "code_fingerprint"]
