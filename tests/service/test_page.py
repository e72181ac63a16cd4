"""The operator's page as HTTP sees it: its files come from the package with a strict content
security policy, ``GET /figure`` draws the figures (the page's JSON, SVG, PNG), the token
rules let a person open the page by its address, and another site's page cannot run an
instruction."""

from __future__ import annotations

import json
import shutil
from pathlib import Path

import pytest

from tests.conftest import SCENES
from tests.service.conftest import Service, start_service

needs_dot = pytest.mark.skipif(shutil.which("dot") is None,
                               reason="Graphviz's dot is not installed (scripts/setup.sh "
                                      "installs the system package 'graphviz')")
TOKEN = "a-token-of-at-least-sixteen-characters"


def load(service: Service, scene: Path) -> None:
    status, _, body = service.request("PUT", "/scene", raw=scene.read_bytes(),
                                      headers={"Content-Type": "application/yaml"})
    assert status == 200, body


def test_the_page_and_its_files_come_from_the_package_with_a_strict_policy(
        service: Service) -> None:
    status, headers, body = service.request("GET", "/")
    assert status == 200 and headers["content-type"].startswith("text/html")
    policy = headers["content-security-policy"]
    assert "script-src 'self';" in policy and "unsafe-inline" not in policy
    assert "connect-src 'self'" in policy and "frame-ancestors 'none'" in policy
    page = body.decode()
    assert 'src="/page/vendor/cytoscape.min.js"' in page and 'src="/page/app.js"' in page
    assert "https://" not in page  # nothing fetched from elsewhere
    for name, kind in (("app.js", "text/javascript"), ("style.css", "text/css"),
                       ("vendor/cytoscape.min.js", "text/javascript"),
                       ("vendor/cytoscape.LICENSE.txt", "text/plain")):
        status, headers, body = service.request("GET", f"/page/{name}")
        assert status == 200 and headers["content-type"].startswith(kind), name
        assert headers["x-content-type-options"] == "nosniff"
    status, _, body = service.request("GET", "/page/vendor/cytoscape.LICENSE.txt")
    assert b"Permission is hereby granted" in body  # the library's MIT licence, kept
    for bad in ("/page/nothing.js", "/page/..%2fcore.py", "/page/../static.py",
                "/page/app.py", "/page/vendor/../../http.py"):
        status, _, body = service.request("GET", bad)
        assert status == 404, (bad, status, body)


@needs_dot
def test_figures_are_drawn_for_the_page_and_as_pictures(service: Service) -> None:
    load(service, SCENES / "experiment1.yaml")
    figure = service.json("GET", "/figure")
    assert figure["laid_out"] is True
    nodes = {n["id"]: n for n in figure["nodes"]}
    assert nodes["obj:nut_1"]["data"]["color"] == "green"
    assert {"x", "y", "width", "height"} <= set(nodes["type:Nut"])
    assert "nut_1" in nodes["type:Nut"]["data"]["instances"]
    assert "pick_nut" in nodes["type:Nut"]["data"]["actions"]
    assert {"source": "obj:nut_1", "target": "type:Nut", "kind": "instance-of"}.items() <= \
        next(e for e in figure["edges"] if e["source"] == "obj:nut_1"
             and e["kind"] == "instance-of").items()
    assert figure["colors"]["green"].startswith("#")
    status, headers, svg = service.request("GET", "/figure?view=prior&format=svg")
    assert status == 200 and headers["content-type"] == "image/svg+xml"
    assert b">pick_nut</text>" in svg
    status, headers, png = service.request("GET", "/figure?view=scene&format=png")
    assert status == 200 and png[:4] == b"\x89PNG"
    status, _, body = service.request("GET", "/figure?type=nutt")
    error = json.loads(body)
    assert status == 400 and error["error"] == "UnknownTermError"
    assert "unknown type 'nutt'" in error["message"]
    status, _, body = service.request("GET", "/figure?view=everything")
    assert status == 400 and json.loads(body)["error"] == "BadRequest"
    status, _, body = service.request("GET", "/figure?episode=ep_none")
    assert status == 400 and "no episode 'ep_none'" in json.loads(body)["message"]


def test_the_pages_own_origin_may_run_an_instruction_another_sites_may_not(
        service: Service) -> None:
    load(service, SCENES / "experiment1.yaml")
    own = f"http://127.0.0.1:{service.port}"
    body = {"instruction": "pick the green nut"}
    for headers in ({"Origin": "http://evil.example"},
                    {"Origin": "null"},
                    {"Origin": f"http://localhost:{service.port + 1}"},
                    {"Sec-Fetch-Site": "cross-site"},
                    {"Sec-Fetch-Site": "same-site", "Origin": own}):
        status, _, answer = service.request("POST", "/run", body, headers=headers)
        assert status == 403 and json.loads(answer)["error"] == "CrossOriginRefused", headers
    assert service.json("GET", "/history")["episodes"] == []  # nothing ran
    status, _, answer = service.request("POST", "/run", body, headers={
        "Origin": own, "Sec-Fetch-Site": "same-origin"})
    assert status == 200 and json.loads(answer)["status"] == "done"


def test_with_a_token_the_page_opens_by_its_address_and_its_files_need_none(
        tmp_path: Path) -> None:
    srv = start_service(tmp_path, "--token", TOKEN)
    try:
        assert srv.request("GET", "/")[0] == 401
        assert srv.request("GET", "/?token=wrong-token-of-enough-length")[0] == 401
        assert srv.request("GET", f"/?token={TOKEN}")[0] == 200
        assert srv.request("GET", "/page/app.js")[0] == 200  # the same for everyone
        assert srv.request("POST", "/page/app.js")[0] == 401  # only reading them
        assert srv.request("GET", f"/figure?token={TOKEN}")[0] == 401  # a header there
        assert srv.request("GET", "/figure", headers={
            "Authorization": f"Bearer {TOKEN}"})[0] == 200  # JSON, with or without Graphviz
        assert srv.request("GET", "/scene", headers={"Authorization": f"Bearer {TOKEN}"})[0] \
            == 200
    finally:
        srv.stop()
