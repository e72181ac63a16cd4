"""The figures the service draws (``GET /figure``): built on the memory (under its lock),
laid out and rendered by Graphviz outside it, and kept while the memory does not change, so
that every page open on the service gets a change's figure from one layout."""

from __future__ import annotations

import json
import threading
from collections import OrderedDict
from collections.abc import Callable
from contextlib import AbstractContextManager
from typing import Any

from semmem.errors import MissingProgramError
from semmem.figures.options import FigureOptions
from semmem.open_memory import OpenMemory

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
        self._guard = threading.Lock()

    def draw(self, options: FigureOptions, fmt: str) -> tuple[bytes, str]:
        """The figure as ``fmt`` (json, svg, png, pdf) and its media type.

        Raises:
            BadInputError: the options name no type or episode of the memory.
            MissingProgramError: Graphviz is not installed (svg, png, pdf; JSON then comes
                without positions, and the page lays it out).
        """
        from semmem.figures import build_figure

        with self._using() as memory:
            store = memory.store
            history = store.history_token() if options.episode is not None else ()
            key = (options, fmt, store.scene().version, store.prior_version(), history)
            with self._guard:
                kept = self._kept.get(key) if history is not None else None
            if kept is not None:
                return kept, MEDIA_TYPES[fmt]
            figure = build_figure(store, options)
            colors = dict(store.vocabulary().colors)
        data = _render(figure, fmt, colors)
        if history is not None:
            with self._guard:
                self._kept[key] = data
                while len(self._kept) > KEPT:
                    self._kept.popitem(last=False)
        return data, MEDIA_TYPES[fmt]


def _render(figure: Any, fmt: str, colors: dict[str, str]) -> bytes:
    from semmem.figures.dot import render
    from semmem.figures.web import figure_json

    if fmt != "json":
        return render(figure, [fmt])[1][fmt]
    try:
        layout = render(figure)[0]
    except MissingProgramError:
        layout = None
    return json.dumps(figure_json(figure, layout, colors)).encode("utf-8")
