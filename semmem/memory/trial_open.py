"""What ``semmem check`` runs after an ontology's own checks: opening it as a memory would,
and reading from it what every command reads, in a scratch memory that is then thrown away.

An ontology file can pass the parser, the shapes and HermiT and still not be usable (owlready2
cannot load it, or the vocabulary built from it is not one an instruction can be read with);
``semmem check`` says so before a memory takes it. On a SPARQL server, the server's prior is
opened as a cell opens it (``RemoteStore``) and read the same way; nothing is written there
(a server without prior knowledge is reported, not given one).
"""

from __future__ import annotations

import shutil
import tempfile
from collections.abc import Callable, Collection, Sequence
from pathlib import Path

from semmem.errors import SemmemError
from semmem.memory.store import KnowledgeStore

SMOKE_INSTRUCTION = "pick the object"
"""An instruction read with the vocabulary, as every run reads one."""


def file_trial_problems(path: Path, imported: Sequence[str | Path],
                        skill_names: Collection[str] | None) -> list[str]:
    """Open a copy of the ontology file ``path`` (and the files it imports, and Protégé's
    catalog beside it) as a new memory's ontology, and read it as commands do.

    Returns:
        What went wrong, in words (empty: the memory would take it).
    """
    from semmem.memory.embedded import EmbeddedStore
    from semmem.reasoner.owl_files import CATALOG

    folder = path.expanduser().resolve().parent
    with tempfile.TemporaryDirectory(prefix="semmem-check-") as scratch:
        root = Path(scratch)
        try:
            for source in [path, *map(Path, imported), folder / CATALOG]:
                source = source.expanduser().resolve()
                if source.is_file():
                    target = root / source.relative_to(folder)
                    target.parent.mkdir(parents=True, exist_ok=True)
                    shutil.copyfile(source, target)
        except (OSError, ValueError) as exc:
            return [f"cannot copy {str(path)!r} to open it as a memory would: {exc}"]
        ontology = root / path.name
        return _trial(lambda: EmbeddedStore(root / "memory.sqlite3", ontology,
                                            skill_names=skill_names))


def store_trial_problems(url: str, update_url: str | None, cell: str,
                         skill_names: Collection[str] | None) -> list[str]:
    """Open the cell ``cell`` of the SPARQL server at ``url`` as a command does (its prior
    checked), and read it as commands do."""
    from semmem.memory.remote import RemoteStore

    return _trial(lambda: RemoteStore(url, update_url=update_url, cell=cell,
                                      skill_names=skill_names, outcomes=None))


def _trial(opening: Callable[[], KnowledgeStore]) -> list[str]:
    try:
        store: KnowledgeStore = opening()
    except SemmemError as exc:
        return [f"a memory cannot open it: {exc.message}"]
    except Exception as exc:  # owlready2, rdflib: what opening would have failed with
        return [f"a memory cannot open it: {type(exc).__name__}: {exc}"]
    try:
        return _reads(store)
    finally:
        store.close()


def _reads(store: KnowledgeStore) -> list[str]:
    from semmem.language.parser import parse

    try:
        vocab = store.vocabulary()
        lexicon = store.lexicon()
        store.scene_snapshot()
        parse(SMOKE_INSTRUCTION, lexicon)  # the parser compiled for this vocabulary
    except SemmemError as exc:
        return [f"a memory opens it, and cannot read it: {exc.message}"]
    except Exception as exc:  # the failure a command would have ended with (exit 70)
        return [f"a memory opens it, and cannot read it: {type(exc).__name__}: {exc}"]
    problems = []
    if not lexicon.actions:
        problems.append("its vocabulary has no action word: no instruction could be read")
    if not vocab.parents:
        problems.append("its vocabulary has no type: no object could be named")
    return problems
