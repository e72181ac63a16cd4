"""Scenario tests: a scene file, instructions, answers and the expected outcome, as data.

Each file of ``tests/data/scenarios`` is one scenario, run on a fresh memory with planning only
(``--no-sim``), once on the embedded store and once on a SPARQL server (the remote store): the
paper's three experiments, closest match accepted and declined, unknown words, ambiguous
references, missing actions, learning kept across a restart.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest
import yaml

from semmem.dialogue.channels import NoInput, Scripted
from semmem.memory.scene_update import load_scene
from semmem.memory.scenefile import read_scene_file
from semmem.memory.store import KnowledgeStore
from semmem.memory.validation import Validator
from semmem.session import RunResult, Session
from tests.conftest import DATA, SCENES, StoreOpener

SCENARIOS = sorted((DATA / "scenarios").glob("*.yaml"))


def _check(result: RunResult, expect: dict[str, Any], store: KnowledgeStore) -> None:
    where = f"{result.instruction!r} -> {result.to_json()}"
    if "status" in expect:
        assert result.status == expect["status"], where
    if "targets" in expect:
        assert [s.step.target.name for s in result.steps] == expect["targets"], where
    if "actions" in expect:
        assert [s.step.action_individual for s in result.steps] == expect["actions"], where
    if "skills" in expect:
        assert [s.step.skill for s in result.steps] == expect["skills"], where
    if "destinations" in expect:
        got = [s.step.destination.name if s.step.destination else None for s in result.steps]
        assert got == expect["destinations"], where
    for text in expect.get("question_contains", []):
        assert result.question is not None and text in result.question.text, where
    if "proposals" in expect:
        assert result.question is not None, where
        got = [p.answer for p in result.question.proposals]
        assert got[: len(expect["proposals"])] == expect["proposals"], where
    for text in expect.get("learned_contains", []):
        assert any(text in fact for fact in result.learned), where
    _check_scene(expect, store)


def _check_scene(expect: dict[str, Any], store: KnowledgeStore) -> None:
    objects = {o.name: o for o in store.scene_objects()}
    if "scene_names" in expect:
        assert sorted(objects) == sorted(expect["scene_names"])
    for name, type_name in expect.get("scene_types", {}).items():
        assert objects[name].type == type_name


@pytest.mark.parametrize("path", SCENARIOS, ids=[p.stem for p in SCENARIOS])
def test_scenario(path: Path, open_store: StoreOpener, validator: Validator) -> None:
    scenario = yaml.safe_load(path.read_text(encoding="utf-8"))
    store = open_store()
    try:
        load_scene(store, read_scene_file(SCENES / scenario["scene"]), validator)
        for step in scenario["steps"]:
            if step.get("restart"):
                store.close()
                store = open_store()
                continue
            if "load" in step:
                load_scene(store, read_scene_file(SCENES / step["load"]), validator)
                _check_scene(step.get("expect", {}), store)
                continue
            mode = step.get("mode", "no-input")
            dialogue = Scripted(step.get("answers", [])) if mode == "answers" else NoInput()
            result = Session(store, validator, dialogue).run(step["run"])
            _check(result, step.get("expect", {}), store)
    finally:
        store.close()


def test_every_scenario_names_a_scene_that_exists() -> None:
    for path in SCENARIOS:
        scenario = yaml.safe_load(path.read_text(encoding="utf-8"))
        assert (SCENES / scenario["scene"]).exists(), path
