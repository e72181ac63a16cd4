"""The memory's episodic memory: what it was told, what it planned and did, what it learned
and forgot, as RDF in the named graph ``https://w3id.org/semmem/history``.

Every instruction run is an ``Episode`` (kind ``instruction``) with the time, the cell, the
instruction, its status, the plan's steps (action individual, target, its type, destination;
whether each was executed and succeeded, and why not) and the words and types it used. Every
learning step is an episode (kind ``learning``) with what it added, in words and as the names
of the terms, and its undo record (JSON: what undoing it removes and puts back), written in
the same transaction as the step; ``forget`` writes a ``forgetting`` episode and marks the
learning episode undone. Experience (attempts and successes per action and type) and use
(how often a word, type or action was used) are counted from the episodes, and from the
summaries that the oldest instruction episodes become when the history is full
(``HistorySummary`` nodes of counts: ``semmem.history``).

The graph is ordinary RDF: query it with SPARQL (``semmem history --sparql FILE``, or on the
server), export it (``semmem export --graph history``).
"""

from __future__ import annotations

import datetime as dt
import json
import uuid
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from enum import StrEnum
from typing import Any

from semmem.memory.history_changes import HistoryTriple
from semmem.memory.scene_index import natural_key
from semmem.memory.terms import BASE, IRI, RDF_TYPE

MAX_CANDIDATES = 50  # an instruction episode keeps the first ones that fitted
MAX_EXCHANGE_CHARS = 1000  # of a question, and of an answer, kept in an episode
HISTORY_GRAPH = "https://w3id.org/semmem/history"
HISTORY_NS = HISTORY_GRAPH + "#"
SETTINGS = IRI(HISTORY_NS + "settings")


class EpisodeKind(StrEnum):
    """What an episode records."""

    INSTRUCTION = "instruction"
    LEARNING = "learning"
    FORGETTING = "forgetting"


def h(local: str) -> IRI:
    """A node of the history graph: ``h("ep_1")``."""
    return IRI(HISTORY_NS + local)


def sm(local: str) -> IRI:
    """A term of the semmem vocabulary: ``sm("atTime")``."""
    return IRI(BASE + local)


def new_id(prefix: str = "ep") -> str:
    """A fresh local name, ordered by time: ``ep_<ns since epoch, hex>_<random>``."""
    return f"{prefix}_{dt.datetime.now(dt.UTC).timestamp():.6f}".replace(".", "_") + \
        f"_{uuid.uuid4().hex[:8]}"


def now() -> dt.datetime:
    """The time, UTC, to the millisecond (what every store keeps)."""
    stamp = dt.datetime.now(dt.UTC)
    return stamp.replace(microsecond=stamp.microsecond // 1000 * 1000)


@dataclass(frozen=True)
class StepRecord:
    """One step of an instruction's plan, as the history keeps it.

    Attributes:
        index: its place in the plan, from 0.
        action: the action individual.
        target: the scene individual acted on.
        type: the target's type then.
        destination: where it was put, or None.
        executed: whether it ran in the cell.
        success: whether it succeeded (None when not executed).
        cause: why it failed, or None.
    """

    index: int
    action: str
    target: str
    type: str
    destination: str | None = None
    executed: bool = False
    success: bool | None = None
    cause: str | None = None

    def to_json(self) -> dict[str, Any]:
        return {"action": self.action, "target": self.target, "type": self.type,
                "destination": self.destination, "executed": self.executed,
                "success": self.success, "cause": self.cause}


@dataclass(frozen=True)
class Episode:
    """One episode of the memory's history.

    Attributes:
        id: its node's local name in the history graph.
        kind: ``instruction``, ``learning`` or ``forgetting``.
        time: when (UTC).
        cell: the cell it happened in.
        instruction: what the operator said (instructions).
        status: how the instruction ended (instructions).
        message: why it ended so, when it says.
        steps: the plan (instructions).
        facts: what was learned or forgotten, in words.
        words: the words of the instruction that the lexicon knows (instructions).
        types: the types it named or acted on (instructions).
        terms: the ontology terms a learning step added, or a forgetting removed.
        undo: a learning step's undo record (JSON text).
        undoes: for a forgetting, the learning episodes it undid.
        undone_by: for a learning step, the forgetting that undid it.
        source: where a learning step came from (``dialogue``, ``teach``).
        candidates: for an instruction, the objects that fitted its references (at most
            ``MAX_CANDIDATES``).
        exchanges: for an instruction, the questions asked and the answers given (JSON text:
            a list of ``[question, answer]``).
    """

    id: str
    kind: str
    time: dt.datetime
    cell: str
    instruction: str | None = None
    status: str | None = None
    message: str | None = None
    steps: tuple[StepRecord, ...] = ()
    facts: tuple[str, ...] = ()
    words: tuple[str, ...] = ()
    types: tuple[str, ...] = ()
    terms: tuple[str, ...] = ()
    undo: str | None = None
    undoes: tuple[str, ...] = ()
    undone_by: str | None = None
    source: str | None = None
    candidates: tuple[str, ...] = ()
    exchanges: str | None = None

    @property
    def node(self) -> IRI:
        return h(self.id)

    def triples(self) -> list[HistoryTriple]:
        """The episode as triples of the history graph."""
        node = self.node
        out: list[HistoryTriple] = [(node, IRI(RDF_TYPE), sm("Episode")),
                                    (node, sm("episodeKind"), str(self.kind)),
                                    (node, sm("atTime"), self.time),
                                    (node, sm("inCell"), self.cell)]
        for prop, value in (("instruction", self.instruction), ("status", self.status),
                            ("message", self.message), ("undoRecord", self.undo),
                            ("learnedFrom", self.source), ("exchanges", self.exchanges)):
            if value is not None:
                out.append((node, sm(prop), value))
        out += [(node, sm("fact"), f) for f in self.facts]
        out += [(node, sm("usedWord"), w) for w in self.words]
        out += [(node, sm("usedType"), sm(t)) for t in self.types]
        out += [(node, sm("aboutTerm"), sm(t)) for t in self.terms]
        out += [(node, sm("candidate"), c) for c in self.candidates]
        out += [(node, sm("undoes"), h(e)) for e in self.undoes]
        for step in self.steps:
            out += _step_triples(node, self.id, step)
        return out

    def to_json(self) -> dict[str, Any]:
        """The episode as ``semmem history --json`` prints it."""
        out: dict[str, Any] = {"id": self.id, "kind": str(self.kind),
                               "time": self.time.isoformat(), "cell": self.cell}
        if self.kind == EpisodeKind.INSTRUCTION:
            out.update(instruction=self.instruction, status=self.status,
                       steps=[s.to_json() for s in self.steps])
        if self.message:
            out["message"] = self.message
        if self.candidates:
            out["candidates"] = list(self.candidates)
        if self.exchanges:
            out["exchanges"] = exchange_pairs(self.exchanges)
        if self.facts:
            out["facts"] = list(self.facts)
        if self.terms:
            out["terms"] = list(self.terms)
        if self.kind == EpisodeKind.LEARNING:
            out["undone_by"] = self.undone_by
            if self.source:
                out["source"] = self.source
        if self.undoes:
            out["undoes"] = list(self.undoes)
        return out


def exchanges_text(pairs: Sequence[tuple[str, str]]) -> str | None:
    """The questions and answers of a run as an episode keeps them (JSON), or None."""
    if not pairs:
        return None
    return json.dumps([[q[:MAX_EXCHANGE_CHARS], a[:MAX_EXCHANGE_CHARS]] for q, a in pairs])


def exchange_pairs(text: str | None) -> list[dict[str, str]]:
    """An episode's questions and answers, ``[{"question", "answer"}]`` (none when the text
    is not what ``exchanges_text`` writes)."""
    try:
        data = json.loads(text) if text else []
    except ValueError:
        return []
    if not isinstance(data, list):
        return []
    return [{"question": str(p[0]), "answer": str(p[1])} for p in data
            if isinstance(p, list) and len(p) == 2]


def _step_triples(node: IRI, episode: str, step: StepRecord) -> list[HistoryTriple]:
    s = h(f"{episode}_s{step.index}")
    out: list[HistoryTriple] = [(node, sm("hasStep"), s), (s, IRI(RDF_TYPE), sm("PlanStep")),
                                (s, sm("stepIndex"), step.index),
                                (s, sm("usedAction"), sm(step.action)),
                                (s, sm("actedOn"), step.target), (s, sm("ofType"), sm(step.type)),
                                (s, sm("executed"), int(step.executed))]
    if step.destination is not None:
        out.append((s, sm("destinationName"), step.destination))
    if step.success is not None:
        out.append((s, sm("succeeded"), int(step.success)))
    if step.cause is not None:
        out.append((s, sm("cause"), step.cause))
    return out


def step_nodes(episode: Episode) -> list[IRI]:
    """The nodes of an episode's plan steps."""
    return [h(f"{episode.id}_s{s.index}") for s in episode.steps]


_SINGLE = {"episodeKind": "kind", "atTime": "time", "inCell": "cell",
           "instruction": "instruction", "status": "status", "message": "message",
           "undoRecord": "undo", "learnedFrom": "source", "undoneBy": "undone_by",
           "exchanges": "exchanges"}
_MANY = {"fact": "facts", "usedWord": "words", "usedType": "types", "aboutTerm": "terms",
         "undoes": "undoes", "hasStep": "steps", "candidate": "candidates"}


def episodes_from_rows(episode_rows: Iterable[Sequence[Any]],
                       step_rows: Iterable[Sequence[Any]]) -> list[Episode]:
    """The episodes, oldest first, from the rows of ``history_episodes`` and
    ``history_steps`` (subject, property, value)."""
    found: dict[str, dict[str, Any]] = {}
    for node, prop, value in episode_rows:
        entry = found.setdefault(_local(node), {k: [] for k in _MANY.values()})
        name = _local(prop)
        if name in _SINGLE:
            entry[_SINGLE[name]] = value
        elif name in _MANY:
            entry[_MANY[name]].append(value)
    steps: dict[str, dict[str, Any]] = {}
    for node, prop, value in step_rows:
        steps.setdefault(_local(node), {})[_local(prop)] = value
    # a learning step's own mark (``undoneBy``), which stays when the forgetting episode is
    # summarised; else the forgetting's ``undoes`` (memories written before the mark)
    undone = {_local(t): key for key, e in found.items() for t in e["undoes"]}
    out = []
    for key, e in found.items():
        if "kind" not in e or "time" not in e or "cell" not in e:
            continue  # a half-written or hand-edited node: not an episode
        plan = sorted((_step(steps[_local(n)]) for n in e["steps"] if _local(n) in steps),
                      key=lambda st: st.index)
        out.append(Episode(
            id=key, kind=str(e["kind"]), time=parse_time(e["time"]), cell=str(e["cell"]),
            instruction=_text(e.get("instruction")), status=_text(e.get("status")),
            message=_text(e.get("message")), steps=tuple(plan),
            facts=tuple(sorted(str(f) for f in e["facts"])),
            words=tuple(sorted({str(w) for w in e["words"]})),
            types=tuple(sorted({_local(t) for t in e["types"]})),
            terms=tuple(sorted({_local(t) for t in e["terms"]})),
            undo=_text(e.get("undo")), undoes=tuple(sorted(_local(u) for u in e["undoes"])),
            undone_by=_local(e["undone_by"]) if e.get("undone_by") is not None
            else undone.get(key), source=_text(e.get("source")),
            candidates=tuple(sorted({str(c) for c in e["candidates"]}, key=natural_key)),
            exchanges=_text(e.get("exchanges"))))
    return sorted(out, key=lambda ep: (ep.time, ep.id))


def _step(values: dict[str, Any]) -> StepRecord:
    success = values.get("succeeded")
    return StepRecord(
        index=int(str(values.get("stepIndex", 0))), action=_local(values.get("usedAction", "")),
        target=str(values.get("actedOn", "")), type=_local(values.get("ofType", "")),
        destination=_text(values.get("destinationName")),
        executed=bool(int(str(values.get("executed", 0)))),
        success=None if success is None else bool(int(str(success))),
        cause=_text(values.get("cause")))


def parse_time(value: Any) -> dt.datetime:
    """A time from a store's answer (a ``datetime``, or ISO text)."""
    if isinstance(value, dt.datetime):
        stamp = value
    else:
        stamp = dt.datetime.fromisoformat(str(value).replace("Z", "+00:00"))
    return stamp if stamp.tzinfo is not None else stamp.replace(tzinfo=dt.UTC)


def _local(value: Any) -> str:
    text = str(value)
    return text.rsplit("#", 1)[-1].rsplit("/", 1)[-1]


def _text(value: Any) -> str | None:
    return None if value is None else str(value)
