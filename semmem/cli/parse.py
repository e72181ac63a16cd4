"""``semmem parse``: an instruction (or each line of standard input) into a frame."""

from __future__ import annotations

import json
import sys
from collections.abc import Iterable, Iterator
from typing import Any

import click

from semmem.cli.conventions import epilog
from semmem.cli.options import memory_options, memory_options_from, server_option, service_client


@click.command("parse", epilog=epilog('semmem parse --json "pick the green nut"',
                                      "semmem parse --json - < instructions.txt"))
@click.argument("instruction", required=False)
@click.option("--json", "as_json", is_flag=True, help="Print the frame as one JSON line.")
@memory_options
@server_option
def parse_cmd(instruction: str | None, as_json: bool, **kw: Any) -> None:
    """Parse INSTRUCTION into roles (or each line of standard input: no INSTRUCTION, or '-')."""
    from semmem.reports import frame_text

    texts: Iterable[str] = (_stdin_lines() if instruction is None or instruction == "-"
                            else [instruction])
    client = service_client(kw)
    if client is not None:
        from semmem.cli.remote import parse_on_service

        sys.exit(parse_on_service(client, list(texts), as_json))
    from semmem.app import read_lexicon
    from semmem.language.parser import parse

    lexicon = read_lexicon(memory_options_from(kw))
    for text in texts:
        data = parse(text, lexicon).to_json()
        click.echo(json.dumps(data) if as_json else frame_text(data))


def _stdin_lines() -> Iterator[str]:
    from semmem.inputs.reading import read_line

    while (line := read_line(sys.stdin, "standard input")) is not None:
        yield line
