"""Experience: how often each action individual was tried on objects of each type in the
cell, and how often it worked, counted from the history's executed plan steps and from the
summaries of old episodes (``semmem.memory.episodes``), with the causes of the failures the
kept episodes name. The planner prefers, between equally specific actions, the one that worked
(``Experience.preference``); an action that failed at least ``KEEPS_FAILING`` times and more
often than it worked ``keeps_failing`` (``semmem history --experience`` says so).
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass, field

from semmem.memory.store import KnowledgeStore
from semmem.memory.terms import local_name

KEEPS_FAILING = 2
"""Failures (more than successes) after which an action keeps failing."""


@dataclass(frozen=True)
class Experience:
    """Executed attempts of an action on objects of a type, how many succeeded, and the
    causes of the failures the kept episodes name (most frequent first)."""

    attempts: int = 0
    successes: int = 0
    causes: tuple[tuple[str, int], ...] = field(default=(), compare=False)

    @property
    def keeps_failing(self) -> bool:
        """It failed at least ``KEEPS_FAILING`` times, and more often than it worked."""
        failures = self.attempts - self.successes
        return failures >= KEEPS_FAILING and failures > self.successes

    @property
    def preference(self) -> float:
        """The success rate with one success and one failure assumed beforehand (0.5 for an
        action never tried): what the planner prefers actions by."""
        return (self.successes + 1) / (self.attempts + 2)

    def describe(self) -> str:
        if not self.attempts:
            return "never tried"
        why = (" (" + ", ".join(f"{cause} {n}" for cause, n in self.causes) + ")"
               if self.causes else "")
        return (f"worked {self.successes} of {self.attempts} times{why}"
                + ("; it keeps failing" if self.keeps_failing else ""))


def experience(store: KnowledgeStore) -> dict[tuple[str, str], Experience]:
    """Executed attempts and successes per (action individual, type), over the episodes
    and the summaries of old ones."""
    attempts: Counter[tuple[str, str]] = Counter()
    successes: Counter[tuple[str, str]] = Counter()
    causes: dict[tuple[str, str], Counter[str]] = {}
    for action, typ, success, cause in store.history_select("history_experience"):
        key = (local_name(str(action)), local_name(str(typ)))
        attempts[key] += 1
        successes[key] += int(str(success))
        if cause is not None and not int(str(success)):
            causes.setdefault(key, Counter())[str(cause)] += 1
    for counted, (count, ok) in summary_counts(store).items():
        if counted.startswith("experience|"):
            _, action, typ = counted.split("|", 2)
            attempts[(action, typ)] += count
            successes[(action, typ)] += ok
    return {k: Experience(attempts[k], successes[k],
                          tuple(sorted(causes.get(k, Counter()).items(),
                                       key=lambda c: (-c[1], c[0]))))
            for k in attempts}


def summary_counts(store: KnowledgeStore) -> dict[str, tuple[int, int]]:
    """The summaries' counts by key (``experience|a|T``, ``word|w`` …): (count, successes)."""
    out: dict[str, tuple[int, int]] = {}
    for _, key, count, ok in store.history_select("history_counts"):
        n, m = out.get(str(key), (0, 0))
        out[str(key)] = (n + int(str(count)), m + (int(str(ok)) if ok is not None else 0))
    return out


