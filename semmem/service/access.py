"""Who may call the service: loopback by default, a token for any other address, and no
writes from another site's pages.

- **Binding.** ``semmem serve`` listens on 127.0.0.1 unless told otherwise; binding any other
  address needs a token (``--token`` or ``SEMMEM_TOKEN``), which every request must then carry
  as ``Authorization: Bearer TOKEN`` (the event stream, which a browser's ``EventSource``
  opens without headers, and the operator's page, which a person opens by its address, may
  carry it as ``?token=TOKEN``; the page's own files under ``/page/``, the same for everyone
  and holding nothing of the memory, need none). On loopback a token is optional.
- **Host.** On loopback, a request must name a loopback host (``127.0.0.1``, ``localhost``,
  ``[::1]``): a page of another site that makes its own name resolve to 127.0.0.1 (DNS
  rebinding) is refused.
- **Cross-origin writes.** A request that changes something (any method but GET, HEAD and
  OPTIONS) from a browser page of another origin is refused: its ``Origin`` must be the
  service's own, and ``Sec-Fetch-Site`` (where the browser sends it) ``same-origin`` or
  ``none``. The service sends no CORS headers, so a browser also keeps other sites from
  reading its answers.

``AccessPolicy`` decides; ``semmem.service.http`` applies it to every request.
"""

from __future__ import annotations

import hmac
import ipaddress
from dataclasses import dataclass
from urllib.parse import parse_qs

from semmem.errors import BadInputError

LOOPBACK_NAMES = frozenset({"localhost", "127.0.0.1", "::1", "[::1]"})
SAFE_METHODS = frozenset({"GET", "HEAD", "OPTIONS"})
QUERY_TOKEN_PATHS = frozenset({"/events", "/"})  # opened by a browser, which sends no header
PUBLIC_PREFIX = "/page/"  # the page's shipped files
MIN_TOKEN_CHARS = 16


def is_loopback(host: str) -> bool:
    """Whether ``host`` (a name or an address, as ``--host`` takes it) is this machine only."""
    name = host.strip("[]").lower()
    if name == "localhost":
        return True
    try:
        return ipaddress.ip_address(name).is_loopback
    except ValueError:
        return False


@dataclass(frozen=True)
class Refusal:
    status: int
    error: str
    message: str
    hint: str | None = None


@dataclass(frozen=True)
class AccessPolicy:
    """The rules for one service.

    Args:
        host: the address the service listens on.
        token: the token requests must carry (None: none needed, loopback only).
    """

    host: str
    token: str | None = None

    @classmethod
    def for_binding(cls, host: str, token: str | None) -> AccessPolicy:
        """The policy of a service bound to ``host``.

        Raises:
            BadInputError: another address than loopback without a token, or a token too
                short to guess at.
        """
        if token is not None and len(token) < MIN_TOKEN_CHARS:
            raise BadInputError(f"the token has {len(token)} characters; at least "
                                f"{MIN_TOKEN_CHARS} are required",
                                hint="e.g. python -c 'import secrets; "
                                     "print(secrets.token_urlsafe(24))'")
        if not is_loopback(host) and token is None:
            raise BadInputError(
                f"serving on {host!r} makes the memory reachable from other machines; that "
                "needs a token", hint="give --token TOKEN (or set SEMMEM_TOKEN); clients send "
                "it as 'Authorization: Bearer TOKEN' (semmem commands: SEMMEM_TOKEN)")
        return cls(host=host, token=token)

    def check(self, method: str, path: str, headers: dict[str, str], query: str
              ) -> Refusal | None:
        """None when the request may go on, else why not (``headers`` lowercased)."""
        if is_loopback(self.host):
            name = _host_name(headers.get("host", ""))
            if name not in LOOPBACK_NAMES:
                return Refusal(421, "HostRefused", f"this service answers requests to "
                               f"127.0.0.1 or localhost only, not to {name or 'no host'!r}")
        if self.token is not None and not self._authorised(path, headers, query) and not (
                path.startswith(PUBLIC_PREFIX) and method.upper() in SAFE_METHODS):
            return Refusal(401, "TokenRequired", "this service needs its token: "
                           "'Authorization: Bearer TOKEN'",
                           hint="semmem commands send SEMMEM_TOKEN")
        if method.upper() not in SAFE_METHODS:
            refusal = _cross_origin(headers)
            if refusal is not None:
                return refusal
        return None

    def _authorised(self, path: str, headers: dict[str, str], query: str) -> bool:
        assert self.token is not None
        given = headers.get("authorization", "")
        if given.lower().startswith("bearer "):
            return hmac.compare_digest(given[7:].strip().encode(), self.token.encode())
        if path in QUERY_TOKEN_PATHS:  # EventSource and an address typed cannot send headers
            tokens = parse_qs(query).get("token", [])
            return bool(tokens) and hmac.compare_digest(tokens[0].encode(), self.token.encode())
        return False


def _host_name(host: str) -> str:
    """The name of a Host header, without its port."""
    host = host.strip().lower()
    if host.startswith("["):
        return host[: host.find("]") + 1] if "]" in host else host
    return host.rsplit(":", 1)[0] if host.count(":") == 1 else host


def _cross_origin(headers: dict[str, str]) -> Refusal | None:
    site = headers.get("sec-fetch-site")
    if site is not None and site not in ("same-origin", "none"):
        return Refusal(403, "CrossOriginRefused", f"a write from another site's page "
                       f"(Sec-Fetch-Site: {site}) is refused")
    origin = headers.get("origin")
    if origin is None:
        return None  # not a browser's cross-origin request (browsers send Origin then)
    own = {f"http://{headers.get('host', '')}", f"https://{headers.get('host', '')}"}
    if origin not in own:
        return Refusal(403, "CrossOriginRefused", f"a write from the page of {origin!r} is "
                       "refused: only the service's own pages may change the memory")
    return None


__all__ = ["AccessPolicy", "Refusal", "is_loopback"]
