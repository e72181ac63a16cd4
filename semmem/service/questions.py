"""Questions that a run of the service waits on, answered by any client.

A run started with ``"ask": true`` asks its questions here: each is published as a
``question`` event and listed by ``GET /questions`` until a client answers it
(``POST /questions/{id}``, the answer's text as ``--answers`` takes it), the run gives up
after ``timeout`` seconds (it ends ``needs_answer``, as with ``--no-input``), or the service
stops. While a run waits, the memory serves other requests: the run takes it again to go on,
and grounds its instruction afresh on the memory as it is then.
"""

from __future__ import annotations

import threading
import uuid
from collections.abc import Callable
from contextlib import AbstractContextManager
from dataclasses import dataclass, field
from typing import Any

from semmem.errors import BadInputError
from semmem.grounding.model import Question
from semmem.inputs.limits import MAX_LINE_CHARS
from semmem.inputs.text import check_text
from semmem.service.events import EventBus

DEFAULT_TIMEOUT_S = 300.0


@dataclass
class OpenQuestion:
    id: str
    run: str
    question: Question
    answered: threading.Event = field(default_factory=threading.Event)
    answer: str | None = None

    def to_json(self) -> dict[str, Any]:
        q = self.question
        return {"id": self.id, "run": self.run, "kind": q.kind, "question": q.text,
                "proposals": [p.to_json() for p in q.proposals]}


class OpenQuestions:
    """The questions runs wait on now."""

    def __init__(self, events: EventBus) -> None:
        self.events = events
        self._open: dict[str, OpenQuestion] = {}
        self._lock = threading.Lock()
        self._stopping = threading.Event()

    def wait(self, run: str, question: Question, timeout: float,
             released: AbstractContextManager[Any]) -> str | None:
        """Publish ``question`` and wait for its answer (None: none came in ``timeout``
        seconds, or the service stops); ``released`` is entered while waiting (it lets the
        memory go)."""
        item = OpenQuestion(uuid.uuid4().hex[:12], run, question)
        with self._lock:
            self._open[item.id] = item
        self.events.publish("question", item.to_json())
        try:
            with released:
                deadline_hit = not _wait(item.answered, timeout, self._stopping)
        finally:
            with self._lock:
                self._open.pop(item.id, None)
        self.events.publish("answered", {"id": item.id, "run": run, "answer": item.answer,
                                         "timed_out": deadline_hit})
        return item.answer

    def answer(self, question_id: str, text: str) -> OpenQuestion:
        """Answer an open question.

        Raises:
            BadInputError: no open question has that id (answered already, given up, or
                never asked), or the answer is not one line of text.
        """
        check_text(text.strip(), "the answer", limit=MAX_LINE_CHARS)
        if not text.strip():
            raise BadInputError("the answer is empty; expected a proposal's name, its number, "
                                "yes, no, or a type ('sprocket is a part')")
        with self._lock:
            item = self._open.get(question_id)
            if item is None or item.answered.is_set():
                raise BadInputError(f"no open question has the id {question_id!r}",
                                    hint="GET /questions lists the open questions")
            item.answer = text.strip()
            item.answered.set()
        return item

    def pending(self, run: str | None = None) -> list[dict[str, Any]]:
        with self._lock:
            return [q.to_json() for q in self._open.values()
                    if (run is None or q.run == run) and not q.answered.is_set()]

    def stop(self) -> None:
        """Give up every wait (the service stops)."""
        self._stopping.set()


def _wait(answered: threading.Event, timeout: float, stopping: threading.Event) -> bool:
    """Wait for ``answered`` up to ``timeout`` seconds, or until ``stopping``."""
    waited = 0.0
    while waited < timeout and not stopping.is_set():
        step = min(0.25, timeout - waited)
        if answered.wait(step):
            return True
        waited += step
    return answered.is_set()


class AskClients:
    """A dialogue channel whose questions wait in ``OpenQuestions`` for a client's answer."""

    def __init__(self, questions: OpenQuestions, run: str, timeout: float,
                 released: Callable[[], AbstractContextManager[Any]]) -> None:
        self.questions = questions
        self.run = run
        self.timeout = timeout
        self.released = released
        self.gave_up = False

    def ask(self, question: Question) -> str | None:
        answer = self.questions.wait(self.run, question, self.timeout, self.released())
        if answer is None:
            self.gave_up = True
        return answer

    def withheld(self, question: Question) -> str | None:
        if self.gave_up:
            return (f"no client answered within {self.timeout:g} s; nothing was changed "
                    "for this question")
        return None
