"""The SPARQL queries of semmem, one ``.rq`` file each, with ``??1``, ``??2`` … parameters.

Parameters are bound by the store (owlready2 binds them natively; the remote store writes
each value as an escaped RDF term), never formatted in from user text.
"""

from __future__ import annotations

from functools import cache
from importlib.resources import files
from typing import Any


@cache
def load_query(name: str) -> str:
    """Return the text of ``queries/<name>.rq``.

    Raises:
        FileNotFoundError: there is no such query file.
    """
    return files(__package__).joinpath(f"{name}.rq").read_text(encoding="utf-8")


@cache
def prepared_query(name: str) -> Any:
    """``load_query(name)`` parsed for rdflib's own engine (``rdflib.Graph.query``), once per
    process: pyparsing takes some 40 ms to parse one of these, on every call of a text."""
    from rdflib.plugins.sparql import prepareQuery

    return prepareQuery(load_query(name))
