"""The snapshot's indexes answer what ``candidates.rq`` answers, on both stores."""

from __future__ import annotations

from semmem.memory.scene_index import natural_key
from semmem.memory.scene_update import load_scene
from semmem.memory.scenefile import read_scene_file
from semmem.memory.terms import base, local_name
from semmem.memory.validation import Validator
from tests.conftest import SCENES, StoreOpener

ANY = base("anyValue")


def test_the_index_answers_what_the_candidates_query_answers(open_store: StoreOpener,
                                                             validator: Validator) -> None:
    store = open_store()
    for scene in ("workbench.yaml", "experiment2.yaml", "experiment3.yaml"):
        load_scene(store, read_scene_file(SCENES / scene), validator, keep_unseen=True)
    vocab = store.vocabulary()
    snapshot = store.scene()
    assert len(snapshot.objects) > 10
    questions = [(t, None, None, None) for t in vocab.parents]
    for t in [*vocab.physical_types(), "Robot", "Action"]:
        questions += [(t, c, None, None) for c in vocab.colors]
        questions += [(t, None, s, None) for s in vocab.sizes]
        questions += [(t, None, None, s) for s in vocab.shapes]
    questions += [("Part", "blue", "small", None), ("Nut", "green", "small", "hexagonal")]
    asked = 0
    for type_name, color, size, shape in questions:
        params = [store.scene_node, base(type_name),
                  *(base(v) if v else ANY for v in (color, size, shape))]
        rows = store.select("candidates", params)
        expected = sorted((n for n in (local_name(r[0]) for r in rows) if n in snapshot.objects),
                          key=natural_key)
        got = snapshot.candidates(vocab, type_name, color, size, shape)
        assert got == expected, (type_name, color, size, shape)
        asked += bool(got)
    assert asked > 50  # the questions found objects, not only nothing
    store.close()
