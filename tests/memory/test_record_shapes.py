"""The record shapes compiled once give the problems pyshacl gives, record for record."""

from __future__ import annotations

import math
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from semmem.memory.embedded import EmbeddedStore
from semmem.memory.files import packaged_shapes
from semmem.memory.validation import Validator
from semmem.records import PerceivedObject

# the bounds of the record shapes, a hair either side of them, and numbers no shape allows
EDGES = [-6.2832, -1.0, -0.8, -0.2, -0.05, 0.0, 0.6, 0.8, 1.0, 6.2832, 200.0]
SPECIAL = [math.nan, math.inf, -math.inf, 0, 1, -0.0]


def numbers() -> st.SearchStrategy[float]:
    near = st.sampled_from(EDGES).flatmap(lambda e: st.sampled_from(
        [e, math.nextafter(e, math.inf), math.nextafter(e, -math.inf)]))
    return st.one_of(near, st.sampled_from(SPECIAL), st.floats(-1.5, 1.5))


def vector() -> st.SearchStrategy[tuple[float, float, float]]:
    return st.tuples(numbers(), numbers(), numbers())


records = st.builds(
    PerceivedObject,
    position=vector(),
    type=st.sampled_from([None, "Nut", "hex nut", "box", "Sprocket", "Color", "YuMi", "unknown"]),
    color=st.sampled_from([None, "green", "Grey", "purpel", "hexagonal"]),
    size=st.sampled_from([None, "big", "small", "enormous"]),
    shape=st.sampled_from([None, "hexagonal", "ring", "green"]),
    orientation=vector(),
    dimensions=st.one_of(st.none(), vector()),
    confidence=st.one_of(st.none(), numbers()),
    label=st.one_of(st.none(), st.text(max_size=3), st.integers(195, 205).map(lambda n: "x" * n)),
)


@settings(max_examples=150, deadline=None,
          suppress_health_check=[HealthCheck.function_scoped_fixture])  # read only
@given(st.lists(records, min_size=1, max_size=4))
def test_compiled_shapes_report_what_pyshacl_reports(store: EmbeddedStore,
                                                     validator: Validator,
                                                     batch: list[PerceivedObject]) -> None:
    vocab = store.vocabulary()
    assert validator.check_records(batch, vocab) == validator.check_records_rdf(batch, vocab)


def test_every_record_shape_of_the_project_is_compiled(validator: Validator) -> None:
    assert validator._compiled.leftover == ()
    assert len(validator._compiled.fields) == len(validator._record_shapes()) == 15


def test_a_shape_the_compiler_does_not_take_is_left_to_pyshacl(
        tmp_path: Path, store: EmbeddedStore) -> None:
    extra = """
shapes:recordLabelWord a sh:PropertyShape ;
    sh:targetClass rec:PerceivedRecord ;
    sh:path rec:label ; sh:pattern "^[a-z ]*$" ;
    sh:message "label must be lowercase words" .
"""
    shapes = tmp_path / "shapes.ttl"
    shapes.write_text(packaged_shapes().read_text(encoding="utf-8") + extra, encoding="utf-8")
    validator = Validator(shapes)
    assert validator._compiled.leftover == ("recordLabelWord",)
    record = PerceivedObject(position=(0.4, 0.0, 0.0), type="Nut", label="Nut 7",
                             confidence=2.0)
    problems = validator.check_records([record], store.vocabulary(), origin="f.yaml",
                                       indices=[4])
    assert [(p.where, p.field, p.message) for p in problems] == [
        ("f.yaml: record 5 (objects[4])", "confidence", "confidence must be a number from 0 to 1"),
        ("f.yaml: record 5 (objects[4])", "label", "label must be lowercase words"),
    ]
    assert (validator.check_records([record], store.vocabulary(), origin="f.yaml")
            == validator.check_records_rdf([record], store.vocabulary(), "f.yaml"))


@pytest.mark.parametrize(("value", "refused"),
                         [(-0.2, False), (1.0, False), (-0.2000001, True), (1.0000001, True)])
def test_a_value_on_or_past_a_bound_is_judged_as_pyshacl_judges_it(
        store: EmbeddedStore, validator: Validator, value: float, refused: bool) -> None:
    # the bounds are doubles, like the values: an inclusive bound accepts its edge
    record = PerceivedObject(position=(value, 0.0, 0.0), type="Nut")
    vocab = store.vocabulary()
    problems = validator.check_records([record], vocab)
    assert problems == validator.check_records_rdf([record], vocab)
    assert bool(problems) is refused
