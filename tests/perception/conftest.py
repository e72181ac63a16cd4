"""Fixtures of the perception tests: the ontology's knowledge, a built template database, a
perceiver, and small PyBullet scenes rendered by the cell camera."""

from __future__ import annotations

from collections.abc import Iterator
from pathlib import Path

import numpy as np
import pytest

from semmem.memory.files import packaged_ontology
from semmem.perception.knowledge import PerceptionKnowledge
from semmem.perception.pipeline import Perceiver, PerceptionConfig
from semmem.perception.templates import TemplateDB, load_or_build
from semmem.sim.camera import CellCamera


@pytest.fixture(scope="session")
def knowledge() -> PerceptionKnowledge:
    return PerceptionKnowledge.from_ontology_file(packaged_ontology())


@pytest.fixture(scope="session")
def camera() -> CellCamera:
    return CellCamera()


@pytest.fixture(scope="session")
def template_db(tmp_path_factory: pytest.TempPathFactory, camera: CellCamera) -> TemplateDB:
    """The template database, built once for the session in a temporary cache."""
    return load_or_build(camera, cache_dir=tmp_path_factory.mktemp("templates"))


@pytest.fixture(scope="session")
def perceiver(knowledge: PerceptionKnowledge, template_db: TemplateDB,
              camera: CellCamera) -> Perceiver:
    return Perceiver(knowledge, template_db, None, PerceptionConfig(fusion="descriptor", seed=0),
                     camera)


@pytest.fixture
def client() -> Iterator[int]:
    """A fresh headless PyBullet client."""
    import pybullet as p

    cid = p.connect(p.DIRECT)
    yield cid
    p.disconnect(physicsClientId=cid)


@pytest.fixture
def rng() -> np.random.Generator:
    return np.random.default_rng(1234)


def ontology_path() -> Path:
    return packaged_ontology()
