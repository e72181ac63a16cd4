"""How every store writes a change of the history graph: ``replace`` drops only the values
of the property it replaces, and a change that requires an entry another client removed
(a summary of episodes already summarised) writes nothing and says so. Run on the embedded
store and on the SPARQL servers (the ``server`` tests)."""

from __future__ import annotations

import rdflib

from semmem.memory.episodes import h, sm
from semmem.memory.history_changes import HistoryChange
from semmem.memory.terms import IRI, RDF_TYPE
from tests.conftest import StoreOpener


def _values(graph: rdflib.Graph, subject: IRI) -> set[tuple[str, str]]:
    node = rdflib.URIRef(str(subject))
    return {(str(p).rsplit("#", 1)[-1], str(o)) for p, o in graph.predicate_objects(node)}


def test_a_history_change_replaces_one_property_and_requires_what_it_says(
        open_store: StoreOpener) -> None:
    store = open_store()
    try:
        entry, other = h("test_entry"), h("test_other")
        assert store.update_history(HistoryChange(add=(
            (entry, IRI(RDF_TYPE), sm("HistorySummary")), (entry, sm("countKey"), "word|pick"),
            (entry, sm("count"), 1))))
        assert store.update_history(HistoryChange(replace=((entry, sm("count"), 2),)))
        assert _values(store.history_graph(), entry) == {
            ("type", str(sm("HistorySummary"))),
            ("countKey", "word|pick"), ("count", "2")}
        # an entry that is gone (summarised by another client): nothing is written
        assert not store.update_history(HistoryChange(
            add=((other, sm("count"), 5),), drop=(entry,), require=(h("gone"), entry)))
        graph = store.history_graph()
        assert _values(graph, other) == set() and len(_values(graph, entry)) == 3
        # what it requires is there: written
        assert store.update_history(HistoryChange(add=((other, sm("count"), 5),),
                                                  drop=(entry,), require=(entry,)))
        graph = store.history_graph()
        assert _values(graph, other) == {("count", "5")} and _values(graph, entry) == set()
        # an empty change is written at once: nothing to write, nothing gone
        before = len(store.history_graph())
        assert store.update_history(HistoryChange()) is True
        assert len(store.history_graph()) == before
    finally:
        store.close()
