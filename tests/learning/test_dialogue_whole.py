"""One answered dialogue is one transaction (issue 29): a run that learns a type, then the
action for it, then keeps its instruction's episode, killed (SIGKILL) after each of those
commits, leaves the memory with all of it or none of it, as the next opening sees it; on the
embedded store and on a SPARQL server (Oxigraph). In its own process, a run that raises or
cannot keep its episode undoes what its dialogue learned."""

from __future__ import annotations

import json
import signal
import subprocess
import sys
import textwrap
from pathlib import Path
from typing import Any

import pytest

from semmem.app import MemoryOptions, open_store, validator
from semmem.dialogue.channels import Scripted
from semmem.history import episodes
from semmem.learning.dialogues import DialogueMark, open_dialogues, owner_gone, process_identity
from semmem.memory.embedded import EmbeddedStore
from semmem.memory.episodes import EpisodeKind, now
from semmem.memory.scene_update import load_scene
from semmem.memory.scenefile import read_scene_file
from semmem.session import Session
from tests.conftest import SCENES, SERVER_KINDS, fresh_server

ROOT = Path(__file__).resolve().parents[2]
INSTRUCTION = "YuMi, pick the new object!"
ANSWERS = ["sprocket is a part", "pick_nut"]
# The worker: the run of INSTRUCTION with ANSWERS, killed right after its k-th commit.
WORKER = textwrap.dedent("""
    import json, os, signal, sys
    sys.path.insert(0, {root!r})
    from semmem.app import MemoryOptions, open_store, validator
    from semmem.dialogue.channels import Scripted
    from pathlib import Path
    from semmem.session import Session
    target = json.loads({options!r})
    options = MemoryOptions(**{{k: Path(v) if k == "memory" else v for k, v in target.items()}})
    store = open_store(options)
    commits = 0
    def counted(name):
        real = getattr(store, name)
        def write(*args, **kwargs):
            global commits
            out = real(*args, **kwargs)
            commits += 1
            print(name, flush=True)
            if commits == {kill_after}:
                os.kill(os.getpid(), signal.SIGKILL)
            return out
        setattr(store, name, write)
    for name in ("apply_learning", "apply_with_history", "update_history",
                 "apply_scene_change", "apply_unlearning"):
        counted(name)
    result = Session(store, validator(), Scripted({answers!r})).run({instruction!r})
    print(json.dumps({{"status": result.status, "learned": result.learned}}), flush=True)
""")


def _fresh(request: pytest.FixtureRequest, kind: str, folder: Path) -> dict[str, Any]:
    """A new memory (or the emptied server) with the cell of experiment 3: a new object."""
    if kind == "embedded":
        folder.mkdir()
        target: dict[str, Any] = {"memory": str(folder / "memory.sqlite3")}
    else:
        srv = fresh_server(request, kind)
        target = {"store_url": srv.query_url, "update_url": srv.update_url}
    with open_store(_options(target)) as store:
        load_scene(store, read_scene_file(SCENES / "experiment3.yaml"), validator())
    return target


def _options(target: dict[str, Any]) -> MemoryOptions:
    return MemoryOptions(**{k: Path(v) if k == "memory" else v for k, v in target.items()})


def _state(target: dict[str, Any]) -> tuple[bool, bool, bool]:
    """(the type learned, its action learned, the instruction's episode kept), as a new
    opening (which recovers what a killed dialogue left) sees them."""
    store = open_store(_options(target))
    try:
        vocab = store.vocabulary()
        kept = [e for e in episodes(store)
                if e.kind == EpisodeKind.INSTRUCTION and e.instruction == INSTRUCTION]
        assert not open_dialogues(store), "a dialogue is still marked open"
        return ("Sprocket" in vocab.parents, any(a.name == "pick_sprocket" for a in vocab.actions),
                bool(kept))
    finally:
        store.close()


def _run_killed(target: dict[str, Any], kill_after: int) -> list[str]:
    """The commits the worker made (and its result, last, when it was not killed)."""
    script = WORKER.format(root=str(ROOT), options=json.dumps(target), kill_after=kill_after,
                           answers=ANSWERS, instruction=INSTRUCTION)
    done = subprocess.run([sys.executable, "-c", script], capture_output=True, text=True,
                          timeout=300, check=False)
    if done.returncode not in (0, -signal.SIGKILL):
        raise AssertionError(done.stderr)
    return done.stdout.splitlines()


@pytest.mark.slow
@pytest.mark.parametrize("kind", ["embedded", *SERVER_KINDS[:1]])
def test_a_dialogue_killed_after_any_commit_is_kept_whole_or_not_at_all(
        request: pytest.FixtureRequest, tmp_path: Path, kind: str) -> None:
    seen: list[tuple[int, list[str], tuple[bool, bool, bool]]] = []
    for kill_after in range(1, 8):
        target = _fresh(request, kind, tmp_path / f"k{kill_after}")
        lines = _run_killed(target, kill_after)
        seen.append((kill_after, lines, _state(target)))
        if lines and lines[-1].startswith("{"):  # not killed: every boundary was tried
            break
    finished = json.loads(seen[-1][1][-1])
    assert finished["status"] == "done" and finished["learned"], seen
    assert seen[-1][1][:-1].count("apply_learning") == 2, seen  # the type, then its action
    for kill_after, lines, state in seen[:-1]:
        # killed after a learning step, before the episode: none of it; after the episode's
        # commit (with the scene's referents on the embedded store, after them on a server)
        kept = any(c in ("apply_with_history", "update_history") for c in lines)
        assert state == ((True, True, True) if kept else (False, False, False)), (
            kill_after, lines, state)
    assert any("apply_learning" in lines and not any(
        c in ("apply_with_history", "update_history") for c in lines)
        for _, lines, _ in seen), "no kill fell between a learning step and the episode"
    assert seen[-1][2] == (True, True, True)


def test_a_run_that_raises_undoes_what_its_dialogue_learned(tmp_path: Path) -> None:
    store = EmbeddedStore(tmp_path / "m.sqlite3", skill_names={"pick", "place", "replay"})
    try:
        load_scene(store, read_scene_file(SCENES / "experiment3.yaml"), validator())
        session = Session(store, validator(), Scripted(ANSWERS))
        real = session._execute

        def broken(*args: Any, **kwargs: Any) -> Any:
            raise RuntimeError("the cell fell over")

        session._execute = broken  # type: ignore[method-assign]
        with pytest.raises(RuntimeError, match="fell over"):
            session.run(INSTRUCTION)
        vocab = store.vocabulary()
        assert "Sprocket" not in vocab.parents
        assert not any(a.name == "pick_sprocket" for a in vocab.actions)
        assert not open_dialogues(store)
        undone = [e for e in episodes(store) if e.kind == EpisodeKind.FORGETTING]
        assert undone and any("ended early (the run ended with an error)" in fact
                              for fact in undone[-1].facts), undone
        session._execute = real  # type: ignore[method-assign]
        again = Session(store, validator(), Scripted(ANSWERS)).run(INSTRUCTION)
        assert again.status == "done", again.to_json()  # learned anew, whole
    finally:
        store.close()


def test_a_run_whose_episode_cannot_be_kept_undoes_its_learning(tmp_path: Path,
                                                                monkeypatch) -> None:
    store = EmbeddedStore(tmp_path / "m.sqlite3", skill_names={"pick", "place", "replay"})
    try:
        load_scene(store, read_scene_file(SCENES / "experiment3.yaml"), validator())
        monkeypatch.setattr(store, "apply_with_history", lambda *a, **k: False)  # never kept
        result = Session(store, validator(), Scripted(ANSWERS)).run(INSTRUCTION)
        monkeypatch.undo()
        assert result.learned == []
        assert "Sprocket" not in store.vocabulary().parents
        assert not open_dialogues(store)
    finally:
        store.close()


def test_an_owner_is_gone_when_its_process_is(tmp_path: Path) -> None:
    me = process_identity()
    assert not owner_gone(me, now())
    child = subprocess.run([sys.executable, "-c", "import os; print(os.getpid())"],
                           capture_output=True, text=True, check=True)
    host, boot, _, _ = me.split(" ")
    assert owner_gone(f"{host} {boot} {child.stdout.strip()} 12345", now())
    assert owner_gone("not an owner", now())
    other = f"elsewhere {boot} 1 1"
    assert not owner_gone(other, now())  # another machine's: taken as alive a day long
    assert DialogueMark("x", "default").closing().drop
