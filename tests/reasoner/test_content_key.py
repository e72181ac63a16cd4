"""Content keys of ontologies (semmem.reasoner.classification.content_key): the same key for
the same triples whatever the blank-node labels, another key for other triples — by the tree
naming for OWL's blank-node trees and by rdflib's canonicalisation for other graphs."""

from __future__ import annotations

import rdflib
from hypothesis import given, settings
from hypothesis import strategies as st
from rdflib import BNode, Literal, URIRef
from rdflib.compare import isomorphic, to_canonical_graph

from semmem.memory.files import packaged_ontology
from semmem.reasoner.classification import _tree_key, content_key

EX = "http://example.org/"
PREDICATES = [URIRef(EX + p) for p in ("p", "q", "r")]
NAMES = [URIRef(EX + n) for n in ("a", "b", "c")]
VALUES = [Literal("x"), Literal("x", lang="en"), Literal(1), Literal("a\nb")]


@st.composite
def tree_graphs(draw: st.DrawFn) -> rdflib.Graph:
    """Graphs whose blank nodes form trees (each blank node the object of one triple at most)."""
    graph = rdflib.Graph()
    nodes: list[BNode] = []
    for _ in range(draw(st.integers(0, 12))):
        subject = draw(st.sampled_from(NAMES + nodes)) if nodes else draw(st.sampled_from(NAMES))
        pred = draw(st.sampled_from(PREDICATES))
        kind = draw(st.sampled_from(["name", "value", "new"]))
        if kind == "new":
            child = BNode()
            nodes.append(child)
            graph.add((subject, pred, child))
        elif kind == "name":
            graph.add((subject, pred, draw(st.sampled_from(NAMES))))
        else:
            graph.add((subject, pred, draw(st.sampled_from(VALUES))))
    return graph


def _relabelled(graph: rdflib.Graph) -> rdflib.Graph:
    fresh: dict[BNode, BNode] = {}
    out = rdflib.Graph()
    for s, p, o in graph:
        s2 = fresh.setdefault(s, BNode()) if isinstance(s, BNode) else s
        o2 = fresh.setdefault(o, BNode()) if isinstance(o, BNode) else o
        out.add((s2, p, o2))
    return out


@settings(max_examples=300, deadline=None)
@given(tree_graphs(), tree_graphs())
def test_tree_keys_are_equal_exactly_for_isomorphic_graphs(a: rdflib.Graph, b: rdflib.Graph):
    key_a = _tree_key(a)
    assert key_a is not None  # these are trees
    assert _tree_key(_relabelled(a)) == key_a
    assert (content_key(a) == content_key(b)) == isomorphic(a, b)


def test_the_shipped_prior_is_keyed_as_a_tree_whatever_its_labels():
    prior = rdflib.Graph().parse(packaged_ontology(), format="xml")
    assert _tree_key(prior) is not None  # the fast way applies to the real ontology
    again = rdflib.Graph().parse(data=prior.serialize(format="turtle"), format="turtle")
    assert content_key(again) == content_key(prior)
    changed = rdflib.Graph()
    for triple in prior:
        changed.add(triple)
    restriction = next(s for s, p, o in prior if isinstance(s, BNode))
    changed.add((restriction, URIRef(EX + "p"), Literal("one more")))
    assert content_key(changed) != content_key(prior)


def test_graphs_that_are_not_trees_are_canonicalised():
    shared, loop_a, loop_b = BNode(), BNode(), BNode()
    p = PREDICATES[0]
    two_parents = rdflib.Graph()
    two_parents.add((NAMES[0], p, shared))
    two_parents.add((NAMES[1], p, shared))
    cycle = rdflib.Graph()
    cycle.add((loop_a, p, loop_b))
    cycle.add((loop_b, p, loop_a))
    for graph in (two_parents, cycle):
        assert _tree_key(graph) is None
        assert content_key(_relabelled(graph)) == content_key(graph)
        assert isomorphic(to_canonical_graph(graph), graph)
    assert content_key(two_parents) != content_key(cycle)
