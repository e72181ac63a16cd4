"""What the commands print, as JSON and as text: one place for the command line and for the
resident service (``semmem serve``), so that a command answered by the service prints exactly
what the command run on the memory prints (docs/interfaces.md).
"""

from __future__ import annotations

import json
from collections.abc import Sequence
from typing import TYPE_CHECKING, Any

if TYPE_CHECKING:
    from semmem.learning.forgetting import Forgetting
    from semmem.memory.changes import SceneChange
    from semmem.memory.episodes import Episode
    from semmem.memory.store import KnowledgeStore
    from semmem.session import RunResult


# ---------------------------------------------------------------------- run
def run_json(result: RunResult) -> dict[str, Any]:
    """One instruction's result, as ``semmem run --json`` prints it (one line each)."""
    return result.to_json(explain=True)


def run_json_text(result: RunResult) -> str:
    """``json.dumps(run_json(result))``, with the scene's part taken as the snapshot keeps it
    encoded (the same bytes, without encoding a large scene again for every answer)."""
    data = run_json(result)
    scene = result.scene_text
    if scene is None:
        return json.dumps(data)
    return "{" + ", ".join(f"{json.dumps(k)}: {scene if k == 'scene' else json.dumps(v)}"
                           for k, v in data.items()) + "}"


def run_text(result: RunResult, explain: bool) -> str:
    """A run's result as text for the terminal."""
    lines = [f"{result.instruction}: {result.status}"]
    if result.corrected:
        lines.append("  read " + ", ".join(f"'{w}' as '{r}'" for w, r in result.corrected.items())
                     + " (spelling, abbreviations)")
    for s in result.steps:
        step = s.step
        where = f" -> {step.relation} {step.destination.name}" if step.destination else ""
        run_state = ("executed, " + ("success" if s.success else f"failed ({s.cause})")
                     if s.executed else "planned, not executed")
        lines.append(f"  {step.action} {step.target.name}{where} by {step.actor} "
                     f"[{step.action_individual}, skill {step.skill}]: {run_state}")
    if result.question is not None:
        lines.append(f"  {result.question.text}")
        for p in result.question.proposals:
            lines.append(f"    - {p.answer}: {p.reason}")
    if result.message:
        lines.append(f"  {result.message}")
    for fact in result.learned:
        lines.append(f"  learned: {fact}")
    if explain:
        lines.extend(f"  because: {e}" for e in result.explanation)
    return "\n".join(lines)


# ---------------------------------------------------------------------- parse
def frame_text(data: dict[str, Any]) -> str:
    """A frame (``Frame.to_json``) as ``semmem parse`` prints it without ``--json``."""
    if not data["ok"]:
        return f"not understood: {data.get('error', 'no action recognised')}"
    return json.dumps(data, indent=2)


# ---------------------------------------------------------------------- scene
def scene_json(store: KnowledgeStore) -> list[dict[str, Any]]:
    """The scene graph's objects, as ``semmem scene show --json`` prints them."""
    return list(store.scene().json_rows())


def scene_text(store: KnowledgeStore) -> str:
    """The scene graph as ``semmem scene show`` prints it: the robots, then each object."""
    lines = [f"{name}: {cls}" for name, cls in sorted(store.robots().items())]
    objects = scene_json(store)
    for o in objects:
        attrs = ", ".join(f"{k} {o[k]}" for k in ("color", "size", "shape") if o.get(k))
        x, y, z = o["position"]
        lines.append(f"{o['name']}: {o['type']}" + (f" ({attrs})" if attrs else "")
                     + f" at ({x:.3f}, {y:.3f}, {z:.3f})")
    if not objects:
        lines.append("the scene graph is empty")
    return "\n".join(lines)


def scene_load_json(origin: str, change: SceneChange, objects: int) -> dict[str, Any]:
    """What ``semmem scene load --json`` prints: how many individuals the file added, updated
    and removed, and how many the scene graph holds after it."""
    return {"origin": origin, "added": len(change.add), "updated": len(change.update),
            "removed": len(change.remove), "objects": objects}


def scene_load_text(data: dict[str, Any]) -> str:
    return (f"loaded {data['origin']}: {data['added']} new, {data['updated']} updated, "
            f"{data['removed']} removed; {data['objects']} objects")


# ---------------------------------------------------------------------- history
def history_episodes(store: KnowledgeStore, *, kind: str | None = None,
                     cell: str | None = None, last: int | None = None,
                     active_only: bool = False) -> list[Episode]:
    """The episodes ``semmem history`` lists (``--kind``, ``--from-cell``, ``--last``,
    ``--learned``)."""
    from semmem.history import episodes

    found = [e for e in episodes(store) if (kind is None or e.kind == kind)
             and (cell is None or e.cell == cell)
             and not (active_only and e.undone_by is not None)]
    return found[-last:] if last is not None else found


def history_json(store: KnowledgeStore, found: Sequence[Episode]) -> dict[str, Any]:
    """What ``semmem history --json`` prints."""
    from semmem.history import settings, summarised

    limits = settings(store)
    return {"episodes": [e.to_json() for e in found], "summarised": summarised(store),
            "settings": {"max_episodes": limits.max_episodes,
                         "unseen_seconds": limits.unseen_seconds}}


def history_text(store: KnowledgeStore, found: Sequence[Episode], *, filtered: bool) -> str:
    """What ``semmem history`` prints; ``filtered``: a kind or cell was asked for."""
    from semmem.history import summarised

    lines = [] if found else ["no episodes" + (" of that kind" if filtered else "")]
    lines += [episode_line(e) for e in found]
    held = summarised(store)
    if held["episodes"]:
        lines.append(f"(and {held['episodes']} older episodes, {held['from']} to "
                     f"{held['until']}, summarised into counts)")
    return "\n".join(lines)


def episode_line(e: Episode) -> str:
    stamp = e.time.strftime("%Y-%m-%d %H:%M:%S")
    head = f"{stamp}  {e.cell}  {e.id}  {e.kind}"
    if e.kind == "instruction":
        plan = ", ".join(
            f"{s.action}({s.target})" + ("" if not s.executed else
                                         " ok" if s.success else f" failed: {s.cause}")
            for s in e.steps)
        text = f"{head}  {e.status}  {e.instruction!r}" + (f"  {plan}" if plan else "")
        return text + "".join(f"\n    learned: {f}" for f in e.facts)
    undone = f"  (undone by {e.undone_by})" if e.undone_by else ""
    return head + undone + "".join(f"\n    {f}" for f in e.facts)


# ---------------------------------------------------------------------- forget
def forget_json(term: str, dry_run: bool, plan: Forgetting) -> dict[str, Any]:
    """What ``semmem forget --json`` prints."""
    return {"term": term, "dry_run": dry_run, "steps": [e.id for e in plan.steps],
            "forgotten": list(plan.facts)}


def forget_text(data: dict[str, Any]) -> str:
    steps = data["steps"]
    verb = "would forget" if data["dry_run"] else "forgot"
    lines = [f"{verb} step{'s' if len(steps) > 1 else ''} {', '.join(steps)}:"]
    lines += [f"  {fact}" for fact in data["forgotten"]]
    return "\n".join(lines)


__all__ = ["episode_line", "forget_json", "forget_text", "frame_text", "history_episodes",
           "history_json", "history_text", "run_json", "run_text", "scene_json",
           "scene_load_json", "scene_load_text", "scene_text"]
