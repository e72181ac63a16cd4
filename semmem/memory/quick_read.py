"""Reading an embedded memory's vocabulary without opening the memory: the short path of
``semmem parse``.

The memory records the SHA-256 of the ontology file (and of the files it imports) it loaded
(``semmem_meta``); the vocabulary built from that content is kept on disk
(``semmem.memory.vocabulary_cache``). When the memory file exists, no learning step is half
done (no ``.pending`` or ``.previous`` file beside the ontology file), and the ontology file
still hashes to what the memory loaded, that vocabulary is the memory's, read with the
standard library's ``sqlite3`` (read-only) and one ``pickle`` load — owlready2 is not even
imported. In every other case the caller opens the memory as usual (which creates,
recovers, reloads and checks what needs it).
"""

from __future__ import annotations

import json
import sqlite3
from pathlib import Path
from typing import TYPE_CHECKING

from semmem.inputs.limits import MAX_ONTOLOGY_BYTES
from semmem.memory.ontology_file import OntologyFile, digest
from semmem.memory.vocabulary_cache import VocabularyCache

if TYPE_CHECKING:
    from semmem.memory.vocabulary import Vocabulary


def cached_vocabulary(memory_path: Path, ontology_path: Path | None = None
                      ) -> Vocabulary | None:
    """The memory's vocabulary when it can be had without opening the memory, else None."""
    ontology = OntologyFile(ontology_path or memory_path.with_suffix(".owl"))
    if not memory_path.is_file() or ontology.pending.exists() or ontology.previous.exists():
        return None
    meta = _meta(memory_path)
    if meta is None:
        return None
    sha, sources = meta.get("ontology_sha256"), meta.get("ontology_sources")
    if sha is None or sources is None:
        return None
    try:
        files = [ontology.path, *(ontology.path.parent / str(n)
                                  for n in json.loads(sources)["imports"])]
        if any(f.stat().st_size > MAX_ONTOLOGY_BYTES for f in files):
            return None
        data = b"".join(f.read_bytes() for f in files)
    except (OSError, ValueError, KeyError, TypeError):
        return None
    if digest(data) != sha:
        return None  # edited since: the memory checks and loads it when opened
    return VocabularyCache().load(sha)


def _meta(memory_path: Path) -> dict[str, str] | None:
    try:
        con = sqlite3.connect(f"{memory_path.as_uri()}?mode=ro", uri=True, timeout=1.0)
        try:
            rows = con.execute("SELECT key, value FROM semmem_meta WHERE key IN "
                               "('ontology_sha256', 'ontology_sources')").fetchall()
        finally:
            con.close()
    except sqlite3.Error:
        return None
    return {str(k): str(v) for k, v in rows}


__all__ = ["cached_vocabulary"]
