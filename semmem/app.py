"""Wiring for front ends: opening a memory, choosing a dialogue channel, building the cell.

The command line (``semmem.cli``) and ``semmem shell`` use these; a library user may too.
"""

from __future__ import annotations

import contextlib
from dataclasses import dataclass
from pathlib import Path
from typing import TYPE_CHECKING

from semmem.actions.registry import SkillRegistry
from semmem.dialogue.channels import AcceptFirst, Dialogue, NoInput, Scripted
from semmem.errors import BadInputError
from semmem.memory.files import default_memory_path, packaged_shapes
from semmem.memory.store import KnowledgeStore
from semmem.outputs.protected import MemoryFiles

if TYPE_CHECKING:
    from semmem.language.lexicon import Lexicon
    from semmem.memory.validation import Validator


@dataclass(frozen=True)
class MemoryOptions:
    """Where the memory is: ``--memory``/``--ontology`` (embedded) or ``--store`` (remote)."""

    memory: Path | None = None
    ontology: Path | None = None
    store_url: str | None = None
    update_url: str | None = None
    cell: str = "default"

    @property
    def memory_path(self) -> Path:
        return (self.memory or default_memory_path()).expanduser().resolve()

    def files(self) -> MemoryFiles:
        """The memory's files, which no output may replace (none for a SPARQL server)."""
        if self.store_url is not None:
            return MemoryFiles()
        return MemoryFiles(self.memory_path, self.ontology)

    def sim_state_path(self) -> Path:
        """Where the simulated cell's state is kept, beside the memory."""
        if self.store_url is not None:
            return default_memory_path().parent / f"sim-{self.cell}.state"
        path = self.memory_path
        return path.with_name(f"{path.name}.{self.cell}.simstate")


def open_store(options: MemoryOptions, registry: SkillRegistry | None = None) -> KnowledgeStore:
    """Open the memory the options name, and undo the dialogues a killed process left half
    done (``semmem.learning.dialogues.recover``), so that it is read whole."""
    registry = registry or SkillRegistry.from_entry_points()
    store: KnowledgeStore
    if options.store_url is not None:
        try:
            from semmem.memory.remote import RemoteStore
        except ImportError:
            raise BadInputError("this semmem has no remote store yet (--store)") from None
        store = RemoteStore(options.store_url, update_url=options.update_url,
                            cell=options.cell, skill_names=registry)
    else:
        from semmem.memory.embedded import EmbeddedStore

        store = EmbeddedStore(options.memory_path, options.ontology, cell=options.cell,
                              skill_names=registry)
    from semmem.learning.dialogues import recover

    try:
        recover(store, validator, sorted(registry.names()))
    except BaseException:
        store.close()
        raise
    return store


def read_lexicon(options: MemoryOptions) -> Lexicon:
    """The memory's lexicon: from the vocabulary kept on disk when the memory is as it was
    when last loaded (``semmem.memory.quick_read``: the memory is not opened), else by
    opening the memory."""
    if options.store_url is None:
        from semmem.memory.quick_read import cached_vocabulary

        path = options.memory_path
        ontology = options.ontology.expanduser().resolve() if options.ontology else None
        vocab = cached_vocabulary(path, ontology)
        if vocab is not None:
            return vocab.lexicon
    with open_store(options) as store:
        return store.lexicon()


def make_dialogue(*, yes: bool, no_input: bool, answers: Path | str | None,
                  terminal: Dialogue | None) -> Dialogue:
    """The dialogue channel for ``--yes`` / ``--no-input`` / ``--answers FILE`` (``-``:
    standard input, read line by line as questions come) / a terminal."""
    chosen = [name for name, on in (("--yes", yes), ("--no-input", no_input),
                                    ("--answers", answers is not None)) if on]
    if len(chosen) > 1:
        raise BadInputError(f"{' and '.join(chosen)} exclude each other; give at most one")
    if yes:
        return AcceptFirst()
    if no_input:
        return NoInput()
    if answers is not None and str(answers) == "-":
        import sys

        from semmem.dialogue.channels import Lines

        return Lines(sys.stdin, echo=_log_answer)
    if answers is not None:
        return Scripted.from_file(answers)
    return terminal or NoInput()


def _log_answer(text: str) -> None:
    import logging

    logging.getLogger("semmem").info("%s", text)


def require_display(gui: bool) -> None:
    """Refuse ``--gui`` at once where no display exists (instead of hanging in PyBullet).

    Raises:
        BadInputError: ``gui`` is asked for and neither ``DISPLAY`` nor ``WAYLAND_DISPLAY``
            is set (on Linux).
    """
    import os
    import sys

    if gui and sys.platform.startswith("linux") and not (
            os.environ.get("DISPLAY") or os.environ.get("WAYLAND_DISPLAY")):
        raise BadInputError("--gui needs a display, and this session has none (DISPLAY is not "
                            "set)", hint="leave out --gui (the cell runs headless), use "
                            "--snapshot DIR for pictures, or run under xvfb-run")


def validator() -> Validator:
    """The SHACL validator of the packaged shapes."""
    from semmem.memory.validation import Validator

    return Validator(packaged_shapes())


def reset_sim_state(options: MemoryOptions) -> None:
    """Forget the simulated cell (a new scene was loaded or the scene was cleared)."""
    with contextlib.suppress(FileNotFoundError):
        options.sim_state_path().unlink()
