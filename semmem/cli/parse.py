"""``semmem parse``: an instruction (or each line of standard input) into a frame."""

from __future__ import annotations

import json
import sys
from collections.abc import Iterable, Iterator
from typing import Any

import click

from semmem.cli.conventions import epilog
from semmem.cli.options import memory_options, memory_options_from


@click.command("parse", epilog=epilog('semmem parse --json "pick the green nut"',
                                      "semmem parse --json - < instructions.txt"))
@click.argument("instruction", required=False)
@click.option("--json", "as_json", is_flag=True, help="Print the frame as one JSON line.")
@memory_options
def parse_cmd(instruction: str | None, as_json: bool, **kw: Any) -> None:
    """Parse INSTRUCTION into roles (or each line of standard input: no INSTRUCTION, or '-')."""
    from semmem.app import open_store
    from semmem.language.parser import parse

    with open_store(memory_options_from(kw)) as store:
        lexicon = store.lexicon()
    texts: Iterable[str] = (_stdin_lines() if instruction is None or instruction == "-"
                            else [instruction])
    for text in texts:
        frame = parse(text, lexicon)
        data = frame.to_json()
        click.echo(json.dumps(data) if as_json else _describe_frame(data))


def _stdin_lines() -> Iterator[str]:
    from semmem.inputs.reading import read_line

    while (line := read_line(sys.stdin, "standard input")) is not None:
        yield line


def _describe_frame(data: dict[str, Any]) -> str:
    if not data["ok"]:
        return f"not understood: {data.get('error', 'no action recognised')}"
    return json.dumps(data, indent=2)
