"""Turning answers into knowledge, safely.

Every learning step is built as a ``Learning`` record, validated against the SHACL shapes,
checked for consistency by HermiT (prior knowledge + the new axioms + the re-linked
individuals), and only then applied by the store as one transaction, which also saves the
ontology file atomically. A step that fails any check changes nothing.
"""

from __future__ import annotations

import datetime as dt
from collections.abc import Callable
from dataclasses import replace
from typing import TYPE_CHECKING

import rdflib
from rdflib import RDF, RDFS, XSD, Literal, Namespace

from semmem.errors import OntologyError, ValidationError
from semmem.memory.changes import Learning, NewAction, NewClass, Relink
from semmem.memory.store import KnowledgeStore
from semmem.memory.terms import BASE, scene_iri
from semmem.memory.validation import Validator
from semmem.reasoner.checks import consistency_report, scene_consistency_report
from semmem.reasoner.hermit import ConsistencyReport
from semmem.records import Signature

SEMMEM = Namespace(BASE)
OWL = Namespace("http://www.w3.org/2002/07/owl#")

if TYPE_CHECKING:
    from semmem.learning.dialogues import DialogueMark

ConsistencyCheck = Callable[[bytes], ConsistencyReport]


def _note(what: str) -> str:
    stamp = dt.datetime.now(dt.UTC).replace(microsecond=0).isoformat()
    return f"learned {stamp}: {what}"


def new_type(label: str, class_name: str, parent: str, observed: str = "") -> NewClass:
    """A type learned in dialogue."""
    detail = f" (observed: {observed})" if observed else ""
    return NewClass(name=class_name, label=label, parent=parent,
                    note=_note(f"the operator said a {label} is a kind of {parent}{detail}"))


def linked_action(store: KnowledgeStore, source_action: str, object_type: str) -> NewAction:
    """A new action individual for ``object_type`` that uses the skill and parameters of an
    existing action individual (the operator said that action applies)."""
    vocab = store.vocabulary()
    source = next((a for a in vocab.actions if a.name == source_action), None)
    if source is None:
        raise OntologyError(f"no action individual {source_action!r}")
    parameters = store.action_parameters(source_action)
    name = f"{source.action_class.lower()}_{_snake(object_type)}"
    taken = {a.name for a in vocab.actions}
    n = 2
    while name in taken:
        name = f"{source.action_class.lower()}_{_snake(object_type)}_{n}"
        n += 1
    return NewAction(
        name=name, action_class=source.action_class, actor_type=source.actor_types[0],
        object_type=object_type, skill=source.skill,
        parameters={k: v for k, v in parameters.items() if k != "demonstration"},
        destination_type=source.destination_types[0] if source.destination_types else None,
        note=_note(f"the operator linked {object_type} to the skill of {source_action}"),
    )


class Learner:
    """Validates, checks and applies learning steps.

    A step that changes the prior is checked as the new prior (the prior plus what the step
    adds): consistent, every named class satisfiable — HermiT's classification, which the
    next vocabulary then takes instead of classifying the new prior again. A step that
    re-links scene individuals is also checked with them (consistency of the new prior with
    the individuals as they will be).

    Args:
        store: where knowledge is kept.
        validator: the SHACL validator.
        consistency: the reasoner check of the new prior (default: HermiT through the OWL
            API, on the store's JVM: consistent, and every named class satisfiable, with the
            axioms why when not).
        scene_consistency: the check with the re-linked individuals (default: HermiT's
            consistency check on the store's JVM, explained as ``consistency`` explains when
            it fails; with ``consistency`` given: ``consistency``).
    """

    def __init__(self, store: KnowledgeStore, validator: Validator,
                 consistency: ConsistencyCheck | None = None,
                 scene_consistency: ConsistencyCheck | None = None) -> None:
        self.store = store
        self.validator = validator
        self.consistency = consistency or (lambda data: consistency_report(data, store.hermit))
        self.scene_consistency = scene_consistency or consistency or (
            lambda data: scene_consistency_report(data, store.hermit))

    def commit(self, learning: Learning, source: str = "dialogue",
               dialogue: DialogueMark | None = None) -> list[str]:
        """Validate, check and apply one learning step; returns what was learned, in words.

        The step's episode (what it adds and how to undo it, ``semmem.history``) is written in
        the same transaction, so ``semmem forget`` can undo it.

        Args:
            learning: the step.
            source: where it came from, for the history (``dialogue``, ``teach``, ``show me``).
            dialogue: the dialogue it is a step of (``semmem.learning.dialogues``): its mark
                is written with the step, so that the dialogue is kept whole or undone.

        Raises:
            ValidationError: the new knowledge fails the shapes.
            OntologyError: the reasoner finds memory inconsistent with it.
        """
        vocab = self.store.vocabulary()
        problems = self.validator.check_learning(learning, vocab)
        if problems:
            raise ValidationError("what I was told does not fit the ontology; nothing was learned",
                                  [str(p) for p in problems])
        classified = graph = None
        if learning.touches_prior() or learning.relinks:
            graph = self.store.export("prior")
            self._add_learning(graph, learning)
            prior = graph.serialize(format="nt", encoding="utf-8")
            if learning.touches_prior():
                report = self._checked(self.consistency, prior)
                classified = report.classification
            if learning.relinks:
                individuals = rdflib.Graph()
                self._add_relinked(individuals, learning)
                self._checked(self.scene_consistency,
                              prior + individuals.serialize(format="nt", encoding="utf-8"))
        facts = describe(learning)
        from semmem.history import learning_history

        history = learning_history(self.store, learning, facts, source)
        if dialogue is not None:
            history = history + dialogue.step_change(history.add[0][0])
        self.store.apply_learning(replace(learning, history=history))
        if classified is not None and graph is not None:  # the new prior, as it was checked
            self.store.remember_checked_prior(graph, classified)
        return facts

    @staticmethod
    def _checked(check: ConsistencyCheck, data: bytes) -> ConsistencyReport:
        report = check(data)
        if not report.consistent:
            raise OntologyError(f"what I was told makes memory inconsistent, so nothing was "
                                f"learned: {report.message}")
        return report

    def _add_learning(self, g: rdflib.Graph, learning: Learning) -> None:
        for c in learning.classes:
            g.add((SEMMEM[c.name], RDF.type, OWL.Class))
            g.add((SEMMEM[c.name], RDFS.subClassOf, SEMMEM[c.parent]))
            g.add((SEMMEM[c.name], RDFS.label, Literal(c.label, lang="en")))
        for a in learning.actions:
            node = SEMMEM[a.name]
            g.add((node, RDF.type, OWL.NamedIndividual))
            g.add((node, RDF.type, SEMMEM[a.action_class]))
            g.add((node, SEMMEM.actorType, SEMMEM[a.actor_type]))
            g.add((node, SEMMEM.objectType, SEMMEM[a.object_type]))
            if a.destination_type:
                g.add((node, SEMMEM.destinationType, SEMMEM[a.destination_type]))
            g.add((node, SEMMEM.skillName, Literal(a.skill, datatype=XSD.string)))
            for key, value in a.parameters.items():
                g.add((node, SEMMEM[key], Literal(value, datatype=XSD.string)
                       if isinstance(value, str) else Literal(float(value),
                                                              datatype=XSD.double)))
        for sig in learning.signatures:
            node = SEMMEM[sig.name]
            g.add((node, RDF.type, OWL.NamedIndividual))
            g.add((node, RDF.type, SEMMEM.RecognitionSignature))
            g.add((node, SEMMEM.signatureOf, SEMMEM[sig.type]))
            for prop, extent in zip(("longSide", "shortSide", "seenHeight"), sig.features,
                                    strict=True):
                g.add((node, SEMMEM[prop], Literal(float(extent), datatype=XSD.double)))
            if sig.color:
                g.add((node, SEMMEM.seenColor, SEMMEM[sig.color]))
            if sig.shape:
                g.add((node, SEMMEM.seenShape, SEMMEM[sig.shape]))
            g.add((node, SEMMEM.signatureSource, Literal(sig.source, datatype=XSD.string)))
            if sig.view is not None:
                g.add((node, SEMMEM.viewDescriptor, Literal(sig.view, datatype=XSD.string)))

    def _add_relinked(self, g: rdflib.Graph, learning: Learning) -> None:
        """The re-linked scene individuals as they will be: the new type, their values."""
        snapshot = self.store.scene_snapshot()
        for r in learning.relinks:
            node = rdflib.URIRef(scene_iri(self.store.cell, r.individual))
            g.add((node, RDF.type, OWL.NamedIndividual))
            g.add((node, RDF.type, SEMMEM[r.new_type]))
            obj = snapshot.get(r.individual)
            for attr, prop in (("color", SEMMEM.hasColor), ("size", SEMMEM.hasSize),
                               ("shape", SEMMEM.hasShape)):
                value = r.values.get(attr) or (getattr(obj, attr) if obj is not None else None)
                if value:
                    g.add((node, prop, SEMMEM[value]))


def describe(learning: Learning) -> list[str]:
    """What a learning step adds, in words."""
    out = [f"new {'task' if c.parent == 'Action' else 'type'} {c.name} ('{c.label}'), "
           f"a kind of {c.parent}" for c in learning.classes]
    out += [f"'{word}' now means {cls}" for cls, word in learning.synonyms]
    out += [f"new action {a.name}: {a.actor_type} {a.action_class.lower()} {a.object_type} "
            f"with skill {a.skill}" for a in learning.actions]
    out += [f"what {s.type} looks like: {_seen(s)} ({s.name})" for s in learning.signatures]
    out += [f"{r.individual} is now a {r.new_type}"
            + "".join(f"; its {k} is now {v}, as for every {r.new_type}"
                      for k, v in r.values.items())
            for r in learning.relinks]
    return out


def _seen(sig: Signature) -> str:
    words = [" x ".join(f"{v * 1000:.0f}" for v in sig.features) + " mm"]
    words += [w for w in (sig.color, sig.shape) if w]
    if sig.view is not None:
        words.append("a view measured by the camera")
    return ", ".join(words)


def relink(individual: str, new_type_name: str, values: dict[str, str] | None = None) -> Relink:
    return Relink(individual=individual, new_type=new_type_name, values=values or {})


def _snake(name: str) -> str:
    out = []
    for i, ch in enumerate(name):
        if ch.isupper() and i:
            out.append("_")
        out.append(ch.lower())
    return "".join(out)
