"""A user's SPARQL query (``semmem history --sparql FILE``), read and checked before it runs.

The query is read through the input layer (size bounded, UTF-8, FIFOs and devices handled),
parsed by rdflib's SPARQL parser and refused, with the reason, when it is not a query that
reads the graph it is given:

- an update (``INSERT``, ``DELETE``, ``LOAD``, ``CLEAR``, ``DROP`` …) where a query is
  expected;
- ``SERVICE`` (a federated query: the process would fetch from the address it names);
- ``FROM`` and ``FROM NAMED`` (rdflib loads the graphs they name, from the web too).

So a user's query never makes semmem fetch anything. How long a query may run and how many
results it may give is ``semmem.user_sparql``'s concern (it runs the checked query).
"""

from __future__ import annotations

from dataclasses import dataclass
from pathlib import Path
from typing import Any

from semmem.errors import BadInputError, LimitError
from semmem.inputs.reading import read_input
from semmem.inputs.text import decode

MAX_QUERY_CHARS = 20_000
"""Characters of one user query (a long hand-written query has about 2,000)."""
QUERY_FORMS = {"SelectQuery": "SELECT", "AskQuery": "ASK", "ConstructQuery": "CONSTRUCT",
               "DescribeQuery": "DESCRIBE"}
_REFUSED = {"ServiceGraphPattern": "SERVICE (a federated query: it would make semmem fetch "
                                   "from the address it names)",
            "DatasetClause": "FROM or FROM NAMED (rdflib would load the graphs they name, "
                             "from the web too)"}


@dataclass(frozen=True)
class CheckedQuery:
    """A query that passed the checks: its text, its form (SELECT, ASK, CONSTRUCT,
    DESCRIBE) and where it came from."""

    text: str
    form: str
    origin: str


def read_query(path: str | Path) -> CheckedQuery:
    """The query of the file ``path`` (``-``: standard input), read and checked.

    Raises:
        BadInputError: unreadable, not UTF-8, too long, or refused by ``check_query``.
        FileSystemError: permissions or I/O, diagnosed.
    """
    name = str(path)
    origin = ("the SPARQL query on standard input" if name == "-"
              else f"the SPARQL query {name!r}")
    # 4 bytes a character at most: a longer file cannot hold a query short enough
    try:
        data = read_input(path, "SPARQL query", 4 * MAX_QUERY_CHARS)
    except LimitError:
        raise LimitError(f"{origin} has more than {4 * MAX_QUERY_CHARS:,} bytes, so more than "
                         f"{MAX_QUERY_CHARS:,} characters, the most a query may have",
                         hint="shorten it (a VALUES list of thousands of terms is better "
                              "split into several queries)") from None
    return check_query(decode(data, "SPARQL query", name), origin)


def check_query(text: str, origin: str = "the SPARQL query") -> CheckedQuery:
    """Parse ``text`` and refuse what is not a query that only reads its graph.

    Raises:
        LimitError: longer than ``MAX_QUERY_CHARS``.
        BadInputError: it does not parse, is an update, or uses SERVICE, FROM or FROM NAMED
            (the message names what and why).
    """
    if len(text) > MAX_QUERY_CHARS:
        raise LimitError(f"{origin} has {len(text):,} characters; at most "
                         f"{MAX_QUERY_CHARS:,} are read")
    from rdflib.plugins.sparql.parser import parseQuery

    try:
        parsed = parseQuery(text)
    except RecursionError:
        raise LimitError(f"{origin} is nested too deeply to be parsed") from None
    except Exception as exc:  # pyparsing's ParseException, and rdflib's own errors
        raise BadInputError(_not_a_query(text, origin, exc)) from None
    body = parsed[1] if len(parsed) > 1 else None
    form = QUERY_FORMS.get(getattr(body, "name", ""), "")
    if not form:
        raise BadInputError(f"{origin} is not a SELECT, ASK, CONSTRUCT or DESCRIBE query")
    refused = sorted({_REFUSED[n] for n in _names(parsed) if n in _REFUSED})
    if refused:
        raise BadInputError(f"{origin} uses {'; and '.join(refused)}; a query here reads the "
                            "memory's history graph and nothing else",
                            hint="leave it out: the history graph is the query's only graph")
    return CheckedQuery(text=text, form=form, origin=origin)


def _not_a_query(text: str, origin: str, exc: Exception) -> str:
    from rdflib.plugins.sparql.parser import parseUpdate

    try:
        update = parseUpdate(text)
    except Exception:  # not an update either: say why it is no query
        return (f"{origin} does not parse (a SELECT, ASK, CONSTRUCT or DESCRIBE query is "
                f"expected): {_first_line(exc)}")
    operations = [getattr(r, "name", "an update") for r in update.get("request") or []]
    named = ", ".join(dict.fromkeys(_operation_word(o) for o in operations)) or "an update"
    return (f"{origin} is an update ({named}); a query that only reads is expected (updates "
            "are never run)")


def _operation_word(name: str) -> str:
    words = {"InsertData": "INSERT DATA", "DeleteData": "DELETE DATA", "DeleteWhere":
             "DELETE WHERE", "Modify": "DELETE/INSERT", "Load": "LOAD", "Clear": "CLEAR",
             "Drop": "DROP", "Create": "CREATE", "Add": "ADD", "Move": "MOVE", "Copy": "COPY"}
    return words.get(name, name)


def _first_line(exc: Exception) -> str:
    text = str(exc).strip().splitlines()
    return text[0][:300] if text else type(exc).__name__


def _names(node: Any) -> set[str]:
    """The names of every part of rdflib's parse tree (walked without recursion)."""
    from rdflib.plugins.sparql.parserutils import CompValue

    names: set[str] = set()
    stack = [node]
    while stack:
        item = stack.pop()
        if isinstance(item, CompValue):
            names.add(item.name)
            stack.extend(item.values())
        elif isinstance(item, (list, tuple)) or type(item).__name__ == "ParseResults":
            stack.extend(item)
    return names
