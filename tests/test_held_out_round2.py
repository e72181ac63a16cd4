"""The second held-out round of hostile cases (issue 29), tests/data/hostile/round2.yaml:
outputs, queries, point clouds, images and the environment, each written with its outcome
before it was first run. Each case runs the real command line (a process of its own) in a
folder of its own with a copy of one memory, and is held to its outcome and to the contract:
no traceback, no internal error, the exit status given, the memory unchanged where it says,
paths as it says, within its seconds, no request fetched."""

from __future__ import annotations

import hashlib
import http.server
import os
import shutil
import sqlite3
import stat
import struct
import subprocess
import sys
import threading
import time
import zlib
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
CASES = yaml.safe_load((ROOT / "tests" / "data" / "hostile" / "round2.yaml").read_text())
SEMMEM = [sys.executable, "-m", "semmem"]
DEFAULT_SECONDS = 30.0

pytestmark = pytest.mark.slow  # about 55 processes of their own


# ---------------------------------------------------------------------- the memory
@pytest.fixture(scope="module")
def template(tmp_path_factory: pytest.TempPathFactory) -> Path:
    folder = tmp_path_factory.mktemp("round2-template")
    memory = folder / "m.sqlite3"
    for args in (["scene", "load", str(ROOT / "tests/data/scenes/experiment1.yaml")],
                 ["run", "--no-sim", "YuMi, pick the green nut!"],
                 ["run", "--no-sim", "pick the screw"]):
        done = subprocess.run([*SEMMEM, *args, "--memory", str(memory)], capture_output=True,
                              text=True, timeout=120, env=_env({}), cwd=folder, check=False)
        assert done.returncode in (0, 1), done.stderr
    return memory


def _env(extra: dict[str, str]) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if not k.startswith("SEMMEM_")
           or k in ("SEMMEM_CACHE_DIR", "SEMMEM_REASONER_CACHE")}
    env.setdefault("SEMMEM_HOME", str(Path(os.environ.get("TMPDIR", "/tmp")) / "round2-home"))
    env.update(extra)
    return env


def fingerprint(memory: Path) -> str:
    """What a memory holds: its quads, its meta table, its ontology file's bytes."""
    con = sqlite3.connect(f"file:{memory}?mode=ro", uri=True)
    try:
        rows = sorted(map(repr, con.execute("SELECT * FROM quads")))
        rows += sorted(map(repr, con.execute("SELECT * FROM semmem_meta")))
    finally:
        con.close()
    rows.append(hashlib.sha256(memory.with_suffix(".owl").read_bytes()).hexdigest())
    return hashlib.sha256("\n".join(rows).encode()).hexdigest()


def _copy_memory(template: Path, target: Path) -> None:
    shutil.copyfile(template, target)
    shutil.copyfile(template.with_suffix(".owl"), target.with_suffix(".owl"))


# ---------------------------------------------------------------------- a listener
class _Counting(http.server.BaseHTTPRequestHandler):
    count = 0

    def _answer(self) -> None:
        type(self).count += 1
        self.send_response(200)
        self.end_headers()
        self.wfile.write(b"{}")

    do_GET = do_POST = _answer

    def log_message(self, *args: Any) -> None:
        pass


@pytest.fixture(scope="module")
def listener() -> Iterator[tuple[int, type[_Counting]]]:
    server = http.server.ThreadingHTTPServer(("127.0.0.1", 0), _Counting)
    thread = threading.Thread(target=server.serve_forever, daemon=True)
    thread.start()
    yield server.server_address[1], _Counting
    server.shutdown()


# ---------------------------------------------------------------------- generated files
def _pcd(header: str, body: bytes) -> bytes:
    return header.encode("ascii") + body


PCD_HEAD = ("VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH {w}\n"
            "HEIGHT {h}\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS {n}\nDATA {data}\n")


def _png(width: int, height: int, bit_depth: int, colour_type: int, rows: bytes) -> bytes:
    def chunk(kind: bytes, data: bytes) -> bytes:
        return (struct.pack(">I", len(data)) + kind + data
                + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))

    ihdr = struct.pack(">IIBBBBB", width, height, bit_depth, colour_type, 0, 0, 0)
    return (b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(rows))
            + chunk(b"IEND", b""))


def _depth_png(width: int, height: int, value: int = 800) -> bytes:
    row = b"\x00" + struct.pack(">H", value) * width
    return _png(width, height, 16, 0, row * height)


GENERATORS: dict[str, Callable[[], bytes]] = {
    "pcd_binary_short": lambda: _pcd(PCD_HEAD.format(w=1000, h=1, n=1000, data="binary"),
                                     bytes(100)),
    "pcd_compressed_lie": lambda: _pcd(PCD_HEAD.format(w=10, h=1, n=10,
                                                       data="binary_compressed"),
                                       struct.pack("<II", 20, 999) + bytes(20)),
    "pcd_grid_mismatch": lambda: _pcd(PCD_HEAD.format(w=100, h=100, n=5, data="ascii"),
                                      b"0 0 1\n" * 5),
    "ply_big_endian_short": lambda: (b"ply\nformat binary_big_endian 1.0\nelement vertex "
                                     b"100000\nproperty float x\nproperty float y\nproperty "
                                     b"float z\nend_header\n" + bytes(10)),
    "ply_face_claim": lambda: (b"ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                               b"property float y\nproperty float z\nelement face 2000000000\n"
                               b"property list uchar int vertex_indices\nend_header\n"
                               b"0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n"),
    "pts_count_claim": lambda: b"99999999999\n0 0 0\n1 1 1\n",
    "xyz_words": lambda: b"the nut is here\nand there\n" * 50,
    "ply_ascii_huge": lambda: (b"ply\nformat ascii 1.0\nelement vertex 4000000000\nproperty "
                               b"float x\nproperty float y\nproperty float z\nend_header\n"
                               b"0 0 0\n"),
    "png_claim_60000": lambda: _png(60000, 60000, 16, 0, b"\x00" * 64)[:200],
    "png_cut": lambda: _depth_png(64, 48)[:33],
    "png_depth_ok": lambda: _depth_png(64, 48),
    "png_depth_4x3": lambda: _depth_png(4, 3),
    "png_gray8": lambda: _png(64, 48, 8, 0, (b"\x00" + b"\x50" * 64) * 48),
    "jpeg_no_sof": lambda: b"\xff\xd8\xff\xe0\x00\x10JFIF\x00\x01\x01\x00\x00\x01\x00\x01"
                           b"\x00\x00\xff\xda\x00\x08\x01\x01\x00\x00?\x00" + bytes(200),
}


def _query_gen(spec: str) -> bytes:
    name, _, arg = spec.partition(":")
    if name == "nested_groups":
        depth = int(arg)
        return ("SELECT * WHERE " + "{ " * depth + "?s ?p ?o" + " }" * depth).encode()
    if name == "long_query":
        filler = "# " + "x" * 70 + "\n"
        text = "SELECT * WHERE { ?s ?p ?o }\n"
        return (text + filler * (int(arg) // len(filler) + 1)).encode()
    if name == "utf16_query":
        return "SELECT * WHERE { ?s ?p ?o }".encode("utf-16")
    raise AssertionError(f"no query generator {name!r}")


# ---------------------------------------------------------------------- set-up
def _fill(value: Any, tmp: Path, port: int) -> Any:
    if isinstance(value, str):
        return value.replace("{tmp}", str(tmp)).replace("{port}", str(port)).replace(
            "{root}", str(ROOT))
    if isinstance(value, list):
        return [_fill(v, tmp, port) for v in value]
    if isinstance(value, dict):
        return {_fill(k, tmp, port): _fill(v, tmp, port) for k, v in value.items()}
    return value


def _set_up(case: dict[str, Any], tmp: Path, template: Path) -> None:
    for step in case.get("setup", []):
        (action, arg), = step.items()
        if action == "mkdir":
            (tmp / arg).mkdir(parents=True)
        elif action == "symlink":
            os.symlink(arg[1], tmp / arg[0])
        elif action == "hardlink":
            os.link(tmp / arg[1], tmp / arg[0])
        elif action == "touch":
            (tmp / arg).touch()
        elif action == "write":
            (tmp / arg[0]).write_text(arg[1])
        elif action == "fifo":
            os.mkfifo(tmp / arg)
        elif action == "copy_memory":
            _copy_memory(template, tmp / arg)
        elif action == "chardev":
            try:
                os.mknod(tmp / arg[0], stat.S_IFCHR | 0o666, os.makedev(arg[1], arg[2]))
            except PermissionError:
                pytest.skip("this user may not make a device node (mknod needs root)")
        else:
            raise AssertionError(f"no set-up step {action!r}")
    if "file" in case:
        name, generator = case["file"]
        (tmp / name).write_bytes(GENERATORS[generator]())
    if "frame" in case:
        _frame(tmp, *case["frame"])


def _frame(tmp: Path, stem: str, spec: dict[str, Any]) -> None:
    import json

    meta: dict[str, Any] = {"fx": 50.0, "fy": 50.0, "cx": 32.0, "cy": 24.0,
                            "depth_scale": 0.001}
    width, height = spec.get("json_size", (64, 48))
    meta.update(width=width, height=height)
    for role in ("depth", "color"):
        if role in spec:
            name = f"{stem}_{role}.png"
            (tmp / name).write_bytes(GENERATORS[spec[role]]())
            meta[role] = name
        elif f"{role}_name" in spec:
            meta[role] = spec[f"{role}_name"]
    (tmp / f"{stem}.json").write_text(json.dumps(meta))


def _kind_of(path: Path) -> str:
    if path.is_symlink():
        return "symlink"
    if not os.path.lexists(path):
        return "absent"
    mode = os.stat(path).st_mode
    return ("chardev" if stat.S_ISCHR(mode) else "fifo" if stat.S_ISFIFO(mode)
            else "dir" if stat.S_ISDIR(mode) else "file" if stat.S_ISREG(mode) else "other")


# ---------------------------------------------------------------------- the cases
@pytest.mark.parametrize("case", CASES, ids=[c["id"] for c in CASES])
def test_held_out_case(case: dict[str, Any], tmp_path: Path, template: Path,
                       listener: tuple[int, type[_Counting]]) -> None:
    port, counter = listener
    case = _fill(case, tmp_path, port)
    _copy_memory(template, tmp_path / "m.sqlite3")
    _set_up(case, tmp_path, template)
    if "query" in case:
        (tmp_path / "q.rq").write_text(case["query"])
    elif "query_gen" in case:
        (tmp_path / "q.rq").write_bytes(_query_gen(case["query_gen"]))
    watched = [tmp_path / "m.sqlite3"]
    if "unchanged_memory" in case:
        watched = [tmp_path / case["unchanged_memory"]]
    before = [fingerprint(m) for m in watched]
    fetched_before = counter.count
    command = ([sys.executable, "-c", case["python"]] if "python" in case
               else [*SEMMEM, *case["run"]])
    started = time.monotonic()
    seconds = float(case.get("seconds", DEFAULT_SECONDS))
    try:
        done = subprocess.run(command, capture_output=True, text=True, cwd=tmp_path,
                              env=_env(case.get("env", {})), timeout=seconds + 30,
                              stdin=subprocess.DEVNULL, check=False)
    except subprocess.TimeoutExpired:
        pytest.fail(f"{case['id']}: no outcome within {seconds + 30:g} s (a hang)")
    elapsed = time.monotonic() - started
    said = done.stdout + done.stderr
    assert "Traceback" not in said and "internal error" not in said, said[-2000:]
    expected = case["exit"] if isinstance(case["exit"], list) else [case["exit"]]
    assert done.returncode in expected, (done.returncode, said[-2000:])
    for words in case.get("says", []):
        assert words in said, (words, said[-2000:])
    assert elapsed <= seconds, f"{elapsed:.1f} s, allowed {seconds:g} s"
    if case.get("unchanged") or "unchanged_memory" in case:
        assert [fingerprint(m) for m in watched] == before, "the memory changed"
    for path, kind in case.get("paths", {}).items():
        target = Path(path) if path.startswith("/") else tmp_path / path
        assert _kind_of(target) == kind, (path, _kind_of(target))
    for path, words in case.get("file_says", {}).items():
        assert words in (tmp_path / path).read_text(), path
    if "fetched" in case:
        assert counter.count - fetched_before == case["fetched"], "a request was fetched"
    leftovers = [p.name for p in tmp_path.iterdir() if p.name.endswith(".tmp")]
    assert not leftovers, f"temporary files left behind: {leftovers}"
