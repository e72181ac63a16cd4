"""A loopback HTTP proxy in front of a real SPARQL server that can play a server dying in the
middle of an update: it drops an update before passing it on (never applied), or passes it on
and lets the server apply it, then breaks the connection before the answer (applied, answer
lost); and it can refuse every connection for a while (the server is down)."""

from __future__ import annotations

import http.client
import socket
import threading
from enum import StrEnum
from typing import Any


class Sabotage(StrEnum):
    """What the proxy does to the next update."""

    NONE = "none"
    DROP_REQUEST = "drop_request"  # read it, close: the server never sees it
    DROP_ANSWER = "drop_answer"  # the server applies it; its answer never comes back


class DyingProxy:
    """Forwards HTTP requests from ``url_for(path)`` to ``host:port``.

    Attributes:
        sabotage: applied to the next update request (then reset to ``NONE``).
        then_down: after a sabotage, go ``down`` (the server died with the update).
        down: while True, every new connection is closed at once and requests on kept
            connections are answered by closing them (the server is away).
    """

    def __init__(self, host: str, port: int) -> None:
        self.target = (host, port)
        self.sabotage = Sabotage.NONE
        self.then_down = False
        self.down = False
        self.updates_seen = 0
        self._listener = socket.create_server(("127.0.0.1", 0))
        self.port = self._listener.getsockname()[1]
        self._stop = False
        threading.Thread(target=self._serve, daemon=True).start()

    def url_for(self, url: str) -> str:
        """The proxy's URL for a URL of the server."""
        host, port = self.target
        return url.replace(f"{host}:{port}", f"127.0.0.1:{self.port}")

    def close(self) -> None:
        self._stop = True
        self._listener.close()

    # ------------------------------------------------------------------ serving
    def _serve(self) -> None:
        while not self._stop:
            try:
                client, _ = self._listener.accept()
            except OSError:
                return
            if self.down:
                client.close()
                continue
            threading.Thread(target=self._connection, args=(client,), daemon=True).start()

    def _connection(self, client: socket.socket) -> None:
        stream = client.makefile("rb")
        try:
            while True:
                request = _read_request(stream)
                if request is None or self.down:
                    return
                method, path, headers, body = request
                update = "sparql-update" in headers.get("content-type", "") or (
                    b"update=" in body[:10])
                mode = Sabotage.NONE
                if update:
                    self.updates_seen += 1
                    mode, self.sabotage = self.sabotage, Sabotage.NONE
                if mode is Sabotage.DROP_REQUEST:
                    self.down = self.then_down
                    return
                status, reason, reply_headers, reply = self._forward(method, path, headers,
                                                                     body)
                if mode is Sabotage.DROP_ANSWER:
                    self.down = self.then_down
                    return
                head = [f"HTTP/1.1 {status} {reason}", f"Content-Length: {len(reply)}",
                        *(f"{k}: {v}" for k, v in reply_headers
                          if k.lower() not in ("content-length", "transfer-encoding",
                                               "connection"))]
                client.sendall(("\r\n".join(head) + "\r\n\r\n").encode("latin-1") + reply)
        except OSError:
            return
        finally:
            stream.close()
            client.close()

    def _forward(self, method: str, path: str, headers: dict[str, str], body: bytes
                 ) -> tuple[int, str, list[tuple[str, str]], bytes]:
        conn = http.client.HTTPConnection(*self.target, timeout=60)
        try:
            sent = {k: v for k, v in headers.items() if k not in ("host", "connection")}
            conn.request(method, path, body=body, headers=sent)
            response = conn.getresponse()
            return response.status, response.reason, response.getheaders(), response.read()
        finally:
            conn.close()


def _read_request(stream: Any) -> tuple[str, str, dict[str, str], bytes] | None:
    line = stream.readline()
    if not line:
        return None
    method, path, _ = line.decode("latin-1").split(" ", 2)
    headers: dict[str, str] = {}
    while True:
        header = stream.readline().decode("latin-1").rstrip("\r\n")
        if not header:
            break
        key, _, value = header.partition(":")
        headers[key.strip().lower()] = value.strip()
    body = stream.read(int(headers.get("content-length", "0")))
    return method, path, headers, body
