"""Experience: how often each action individual was tried on objects of each type in the
cell, and how often it worked, counted from the history's executed plan steps and from the
summaries of old episodes (``semmem.memory.episodes``). The planner prefers, between equally
specific actions, the one that worked (``Experience.preference``).
"""

from __future__ import annotations

from collections import Counter
from dataclasses import dataclass

from semmem.memory.store import KnowledgeStore
from semmem.memory.terms import local_name


@dataclass(frozen=True)
class Experience:
    """Executed attempts of an action on objects of a type, and how many succeeded."""

    attempts: int = 0
    successes: int = 0

    @property
    def preference(self) -> float:
        """The success rate with one success and one failure assumed beforehand (0.5 for an
        action never tried): what the planner prefers actions by."""
        return (self.successes + 1) / (self.attempts + 2)

    def describe(self) -> str:
        if not self.attempts:
            return "never tried"
        return f"worked {self.successes} of {self.attempts} times"


def experience(store: KnowledgeStore) -> dict[tuple[str, str], Experience]:
    """Executed attempts and successes per (action individual, type), over the episodes
    and the summaries of old ones."""
    attempts: Counter[tuple[str, str]] = Counter()
    successes: Counter[tuple[str, str]] = Counter()
    for action, typ, success in store.history_select("history_experience"):
        key = (local_name(str(action)), local_name(str(typ)))
        attempts[key] += 1
        successes[key] += int(str(success))
    for counted, (count, ok) in summary_counts(store).items():
        if counted.startswith("experience|"):
            _, action, typ = counted.split("|", 2)
            attempts[(action, typ)] += count
            successes[(action, typ)] += ok
    return {k: Experience(attempts[k], successes[k]) for k in attempts}


def summary_counts(store: KnowledgeStore) -> dict[str, tuple[int, int]]:
    """The summaries' counts by key (``experience|a|T``, ``word|w`` …): (count, successes)."""
    out: dict[str, tuple[int, int]] = {}
    for _, key, count, ok in store.history_select("history_counts"):
        n, m = out.get(str(key), (0, 0))
        out[str(key)] = (n + int(str(count)), m + (int(str(ok)) if ok is not None else 0))
    return out


