"""The memory service: one open memory, shared by every client of ``semmem serve``.

``MemoryService`` runs what the commands run (run, parse, scene, history, export, forget) on
one ``OpenMemory``, one request at a time (a lock; a run that waits for an answer lets the
memory go meanwhile), and answers with what the commands print (``semmem.reports``): the JSON
of ``--json``, or the text. Every change to the scene graph — by a request, or by another
process on the same memory, seen by a poll — is published on the event stream, as are the
questions runs wait on, the runs' results and what was learned.

Nothing here knows HTTP (``semmem.service.http`` maps requests to these methods); errors are
``SemmemError`` as everywhere in semmem.
"""

from __future__ import annotations

import contextlib
import logging
import threading
import uuid
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from typing import Any

from semmem.dialogue.channels import AcceptFirst, Dialogue, NoInput, Scripted
from semmem.errors import BadInputError, SemmemError
from semmem.open_memory import CellSettings, OpenMemory
from semmem.service.events import EventBus
from semmem.service.figures import FigureMaker
from semmem.service.questions import DEFAULT_TIMEOUT_S, AskClients, OpenQuestions

log = logging.getLogger("semmem")
MAX_INSTRUCTIONS = 100  # in one run request
MAX_SCENE_EVENT_OBJECTS = 2000  # a larger scene's event carries its revision only


@dataclass
class RunRequest:
    """What ``semmem run`` is told, as a request (docs/service.md)."""

    instructions: list[str]
    scene: str | None = None  # a scene file's text (YAML or JSON)
    scene_origin: str = "<request>"  # its name, for messages and its syntax (.json, .yaml)
    simulate: bool = False
    yes: bool = False
    no_input: bool = False
    answers: list[str] | None = None
    ask: bool = False  # questions wait for a client's answer (GET/POST /questions)
    answer_timeout: float = DEFAULT_TIMEOUT_S
    seed: int = 0
    ground_truth: bool = False
    run_id: str | None = None  # the client's name for the run, to find its questions
    explain: bool = False  # for the text answer


@dataclass
class RunAnswer:
    """A run's results: each as JSON (the object ``--json`` prints, encoded), and all as
    text."""

    run_id: str
    results: list[str]
    text: str
    exit_code: int
    status: list[str] = field(default_factory=list)


class MemoryService:
    """One memory, served.

    Args:
        memory: the open memory (closed by ``close``).
        events: the event stream (default: a new one).
    """

    def __init__(self, memory: OpenMemory, events: EventBus | None = None) -> None:
        self.memory = memory
        self.events = events or EventBus()
        self.questions = OpenQuestions(self.events)
        self._lock = threading.Lock()
        self._closed = False
        self._scene_seen: object = self._scene_key()  # only changes are published
        self.figures = FigureMaker(self.using)  # GET /figure, kept while nothing changes

    def _scene_key(self) -> object:
        store = self.memory.store
        return (store.scene().version, store.prior_version())

    # ------------------------------------------------------------------ the memory, one at a time
    @contextlib.contextmanager
    def using(self) -> Iterator[OpenMemory]:
        """The memory, for one request (others wait); external changes taken first."""
        with self._lock:
            if self._closed:
                raise BadInputError("the service is stopping", hint="run it again later")
            self.memory.refresh()
            try:
                yield self.memory
            finally:
                self._publish_quietly()

    @contextlib.contextmanager
    def _released(self) -> Iterator[None]:
        """Inside ``using``: let the memory go (while a question waits), take it again."""
        self._publish_quietly()
        self._lock.release()
        try:
            yield
        finally:
            self._lock.acquire()
            self.memory.refresh()

    # ------------------------------------------------------------------ requests
    def health(self) -> dict[str, Any]:
        from semmem import __version__

        options = self.memory.options
        where = options.store_url or str(options.memory_path)
        return {"status": "ok", "version": __version__, "memory": where, "cell": options.cell,
                "listeners": self.events.listeners, "questions": len(self.questions.pending())}

    def parse(self, instructions: Sequence[str]) -> list[dict[str, Any]]:
        """The frames, as ``semmem parse --json`` prints them."""
        from semmem.language.parser import parse

        with self.using() as memory:
            lexicon = memory.store.lexicon()
            return [parse(text, lexicon).to_json() for text in instructions]

    def run(self, request: RunRequest) -> RunAnswer:
        """Run instructions, as ``semmem run`` (``--no-sim`` unless ``simulate``)."""
        from semmem import reports
        from semmem.memory.scenefile import parse_scene_text, scene_format

        if not request.instructions:
            raise BadInputError("expected at least one instruction")
        if len(request.instructions) > MAX_INSTRUCTIONS:
            raise BadInputError(f"a run takes at most {MAX_INSTRUCTIONS} instructions; got "
                                f"{len(request.instructions)}")
        spec = (parse_scene_text(request.scene, origin=request.scene_origin,
                                 fmt=scene_format(request.scene_origin))
                if request.scene is not None else None)
        run_id = request.run_id or uuid.uuid4().hex[:12]
        dialogue = self._dialogue(request, run_id)
        with self.using() as memory:
            results = memory.run(request.instructions, scene=spec, simulate=request.simulate,
                                 dialogue=dialogue,
                                 cell=CellSettings(seed=request.seed,
                                                   ground_truth=request.ground_truth))
        answer = RunAnswer(
            run_id=run_id, results=[reports.run_json_text(r) for r in results],
            text="\n".join(reports.run_text(r, request.explain) for r in results),
            exit_code=max((r.exit_code for r in results), default=0),
            status=[r.status for r in results])
        for result in results:
            if self.events.listeners:
                self.events.publish("run", {"run": run_id, **reports.run_json(result)})
            if result.learned:
                self.events.publish("learned", {"run": run_id, "facts": list(result.learned)})
        return answer

    def _dialogue(self, request: RunRequest, run_id: str) -> Dialogue:
        chosen = [name for name, on in (("yes", request.yes), ("no_input", request.no_input),
                                        ("answers", request.answers is not None),
                                        ("ask", request.ask)) if on]
        if len(chosen) > 1:
            raise BadInputError(f"{' and '.join(chosen)} exclude each other; give at most one")
        if request.yes:
            return AcceptFirst()
        if request.answers is not None:
            return Scripted(request.answers)
        if request.ask:
            if not 0 < request.answer_timeout <= 3600:
                raise BadInputError("answer_timeout is 0 to 3600 seconds; got "
                                    f"{request.answer_timeout}")
            return AskClients(self.questions, run_id, request.answer_timeout, self._released)
        return NoInput()

    def answer(self, question_id: str, text: str) -> dict[str, Any]:
        item = self.questions.answer(question_id, text)
        return {"id": item.id, "run": item.run, "answer": item.answer}

    def scene(self) -> tuple[list[dict[str, Any]], str]:
        """The scene graph: ``scene show --json``, and its text."""
        from semmem import reports

        with self.using() as memory:
            return reports.scene_json(memory.store), reports.scene_text(memory.store)

    def load_scene(self, text: str, origin: str = "<request>") -> dict[str, Any]:
        """Validate a scene file's text and merge it, as ``semmem scene load --json``."""
        from semmem import reports
        from semmem.memory.scenefile import parse_scene_text, scene_format

        spec = parse_scene_text(text, origin=origin, fmt=scene_format(origin))
        with self.using() as memory:
            change = memory.load_scene(spec)
            return reports.scene_load_json(spec.origin, change,
                                           len(memory.store.scene_snapshot()))

    def clear_scene(self) -> dict[str, Any]:
        with self.using() as memory:
            memory.clear_scene()
            return {"objects": len(memory.store.scene_snapshot())}

    def history(self, *, kind: str | None = None, cell: str | None = None,
                last: int | None = None, learned: bool = False) -> tuple[dict[str, Any], str]:
        """``semmem history --json`` (``--kind``, ``--from-cell``, ``--last``, ``--learned``),
        and its text."""
        from semmem import reports

        if kind is not None and kind not in ("instruction", "learning", "forgetting"):
            raise BadInputError(f"unknown kind {kind!r}; expected instruction, learning or "
                                "forgetting")
        if last is not None and last < 1:
            raise BadInputError(f"last is at least 1; got {last}")
        with self.using() as memory:
            found = reports.history_episodes(memory.store, kind="learning" if learned else kind,
                                             cell=cell, last=last, active_only=learned)
            return (reports.history_json(memory.store, found),
                    reports.history_text(memory.store, found, filtered=bool(kind or cell)))

    def export(self, graph: str, fmt: str) -> bytes:
        from semmem.export import export_text

        with self.using() as memory:
            return export_text(memory.store, graph=graph, fmt=fmt)

    def forget(self, term: str, *, cascade: bool = False, dry_run: bool = False
               ) -> dict[str, Any]:
        """``semmem forget --json``."""
        from semmem import reports
        from semmem.learning.forgetting import forget, plan_forgetting

        with self.using() as memory:
            store = memory.store
            plan = (plan_forgetting(store, term, cascade=cascade) if dry_run
                    else forget(store, memory.validator, term, cascade=cascade,
                                skill_names=memory.registry.names()))
        data = reports.forget_json(term, dry_run, plan)
        if not dry_run:
            self.events.publish("learned", {"forgotten": data["forgotten"]})
        return data

    # ------------------------------------------------------------------ events
    def poll(self) -> None:
        """Publish a change of the scene graph made by another process (called
        periodically); a busy memory is left for the next poll."""
        if self._closed or not self._lock.acquire(timeout=0.05):
            return
        try:
            self.memory.refresh()
            self._publish_scene_if_changed()
        except SemmemError as exc:  # the memory cannot be read now: the next poll tries
            log.debug("poll: %s", exc)
        finally:
            self._lock.release()

    def _publish_quietly(self) -> None:
        """``_publish_scene_if_changed``, whose failure (a memory that cannot be read now)
        never hides the request's own outcome: the next request or poll tries again."""
        try:
            self._publish_scene_if_changed()
        except SemmemError as exc:
            log.debug("the scene could not be published: %s", exc)

    def _publish_scene_if_changed(self) -> None:
        from semmem import reports

        store = self.memory.store
        snapshot = store.scene()
        key = self._scene_key()
        if key == self._scene_seen:
            return
        self._scene_seen = key
        objects = reports.scene_json(store)
        data: dict[str, Any] = {"revision": str(snapshot.version), "count": len(objects),
                                "robots": dict(snapshot.robots)}
        if len(objects) <= MAX_SCENE_EVENT_OBJECTS:
            data["objects"] = objects
        self.events.publish("scene", data)

    # ------------------------------------------------------------------ lifetime
    def close(self) -> None:
        """Stop: open questions are given up, listeners told, the memory closed (after the
        request that holds it)."""
        self.questions.stop()
        self.events.close()
        with self._lock:
            if self._closed:
                return
            self._closed = True
            self.memory.close()
