"""Options that every command reading or writing memory shares: ``--memory``, ``--ontology``,
``--store``, ``--update-url`` and ``--cell``."""

from __future__ import annotations

from collections.abc import Callable
from pathlib import Path
from typing import TYPE_CHECKING, Any, TypeVar

import click

from semmem.cli.conventions import verbosity_options

if TYPE_CHECKING:
    from semmem.app import MemoryOptions

F = TypeVar("F", bound=Callable[..., Any])


def memory_options(func: F) -> F:
    """Add ``--memory``, ``--ontology``, ``--store``, ``--update-url`` and ``--cell`` (and
    ``--quiet``/``--verbose``, which every command takes after its name too)."""
    options = [
        click.option("--memory", type=click.Path(dir_okay=False, path_type=Path),
                     envvar="SEMMEM_MEMORY",
                     help="The memory file (embedded store). Default: "
                          "$SEMMEM_HOME/memory.sqlite3, SEMMEM_HOME=~/.local/share/semmem."),
        click.option("--ontology", type=click.Path(dir_okay=False, path_type=Path),
                     envvar="SEMMEM_ONTOLOGY",
                     help="The ontology file of the memory's prior knowledge (RDF/XML; "
                          "Protégé opens it). Default: the memory file with suffix .owl."),
        click.option("--store", "store_url", metavar="URL", envvar="SEMMEM_STORE",
                     help="Query endpoint of a SPARQL 1.1 server shared by several cells."),
        click.option("--update-url", metavar="URL", envvar="SEMMEM_UPDATE_URL",
                     help="Update endpoint (default: the --store URL with /query -> /update)."),
        click.option("--cell", default="default", show_default=True, envvar="SEMMEM_CELL",
                     help="The cell whose scene graph is used."),
    ]
    for option in reversed(options):
        func = option(func)
    return verbosity_options(func)


def memory_options_from(kw: dict[str, Any]) -> MemoryOptions:
    """Take the memory options out of a command's keyword arguments."""
    from semmem.app import MemoryOptions

    return MemoryOptions(memory=kw.pop("memory"), ontology=kw.pop("ontology"),
                         store_url=kw.pop("store_url"), update_url=kw.pop("update_url"),
                         cell=kw.pop("cell"))


def server_option(func: F) -> F:
    """Add ``--server URL`` (``SEMMEM_SERVER``): the command is answered by a running ``semmem
    serve`` instead of opening the memory itself."""
    return click.option(
        "--server", "server_url", metavar="URL", envvar="SEMMEM_SERVER",
        help="Ask the semmem service at URL (semmem serve) instead of opening the memory; "
             "its token comes from SEMMEM_TOKEN.")(func)


def service_client(kw: dict[str, Any]) -> Any:
    """The client of ``--server`` (None: the command opens the memory itself), taking it out
    of the keyword arguments; refuses memory options beside it.

    Raises:
        BadInputError: ``--server`` with ``--memory``, ``--ontology``, ``--store`` or
            ``--cell`` given on the command line (the service has its memory).
    """
    url = kw.pop("server_url", None)
    if not url:
        return None
    ctx = click.get_current_context()
    given = [f"--{name.replace('_url', '').replace('_', '-')}"
             for name in ("memory", "ontology", "store_url", "update_url", "cell")
             if ctx.get_parameter_source(name) == click.core.ParameterSource.COMMANDLINE]
    if given:
        from semmem.errors import BadInputError

        raise BadInputError(f"--server and {', '.join(given)} exclude each other: the service "
                            "answers from the memory it holds",
                            hint="leave out --server (or unset SEMMEM_SERVER) to use that memory")
    from semmem.service.client import ServiceClient

    return ServiceClient(url)
