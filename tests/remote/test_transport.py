"""The HTTP transport of the remote store: Digest authentication (RFC 7616's own example, a
stub that checks the answer independently, and Virtuoso's ``/sparql-auth``), Basic, and the
scheme chosen by the server's challenge."""

from __future__ import annotations

import hashlib
import http.server
import re
import threading
from collections.abc import Iterator
from contextlib import contextmanager
from typing import Any

import pytest

from semmem.errors import StoreError
from semmem.memory.remote import RemoteStore
from semmem.memory.scene_update import load_scene
from semmem.memory.scenefile import read_scene_file
from semmem.memory.sparql_http import DigestChallenge, SparqlEndpoint
from semmem.memory.validation import Validator
from tests.conftest import SCENES, SKILLS
from tests.remote.server import VIRTUOSO_PASSWORD, VIRTUOSO_USER, VirtuosoServer


@pytest.mark.parametrize(("algorithm", "expected"), [
    ("MD5", "8ca523f5e9506fed4657c9700eebdbec"),
    ("SHA-256", "753927fa0e85d155564e2e272a28d1802ca10daf4496794697cf8db5856cb6c1"),
])
def test_digest_answers_rfc_7616_example(algorithm: str, expected: str) -> None:
    # RFC 7616, section 3.9.1: the same challenge, answered with MD5 and with SHA-256
    challenge = DigestChallenge.parse(
        f'Digest realm="http-auth@example.org", qop="auth, auth-int", algorithm={algorithm}, '
        'nonce="7ypf/xlj9XXwfDPEoM4URrv/xwf94BcCAzFZH4GiTo0v", '
        'opaque="FQhe/qaU925kfnzjCev0ciny7QMkPqMAFRtzCUYo5tdS"')
    assert challenge is not None
    header = challenge.authorization("Mufasa", "Circle of Life", "GET", "/dir/index.html",
                                     cnonce="f2/wE4q74E6zIJEtWaHKaf5wv/H5QzzpXusqGemxURZJ")
    assert f'response="{expected}"' in header
    assert "nc=00000001" in header and "qop=auth" in header
    assert 'opaque="FQhe/qaU925kfnzjCev0ciny7QMkPqMAFRtzCUYo5tdS"' in header


def test_an_unknown_digest_algorithm_is_a_clear_error() -> None:
    with pytest.raises(StoreError, match="Digest algorithm 'SHA-512-256'"):
        DigestChallenge.parse('Digest realm="r", nonce="n", algorithm=SHA-512-256')


def _expected_response(fields: dict[str, str], password: str) -> str:
    """The Digest answer computed here, from RFC 7616's formulas, not by the client's code."""
    def md5(text: str) -> str:
        return hashlib.md5(text.encode()).hexdigest()

    ha1 = md5(f"{fields['username']}:{fields['realm']}:{password}")
    ha2 = md5(f"POST:{fields['uri']}")
    return md5(f"{ha1}:{fields['nonce']}:{fields['nc']}:{fields['cnonce']}:auth:{ha2}")


@contextmanager
def digest_stub(password: str, *, stale_after: int = 0) -> Iterator[dict[str, Any]]:
    """A loopback server that wants Digest (MD5, qop=auth) and checks each answer; after
    ``stale_after`` accepted requests it calls its nonce stale once."""
    seen: dict[str, Any] = {"requests": [], "nonce": "n0nce-1", "accepted": 0}

    class Handler(http.server.BaseHTTPRequestHandler):
        protocol_version = "HTTP/1.1"

        def do_POST(self) -> None:
            self.rfile.read(int(self.headers.get("Content-Length", "0")))
            auth = self.headers.get("Authorization", "")
            seen["requests"].append(auth)
            fields = dict(re.findall(r'(\w+)="?([^",]*)"?', auth.removeprefix("Digest ")))
            ok = (auth.startswith("Digest ") and fields.get("nonce") == seen["nonce"]
                  and fields.get("response") == _expected_response(fields, password))
            stale = ok and stale_after and seen["accepted"] == stale_after and not seen.get(
                "was_stale")
            if ok and not stale:
                seen["accepted"] += 1
                self._answer(200, b'{"head": {}, "boolean": true}')
                return
            if stale:
                seen["nonce"], seen["was_stale"] = "n0nce-2", True
            self._answer(401, b"no", challenge=f'Digest realm="SPARQL", nonce="{seen["nonce"]}", '
                         f'qop="auth", algorithm="MD5", opaque="op"'
                         + (", stale=true" if stale else ""))

        def _answer(self, status: int, body: bytes, challenge: str | None = None) -> None:
            self.send_response(status)
            if challenge:
                self.send_header("WWW-Authenticate", challenge)
            self.send_header("Content-Length", str(len(body)))
            self.end_headers()
            self.wfile.write(body)

        def log_message(self, *args: Any) -> None:
            pass

    httpd = http.server.ThreadingHTTPServer(("127.0.0.1", 0), Handler)
    thread = threading.Thread(target=httpd.serve_forever, daemon=True)
    thread.start()
    seen["url"] = f"http://127.0.0.1:{httpd.server_address[1]}/sparql-auth"
    try:
        yield seen
    finally:
        httpd.shutdown()
        httpd.server_close()


def test_digest_is_answered_once_then_reused_with_a_counted_nc() -> None:
    with digest_stub("pw") as stub:
        endpoint = SparqlEndpoint(stub["url"], ("robot", "pw"), timeout=5)
        for _ in range(3):
            assert b"boolean" in endpoint.post([("query", "ASK {}")], "*/*")
        endpoint.close_connection()
    first, *digests = stub["requests"]
    assert first == ""  # no credentials before the server asked
    assert [re.search(r"nc=(\w+)", d).group(1) for d in digests] == [  # type: ignore[union-attr]
        "00000001", "00000002", "00000003"]
    assert not any(d.startswith("Basic") for d in stub["requests"])


def test_a_stale_nonce_is_renewed_without_failing_the_request() -> None:
    with digest_stub("pw", stale_after=1) as stub:
        endpoint = SparqlEndpoint(stub["url"], ("robot", "pw"), timeout=5)
        endpoint.post([("query", "ASK {}")], "*/*")
        endpoint.post([("query", "ASK {}")], "*/*")
        endpoint.close_connection()
    assert stub["accepted"] == 2
    assert len(stub["requests"]) == 4  # challenge, accepted, stale, accepted with the new nonce


def test_a_wrong_digest_password_is_a_clear_error_after_one_try() -> None:
    with digest_stub("right") as stub:
        endpoint = SparqlEndpoint(stub["url"], ("robot", "wrong"), timeout=5)
        with pytest.raises(StoreError, match="refused the request: 401"):
            endpoint.post([("query", "ASK {}")], "*/*")
        endpoint.close_connection()
    assert len(stub["requests"]) == 2


def test_digest_only_refuses_to_send_basic() -> None:
    from tests.remote.stubs import stub_server

    with stub_server(status=401) as stub:
        endpoint = SparqlEndpoint(stub["url"], ("robot", "pw"), timeout=5, auth_scheme="digest")
        with pytest.raises(StoreError, match="401"):
            endpoint.post([("query", "ASK {}")], "*/*")
    assert all("Authorization" not in h for h in stub["headers"])


@pytest.mark.parametrize("body", [
    b"[" * 100_000 + b"]" * 100_000,
    b'{"head": {"vars": ["x"]}, "results": {"bindings": [[1]]}, "boolean": [[]]}',
    b'{"results": {"bindings": [[1]]}}',
    b'"just text"',
    b"\xff\xfe not json",
], ids=["nested", "bindings-lists", "ask-lists", "string", "binary"])
def test_a_server_answering_nonsense_is_a_store_error(body: bytes) -> None:
    from tests.remote.stubs import stub_server

    with stub_server(status=200, body=body) as stub, pytest.raises(StoreError, match="server"):
        RemoteStore(stub["url"], outcomes=None)


def test_an_unknown_scheme_is_refused() -> None:
    with pytest.raises(StoreError, match="auto, basic or digest"):
        SparqlEndpoint("http://127.0.0.1:1/sparql", None, timeout=1, auth_scheme="ntlm")


@pytest.mark.server
@pytest.mark.virtuoso
def test_virtuoso_sparql_auth_with_digest(virtuoso_server: VirtuosoServer,
                                          validator: Validator) -> None:
    virtuoso_server.reset()
    url = virtuoso_server.auth_url
    store = RemoteStore(url, update_url=url, auth=(VIRTUOSO_USER, VIRTUOSO_PASSWORD),
                        skill_names=SKILLS)
    try:
        load_scene(store, read_scene_file(SCENES / "experiment1.yaml"), validator)
        assert {o.name for o in store.scene_objects()} == {"nut_1", "screw_1", "box_1"}
        assert store._query._digest is not None  # Virtuoso asked for Digest, and got it
    finally:
        store.close()
    with pytest.raises(StoreError, match="refused the request: 401"):
        RemoteStore(url, auth=(VIRTUOSO_USER, "not the password"), skill_names=SKILLS)


@pytest.mark.parametrize("body", [b"<a> <b> .", b"\xff\xfe<\x00", b'{"head": {}}'])
def test_a_construct_answer_that_is_not_n_triples_is_a_store_error(body: bytes) -> None:
    from semmem.memory.remote import _normalised

    with pytest.raises(StoreError, match="not N-Triples"):
        _normalised(body, "http://127.0.0.1:1/query")
