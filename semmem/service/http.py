"""The service's HTTP application (FastAPI): the routes, their bodies, the OpenAPI
description (``GET /openapi.json``).

Every answer is what the command prints (``semmem.reports``): the JSON of ``--json`` by
default, the command's text with ``Accept: text/plain``; the exit status the command would
end with is the header ``X-Semmem-Exit-Code``. An error is the JSON object ``--json``
commands print for one (``{"status": "error", "error": CLASS, …}``), with HTTP status 400
for bad input (exit status 2) and 409 for anything else a command reports. docs/service.md
lists the routes.
"""

from __future__ import annotations

import asyncio
import json
import logging
from collections.abc import AsyncIterator
from typing import Any, Literal

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import Response, StreamingResponse
from pydantic import BaseModel, ConfigDict, Field
from starlette.concurrency import run_in_threadpool
from starlette.types import ASGIApp, Receive, Scope, Send

from semmem import __version__
from semmem.errors import SemmemError, error_json
from semmem.service.access import AccessPolicy
from semmem.service.core import MAX_INSTRUCTIONS, MemoryService, RunRequest
from semmem.service.questions import DEFAULT_TIMEOUT_S
from semmem.service.static import page_file

log = logging.getLogger("semmem")
EXIT_HEADER = "X-Semmem-Exit-Code"
HEARTBEAT_S = 15.0
MAX_BODY_BYTES = 16 * 1024 * 1024  # a scene file's limit, and room for its JSON quoting
JSON = "application/json"


# ---------------------------------------------------------------------- bodies
class _Body(BaseModel):
    model_config = ConfigDict(extra="forbid")


class RunBody(_Body):
    """``semmem run``: one instruction or several, and how questions are answered."""

    instruction: str | None = Field(None, description="One instruction (the answer is one "
                                    "result object), or give `instructions`.")
    instructions: list[str] | None = Field(None, max_length=MAX_INSTRUCTIONS,
                                           description="Several, in order (the answer is a "
                                           "list, one result each, as `--json` prints).")
    scene: str | None = Field(None, description="A scene file's text (YAML or JSON) to "
                              "load first, as --scene.")
    scene_origin: str = Field("<request>", max_length=1000,
                              description="The scene file's name, for messages (and its "
                              "syntax: .json, .yaml).")
    simulate: bool = Field(False, description="Run the skills in the simulated cell "
                           "(default: plan only, as --no-sim).")
    yes: bool = False
    no_input: bool = False
    answers: list[str] | None = Field(None, description="Answers in order, as --answers.")
    ask: bool = Field(False, description="Questions wait for a client's answer "
                      "(GET /questions, POST /questions/{id}, the `question` event).")
    answer_timeout: float = Field(DEFAULT_TIMEOUT_S, gt=0, le=3600)
    run_id: str | None = Field(None, max_length=64, pattern=r"^[A-Za-z0-9_-]+$",
                               description="The client's name for the run (its questions "
                               "carry it).")
    seed: int = 0
    ground_truth: bool = False
    explain: bool = Field(False, description="With Accept: text/plain, say why.")


class ParseBody(_Body):
    instruction: str | None = None
    instructions: list[str] | None = Field(None, max_length=10000)


class AnswerBody(_Body):
    answer: str = Field(..., max_length=2000)


class ForgetBody(_Body):
    term: str = Field(..., max_length=200)
    cascade: bool = False
    dry_run: bool = False


# ---------------------------------------------------------------------- the application
def create_app(service: MemoryService, policy: AccessPolicy) -> FastAPI:
    """The HTTP application of ``service``."""
    app = FastAPI(
        title="semmem", version=__version__, docs_url=None, redoc_url=None,
        description="A semantic memory for industrial robots, served: the answers are what "
                    "the `semmem` commands print (docs/interfaces.md, docs/service.md).")
    app.add_middleware(AccessMiddleware, policy=policy)

    @app.exception_handler(SemmemError)
    async def semmem_error(request: Request, exc: SemmemError) -> Response:
        return _error(exc, exc.exit_code)

    @app.exception_handler(RequestValidationError)
    async def bad_body(request: Request, exc: RequestValidationError) -> Response:
        problems = [f"{'.'.join(str(p) for p in e.get('loc', ()))}: {e.get('msg')}"
                    for e in exc.errors()]
        body = {"status": "error", "error": "BadRequest", "exit_code": 2,
                "message": "the request body is not what this route takes: "
                           + "; ".join(problems)[:2000],
                "hint": "GET /openapi.json describes every route", "problems": problems}
        return _json(body, 400, exit_code=2)

    @app.exception_handler(Exception)
    async def internal(request: Request, exc: Exception) -> Response:
        log.error("internal error in %s %s", request.method, request.url.path, exc_info=exc)
        body = {"status": "error", "error": "InternalError", "exit_code": 70,
                "message": f"internal error (a bug in semmem): {type(exc).__name__}",
                "hint": "the service's log has the traceback"}
        return _json(body, 500, exit_code=70)

    @app.get("/health", summary="The service and its memory")
    def health() -> Response:
        return _json(service.health())

    @app.post("/parse", summary="semmem parse --json")
    def parse(body: ParseBody, request: Request) -> Response:
        texts, single = _one_or_many(body.instruction, body.instructions)
        frames = service.parse(texts)
        if _wants_text(request):
            from semmem.reports import frame_text

            return _text("\n".join(frame_text(f) for f in frames))
        return _json(frames[0] if single else frames)

    @app.post("/run", summary="semmem run --json (--no-sim unless simulate)")
    def run(body: RunBody, request: Request) -> Response:
        texts, single = _one_or_many(body.instruction, body.instructions)
        answer = service.run(RunRequest(
            instructions=texts, scene=body.scene, scene_origin=body.scene_origin,
            simulate=body.simulate, yes=body.yes,
            no_input=body.no_input, answers=body.answers, ask=body.ask,
            answer_timeout=body.answer_timeout, seed=body.seed,
            ground_truth=body.ground_truth, run_id=body.run_id, explain=body.explain))
        status = 400 if answer.exit_code == 2 else 200  # bad input: the result says why
        if _wants_text(request):
            return _text(answer.text, exit_code=answer.exit_code, status=status)
        encoded = answer.results[0] if single else "[" + ", ".join(answer.results) + "]"
        return Response(encoded.encode("utf-8"), status_code=status, media_type=JSON,
                        headers={EXIT_HEADER: str(answer.exit_code)})

    @app.get("/questions", summary="The questions runs wait on")
    def questions(run: str | None = None) -> Response:
        return _json(service.questions.pending(run))

    @app.post("/questions/{question_id}", summary="Answer a question")
    def answer(question_id: str, body: AnswerBody) -> Response:
        return _json(service.answer(question_id, body.answer))

    @app.get("/scene", summary="semmem scene show --json")
    def scene(request: Request) -> Response:
        objects, text = service.scene()
        return _text(text) if _wants_text(request) else _json(objects)

    @app.put("/scene", summary="semmem scene load --json (the body: a scene file)")
    async def load_scene(request: Request, origin: str = "<request>") -> Response:
        text = await _scene_text(request)
        data = await run_in_threadpool(service.load_scene, text, origin[:1000])
        if _wants_text(request):
            from semmem.reports import scene_load_text

            return _text(scene_load_text(data))
        return _json(data)

    @app.delete("/scene", summary="semmem scene clear")
    def clear_scene(request: Request) -> Response:
        data = service.clear_scene()
        return _text("the scene graph is empty") if _wants_text(request) else _json(data)

    @app.get("/history", summary="semmem history --json")
    def history(request: Request, kind: Literal["instruction", "learning", "forgetting"]
                | None = None, cell: str | None = None, last: int | None = None,
                learned: bool = False) -> Response:
        data, text = service.history(kind=kind, cell=cell, last=last, learned=learned)
        return _text(text) if _wants_text(request) else _json(data)

    @app.get("/export", summary="semmem export")
    def export(graph: Literal["prior", "scene", "all", "history"] = "all",
               format: Literal["turtle", "xml", "json-ld", "nt"] = "turtle") -> Response:
        types = {"turtle": "text/turtle", "xml": "application/rdf+xml",
                 "json-ld": "application/ld+json", "nt": "application/n-triples"}
        return Response(service.export(graph, format), media_type=types[format],
                        headers={EXIT_HEADER: "0"})

    @app.post("/forget", summary="semmem forget --json")
    def forget(body: ForgetBody, request: Request) -> Response:
        data = service.forget(body.term, cascade=body.cascade, dry_run=body.dry_run)
        if _wants_text(request):
            from semmem.reports import forget_text

            return _text(forget_text(data))
        return _json(data)

    @app.get("/figure", summary="semmem show: the knowledge graph as JSON (the page's), SVG, "
                                "PNG or PDF")
    def figure(view: Literal["prior", "scene", "all"] = "all", type: str | None = None,
               depth: int | None = None, episode: str | None = None, limit: int = 40,
               values: str = "color,size,pose", actions: bool = True,
               format: Literal["json", "svg", "png", "pdf"] = "json") -> Response:
        from semmem.figures.options import FigureOptions

        options = FigureOptions.parse(view=view, focus=type, depth=depth, episode=episode,
                                      limit=limit, values=values[:200], actions=actions)
        data, media = service.figures.draw(options, format)
        return Response(data, media_type=media, headers={EXIT_HEADER: "0"})

    @app.get("/", summary="The operator's page")
    def page() -> Response:
        return page_file("index.html")

    @app.get("/page/{name:path}", summary="The operator's page's files (shipped in the package)")
    def page_asset(name: str) -> Response:
        return page_file(name)

    @app.get("/events", summary="Server-sent events: scene, question, answered, run, learned")
    async def events(request: Request) -> StreamingResponse:
        return StreamingResponse(_event_stream(service, request), media_type="text/event-stream",
                                 headers={"Cache-Control": "no-store"})

    return app


# ---------------------------------------------------------------------- pieces
class AccessMiddleware:
    """Checks every request against the policy (and bounds its body) before any route: a
    plain ASGI middleware, which costs a request microseconds."""

    def __init__(self, app: ASGIApp, policy: AccessPolicy) -> None:
        self.app = app
        self.policy = policy

    async def __call__(self, scope: Scope, receive: Receive, send: Send) -> None:
        if scope["type"] != "http":
            await self.app(scope, receive, send)
            return
        headers = {k.decode("latin-1").lower(): v.decode("latin-1")
                   for k, v in scope.get("headers", ())}
        refusal = self.policy.check(scope["method"], scope["path"], headers,
                                    scope.get("query_string", b"").decode("latin-1"))
        response: Response | None = None
        if refusal is not None:
            response = _json({"status": "error", "error": refusal.error, "exit_code": 2,
                              "message": refusal.message, "hint": refusal.hint},
                             refusal.status, exit_code=2)
        else:
            length = headers.get("content-length")
            if length is not None and (not length.isdigit() or int(length) > MAX_BODY_BYTES):
                response = _json({"status": "error", "error": "LimitError", "exit_code": 2,
                                  "message": f"the request body is over {MAX_BODY_BYTES:,} "
                                             "bytes", "hint": None}, 413, exit_code=2)
        if response is not None:
            await response(scope, receive, send)
            return
        await self.app(scope, receive, send)


def _one_or_many(one: str | None, many: list[str] | None) -> tuple[list[str], bool]:
    from semmem.errors import BadInputError

    if (one is None) == (many is None):
        raise BadInputError("give either 'instruction' (one) or 'instructions' (a list)")
    return ([one], True) if one is not None else (list(many or []), False)


async def _scene_text(request: Request) -> str:
    from semmem.errors import SceneFileError

    kind = request.headers.get("content-type", "").split(";")[0].strip().lower()
    if kind not in ("application/json", "application/yaml", "application/x-yaml",
                    "text/yaml", "text/x-yaml"):
        raise SceneFileError(f"a scene is sent as application/json or application/yaml; "
                             f"got {kind or 'no content type'!r}")
    data = await request.body()
    if len(data) > MAX_BODY_BYTES:
        raise SceneFileError(f"the scene is over {MAX_BODY_BYTES:,} bytes")
    try:
        return data.decode("utf-8")
    except UnicodeDecodeError as exc:
        raise SceneFileError(f"the scene is not UTF-8 text (byte {exc.start})") from None


def _wants_text(request: Request) -> bool:
    accept = request.headers.get("accept", "")
    return "text/plain" in accept and JSON not in accept


def _json(data: Any, status: int = 200, *, exit_code: int = 0) -> Response:
    return Response(json.dumps(data).encode("utf-8"), status_code=status, media_type=JSON,
                    headers={EXIT_HEADER: str(exit_code)})


def _text(text: str, *, exit_code: int = 0, status: int = 200) -> Response:
    body = text if text.endswith("\n") or not text else text + "\n"
    return Response(body.encode("utf-8"), status_code=status,
                    media_type="text/plain; charset=utf-8", headers={EXIT_HEADER: str(exit_code)})


def _error(exc: SemmemError, exit_code: int) -> Response:
    status = getattr(exc, "http_status", None) or (400 if exit_code == 2 else 409)
    return _json(error_json(exc, exit_code), status, exit_code=exit_code)


async def _event_stream(service: MemoryService, request: Request) -> AsyncIterator[bytes]:
    subscription = service.events.subscribe(asyncio.get_running_loop())
    try:
        objects, _ = await run_in_threadpool(service.scene)  # where the listener starts
        yield _sse(0, "scene", {"objects": objects, "count": len(objects), "initial": True})
        while not subscription.closed:
            batch = await subscription.next(HEARTBEAT_S)
            if batch is None:
                if await request.is_disconnected():
                    return
                yield b": keep-alive\n\n"
                continue
            for event in batch:
                yield _sse(event.id, event.kind, event.data)
    finally:
        service.events.unsubscribe(subscription)


def _sse(event_id: int, kind: str, data: Any) -> bytes:
    return f"id: {event_id}\nevent: {kind}\ndata: {json.dumps(data)}\n\n".encode()


__all__ = ["EXIT_HEADER", "create_app"]
