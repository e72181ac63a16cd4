"""Where answers come from. A channel only transports text; what an answer means is decided
by ``answers.py`` and the learner, never here."""

from __future__ import annotations

from collections.abc import Callable, Iterable
from pathlib import Path
from typing import Protocol, TextIO

from semmem.grounding.evidence import STRONG_EVIDENCE
from semmem.grounding.model import MISSING_ACTION, UNKNOWN_OBJECT, Question
from semmem.inputs.limits import MAX_ANSWERS_BYTES, MAX_LINE_CHARS
from semmem.inputs.reading import read_input, read_line
from semmem.inputs.text import check_text, decode

PERMANENT_KINDS = frozenset({UNKNOWN_OBJECT, MISSING_ACTION})
"""Questions whose answer is learned: a type for an object, an action linked."""


class Dialogue(Protocol):
    """Asks the operator a question; returns the answer text, or None when none can be had.
    """

    def ask(self, question: Question) -> str | None: ...


class NoInput:
    """``--no-input``: asks nothing; every run that needs an answer stops."""

    def ask(self, question: Question) -> str | None:
        return None


class AcceptFirst:
    """``--yes``: accepts the first proposal of every question (none: no answer) — except a
    proposal that would change memory for good (a type for an unknown object, an object
    re-typed, an action linked) whose evidence is below ``threshold``: that question stays
    unanswered (``withheld`` says why), and the run stops with ``needs_answer``."""

    def __init__(self, threshold: float = STRONG_EVIDENCE) -> None:
        self.threshold = threshold

    def ask(self, question: Question) -> str | None:
        if not question.proposals or self.withheld(question) is not None:
            return None
        return question.proposals[0].answer

    def withheld(self, question: Question) -> str | None:
        """Why the first proposal is not accepted, or None."""
        if not question.proposals:
            return None
        first = question.proposals[0]
        permanent = first.evidence is not None or question.kind in PERMANENT_KINDS
        strength = first.evidence if first.evidence is not None else 0.0
        if permanent and strength < self.threshold:
            return (f"--yes accepts a proposal that changes memory for good only with "
                    f"evidence {self.threshold:.2f} or more; the best, {first.answer}, has "
                    f"{strength:.2f} ({first.reason}): answer it yourself")
        return None


class Scripted:
    """``--answers FILE``: the answers in order, one per line (blank lines and ``#`` comments
    are skipped). When they run out, questions stay unanswered."""

    def __init__(self, answers: Iterable[str]) -> None:
        self.answers = [a.strip() for a in answers
                        if a.strip() and not a.lstrip().startswith("#")]
        self.asked: list[Question] = []

    @classmethod
    def from_file(cls, path: str | Path) -> Scripted:
        """The answers of a file (``semmem.inputs``: size bounded, UTF-8 or a BOM's encoding,
        every line checked for characters that cannot be text).

        Raises:
            BadInputError: the file cannot be read, is too large, is not text, or a line
                holds a control character.
        """
        text = decode(read_input(path, "answers file", MAX_ANSWERS_BYTES), "answers file",
                      str(path))
        lines = text.splitlines()
        for number, line in enumerate(lines, 1):
            check_text(line.strip(), f"answers file {str(path)!r}, line {number}",
                       limit=MAX_LINE_CHARS)
        return cls(lines)

    def ask(self, question: Question) -> str | None:
        self.asked.append(question)
        return self.answers.pop(0) if self.answers else None


class Lines:
    """Answers read from a stream one line at a time, as they are needed (piped standard
    input: ``echo "sprocket is a part" | semmem run …``, and ``semmem shell``, whose next
    line after a question is its answer). Blank lines and ``#`` comments are skipped; at the
    end of the stream, questions stay unanswered.

    Args:
        stream: where the lines come from.
        echo: shows each question and the answer read (on standard error), or None.
    """

    def __init__(self, stream: TextIO, echo: Callable[[str], None] | None = None) -> None:
        self.stream = stream
        self.echo = echo
        self.asked: list[Question] = []

    def next_line(self) -> str | None:
        """The next line that is not blank or a comment, stripped; None at the end.

        Raises:
            BadInputError: the stream is not UTF-8 text, a line is too long or holds a
                control character.
        """
        while True:
            line = read_line(self.stream, "standard input")
            if line is None:
                return None
            text = line.strip()
            if text and not text.startswith("#"):
                return check_text(text, "a line of standard input", limit=MAX_LINE_CHARS)

    def ask(self, question: Question) -> str | None:
        self.asked.append(question)
        answer = self.next_line()
        if self.echo is not None:
            self.echo(f"{question.text} -> {answer if answer is not None else '(no answer)'}")
        return answer


class Terminal:
    """Asks on the terminal: the question, the numbered proposals, and a prompt (an answer
    that cannot be used is asked again by the session, with the reason)."""

    def __init__(self, prompt: Callable[[str], str], echo: Callable[[str], None]) -> None:
        self.prompt = prompt
        self.echo = echo

    def ask(self, question: Question) -> str | None:
        self.echo(question.text)
        for i, p in enumerate(question.proposals, 1):
            self.echo(f"  {i}. {p.answer}" + (f" — {p.reason}" if p.reason else ""))
        try:
            answer = self.prompt("answer (number, name, yes/no)")
        except (EOFError, KeyboardInterrupt):
            return None
        return answer.strip() or None
