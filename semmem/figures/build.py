"""The figure a store's memory gives for some options: (a) the prior, (b) the scene graph,
both, or (c) an episode on both."""

from __future__ import annotations

from dataclasses import replace

from semmem.errors import UnknownTermError
from semmem.figures.episode import add_episode, find_episode, involved_objects
from semmem.figures.model import Figure
from semmem.figures.options import FigureOptions
from semmem.figures.prior import add_prior
from semmem.figures.scene import add_scene
from semmem.memory.store import KnowledgeStore
from semmem.memory.terms import local_name


def learned_classes(store: KnowledgeStore) -> frozenset[str]:
    """The classes that the ontology marks as learned."""
    return frozenset(local_name(str(row[0])) for row in store.select("learned_classes"))


def focus_type(store: KnowledgeStore, word: str) -> str:
    """The type ``--type`` names: an object type, or a robot type.

    Raises:
        UnknownTermError: neither (the message lists the object types).
    """
    vocab = store.vocabulary()
    try:
        return vocab.resolve_type(word)
    except UnknownTermError as exc:
        try:
            return vocab.resolve_robot(word)
        except UnknownTermError:
            raise exc from None


def build_figure(store: KnowledgeStore, options: FigureOptions) -> Figure:
    """The figure of ``store``'s memory that ``options`` ask for.

    Raises:
        UnknownTermError: ``options.focus`` is no type of the ontology.
        BadInputError: ``options.episode`` names no episode of the history.
    """
    vocab = store.vocabulary()
    if options.focus is not None:
        options = replace(options, focus=focus_type(store, options.focus))
    episode = find_episode(store, options.episode) if options.episode is not None else None
    parts = {"prior": "prior knowledge", "scene": f"scene graph of cell '{store.cell}'",
             "all": f"prior knowledge and scene graph of cell '{store.cell}'"}
    title = f"semmem: {parts[options.view]}"
    if options.focus is not None:
        levels = "level" if options.depth == 1 else "levels"
        title += f", around {options.focus}" + (
            f" ({options.depth} {levels} below)" if options.depth is not None else "")
    elif options.depth is not None:
        title += f", {options.depth} levels of types"
    if episode is not None:
        title += f"; episode {episode.id}"
    figure = Figure(title=title)
    if options.prior:
        add_prior(figure, vocab, store.select("type_values"), options, learned_classes(store))
    if options.scene:
        keep = involved_objects(episode) if episode is not None else frozenset()
        add_scene(figure, vocab, store.scene_objects(), store.robots(), options, keep=keep)
    if episode is not None:
        add_episode(figure, store, episode)
    if not figure.nodes:
        figure.notes.append("nothing to draw: no type, action or individual fits the options")
    return figure
