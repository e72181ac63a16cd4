"""The skill registry: skill names to code, through the ``semmem.skills`` entry points.

Names are known without importing the skills (so ``--no-sim`` never imports PyBullet); a skill
is loaded the first time it is asked for. Nothing named in an ontology file is imported: an
ontology names a skill, and only registered names resolve.
"""

from __future__ import annotations

from collections.abc import Callable, Iterable, Iterator, Mapping
from typing import TYPE_CHECKING

from semmem.actions.base import Skill
from semmem.errors import SkillError, did_you_mean

if TYPE_CHECKING:
    from importlib.metadata import EntryPoint

ENTRY_POINT_GROUP = "semmem.skills"


class SkillRegistry:
    """Maps skill names to skill objects, loading each lazily.

    Args:
        entries: skill name -> its entry point or skill object; or a function that gives
            them, called the first time a name is needed (the installed entry points are
            read only by a command that uses a skill name).
    """

    def __init__(self, entries: Mapping[str, EntryPoint | Skill]
                 | Callable[[], Mapping[str, EntryPoint | Skill]]) -> None:
        self._source = entries
        self._known: dict[str, EntryPoint | Skill] | None = None
        self._loaded: dict[str, Skill] = {}

    @classmethod
    def from_entry_points(cls, extra: Iterable[Skill] = ()) -> SkillRegistry:
        """The registry of the installed ``semmem.skills`` entry points (read at first use).

        Args:
            extra: skill objects to register beside the entry points (tests, plugins).
        """
        added = tuple(extra)

        def read() -> dict[str, EntryPoint | Skill]:
            from importlib.metadata import entry_points

            entries: dict[str, EntryPoint | Skill] = {
                ep.name: ep for ep in entry_points(group=ENTRY_POINT_GROUP)
            }
            for skill in added:
                entries[skill.name] = skill
            return entries

        return cls(read)

    @property
    def _entries(self) -> dict[str, EntryPoint | Skill]:
        if self._known is None:
            source = self._source
            self._known = dict(source() if callable(source) else source)
        return self._known

    def names(self) -> list[str]:
        """The registered skill names, sorted."""
        return sorted(self._entries)

    def __contains__(self, name: object) -> bool:
        return name in self._entries

    def __iter__(self) -> Iterator[str]:
        return iter(self.names())

    def __len__(self) -> int:
        return len(self._entries)

    def get(self, name: str) -> Skill:
        """Return the skill registered under ``name``.

        Raises:
            SkillError: no skill of that name is registered.
        """
        if name in self._loaded:
            return self._loaded[name]
        entry = self._entries.get(name)
        if entry is None:
            raise SkillError(
                f"no skill named '{name}' is registered; registered skills: "
                f"{', '.join(self.names()) or 'none'}",
                hint=did_you_mean(name, self._entries),
            )
        if hasattr(entry, "load") and not hasattr(entry, "run"):
            # an entry point (of importlib.metadata or of its backport, whichever found it)
            factory = entry.load()
            skill: Skill = factory() if isinstance(factory, type) else factory
        else:
            skill = entry  # type: ignore[assignment]
        self._loaded[name] = skill
        return skill
