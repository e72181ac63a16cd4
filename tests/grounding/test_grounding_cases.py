"""Grounding cases as data: relational, quantified, multi-step instructions on one table,
each planned exactly or met with the question a person would ask
(``tests/data/grounding_cases.yaml``)."""

from __future__ import annotations

from typing import Any

import pytest
import yaml

from semmem.grounding.planner import PlanContext, ground
from semmem.language.parser import parse
from semmem.memory.changes import SceneChange
from semmem.memory.embedded import EmbeddedStore
from semmem.memory.scene_update import load_scene
from semmem.memory.scenefile import read_scene_file
from semmem.memory.store import KnowledgeStore
from semmem.memory.validation import Validator
from tests.conftest import DATA, SCENES, SKILLS, STORE_KINDS

CASES = yaml.safe_load((DATA / "grounding_cases.yaml").read_text(encoding="utf-8"))


@pytest.fixture(scope="module", params=STORE_KINDS)
def table(request: pytest.FixtureRequest, tmp_path_factory: pytest.TempPathFactory
          ) -> KnowledgeStore:
    """The cases' table on the embedded store, and on the SPARQL server (its own cell)."""
    from semmem.memory.files import packaged_shapes

    store: KnowledgeStore
    if request.param == "embedded":
        store = EmbeddedStore(tmp_path_factory.mktemp("grounding") / "m.sqlite3",
                              skill_names=SKILLS)
    else:
        from semmem.memory.remote import RemoteStore

        server = request.getfixturevalue(f"{request.param}_server")
        store = RemoteStore(server.query_url, update_url=server.update_url,
                            cell="grounding-cases", skill_names=SKILLS)
        store.apply_scene_change(SceneChange(clear=True))
    load_scene(store, read_scene_file(SCENES / CASES["scene"]), Validator(packaged_shapes()))
    return store


@pytest.mark.parametrize("case", CASES["cases"], ids=[c["text"] for c in CASES["cases"]])
def test_grounding_case(table: KnowledgeStore, case: dict[str, Any]) -> None:
    frame = parse(case["text"], table.lexicon())
    assert frame.ok, frame.error
    grounding = ground(frame, table, PlanContext(last_referents=case.get("previous", [])))
    shown = (grounding.question.text if grounding.question else
             [(s.target.name, s.destination.name if s.destination else None)
              for s in grounding.steps])
    if "ask" in case:
        assert grounding.question is not None, shown
        assert grounding.question.kind == case["ask"], shown
        assert grounding.steps == [], "a plan with an open question would act on a guess"
        if "among" in case:
            offered = sorted(t for p in grounding.question.proposals for t in p.targets)
            assert offered == sorted(case["among"]), shown
        return
    assert grounding.question is None, shown
    assert [s.target.name for s in grounding.steps] == case["targets"], shown
    if "destinations" in case:
        got = [s.destination.name if s.destination else None for s in grounding.steps]
        assert got == case["destinations"], shown
