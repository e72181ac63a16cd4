"""``semmem serve``: keep the memory open and answer over HTTP/JSON (docs/service.md)."""

from __future__ import annotations

import signal
import sys
from pathlib import Path
from typing import Any

import click

from semmem.cli.conventions import epilog
from semmem.cli.errors import INTERRUPTED
from semmem.cli.options import memory_options, memory_options_from


@click.command(epilog=epilog(
    "semmem serve", "semmem serve --port 0 --url-file serve.url",
    "SEMMEM_TOKEN=$(python -c 'import secrets; print(secrets.token_urlsafe(24))') "
    "semmem serve --host 0.0.0.0",
    'semmem run --server http://127.0.0.1:8765 "pick the green nut" --no-sim'))
@click.option("--host", default="127.0.0.1", show_default=True,
              help="The address to listen on; another than loopback needs a token.")
@click.option("--port", type=click.IntRange(0, 65535), default=8765, show_default=True,
              help="The port (0: any free one; the URL is printed and written to --url-file).")
@click.option("--token", envvar="SEMMEM_TOKEN", metavar="TOKEN",
              help="Requests must carry 'Authorization: Bearer TOKEN' (required off "
                   "loopback; default: $SEMMEM_TOKEN).")
@click.option("--url-file", type=click.Path(dir_okay=False, path_type=Path),
              help="Write the service's URL to this file once it listens (removed at exit).")
@click.option("--poll", "poll_s", type=click.FloatRange(0.05, 60.0), default=1.0,
              show_default=True, help="Seconds between looks for changes that other "
                                      "processes make to the memory (for the event stream).")
@memory_options
def serve(host: str, port: int, token: str | None, url_file: Path | None, poll_s: float,
          **kw: Any) -> None:
    """Keep the memory open and answer run, parse, scene, history, export, forget and the
    questions of runs over HTTP/JSON, with an event stream of what changes (GET /events).
    Stops cleanly on SIGTERM or Ctrl-C."""
    from semmem.open_memory import OpenMemory
    from semmem.service.access import AccessPolicy
    from semmem.service.core import MemoryService
    from semmem.service.server import ServeOptions
    from semmem.service.server import serve as run_service

    AccessPolicy.for_binding(host, token)  # refused before the memory is opened
    options = memory_options_from(kw)
    if url_file is not None:  # a memory's file, a folder …: refused before it is opened too
        from semmem.outputs.writing import plan_output

        plan_output(url_file, "service's URL file", [options.files()])
    memory = OpenMemory(options)
    service = MemoryService(memory)

    def ready(url: str) -> None:
        where = memory.options.store_url or str(memory.options.memory_path)
        click.echo(f"semmem: serving {where} (cell {memory.options.cell}) on {url}", err=True)

    stopped_by = run_service(service, ServeOptions(host=host, port=port, token=token,
                                                   poll_s=poll_s, url_file=url_file),
                             ready=ready)
    click.echo("semmem: stopped; the memory is closed", err=True)
    if stopped_by == signal.SIGINT:
        sys.exit(INTERRUPTED)  # Ctrl-C, as every command
