"""Scene individuals that perception stopped seeing: kept for a while, then dropped.

A camera misses objects for a moment (an arm in the way, a reflection, a part at the edge of
the view). When the history's setting ``unseen_seconds`` is above 0, an observation of the
cell (``load_observation``: the re-perception of ``semmem run``, ``semmem perceive`` and the
API) keeps an individual that no record matches, and marks since when it is unseen (an
``UnseenMark`` in the history graph); once it has been unseen for the setting's seconds or
longer, the next observation drops it from the scene graph. An individual the robot just
moved and that is not seen (a part in the output bin) is dropped at once, as one seen again
loses its mark.
With the default of 0, an observation removes what it does not see at once, as a scene file
load always does.
"""

from __future__ import annotations

import datetime as dt
from collections.abc import Mapping
from typing import TYPE_CHECKING

from semmem.memory.changes import SceneChange
from semmem.memory.episodes import h, now, parse_time, sm
from semmem.memory.history_changes import HistoryChange, HistoryTriple
from semmem.memory.scene_update import load_scene, plan_scene_load, validate_scene
from semmem.memory.store import KnowledgeStore
from semmem.memory.terms import IRI, RDF_TYPE, local_name
from semmem.records import SceneSpec

if TYPE_CHECKING:  # the validator is made by the caller; rdflib is imported with it
    from semmem.memory.validation import Validator


def unseen_seconds(store: KnowledgeStore) -> float:
    """How long an unseen individual is kept (the history's setting; 0: not at all)."""
    rows = store.history_select("history_settings")
    if not rows or rows[0][1] is None:
        return 0.0
    return float(str(rows[0][1]))


def unseen_marks(store: KnowledgeStore) -> dict[str, dt.datetime]:
    """This cell's individuals that perception does not see now, and since when."""
    return {str(name): parse_time(since)
            for _, name, since in store.history_select("history_unseen", [store.cell])}


def load_observation(store: KnowledgeStore, spec: SceneSpec, validator: Validator, *,
                     moved: frozenset[str] = frozenset(), when: dt.datetime | None = None
                     ) -> SceneChange:
    """Merge what perception saw into the scene graph, keeping for ``unseen_seconds`` what it
    did not see (see the module's docstring).

    Args:
        store: the memory.
        spec: the perceived scene.
        validator: the SHACL validator.
        moved: individuals the robot has just moved.
        when: the time of the observation (default: now).

    Returns:
        The scene change that was applied.
    """
    keep_for = unseen_seconds(store)
    if keep_for <= 0:
        return load_scene(store, spec, validator, moved=moved)
    when = when or now()
    vocab = store.vocabulary()
    validate_scene(spec, vocab, validator)
    objects, counters, robots, _ = store.scene_state()
    unmatched = plan_scene_load(spec, objects, counters, robots, vocab, moved=moved).remove
    marks = unseen_marks(store)
    keep = frozenset(n for n in unmatched if n not in moved and (
        n not in marks or (when - marks[n]).total_seconds() < keep_for))
    change = load_scene(store, spec, validator, moved=moved, keep=keep)
    store.update_history(_mark_change(store.cell, marks, keep, when))
    return change


def _mark_change(cell: str, marks: Mapping[str, dt.datetime], keep: frozenset[str],
                 when: dt.datetime) -> HistoryChange:
    """New marks for what is newly unseen; none for what is seen again or dropped."""
    add: list[HistoryTriple] = []
    for name in sorted(keep - set(marks)):
        node = _mark(cell, name)
        add += [(node, IRI(RDF_TYPE), sm("UnseenMark")), (node, sm("inCell"), cell),
                (node, sm("individualName"), name), (node, sm("unseenSince"), when)]
    drop = tuple(_mark(cell, n) for n in marks if n not in keep)
    return HistoryChange(add=tuple(add), drop=drop)


def _mark(cell: str, name: str) -> IRI:
    return h(f"unseen_{cell}_{local_name(name)}")
