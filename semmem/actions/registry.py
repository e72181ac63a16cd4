"""The skill registry: skill names to code, through the ``semmem.skills`` entry points.

Names are known without importing the skills (so ``--no-sim`` never imports PyBullet); a skill
is loaded the first time it is asked for. Nothing named in an ontology file is imported: an
ontology names a skill, and only registered names resolve.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from importlib.metadata import EntryPoint, entry_points

from semmem.actions.base import Skill
from semmem.errors import SkillError, did_you_mean

ENTRY_POINT_GROUP = "semmem.skills"


class SkillRegistry:
    """Maps skill names to skill objects, loading each lazily."""

    def __init__(self, entries: Mapping[str, EntryPoint | Skill]) -> None:
        self._entries: dict[str, EntryPoint | Skill] = dict(entries)
        self._loaded: dict[str, Skill] = {}

    @classmethod
    def from_entry_points(cls, extra: Iterable[Skill] = ()) -> SkillRegistry:
        """Build the registry from the installed ``semmem.skills`` entry points.

        Args:
            extra: skill objects to register beside the entry points (tests, plugins).
        """
        entries: dict[str, EntryPoint | Skill] = {
            ep.name: ep for ep in entry_points(group=ENTRY_POINT_GROUP)
        }
        for skill in extra:
            entries[skill.name] = skill
        return cls(entries)

    def names(self) -> list[str]:
        """The registered skill names, sorted."""
        return sorted(self._entries)

    def __contains__(self, name: object) -> bool:
        return name in self._entries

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
