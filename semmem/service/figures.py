"""The figures the service draws (``GET /figure``): built on the memory (under its lock),
laid out and rendered by Graphviz outside it, and kept while the memory does not change, so
that every page open on the service gets a change's figure from one layout."""

from __future__ import annotations

import json
import threading
from collections import OrderedDict
from collections.abc import Callable
from contextlib import AbstractContextManager
from typing import TYPE_CHECKING, Any

from semmem.errors import MissingProgramError
from semmem.figures.model import Figure
from semmem.figures.options import FigureOptions
from semmem.open_memory import OpenMemory

if TYPE_CHECKING:
    from semmem.figures.dot import EdgeKey

MEDIA_TYPES = {"json": "application/json", "svg": "image/svg+xml", "png": "image/png",
               "pdf": "application/pdf"}
KEPT = 16  # figures kept (by options and the memory's state)


class FigureMaker:
    """Draws figures of one served memory.

    Args:
        using: the service's ``using()`` (the memory, one request at a time).
    """

    def __init__(self, using: Callable[[], AbstractContextManager[OpenMemory]]) -> None:
        self._using = using
        self._kept: OrderedDict[tuple[Any, ...], bytes] = OrderedDict()
        self._drawing: dict[tuple[Any, ...], threading.Lock] = {}
        # per options and format: the edges whose label needed a box of its own last time
        self._own_labels: dict[tuple[FigureOptions, str], frozenset[EdgeKey]] = {}
        self._guard = threading.Lock()

    def draw(self, options: FigureOptions, fmt: str) -> tuple[bytes, str]:
        """The figure as ``fmt`` (json, svg, png, pdf) and its media type. Requests for the
        same figure of the same memory while it is drawn wait for that drawing.

        Raises:
            BadInputError: the options name no type or episode of the memory.
            MissingProgramError: Graphviz is not installed (svg, png, pdf; JSON then comes
                without positions, and the page lays it out).
        """
        from semmem.figures.build import build_figure

        with self._using() as memory:
            store = memory.store
            history = store.history_token() if options.episode is not None else ()
            key = (options, fmt, store.scene().version, store.prior_version(), history)
            kept = self._kept_figure(key, history)
            if kept is not None:
                return kept, MEDIA_TYPES[fmt]
            figure = build_figure(store, options)
            colors = dict(store.vocabulary().colors)
        with self._guard:
            drawing = self._drawing.setdefault(key, threading.Lock())
        with drawing:
            kept = self._kept_figure(key, history)
            if kept is None:
                hint = self._own_labels.get((options, fmt), frozenset())
                kept, own = _render(figure, fmt, colors, hint)
                with self._guard:
                    self._own_labels[(options, fmt)] = own
                    if history is not None:
                        self._kept[key] = kept
                        while len(self._kept) > KEPT:
                            self._kept.popitem(last=False)
        with self._guard:
            self._drawing.pop(key, None)
        return kept, MEDIA_TYPES[fmt]

    def _kept_figure(self, key: tuple[Any, ...], history: object) -> bytes | None:
        if history is None:  # a store that cannot tell when its history changed
            return None
        with self._guard:
            return self._kept.get(key)


def _render(figure: Figure, fmt: str, colors: dict[str, str], own: frozenset[EdgeKey]
            ) -> tuple[bytes, frozenset[EdgeKey]]:
    from semmem.figures.dot import lay_out, render
    from semmem.figures.web import figure_json

    if fmt != "json":
        return render(figure, [fmt], own)[1][fmt], own
    try:
        layout, own = lay_out(figure, own)
    except MissingProgramError:
        return json.dumps(figure_json(figure, None, colors)).encode("utf-8"), own
    return json.dumps(figure_json(figure, layout, colors)).encode("utf-8"), own
