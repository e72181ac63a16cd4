"""A client of ``semmem serve``, for the commands told to use one (``--server URL`` or
``SEMMEM_SERVER``): a command then costs a round trip, not a start-up.

Only the standard library is imported here, so that a command answered by the service
imports nothing of the memory, the reasoner or the simulator. The token of a service bound to
another address than loopback comes from ``SEMMEM_TOKEN``.
"""

from __future__ import annotations

import json
import os
import threading
import time
import urllib.error
import urllib.parse
import urllib.request
from collections.abc import Callable, Mapping
from dataclasses import dataclass
from typing import Any

from semmem.errors import BadInputError, ServiceError, ServiceUnreachableError

EXIT_HEADER = "X-Semmem-Exit-Code"
TIMEOUT_S = 3600.0  # a simulated run may take minutes; a question waits up to an hour
TOKEN_ENV = "SEMMEM_TOKEN"


@dataclass(frozen=True)
class Answer:
    """One answer of the service: its body, and the exit status the command ends with."""

    body: bytes
    exit_code: int
    content_type: str

    def json(self) -> Any:
        return json.loads(self.body)

    @property
    def text(self) -> str:
        return self.body.decode("utf-8")


class ServiceClient:
    """Requests to one service.

    Args:
        url: the service's address (``http://127.0.0.1:8765``).
        token: its token (default: ``$SEMMEM_TOKEN``).
    """

    def __init__(self, url: str, token: str | None = None, timeout: float = TIMEOUT_S
                 ) -> None:
        parsed = urllib.parse.urlsplit(url)
        if parsed.scheme not in ("http", "https") or not parsed.netloc:
            raise BadInputError(f"--server takes a service's URL such as "
                                f"http://127.0.0.1:8765; got {url!r}")
        self.url = url.rstrip("/")
        self.token = token if token is not None else os.environ.get(TOKEN_ENV)
        self.timeout = timeout

    def request(self, method: str, path: str, body: Any = None, *, text: bool = False,
                query: Mapping[str, Any] | None = None, raw: bytes | None = None,
                content_type: str | None = None) -> Answer:
        """Send one request; an error answer raises it as ``ServiceError``.

        Raises:
            ServiceUnreachableError: nothing answers at the URL.
            ServiceError: the service answered with an error (the command's error).
        """
        url = self.url + path
        if query:
            url += "?" + urllib.parse.urlencode({k: _query_value(v) for k, v in query.items()
                                                 if v is not None})
        data = raw if raw is not None else (None if body is None
                                            else json.dumps(body).encode("utf-8"))
        headers = {"Accept": "text/plain" if text else "application/json"}
        if data is not None:
            headers["Content-Type"] = content_type or "application/json"
        if self.token:
            headers["Authorization"] = f"Bearer {self.token}"
        req = urllib.request.Request(url, data=data, method=method, headers=headers)
        try:
            with urllib.request.urlopen(req, timeout=self.timeout) as response:
                return Answer(response.read(), int(response.headers.get(EXIT_HEADER, 0)),
                              response.headers.get("Content-Type", ""))
        except urllib.error.HTTPError as exc:
            if EXIT_HEADER in exc.headers and not _is_error_body(exc):
                # an answer with a bad exit status (a run refused as bad input): the answer
                return Answer(exc.read(), int(exc.headers[EXIT_HEADER]),
                              exc.headers.get("Content-Type", ""))
            raise _error_of(exc) from None
        except (urllib.error.URLError, OSError) as exc:
            reason = getattr(exc, "reason", exc)
            raise ServiceUnreachableError(
                f"no semmem service answers at {self.url} ({reason})",
                hint="start one with 'semmem serve', or give another --server (unset "
                     "SEMMEM_SERVER to use the memory directly)") from None

    # ------------------------------------------------------------------ commands
    def run(self, body: dict[str, Any], *, text: bool,
            ask: Callable[[dict[str, Any]], str | None] | None = None) -> Answer:
        """``POST /run``; with ``ask``, the run's questions are answered by calling it (the
        terminal), while the request waits."""
        if ask is None:
            return self.request("POST", "/run", body, text=text)
        run_id = body.setdefault("run_id", os.urandom(6).hex())
        body["ask"] = True
        done = threading.Event()
        asker = threading.Thread(target=self._answer_questions, args=(run_id, ask, done),
                                 daemon=True)
        asker.start()
        try:
            return self.request("POST", "/run", body, text=text)
        finally:
            done.set()
            asker.join(timeout=2)

    def _answer_questions(self, run_id: str, ask: Callable[[dict[str, Any]], str | None],
                          done: threading.Event) -> None:
        seen: set[str] = set()
        while not done.wait(0.1):
            try:
                pending = self.request("GET", "/questions", query={"run": run_id}).json()
            except (ServiceError, ServiceUnreachableError):
                return
            for question in pending:
                if question["id"] in seen:
                    continue
                seen.add(question["id"])
                answer = ask(question)
                if answer is None or done.is_set():
                    return
                try:
                    self.request("POST", f"/questions/{question['id']}", {"answer": answer})
                except ServiceError as exc:  # a refused answer: the run says so
                    print(f"semmem: {exc}")


def _query_value(value: Any) -> str:
    return ("true" if value else "false") if isinstance(value, bool) else str(value)


def _is_error_body(exc: urllib.error.HTTPError) -> bool:
    """Whether the answer is an error object (else it is a command's answer, e.g. a run
    whose result is ``error``); the body is kept for reading again."""
    body = exc.read()
    exc.read = lambda *a: body  # type: ignore[method-assign]
    try:
        data = json.loads(body)
    except ValueError:
        return not (exc.headers.get("Content-Type") or "").startswith("text/plain")
    return isinstance(data, dict) and data.get("status") == "error" and "error" in data


def _error_of(exc: urllib.error.HTTPError) -> ServiceError:
    try:
        data = json.loads(exc.read())
    except (ValueError, OSError):
        data = None
    if not isinstance(data, dict) or "message" not in data:
        return ServiceError("ServiceError", f"the service answered HTTP {exc.code} "
                            f"({exc.reason})", exit_code=2)
    return ServiceError(str(data.get("error") or "ServiceError"), str(data["message"]),
                        hint=data.get("hint"), exit_code=int(data.get("exit_code") or 2),
                        problems=data.get("problems"))


def wait_until_up(url: str, timeout: float = 30.0) -> None:
    """Wait for a service to answer ``GET /health`` (tests, scripts).

    Raises:
        ServiceUnreachableError: it did not within ``timeout`` seconds.
    """
    client = ServiceClient(url, timeout=2.0)
    deadline = time.monotonic() + timeout
    while True:
        try:
            client.request("GET", "/health")
            return
        except ServiceUnreachableError:
            if time.monotonic() > deadline:
                raise
            time.sleep(0.05)


__all__ = ["Answer", "ServiceClient", "wait_until_up"]
