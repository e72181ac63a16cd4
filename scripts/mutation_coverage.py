"""Which tests run which lines: the coverage of each test, measured on the original code, so
that each mutant runs only the tests that execute the statement it changes.

``measure`` runs test files in a few processes at once (shared out by their expected time),
each under coverage.py with one context per test and phase (this module is also the pytest
plugin that switches them: ``-p mutation_coverage``), and returns a ``CoverageMap`` per test
file (a changed test file is measured again alone). A line run while a test was being set up
or torn down (a module's fixture loads a scene once for every test of the file) counts for
every test of that file. Tests that fail on the original code are left out (they would "kill"
every mutant).
"""

from __future__ import annotations

import json
import os
import subprocess
import sys
from collections.abc import Iterable
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

OUT_ENV = "MUTATION_COVERAGE_OUT"
FILES_ENV = "MUTATION_COVERAGE_FILES"


@dataclass
class CoverageMap:
    """What some tests ran.

    Attributes:
        lines: source file -> line -> the tests that ran it.
        durations: test -> seconds (set up, run and torn down, under coverage).
        failed: tests that failed on the original code.
    """

    lines: dict[str, dict[int, set[str]]] = field(default_factory=dict)
    durations: dict[str, float] = field(default_factory=dict)
    failed: set[str] = field(default_factory=set)

    def tests_of(self, path: str, lines: Iterable[int]) -> set[str]:
        by_line = self.lines.get(path, {})
        out: set[str] = set()
        for line in lines:
            out |= by_line.get(line, set())
        return out - self.failed

    def update(self, other: CoverageMap) -> None:
        for path, by_line in other.lines.items():
            mine = self.lines.setdefault(path, {})
            for n, tests in by_line.items():
                mine.setdefault(n, set()).update(tests)
        self.durations.update(other.durations)
        self.failed |= other.failed

    def to_json(self) -> dict[str, Any]:
        return {"lines": {p: {str(n): sorted(t) for n, t in ls.items()}
                          for p, ls in self.lines.items()},
                "durations": self.durations, "failed": sorted(self.failed)}

    @classmethod
    def from_json(cls, data: dict[str, Any]) -> CoverageMap:
        return cls(lines={p: {int(n): set(t) for n, t in ls.items()}
                          for p, ls in data["lines"].items()},
                   durations=data["durations"], failed=set(data["failed"]))


def test_files(root: Path, paths: Iterable[str]) -> list[str]:
    """The test files under ``paths`` (files or folders), relative to ``root``."""
    out: set[str] = set()
    for path in paths:
        full = root / path
        found = [full] if full.is_file() else full.rglob("test_*.py")
        out |= {str(p.relative_to(root)) for p in found if "__pycache__" not in p.parts}
    return sorted(out)


def measure(root: Path, files: list[str], marker: str, tests: list[str], workdir: Path,
            processes: int = 2, weights: dict[str, float] | None = None,
            env: dict[str, str] | None = None) -> dict[str, CoverageMap]:
    """Run the test files ``tests`` (those of them that ``marker`` selects) on the original
    code in ``processes`` processes, measuring which tests run which lines of ``files``;
    returns what each test file ran. ``weights``: a test file's expected seconds, to share
    them out evenly (its size when not given)."""
    def weight(f: str) -> float:
        return (weights or {}).get(f) or (root / f).stat().st_size / 5000

    shards: list[list[str]] = [[] for _ in range(processes)]
    sizes = [0.0] * processes
    for f in sorted(tests, key=lambda f: -weight(f)):
        k = sizes.index(min(sizes))  # the heaviest file first, to the lightest shard
        shards[k].append(f)
        sizes[k] += weight(f)
    workdir.mkdir(parents=True, exist_ok=True)
    running = []
    scripts = str(Path(__file__).resolve().parent)
    for k, shard in enumerate(s for s in shards if s):
        out = workdir / f"coverage-{k}.json"
        out.unlink(missing_ok=True)
        shard_env = {**os.environ, **(env or {}), OUT_ENV: str(out),
                     FILES_ENV: json.dumps([str(root / f) for f in files]),
                     "PYTHONPATH": os.pathsep.join([scripts, os.environ.get("PYTHONPATH", "")])}
        log = (workdir / f"coverage-{k}.log").open("w", encoding="utf-8")
        running.append((subprocess.Popen(
            [sys.executable, "-m", "pytest", "-q", "-p", "mutation_coverage", "-p",
             "no:cacheprovider", "-p", "no:randomly", "-m", marker, *shard],
            cwd=root, env=shard_env, stdout=log, stderr=subprocess.STDOUT), out, log))
    found: dict[str, CoverageMap] = {f: CoverageMap() for f in tests}
    try:
        for process, out, log in running:
            process.wait()
            log.close()
            if not out.exists():
                raise RuntimeError(f"the coverage run wrote nothing (see {log.name})")
            part = json.loads(out.read_text(encoding="utf-8"))
            for path, by_line in part["lines"].items():
                source = str(Path(path).relative_to(root))
                for n, nodes in by_line.items():
                    for node in nodes:
                        mine = found.setdefault(node.split("::", 1)[0], CoverageMap())
                        mine.lines.setdefault(source, {}).setdefault(int(n), set()).add(node)
            for node, seconds in part["durations"].items():
                found.setdefault(node.split("::", 1)[0], CoverageMap()).durations[node] = seconds
            for node in part["failed"]:
                found.setdefault(node.split("::", 1)[0], CoverageMap()).failed.add(node)
    finally:
        for process, _, _ in running:
            if process.poll() is None:
                process.kill()
    return found


# ---------------------------------------------------------------------- the pytest plugin
class _Contexts:
    """Switches coverage.py's context to the test and phase running; records durations and
    failures; writes the lines by test at the end."""

    def __init__(self, out: Path, files: list[str]) -> None:
        import coverage

        self.out = out
        self.files = files
        self.cov = coverage.Coverage(data_file=None, include=files, branch=False)
        self.cov.start()
        self.durations: dict[str, float] = {}
        self.failed: set[str] = set()
        self.by_file: dict[str, list[str]] = {}

    def pytest_collection_finish(self, session: Any) -> None:
        for item in session.items:
            self.by_file.setdefault(item.nodeid.split("::", 1)[0], []).append(item.nodeid)

    def pytest_runtest_logstart(self, nodeid: str, location: Any) -> None:
        self.cov.switch_context(f"{nodeid}|setup")

    def pytest_runtest_call(self, item: Any) -> None:
        self.cov.switch_context(f"{item.nodeid}|call")

    def pytest_runtest_teardown(self, item: Any, nextitem: Any) -> None:
        self.cov.switch_context(f"{item.nodeid}|teardown")

    def pytest_runtest_logreport(self, report: Any) -> None:
        self.durations[report.nodeid] = self.durations.get(report.nodeid, 0.0) + report.duration
        if report.failed:
            self.failed.add(report.nodeid)

    def pytest_sessionfinish(self, session: Any) -> None:
        self.cov.stop()
        data = self.cov.get_data()
        lines: dict[str, dict[str, list[str]]] = {}
        for path in data.measured_files():
            by_line: dict[str, set[str]] = {}
            for n, contexts in data.contexts_by_lineno(path).items():
                tests: set[str] = set()
                for context in contexts:
                    nodeid, _, phase = context.rpartition("|")
                    if not nodeid:
                        continue
                    if phase == "call":
                        tests.add(nodeid)
                    else:  # a fixture's work counts for the tests of its file
                        tests.update(self.by_file.get(nodeid.split("::", 1)[0], [nodeid]))
                if tests:
                    by_line[str(n)] = tests
            lines[path] = {n: sorted(t) for n, t in by_line.items()}
        self.out.write_text(json.dumps({"lines": lines, "durations": self.durations,
                                        "failed": sorted(self.failed)}), encoding="utf-8")


def pytest_configure(config: Any) -> None:
    out = os.environ.get(OUT_ENV)
    if out and not config.pluginmanager.has_plugin("mutation_contexts"):
        files = json.loads(os.environ.get(FILES_ENV, "[]"))
        config.pluginmanager.register(_Contexts(Path(out), files), "mutation_contexts")
