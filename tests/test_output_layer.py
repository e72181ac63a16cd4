"""The output layer's answers to what issue 29's fuzz campaign found: a hard link to a
memory's simulated-cell state was written through; a hard link's other names; a file name no
file system name can hold (a lone surrogate) ended in a traceback."""

from __future__ import annotations

import os
from pathlib import Path

import pytest

from semmem.errors import BadInputError
from semmem.memory.embedded import EmbeddedStore
from semmem.outputs import write_output
from semmem.outputs.protected import MemoryFiles


@pytest.fixture
def memory(tmp_path: Path) -> Path:
    path = tmp_path / "m.sqlite3"
    EmbeddedStore(path, skill_names={"pick", "place", "replay"}).close()
    return path


def test_a_hard_link_to_the_cells_state_is_refused(memory: Path, tmp_path: Path) -> None:
    state = memory.with_name(memory.name + ".default.simstate")
    state.write_bytes(b"state\n")
    os.link(state, tmp_path / "picture.svg")
    with pytest.raises(BadInputError, match="simulated cell's state of the memory"):
        write_output(tmp_path / "picture.svg", b"<svg/>", what="picture",
                     keep=[MemoryFiles(memory, None)])
    assert state.read_bytes() == b"state\n"


def test_a_hard_link_gets_the_file_and_its_other_name_keeps_the_old(tmp_path: Path) -> None:
    old = tmp_path / "old.ttl"
    old.write_bytes(b"old\n")
    os.link(old, tmp_path / "new.ttl")
    write_output(tmp_path / "new.ttl", b"new\n", what="export")
    assert (tmp_path / "new.ttl").read_bytes() == b"new\n"
    assert old.read_bytes() == b"old\n"
    assert [p.name for p in tmp_path.iterdir() if p.name.startswith(".")] == []


def test_a_name_no_file_can_have_is_refused(tmp_path: Path) -> None:
    with pytest.raises(BadInputError, match="holds a character no file name can hold here "
                                            r"\(U\+D83E\)"):
        write_output(str(tmp_path / "out\ud83e.ttl"), b"x", what="export")
    assert list(tmp_path.iterdir()) == []


def test_serve_refuses_the_memory_as_its_url_file_and_keeps_it(memory: Path) -> None:
    """Held-out round 2, out-url-file-over-memory: the refusal was right, and then the
    service's exit removed "its" URL file, the memory file."""
    from click.testing import CliRunner

    from semmem.cli import main

    before = memory.read_bytes()
    result = CliRunner().invoke(main, ["serve", "--memory", str(memory), "--port", "0",
                                       "--url-file", str(memory)])
    assert result.exit_code == 2, result.output
    assert "memory file" in result.stderr
    assert memory.read_bytes() == before
