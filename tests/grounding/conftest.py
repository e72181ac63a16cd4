"""Fixtures of the grounding tests: the workbench table in a memory of its own."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

from semmem.memory.embedded import EmbeddedStore
from semmem.memory.files import packaged_shapes
from semmem.memory.scene_update import load_scene
from semmem.memory.scenefile import read_scene_file
from semmem.memory.validation import Validator
from tests.conftest import SCENES, SKILLS


@pytest.fixture(scope="module")
def table(tmp_path_factory: pytest.TempPathFactory) -> Iterator[EmbeddedStore]:
    """The workbench table (tests/data/scenes/workbench.yaml), one memory per test module."""
    store = EmbeddedStore(Path(tmp_path_factory.mktemp("table")) / "m.sqlite3",
                          skill_names=SKILLS)
    load_scene(store, read_scene_file(SCENES / "workbench.yaml"), Validator(packaged_shapes()))
    yield store
    store.close()


@pytest.fixture(scope="module")
def memory(tmp_path_factory: pytest.TempPathFactory) -> Iterator[EmbeddedStore]:
    """An empty memory with the cell's skills, one per test module (its tests make the scene)."""
    store = EmbeddedStore(Path(tmp_path_factory.mktemp("memory")) / "m.sqlite3",
                          skill_names=SKILLS)
    yield store
    store.close()
