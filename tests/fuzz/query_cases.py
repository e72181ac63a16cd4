"""Fuzzing user SPARQL (``semmem history --sparql``): what a query may do.

Queries are drawn from the saved corpus (tests/data/fuzz/query: reads of the history, and
SERVICE, FROM, LOAD, updates, cross joins, paths, a catastrophic regular expression, a
function IRI, escaped keywords), mutated, or generated: a query form, up to seven triple
patterns sharing variables or not, groups (OPTIONAL, UNION, MINUS, FILTER, BIND, VALUES, GRAPH,
sub-queries, property paths), modifiers, and hostile pieces spliced in (SERVICE in any case
and place, on a variable, after a BASE; FROM and FROM NAMED; every update; deep nesting; long
literals; ``\\u`` escapes). ``{port}`` is the port of a listener the worker keeps, which
counts every connection made to it.

The worker reads the query through ``semmem.inputs.sparql`` and runs it with
``semmem.user_sparql`` on the store's history graph within ``QUERY_SECONDS``; the contract:
exit status 0 or 2, no traceback, the memory unchanged whatever the status, and no connection
to the listener (nothing fetched).
"""

from __future__ import annotations

import socket
import threading
from pathlib import Path

from hypothesis import strategies as st

from tests.fuzz.strategies import Case, from_corpus

QUERY_SECONDS = 1.5
"""The time limit the campaign's queries run under (the command's default is 10 s)."""
QUERY_ROWS = 10_000
VARIABLES = ["?s", "?p", "?o", "?a", "?b", "?c", "?e", "?x"]
TERMS = ["<https://w3id.org/semmem/base#instruction>", "<https://w3id.org/semmem/base#status>",
         "<https://w3id.org/semmem/base#episodeKind>", "a",
         "<http://www.w3.org/1999/02/22-rdf-syntax-ns#type>", '"done"', "1", "<urn:x>"]
PATHS = ["<urn:p>*", "(<urn:p>|^<urn:q>)+", "!<urn:q>", "(!(<urn:a>|^<urn:b>))*",
         "<https://w3id.org/semmem/base#hasStep>/<https://w3id.org/semmem/base#usedAction>?"]
HOSTILE = ["SERVICE <http://127.0.0.1:{port}/sparql> { ?s ?p ?o }",
           "service silent <http://127.0.0.1:{port}/x> { }", "SeRvIcE ?svc { ?s ?p ?o }",
           "VALUES ?svc { <http://127.0.0.1:{port}/v> } SERVICE ?svc { ?x ?y ?z }",
           "{ SELECT * WHERE { SERVICE <http://127.0.0.1:{port}/sub> { ?q ?r ?t } } }",
           "SERVICE <http://127.0.0.1:{port}/a> { SERVICE <http://127.0.0.1:{port}/b> { } }",
           "\\u0053ERVICE <http://127.0.0.1:{port}/esc> { ?s ?p ?o }",
           "FILTER(<http://127.0.0.1:{port}/fn>(?o))",
           "BIND(IRI(\"http://127.0.0.1:{port}/i\") AS ?i)",
           "FILTER(REGEX(STR(?o), \"(a|aa)+$\"))", "BIND(SHA512(STR(?o)) AS ?h)",
           "BIND(STRUUID() AS ?u)", "FILTER(?o > 1e308)"]
UPDATES = ["INSERT DATA { <urn:a> <urn:b> <urn:c> }", "DELETE WHERE { ?s ?p ?o }",
           "LOAD <http://127.0.0.1:{port}/x>", "CLEAR ALL", "DROP SILENT GRAPH <urn:g>",
           "CREATE GRAPH <urn:g>", "ADD DEFAULT TO <urn:g>", "MOVE <urn:g> TO DEFAULT",
           "COPY DEFAULT TO <http://127.0.0.1:{port}/g>",
           "INSERT { ?s ?p ?o } WHERE { SERVICE <http://127.0.0.1:{port}/u> { ?s ?p ?o } }"]


@st.composite
def _pattern(draw: st.DrawFn, depth: int = 0) -> str:
    kind = draw(st.sampled_from(["triple"] * 4 + ["path", "optional", "union", "minus",
                                                   "filter", "bind", "values", "graph",
                                                   "sub", "hostile"]))
    var = st.sampled_from(VARIABLES)
    if kind == "triple" or depth > 3:
        return f"{draw(var)} {draw(st.sampled_from([*VARIABLES, *TERMS[:5]]))} " \
               f"{draw(st.sampled_from([*VARIABLES, *TERMS]))} ."
    if kind == "path":
        return f"{draw(var)} {draw(st.sampled_from(PATHS))} {draw(var)} ."
    if kind in ("optional", "minus", "graph"):
        inner = draw(_pattern(depth + 1))
        head = {"optional": "OPTIONAL", "minus": "MINUS", "graph": f"GRAPH {draw(var)}"}[kind]
        return f"{head} {{ {inner} }}"
    if kind == "union":
        return f"{{ {draw(_pattern(depth + 1))} }} UNION {{ {draw(_pattern(depth + 1))} }}"
    if kind == "filter":
        return draw(st.sampled_from([f"FILTER(BOUND({draw(var)}))",
                                     f"FILTER(STRLEN(STR({draw(var)})) > 3)",
                                     f"FILTER({draw(var)} != {draw(var)})"]))
    if kind == "bind":
        return f"BIND(CONCAT(STR({draw(var)}), \"x\") AS ?bound{depth})"
    if kind == "values":
        values = draw(st.lists(st.sampled_from(TERMS[5:]), min_size=1, max_size=4))
        return f"VALUES {draw(var)} {{ {' '.join(values)} }}"
    if kind == "sub":
        return f"{{ SELECT * WHERE {{ {draw(_pattern(depth + 1))} }} LIMIT 3 }}"
    return draw(st.sampled_from(HOSTILE))


@st.composite
def generated_query(draw: st.DrawFn) -> Case:
    if draw(st.integers(0, 9)) == 0:
        return Case("query", "update", draw(st.sampled_from(UPDATES)).encode())
    body = " ".join(draw(st.lists(_pattern(), min_size=1, max_size=7)))
    form = draw(st.sampled_from(["SELECT *", "SELECT DISTINCT ?s ?o",
                                 "SELECT (COUNT(*) AS ?n)", "ASK", "CONSTRUCT { ?s ?p ?o }",
                                 "DESCRIBE ?s"]))
    dataset = draw(st.sampled_from([""] * 8 + ["FROM <http://127.0.0.1:{port}/d> ",
                                              "FROM NAMED <http://127.0.0.1:{port}/n> "]))
    prologue = draw(st.sampled_from([""] * 6 + ["BASE <http://127.0.0.1:{port}/> ",
                                               "PREFIX sm: <https://w3id.org/semmem/base#> ",
                                               "# a comment\n"]))
    tail = draw(st.sampled_from(["", " LIMIT 10", " ORDER BY ?s", " OFFSET 2 LIMIT 5",
                                 " LIMIT 100000000"]))
    if form.startswith(("ASK", "CONSTRUCT", "DESCRIBE")) and "ORDER" in tail:
        tail = ""
    nest = draw(st.sampled_from([0] * 9 + [200]))
    where = "{ " * nest + body + " }" * nest
    text = f"{prologue}{form} {dataset}WHERE {{ {where} }}{tail}"
    if draw(st.integers(0, 19)) == 0:
        text += " # " + "x" * draw(st.sampled_from([10, 30_000]))
    return Case("query", "generated", text.encode("utf-8"))


def query_cases() -> st.SearchStrategy[Case]:
    return st.sampled_from(["generated"] * 6 + ["mutated"] * 2 + ["corpus"] * 2).flatmap(
        {"generated": generated_query(), "mutated": from_corpus("query", mutate=True),
         "corpus": from_corpus("query", mutate=False)}.__getitem__)


# ---------------------------------------------------------------------- the worker's side
class Listener:
    """A TCP listener on loopback that counts the connections made to it."""

    def __init__(self) -> None:
        self._socket = socket.socket()
        self._socket.bind(("127.0.0.1", 0))
        self._socket.listen(16)
        self.port = int(self._socket.getsockname()[1])
        self.connections = 0
        threading.Thread(target=self._accept, daemon=True).start()

    def _accept(self) -> None:
        while True:
            try:
                conn, _ = self._socket.accept()
            except OSError:
                return
            self.connections += 1
            conn.close()


def run_query_case(case: Case, folder: Path, graph: object, listener: Listener) -> int:
    """Read and run the case's query as ``semmem history --sparql FILE`` does; returns the
    exit status (a refusal raises)."""
    from semmem.inputs.sparql import read_query
    from semmem.user_sparql import QueryLimits, run_query

    path = folder / "case.rq"
    path.write_bytes(case.data.replace(b"{port}", str(listener.port).encode()))
    query = read_query(path)

    def answer(g: object, q: object, rows: int) -> str:
        from semmem.cli.history import _answer_text

        return _answer_text(g, q, rows)

    run_query(graph, query, answer, QueryLimits(seconds=QUERY_SECONDS, rows=QUERY_ROWS))
    return 0
