"""HTTP endpoints that misbehave on purpose: refuse, hang, or record what they were sent."""

from __future__ import annotations

import http.server
import threading
import time
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any


@contextmanager
def stub_server(status: int = 401, delay_s: float = 0.0,
                body: bytes = b"no") -> Iterator[dict[str, Any]]:
    """A loopback HTTP server answering every POST with ``status`` and ``body`` after
    ``delay_s``.

    Yields a dict with ``url`` (a ``…/query`` URL) and ``headers`` (the headers received).
    """
    seen: dict[str, Any] = {"headers": []}

    class Handler(http.server.BaseHTTPRequestHandler):
        def do_POST(self) -> None:
            seen["headers"].append(dict(self.headers))
            length = int(self.headers.get("Content-Length", "0"))
            self.rfile.read(length)
            time.sleep(delay_s)
            try:
                self.send_response(status)
                self.send_header("Content-Length", str(len(body)))
                self.end_headers()
                self.wfile.write(body)
            except OSError:
                pass  # the client gave up

        def log_message(self, *args: Any) -> None:
            pass

    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Handler)
    httpd.daemon_threads = True
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    seen["url"] = f"http://127.0.0.1:{httpd.server_address[1]}/query"
    try:
        yield seen
    finally:
        httpd.shutdown()
        httpd.server_close()
