"""Shared fixtures: a fresh memory in a temporary folder, the validator, scene files."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import pytest

from semmem.memory.embedded import EmbeddedStore
from semmem.memory.files import packaged_shapes
from semmem.memory.scene_update import load_scene
from semmem.memory.scenefile import read_scene_file
from semmem.memory.validation import Validator

DATA = Path(__file__).parent / "data"
SCENES = DATA / "scenes"
SKILLS = {"pick", "place", "replay"}


@pytest.fixture(scope="session")
def validator() -> Validator:
    return Validator(packaged_shapes())


@pytest.fixture
def memory_path(tmp_path: Path) -> Path:
    return tmp_path / "memory.sqlite3"


@pytest.fixture
def store(memory_path: Path) -> Iterator[EmbeddedStore]:
    s = EmbeddedStore(memory_path, skill_names=SKILLS)
    yield s
    s.close()


@pytest.fixture
def demo_store(store: EmbeddedStore, validator: Validator) -> EmbeddedStore:
    """A memory holding the paper's Experiment 1 table."""
    load_scene(store, read_scene_file(SCENES / "experiment1.yaml"), validator)
    return store
