"""The remote store: prior knowledge and scene graphs on a SPARQL 1.1 server, shared by cells.

Speaks only the standard protocols (SPARQL 1.1 Query and Update over HTTP, POST with a form
body), so any conforming server serves: Oxigraph, Apache Jena Fuseki, GraphDB, Virtuoso.

Layout on the server:

- the prior knowledge in the named graph ``https://w3id.org/semmem/base`` (loaded from the
  packaged ``ontology/base.owl`` when the server has none), shared by every cell;
- each cell's scene in its own named graph, ``semmem.memory.terms.scene_graph(cell)``;
- revision tokens in ``https://w3id.org/semmem/meta``: one per graph, replaced in the same
  update request as every change of that graph, so that ``prior_version()`` and
  ``scene_version()`` change when any cell changes them.

Queries are sent with the prior graph and this cell's scene graph as the default graph
(``default-graph-uri`` parameters). Parameters (``??1`` …) are bound by writing each value as
an escaped RDF term: an IRI checked against the IRI grammar and written ``<…>``, a literal
through rdflib's N3 form; user text is never formatted into a query.

Query results are cached per query text while both revision tokens stay the same (one small
request checks them), so a cell re-planning on an unchanged scene does not re-run the server's
work; any change through semmem replaces a token and so invalidates what depends on it.

Every change (one scene load, one learning step) is one update request, which a server
applies as one transaction; it is sent on a new connection, never twice. When the connection
breaks or times out before the answer, the outcome is unknown: the store asks at once whether
the change's marker is there, else raises ``OutcomeUnknownError`` and notes the change, which
the next call on this server settles and reports (``semmem.memory.remote_outcomes``).

Changes are guarded: a scene change that would give a name or a counter number that another
process gave meanwhile, or a learning step that defines a term that another cell defined
meanwhile, is applied not at all and raises ``StoreError``.
"""

from __future__ import annotations

import datetime as dt
import json
import os
import re
import urllib.parse
import uuid
from collections import OrderedDict
from collections.abc import Callable, Collection, Iterable, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

from semmem.errors import (
    MemoryFileError,
    OntologyError,
    OutcomeUnknownError,
    SceneConflictError,
    StoreError,
)
from semmem.memory import sparql_dialects
from semmem.memory.changes import Learning, SceneChange
from semmem.memory.episodes import HISTORY_GRAPH
from semmem.memory.files import default_memory_path, packaged_ontology
from semmem.memory.history_changes import HistoryChange, Restore, Unlearning
from semmem.memory.prior_check import check_prior_graph
from semmem.memory.remote_outcomes import JOURNAL_NAME, OutcomeJournal, Pending, Settled, now
from semmem.memory.signatures import signature_label
from semmem.memory.sparql_http import AuthScheme, SparqlEndpoint
from semmem.memory.store import KnowledgeStore, Param, Row
from semmem.memory.terms import (
    BASE,
    BASE_ONTOLOGY,
    IRI,
    RDF_TYPE,
    RDFS_LABEL,
    SCENE_ROOT,
    SKOS_ALT,
    check_individual_name,
    scene_graph,
    scene_iri,
)
from semmem.reasoner.queries import load_query
from semmem.reasoner.server import HermitServer
from semmem.records import SceneObject, Signature

if TYPE_CHECKING:
    import rdflib

META_GRAPH = "https://w3id.org/semmem/meta"
REVISION = BASE + "revision"
APPLIED = BASE + "appliedChange"
PROBE_HELD = BASE + "basisHeld"
OWL = "http://www.w3.org/2002/07/owl#"
XSD = "http://www.w3.org/2001/XMLSchema#"
DEFAULT_TIMEOUT_S = 30.0
DEFAULT_CACHE_SIZE = 256
INSERT_CHUNK = 400

_PARAM_RE = re.compile(r"\?\?(\d+)")
_IRI_RE = re.compile(r"^[A-Za-z][A-Za-z0-9+.-]*:[^\x00-\x20<>\"{}|^`\\]*$")
_BNODE_RE = re.compile(r"(?<![\w<\"])_:[A-Za-z0-9_]+")
_TERM_RE = re.compile(r"^[A-Za-z_][A-Za-z0-9_-]{0,99}$")
_INT_TYPES = {XSD + t for t in ("integer", "int", "long", "short", "byte", "nonNegativeInteger",
                                "positiveInteger", "negativeInteger", "nonPositiveInteger",
                                "unsignedInt", "unsignedLong", "unsignedShort", "unsignedByte")}
_FLOAT_TYPES = {XSD + "decimal", XSD + "double", XSD + "float"}
_QUALITY_PROPS = {"color": "hasColor", "size": "hasSize", "shape": "hasShape"}


# ---------------------------------------------------------------------- RDF terms
def iri_term(value: str) -> str:
    """``<value>`` for an IRI that the IRI grammar allows.

    Raises:
        StoreError: the value cannot be an IRI (spaces, ``<``, ``>``, quotes, braces …).
    """
    if not _IRI_RE.fullmatch(value):
        raise StoreError(f"expected an IRI without spaces, quotes, '<', '>' or braces; "
                         f"got {value!r}")
    return f"<{value}>"


def literal_term(value: str | float | int | bool, *, lang: str | None = None) -> str:
    """A literal written as SPARQL/N-Triples text, escaped by rdflib."""
    from rdflib import Literal

    if isinstance(value, bool | int | float) and lang is None:
        return str(Literal(value).n3())
    if not isinstance(value, str):
        raise StoreError(f"expected a str, float, int or bool literal; got {type(value).__name__}")
    return str(Literal(value, lang=lang).n3())


def param_term(value: Param) -> str:
    """A query parameter as an RDF term: ``IRI`` as ``<…>``, everything else as a literal."""
    if isinstance(value, IRI):
        return iri_term(str(value))
    if isinstance(value, str | bool | int | float):
        return literal_term(value)
    raise StoreError(f"expected an IRI, str, float, int or bool parameter; got {value!r}")


def bind_params(text: str, params: Sequence[Param]) -> str:
    """Replace ``??1``, ``??2`` … of a query by the parameters written as RDF terms.

    Raises:
        StoreError: a parameter the query uses is missing.
    """
    terms = [param_term(p) for p in params]

    def one(match: re.Match[str]) -> str:
        index = int(match.group(1)) - 1
        if not 0 <= index < len(terms):
            raise StoreError(f"the query uses ??{index + 1}; {len(terms)} parameter(s) given")
        return terms[index]

    return _PARAM_RE.sub(one, text)


def _base_term(local: str) -> str:
    if not _TERM_RE.fullmatch(local):
        raise OntologyError(f"expected an ontology term name (letters, digits, '_'); "
                            f"got {local!r}")
    return iri_term(BASE + local)


def _value(binding: dict[str, Any] | None) -> Any:
    if binding is None:
        return None
    kind, text = binding.get("type"), binding.get("value", "")
    if kind == "uri":
        return IRI(text)
    if kind == "bnode":
        return "_:" + text
    datatype = binding.get("datatype")
    try:
        if datatype in _INT_TYPES:
            return int(text)
        if datatype in _FLOAT_TYPES:
            return float(text)
    except ValueError:
        return text
    if datatype == XSD + "boolean":
        return text.strip() in ("true", "1")
    return text


# ---------------------------------------------------------------------- endpoints
def default_update_url(query_url: str) -> str:
    """The update endpoint beside a query endpoint: a final ``/query`` becomes ``/update``
    (Oxigraph, Fuseki); any other URL is its own update endpoint (Virtuoso's ``/sparql``)."""
    parts = urllib.parse.urlsplit(query_url)
    if parts.path.endswith("/query"):
        parts = parts._replace(path=parts.path[: -len("/query")] + "/update")
    return urllib.parse.urlunsplit(parts)


# ---------------------------------------------------------------------- the store
class RemoteStore(KnowledgeStore):
    """Prior knowledge and this cell's scene on a SPARQL 1.1 server.

    Args:
        url: the query endpoint, e.g. ``http://127.0.0.1:7878/query``.
        update_url: the update endpoint (default: ``url`` with ``/query`` -> ``/update``).
        cell: the cell whose scene graph this store reads and writes.
        skill_names: the registered skills; a prior graph naming any other skill is refused.
        auth: credentials (user, password); default: the URL's user info, else
            ``SEMMEM_STORE_USER`` / ``SEMMEM_STORE_PASSWORD``.
        auth_scheme: ``auto`` (answer the server's Digest or Basic challenge), ``basic``
            (send Basic credentials unasked) or ``digest``; default ``SEMMEM_STORE_AUTH``,
            else ``auto`` (see ``semmem.memory.sparql_http``).
        timeout: seconds to wait for the server on each request.
        cache_size: how many query results to keep, each valid while the revisions of the
            prior graph and this cell's scene graph stay the same (checked with one small
            request per query); 0 turns the cache off. A tool that edits the graphs without
            semmem must replace their revision tokens (graph ``…/semmem/meta``) too.
        outcomes: the journal of changes whose outcome is unknown (default:
            ``$SEMMEM_HOME/remote-outcomes.jsonl``; None: kept in this object only).
        hermit: a HermiT JVM to share with other stores (default: one of this store's own,
            started when the reasoner is first needed and stopped by ``close``).

    Raises:
        StoreError: the server cannot be reached or refuses.
        OntologyError: the prior graph on the server is malformed or names unregistered
            skills.
    """

    def __init__(
        self,
        url: str,
        *,
        update_url: str | None = None,
        cell: str = "default",
        skill_names: Collection[str] | None = None,
        auth: tuple[str, str] | None = None,
        timeout: float = DEFAULT_TIMEOUT_S,
        cache_size: int = DEFAULT_CACHE_SIZE,
        auth_scheme: str | None = None,
        outcomes: Path | str | None = "default",
        hermit: HermitServer | None = None,
    ) -> None:
        super().__init__(cell, hermit)
        self.graph = scene_graph(cell)  # validates the cell name
        self.skill_names = skill_names
        if auth is None and os.environ.get("SEMMEM_STORE_USER"):
            auth = (os.environ["SEMMEM_STORE_USER"], os.environ.get("SEMMEM_STORE_PASSWORD", ""))
        scheme = auth_scheme or os.environ.get("SEMMEM_STORE_AUTH") or AuthScheme.AUTO
        self._query = SparqlEndpoint(url, auth, timeout, scheme)
        self._update = SparqlEndpoint(update_url or default_update_url(url), auth, timeout,
                                      scheme)
        self.url, self.update_url = self._query.url, self._update.url
        self._client = f"urn:uuid:{uuid.uuid4()}"
        self._checked_prior: str | None = None
        self._probe_held = False
        self.cache_size = max(0, int(cache_size))
        self._cache: OrderedDict[str, tuple[tuple[str | None, str | None], tuple[Row, ...]]] = (
            OrderedDict())
        self._outcomes = OutcomeJournal(
            default_memory_path().parent / JOURNAL_NAME if outcomes == "default"
            else None if outcomes is None else Path(outcomes))
        self.settled: list[Settled] = []  # what the last settling found out
        with self._reasoner_stopped_on_failure():
            self._settle_outcomes()
            self._ensure_prior()
            self.prior_version()

    # ------------------------------------------------------------------ protocol
    def _sparql(self, text: str, *, accept: str = "application/sparql-results+json",
                dataset: bool = True) -> bytes:
        form = [("query", self._dialect(text))]
        if dataset:
            form += [("default-graph-uri", BASE_ONTOLOGY), ("default-graph-uri", self.graph)]
        return self._query.post(form, accept)

    def _dialect(self, text: str) -> str:
        """The query as this server answers it right (``semmem.memory.sparql_dialects``)."""
        if not (sparql_dialects.is_virtuoso(self._query.server)
                and sparql_dialects.needs_rewrite(text)):
            return text
        vocab = self.vocabulary()
        return sparql_dialects.for_virtuoso(
            text, lambda cls: [c for c in vocab.parents if vocab.is_a(c, cls)])

    def _rows(self, text: str, *, dataset: bool = True) -> list[Row]:
        raw = self._sparql(text, dataset=dataset)
        try:
            doc = json.loads(raw)
            names = doc["head"]["vars"]
            return [tuple(_value(b.get(n)) for n in names) for b in doc["results"]["bindings"]]
        except (ValueError, KeyError, TypeError, AttributeError, RecursionError) as exc:
            raise StoreError(f"the SPARQL server at {self.url} sent results that are not "
                             f"SPARQL JSON: {exc}") from None

    def _ask(self, text: str, *, dataset: bool = False) -> bool:
        raw = self._sparql(text, dataset=dataset)
        try:
            doc = json.loads(raw)
            if "boolean" not in doc:  # Virtuoso 7.2: a row of one integer 1, or no row
                rows = doc["results"]["bindings"]
                return any(_value(v) not in (0, False, "0", "false")
                           for row in rows for v in row.values())
            return bool(doc["boolean"])
        except (ValueError, KeyError, TypeError, AttributeError, RecursionError) as exc:
            raise StoreError(f"the SPARQL server at {self.url} sent an ASK result that is not "
                             f"SPARQL JSON: {exc}") from None

    def _run_update(self, text: str) -> None:
        self._update.post([], "*/*", update=text)

    def _revision(self, graph: str) -> str | None:
        rows = self._rows(f"SELECT ?r WHERE {{ GRAPH {iri_term(META_GRAPH)} {{ "
                          f"{iri_term(graph)} {iri_term(REVISION)} ?r }} }}", dataset=False)
        return None if not rows else str(sorted(str(r[0]) for r in rows)[0])

    def _guarded_update(self, operations: Iterable[str], guards: Iterable[tuple[str, bool]],
                        graphs: Sequence[str], *, probe: tuple[str, str] | None = None,
                        what: str = "change") -> str | None:
        """Apply ``operations`` in one request if every guard holds; the revision of each of
        ``graphs`` is replaced in the same request.

        A guard is a graph pattern and whether it must match (True) or must not (False). It is
        tested as a counting sub-query, not with ``FILTER [NOT] EXISTS``, which Oxigraph
        evaluates slowly on large patterns (10 s for 2,000 names on 6,000 objects).

        Args:
            probe: a graph and a revision: whether that graph was at that revision when the
                request was applied is recorded (``_probe_held``), without guarding on it.

        Returns:
            The new revision token if the change was applied; None if a guard failed
            (nothing was written).

        Raises:
            OutcomeUnknownError: no answer came and the marker cannot be asked about now;
                the change is noted and settled at the next call.
        """
        token = str(uuid.uuid4())
        meta, client, applied = iri_term(META_GRAPH), iri_term(self._client), iri_term(APPLIED)
        held = iri_term(PROBE_HELD)
        mark = f"GRAPH {meta} {{ {client} {applied} {literal_term(token)} }}"
        # the old markers go first, in an operation of their own: Virtuoso 7.2 finds no
        # solution for a WHERE of only an OPTIONAL that matches nothing
        forget = (f"DELETE {{ GRAPH {meta} {{ {client} ?p ?old }} }} WHERE {{ VALUES ?p {{ "
                  f"{applied} {held} }} GRAPH {meta} {{ {client} ?p ?old }} }}")
        first = (f"INSERT {{ {mark} }}\nWHERE {{ " + "\n".join(
                     f"{{ SELECT (COUNT(*) AS ?guard{k}) WHERE {{ {pattern} }} }} "
                     f"FILTER(?guard{k} {'>' if exists else '='} 0)"
                     for k, (pattern, exists) in enumerate(guards)) + " }")
        ops = [forget, first]
        if probe is not None:
            g, rev = iri_term(probe[0]), iri_term(REVISION)
            ops.append(f"INSERT {{ GRAPH {meta} {{ {client} {held} {literal_term(token)} }} }} "
                       f"WHERE {{ {mark} GRAPH {meta} {{ {g} {rev} "
                       f"{literal_term(str(probe[1]))} }} }}")
        for graph in graphs:
            g, rev = iri_term(graph), iri_term(REVISION)
            ops.append(f"DELETE {{ GRAPH {meta} {{ {g} {rev} ?r }} }} INSERT {{ GRAPH {meta} "
                       f"{{ {g} {rev} {literal_term(token)} }} }} WHERE {{ {mark} OPTIONAL "
                       f"{{ GRAPH {meta} {{ {g} {rev} ?r }} }} }}")
        ops.extend(op.replace("%MARK%", mark) for op in operations)
        # one prologue for the whole request: its prefixes hold for every operation after it
        prologue = f"PREFIX sm: <{BASE}>\nPREFIX sc: <{scene_iri(self.cell, '')}>\n"
        self._settle_outcomes()  # before "forget" removes a marker still to be asked about
        try:
            self._run_update(prologue + " ;\n".join(ops))
        except OutcomeUnknownError:
            change = Pending(server=self.update_url, cell=self.cell, client=self._client,
                             token=token, what=what, sent=now())
            try:
                if self._applied(change):
                    # the answer was lost, the change was not; whether the probe held is not
                    # known, so the snapshot is not taken as its basis
                    self._probe_held = False
                    return token
            except StoreError:
                pass
            self._outcomes.record(change)
            raise
        rows = self._rows(f"SELECT ?p ?t WHERE {{ VALUES ?p {{ {applied} {held} }} GRAPH {meta} "
                          f"{{ {client} ?p ?t }} }}", dataset=False)
        marks = {(str(p), str(t)) for p, t in rows}
        self._probe_held = (PROBE_HELD, token) in marks
        return token if (APPLIED, token) in marks else None

    def _applied(self, change: Pending) -> bool:
        """Whether the server holds the marker of ``change`` (it was applied)."""
        meta, applied = iri_term(META_GRAPH), iri_term(APPLIED)
        rows = self._rows(f"SELECT ?t WHERE {{ GRAPH {meta} {{ {iri_term(change.client)} "
                          f"{applied} ?t }} }}", dataset=False)
        return any(str(r[0]) == change.token for r in rows)

    def _settle_outcomes(self) -> None:
        """Ask the server about changes whose outcome was unknown; say what it answers, and
        remove their markers."""
        if not self._outcomes.pending(self.update_url):
            return

        def applied(change: Pending) -> bool:
            found = self._applied(change)
            if change.client != self._client:  # another process's marker: no longer needed
                self._run_update(f"DELETE WHERE {{ GRAPH {iri_term(META_GRAPH)} {{ "
                                 f"{iri_term(change.client)} ?p ?o }} }}")
            return found

        try:
            self.settled = self._outcomes.settle(self.update_url, applied)
        except StoreError:
            return  # the server is still away: asked again at the next call

    # ------------------------------------------------------------------ prior knowledge
    def _ensure_prior(self) -> None:
        base_g = iri_term(BASE_ONTOLOGY)
        present = (f"GRAPH {base_g} {{ {base_g} {iri_term(RDF_TYPE)} "
                   f"{iri_term(OWL + 'Ontology')} }}")
        if self._ask(f"ASK {{ {present} }}"):
            return
        data = packaged_ontology().read_bytes()
        graph = check_prior_graph(data, str(packaged_ontology()), self.skill_names,
                                  server=self.hermit)
        lines = graph.serialize(format="nt", encoding="utf-8").decode("utf-8").splitlines()
        triples = [t.rstrip().removesuffix(".").rstrip() for t in lines if t.strip()]
        # two cells starting at once: only the first insert applies (the guard)
        self._guarded_update(_inserts(base_g, triples), [(present, False)], [BASE_ONTOLOGY])

    def _check_prior(self, version: str) -> None:
        data = self._sparql(f"CONSTRUCT {{ ?s ?p ?o }} WHERE {{ GRAPH {iri_term(BASE_ONTOLOGY)} "
                            f"{{ ?s ?p ?o }} }}", accept="application/n-triples", dataset=False)
        text = _normalised(data, self.url).serialize(format="nt", encoding="utf-8")
        check_prior_graph(text, f"{BASE_ONTOLOGY} on {self.url}", self.skill_names,
                          server=self.hermit)
        self._checked_prior = version

    def prior_version(self) -> str:
        version = self._revision(BASE_ONTOLOGY) or ""
        if version != self._checked_prior:
            self._check_prior(version)
        return version

    def _number_as_read(self, value: float) -> float:
        # Virtuoso 7.2 answers a double in SPARQL JSON results with six significant digits
        # (as C's %g; measured on 306 values from 1e-7 to 100): the snapshot holds what a
        # fresh read would give
        if sparql_dialects.is_virtuoso(self._query.server):
            return float(f"{value:g}")
        return value

    def scene_version(self) -> object:
        # "" while the scene graph has no revision yet (a new cell)
        return self._revision(self.graph) or ""

    # ------------------------------------------------------------------ reads
    def select(self, query: str, params: Sequence[Param] = ()) -> list[Row]:
        text = bind_params(load_query(query), params)
        if not self.cache_size:
            return self._rows(text)
        revisions = self._revisions()
        hit = self._cache.get(text)
        if hit is not None and hit[0] == revisions:
            self._cache.move_to_end(text)
            return list(hit[1])
        rows = self._rows(text)
        self._cache[text] = (revisions, tuple(rows))
        while len(self._cache) > self.cache_size:
            self._cache.popitem(last=False)
        return rows

    def _revisions(self) -> tuple[str | None, str | None]:
        """The revisions of the prior graph and this cell's scene graph, in one request."""
        rev = iri_term(REVISION)
        rows = self._rows(f"SELECT ?g ?r WHERE {{ VALUES ?g {{ {iri_term(BASE_ONTOLOGY)} "
                          f"{iri_term(self.graph)} }} GRAPH {iri_term(META_GRAPH)} {{ ?g {rev} "
                          f"?r }} }}", dataset=False)
        found = {str(g): str(r) for g, r in sorted(rows, key=lambda row: str(row[1]))}
        return found.get(BASE_ONTOLOGY), found.get(self.graph)

    def export(self, graph: str) -> rdflib.Graph:
        import rdflib

        sources = {"prior": [BASE_ONTOLOGY], "scene": [self.graph],
                   "all": [BASE_ONTOLOGY, self.graph]}.get(graph)
        if sources is None:
            raise StoreError(f"expected graph 'prior', 'scene' or 'all'; got {graph!r}")
        out = rdflib.Graph()
        out.bind("semmem", BASE)
        out.bind("skos", "http://www.w3.org/2004/02/skos/core#")
        for name in sources:
            data = self._sparql(f"CONSTRUCT {{ ?s ?p ?o }} WHERE {{ GRAPH {iri_term(name)} "
                                f"{{ ?s ?p ?o }} }}", accept="application/n-triples",
                                dataset=False)
            out += _normalised(data, self.url)
        return out

    # ------------------------------------------------------------------ scene writes
    def _object_triples(self, obj: SceneObject, cls: str, qualities: set[str]) -> list[str]:
        ind = _scene_term(self.cell, obj.name)
        pose = _scene_term(self.cell, obj.name, "_pose")
        typ = iri_term(RDF_TYPE)
        out = [f"{ind} {typ} {iri_term(OWL + 'NamedIndividual')}", f"{ind} {typ} {cls}",
               f"{ind} {_s('inScene')} {iri_term(self.scene_node)}",
               f"{ind} {_s('hasPose')} {pose}", *_individual(pose, "Pose")]
        for key, value in zip(("x", "y", "z", "roll", "pitch", "yaw"),
                              (*obj.position, *obj.orientation), strict=True):
            out.append(f"{pose} {_s(key)} {literal_term(float(value))}")
        for prop, term in (("hasColor", obj.color), ("hasSize", obj.size),
                           ("hasShape", obj.shape)):
            if term:
                if term not in qualities:
                    raise OntologyError(f"the ontology has no term {term!r}")
                out.append(f"{ind} {_s(prop)} {_base_term(term)}")
        if obj.dimensions is not None:
            dims = _scene_term(self.cell, obj.name, "_dims")
            out += [f"{ind} {_s('hasDimensions')} {dims}", *_individual(dims, "Dimensions")]
            for key, value in zip(("extentX", "extentY", "extentZ"), obj.dimensions,
                                  strict=True):
                out.append(f"{dims} {_s(key)} {literal_term(float(value))}")
        if obj.confidence is not None:
            out.append(f"{ind} {_s('confidence')} {literal_term(float(obj.confidence))}")
        if obj.label is not None:
            out.append(f"{ind} {_s('detectorLabel')} {literal_term(str(obj.label))}")
        return out

    def _difference_triples(self, known: Sequence[tuple[SceneObject, SceneObject]],
                            qualities: set[str]) -> tuple[list[tuple[str, str]], list[str],
                                                          list[str]]:
        """What updating objects whose stored form is known changes: the (subject, property)
        pairs whose values go, the nodes that go whole, and the triples that come."""
        cleared: list[tuple[str, str]] = []
        dropped: list[str] = []
        triples: list[str] = []

        def put(node: str, prop: str, term: str | None) -> None:
            cleared.append((node, _s(prop)))
            if term is not None:
                triples.append(f"{node} {_s(prop)} {term}")

        for obj, old in known:
            ind = _scene_term(self.cell, obj.name)
            pose = _scene_term(self.cell, obj.name, "_pose")
            for key, value, before in zip(("x", "y", "z", "roll", "pitch", "yaw"),
                                          (*obj.position, *obj.orientation),
                                          (*old.position, *old.orientation), strict=True):
                if float(value) != before:
                    put(pose, key, literal_term(float(value)))
            for prop, attr in (("hasColor", "color"), ("hasSize", "size"), ("hasShape", "shape")):
                term = getattr(obj, attr)
                if term != getattr(old, attr):
                    if term and term not in qualities:
                        raise OntologyError(f"the ontology has no term {term!r}")
                    put(ind, prop, _base_term(term) if term else None)
            if obj.dimensions != old.dimensions:
                dims = _scene_term(self.cell, obj.name, "_dims")
                cleared.append((ind, _s("hasDimensions")))
                dropped.append(dims)
                if obj.dimensions is not None:
                    triples += [f"{ind} {_s('hasDimensions')} {dims}",
                                *_individual(dims, "Dimensions"),
                                *(f"{dims} {_s(k)} {literal_term(float(v))}" for k, v in
                                  zip(("extentX", "extentY", "extentZ"), obj.dimensions,
                                      strict=True))]
            confidence = None if obj.confidence is None else float(obj.confidence)
            if confidence != old.confidence:
                put(ind, "confidence", None if confidence is None else literal_term(confidence))
            if obj.label != old.label:
                put(ind, "detectorLabel",
                    None if obj.label is None else literal_term(str(obj.label)))
        return cleared, dropped, triples

    def _update_ops(self, change: SceneChange, cls_term: Callable[[str], str],
                    qualities: set[str]) -> tuple[list[str], list[str]]:
        """The operations and the triples to insert that update ``change.update``: only what
        differs from the snapshot when the change was planned on the snapshot's revision (the
        guard on that revision makes the snapshot the server's state), else whole."""
        g, typ = iri_term(self.graph), iri_term(RDF_TYPE)
        named = iri_term(OWL + "NamedIndividual")
        ops: list[str] = []
        insert: list[str] = []
        snap = self._scene_cache
        held = (snap.objects if snap is not None and change.basis is not None
                and snap.version == change.basis else {})
        known = [(o, held[o.name]) for o in change.update if o.name in held]
        whole = [o for o in change.update if o.name not in held]
        retyped = whole + [o for o, old in known if o.type not in old.types]
        if retyped:
            pairs = " ".join(f"({_scene_term(self.cell, o.name)} {cls_term(o.type)})"
                             for o in retyped)
            # an individual's types are kept if they include the new one (as owlready2 does)
            ops.append(f"DELETE {{ GRAPH {g} {{ ?n {typ} ?t }} }} WHERE {{ %MARK% VALUES (?n "
                       f"?c) {{ {pairs} }} GRAPH {g} {{ ?n {typ} ?t FILTER(?t != {named}) }} "
                       f"OPTIONAL {{ GRAPH {g} {{ ?n {typ} ?c }} BIND(true AS ?has) }} "
                       f"FILTER(!BOUND(?has)) }}")
            insert += [f"{_scene_term(self.cell, o.name)} {typ} {cls_term(o.type)}"
                       for o, old in known if o.type not in old.types]
        if whole:
            inds = [_scene_term(self.cell, o.name) for o in whole]
            ops.append(_delete(g, "?n ?p ?o", f"FILTER(?p != {typ})", values=("?n", inds)))
            parts = [n for o in whole for n in _nodes(self.cell, o.name)[1:]]
            ops.append(_delete(g, "?n ?p ?o", values=("?n", parts)))
        for obj in whole:
            insert += self._object_triples(obj, cls_term(obj.type), qualities)
        if known:
            cleared, dropped, triples = self._difference_triples(known, qualities)
            if cleared:
                values = " ".join(f"({s} {p})" for s, p in cleared)
                ops.append(f"DELETE {{ GRAPH {g} {{ ?s ?p ?o }} }} WHERE {{ %MARK% VALUES (?s "
                           f"?p) {{ {values} }} GRAPH {g} {{ ?s ?p ?o }} }}")
            if dropped:
                ops.append(_delete(g, "?n ?p ?o", values=("?n", dropped)))
            insert += triples
        return ops, insert

    def apply_scene_change(self, change: SceneChange) -> None:
        if change.is_empty():
            self._note_seen(change)
            return
        vocab = self._vocabulary or self.vocabulary()
        classes = set(vocab.parents) | set(vocab.labels)
        qualities = set(vocab.colors) | set(vocab.sizes) | set(vocab.shapes)

        def cls_term(name: str) -> str:
            if name not in classes:
                raise OntologyError(f"the ontology has no term {name!r}")
            return _base_term(name)

        g, typ = iri_term(self.graph), iri_term(RDF_TYPE)
        named = iri_term(OWL + "NamedIndividual")
        scene = iri_term(self.scene_node)
        ops: list[str] = []
        guards: list[tuple[str, bool]] = []
        insert = [f"{g} {typ} {iri_term(OWL + 'Ontology')}", *_individual(scene, "Scene")]
        if change.clear:
            ops.append(_delete(g, "?s ?p ?o"))
        gone = [node for name in change.remove for node in _nodes(self.cell, name)]
        if gone:
            ops.append(_delete(g, "?n ?p ?o", values=("?n", gone)))
            ops.append(_delete(g, "?s ?p ?n", values=("?n", gone)))
        if change.basis is not None:  # planned on this revision of the scene, or refused
            meta, rev = iri_term(META_GRAPH), iri_term(REVISION)
            if change.basis:
                guards.append((f"GRAPH {meta} {{ {g} {rev} {literal_term(str(change.basis))} }}",
                               True))
            else:
                guards.append((f"GRAPH {meta} {{ {g} {rev} ?r }}", False))
        if change.add and not change.clear:
            added = [_scene_term(self.cell, o.name) for o in change.add]
            guards.append((f"VALUES ?n {{ {' '.join(added)} }} GRAPH {g} {{ ?n ?p ?o }}",
                           False))
        for obj in change.add:
            insert += self._object_triples(obj, cls_term(obj.type), qualities)
        update_ops, update_triples = self._update_ops(change, cls_term, qualities)
        ops += update_ops
        insert += update_triples
        for name, robot_class in change.robots.items():
            robot = _scene_term(self.cell, name)
            pose = _scene_term(self.cell, name, "_pose")
            triples = [f"{robot} {typ} {named}", f"{robot} {typ} {cls_term(robot_class)}",
                       f"{robot} {_s('inScene')} {scene}", f"{robot} {_s('hasPose')} {pose}",
                       *_individual(pose, "Pose"),
                       *(f"{pose} {_s(k)} {literal_term(0.0)}"
                         for k in ("x", "y", "z", "roll", "pitch", "yaw"))]
            # a robot already present is kept as it is
            ops.append(f"INSERT {{ GRAPH {g} {{ {' . '.join(triples)} }} }} WHERE {{ %MARK% "
                       f"FILTER NOT EXISTS {{ GRAPH {g} {{ {robot} ?p ?o }} }} }}")
        last = _s("lastNumber")
        if change.counters:
            counters = [(_scene_term(self.cell, f"Counter_{t}"), int(n))
                        for t, n in change.counters.items()]
            if not change.clear:
                pairs = " ".join(f"({c} {n})" for c, n in counters)
                guards.append((f"VALUES (?c ?m) {{ {pairs} }} GRAPH {g} "
                               f"{{ ?c {last} ?n FILTER(?n >= ?m) }}", False))
            ops.append(_delete(g, f"?n {last} ?v", values=("?n", [c for c, _ in counters])))
        for type_name, number in change.counters.items():
            counter = _scene_term(self.cell, f"Counter_{type_name}")
            insert += [*_individual(counter, "NameCounter"), f"{counter} {_s('inScene')} {scene}",
                       f"{counter} {_s('countsType')} {cls_term(type_name)}",
                       f"{counter} {last} {literal_term(int(number))}"]
        ops.extend(_inserts(g, insert))
        if change.last_referents is not None:
            ref = _s("lastReferent")
            ops.append(_delete(g, f"{scene} {ref} ?o"))
            if change.last_referents:
                names = " ".join(_scene_term(self.cell, n) for n in change.last_referents)
                ops.append(f"INSERT {{ GRAPH {g} {{ {scene} {ref} ?n }} }} WHERE {{ %MARK% "
                           f"VALUES ?n {{ {names} }} GRAPH {g} {{ ?n {_s('inScene')} {scene} }} }}")
        basis = change.basis
        probe = None
        if basis is None and self._scene_cache is not None:
            probe = (self.graph, str(self._scene_cache.version))
        token = self._guarded_update(ops, guards, [self.graph], probe=probe,
                                     what=f"scene change of cell {self.cell!r}")
        if token is not None:
            if basis is None and self._probe_held:
                basis = self._scene_cache.version if self._scene_cache else None
            self._commit_to_snapshot(change, basis, token)
            return
        raise SceneConflictError(
            f"the scene of cell {self.cell!r} was changed by another process while this "
            "change was planned (a name or counter number it gives is taken); nothing "
            "was written", hint="run it again: it is planned afresh")

    # ------------------------------------------------------------------ learning
    def apply_learning(self, learning: Learning) -> None:
        vocab = self.vocabulary()
        known = set(vocab.parents) | set(vocab.labels) | {a.name for a in vocab.actions}
        b = iri_term(BASE_ONTOLOGY)
        typ, label, alt = iri_term(RDF_TYPE), iri_term(RDFS_LABEL), iri_term(SKOS_ALT)
        triples: list[str] = []
        guards: list[tuple[str, bool]] = []
        for c in learning.classes:
            if c.name in known:
                raise OntologyError(f"the ontology already has a term {c.name!r}")
            node = _base_term(c.name)
            guards.append((f"GRAPH {b} {{ {node} ?p ?o }}", False))
            triples += [f"{node} {typ} {iri_term(OWL + 'Class')}",
                        f"{node} {iri_term('http://www.w3.org/2000/01/rdf-schema#subClassOf')} "
                        f"{self._term_in_prior(c.parent, vocab)}",
                        f"{node} {label} {literal_term(c.label, lang='en')}"]
            triples += [f"{node} {alt} {literal_term(w, lang='en')}" for w in c.synonyms]
            if c.note:
                triples.append(f"{node} {_s('learned')} {literal_term(c.note)}")
        new_classes = {c.name for c in learning.classes}
        for cls_name, word in learning.synonyms:
            node = (_base_term(cls_name) if cls_name in new_classes
                    else self._term_in_prior(cls_name, vocab))
            triples.append(f"{node} {alt} {literal_term(word, lang='en')}")
        def term(local: str) -> str:  # a term of the prior, or one this step defines
            return (_base_term(local) if local in new_classes
                    else self._term_in_prior(local, vocab))

        for a in learning.actions:
            if a.name in known or self._has_subject(a.name):
                raise OntologyError(f"the ontology already has a term {a.name!r}")
            node = _base_term(a.name)
            guards.append((f"GRAPH {b} {{ {node} ?p ?o }}", False))
            triples += [f"{node} {typ} {iri_term(OWL + 'NamedIndividual')}",
                        f"{node} {typ} {term(a.action_class)}",
                        f"{node} {label} {literal_term(a.name.replace('_', ' '), lang='en')}",
                        f"{node} {_s('actorType')} {term(a.actor_type)}",
                        f"{node} {_s('objectType')} {term(a.object_type)}",
                        f"{node} {_s('skillName')} {literal_term(a.skill)}"]
            if a.destination_type:
                triples.append(f"{node} {_s('destinationType')} {term(a.destination_type)}")
            for key, value in a.parameters.items():
                prop = _base_term(key)
                if not self._ask(f"ASK {{ GRAPH {b} {{ {prop} {typ} "
                                 f"{iri_term(OWL + 'DatatypeProperty')} }} }}"):
                    raise OntologyError(f"the ontology has no datatype property {key!r}")
                literal = literal_term(value if isinstance(value, str) else float(value))
                triples.append(f"{node} {prop} {literal}")
            if a.note:
                triples.append(f"{node} {_s('learned')} {literal_term(a.note)}")
        for sig in learning.signatures:
            if sig.name in known or self._has_subject(sig.name):
                raise OntologyError(f"the ontology already has a term {sig.name!r}")
            guards.append((f"GRAPH {b} {{ {_base_term(sig.name)} ?p ?o }}", False))
            cls = (_base_term(sig.type) if sig.type in new_classes
                   else self._term_in_prior(sig.type, vocab))
            triples += _signature_triples(sig, cls, set(vocab.colors) | set(vocab.shapes))
        ops = []
        if triples:
            ops.extend(_inserts(b, triples))
        g = iri_term(self.graph)
        snapshot = self.scene_snapshot()
        qualities = set(vocab.colors) | set(vocab.sizes) | set(vocab.shapes)
        for r in learning.relinks:
            if r.individual not in snapshot:
                raise MemoryFileError(f"no scene individual {r.individual!r}")
            ind = iri_term(scene_iri(self.cell, check_individual_name(r.individual)))
            cls = (_base_term(r.new_type) if r.new_type in new_classes
                   else self._term_in_prior(r.new_type, vocab))
            guards.append((f"GRAPH {g} {{ {ind} {_s('inScene')} ?s }}", True))
            ops.append(f"DELETE {{ GRAPH {g} {{ {ind} {typ} ?t }} }} INSERT {{ GRAPH {g} {{ "
                       f"{ind} {typ} {cls} }} }} WHERE {{ %MARK% GRAPH {g} {{ {ind} {typ} ?t "
                       f"FILTER(?t != {iri_term(OWL + 'NamedIndividual')}) }} }}")
            for attr, value in r.values.items():
                prop = _QUALITY_PROPS.get(attr, "")
                if not prop or value not in qualities:
                    raise OntologyError(f"expected a colour, size or shape value for "
                                        f"{r.individual!r}; got {attr}={value!r}")
                ops.append(f"DELETE {{ GRAPH {g} {{ {ind} {_s(prop)} ?v }} }} INSERT {{ GRAPH "
                           f"{g} {{ {ind} {_s(prop)} {_base_term(value)} }} }} WHERE {{ %MARK% "
                           f"OPTIONAL {{ GRAPH {g} {{ {ind} {_s(prop)} ?v }} }} }}")
        if learning.history is not None:
            ops.extend(_history_ops(learning.history))
            guards.extend(_history_guards(learning.history))
        if not ops:
            return
        graphs = ([BASE_ONTOLOGY] if learning.touches_prior() else []) + (
            [self.graph] if learning.relinks else []) + (
            [HISTORY_GRAPH] if learning.history is not None else [])
        if learning.relinks:
            self._scene_cache = None
        if self._own_update(ops, guards, graphs, "learning step",
                            learning.touches_prior()) is None:
            raise StoreError("another cell changed the same knowledge while this was learned "
                             "(a term it defines exists now, or an individual it re-links is "
                             "gone); nothing was learned", hint="ask again")

    # ------------------------------------------------------------------ history
    def update_history(self, change: HistoryChange) -> bool:
        if change.is_empty():
            return True
        return self._guarded_update(_history_ops(change), _history_guards(change),
                                    [HISTORY_GRAPH], what="history entry") is not None

    def history_select(self, query: str, params: Sequence[Param] = ()) -> list[Row]:
        # the history graph is named in the query (GRAPH <…/history>): no dataset is sent
        return self._rows(bind_params(load_query(query), params), dataset=False)

    def history_graph(self) -> rdflib.Graph:
        data = self._sparql(f"CONSTRUCT {{ ?s ?p ?o }} WHERE {{ GRAPH {iri_term(HISTORY_GRAPH)} "
                            f"{{ ?s ?p ?o }} }}", accept="application/n-triples", dataset=False)
        return _normalised(data, self.url)

    def apply_unlearning(self, unlearning: Unlearning) -> None:
        b, typ = iri_term(BASE_ONTOLOGY), iri_term(RDF_TYPE)
        ops: list[str] = []
        graphs: list[str] = [HISTORY_GRAPH]
        cells = sorted({r.cell for r in unlearning.restores})
        for r in unlearning.restores:
            ops += _restore_ops(r)
        retyped = self._cells_with(unlearning.retype)
        for name in unlearning.retype:
            cls, unknown = _base_term(name), _base_term("NewObject")
            ops.append(f"DELETE {{ GRAPH ?g {{ ?i {typ} {cls} }} }} INSERT {{ GRAPH ?g {{ ?i "
                       f"{typ} {unknown} }} }} WHERE {{ %MARK% GRAPH ?g {{ ?i {typ} {cls} }} "
                       f"FILTER(STRSTARTS(STR(?g), {literal_term(SCENE_ROOT)})) }}")
        graphs += [scene_graph(c) for c in sorted(set(cells) | retyped)]
        names = [_base_term(n) for n in (*unlearning.signatures, *unlearning.actions,
                                         *unlearning.classes)]
        if names:
            ops.append(_delete(b, "?n ?p ?o", values=("?n", names)))
            ops.append(_delete(b, "?s ?p ?n", values=("?n", names)))
        alt = iri_term(SKOS_ALT)
        for cls_name, word in unlearning.synonyms:
            ops.append(f"DELETE {{ GRAPH {b} {{ {_base_term(cls_name)} {alt} "
                       f"{literal_term(word, lang='en')} }} }} WHERE {{ %MARK% }}")
        if unlearning.touches_prior():
            graphs.append(BASE_ONTOLOGY)
        ops += _history_ops(unlearning.history)
        if self.graph in graphs:
            self._scene_cache = None  # individuals re-typed: the snapshot is read afresh
        if not self._own_update(ops, _history_guards(unlearning.history), graphs,
                                "forgetting", unlearning.touches_prior()):
            raise StoreError("another cell changed the history while this was forgotten; "
                             "nothing was forgotten", hint="try again")

    def _own_update(self, ops: list[str], guards: Iterable[tuple[str, bool]],
                    graphs: Sequence[str], what: str, touches_prior: bool) -> str | None:
        """``_guarded_update`` for a learning or forgetting step, already checked against the
        prior this store checked: when the step changes the prior and the server shows it was
        applied to that revision (a probe in the same request), the new revision is taken as
        checked, so it is not read and checked again (the shapes and HermiT over the whole
        prior, about half a second); otherwise another cell changed the prior between, and the
        next ``prior_version()`` checks it."""
        checked = self._checked_prior if touches_prior else None
        probe = (BASE_ONTOLOGY, checked) if checked else None
        token = self._guarded_update(ops, guards, graphs, what=what, probe=probe)
        if token is not None and probe is not None and self._probe_held:
            self._checked_prior = token
        return token

    def _cells_with(self, classes: Sequence[str]) -> set[str]:
        """The cells whose scene graphs hold individuals of ``classes``."""
        if not classes:
            return set()
        values = " ".join(_base_term(c) for c in classes)
        rows = self._rows(f"SELECT DISTINCT ?g WHERE {{ VALUES ?c {{ {values} }} GRAPH ?g {{ "
                          f"?i {iri_term(RDF_TYPE)} ?c }} FILTER(STRSTARTS(STR(?g), "
                          f"{literal_term(SCENE_ROOT)})) }}", dataset=False)
        return {str(g)[len(SCENE_ROOT):] for (g,) in rows}

    def _term_in_prior(self, local: str, vocab: Any) -> str:
        if local in vocab.parents or local in vocab.labels or self._has_subject(local):
            return _base_term(local)
        raise OntologyError(f"the ontology has no term {local!r}")

    def _has_subject(self, local: str) -> bool:
        return self._ask(f"ASK {{ GRAPH {iri_term(BASE_ONTOLOGY)} {{ {_base_term(local)} ?p ?o "
                         f"}} }}")

    def close(self) -> None:
        """Forget this client's change marker on the server and close the connections."""
        try:
            if not any(p.client == self._client for p in self._outcomes.pending(self.update_url)):
                meta, client = iri_term(META_GRAPH), iri_term(self._client)
                self._run_update(f"DELETE WHERE {{ GRAPH {meta} {{ {client} ?p ?o }} }}")
        except StoreError:
            pass
        self._query.close_connection()
        self._update.close_connection()
        super().close()


def _signature_triples(sig: Signature, cls: str, qualities: set[str]) -> list[str]:
    """The triples of one recognition signature individual (``cls``: its type, as a term)."""
    node, typ = _base_term(sig.name), iri_term(RDF_TYPE)
    out = [f"{node} {typ} {iri_term(OWL + 'NamedIndividual')}",
           f"{node} {typ} {_base_term('RecognitionSignature')}",
           f"{node} {iri_term(RDFS_LABEL)} {literal_term(signature_label(sig), lang='en')}",
           f"{node} {_s('signatureOf')} {cls}",
           f"{node} {_s('signatureSource')} {literal_term(sig.source)}"]
    for prop, value in zip(("longSide", "shortSide", "seenHeight"), sig.features, strict=True):
        out.append(f"{node} {_s(prop)} {literal_term(float(value))}")
    for prop, term in (("seenColor", sig.color), ("seenShape", sig.shape)):
        if term:
            if term not in qualities:
                raise OntologyError(f"the ontology has no term {term!r}")
            out.append(f"{node} {_s(prop)} {_base_term(term)}")
    if sig.view is not None:
        out.append(f"{node} {_s('viewDescriptor')} {literal_term(sig.view)}")
    if sig.note:
        out.append(f"{node} {_s('learned')} {literal_term(sig.note)}")
    return out


def _history_term(value: object) -> str:
    """An object of a history triple: an IRI, or a literal (times as xsd:dateTime)."""
    if isinstance(value, IRI):
        return iri_term(str(value))
    if isinstance(value, dt.datetime):
        return f'"{value.isoformat(timespec="milliseconds")}"^^{iri_term(XSD + "dateTime")}'
    return literal_term(value)  # type: ignore[arg-type]


def _history_ops(change: HistoryChange) -> list[str]:
    """The update operations of a history change (each under this request's marker)."""
    g = iri_term(HISTORY_GRAPH)
    ops = []
    if change.drop:
        ops.append(_delete(g, "?n ?p ?o", values=("?n", [iri_term(n) for n in change.drop])))
    for subject, prop, _ in change.replace:
        ops.append(_delete(g, f"{iri_term(subject)} {iri_term(prop)} ?o"))
    triples = [f"{iri_term(s)} {iri_term(p)} {_history_term(o)}"
               for s, p, o in (*change.replace, *change.add)]
    if triples:
        ops.extend(_inserts(g, triples))
    return ops


def _history_guards(change: HistoryChange) -> list[tuple[str, bool]]:
    """A change that requires subjects applies only if none of them is missing."""
    if not change.require:
        return []
    nodes = " ".join(iri_term(n) for n in change.require)
    return [(f"VALUES ?n {{ {nodes} }} FILTER NOT EXISTS {{ GRAPH {iri_term(HISTORY_GRAPH)} "
             f"{{ ?n ?p ?o }} }}", False)]


def _restore_ops(r: Restore) -> list[str]:
    """Put one re-linked scene individual back as it was (in its cell's graph)."""
    g = iri_term(scene_graph(r.cell))
    ind = iri_term(scene_iri(r.cell, check_individual_name(r.individual)))
    typ = iri_term(RDF_TYPE)
    ops = [f"DELETE {{ GRAPH {g} {{ {ind} {typ} ?t }} }} INSERT {{ GRAPH {g} {{ {ind} {typ} "
           f"{_base_term(r.type)} }} }} WHERE {{ %MARK% GRAPH {g} {{ {ind} {typ} ?t "
           f"FILTER(?t != {iri_term(OWL + 'NamedIndividual')}) }} }}"]
    for attr, value in r.values.items():
        prop = _s(_QUALITY_PROPS[attr])
        ops.append(_delete(g, f"{ind} {prop} ?v"))
        if value:
            ops.append(f"INSERT {{ GRAPH {g} {{ {ind} {prop} {_base_term(value)} }} }} WHERE {{ "
                       f"%MARK% GRAPH {g} {{ {ind} {typ} ?t }} }}")
    return ops


def server_prior(url: str, *, timeout: float = DEFAULT_TIMEOUT_S) -> bytes:
    """The prior knowledge the SPARQL server at ``url`` holds, as N-Triples (empty: none yet),
    read as a cell reads it (credentials from ``SEMMEM_STORE_USER``/``_PASSWORD``); for
    ``semmem check --store``, which writes nothing.

    Raises:
        StoreError: the server cannot be reached or sends something else.
    """
    auth = None
    if os.environ.get("SEMMEM_STORE_USER"):
        auth = (os.environ["SEMMEM_STORE_USER"], os.environ.get("SEMMEM_STORE_PASSWORD", ""))
    scheme = os.environ.get("SEMMEM_STORE_AUTH") or AuthScheme.AUTO
    endpoint = SparqlEndpoint(url, auth, timeout, scheme)
    data = endpoint.post([("query", f"CONSTRUCT {{ ?s ?p ?o }} WHERE {{ GRAPH "
                                    f"{iri_term(BASE_ONTOLOGY)} {{ ?s ?p ?o }} }}")],
                         "application/n-triples")
    graph = _normalised(data, endpoint.url)
    return graph.serialize(format="nt", encoding="utf-8") if len(graph) else b""


def _normalised(ntriples: bytes, url: str) -> rdflib.Graph:
    """Parse N-Triples; a literal without datatype or language becomes ``xsd:string`` (RDF 1.1
    makes them one, rdflib does not; owlready2 and the ontology file write ``xsd:string``).

    Raises:
        StoreError: the server at ``url`` sent something else.
    """
    import rdflib

    graph = rdflib.Graph()
    try:
        graph.parse(data=ntriples.decode("utf-8"), format="nt")
    except Exception as exc:  # rdflib's parser errors, or bytes that are not UTF-8
        raise StoreError(f"the SPARQL server at {url} sent a graph that is not N-Triples: "
                         f"{' '.join(str(exc).split())[:300]}") from None
    plain = [(s, p, o) for s, p, o in graph
             if isinstance(o, rdflib.Literal) and o.datatype is None and o.language is None]
    for s, p, o in plain:
        graph.remove((s, p, o))
        graph.add((s, p, rdflib.Literal(str(o), datatype=rdflib.XSD.string)))
    return graph


def _s(local: str) -> str:
    """A term of the prior ontology, written ``sm:local`` (prefix declared in every update)."""
    _base_term(local)
    return f"sm:{local}"


def _scene_term(cell: str, name: str, suffix: str = "") -> str:
    """``<…/scene/<cell>#<name><suffix>>`` for a valid individual or counter name."""
    if name.startswith("Counter_"):
        _base_term(name[len("Counter_"):])
    else:
        check_individual_name(name)
    iri_term(scene_iri(cell, name + suffix))
    return f"sc:{name}{suffix}"  # prefix declared in every update of this cell's store


def _nodes(cell: str, name: str) -> list[str]:
    """The individual ``name`` and its pose and dimensions individuals."""
    return [_scene_term(cell, name, suffix) for suffix in ("", "_pose", "_dims")]


def _inserts(graph: str, triples: Sequence[str]) -> list[str]:
    """Insert ``triples`` into ``graph`` if this request's change marker is set, as operations
    of about ``INSERT_CHUNK`` triples each (one request still: Virtuoso refuses an operation
    whose SQL translation passes 10,000 lines, about 1,000 triples). Triples that share a blank
    node stay in one operation: a blank node label means one node only within its template."""
    parent: dict[str, str] = {}

    def root(label: str) -> str:
        while parent.setdefault(label, label) != label:
            label = parent[label]
        return label

    labels = [_BNODE_RE.findall(t) for t in triples]
    for found in labels:
        for other in found[1:]:
            parent[root(other)] = root(found[0])
    groups: dict[object, list[str]] = {}
    for i, (triple, found) in enumerate(zip(triples, labels, strict=True)):
        groups.setdefault(root(found[0]) if found else i, []).append(triple)
    chunks: list[list[str]] = [[]]
    for group in groups.values():
        if chunks[-1] and len(chunks[-1]) + len(group) > INSERT_CHUNK:
            chunks.append([])
        chunks[-1].extend(group)
    return [f"INSERT {{ GRAPH {graph} {{\n" + " .\n".join(chunk) + " }} WHERE { %MARK% }"
            for chunk in chunks if chunk]


def _individual(node: str, cls: str) -> list[str]:
    return [f"{node} {iri_term(RDF_TYPE)} {iri_term(OWL + 'NamedIndividual')}",
            f"{node} {iri_term(RDF_TYPE)} {_base_term(cls)}"]


def _delete(graph: str, pattern: str, filters: str = "",
            values: tuple[str, Sequence[str]] | None = None) -> str:
    """Delete the triples of ``graph`` that match ``pattern`` (for each of ``values``: a
    variable and its terms), if this request's change marker is set (``%MARK%``, see
    ``RemoteStore._guarded_update``)."""
    bound = f"VALUES {values[0]} {{ {' '.join(values[1])} }} " if values else ""
    return (f"DELETE {{ GRAPH {graph} {{ {pattern} }} }} WHERE {{ %MARK% {bound}GRAPH {graph} "
            f"{{ {pattern} {filters} }} }}")
