"""Faults of the disk and the file system, on the embedded store: a full disk, read-only files
and folders, an ontology file that cannot be replaced, a process killed between replacing the
ontology file and committing, a busy and a corrupt memory. Each is diagnosed as what it is
("corrupt … move it away" only when the database really is damaged), and memory and ontology
file stay as they were before the step that failed: both from before or both from after.

Full disks and read-only mounts are real (a small tmpfs) where the tests may mount one (root,
as in CI); elsewhere those tests are skipped and the simulated variants still run.
"""

from __future__ import annotations

import hashlib
import os
import sqlite3
import subprocess
import sys
import textwrap
from pathlib import Path

import pytest
import yaml

from semmem.errors import (
    BusyError,
    CorruptMemoryError,
    FileSystemError,
    MemoryFileError,
    NoSpaceError,
    ReadOnlyError,
)
from semmem.memory import embedded
from semmem.memory.changes import Learning, NewClass
from semmem.memory.embedded import EmbeddedStore
from semmem.memory.scene_update import load_scene
from semmem.memory.scenefile import read_scene_file, scene_from_data
from semmem.memory.validation import Validator
from tests.conftest import SCENES, SKILLS
from tests.memory.disks import chattr, fill, needs_mount, remount, tmpfs

ROOT = Path(__file__).resolve().parents[2]


def _learning(name: str) -> Learning:
    return Learning(classes=(NewClass(name=name, label=name.lower(), parent="Part"),))


def _state(store: EmbeddedStore) -> tuple[object, ...]:
    """What the memory holds, as a user sees it."""
    vocab = store.vocabulary()
    return (tuple(sorted(o.name for o in store.scene_objects())), tuple(sorted(vocab.parents)),
            store.counters())


def _digest(*paths: Path) -> list[str]:
    return [hashlib.sha256(p.read_bytes()).hexdigest() for p in paths]


def _companions(onto: Path) -> list[Path]:
    return [p for p in (onto.with_name(onto.name + ".pending"),
                        onto.with_name(onto.name + ".previous")) if p.exists()]


def _grid(count: int) -> object:
    return scene_from_data({"objects": [
        {"type": "Nut", "color": "green", "label": "x" * 150,
         "position": [round(0.2 + 0.03 * (i % 20), 3), round(-0.4 + 0.03 * (i // 20), 3), 0.003]}
        for i in range(count)]}, "grid")


# ---------------------------------------------------------------------- full disk
@needs_mount
def test_a_memory_created_on_a_full_disk_is_refused_then_made_when_there_is_room(
        tmp_path: Path) -> None:
    with tmpfs(tmp_path / "disk", "2m") as disk:
        filler = fill(disk)
        with pytest.raises(NoSpaceError, match=r"full|no space"):
            EmbeddedStore(disk / "m.sqlite3", skill_names=SKILLS)
        assert not (disk / "m.sqlite3").exists()  # nothing half made under its name
        assert sorted(p.name for p in disk.iterdir()) in (["filler.bin"],
                                                           ["filler.bin", "m.sqlite3.lock"])
        filler.unlink()
        store = EmbeddedStore(disk / "m.sqlite3", skill_names=SKILLS)
        assert "Nut" in store.vocabulary().parents
        store.close()


def test_a_memory_half_created_by_an_older_semmem_is_made_anew(tmp_path: Path) -> None:
    path = tmp_path / "m.sqlite3"
    con = sqlite3.connect(path)  # what an older semmem left on a full disk: one empty table
    con.execute("CREATE TABLE store (version INTEGER, current_blank INTEGER)")
    con.commit()
    con.close()
    store = EmbeddedStore(path, skill_names=SKILLS)
    assert "Nut" in store.vocabulary().parents
    store.close()


def test_an_sqlite_database_of_another_program_is_not_taken_over(tmp_path: Path) -> None:
    path = tmp_path / "other.sqlite3"
    con = sqlite3.connect(path)
    con.execute("CREATE TABLE invoices (n INTEGER)")
    con.execute("INSERT INTO invoices VALUES (1)")
    con.commit()
    con.close()
    before = _digest(path)
    with pytest.raises(MemoryFileError, match="another program") as info:
        EmbeddedStore(path, skill_names=SKILLS)
    assert "move it away" not in str(info.value)
    assert _digest(path) == before


@needs_mount
def test_a_scene_load_on_a_full_disk_changes_nothing(tmp_path: Path,
                                                     validator: Validator) -> None:
    with tmpfs(tmp_path / "disk", "4m") as disk:
        store = EmbeddedStore(disk / "m.sqlite3", skill_names=SKILLS)
        load_scene(store, read_scene_file(SCENES / "experiment1.yaml"), validator)
        before = _state(store)
        filler = fill(disk)
        with pytest.raises(NoSpaceError) as info:
            load_scene(store, _grid(400), validator)
        assert "corrupt" not in str(info.value)
        filler.unlink()  # (owlready2 writes at every opening: nothing opens on a full disk)
        assert _state(store) == before
        load_scene(store, _grid(400), validator)  # with room, it loads
        assert len(store.scene_objects()) == 400
        store.close()


@needs_mount
def test_learning_on_a_full_disk_changes_neither_memory_nor_ontology_file(
        tmp_path: Path) -> None:
    with tmpfs(tmp_path / "disk", "4m") as disk:
        store = EmbeddedStore(disk / "m.sqlite3", skill_names=SKILLS)
        onto = store.ontology_path
        before, before_file = _state(store), _digest(onto)
        filler = fill(disk)
        with pytest.raises(NoSpaceError):
            store.apply_learning(_learning("Sprocket"))
        assert _digest(onto) == before_file and _companions(onto) == []
        filler.unlink()
        assert _state(store) == before
        reopened = EmbeddedStore(disk / "m.sqlite3", skill_names=SKILLS)
        assert _state(reopened) == before and _digest(onto) == before_file
        reopened.apply_learning(_learning("Sprocket"))
        assert "Sprocket" in reopened.vocabulary().parents
        reopened.close()
        store.close()


def test_a_full_disk_is_diagnosed_as_such_when_it_cannot_be_made(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    """The simulated variant: SQLite's own "disk is full" at the commit."""
    store = EmbeddedStore(tmp_path / "m.sqlite3", skill_names=SKILLS)
    before, before_file = _state(store), _digest(store.ontology_path)

    def full(self: object) -> None:
        raise sqlite3.OperationalError("database or disk is full")

    monkeypatch.setattr(type(store.world), "save", full)
    with pytest.raises(NoSpaceError, match="disk is full") as info:
        store.apply_learning(_learning("Sprocket"))
    assert "move it away" not in str(info.value)
    monkeypatch.undo()
    assert _state(store) == before and _digest(store.ontology_path) == before_file
    assert _companions(store.ontology_path) == []
    store.close()


# ---------------------------------------------------------------------- the ontology file
def test_an_ontology_file_that_cannot_be_replaced_fails_the_step_before_the_commit(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    memory = tmp_path / "m.sqlite3"
    store = EmbeddedStore(memory, skill_names=SKILLS)
    onto = store.ontology_path
    before, before_file = _state(store), _digest(onto)
    immutable = chattr(onto, "+i")
    if not immutable:  # no chattr here: the rename is refused as an immutable file refuses it
        real = os.replace

        def refuse(src: object, dst: object) -> None:
            if Path(str(dst)) == onto:
                raise PermissionError(1, "Operation not permitted", str(dst))
            real(src, dst)  # type: ignore[arg-type]

        monkeypatch.setattr(os, "replace", refuse)
    try:
        with pytest.raises(FileSystemError, match="ontology file") as info:
            store.apply_learning(_learning("Sprocket"))
        assert "nothing was learned" in str(info.value)
        assert _state(store) == before and _digest(onto) == before_file
        assert _companions(onto) == []
        # the next command sees the step as not learned, and it does not roll forward later
        reopened = EmbeddedStore(memory, skill_names=SKILLS)
        assert _state(reopened) == before
        reopened.close()
    finally:
        if immutable:
            chattr(onto, "-i")
        monkeypatch.undo()
    reopened = EmbeddedStore(memory, skill_names=SKILLS)
    assert "Sprocket" not in reopened.vocabulary().parents
    reopened.apply_learning(_learning("Sprocket"))  # once it can be replaced, it is learned
    assert "Sprocket" in reopened.vocabulary().parents
    assert b"Sprocket" in onto.read_bytes()
    reopened.close()
    store.close()


_KILL = textwrap.dedent("""
    import os, sys
    sys.path.insert(0, {root!r})
    from semmem.memory import ontology_file
    from semmem.memory.changes import Learning, NewClass
    from semmem.memory.embedded import EmbeddedStore
    store = EmbeddedStore({memory!r}, skill_names={{"pick", "place", "replay"}})
    where = {where!r}
    if where == "before_commit":
        type(store.world).save = lambda self: os._exit(9)
    else:
        ontology_file.OntologyFile.finish = lambda self: os._exit(9)
    store.apply_learning(Learning(classes=(NewClass(name="Sprocket", label="sprocket",
                                                    parent="Part"),)))
""")


@pytest.mark.parametrize(("where", "learned"), [("before_commit", False),
                                                 ("after_commit", True)])
def test_a_process_killed_between_the_file_and_the_commit_leaves_both_before_or_both_after(
        tmp_path: Path, where: str, learned: bool) -> None:
    memory = tmp_path / "m.sqlite3"
    store = EmbeddedStore(memory, skill_names=SKILLS)
    onto, before_file = store.ontology_path, _digest(store.ontology_path)
    store.close()
    code = subprocess.run([sys.executable, "-c", _KILL.format(root=str(ROOT), memory=str(memory),
                                                             where=where)],
                          capture_output=True, text=True, check=False).returncode
    assert code == 9
    assert onto.with_name(onto.name + ".previous").exists()  # the kill came mid-step
    reopened = EmbeddedStore(memory, skill_names=SKILLS)
    assert ("Sprocket" in reopened.vocabulary().parents) is learned
    assert (b"Sprocket" in onto.read_bytes()) is learned
    assert (_digest(onto) == before_file) is not learned
    assert _companions(onto) == []
    reopened.close()


# ---------------------------------------------------------------------- read-only
@needs_mount
def test_a_memory_on_a_read_only_file_system_is_refused_as_read_only_and_kept(
        tmp_path: Path, validator: Validator) -> None:
    with tmpfs(tmp_path / "disk", "8m") as disk:
        store = EmbeddedStore(disk / "m.sqlite3", skill_names=SKILLS)
        load_scene(store, read_scene_file(SCENES / "experiment1.yaml"), validator)
        before = _state(store)
        store.close()
        remount(disk, "ro")
        try:
            # owlready2 writes its statistics at every opening: even reading needs writing
            with pytest.raises(ReadOnlyError, match="read-only") as info:
                EmbeddedStore(disk / "m.sqlite3", skill_names=SKILLS)
            assert "corrupt" not in str(info.value) and "move it away" not in str(info.value)
        finally:
            remount(disk, "rw")
        store = EmbeddedStore(disk / "m.sqlite3", skill_names=SKILLS)
        assert _state(store) == before
        store.close()


@needs_mount
def test_a_new_memory_in_a_read_only_folder_is_refused_as_read_only(tmp_path: Path) -> None:
    with tmpfs(tmp_path / "disk", "1m") as disk:
        remount(disk, "ro")
        try:
            with pytest.raises(ReadOnlyError, match="read-only"):
                EmbeddedStore(disk / "m.sqlite3", skill_names=SKILLS)
        finally:
            remount(disk, "rw")


def test_a_read_only_memory_file_is_refused_as_read_only_and_kept(tmp_path: Path,
                                                                validator: Validator) -> None:
    memory = tmp_path / "m.sqlite3"
    store = EmbeddedStore(memory, skill_names=SKILLS)
    load_scene(store, read_scene_file(SCENES / "experiment1.yaml"), validator)
    before = _state(store)
    store.close()
    if os.geteuid() == 0:
        if not chattr(memory, "+i"):
            pytest.skip("root ignores file modes, and this file system has no chattr +i")
    else:
        memory.chmod(0o444)
    try:
        with pytest.raises(ReadOnlyError, match="read-only") as info:
            EmbeddedStore(memory, skill_names=SKILLS)
        assert "corrupt" not in str(info.value) and "move it away" not in str(info.value)
    finally:
        if os.geteuid() == 0:
            chattr(memory, "-i")
        else:
            memory.chmod(0o600)
    assert _state(EmbeddedStore(memory, skill_names=SKILLS)) == before


def test_a_store_whose_rollback_could_not_reopen_is_usable_again(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch, validator: Validator) -> None:
    store = EmbeddedStore(tmp_path / "m.sqlite3", skill_names=SKILLS)
    load_scene(store, read_scene_file(SCENES / "experiment1.yaml"), validator)
    before = _state(store)
    real_open = EmbeddedStore._open_world
    failures = iter([True])

    def full(self: object) -> None:
        raise sqlite3.OperationalError("database or disk is full")

    def open_once_failing(self: EmbeddedStore) -> None:
        if next(failures, False):
            self._closed = True
            raise NoSpaceError("the disk is full")
        real_open(self)

    monkeypatch.setattr(type(store.world), "save", full)
    monkeypatch.setattr(EmbeddedStore, "_open_world", open_once_failing)
    with pytest.raises(NoSpaceError):
        load_scene(store, _grid(3), validator)
    monkeypatch.undo()
    assert _state(store) == before  # reopened at the next call, nothing of the failed step
    load_scene(store, _grid(3), validator)
    assert len(store.scene_objects()) == 3
    store.close()


# ---------------------------------------------------------------------- busy, corrupt
def test_a_memory_held_by_another_process_is_busy_not_corrupt(
        tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    memory = tmp_path / "m.sqlite3"
    EmbeddedStore(memory, skill_names=SKILLS).close()
    monkeypatch.setattr(embedded, "LOCK_WAIT_S", 0.3)
    holder = subprocess.Popen([sys.executable, "-c", textwrap.dedent(f"""
        import fcntl, sys, time
        handle = open({str(memory) + '.lock'!r}, "a+")
        fcntl.flock(handle, fcntl.LOCK_EX)
        print("held", flush=True)
        time.sleep(30)
    """)], stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout is not None and holder.stdout.readline().strip() == "held"
        with pytest.raises(BusyError, match="busy") as info:
            EmbeddedStore(memory, skill_names=SKILLS)
        assert "corrupt" not in str(info.value)
    finally:
        holder.kill()
        holder.wait()
    EmbeddedStore(memory, skill_names=SKILLS).close()  # free again


def test_sqlite_busy_is_diagnosed_as_busy() -> None:
    from semmem.errors import diagnose_sqlite_error

    error = diagnose_sqlite_error(sqlite3.OperationalError("database is locked"), "m.sqlite3")
    assert isinstance(error, BusyError) and "move it away" not in str(error)


def test_a_damaged_memory_is_corrupt_and_only_then_told_to_move_it_away(
        tmp_path: Path, validator: Validator) -> None:
    memory = tmp_path / "m.sqlite3"
    store = EmbeddedStore(memory, skill_names=SKILLS)
    load_scene(store, read_scene_file(SCENES / "experiment1.yaml"), validator)
    store.close()
    data = bytearray(memory.read_bytes())
    page = 32768  # owlready2's page size: damage every page after the first
    for offset in range(page, len(data), page):
        data[offset:offset + 64] = b"\xa5" * 64
    memory.write_bytes(bytes(data))
    with pytest.raises(CorruptMemoryError, match="corrupt") as info:
        EmbeddedStore(memory, skill_names=SKILLS).scene_objects()
    assert "move it away" in str(info.value)


# ---------------------------------------------------------------------- odd places
def test_semmem_home_pointing_at_a_file_is_a_clear_error(tmp_path: Path) -> None:
    home = tmp_path / "home-is-a-file"
    home.write_text("not a folder")
    env = dict(os.environ, SEMMEM_HOME=str(home))
    env.pop("SEMMEM_MEMORY", None)
    result = subprocess.run([sys.executable, "-m", "semmem", "scene", "show"], cwd=ROOT,
                            env=env, capture_output=True, text=True, check=False, timeout=120)
    assert result.returncode == 2, result.stderr
    assert "Traceback" not in result.stderr
    assert str(home) in result.stderr and "not a folder" in result.stderr
    assert home.read_text() == "not a folder"


def test_a_folder_given_as_the_memory_is_refused(tmp_path: Path) -> None:
    (tmp_path / "m.sqlite3").mkdir()
    with pytest.raises(MemoryFileError, match="not a file"):
        EmbeddedStore(tmp_path / "m.sqlite3", skill_names=SKILLS)


def test_an_ontology_path_that_is_a_folder_is_refused(tmp_path: Path) -> None:
    from semmem.errors import OntologyError

    (tmp_path / "onto.owl").mkdir()
    with pytest.raises(OntologyError, match="folder"):
        EmbeddedStore(tmp_path / "m.sqlite3", tmp_path / "onto.owl", skill_names=SKILLS)


def test_edges_of_inclusive_bounds_are_inside(tmp_path: Path, validator: Validator) -> None:
    store = EmbeddedStore(tmp_path / "m.sqlite3", skill_names=SKILLS)
    edges = yaml.safe_load((ROOT / "tests/data/fuzz/scene/edges.yaml").read_text())
    spec = scene_from_data(edges, "edges")
    assert validator.check_records(spec.objects, store.vocabulary()) == []
    beyond = scene_from_data({"objects": [{"type": "Nut", "position": [-0.2001, 0, 0]}]}, "b")
    assert [p.field for p in validator.check_records(beyond.objects, store.vocabulary())] == [
        "position[0]"]
    store.close()
