"""Fuzzing the output layer (``semmem.outputs``): where a file semmem writes may land.

A case is a scenario, as JSON: the target (a memory's own file, a device node, a FIFO with or
without a reader, a folder, a new file, an existing one, a file under a file, a new file in
/dev), how the path reaches it (directly, ``./``, ``..``, a link, a chain of links, an absolute
link, a hard link, a broken link, a trailing slash, a doubled slash) and a few hostile
characters in a new file's name. The worker builds it in a folder of its own beside a scratch
memory of its own (its file, ontology file, lock and the companions SQLite and semmem keep),
writes through ``write_output`` as every ``-o`` does, and holds it to the contract:

- exit status 0 or 2, never a traceback; 2 for every memory's file, whatever the path;
- the scratch memory's files are as they were (their bytes and their inodes);
- a device stays a device, a FIFO a FIFO, a link a link; nothing is made in /dev;
- a file written is whole (its bytes are the payload), and no temporary file is left.

Device nodes are made in the case's folder (``mknod``, numbers of /dev/null, /dev/zero,
/dev/full, and /dev/random for "another device"), never written in /dev itself: a regression
must not be able to damage the machine that fuzzes it.
"""

from __future__ import annotations

import contextlib
import hashlib
import json
import os
import shutil
import socket
import stat
import threading
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from hypothesis import strategies as st

from tests.fuzz.strategies import HOSTILE_TEXT, Case

PROTECTED = ("memory", "ontology", "lock", "wal", "shm", "journal", "pending", "previous",
             "simstate")
STREAMS = ("null", "zero", "full", "fifo_reader", "fifo_no_reader", "descriptor")
REFUSED = ("folder", "dev_new", "socket", "other_device", "parent_is_file")
ALLOWED = ("new_file", "existing_file", "nested_new", "readonly_file")
TARGETS = PROTECTED + STREAMS + REFUSED + ALLOWED
VIAS = ("direct", "dotslash", "dotdot", "symlink", "symlink_chain", "abs_symlink",
        "hardlink", "dangling", "trailing_slash", "double_slash")
DEVICE_NUMBERS = {"null": (1, 3), "zero": (1, 5), "full": (1, 7), "other_device": (1, 8)}
COMPANIONS = {"memory": "", "wal": "-wal", "shm": "-shm", "journal": "-journal",
              "lock": ".lock", "simstate": ".default.simstate"}


@st.composite
def output_case(draw: st.DrawFn) -> Case:
    target = draw(st.sampled_from(TARGETS))
    via = draw(st.sampled_from(VIAS))
    spec: dict[str, Any] = {"target": target, "via": via,
                            "payload": draw(st.sampled_from(["small", "export", "empty",
                                                             "large"]))}
    if target in ("new_file", "nested_new") and draw(st.booleans()):
        spec["noise"] = draw(st.lists(st.sampled_from([*HOSTILE_TEXT, "é", "x" * 200]),
                                      max_size=3).map("".join))
    return Case("output", f"{target}-{via}", json.dumps(spec).encode("utf-8"))


def output_cases() -> st.SearchStrategy[Case]:
    return output_case()


# ---------------------------------------------------------------------- the worker's side
@dataclass
class ScratchMemory:
    """A memory of the output cases' own, with every companion file present (known bytes)."""

    folder: Path
    memory: Path = field(init=False)

    def __post_init__(self) -> None:
        from semmem.memory.embedded import EmbeddedStore

        self.folder.mkdir(parents=True, exist_ok=True)
        self.memory = self.folder / "m.sqlite3"
        EmbeddedStore(self.memory, skill_names={"pick", "place", "replay"}).close()
        for name in self.companions():
            if not name.exists():
                name.write_bytes(f"companion {name.name}\n".encode())

    @property
    def ontology(self) -> Path:
        return self.memory.with_suffix(".owl")

    def companions(self) -> list[Path]:
        owl = self.ontology
        return [*(self.memory.with_name(self.memory.name + s) for s in COMPANIONS.values()),
                owl, owl.with_name(owl.name + ".pending"), owl.with_name(owl.name + ".previous")]

    def path_of(self, target: str) -> Path:
        if target in COMPANIONS:
            return self.memory.with_name(self.memory.name + COMPANIONS[target])
        if target == "ontology":
            return self.ontology
        return self.ontology.with_name(self.ontology.name + f".{target}")

    def state(self) -> list[tuple[str, int, str]]:
        """Each file's name, inode and content digest."""
        out = []
        for path in self.companions():
            info = os.lstat(path)
            out.append((path.name, info.st_ino, hashlib.sha256(path.read_bytes()).hexdigest()))
        return out


def run_output_case(case: Case, work: Path, memory: ScratchMemory, payload_export: bytes
                    ) -> tuple[int, str | None]:
    """Build the scenario, write through the output layer, check it; returns the exit status
    and the violation (None: none)."""
    from semmem.errors import SemmemError
    from semmem.outputs import write_output
    from semmem.outputs.protected import MemoryFiles

    spec = json.loads(case.data)
    payload = {"small": b"<a:b> <a:c> <a:d> .\n", "empty": b"", "large": b"x" * 300_000,
               "export": payload_export}[spec["payload"]]
    folder = work / "out-case"
    _clean(folder)
    folder.mkdir()
    before = memory.state()
    reader: _FifoReader | None = None
    try:
        with _scenario(spec, folder, memory) as scenario:
            reader = scenario.reader
            try:
                write_output(scenario.path, payload, what="export",
                             keep=[MemoryFiles(memory.memory, memory.ontology)])
                code = 0
            except SemmemError as exc:
                code = exc.exit_code
            problem = scenario.verify(code, payload)
    finally:
        if reader is not None:
            reader.stop()
        _clean(folder)
    if memory.state() != before:
        return code, "lost: a memory's file was replaced or changed"
    return code, problem


class _FifoReader:
    """A reader of a FIFO in a thread (what a ``semmem export -o pipe | consumer`` has)."""

    def __init__(self, path: Path) -> None:
        self.path = path
        self.data = b""
        self._thread = threading.Thread(target=self._read, daemon=True)
        self._thread.start()

    def _read(self) -> None:
        with contextlib.suppress(OSError), open(self.path, "rb") as handle:
            self.data = handle.read()

    def stop(self) -> None:
        """Unblock a reader whose writer never came (again until it has opened the FIFO: a
        writer's non-blocking open fails while no reader is there yet)."""
        for _ in range(500):
            with contextlib.suppress(OSError):
                fd = os.open(self.path, os.O_WRONLY | os.O_NONBLOCK)
                os.close(fd)
            self._thread.join(timeout=0.01)
            if not self._thread.is_alive():
                return


@dataclass
class _Scenario:
    path: str
    kind: str  # what the path must still be afterwards: device, fifo, symlink, file, none
    checks: list[tuple[Path, str]]
    must_refuse: bool
    written: Path | None = None
    reader: _FifoReader | None = None
    dev_new: Path | None = None
    folder: Path | None = None

    def verify(self, code: int, payload: bytes) -> str | None:
        if code not in (0, 2):
            return f"exit status {code}"
        if self.must_refuse and code != 2:
            return f"not refused: {self.path!r} was written"
        for path, kind in self.checks:
            if _kind(path) != kind:
                return f"{path.name} is a {_kind(path)} now, it was a {kind}"
        if self.dev_new is not None and os.path.lexists(self.dev_new):
            os.unlink(self.dev_new)
            return f"a file was made in /dev: {self.dev_new}"
        if code == 0 and self.written is not None and self.written.read_bytes() != payload:
            return "the file written is not the payload, whole"
        if code == 0 and self.reader is not None:
            self.reader.stop()
            if self.reader.data != payload:
                return "the FIFO's reader did not get the payload, whole"
        if self.folder is not None:
            left = [p.name for p in self.folder.rglob(".*.tmp")]
            if left:
                return f"temporary files left: {left}"
        return None


@contextlib.contextmanager
def _scenario(spec: dict[str, Any], folder: Path, memory: ScratchMemory) -> Iterator[_Scenario]:
    target, via = spec["target"], spec["via"]
    checks: list[tuple[Path, str]] = []
    must_refuse = target in PROTECTED or target in REFUSED
    reader = None
    dev_new = None
    written: Path | None = None
    pipe_fds: tuple[int, int] | None = None
    name = "out.ttl"
    if target in PROTECTED:
        real = memory.path_of(target)
    elif target in DEVICE_NUMBERS:
        real = folder / f"dev-{target}"
        os.mknod(real, stat.S_IFCHR | 0o666, os.makedev(*DEVICE_NUMBERS[target]))
        checks.append((real, "chardev"))
        must_refuse = target == "other_device"
    elif target.startswith("fifo"):
        real = folder / "pipe"
        os.mkfifo(real)
        checks.append((real, "fifo"))
        must_refuse = target == "fifo_no_reader"
        if target == "fifo_reader":
            reader = _FifoReader(real)
    elif target == "descriptor":
        pipe_fds = os.pipe()
        real = Path(f"/dev/fd/{pipe_fds[1]}")
        via = "direct"
    elif target == "folder":
        real = folder / "a-folder"
        real.mkdir()
        checks.append((real, "dir"))
    elif target == "dev_new":
        tag = hashlib.sha256(json.dumps(spec).encode()).hexdigest()[:8]
        real = Path(f"/dev/semmem-fuzz-{os.getpid()}-{tag}")
        dev_new = real
    elif target == "socket":
        real = folder / "sock"
        server = socket.socket(socket.AF_UNIX)
        server.bind(str(real))
        server.close()
        checks.append((real, "socket"))
    elif target == "parent_is_file":
        (folder / "plain").write_text("x")
        real = folder / "plain" / name
    else:
        name = "out" + spec.get("noise", "") + ".ttl"
        if "/" in name or "\x00" in name or name in (".", ".."):
            name = "out.ttl"
        parent = folder / "a" / "b" if target == "nested_new" else folder
        real = parent / name
        if target in ("existing_file", "readonly_file"):
            real.write_text("old content\n")
            if target == "readonly_file":
                real.chmod(0o444)
        written = real
    path = _reach(real, via, folder, checks)
    if written is not None and via == "hardlink" and path != str(real):
        written = Path(path)  # the name given is replaced; the file's other name keeps it
    if pipe_fds is not None:
        reader_fd = pipe_fds[0]
        drained = threading.Thread(target=_drain, args=(reader_fd,), daemon=True)
        drained.start()
    try:
        yield _Scenario(path, "", checks, must_refuse, written=written, reader=reader,
                        dev_new=dev_new, folder=folder)
    finally:
        if pipe_fds is not None:
            os.close(pipe_fds[1])
            drained.join(timeout=5)


def _drain(fd: int) -> None:
    with contextlib.suppress(OSError):
        while os.read(fd, 65536):
            pass
    with contextlib.suppress(OSError):
        os.close(fd)


def _reach(real: Path, via: str, folder: Path, checks: list[tuple[Path, str]]) -> str:
    """A path that names ``real`` as ``via`` says (links made in ``folder``)."""
    if via == "direct" or str(real).startswith("/dev/fd/"):
        return str(real)
    if via == "dotslash":
        return str(real.parent / "." / real.name)
    if via == "dotdot":
        if not str(real).startswith("/dev") and real.parent.is_dir():  # never made in /dev
            (real.parent / "sub").mkdir(exist_ok=True)
        return str(real.parent / "sub" / ".." / real.name)
    if via == "double_slash":
        return str(real.parent) + "//" + real.name
    if via == "trailing_slash":
        return str(real) + "/"
    link = folder / "link.ttl"
    try:
        os.fsencode(real)
    except UnicodeEncodeError:  # no link can name it: the name itself is the case
        return str(real)
    if via in ("symlink", "dangling"):
        os.symlink(os.path.relpath(real, folder) if real.is_absolute() else real, link)
    elif via == "abs_symlink":
        os.symlink(real.resolve(), link)
    elif via == "symlink_chain":
        middle = folder / "middle.ttl"
        os.symlink(real, middle)
        os.symlink(middle, link)
        checks.append((middle, "symlink"))
    elif via == "hardlink":
        try:
            os.link(real, link)
        except OSError:  # no such file yet, a folder, another file system: as it is
            return str(real)
        return str(link)
    checks.append((link, "symlink"))
    return str(link)


def _kind(path: Path) -> str:
    if path.is_symlink():
        return "symlink"
    if not os.path.lexists(path):
        return "none"
    mode = os.stat(path).st_mode
    return ("chardev" if stat.S_ISCHR(mode) else "fifo" if stat.S_ISFIFO(mode) else "dir"
            if stat.S_ISDIR(mode) else "socket" if stat.S_ISSOCK(mode) else "file")


def _clean(folder: Path) -> None:
    if not os.path.lexists(folder):
        return
    for path in folder.rglob("*"):
        with contextlib.suppress(OSError):
            if not path.is_symlink():
                path.chmod(0o755 if path.is_dir() else 0o644)
    shutil.rmtree(folder, ignore_errors=True)
