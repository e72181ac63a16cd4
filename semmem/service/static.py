"""The operator's page: its files, shipped in the package (``semmem/service/page/``: the
HTML, the script, the style sheet and the pinned graph library under ``vendor/`` with its
licence), served as they are; nothing is fetched from elsewhere at run time.

Every answer carries a content security policy that lets the page load only its own files
and talk only to its own service, and never run inline script: whatever text the memory
holds (a label, an instruction) is shown as text.
"""

from __future__ import annotations

import re
from functools import cache
from importlib.resources import files

from fastapi.responses import Response

from semmem.errors import BadInputError

MEDIA_TYPES = {".html": "text/html; charset=utf-8", ".js": "text/javascript; charset=utf-8",
               ".css": "text/css; charset=utf-8", ".txt": "text/plain; charset=utf-8",
               ".md": "text/plain; charset=utf-8", ".svg": "image/svg+xml"}
#: the one inline style sheet the graph library adds to the page (cytoscape 3.35.0), by hash
LIBRARY_STYLE = "'sha256-pgvDUBa4IjFA2yuSJ2cqcyxmNYJMborsd0ORcRv9vw8='"
POLICY = ("default-src 'none'; script-src 'self'; "
          f"style-src 'self' {LIBRARY_STYLE}; img-src 'self' data:; "
          "connect-src 'self'; base-uri 'none'; form-action 'self'; frame-ancestors 'none'")
_NAME = re.compile(r"^[A-Za-z0-9_-]+(\.[A-Za-z0-9_-]+)*(/[A-Za-z0-9_-]+(\.[A-Za-z0-9_-]+)*)?$")


@cache
def _read(name: str) -> bytes | None:
    path = files("semmem.service").joinpath("page", *name.split("/"))
    return path.read_bytes() if path.is_file() else None


def page_file(name: str) -> Response:
    """The page's file ``name`` (``index.html``, ``app.js``, ``vendor/cytoscape.min.js``).

    Raises:
        BadInputError: no such file of the page (HTTP 404).
    """
    suffix = name[name.rfind("."):] if "." in name else ""
    data = _read(name) if _NAME.match(name) and suffix in MEDIA_TYPES else None
    if data is None:
        raise PageFileMissing(f"the page has no file {name[:200]!r}")
    return Response(data, media_type=MEDIA_TYPES[suffix], headers={
        "Content-Security-Policy": POLICY, "X-Content-Type-Options": "nosniff",
        "Referrer-Policy": "no-referrer", "Cache-Control": "no-cache"})


class PageFileMissing(BadInputError):
    """A file the page does not have (HTTP 404)."""

    http_status = 404
