"""Undoing a learning step: ``semmem forget WORD|TYPE|ACTION``.

A learning step's episode (``semmem.history``) holds what it added and how the scene
individuals it re-linked were before. Forgetting a word, a type, an action (or a signature, or
a step by its episode id) finds the step that learned it and undoes all of it: the classes,
action individuals, synonyms and recognition signatures it added leave the prior knowledge and
the ontology file, the individuals it re-linked get their type and values back, and
individuals that perception typed with a removed class afterwards become unknown objects
again. So the memory answers again as it did before the step.

It is checked like learning and is one transaction on either store: a later step that builds
on it (a subtype, an action for the type, a synonym, an object re-linked to it) stops it with
the list of those steps, unless ``cascade`` undoes them too; prior knowledge (not learned) is
refused; the prior knowledge that remains must pass the ontology checks (``prior_check``) and
HermiT; a forgetting episode records it. Nothing changes when a check fails.
"""

from __future__ import annotations

import json
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import rdflib
from rdflib import RDF, URIRef

from semmem.errors import BadInputError, OntologyError
from semmem.history import episodes, prune_change
from semmem.memory.episodes import Episode, EpisodeKind, new_id, now, sm
from semmem.memory.history_changes import HistoryChange, Restore, Unlearning
from semmem.memory.prior_check import check_prior_source
from semmem.memory.store import KnowledgeStore
from semmem.memory.terms import BASE, SKOS_ALT, scene_iri
from semmem.memory.validation import Validator
from semmem.reasoner.hermit import ConsistencyReport, check_bytes
from semmem.reasoner.owl_files import OntologyFormat, OntologySource

SEMMEM = rdflib.Namespace(BASE)
ConsistencyCheck = Callable[[bytes], ConsistencyReport]


@dataclass(frozen=True)
class Forgetting:
    """A planned undoing: the learning episodes it undoes (latest first) and what changes."""

    steps: tuple[Episode, ...]
    unlearning: Unlearning
    facts: tuple[str, ...]


def plan_forgetting(store: KnowledgeStore, term: str, *, cascade: bool = False) -> Forgetting:
    """Find the learning step that learned ``term`` and plan undoing it.

    Args:
        store: the memory.
        term: a word, a type (name or label), an action, a signature, or an episode id.
        cascade: also undo the later steps that build on it (else they stop it).

    Raises:
        BadInputError: nothing learned is called ``term`` (prior knowledge, an unknown word,
            several steps that it could mean), or later steps build on it.
    """
    history = episodes(store)
    active = [e for e in history if e.kind == EpisodeKind.LEARNING and e.undone_by is None
              and e.undo]
    step = _find_step(store, active, term)
    chosen = [step]
    later = dependants(step, [e for e in active if e.time >= step.time and e.id != step.id])
    if later and not cascade:
        raise BadInputError(
            f"'{term}' was learned in step {step.id}, and later steps build on it: "
            + "; ".join(f"{e.id} ({', '.join(e.facts) or 'no facts'})" for e in later)
            + "; nothing was forgotten",
            hint="forget those first, or give --cascade to forget them too")
    chosen += later
    return plan_undoing(store, chosen)


def plan_undoing(store: KnowledgeStore, steps: Sequence[Episode], *,
                 reason: str | None = None, also: HistoryChange | None = None) -> Forgetting:
    """Plan undoing the learning ``steps`` (and nothing else), recorded as one forgetting
    episode (its first fact ``reason`` when given; ``also`` written with it).

    Raises:
        BadInputError: no step to undo.
    """
    chosen = sorted(steps, key=lambda e: (e.time, e.id), reverse=True)  # latest first
    if not chosen:
        raise BadInputError("no learning step to undo")
    unlearning = _unlearning(store, chosen)
    facts = ([reason] if reason else []) + _describe(unlearning)
    forgetting = Episode(id=new_id(), kind=EpisodeKind.FORGETTING, time=now(), cell=store.cell,
                         facts=tuple(facts), terms=_terms(unlearning),
                         undoes=tuple(e.id for e in chosen))
    # each undone step carries its own mark: what was undone stays undone when the
    # forgetting episode is summarised away (semmem.history.prune_change)
    marks = tuple((e.node, sm("undoneBy"), forgetting.node) for e in chosen)
    history_change = HistoryChange(add=(*forgetting.triples(), *marks),
                                   require=tuple(e.node for e in chosen))
    if also is not None:
        history_change = history_change + also
    prune = prune_change(store, adding=1)  # the forgetting counts as an instruction does
    if prune is not None:
        history_change += prune
    return Forgetting(steps=tuple(chosen), facts=tuple(facts),
                      unlearning=Unlearning(**{**_fields(unlearning), "history": history_change}))


def forget(store: KnowledgeStore, validator: Validator, term: str, *, cascade: bool = False,
           consistency: ConsistencyCheck | None = None, skill_names: Sequence[str] | None = None
           ) -> Forgetting:
    """Undo the learning step of ``term`` (``plan_forgetting``), checked and in one
    transaction; returns what was undone (the steps, and what was forgotten in words).

    Raises:
        BadInputError: see ``plan_forgetting``; or what would remain fails the checks.
    """
    plan = plan_forgetting(store, term, cascade=cascade)
    return apply_forgetting(store, validator, plan, f"forgetting '{term}'",
                            consistency=consistency, skill_names=skill_names)


def apply_forgetting(store: KnowledgeStore, validator: Validator, plan: Forgetting, what: str,
                     *, consistency: ConsistencyCheck | None = None,
                     skill_names: Sequence[str] | None = None) -> Forgetting:
    """Check a planned undoing (the prior knowledge that remains passes the ontology checks
    and HermiT, with the individuals put back) and apply it in one transaction.

    Raises:
        BadInputError: what would remain fails the checks (``what`` names the undoing).
    """
    remaining = _prior_without(store, plan.unlearning)
    try:  # the prior knowledge as it will be, checked as an ontology file is (on its JVM)
        entailed = check_prior_source(
            OntologySource(graph=remaining, format=OntologyFormat.RDFXML),
            "the prior knowledge after forgetting", skill_names, validator,
            server=store.hermit)
    except OntologyError as exc:
        raise BadInputError(f"{what} would leave memory malformed, so nothing was forgotten: "
                            f"{exc.message}") from None
    if plan.unlearning.restores:  # and the individuals it puts back, beside it
        beside = rdflib.Graph()
        _add_restored(beside, plan.unlearning)
        report = (consistency or (lambda d: check_bytes(d, ".nt", store.hermit)))(
            remaining.serialize(format="nt", encoding="utf-8")
            + beside.serialize(format="nt", encoding="utf-8"))
        if not report.consistent:
            raise BadInputError(f"{what} would make memory inconsistent, so nothing was "
                                f"forgotten: {report.message}")
    store.apply_unlearning(plan.unlearning)
    store.remember_checked_prior(remaining, entailed)  # the new prior, as it was checked
    return plan


# ---------------------------------------------------------------------- finding the step
def _find_step(store: KnowledgeStore, active: Sequence[Episode], term: str) -> Episode:
    key = " ".join(term.split())
    low = key.lower()
    vocab = store.vocabulary()
    matches = []
    for e in active:
        record = json.loads(e.undo or "{}")
        names = {n.lower() for n in _record_terms(record)}  # with the words it learned
        labels = {c["label"].lower() for c in record.get("classes", [])}
        words = {w.lower() for c in record.get("classes", []) for w in c.get("synonyms", [])}
        if low == e.id.lower() or low in names or low in labels or low in words:
            matches.append(e)
    if len(matches) == 1:
        return matches[0]
    if len(matches) > 1:
        # the step that learned the term itself, not one that only used it (a synonym)
        own = [e for e in matches
               if low in {n.lower() for n in _record_terms(json.loads(e.undo or "{}"),
                                                           synonyms=False)}]
        if len(own) == 1:
            return own[0]
        raise BadInputError(f"'{term}' was learned in several steps: "
                            + ", ".join(e.id for e in matches),
                            hint="name the step: semmem forget STEP_ID (semmem history lists "
                                 "them)")
    known = _known_term(vocab, key)
    if known is not None:
        raise BadInputError(f"'{term}' is {known}, which this memory did not learn (or its "
                            "learning is not in the history), so there is nothing to forget",
                            hint="semmem history --learned lists what can be forgotten")
    raise BadInputError(f"'{term}' is nothing this memory learned",
                        hint="semmem history --learned lists what can be forgotten")


def _known_term(vocab: Any, key: str) -> str | None:
    low = key.lower()
    if any(c.lower() == low for c in vocab.parents) or low in vocab.lexicon.types:
        return "a type of the prior knowledge"
    if any(a.name == low for a in vocab.actions):
        return "an action of the prior knowledge"
    words = vocab.lexicon
    if low in words.actions or low in words.colors or low in words.sizes or low in words.shapes:
        return "a word of the prior knowledge"
    return None


def _record_terms(record: dict[str, Any], synonyms: bool = True) -> list[str]:
    out = [c["name"] for c in record.get("classes", [])]
    out += [a["name"] for a in record.get("actions", [])]
    out += [s["name"] for s in record.get("signatures", [])]
    if synonyms:
        out += [w for _, w in record.get("synonyms", [])]
    return out


def dependants(step: Episode, later: Sequence[Episode]) -> list[Episode]:
    """The later steps that use a class the step (or a dependant) added."""
    classes = {c["name"] for c in json.loads(step.undo or "{}").get("classes", [])}
    out: list[Episode] = []
    for e in sorted(later, key=lambda x: (x.time, x.id)):
        record = json.loads(e.undo or "{}")
        used = {c["parent"] for c in record.get("classes", [])}
        used |= {a["object_type"] for a in record.get("actions", [])}
        used |= {a["destination_type"] for a in record.get("actions", []) if a.get(
            "destination_type")}
        used |= {a["action_class"] for a in record.get("actions", [])}
        used |= {c for c, _ in record.get("synonyms", [])}
        used |= {s["type"] for s in record.get("signatures", [])}
        used |= {r["to"] for r in record.get("relinks", [])}
        if used & classes:
            out.append(e)
            classes |= {c["name"] for c in record.get("classes", [])}
    return out


# ---------------------------------------------------------------------- what changes
def _unlearning(store: KnowledgeStore, steps: Sequence[Episode]) -> Unlearning:
    """What undoing ``steps`` (latest first) removes and puts back."""
    classes: list[str] = []
    actions: list[str] = []
    synonyms: list[tuple[str, str]] = []
    signatures: list[str] = []
    restores: dict[tuple[str, str], Restore] = {}
    for e in steps:  # latest first: the earliest step's "before" wins
        record = json.loads(e.undo or "{}")
        classes += [c["name"] for c in record.get("classes", [])]
        actions += [a["name"] for a in record.get("actions", [])]
        synonyms += [(c, w) for c, w in record.get("synonyms", [])]
        signatures += [s["name"] for s in record.get("signatures", [])]
        for r in record.get("relinks", []):
            restores[(r["cell"], r["individual"])] = Restore(
                cell=r["cell"], individual=r["individual"], type=r["from"],
                values=dict(r.get("values", {})))
    removed = set(classes)
    kept = tuple(r if r.type not in removed else Restore(r.cell, r.individual, "NewObject",
                                                         r.values)
                 for r in restores.values())
    vocab = store.vocabulary()
    own = {s.name for sigs in vocab.signatures.values() for s in sigs if s.type in removed}
    return Unlearning(classes=tuple(dict.fromkeys(classes)),
                      actions=tuple(dict.fromkeys(actions)),
                      synonyms=tuple(dict.fromkeys(synonyms)),
                      signatures=tuple(dict.fromkeys([*signatures, *sorted(own)])),
                      restores=kept, retype=tuple(dict.fromkeys(classes)))


def _fields(unlearning: Unlearning) -> dict[str, Any]:
    return {k: getattr(unlearning, k) for k in ("classes", "actions", "synonyms", "signatures",
                                                "restores", "retype")}


def _terms(unlearning: Unlearning) -> tuple[str, ...]:
    return tuple(dict.fromkeys([*unlearning.classes, *unlearning.actions,
                                *unlearning.signatures, *(c for c, _ in unlearning.synonyms)]))


def _describe(unlearning: Unlearning) -> list[str]:
    out = [f"forgot the type {c}" for c in unlearning.classes]
    out += [f"forgot the action {a}" for a in unlearning.actions]
    out += [f"'{w}' no longer means {c}" for c, w in unlearning.synonyms]
    out += [f"forgot what {s} recorded" for s in unlearning.signatures]
    out += [f"{r.individual} is a {r.type} again" for r in unlearning.restores]
    return out


def _prior_without(store: KnowledgeStore, unlearning: Unlearning) -> rdflib.Graph:
    """The prior knowledge as it will be (for the checks)."""
    graph = store.export("prior")
    names = [URIRef(BASE + n) for n in (*unlearning.classes, *unlearning.actions,
                                        *unlearning.signatures)]
    for node in names:
        graph.remove((node, None, None))
        graph.remove((None, None, node))
    for cls, word in unlearning.synonyms:
        graph.remove((URIRef(BASE + cls), URIRef(SKOS_ALT), rdflib.Literal(word, lang="en")))
    return graph


def _add_restored(graph: rdflib.Graph, unlearning: Unlearning) -> None:
    """The individuals put back, as the reasoner sees them beside the prior knowledge."""
    owl_individual = URIRef("http://www.w3.org/2002/07/owl#NamedIndividual")
    for r in unlearning.restores:
        node = URIRef(scene_iri(r.cell, r.individual))
        graph.add((node, RDF.type, owl_individual))
        graph.add((node, RDF.type, SEMMEM[r.type]))
        for attr, prop in (("color", SEMMEM.hasColor), ("size", SEMMEM.hasSize),
                           ("shape", SEMMEM.hasShape)):
            value = r.values.get(attr)
            if value:
                graph.add((node, prop, SEMMEM[value]))
