"""Figure (c), what changed: one episode of the history drawn on figures (a) and (b).

An instruction episode shows its text, its frame (the instruction read again with today's
lexicon), the candidates that fitted its references, the questions asked and the answers
given, the plan it chose (action individual, target) and what it learned; on the figure the
candidates, the chosen target and action, the skill used, the types used and everything
learned are marked (a red border and the word: candidate, chosen, used, learned), as are the
links it learned. The learning steps of an instruction are the learning
episodes of its cell between the previous instruction and it whose facts it reports. A
learning (or forgetting) episode shows its facts and marks the terms it added.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any

from semmem.errors import BadInputError
from semmem.figures.model import (
    Figure,
    Node,
    Row,
    action_id,
    group_id,
    mark,
    object_id,
    skill_id,
    type_id,
)
from semmem.memory.episodes import Episode, exchange_pairs
from semmem.memory.store import KnowledgeStore

EPISODE_ID = "episode"
MAX_ROWS_LISTED = 6  # facts, candidates, exchanges listed in the episode's box


def find_episode(store: KnowledgeStore, wanted: str) -> Episode:
    """The episode ``wanted`` names: its id, or ``last`` (the cell's last instruction).

    Raises:
        BadInputError: no episode of the history has that id (the message names the last
            few ids).
    """
    from semmem.history import episodes

    found = episodes(store)
    if wanted == "last":
        own = [e for e in found if e.cell == store.cell and e.kind == "instruction"]
        if not own:
            raise BadInputError(f"the history holds no instruction of cell '{store.cell}' yet",
                                hint="run an instruction first (semmem run ...)")
        return own[-1]
    for episode in found:
        if episode.id == wanted:
            return episode
    recent = ", ".join(e.id for e in found[-3:]) or "none"
    raise BadInputError(f"no episode {wanted!r} in the history (the last ones: {recent})",
                        hint="semmem history lists the episodes and their ids; or give 'last'")


def learning_steps(store: KnowledgeStore, episode: Episode) -> list[Episode]:
    """The learning episodes written while ``episode`` (an instruction) ran."""
    from semmem.history import episodes

    found = episodes(store)
    start = None
    for e in found:
        if e.id == episode.id:
            break
        if e.kind == "instruction" and e.cell == episode.cell:
            start = e.time
    facts = set(episode.facts)
    return [e for e in found if e.kind == "learning" and e.cell == episode.cell
            and e.time <= episode.time and (start is None or e.time >= start)
            and e.facts and set(e.facts) <= facts]


def involved_objects(episode: Episode) -> frozenset[str]:
    """The scene individuals an episode names (drawn one by one whatever the limit)."""
    return frozenset([*episode.candidates, *(s.target for s in episode.steps)])


def frame_rows(store: KnowledgeStore, instruction: str) -> list[Row]:
    """The instruction read again: one row per step (``pick: NewObject x1``)."""
    from semmem.language.parser import parse

    frame = parse(instruction, store.lexicon()).to_json()
    if not frame.get("ok"):
        return [Row(f"frame: not understood now ({frame.get('error', 'no action')})")]
    actor = f"{frame['actor']}: " if frame.get("actor") else ""
    return [Row(f"frame: {actor}{_step_words(step)}") for step in frame.get("steps", [])]


def _step_words(step: dict[str, Any]) -> str:
    words = [str(step.get("action") or "?")]
    if step.get("object"):
        words.append(_phrase(step["object"]))
    destination = step.get("destination")
    if destination:
        words.append(f"{destination.get('relation', '')} {_phrase(destination.get('object', {}))}")
    return " ".join(w for w in words if w)


def _phrase(np: dict[str, Any]) -> str:
    if np.get("pronoun"):
        return f"'{np['pronoun']}'"
    parts = [str(np[k]) for k in ("color", "size", "shape") if np.get(k)]
    parts.append(str(np.get("type") or "object"))
    if np.get("quantity") not in (None, 1):
        parts.append(f"x{np['quantity']}")
    return " ".join(parts)


def add_episode(figure: Figure, store: KnowledgeStore, episode: Episode) -> None:
    """Draw ``episode``'s box on ``figure`` and mark what it involved."""
    rows = [Row(f"{episode.kind}, {episode.time.strftime('%Y-%m-%d %H:%M:%S')} UTC, "
                f"cell {episode.cell}")]
    learned_terms: list[str] = list(episode.terms)
    facts: Sequence[str] = episode.facts
    if episode.kind == "instruction" and episode.instruction is not None:
        rows.append(Row(f"\u201c{episode.instruction}\u201d"))
        rows.append(Row(f"status: {episode.status}"))
        rows.extend(frame_rows(store, episode.instruction))
        rows.append(Row("candidates: " + (_listed(episode.candidates) or "none")))
        for pair in exchange_pairs(episode.exchanges)[:MAX_ROWS_LISTED]:
            rows.append(Row(f"asked: {pair['question']}"))
            rows.append(Row(f"answered: {pair['answer']}"))
        for step in episode.steps:
            done = ("executed, " + ("succeeded" if step.success else f"failed: {step.cause}")
                    if step.executed else "planned, not executed")
            rows.append(Row(f"chose: {step.action} on {step.target} ({done})"))
        for learning in learning_steps(store, episode):
            learned_terms.extend(learning.terms)
    rows.extend(Row(f"learned: {f}" if episode.kind != "forgetting" else f"forgot: {f}")
                for f in facts[:MAX_ROWS_LISTED])
    if len(facts) > MAX_ROWS_LISTED:
        rows.append(Row(f"... and {len(facts) - MAX_ROWS_LISTED} more facts"))
    figure.add_node(Node(EPISODE_ID, "episode", f"episode {episode.id}", rows,
                         data=episode.to_json()))
    _mark_candidates(figure, episode)
    _mark_plan(figure, store, episode)
    if episode.kind != "forgetting":
        _mark_learned(figure, learned_terms, episode)
    else:
        figure.notes.append("what a forgetting removed is no longer in the memory: its box "
                            "lists it")


def _listed(names: Sequence[str]) -> str:
    shown = ", ".join(names[:MAX_ROWS_LISTED])
    return shown + (f" and {len(names) - MAX_ROWS_LISTED} more"
                    if len(names) > MAX_ROWS_LISTED else "")


def _object_node(figure: Figure, name: str) -> str | None:
    """The box that stands for a scene individual: its own, or its type's group."""
    if object_id(name) in figure.nodes:
        return object_id(name)
    for node in figure.nodes.values():
        if node.kind == "group" and name in node.data.get("names", ()):
            return group_id(node.data["type"])
    return None


def _mark_candidates(figure: Figure, episode: Episode) -> None:
    gone = []
    for name in episode.candidates:
        node = _object_node(figure, name)
        if node is None:
            gone.append(name)
            continue
        mark(figure.nodes[node], "candidate")
    scene_drawn = any(n.kind in ("individual", "unknown", "group") for n in figure.nodes.values())
    if gone and scene_drawn:
        figure.notes.append(f"candidates no longer in the scene graph: {_listed(gone)}")


def _mark_plan(figure: Figure, store: KnowledgeStore, episode: Episode) -> None:
    vocab = store.vocabulary()
    skills = {a.name: a.skill for a in vocab.actions}
    for step in episode.steps:
        node = _object_node(figure, step.target)
        if node is not None:
            mark(figure.nodes[node], "chosen")
        if action_id(step.action) in figure.nodes:
            mark(figure.nodes[action_id(step.action)], "chosen")
            skill = skills.get(step.action)
            if skill is not None and skill_id(skill) in figure.nodes:
                mark(figure.nodes[skill_id(skill)], "used")
                figure.add_edge(action_id(step.action), skill_id(skill), "skill", mark="used")
        if type_id(step.type) in figure.nodes:
            mark(figure.nodes[type_id(step.type)], "used")


def _mark_learned(figure: Figure, terms: Sequence[str], episode: Episode) -> None:
    vocab_terms = dict.fromkeys(terms)
    for term in vocab_terms:
        for node_id in (type_id(term), action_id(term)):
            node = figure.nodes.get(node_id)
            if node is None:
                continue
            mark(node, "learned")
            for edge in figure.edges:  # the new type's place in the tree, the new links
                if edge.source == node_id and edge.kind in ("is", "actor", "object", "skill"):
                    edge.mark = "learned"
    learned_types = {type_id(t) for t in vocab_terms if type_id(t) in figure.nodes}
    involved = {object_id(n) for n in involved_objects(episode)}
    for edge in figure.edges:  # an individual of the episode that is now of a learned type
        if edge.kind == "instance-of" and edge.target in learned_types \
                and edge.source in involved:
            edge.mark = "learned"


def _name(node_id: str) -> str:
    return node_id.split(":", 1)[1] if ":" in node_id else node_id
