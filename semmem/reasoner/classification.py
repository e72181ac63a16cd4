"""Classification of the prior knowledge by HermiT: the inferred class and property
hierarchies, equivalences, unsatisfiable classes and the types of the prior's individuals.

The prior is classified once per version (when it changes: at open, on a Protégé edit, after
learning) and the result is cached on disk by a content key, so a memory reopened on the same
ontology pays nothing. Grounding, the lexicon and action choice read the result through the
``Vocabulary``; nothing here runs per instruction.
"""

from __future__ import annotations

import json
import os
import re
import tempfile
from dataclasses import dataclass, field, replace
from pathlib import Path

import rdflib
from rdflib import OWL, RDFS, BNode, URIRef
from rdflib.term import Node

from semmem.errors import OntologyError
from semmem.reasoner.hermit import TIMEOUT_S
from semmem.reasoner.server import HermitServer, run_hermit

CACHE_FORMAT = "2"  # 2: no property edges read from ObjectInverseOf axioms
_AXIOM = re.compile(r"^(SubClassOf|EquivalentClasses|SubObjectPropertyOf|"
                    r"EquivalentObjectProperties|ClassAssertion|Type)\(\s*(.*?)\s*\)\s*$")
_IRI = re.compile(r"<([^>]*)>")
OWL_THING = str(OWL.Thing)
OWL_NOTHING = str(OWL.Nothing)


@dataclass(frozen=True)
class Classification:
    """What HermiT entails about the prior's named classes and properties (full IRIs).

    Attributes:
        consistent: False when the ontology has no model (nothing else is then filled).
        superclasses: class -> its direct inferred named superclasses (owl:Thing left out).
        equivalents: class -> the other named classes equivalent to it.
        unsatisfiable: the named classes equivalent to owl:Nothing.
        superproperties: object property -> its direct inferred super-properties.
        instance_types: individual of the prior -> its direct inferred types.
    """

    consistent: bool
    superclasses: dict[str, tuple[str, ...]] = field(default_factory=dict)
    equivalents: dict[str, tuple[str, ...]] = field(default_factory=dict)
    unsatisfiable: tuple[str, ...] = ()
    superproperties: dict[str, tuple[str, ...]] = field(default_factory=dict)
    instance_types: dict[str, tuple[str, ...]] = field(default_factory=dict)

    def to_json(self) -> str:
        return json.dumps({"format": CACHE_FORMAT, "consistent": self.consistent,
                           "superclasses": self.superclasses, "equivalents": self.equivalents,
                           "unsatisfiable": list(self.unsatisfiable),
                           "superproperties": self.superproperties,
                           "instance_types": self.instance_types}, sort_keys=True)

    @classmethod
    def from_json(cls, text: str) -> Classification | None:
        """The classification written by ``to_json``; None for another cache format."""
        data = json.loads(text)
        if data.get("format") != CACHE_FORMAT:
            return None

        def table(key: str) -> dict[str, tuple[str, ...]]:
            return {k: tuple(v) for k, v in data[key].items()}

        return cls(consistent=bool(data["consistent"]), superclasses=table("superclasses"),
                   equivalents=table("equivalents"),
                   unsatisfiable=tuple(data["unsatisfiable"]),
                   superproperties=table("superproperties"),
                   instance_types=table("instance_types"))


def reasoner_input(graph: rdflib.Graph) -> bytes:
    """The graph as N-Triples for HermiT, without ``owl:imports`` (imports are resolved by
    semmem beforehand, locally; the OWL API would fetch them from the network)."""
    out = rdflib.Graph()
    for triple in graph:
        if triple[1] != OWL.imports:
            out.add(triple)
    return out.serialize(format="nt", encoding="utf-8")


def classify(graph: rdflib.Graph, server: HermitServer | None = None) -> Classification:
    """Classify ``graph`` with HermiT: on ``server`` (a JVM kept running, ~0.1 s for the
    shipped prior) when one is given, else in a Java process of its own (~1 s more).

    Raises:
        OntologyError: HermiT cannot load the ontology, or takes too long.
    """
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "prior.nt"
        path.write_bytes(reasoner_input(graph))
        return _classified(path, server)


def _classified(path: Path, server: HermitServer | None) -> Classification:
    try:
        done = run_hermit(["-c", "-O", "-I", path.as_uri()], server)
    except OntologyError:
        raise OntologyError(f"HermiT took more than {TIMEOUT_S} s to classify the "
                            "ontology") from None
    if "InconsistentOntologyException" in done.stderr:
        return Classification(consistent=False)
    if done.returncode != 0:
        lines = [x.strip() for x in (done.stderr or done.stdout).splitlines() if x.strip()]
        raise OntologyError(f"HermiT could not classify the ontology: "
                            f"{lines[0] if lines else done.returncode}")
    return parse_hermit_output(done.stdout)


def classify_ntriples(data: bytes, key: str, server: HermitServer | None = None
                      ) -> Classification:
    """``classify_cached`` of N-Triples that semmem wrote itself (no ``owl:imports``): read
    from the cache under ``key``, else handed to HermiT as they are (no graph is built)."""
    cached = _cached(key)
    if cached is not None:
        return cached
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "check.nt"
        path.write_bytes(data)
        result = _classified(path, server)
    store_classification(key, result)
    return result


def parse_hermit_output(text: str) -> Classification:
    """Read the axioms HermiT's command line prints for ``-c -O -I``."""
    supers: dict[str, list[str]] = {}
    equivs: dict[str, list[str]] = {}
    unsat: set[str] = set()
    props: dict[str, list[str]] = {}
    types: dict[str, list[str]] = {}
    for line in text.splitlines():
        match = _AXIOM.match(line.strip())
        if match is None:
            continue
        kind, iris = match.group(1), _IRI.findall(match.group(2))
        if len(iris) < 2:
            continue
        if kind == "SubClassOf":
            if iris[1] != OWL_THING and not iris[0].startswith(str(OWL)):
                supers.setdefault(iris[0], []).append(iris[1])
        elif kind == "EquivalentClasses":
            named = [i for i in iris if not i.startswith(str(OWL))]
            if OWL_NOTHING in iris:
                unsat.update(named)
            elif OWL_THING not in iris:
                for a in named:
                    equivs.setdefault(a, []).extend(b for b in named if b != a)
        elif kind in ("SubObjectPropertyOf", "EquivalentObjectProperties") and (
                "ObjectInverseOf" in match.group(2)):
            continue  # between inverse expressions: realisation derives these itself
        elif kind == "SubObjectPropertyOf":
            if not iris[1].startswith(str(OWL)):
                props.setdefault(iris[0], []).append(iris[1])
        elif kind == "EquivalentObjectProperties":
            for a in iris:
                props.setdefault(a, []).extend(b for b in iris if b != a)
        else:  # Type(individual class) / ClassAssertion(class individual)
            ind, cls = (iris[0], iris[1]) if kind == "Type" else (iris[1], iris[0])
            if cls != OWL_THING:
                types.setdefault(ind, []).append(cls)

    def frozen(table: dict[str, list[str]]) -> dict[str, tuple[str, ...]]:
        return {k: tuple(sorted(set(v))) for k, v in table.items()}

    return Classification(consistent=True, superclasses=frozen(supers),
                          equivalents=frozen(equivs), unsatisfiable=tuple(sorted(unsat)),
                          superproperties=frozen(props), instance_types=frozen(types))


def cache_dir() -> Path:
    """``$SEMMEM_REASONER_CACHE`` or ``~/.cache/semmem/reasoner``."""
    env = os.environ.get("SEMMEM_REASONER_CACHE")
    return Path(env) if env else Path.home() / ".cache" / "semmem" / "reasoner"


def content_key(graph: rdflib.Graph) -> str:
    """A key that is the same for the same triples, whatever their blank-node labels.

    OWL's blank nodes are nearly always trees (restrictions, lists, axioms: each the object of
    at most one triple, no cycles); such a graph is keyed by naming each blank node with the
    hash of what hangs below it (``_tree_key``, a few milliseconds). Any other graph is
    canonicalised by rdflib (``to_canonical_graph``: about 0.3 s for the shipped prior)."""
    import hashlib

    from rdflib.compare import to_canonical_graph

    tree = _tree_key(graph)
    if tree is not None:
        return tree
    canonical = to_canonical_graph(graph)
    lines = sorted(canonical.serialize(format="nt", encoding="utf-8").splitlines())
    return hashlib.sha256(b"\n".join(lines)).hexdigest()


def _tree_key(graph: rdflib.Graph) -> str | None:
    """The content key of a graph whose blank nodes form trees; None for another graph.

    A blank node's name is the hash of the multiset of its (predicate, object) pairs, the
    objects that are blank nodes by their own names, so two blank nodes share a name exactly
    when what hangs below them is the same; the key hashes the sorted multiset of every
    triple so written (a tag keeps it apart from the canonical keys)."""
    import hashlib

    below: dict[BNode, list[tuple[str, Node]]] = {}
    above: set[BNode] = set()
    for s, p, o in graph:
        if isinstance(o, BNode):
            if o in above:
                return None  # the object of two triples: not a tree
            above.add(o)
        if isinstance(s, BNode):
            below.setdefault(s, []).append((p.n3(), o))
    names: dict[BNode, str] = {}
    on_path: set[BNode] = set()
    for start in list(below) + [b for b in above if b not in below]:
        stack = [start]
        while stack:
            node = stack[-1]
            if node in names:
                stack.pop()
                continue
            waiting = [o for _, o in below.get(node, ()) if isinstance(o, BNode)
                       and o not in names]
            if waiting:
                if node in on_path:
                    return None  # a cycle of blank nodes
                on_path.add(node)
                stack.extend(waiting)
                continue
            pairs = sorted(f"{p} {names[o] if isinstance(o, BNode) else o.n3()}"
                           for p, o in below.get(node, ()))
            names[node] = "_:t" + hashlib.sha256("\n".join(pairs).encode("utf-8")).hexdigest()
            on_path.discard(node)
            stack.pop()

    def term(n: Node) -> str:
        return names[n] if isinstance(n, BNode) else n.n3()

    lines = sorted(f"{term(s)} {p.n3()} {term(o)}" for s, p, o in graph)
    text = "semmem-tree-key 1\n" + "\n".join(lines)
    return hashlib.sha256(text.encode("utf-8")).hexdigest()


def classify_cached(graph: rdflib.Graph, key: str, folder: Path | None = None,
                    server: HermitServer | None = None) -> Classification:
    """``classify(graph, server)``, read from / written to the cache under ``key`` (a content
    key of the ontology: the same key must mean the same triples)."""
    cached = _cached(key, folder)
    if cached is not None:
        return cached
    result = classify(graph, server)
    store_classification(key, result, folder)
    return result


def _cached(key: str, folder: Path | None = None) -> Classification | None:
    path = (folder or cache_dir()) / f"{key}.json"
    try:
        return Classification.from_json(path.read_text(encoding="utf-8"))
    except (OSError, ValueError, KeyError):
        return None


def store_classification(key: str, result: Classification, folder: Path | None = None
                         ) -> None:
    """Keep ``result`` in the cache under ``key`` (a content key of what was classified)."""
    folder = folder or cache_dir()
    try:
        folder.mkdir(parents=True, exist_ok=True)
        with tempfile.NamedTemporaryFile("w", dir=folder, delete=False, suffix=".tmp",
                                         encoding="utf-8") as handle:
            handle.write(result.to_json())
        os.replace(handle.name, folder / f"{key}.json")
    except OSError:
        pass  # a read-only cache costs a classification per open, nothing else


def prior_part(result: Classification, checked: rdflib.Graph, scene_root: str
               ) -> Classification | None:
    """What the classification of ``checked`` (a prior with scene individuals added, as the
    learner checks a step) says of the prior alone — its class and property hierarchy and
    its own individuals' types — or None where the scene's individuals may bear on those
    (through nominals or inverse properties, the only ways an ABox changes what a
    consistent ontology entails of its classes and other individuals)."""
    if any(True for _ in checked.triples((None, OWL.oneOf, None))) or any(
            True for _ in checked.triples((None, OWL.inverseOf, None))):
        return None
    return replace(result, instance_types={
        i: t for i, t in result.instance_types.items() if not i.startswith(scene_root)})


def with_inferred_hierarchy(graph: rdflib.Graph, result: Classification) -> rdflib.Graph:
    """A copy of ``graph`` with the subclass links HermiT entails between named classes
    (equivalent classes both ways), for checks written against told ``rdfs:subClassOf``."""
    out = rdflib.Graph()
    for triple in graph:
        out.add(triple)
    for table in (result.superclasses, result.equivalents):
        for cls, supers in table.items():
            for sup in supers:
                out.add((URIRef(cls), RDFS.subClassOf, URIRef(sup)))
    return out
