"""The fuzzing campaign: hypothesis draws cases (tests/fuzz/strategies.py), a child process per
store runs them (tests/fuzz/worker.py), and this side keeps the time limit of each case,
counts the outcomes and prints the report.

A case that overruns ``time_limit`` is a hang: its child is killed (a kill in the middle of a
write, which the memory must survive too) and a fresh one started. Every violation of the
contract is saved under ``tests/data/fuzz/found/<kind>/`` (the case's bytes, and a note of
what happened), where the strategies and the tests take it up again.
"""

from __future__ import annotations

import hashlib
import multiprocessing
import time
from collections import Counter
from collections.abc import Callable, Iterable
from dataclasses import dataclass, field
from typing import Any

from hypothesis import HealthCheck, Phase, given, seed, settings

from tests.fuzz.strategies import CORPUS, Case, cases
from tests.fuzz.worker import Outcome, serve

FOUND = CORPUS / "found"
STARTUP_S = 120.0


@dataclass
class Tally:
    """The outcomes of one kind of input on one store."""

    cases: int = 0
    exits: Counter[int] = field(default_factory=Counter)
    violations: Counter[str] = field(default_factory=Counter)
    seconds: float = 0.0
    slowest: float = 0.0

    def add(self, outcome: Outcome) -> None:
        self.cases += 1
        if outcome.exit_code is not None:
            self.exits[outcome.exit_code] += 1
        if outcome.violation:
            self.violations[outcome.violation] += 1
        self.seconds += outcome.seconds
        self.slowest = max(self.slowest, outcome.seconds)


class Worker:
    """A child process running cases on one store; restarted after a hang."""

    def __init__(self, store: str, urls: tuple[str | None, str | None]) -> None:
        self.store, self.urls = store, urls
        self._context = multiprocessing.get_context("spawn")
        self._start()

    def _start(self) -> None:
        self._conn, child = self._context.Pipe()
        self._process = self._context.Process(target=serve, args=(child, self.store, *self.urls),
                                              daemon=True)
        self._process.start()
        if not self._conn.poll(STARTUP_S) or self._conn.recv() != "ready":
            raise RuntimeError(f"the fuzzing worker for {self.store} did not start")

    def run(self, case: Case, time_limit: float) -> Outcome:
        started = time.monotonic()
        try:
            self._conn.send(case)
            if self._conn.poll(time_limit):
                outcome: Outcome = self._conn.recv()
                return outcome
        except (EOFError, OSError) as exc:  # the child died: a crash, not a refusal
            self._restart()
            return Outcome(None, time.monotonic() - started, "traceback",
                           f"the worker died: {exc}")
        self._restart()
        return Outcome(None, time.monotonic() - started, "hang",
                       f"no outcome within {time_limit:g} s")

    def _restart(self) -> None:
        self._process.kill()
        self._process.join()
        self._start()

    def close(self) -> None:
        try:
            self._conn.send(None)
            self._process.join(timeout=30)
        finally:
            if self._process.is_alive():
                self._process.kill()


@dataclass
class Campaign:
    """Run ``counts[kind]`` cases of each kind on each store.

    Args:
        stores: store name -> (query URL, update URL) (``embedded``: (None, None)).
        counts: kind -> number of cases per store.
        time_limit: seconds one case may take.
        seed: hypothesis's seed (None: the loaded profile's, deterministic in the tests).
        save: keep the cases that violate the contract under ``FOUND``.
        progress: called with a line every ``progress_every`` cases and after each kind.
        progress_every: cases between two progress lines within a kind.
    """

    stores: dict[str, tuple[str | None, str | None]]
    counts: dict[str, int]
    time_limit: float = 15.0
    seed: int | None = None
    save: bool = True
    progress: Callable[[str], None] | None = None
    progress_every: int = 2000
    tallies: dict[tuple[str, str], Tally] = field(default_factory=dict)
    found: list[tuple[Case, Outcome]] = field(default_factory=list)

    def run(self) -> dict[tuple[str, str], Tally]:
        for store, urls in self.stores.items():
            worker = Worker(store, urls)
            try:
                for kind, count in self.counts.items():
                    if count > 0:
                        self._kind(worker, store, kind, count)
            finally:
                worker.close()
        return self.tallies

    def _kind(self, worker: Worker, store: str, kind: str, count: int) -> None:
        tally = self.tallies.setdefault((kind, store), Tally())
        started = time.monotonic()

        def one(case: Case) -> None:
            outcome = worker.run(case, self.time_limit)
            tally.add(outcome)
            if outcome.violation:
                self.found.append((case, outcome))
                if self.save:
                    _save(case, outcome, store)
            if self.progress is not None and tally.cases % self.progress_every == 0:
                self._report_progress(kind, store, tally, started)

        options: dict[str, Any] = {
            "max_examples": count, "deadline": None, "database": None,
            "phases": [Phase.generate], "suppress_health_check": list(HealthCheck)}
        if self.seed is not None:
            options["derandomize"] = False
        test = settings(**options)(given(cases(kind))(one))
        if self.seed is not None:
            test = seed(self.seed)(test)
        test()
        if self.progress is not None:
            self._report_progress(kind, store, tally, started)

    def _report_progress(self, kind: str, store: str, tally: Tally, started: float) -> None:
        assert self.progress is not None
        exits = ", ".join(f"{n:,} x {code}" for code, n in sorted(tally.exits.items()))
        self.progress(f"{kind:<13} {store:<9} {tally.cases:>7} cases in "
                      f"{time.monotonic() - started:7.1f} s, "
                      f"{sum(tally.violations.values())} violations (exits {exits or 'none'})")


def _save(case: Case, outcome: Outcome, store: str) -> None:
    folder = FOUND / case.kind
    folder.mkdir(parents=True, exist_ok=True)
    name = hashlib.sha256(case.data).hexdigest()[:16]
    (folder / f"{name}.case").write_bytes(case.data)
    (folder / f"{name}.note").write_text(
        f"store: {store}\nmade by: {case.how}\nviolation: {outcome.violation}\n"
        f"{outcome.detail}\n", encoding="utf-8")


def report(tallies: dict[tuple[str, str], Tally], wall_s: float) -> str:
    """The campaign's table."""
    rows = [("input", "store", "cases", "exit 0", "exit 1", "exit 2", "violations",
             "mean ms", "max s")]
    total = Tally()
    for (kind, store), t in sorted(tallies.items()):
        rows.append((kind, store, f"{t.cases:,}", f"{t.exits[0]:,}", f"{t.exits[1]:,}",
                     f"{t.exits[2]:,}", _violations(t.violations),
                     f"{1000 * t.seconds / max(t.cases, 1):.1f}", f"{t.slowest:.2f}"))
        total.cases += t.cases
        total.exits.update(t.exits)
        total.violations.update(t.violations)
        total.seconds += t.seconds
        total.slowest = max(total.slowest, t.slowest)
    rows.append(("all", "", f"{total.cases:,}", f"{total.exits[0]:,}", f"{total.exits[1]:,}",
                 f"{total.exits[2]:,}", _violations(total.violations),
                 f"{1000 * total.seconds / max(total.cases, 1):.1f}", f"{total.slowest:.2f}"))
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    lines = ["| " + " | ".join(c.ljust(w) for c, w in zip(r, widths, strict=True)) + " |"
             for r in rows]
    lines.insert(1, "| " + " | ".join("-" * w for w in widths) + " |")
    lines.append(f"\n{total.cases:,} cases, {sum(total.violations.values())} contract "
                 f"violations, {wall_s / 60:.1f} min")
    return "\n".join(lines)


def _violations(counter: Iterable[tuple[str, int]] | Counter[str]) -> str:
    items = counter.items() if isinstance(counter, Counter) else counter
    found = [f"{n} {what}" for what, n in sorted(items) if n]
    return ", ".join(found) or "0"
