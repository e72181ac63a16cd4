"""Dialogue channels and what answers mean."""

from __future__ import annotations

from pathlib import Path

import pytest

from semmem.dialogue.answers import interpret
from semmem.dialogue.channels import AcceptFirst, NoInput, Scripted, Terminal
from semmem.errors import BadInputError
from semmem.grounding.model import Proposal, Question

QUESTION = Question(kind="ambiguous", text="Which clip do you mean?",
                    proposals=(Proposal("clip_1", ("clip_1",), "red"),
                               Proposal("clip_2", ("clip_2",), "blue")))


@pytest.mark.parametrize(("raw", "chosen", "declined"), [
    ("yes", "clip_1", False), ("Y.", "clip_1", False), ("2", "clip_2", False),
    ("clip_2", "clip_2", False), ("CLIP_2!", "clip_2", False), ("no", None, True),
    ("none", None, True), ("7", None, False), ("the red one", None, False),
])
def test_interpret(raw: str, chosen: str | None, declined: bool) -> None:
    answer = interpret(QUESTION, raw)
    assert answer.declined is declined
    assert (answer.proposal.answer if answer.proposal else None) == chosen


def test_channels(tmp_path: Path) -> None:
    assert NoInput().ask(QUESTION) is None
    assert AcceptFirst().ask(QUESTION) == "clip_1"
    assert AcceptFirst().ask(Question(kind="unknown_noun", text="?")) is None
    path = tmp_path / "answers.txt"
    path.write_text("# comment\n\nclip_2\nyes\n")
    scripted = Scripted.from_file(path)
    assert [scripted.ask(QUESTION), scripted.ask(QUESTION), scripted.ask(QUESTION)] == [
        "clip_2", "yes", None]
    with pytest.raises(BadInputError, match="cannot read answers file"):
        Scripted.from_file(tmp_path / "missing.txt")


def test_terminal_shows_the_question_and_numbered_proposals() -> None:
    shown: list[str] = []
    terminal = Terminal(prompt=lambda _: " 2 ", echo=shown.append)
    assert terminal.ask(QUESTION) == "2"
    assert shown == ["Which clip do you mean?", "  1. clip_1 — red", "  2. clip_2 — blue"]

    def eof(_: str) -> str:
        raise EOFError

    assert Terminal(prompt=eof, echo=shown.append).ask(QUESTION) is None
