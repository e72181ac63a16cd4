"""A cell in its own process, driven by JSON lines on standard input (for the multi-process
tests: sharing, concurrency, crashes).

Commands, one JSON object a line; each answered by one JSON line on standard output:

- ``{"op": "open", "kind": "embedded", "memory": PATH, "cell": C}`` or
  ``{"op": "open", "kind": "server", "url": URL, "cell": C}``
- ``{"op": "load", "scene": PATH}``: validate and merge a scene file;
- ``{"op": "run", "text": T, "answers": [...]}``: one instruction (no simulation);
- ``{"op": "learn_synonym", "cls": C, "word": W}``, ``{"op": "learn_class", "name": N,
  "parent": P}``: a learning step applied to the store directly (no reasoner);
- ``{"op": "loop", "what": "load" | "learn", ...}``: repeat until killed, printing
  ``{"begin": i}`` before each step (the crash tests kill it at a random moment);
- ``{"op": "objects"}``, ``{"op": "quit"}``.
A command that fails answers ``{"error": CLASS, "message": TEXT}``.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

from semmem.dialogue.channels import NoInput, Scripted
from semmem.errors import SemmemError
from semmem.learning.learner import Learner
from semmem.memory.changes import Learning, NewClass
from semmem.memory.embedded import EmbeddedStore
from semmem.memory.files import packaged_shapes
from semmem.memory.scene_update import load_scene
from semmem.memory.scenefile import read_scene_file
from semmem.memory.store import KnowledgeStore
from semmem.memory.validation import Validator
from semmem.reasoner.hermit import ConsistencyReport
from semmem.session import Session

SKILLS = {"pick", "place", "replay"}


def _open(cmd: dict[str, Any]) -> KnowledgeStore:
    if cmd["kind"] == "embedded":
        return EmbeddedStore(Path(cmd["memory"]), cell=cmd.get("cell", "default"),
                             skill_names=SKILLS)
    from semmem.memory.remote import RemoteStore

    return RemoteStore(cmd["url"], cell=cmd.get("cell", "default"), skill_names=SKILLS)


def _learning(cmd: dict[str, Any]) -> Learning:
    if "word" in cmd:
        return Learning(synonyms=((cmd["cls"], cmd["word"]),))
    return Learning(classes=(NewClass(name=cmd["name"], label=cmd["name"].lower(),
                                      parent=cmd["parent"]),))


def _answer(state: dict[str, Any], cmd: dict[str, Any]) -> dict[str, Any]:
    op = cmd["op"]
    if op == "open":
        state["store"] = _open(cmd)
        return {"ok": True}
    store: KnowledgeStore = state["store"]
    validator: Validator = state["validator"]
    if op == "load":
        change = load_scene(store, read_scene_file(Path(cmd["scene"])), validator)
        return {"ok": True, "added": [o.name for o in change.add]}
    if op == "run":
        answers = cmd.get("answers")
        dialogue = Scripted(answers) if answers else NoInput()
        result = Session(store, validator, dialogue).run(cmd["text"])
        return {"status": result.status, "targets": [s.step.target.name for s in result.steps],
                "actions": [s.step.action_individual for s in result.steps],
                "learned": result.learned, "message": result.message}
    if op in ("learn_synonym", "learn_class"):
        learner = Learner(store, validator, consistency=lambda data: ConsistencyReport(True, ""))
        return {"learned": learner.commit(_learning(cmd))}
    if op == "objects":
        return {"objects": [o.to_json() for o in store.scene_objects()]}
    if op == "loop":
        i = 0
        while True:
            print(json.dumps({"begin": i}), flush=True)
            if cmd["what"] == "load":
                scenes = cmd["scenes"]
                load_scene(store, read_scene_file(Path(scenes[i % len(scenes)])), validator)
            else:
                store.apply_learning(Learning(classes=(NewClass(
                    name=f"{cmd['prefix']}{i}", label=f"{cmd['prefix'].lower()} {i}",
                    parent="Part"),)))
            i += 1
    raise ValueError(f"unknown op {op!r}")


def main() -> None:
    state: dict[str, Any] = {"validator": Validator(packaged_shapes())}
    for line in sys.stdin:
        if not line.strip():
            continue
        cmd = json.loads(line)
        if cmd["op"] == "quit":
            break
        try:
            out = _answer(state, cmd)
        except SemmemError as exc:
            out = {"error": type(exc).__name__, "message": str(exc)}
        print(json.dumps(out), flush=True)
    store = state.get("store")
    if store is not None:
        store.close()


if __name__ == "__main__":
    main()
