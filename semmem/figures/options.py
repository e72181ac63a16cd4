"""What ``semmem show`` (and the page's ``GET /figure``) is asked to draw."""

from __future__ import annotations

from dataclasses import dataclass

from semmem.errors import BadInputError

VIEWS = ("prior", "scene", "all")
VALUE_KINDS = ("color", "size", "shape", "pose", "dimensions")
DEFAULT_VALUES = ("color", "size", "pose")
DEFAULT_LIMIT = 40
MAX_LIMIT = 500  # relations are tested pairwise among the individuals drawn
MAX_DEPTH = 50


@dataclass(frozen=True)
class FigureOptions:
    """What a figure shows.

    Attributes:
        view: ``prior`` (figure (a): the is-tree, has-structure, actions, skills), ``scene``
            (figure (b): the scene individuals, their types and relations) or ``all``
            (both, linked by instance-of).
        focus: a type: only it, its ancestors and subtypes, their actions and instances.
        depth: how many levels of the is-tree below the roots (or below ``focus``).
        episode: a history episode's id, or ``last``: figure (c), the episode on the view.
        limit: scene individuals drawn one by one; beyond it they are grouped by type.
        values: which of an individual's values its box lists.
        actions: whether action individuals and skills are drawn.
    """

    view: str = "all"
    focus: str | None = None
    depth: int | None = None
    episode: str | None = None
    limit: int = DEFAULT_LIMIT
    values: tuple[str, ...] = DEFAULT_VALUES
    actions: bool = True

    @property
    def prior(self) -> bool:
        return self.view in ("prior", "all")

    @property
    def scene(self) -> bool:
        return self.view in ("scene", "all")

    def query(self) -> dict[str, str]:
        """The options as ``GET /figure`` takes them (what ``parse`` reads back)."""
        out = {"view": self.view, "limit": str(self.limit),
               "values": ",".join(self.values) or "none", "actions": str(self.actions).lower()}
        for key, value in (("type", self.focus), ("depth", self.depth),
                           ("episode", self.episode)):
            if value is not None:
                out[key] = str(value)
        return out

    @classmethod
    def parse(cls, *, view: str = "all", focus: str | None = None, depth: int | None = None,
              episode: str | None = None, limit: int = DEFAULT_LIMIT,
              values: str = ",".join(DEFAULT_VALUES), actions: bool = True) -> FigureOptions:
        """From the command line's (or a query's) words.

        Raises:
            BadInputError: a view, value kind, depth or limit out of its range (the message
                says what is taken).
        """
        if view not in VIEWS:
            raise BadInputError(f"expected a view {', '.join(VIEWS)}; got {view!r}")
        kinds = tuple(dict.fromkeys(v.strip().lower() for v in values.split(",") if v.strip()))
        if kinds == ("none",):
            kinds = ()
        bad = [k for k in kinds if k not in VALUE_KINDS]
        if bad:
            raise BadInputError(f"expected values from {', '.join(VALUE_KINDS)} or none; "
                                f"got {', '.join(bad)}")
        if depth is not None and not 0 <= depth <= MAX_DEPTH:
            raise BadInputError(f"expected a depth of 0 to {MAX_DEPTH} levels; got {depth}")
        if not 0 <= limit <= MAX_LIMIT:
            raise BadInputError(f"expected a limit of 0 to {MAX_LIMIT} individuals; got {limit}")
        if episode is not None and not episode.strip():
            raise BadInputError("expected an episode's id (semmem history lists them) or 'last'")
        focus = focus.strip() if focus is not None and focus.strip() else None
        return cls(view=view, focus=focus, depth=depth,
                   episode=episode.strip() if episode else None, limit=limit, values=kinds,
                   actions=actions)
