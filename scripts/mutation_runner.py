"""Running mutants: each in a process forked from one that has imported the tests, against
the tests that run the statement it changes, fastest first, stopping at the first failure.

The parent process works in the mutated copy of the project (``.mutation/tree``) with that
copy first on ``sys.path``; it collects the tests once (so that the forked children import
nothing again), then forks one child per mutant, ``jobs`` at a time. A child makes its mutant
the active one (mutmut's trampolines read it), gets its own copy of the warm caches (a mutant
of code that writes a cache must not leave its results to the next; hard links, as the caches
replace their files rather than write into them), its own temporary folder and process group,
a CPU-time limit, and runs pytest with ``-x``. The parent kills a child's
whole group when it runs past its wall-clock limit (a mutant that loops), and after it ends
(a JVM it left behind).
"""

from __future__ import annotations

import contextlib
import json
import os
import resource
import shutil
import signal
import sys
import tempfile
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

CACHE_VARIABLES = ("SEMMEM_CACHE_DIR", "SEMMEM_REASONER_CACHE")


@dataclass(frozen=True)
class Job:
    """One mutant to run: its name, its tests (fastest first) and its limit in seconds."""

    mutant: str
    tests: tuple[str, ...]
    limit: float


@dataclass(frozen=True)
class Outcome:
    """How a mutant's tests ended.

    Attributes:
        mutant: its name.
        status: ``killed`` (a test failed), ``survived``, ``timeout`` (past its limit: a
            loop the tests would notice), ``crashed`` (the process died otherwise: killed
            too), ``no tests`` (pytest collected none of them: suspicious), ``error``
            (pytest refused the command: a test id it did not find).
        killed_by: the first test that failed.
        seconds: wall time.
        tests: how many tests it was given.
    """

    mutant: str
    status: str
    killed_by: str | None
    seconds: float
    tests: int


class Runner:
    """Runs mutants of the copy at ``tree`` under pytest's ``marker`` expression."""

    def __init__(self, tree: Path, marker: str, caches: dict[str, Path], jobs: int = 2
                 ) -> None:
        self.tree = tree.resolve()
        self.marker = marker
        self.caches = caches
        self.jobs = jobs
        # beside the caches: a hard link cannot cross file systems
        self.scratch = Path(tempfile.mkdtemp(prefix="run-", dir=self.tree.parent))

    def warm_up(self, test_files: Sequence[str]) -> set[str]:
        """Enter the copy and import the tests (and, through them, the mutated code).

        Returns:
            The ids of the tests collected in the copy.
        """
        os.chdir(self.tree)
        sys.path[:] = [str(self.tree), *(p for p in sys.path
                                          if Path(p or ".").resolve() != self.tree)]
        os.environ["PYTHONPATH"] = str(self.tree)  # for the processes tests start
        os.environ.setdefault("OMP_NUM_THREADS", "1")
        import pytest
        from mutmut.mutation.trampoline import set_mutant_under_test

        set_mutant_under_test("")
        collected = _Collected()
        with _quiet():
            pytest.main(["--collect-only", "-q", "-p", "no:cacheprovider", "-m", self.marker,
                         *test_files], plugins=[collected])
        return collected.ids

    def check(self, tests: Sequence[str]) -> None:
        """The tests pass with no mutant active, and fail with every function broken
        (mutmut's ``fail``): else the scores would mean nothing.

        Raises:
            RuntimeError: either is not so.
        """
        clean = self._run_one(Job("", tuple(tests), 600.0))
        if clean.status != "survived":
            raise RuntimeError(f"the tests fail on the unmutated copy ({clean.killed_by}); "
                               f"see {self.scratch}")
        broken = self._run_one(Job("fail", tuple(tests), 600.0))
        if broken.status not in ("killed", "crashed"):
            raise RuntimeError("the tests pass with every function broken: the copy's code "
                               "is not the code the tests import")

    def run(self, jobs: Sequence[Job], done: Callable[[Outcome], None]) -> None:
        """Run ``jobs``, ``self.jobs`` at a time, reporting each outcome to ``done``."""
        queue = list(jobs)
        running: dict[int, tuple[Job, float, Path]] = {}
        try:
            while queue or running:
                while queue and len(running) < self.jobs:
                    job = queue.pop(0)
                    pid, folder = self._start(job)
                    running[pid] = (job, time.perf_counter(), folder)
                pid, status = os.waitpid(-1, os.WNOHANG)
                if pid == 0:
                    now = time.perf_counter()
                    for child, (job, started, _) in list(running.items()):
                        if now - started > job.limit:
                            _kill_group(child)
                    time.sleep(0.05)
                    continue
                if pid not in running:
                    continue
                job, started, folder = running.pop(pid)
                done(self._finish(pid, status, job, time.perf_counter() - started, folder))
        finally:
            for child in running:
                _kill_group(child)
            shutil.rmtree(self.scratch, ignore_errors=True)

    def _run_one(self, job: Job) -> Outcome:
        pid, folder = self._start(job)
        started = time.perf_counter()
        while True:
            done, status = os.waitpid(pid, os.WNOHANG)
            if done:
                return self._finish(pid, status, job, time.perf_counter() - started, folder,
                                    keep=True)
            if time.perf_counter() - started > job.limit:
                _kill_group(pid)
            time.sleep(0.05)

    def _start(self, job: Job) -> tuple[int, Path]:
        folder = Path(tempfile.mkdtemp(prefix="m-", dir=self.scratch))
        caches = {}
        for variable, source in self.caches.items():
            copy = folder / "cache" / variable
            if source.exists():  # linked, not copied: the caches replace files, never
                # write into them (os.replace), so the warm files stay as they are
                shutil.copytree(source, copy, symlinks=True, copy_function=os.link)
            caches[variable] = copy
        pid = os.fork()
        if pid == 0:  # the child: never returns
            _child(job, folder, caches, self.marker)
        return pid, folder

    def _finish(self, pid: int, status: int, job: Job, seconds: float, folder: Path,
                keep: bool = False) -> Outcome:
        _kill_group(pid)  # what the tests started and left behind
        report = folder / "outcome.json"
        code = None
        failed = None
        if report.exists():
            data = json.loads(report.read_text(encoding="utf-8"))
            code, failed = data["code"], data["failed"]
        if os.WIFSIGNALED(status) and os.WTERMSIG(status) in (signal.SIGKILL, signal.SIGXCPU):
            outcome = "timeout"
        elif code is None:
            outcome = "crashed"
        elif code == 0:
            outcome = "survived"
        elif code == 5:
            outcome = "no tests"
        elif code == 4:  # pytest's usage error: a test id it could not find
            outcome = "error"
        else:
            outcome = "killed"
        if not keep:
            shutil.rmtree(folder, ignore_errors=True)
        return Outcome(job.mutant, outcome, failed, round(seconds, 2), len(job.tests))


class _Collected:
    """A pytest plugin that keeps the ids of the tests a collection found."""

    def __init__(self) -> None:
        self.ids: set[str] = set()

    def pytest_collection_finish(self, session: Any) -> None:
        self.ids.update(item.nodeid for item in session.items)


def _child(job: Job, folder: Path, caches: dict[str, Path], marker: str) -> None:
    code = 3
    try:
        os.setpgrp()
        log = os.open(folder / "pytest.log", os.O_WRONLY | os.O_CREAT | os.O_TRUNC)
        os.dup2(log, 1)
        os.dup2(log, 2)
        cpu = int(job.limit) + 1
        resource.setrlimit(resource.RLIMIT_CPU, (cpu, cpu + 5))
        for variable, path in caches.items():
            os.environ[variable] = str(path)
        import pytest
        from mutmut.mutation.trampoline import set_mutant_under_test

        set_mutant_under_test(job.mutant)
        first = _FirstFailure()
        # --tb=no: a traceback through a mutated file (every mutant of a module in one file,
        # tens of thousands of lines) has pytest parse that file once per frame, 10 s or more
        # for a failure; only the failing test's id is wanted
        options = ["-x", "-q", "--tb=no", "-p", "no:cacheprovider", "-p", "no:randomly",
                   "--basetemp", str(folder / "tmp"), "-m", marker]
        code = int(pytest.main([*options, *job.tests], plugins=[first]))
        if code == 4:
            # a test id not found: the mutant changed what a parametrisation's ids are made
            # of (every id was collected on the clean copy), so run the tests' functions
            # with whatever parameters they now have
            functions = sorted({t.split("[", 1)[0] for t in job.tests})
            code = int(pytest.main([*options, *functions], plugins=[first]))
        (folder / "outcome.json").write_text(json.dumps({"code": code, "failed": first.failed}),
                                             encoding="utf-8")
    finally:
        os._exit(code)


class _FirstFailure:
    def __init__(self) -> None:
        self.failed: str | None = None

    def pytest_runtest_logreport(self, report: Any) -> None:
        if report.failed and self.failed is None:
            self.failed = report.nodeid


def _kill_group(pid: int) -> None:
    with contextlib.suppress(ProcessLookupError, PermissionError):
        os.killpg(pid, signal.SIGKILL)


class _quiet:
    """Standard output and error to /dev/null (the warm-up's collection report)."""

    def __enter__(self) -> None:
        sys.stdout.flush()
        sys.stderr.flush()
        self.saved = (os.dup(1), os.dup(2))
        null = os.open(os.devnull, os.O_WRONLY)
        os.dup2(null, 1)
        os.dup2(null, 2)
        os.close(null)

    def __exit__(self, *exc: object) -> None:
        sys.stdout.flush()
        sys.stderr.flush()
        os.dup2(self.saved[0], 1)
        os.dup2(self.saved[1], 2)
        for fd in self.saved:
            os.close(fd)
