"""One answered dialogue, all or nothing: what it learned and its instruction's episode.

A dialogue learns step by step (a type, then the action for it), and each step must be in
memory before the next question is grounded, so each is its own transaction. What makes them
one: the first step marks the dialogue open in the history graph, in its own transaction
(``OpenDialogue``: its owner process, when it began, its instruction), every step links its
learning episode to that mark, and the transaction that keeps the instruction's episode drops
the mark. A dialogue that ends any other way is undone:

- in its own process, at once: an exception that ends the run, or an episode that could not
  be kept, undoes the steps (``undo``);
- after its process was killed: the next process that opens the memory finds the mark of an
  owner that is gone and undoes the steps, recording a forgetting episode that says why
  (``recover``). An owner is gone when it ran on this machine (same host name and boot) and
  its process is not running any more (its id unused, or used by a process started at
  another time); a dialogue of another machine's process (a SPARQL server shared by cells)
  is taken as gone after ``FOREIGN_OPEN_S`` seconds.

So after any kill, at every transaction boundary, the memory holds all of a dialogue (its
steps and its episode) or none of it, as the next command sees it.
"""

from __future__ import annotations

import datetime as dt
import logging
import os
import socket
import uuid
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field
from typing import TYPE_CHECKING

from semmem.errors import SemmemError
from semmem.memory.episodes import EpisodeKind, h, now, parse_time, sm
from semmem.memory.history_changes import HistoryChange
from semmem.memory.store import KnowledgeStore
from semmem.memory.terms import IRI, RDF_TYPE

if TYPE_CHECKING:
    from semmem.memory.validation import Validator

log = logging.getLogger("semmem")

FOREIGN_OPEN_S = 24 * 3600.0
"""How long a dialogue of another machine's process may stay open before it is undone."""
QUERY = "history_open_dialogues"


def process_identity(pid: int | None = None) -> str:
    """This process (or ``pid``) as a dialogue's owner: host, boot, process id, start time."""
    pid = os.getpid() if pid is None else pid
    return f"{socket.gethostname()} {_boot_id()} {pid} {_start_time(pid)}"


def owner_gone(owner: str, began: dt.datetime, *, now_: dt.datetime | None = None) -> bool:
    """Whether the process ``owner`` names (``process_identity``) has ended."""
    parts = owner.split(" ")
    if len(parts) != 4:
        return True  # not written by semmem: nobody owns it
    host, boot, pid, start = parts
    if host != socket.gethostname() or boot != _boot_id():
        if host == socket.gethostname():
            return True  # this machine, rebooted since
        age = ((now_ or dt.datetime.now(dt.UTC)) - began).total_seconds()
        return age > FOREIGN_OPEN_S
    try:
        number = int(pid)
    except ValueError:
        return True
    return _start_time(number) != start


def _boot_id() -> str:
    try:
        with open("/proc/sys/kernel/random/boot_id", encoding="ascii") as handle:
            return handle.read().strip() or "-"
    except OSError:
        return "-"


def _start_time(pid: int) -> str:
    """The process's start time since boot (clock ticks), or ``-`` when none runs."""
    try:
        with open(f"/proc/{pid}/stat", encoding="ascii", errors="replace") as handle:
            return handle.read().rsplit(")", 1)[1].split()[19]
    except (OSError, IndexError):
        return "-"


@dataclass
class DialogueMark:
    """The mark of one dialogue of this process: written with its first learning step."""

    instruction: str
    cell: str
    node: IRI = field(default_factory=lambda: h(f"dialogue_{uuid.uuid4().hex}"))
    began: dt.datetime = field(default_factory=now)
    episodes: list[IRI] = field(default_factory=list)

    def step_change(self, episode: IRI) -> HistoryChange:
        """What a learning step of this dialogue writes beside its episode: the mark (the
        same values each time) and the episode's link to it."""
        self.episodes.append(episode)
        return HistoryChange(add=((episode, sm("inOpenDialogue"), self.node),), replace=(
            (self.node, IRI(RDF_TYPE), sm("OpenDialogue")),
            (self.node, sm("ownedBy"), process_identity()),
            (self.node, sm("atTime"), self.began),
            (self.node, sm("inCell"), self.cell),
            (self.node, sm("instruction"), self.instruction)))

    def closing(self) -> HistoryChange:
        """What the instruction's episode writes with it: the mark dropped."""
        return HistoryChange(drop=(self.node,))


@dataclass(frozen=True)
class OpenDialogue:
    """A dialogue's mark as the history holds it."""

    node: IRI
    owner: str
    began: dt.datetime
    instruction: str
    episodes: tuple[str, ...]


def open_dialogues(store: KnowledgeStore) -> list[OpenDialogue]:
    """The dialogues marked open in the history."""
    found: dict[str, dict[str, object]] = {}
    for node, owner, time, instruction, episode in store.history_select(QUERY):
        entry = found.setdefault(str(node), {"owner": str(owner), "time": time,
                                             "instruction": str(instruction), "eps": []})
        if episode is not None:
            eps = entry["eps"]
            assert isinstance(eps, list)
            eps.append(str(episode).rsplit("#", 1)[-1])
    return [OpenDialogue(IRI(node), str(e["owner"]), parse_time(e["time"]),
                         str(e["instruction"]), tuple(sorted({str(x) for x in _listed(e["eps"])})))
            for node, e in sorted(found.items())]


def undo(store: KnowledgeStore, validator: Validator, node: IRI, episode_ids: Sequence[str],
         reason: str, skill_names: Sequence[str] | None = None) -> list[str]:
    """Undo the learning steps of a dialogue (and the later steps that build on them), drop
    its mark, and record a forgetting episode whose first fact is ``reason``; all in one
    transaction. Returns what was undone, in words (empty: nothing was left to undo).

    Raises:
        SemmemError: the store refused it (the mark stays: the next opening tries again).
    """
    from semmem.history import episodes
    from semmem.learning.forgetting import apply_forgetting, dependants, plan_undoing

    ids = set(episode_ids)
    active = [e for e in episodes(store) if e.kind == EpisodeKind.LEARNING
              and e.undone_by is None and e.undo]
    steps = [e for e in active if e.id in ids]
    if not steps:
        store.update_history(HistoryChange(drop=(node,)))
        return []
    chosen = {e.id: e for e in steps}
    for step in steps:
        for later in dependants(step, [e for e in active if e.time >= step.time]):
            chosen.setdefault(later.id, later)
    plan = plan_undoing(store, list(chosen.values()), reason=reason,
                        also=HistoryChange(drop=(node,)))
    apply_forgetting(store, validator, plan, "undoing the dialogue's learning",
                     skill_names=skill_names)
    return list(plan.facts)


def recover(store: KnowledgeStore, validator: Callable[[], Validator],
            skill_names: Sequence[str] | None = None) -> list[str]:
    """Undo the dialogues whose owner is gone (``owner_gone``); returns what was undone.

    A store that cannot say (an old server without the history graph) or refuses is logged,
    never fails the opening: the next opening tries again.
    """
    try:
        if not store.may_hold_instances(sm("OpenDialogue")):
            return []
        found = [d for d in open_dialogues(store) if owner_gone(d.owner, d.began)]
    except SemmemError as exc:
        log.debug("open dialogues not looked for: %s", exc)
        return []
    undone: list[str] = []
    for dialogue in found:
        reason = (f"undone: the dialogue of {dialogue.instruction!r} (begun "
                  f"{dialogue.began.isoformat()}) ended before its episode was kept")
        try:
            facts = undo(store, validator(), dialogue.node, dialogue.episodes, reason,
                         skill_names)
        except SemmemError as exc:
            log.warning("the learning of a dialogue that ended half-way (%r) could not be "
                        "undone yet: %s", dialogue.instruction, exc)
            continue
        log.warning("%s; %s", reason, "; ".join(facts[1:]) or "it had learned nothing")
        undone.extend(facts)
    return undone


def _listed(value: object) -> list[object]:
    return value if isinstance(value, list) else []
