"""The memory's life: its history of instructions, plans, outcomes and learning steps, the
experience counted from it, what was learned and never used, and the history's bounds.

- ``record_run`` keeps one episode per instruction run (``semmem.memory.episodes``), with the
  plan, the outcome of each step and the words and types it used; ``learning_history`` the
  episode of a learning step (written by the store in the same transaction as the step).
- ``experience`` counts, per action individual and type, the executed attempts and the
  successes; the planner prefers, between equally specific actions, the one that worked
  (``preference``).
- The history is bounded: when it holds more than ``max_episodes`` instruction and forgetting
  episodes, the oldest tenth of them becomes a ``HistorySummary`` of counts (episodes by kind
  and status, experience, use of words, types and actions), in the same transaction as their
  removal, so nothing that the counts are made of is lost. Learning episodes that are not
  undone are never summarised: ``forget`` needs them; an undone one carries its own mark
  (``undoneBy``) and goes with the forgetting that undid it. At most ``MAX_SUMMARIES``
  summaries are kept: the oldest are merged into one.
- ``unused`` lists what was learned and is still known but never used since.
- Settings (``max_episodes``, ``unseen_seconds``: how long a scene individual that perception
  stopped seeing is kept) are kept in the history graph, shared by every cell.
"""

from __future__ import annotations

import datetime as dt
import itertools
import json
import logging
import re
from collections import Counter
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from typing import TYPE_CHECKING, Any

from semmem.errors import BadInputError, SemmemError
from semmem.memory.changes import Learning, SceneChange
from semmem.memory.episodes import (
    MAX_CANDIDATES,
    SETTINGS,
    Episode,
    EpisodeKind,
    StepRecord,
    episodes_from_rows,
    exchanges_text,
    h,
    new_id,
    now,
    parse_time,
    sm,
    step_nodes,
)
from semmem.memory.experience import Experience, experience, summary_counts
from semmem.memory.history_changes import HistoryChange, HistoryTriple
from semmem.memory.store import KnowledgeStore
from semmem.memory.terms import IRI, RDF_TYPE, local_name

if TYPE_CHECKING:
    from semmem.session import RunResult

log = logging.getLogger("semmem")

DEFAULT_MAX_EPISODES = 1000
MIN_MAX_EPISODES = 10
MAX_MAX_EPISODES = 1_000_000
MAX_UNSEEN_SECONDS = 10_000_000.0
PRUNE_SHARE = 0.1
"""When the history is full, this share of it (the oldest) becomes one summary."""
MAX_SUMMARIES = 10
"""Summaries the history keeps; beyond, the oldest are merged into one."""
_WORD = re.compile(r"[a-z][a-z'-]*")


@dataclass(frozen=True)
class HistorySettings:
    """How the memory keeps its history (shared by every cell of a store).

    Attributes:
        max_episodes: instruction and forgetting episodes kept before the oldest are
            summarised into counts.
        unseen_seconds: how long a scene individual that perception stopped seeing is kept
            (0: it leaves the scene graph at once, as it always did).
    """

    max_episodes: int = DEFAULT_MAX_EPISODES
    unseen_seconds: float = 0.0


@dataclass(frozen=True)
class UnusedTerm:
    """Something learned, still known, and never used since it was learned."""

    term: str
    kind: str
    learned: dt.datetime
    episode: str

    def to_json(self) -> dict[str, Any]:
        return {"term": self.term, "kind": self.kind, "learned": self.learned.isoformat(),
                "episode": self.episode}


# ---------------------------------------------------------------------- settings
def settings(store: KnowledgeStore) -> HistorySettings:
    """The history's settings (defaults when none were set)."""
    rows = store.history_select("history_settings")
    if not rows:
        return HistorySettings()
    top, unseen = rows[0]
    return HistorySettings(
        max_episodes=int(str(top)) if top is not None else DEFAULT_MAX_EPISODES,
        unseen_seconds=float(str(unseen)) if unseen is not None else 0.0)


def set_settings(store: KnowledgeStore, *, max_episodes: int | None = None,
                 unseen_seconds: float | None = None) -> HistorySettings:
    """Change the history's settings; returns them.

    Raises:
        BadInputError: a value out of range (nothing is changed).
    """
    if max_episodes is not None and not MIN_MAX_EPISODES <= max_episodes <= MAX_MAX_EPISODES:
        raise BadInputError(f"the history keeps {MIN_MAX_EPISODES} to {MAX_MAX_EPISODES:,} "
                            f"episodes; got {max_episodes}")
    if unseen_seconds is not None and not 0.0 <= unseen_seconds <= MAX_UNSEEN_SECONDS:
        raise BadInputError(f"expected 0 to {MAX_UNSEEN_SECONDS:,.0f} seconds for keeping "
                            f"unseen objects; got {unseen_seconds}")
    current = settings(store)
    new = HistorySettings(
        max_episodes=current.max_episodes if max_episodes is None else int(max_episodes),
        unseen_seconds=current.unseen_seconds if unseen_seconds is None
        else float(unseen_seconds))
    store.update_history(HistoryChange(replace=(
        (SETTINGS, IRI(RDF_TYPE), sm("HistorySettings")),
        (SETTINGS, sm("maxEpisodes"), new.max_episodes),
        (SETTINGS, sm("unseenSeconds"), new.unseen_seconds))))
    return new


# ---------------------------------------------------------------------- reading
def episodes(store: KnowledgeStore) -> list[Episode]:
    """Every episode the history holds, oldest first."""
    rows = store.history_select("history_episodes")
    if not rows:
        return []
    return episodes_from_rows(rows, store.history_select("history_steps"))


def summarised(store: KnowledgeStore) -> dict[str, Any]:
    """What the summaries of old episodes hold: how many, from when to when, and the
    episodes by kind and status."""
    heads = store.history_select("history_summaries")
    counts = summary_counts(store)
    by_kind = {k.split("|", 1)[1]: n for k, (n, _) in counts.items() if k.startswith("episodes|")}
    times = [(parse_time(a), parse_time(b)) for _, _, a, b in heads]
    return {"summaries": len(heads), "episodes": sum(int(str(r[1])) for r in heads),
            "from": min(t[0] for t in times).isoformat() if times else None,
            "until": max(t[1] for t in times).isoformat() if times else None,
            "by_kind_and_status": dict(sorted(by_kind.items()))}


# ---------------------------------------------------------------------- recording
def record_run(store: KnowledgeStore, result: RunResult,
               scene_change: SceneChange | None = None,
               also: HistoryChange | None = None) -> Episode | None:
    """Keep one instruction's episode (and summarise the oldest episodes when the history is
    full), with ``scene_change`` (the objects the run acted on, as the scene's last
    referents) in the same transaction where the store can, and ``also`` in the same
    history change (the closing of its dialogue, ``semmem.learning.dialogues``). A history
    that cannot be written is logged, never fails the run; the scene change is applied all
    the same.

    Returns:
        The episode kept, or None when it could not be.
    """
    try:
        episode = instruction_episode(store, result)
        change = HistoryChange(add=tuple(episode.triples()))
        if also is not None:
            change = change + also
        for _attempt in range(3):
            limits, held = held_episodes(store)
            prune = prune_change(store, limits, adding=1, held=held)
            if store.apply_with_history(scene_change,
                                        change + prune if prune is not None else change):
                if prune is None:  # one more episode, and nothing else changed by us
                    _remember_held(store, limits, held + 1)
                return episode
        log.warning("the history was not kept for %r: other processes kept summarising it",
                    result.instruction)
    except SemmemError as exc:
        log.warning("the history was not kept for %r: %s", result.instruction, exc)
    if scene_change is not None:
        store.apply_scene_change(scene_change)
    return None


@dataclass(frozen=True)
class HeldEpisodes:
    """The history's settings and how many instruction and forgetting episodes it holds, as
    read at one state of the history (``KnowledgeStore.history_token``)."""

    token: object
    limits: HistorySettings
    held: int


def held_episodes(store: KnowledgeStore) -> tuple[HistorySettings, int]:
    """The history's settings and its count of instruction and forgetting episodes: read
    from the store, or, while the history is as this process last counted it, remembered
    (``KnowledgeStore.held_episodes``), so that an instruction does not count them again."""
    token = store.history_token()
    memo = store.held_episodes
    if token is not None and isinstance(memo, HeldEpisodes) and memo.token == token:
        return memo.limits, memo.held
    limits = settings(store)
    held = sum(int(str(row[0])) for kind in (EpisodeKind.INSTRUCTION, EpisodeKind.FORGETTING)
               for row in store.history_select("history_count", [str(kind)]))
    _remember_held(store, limits, held)
    return limits, held


def _remember_held(store: KnowledgeStore, limits: HistorySettings, held: int) -> None:
    token = store.history_token()
    store.held_episodes = HeldEpisodes(token, limits, held) if token is not None else None


def instruction_episode(store: KnowledgeStore, result: RunResult) -> Episode:
    """The episode of one instruction run."""
    lexicon = store.lexicon()
    steps = tuple(StepRecord(
        index=i, action=s.step.action_individual, target=s.step.target.name,
        type=s.step.target.type,
        destination=s.step.destination.name if s.step.destination is not None else None,
        executed=s.executed, success=s.success if s.executed else None, cause=s.cause)
        for i, s in enumerate(result.steps))
    words = known_words(result.instruction, lexicon)
    types = {lexicon.types[w] for w in words if w in lexicon.types} | {s.type for s in steps}
    return Episode(
        id=new_id(), kind=EpisodeKind.INSTRUCTION, time=now(), cell=store.cell,
        instruction=result.instruction, status=result.status,
        message=result.message[:500] if result.message else None, steps=steps,
        facts=tuple(result.learned), words=tuple(sorted(words)), types=tuple(sorted(types)),
        candidates=tuple(result.candidates[:MAX_CANDIDATES]),
        exchanges=exchanges_text(result.exchanges))


def known_words(text: str, lexicon: Any) -> set[str]:
    """The words (and two-word labels) of ``text`` that the lexicon knows."""
    tokens = _WORD.findall(text.lower())
    candidates = set(tokens) | {f"{a} {b}" for a, b in itertools.pairwise(tokens)}
    tables = (lexicon.types, lexicon.actions, lexicon.colors, lexicon.sizes, lexicon.shapes,
              lexicon.robots)
    return {w for w in candidates if any(w in t for t in tables)}


def prune_change(store: KnowledgeStore, limits: HistorySettings | None = None,
                 adding: int = 0, held: int | None = None) -> HistoryChange | None:
    """When the history holds (with ``adding`` more) more instruction and forgetting episodes
    than it keeps, the change that turns the oldest of them (``PRUNE_SHARE`` of the bound, at
    least the excess) into one summary of counts; None when it is not full. ``held``: the
    count of those episodes, when the caller has it (``held_episodes``).

    The learning steps that a summarised forgetting undid go with it (they are undone: only
    their counts remain), and so do undone steps whose forgetting went before; the steps
    that are not undone stay, for ``forget``. When the summaries would be more than
    ``MAX_SUMMARIES``, the oldest of them are merged into one in the same change, so that a
    small bound keeps a small history."""
    if limits is None or held is None:
        counted_limits, counted = held_episodes(store)
        limits, held = limits or counted_limits, counted if held is None else held
    if held + adding <= limits.max_episodes:
        return None
    everything = episodes(store)
    prunable = [e for e in everything if e.kind != EpisodeKind.LEARNING]
    excess = len(prunable) + adding - limits.max_episodes
    if excess <= 0:
        return None
    old = prunable[:max(excess, int(limits.max_episodes * PRUNE_SHARE))]
    taken = {e.id for e in old}
    kept = {e.id for e in everything} - taken
    undone = [e for e in everything if e.kind == EpisodeKind.LEARNING
              and e.undone_by is not None and e.undone_by not in kept]
    change = summary_change(sorted([*old, *undone], key=lambda e: (e.time, e.id)))
    merged = _summaries_to_merge(store)
    return change + merge_change(merged) if merged else change


def _summaries_to_merge(store: KnowledgeStore) -> list[HeldSummary]:
    """The oldest summaries, when one more would make more than ``MAX_SUMMARIES``: two or
    more, to become one (the newer ones keep their times, which ``unused`` reads)."""
    heads = sorted(store.history_select("history_summaries"),
                   key=lambda r: (parse_time(r[2]), str(r[0])))
    over = len(heads) + 1 - MAX_SUMMARIES
    if over <= 0:
        return []
    chosen = heads[:over + 1]
    names = {str(r[0]) for r in chosen}
    counts: dict[str, list[tuple[str, int, int]]] = {n: [] for n in names}
    for node, key, count, ok in store.history_select("history_counts"):
        if str(node) in names:
            counts[str(node)].append((str(key), int(str(count)),
                                      int(str(ok)) if ok is not None else 0))
    nodes: dict[str, list[IRI]] = {n: [] for n in names}
    for node, summary in store.history_select("history_count_nodes"):
        if str(summary) in names:
            nodes[str(summary)].append(IRI(str(node)))
    return [HeldSummary(node=IRI(str(r[0])), episodes=int(str(r[1])), start=parse_time(r[2]),
                        until=parse_time(r[3]), counts=tuple(counts[str(r[0])]),
                        count_nodes=tuple(nodes[str(r[0])])) for r in chosen]


@dataclass(frozen=True)
class HeldSummary:
    """A summary the history holds, as read to merge it into another."""

    node: IRI
    episodes: int
    start: dt.datetime
    until: dt.datetime
    counts: tuple[tuple[str, int, int], ...]
    """(key, count, successes)."""
    count_nodes: tuple[IRI, ...]


def summary_change(old: Sequence[Episode]) -> HistoryChange:
    """Old episodes removed and one summary of their counts added."""
    counts: Counter[str] = Counter()
    ok: Counter[str] = Counter()
    for e in old:
        counts[f"episodes|{e.kind}|{e.status or '-'}"] += 1
        for w in e.words:
            counts[f"word|{w}"] += 1
        for t in {*e.types, *(s.type for s in e.steps)}:
            counts[f"type|{t}"] += 1
        for s in e.steps:
            counts[f"action|{s.action}"] += 1
            if s.executed and s.success is not None:
                key = f"experience|{s.action}|{s.type}"
                counts[key] += 1
                ok[key] += int(s.success)
    drop = tuple(n for e in old for n in (e.node, *step_nodes(e)))
    return HistoryChange(add=_summary_triples(counts, ok, len(old), min(e.time for e in old),
                                              max(e.time for e in old)),
                         drop=drop, require=tuple(e.node for e in old))


def merge_change(summaries: Sequence[HeldSummary]) -> HistoryChange:
    """Old summaries removed and one summary of all their counts added."""
    counts: Counter[str] = Counter()
    ok: Counter[str] = Counter()
    for m in summaries:
        for key, n, successes in m.counts:
            counts[key] += n
            ok[key] += successes
    drop = tuple(n for m in summaries for n in (m.node, *m.count_nodes))
    return HistoryChange(
        add=_summary_triples(counts, ok, sum(m.episodes for m in summaries),
                             min(m.start for m in summaries), max(m.until for m in summaries)),
        drop=drop, require=tuple(m.node for m in summaries))


def _summary_triples(counts: Counter[str], ok: Counter[str], summarised_episodes: int,
                     start: dt.datetime, until: dt.datetime) -> tuple[HistoryTriple, ...]:
    summary = h(new_id("summary"))
    add: list[HistoryTriple] = [
        (summary, IRI(RDF_TYPE), sm("HistorySummary")),
        (summary, sm("summarisedEpisodes"), summarised_episodes),
        (summary, sm("fromTime"), start),
        (summary, sm("untilTime"), until)]
    for k, key in enumerate(sorted(counts)):
        node = h(f"{summary.local}_{k}")
        add += [(node, sm("ofSummary"), summary), (node, sm("countKey"), key),
                (node, sm("count"), counts[key])]
        if key.startswith("experience|"):
            add.append((node, sm("successes"), ok[key]))
    return tuple(add)


def learning_history(store: KnowledgeStore, learning: Learning, facts: Sequence[str],
                     source: str = "dialogue") -> HistoryChange:
    """The episode of a learning step: what it adds, and how to undo it (the types and values
    of the individuals it re-links, as they are now)."""
    snapshot = store.scene_snapshot()
    relinks = []
    for r in learning.relinks:
        obj = snapshot.get(r.individual)
        relinks.append({"cell": store.cell, "individual": r.individual, "to": r.new_type,
                        "from": obj.type if obj is not None else "NewObject",
                        "values": {k: getattr(obj, k) if obj is not None else None
                                   for k in ("color", "size", "shape")}})
    undo = {
        "classes": [{"name": c.name, "label": c.label, "parent": c.parent,
                     "synonyms": list(c.synonyms)} for c in learning.classes],
        "actions": [{"name": a.name, "action_class": a.action_class,
                     "object_type": a.object_type, "destination_type": a.destination_type}
                    for a in learning.actions],
        "synonyms": [list(pair) for pair in learning.synonyms],
        "signatures": [{"name": s.name, "type": s.type} for s in learning.signatures],
        "relinks": relinks,
    }
    terms = ([c.name for c in learning.classes] + [a.name for a in learning.actions]
             + [s.name for s in learning.signatures] + [c for c, _ in learning.synonyms])
    episode = Episode(id=new_id(), kind=EpisodeKind.LEARNING, time=now(), cell=store.cell,
                      facts=tuple(facts), terms=tuple(dict.fromkeys(terms)),
                      undo=json.dumps(undo, separators=(",", ":")), source=source)
    return HistoryChange(add=tuple(episode.triples()))


# ---------------------------------------------------------------------- use
def usage(history: Iterable[Episode]) -> Counter[str]:
    """How often each word, type and action was used by the instruction episodes:
    ``word|w``, ``type|T``, ``action|a``."""
    used: Counter[str] = Counter()
    for e in history:
        if e.kind != EpisodeKind.INSTRUCTION:
            continue
        for w in e.words:
            used[f"word|{w}"] += 1
        for t in {*e.types, *(s.type for s in e.steps)}:
            used[f"type|{t}"] += 1
        for s in e.steps:
            used[f"action|{s.action}"] += 1
    return used


def _summaries_since(store: KnowledgeStore) -> list[tuple[dt.datetime, Counter[str]]]:
    """Each summary's last episode's time and its use counts."""
    until = {local_name(str(node)): parse_time(b)
             for node, _, _, b in store.history_select("history_summaries")}
    counts: dict[str, Counter[str]] = {}
    for node, key, count, _ in store.history_select("history_counts"):
        if str(key).split("|", 1)[0] in ("word", "type", "action"):
            counts.setdefault(local_name(str(node)), Counter())[str(key)] += int(str(count))
    return [(until[n], c) for n, c in counts.items() if n in until]


def unused(store: KnowledgeStore) -> list[UnusedTerm]:
    """What was learned (and is not forgotten) but never used since: types no instruction
    named or acted on, actions no plan used, words no instruction said (counting the
    summaries of old episodes that reach past the learning step)."""
    history = episodes(store)
    summaries = _summaries_since(store)
    vocab = store.vocabulary()
    out = []
    for e in history:
        if e.kind != EpisodeKind.LEARNING or e.undone_by is not None or not e.undo:
            continue
        used = usage(x for x in history if x.time >= e.time)
        for until, counts in summaries:
            if until >= e.time:
                used.update(counts)
        record = json.loads(e.undo)
        for c in record.get("classes", []):
            label = vocab.labels.get(c["name"], c["label"])
            if c["name"] in vocab.parents and not used[f"type|{c['name']}"] \
                    and not used[f"word|{label}"]:
                out.append(UnusedTerm(c["name"], "task" if c["parent"] == "Action" else "type",
                                      e.time, e.id))
        for a in record.get("actions", []):
            if any(x.name == a["name"] for x in vocab.actions) \
                    and not used[f"action|{a['name']}"]:
                out.append(UnusedTerm(a["name"], "action", e.time, e.id))
        words = [(c, w) for c, w in record.get("synonyms", [])]
        words += [(c["name"], w) for c in record.get("classes", []) for w in c.get("synonyms", [])
                  if c["name"] in vocab.parents]
        for cls, word in words:
            if not used[f"word|{word}"]:
                out.append(UnusedTerm(word, f"word for {cls}", e.time, e.id))
    return out


__all__ = ["Experience", "HistorySettings", "UnusedTerm", "episodes", "experience",
           "learning_history", "prune_change", "record_run", "set_settings", "settings",
           "summarised", "unused", "usage"]
