"""The commands answered by a running service (``--server URL``): what each sends, and
printing what the service answers — the same output and exit status as the command run on
the memory itself (the service renders it with the same functions, ``semmem.reports``).
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

import click

from semmem.errors import BadInputError
from semmem.figures.options import FigureOptions
from semmem.service.client import Answer, ServiceClient


def _echo(answer: Answer) -> int:
    text = answer.text
    click.echo(text, nl=not text.endswith("\n"))
    return answer.exit_code


def run_on_service(client: ServiceClient, instructions: tuple[str, ...], *, scene: str | None,
                   simulate: bool, yes: bool, no_input: bool, answers: Path | str | None,
                   as_json: bool, explain: bool, seed: int, gui: bool, snapshot: Path | None,
                   ground_truth: bool) -> int:
    """``semmem run --server URL``; returns the exit status."""
    if gui or snapshot is not None:
        raise BadInputError("--gui and --snapshot show the simulated cell of this machine; a "
                            "service runs its own", hint="leave them out with --server")
    body: dict[str, Any] = {"instructions": list(instructions), "simulate": simulate,
                            "yes": yes, "no_input": no_input, "seed": seed,
                            "ground_truth": ground_truth, "explain": explain}
    if scene is not None:
        body["scene"], body["scene_origin"] = _scene_text(scene), _scene_name(scene)
    if answers is not None:
        body["answers"] = _answers(answers)
    ask = None
    if not (yes or no_input or answers is not None or as_json) and sys.stdin.isatty():
        ask = _ask_on_terminal
    answer = client.run(body, text=not as_json, ask=ask)
    if as_json:
        for result in answer.json():
            click.echo(json.dumps(result))
        return answer.exit_code
    return _echo(answer)


def _ask_on_terminal(question: dict[str, Any]) -> str | None:
    click.echo(question["question"])
    for number, p in enumerate(question["proposals"], 1):
        click.echo(f"  {number}. {p['answer']}: {p['reason']}")
    try:
        text = str(click.prompt("answer", default="", show_default=False))
    except (EOFError, click.Abort):
        return None
    return text.strip() or None


def _scene_name(scene: str) -> str:
    return "<stdin>" if scene == "-" else scene


def _scene_text(scene: str) -> str:
    """A scene file's text, read as ``semmem scene load`` reads it (the service parses it)."""
    from semmem.errors import SceneFileError
    from semmem.inputs.limits import MAX_SCENE_BYTES
    from semmem.inputs.reading import read_input
    from semmem.inputs.text import decode

    try:
        return decode(read_input(scene, "scene file", MAX_SCENE_BYTES), "scene file",
                      _scene_name(scene))
    except BadInputError as exc:
        if isinstance(exc, SceneFileError):
            raise
        raise SceneFileError(exc.message, hint=exc.hint) from None


def _answers(answers: Path | str) -> list[str]:
    from semmem.dialogue.channels import Scripted

    if str(answers) == "-":
        from semmem.inputs.reading import read_line

        lines = []
        while (line := read_line(sys.stdin, "standard input")) is not None:
            lines.append(line)
        return Scripted(lines).answers
    return Scripted.from_file(answers).answers


def parse_on_service(client: ServiceClient, texts: list[str], as_json: bool) -> int:
    answer = client.request("POST", "/parse", {"instructions": texts}, text=not as_json)
    if as_json:
        for frame in answer.json():
            click.echo(json.dumps(frame))
        return answer.exit_code
    return _echo(answer)


def scene_load_on_service(client: ServiceClient, file: str, as_json: bool) -> int:
    text = _scene_text(file)
    kind = "application/json" if text.lstrip().startswith(("{", "[")) else "application/yaml"
    answer = client.request("PUT", "/scene", raw=text.encode("utf-8"), content_type=kind,
                            text=not as_json, query={"origin": _scene_name(file)})
    return _echo(answer)


def scene_show_on_service(client: ServiceClient, as_json: bool) -> int:
    return _echo(client.request("GET", "/scene", text=not as_json))


def scene_clear_on_service(client: ServiceClient, as_json: bool) -> int:
    return _echo(client.request("DELETE", "/scene", text=not as_json))


def history_on_service(client: ServiceClient, as_json: bool, *, kind: str | None,
                       cell: str | None, last: int | None, learned: bool) -> int:
    answer = client.request("GET", "/history", text=not as_json, query={
        "kind": kind, "cell": cell, "last": last, "learned": learned or None})
    return _echo(answer)


def export_on_service(client: ServiceClient, graph: str, fmt: str) -> bytes:
    return client.request("GET", "/export", query={"graph": graph, "format": fmt}).body


def forget_on_service(client: ServiceClient, term: str, *, cascade: bool, dry_run: bool,
                      as_json: bool) -> int:
    answer = client.request("POST", "/forget", {"term": term, "cascade": cascade,
                                                "dry_run": dry_run}, text=not as_json)
    return _echo(answer)


def figure_on_service(client: ServiceClient, options: FigureOptions, fmt: str) -> bytes:
    """The picture ``semmem show`` draws, drawn by the service (``GET /figure``)."""
    return client.request("GET", "/figure", query={**options.query(), "format": fmt}).body
