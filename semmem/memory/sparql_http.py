"""The HTTP transport of the remote store: one SPARQL protocol endpoint (query or update).

Kept apart from the store (``semmem.memory.remote``) the way rdflib keeps its
``SPARQLConnector`` apart from ``SPARQLStore``: this module knows URLs, connections, time-outs,
HTTP status codes and authentication, nothing about RDF.

Requests are ``POST``s with a form body (``application/x-www-form-urlencoded``) or, for updates,
an ``application/sparql-update`` body, on one kept-alive connection per endpoint.

Authentication, when credentials are given:

- ``auth_scheme="auto"`` (the default) sends the first request without credentials and answers
  the server's challenge with the scheme it asks for: HTTP Digest (RFC 7616, MD5 or SHA-256,
  ``qop=auth``; Virtuoso's ``/sparql-auth``) or HTTP Basic. The scheme found is then used
  for every later request (Digest with the server's nonce and a counted ``nc``, refreshed when
  the server says the nonce is stale), so the extra round trip is paid once.
- ``"basic"`` sends Basic credentials with every request, unasked (a server behind a proxy
  that never challenges); ``"digest"`` answers only a Digest challenge.
"""

from __future__ import annotations

import base64
import hashlib
import http.client
import os
import re
import threading
import urllib.parse
from dataclasses import dataclass, field
from enum import StrEnum

from semmem.errors import OutcomeUnknownError, StoreError

MAX_ERROR_BODY = 300
MAX_RESPONSE_BYTES = 256 * 1024 * 1024
_UNKNOWN_HINT = ("semmem checks at its next call on this server whether it was applied, and "
                 "says so; run the command again then if it was not")

_CHALLENGE_RE = re.compile(r'([A-Za-z][A-Za-z0-9_-]*)\s*=\s*("(?:[^"\\]|\\.)*"|[^\s,]*)')
_HASHES = {"MD5": hashlib.md5, "SHA-256": hashlib.sha256}


class AuthScheme(StrEnum):
    """How credentials are given to the server."""

    AUTO = "auto"
    BASIC = "basic"
    DIGEST = "digest"


@dataclass
class DigestChallenge:
    """What a server's ``WWW-Authenticate: Digest …`` asked for, and how often it was used."""

    realm: str
    nonce: str
    algorithm: str = "MD5"
    qop: str | None = None
    opaque: str | None = None
    count: int = field(default=0)

    @classmethod
    def parse(cls, header: str) -> DigestChallenge | None:
        """The Digest challenge of a ``WWW-Authenticate`` header, or None if it has none.

        Raises:
            StoreError: the server asks for a Digest algorithm or quality of protection that
                this client does not speak.
        """
        start = header.lower().find("digest ")
        if start < 0:
            return None
        params = {k.lower(): v[1:-1].replace('\\"', '"') if v.startswith('"') else v
                  for k, v in _CHALLENGE_RE.findall(header[start + 7:])}
        if "nonce" not in params:
            return None
        algorithm = params.get("algorithm", "MD5").upper()
        if algorithm.removesuffix("-SESS") not in _HASHES:
            raise StoreError(f"the SPARQL server asks for Digest algorithm {algorithm!r}; "
                             f"expected one of {', '.join(sorted(_HASHES))} (or their -sess)")
        qop = None
        if "qop" in params:
            offered = [q.strip().lower() for q in params["qop"].split(",")]
            if "auth" not in offered:
                raise StoreError(f"the SPARQL server asks for Digest qop {params['qop']!r}; "
                                 "expected 'auth'")
            qop = "auth"
        return cls(realm=params.get("realm", ""), nonce=params["nonce"], algorithm=algorithm,
                   qop=qop, opaque=params.get("opaque"))

    def authorization(self, user: str, password: str, method: str, uri: str,
                      cnonce: str | None = None) -> str:
        """The ``Authorization`` header for one request (counts it: ``nc`` goes up by one)."""
        self.count += 1
        digest = _HASHES[self.algorithm.removesuffix("-SESS")]

        def h(text: str) -> str:
            return digest(text.encode("utf-8")).hexdigest()

        cnonce = cnonce or os.urandom(8).hex()
        nc = f"{self.count:08x}"
        ha1 = h(f"{user}:{self.realm}:{password}")
        if self.algorithm.endswith("-SESS"):
            ha1 = h(f"{ha1}:{self.nonce}:{cnonce}")
        ha2 = h(f"{method}:{uri}")
        if self.qop:
            response = h(f"{ha1}:{self.nonce}:{nc}:{cnonce}:{self.qop}:{ha2}")
        else:
            response = h(f"{ha1}:{self.nonce}:{ha2}")
        parts = [f'username="{_quoted(user)}"', f'realm="{_quoted(self.realm)}"',
                 f'nonce="{_quoted(self.nonce)}"', f'uri="{_quoted(uri)}"',
                 f"algorithm={self.algorithm}", f'response="{response}"']
        if self.qop:
            parts += [f"qop={self.qop}", f"nc={nc}", f'cnonce="{cnonce}"']
        if self.opaque is not None:
            parts.append(f'opaque="{_quoted(self.opaque)}"')
        return "Digest " + ", ".join(parts)


def _split_url(url: str) -> urllib.parse.SplitResult:
    """The parts of an endpoint URL, checked (scheme, host, port).

    Raises:
        StoreError: it is no http(s) URL with a host, or is malformed (``http://[::1``, a
            port that is no number or out of range, spaces or control characters).
    """
    expected = "expected an http:// or https:// SPARQL endpoint URL"
    hint = "e.g. --store http://127.0.0.1:7878/query (an IPv6 host in brackets: http://[::1]:7878/query)"
    if not isinstance(url, str) or any(c.isspace() or not c.isprintable() for c in url):
        raise StoreError(f"{expected}; got {url!r}, which holds spaces or control characters",
                         hint=hint)
    try:
        parts = urllib.parse.urlsplit(url)
        port = parts.port
        host = parts.hostname
    except ValueError as exc:
        raise StoreError(f"{expected}; got {url!r}, which is malformed ({exc})",
                         hint=hint) from None
    if parts.scheme not in ("http", "https") or not host:
        raise StoreError(f"{expected}; got {url!r}", hint=hint)
    if port == 0:
        raise StoreError(f"{expected}; got {url!r}, whose port 0 is none", hint=hint)
    return parts


def _quoted(text: str) -> str:
    return text.replace("\\", "\\\\").replace('"', '\\"')


@dataclass
class _Response:
    status: int
    reason: str
    body: bytes
    challenge: str


class SparqlEndpoint:
    """One SPARQL protocol endpoint (query or update) over HTTP.

    Args:
        url: ``http://`` or ``https://`` URL; user info in it (``http://user:pw@host/…``) are
            the credentials unless ``auth`` is given.
        auth: credentials (user, password), or None.
        timeout: seconds to wait for the server on each request.
        auth_scheme: ``auto``, ``basic`` or ``digest`` (see the module's docstring).

    Raises:
        StoreError: the URL is not an http(s) URL, or the scheme is unknown.
    """

    def __init__(self, url: str, auth: tuple[str, str] | None, timeout: float,
                 auth_scheme: str = AuthScheme.AUTO) -> None:
        parts = _split_url(url)
        try:
            self.auth_scheme = AuthScheme(auth_scheme)
        except ValueError:
            raise StoreError(f"expected an authentication scheme auto, basic or digest; got "
                             f"{auth_scheme!r}") from None
        if parts.username is not None and auth is None:
            auth = (urllib.parse.unquote(parts.username),
                    urllib.parse.unquote(parts.password or ""))
        host = f"[{parts.hostname}]" if ":" in (parts.hostname or "") else parts.hostname or ""
        netloc = host + (f":{parts.port}" if parts.port else "")
        self.url = urllib.parse.urlunsplit((parts.scheme, netloc, parts.path, parts.query, ""))
        self.scheme, self.host, self.port = parts.scheme, parts.hostname or "", parts.port
        self.path = (parts.path or "/") + (f"?{parts.query}" if parts.query else "")
        self.timeout = timeout
        self._credentials = auth
        self._basic = self.auth_scheme is AuthScheme.BASIC and auth is not None
        self._digest: DigestChallenge | None = None
        self.server = ""  # the server's ``Server`` header, once it has answered
        self._conn: http.client.HTTPConnection | None = None
        self._lock = threading.Lock()

    def _connect(self) -> http.client.HTTPConnection:
        cls = http.client.HTTPSConnection if self.scheme == "https" else http.client.HTTPConnection
        return cls(self.host, self.port, timeout=self.timeout)

    def post(self, form: list[tuple[str, str]], accept: str, *, update: str | None = None
             ) -> bytes:
        """POST the form (or an update, directly, as ``application/sparql-update``); returns
        the response body.

        Raises:
            StoreError: the server cannot be reached, times out, refuses the credentials, or
                answers with an error.
        """
        if update is not None:
            body = update.encode("utf-8")
            content_type = "application/sparql-update; charset=utf-8"
        else:
            body = urllib.parse.urlencode(form).encode("utf-8")
            content_type = "application/x-www-form-urlencoded; charset=utf-8"
        headers = {"Content-Type": content_type, "Accept": accept,
                   "Content-Length": str(len(body))}
        with self._lock:
            response = self._authenticated(body, headers, update=update is not None)
        if response.status in (401, 403):
            raise StoreError(f"the SPARQL server at {self.url} refused the request: "
                             f"{response.status} {response.reason}",
                             hint="give credentials in the URL (http://user:password@host/…) "
                             "or SEMMEM_STORE_USER and SEMMEM_STORE_PASSWORD")
        if response.status >= 300:
            text = response.body.decode("utf-8", "replace").strip()[:MAX_ERROR_BODY]
            raise StoreError(f"the SPARQL server at {self.url} refused the request: "
                             f"{response.status} {response.reason}: {text}")
        return response.body

    def _authenticated(self, body: bytes, headers: dict[str, str], *, update: bool = False
                       ) -> _Response:
        """Send the request; answer one authentication challenge (or a stale nonce) if the
        credentials allow it."""
        for _ in range(3):
            header = self._authorization()
            sent = dict(headers, Authorization=header) if header else headers
            response = self._send(body, sent, update=update)
            if response.status != 401 or self._credentials is None:
                return response
            if not self._answer(response.challenge, retried=header is not None):
                return response
        return response

    def _authorization(self) -> str | None:
        if self._credentials is None:
            return None
        user, password = self._credentials
        if self._digest is not None:
            return self._digest.authorization(user, password, "POST", self.path)
        if self._basic:
            token = base64.b64encode(f"{user}:{password}".encode()).decode("ascii")
            return f"Basic {token}"
        return None

    def _answer(self, challenge: str, *, retried: bool) -> bool:
        """Take the server's challenge; True if the request should be sent again."""
        digest = DigestChallenge.parse(challenge)
        if digest is not None:
            stale = re.search(r'stale\s*=\s*"?true', challenge, re.IGNORECASE) is not None
            if retried and not stale and self._digest is not None:
                return False  # the credentials were refused
            self._digest = digest
            return True
        if self.auth_scheme is AuthScheme.DIGEST or retried:
            return False
        self._basic = True  # Basic asked for, or no challenge at all: try Basic once
        return True

    def _send(self, body: bytes, headers: dict[str, str], *, update: bool) -> _Response:
        """One request on the kept-alive connection (a new one if there is none).

        A query whose kept-alive connection the server had closed is sent again on a new one.
        An update is never sent twice here: once it may have reached the server (the
        connection was made), a broken connection or a time-out is ``OutcomeUnknownError``,
        and the store finds out whether it was applied (its change marker).
        """
        if update:
            self.close_connection()  # a new connection: a stale one must not eat the update
        for attempt in (0, 1):
            reused = self._conn is not None
            if self._conn is None:
                self._conn = self._connect()
                try:
                    self._conn.connect()
                except TimeoutError:
                    self.close_connection()
                    raise self._error(f"did not accept a connection within {self.timeout:g} s",
                                      "is the server running and reachable?") from None
                except OSError as exc:
                    self.close_connection()
                    raise StoreError(f"cannot reach the SPARQL server at {self.url}: {exc}",
                                     hint="is the server running? (oxigraph serve, Fuseki, "
                                     "Virtuoso …)") from None
            try:
                self._conn.request("POST", self.path, body=body, headers=headers)
                response = self._conn.getresponse()
                data = response.read(MAX_RESPONSE_BYTES + 1)
                if len(data) > MAX_RESPONSE_BYTES:
                    self.close_connection()
                    raise StoreError(f"the SPARQL server at {self.url} sent an answer larger "
                                     f"than {MAX_RESPONSE_BYTES >> 20} MiB; expected a small "
                                     "one (is it a SPARQL endpoint?)")
                result = _Response(response.status, response.reason, data,
                                   ", ".join(response.headers.get_all("WWW-Authenticate")
                                             or []))
                self.server = response.getheader("Server", "") or self.server
                if response.getheader("Connection", "").lower() == "close":
                    self.close_connection()
                return result
            except (http.client.RemoteDisconnected, BrokenPipeError,
                    ConnectionResetError) as exc:
                self.close_connection()
                if reused and attempt == 0 and not update:
                    continue  # a kept-alive connection the server closed: ask again
                if update:
                    raise OutcomeUnknownError(
                        f"the SPARQL server at {self.url} broke the connection before it "
                        f"answered an update of {len(body):,} bytes ({exc}): it may or may not "
                        "have been applied", hint=_UNKNOWN_HINT) from None
                raise self._error(f"closed the connection on a request of {len(body):,} "
                                  f"bytes: {exc}", "a server may limit the size of a request; "
                                  "load a large scene in parts") from None
            except TimeoutError:
                self.close_connection()
                if update:
                    raise OutcomeUnknownError(
                        f"the SPARQL server at {self.url} did not answer an update within "
                        f"{self.timeout:g} s: it may or may not have been applied",
                        hint=_UNKNOWN_HINT) from None
                raise self._error(f"did not answer within {self.timeout:g} s",
                                  "raise the timeout or check the server's load") from None
            except (OSError, http.client.HTTPException) as exc:
                self.close_connection()
                if update:
                    raise OutcomeUnknownError(
                        f"the connection to the SPARQL server at {self.url} failed during an "
                        f"update ({exc}): it may or may not have been applied",
                        hint=_UNKNOWN_HINT) from None
                raise StoreError(f"cannot reach the SPARQL server at {self.url}: {exc}",
                                 hint="is the server running? (oxigraph serve, Fuseki, "
                                 "Virtuoso …)") from None
        raise AssertionError("unreachable")

    def _error(self, what: str, hint: str) -> StoreError:
        return StoreError(f"the SPARQL server at {self.url} {what}", hint=hint)

    def close_connection(self) -> None:
        """Close the kept-alive connection (the next request opens a new one)."""
        if self._conn is not None:
            self._conn.close()
            self._conn = None
