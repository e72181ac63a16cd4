"""The operator's page in a real browser (headless Chromium), served by a real ``semmem
serve``: Experiment 3 given from the page, the robot's question answered by clicking, the new
type appearing in the graph and the object changing type in the scene view; two pages seeing
each other's changes within a second; bad input shown as text; another site's page refused.

Screenshots of each step are kept as artefacts (``tests/browser/conftest.py``)."""

from __future__ import annotations

import http.server
import threading
import time
from collections.abc import Callable, Iterator
from functools import partial
from pathlib import Path

import pytest
from selenium.webdriver.common.by import By
from selenium.webdriver.remote.webdriver import WebDriver

from tests.browser.conftest import console_errors, screenshot, wait_for
from tests.conftest import SCENES, fresh_server
from tests.service.conftest import Service, start_service

pytestmark = pytest.mark.slow  # browsers and a service: in make test-all and CI
OpenPage = Callable[[str], WebDriver]
FRESH = 1.0  # seconds within which a page shows another's change


@pytest.fixture(params=["embedded", pytest.param("oxigraph", marks=pytest.mark.server)])
def served(request: pytest.FixtureRequest, tmp_path: Path) -> Iterator[Service]:
    """``semmem serve`` on an embedded memory, or on a cell of a SPARQL server."""
    if request.param == "embedded":
        srv = start_service(tmp_path)
    else:
        sparql = fresh_server(request, "oxigraph")
        srv = start_service(tmp_path, "--store", sparql.query_url, "--update-url",
                            sparql.update_url, "--cell", "page", embedded=False)
    yield srv
    srv.stop()


def load(service: Service, scene: str | Path) -> None:
    text = scene.read_bytes() if isinstance(scene, Path) else scene.encode()
    status, _, body = service.request("PUT", "/scene", raw=text,
                                      headers={"Content-Type": "application/yaml"})
    assert status == 200, body


def ready(driver: WebDriver) -> None:
    wait_for(driver, "return window.semmem && window.semmem.cy && "
                     "document.getElementById('connection').dataset.state === 'live' && "
                     "window.semmem.changes.some(c => c.kind === 'figure')")


def scene_type(driver: WebDriver, name: str) -> str | None:
    return driver.execute_script(
        "const g = document.querySelector(`#scene-view g.object[data-name='${arguments[0]}']`);"
        " return g ? g.dataset.type : null;", name)


def graph_has(driver: WebDriver, node: str) -> bool:
    return bool(driver.execute_script(
        "return window.semmem.cy.getElementById(arguments[0]).length > 0", node))


def test_experiment3_from_the_page_question_clicked_new_type_in_graph_and_scene(
        served: Service, open_page: OpenPage) -> None:
    load(served, SCENES / "experiment3.yaml")
    page = open_page(served.url + "/")
    other = open_page(served.url + "/")  # a second operator's page on the same memory
    ready(page)
    ready(other)
    assert scene_type(page, "new_obj_1") == "NewObject"
    assert not graph_has(page, "type:Sprocket")
    screenshot(page, "1-experiment3-table")

    page.find_element(By.ID, "instruction").send_keys("YuMi, pick the new object!")
    page.find_element(By.ID, "run").click()
    question = wait_for(page, "const q = document.querySelector('#questions .question');"
                              " return q && q.textContent;")
    assert "I see an object I do not know (new_obj_1)" in question
    proposals = [b.text for b in page.find_elements(By.CSS_SELECTOR, "#questions button.proposal")]
    assert proposals[:4] == ["Bolt", "Nut", "Screw", "Clip"]  # known types, best first
    wait_for(other, "return document.querySelector('#questions .question')")  # asked there too
    screenshot(page, "2-what-is-it")

    answer = page.find_element(By.CSS_SELECTOR, "#questions input.free-answer")
    answer.send_keys("sprocket is a part")
    answer.submit()
    # the next question: which action; answered by clicking a proposal on the other page
    button = wait_for(other, "return [...document.querySelectorAll('#questions "
                             "button.proposal')].find(b => b.textContent === 'pick_nut')")
    screenshot(other, "3-which-action")
    button.click()

    status = wait_for(page, "const s = document.querySelector('#result .status');"
                            " return s && s.textContent;", 60)
    assert status == "done"
    assert "learned: new type Sprocket ('sprocket'), a kind of Part" in \
        page.find_element(By.ID, "result").text
    for driver in (page, other):
        wait_for(driver, "return window.semmem.cy.getElementById('type:Sprocket').length > 0"
                         " && window.semmem.cy.getElementById('action:pick_sprocket').length > 0")
        wait_for(driver, "const g = document.querySelector("
                         "\"#scene-view g.object[data-name='new_obj_1']\"); "
                         "return g && g.dataset.type === 'Sprocket';")
        assert driver.execute_script("return document.querySelectorAll('#questions .question')"
                                     ".length") == 0
    # the new type's instances and actions, by a click on it in the graph
    page.execute_script("window.semmem.cy.getElementById('type:Sprocket').emit('tap')")
    details = wait_for(page, "const d = document.querySelector('#details dl[data-node="
                             "\"type:Sprocket\"]'); return d && d.textContent;")
    assert "new_obj_1" in details and "pick_sprocket" in details and "Part" in details
    history = wait_for(other, "const h = document.querySelector('#history li[data-kind="
                              "\"instruction\"]'); return h && h.textContent;")
    assert "done: \u201cYuMi, pick the new object!\u201d" in history
    screenshot(page, "4-sprocket-learned")
    screenshot(other, "4-sprocket-learned-other-page")
    assert console_errors(page) == []


def test_two_pages_see_each_others_changes_within_a_second(
        served: Service, open_page: OpenPage) -> None:
    load(served, SCENES / "experiment1.yaml")
    a, b = open_page(served.url + "/"), open_page(served.url + "/")
    ready(a)
    ready(b)
    before = len(b.execute_script("return window.semmem.changes"))
    a.find_element(By.ID, "instruction").send_keys("YuMi, pick the green nut!")
    a.find_element(By.ID, "run").click()
    done = wait_for(a, "return window.semmem.changes.find(c => c.kind === 'result')")
    seen = wait_for(b, "return window.semmem.changes.slice(arguments[0]).find("
                       "c => c.kind === 'history' && c.episodes === 1)", 30, before)
    print(f"history on the other page {seen['at'] - done['at']} ms after the run's result")
    assert seen["at"] - done["at"] < FRESH * 1000, (done, seen)
    assert "YuMi, pick the green nut!" in b.find_element(By.ID, "history").text

    # a change of the scene by another client: both pages redraw it, and the graph
    marks = [len(d.execute_script("return window.semmem.changes")) for d in (a, b)]
    moved = (SCENES / "experiment1.yaml").read_text() + \
        "  - {type: Washer, color: white, position: [0.5, -0.2, 0.001]}\n"
    sent = time.time() * 1000
    load(served, moved)
    for driver, mark in zip((a, b), marks, strict=True):
        scene = wait_for(driver, "return window.semmem.changes.slice(arguments[0]).find("
                                 "c => c.kind === 'scene' && c.count === 4)", 30, mark)
        figure = wait_for(driver, "return window.semmem.changes.slice(arguments[0]).find("
                                  "c => c.kind === 'figure' && "
                                  "window.semmem.cy.getElementById('obj:washer_1').length)",
                          30, mark)
        print(f"scene redrawn {scene['at'] - sent:.0f} ms, graph {figure['at'] - sent:.0f} ms "
              "after the scene was sent")
        assert scene["at"] - sent < FRESH * 1000, (sent, scene)
        assert figure["at"] - sent < FRESH * 1000, (sent, figure)
        assert scene_type(driver, "washer_1") == "Washer"
    screenshot(b, "5-two-pages-washer-added")


def test_bad_input_is_shown_as_text_and_the_page_goes_on(
        served: Service, open_page: OpenPage) -> None:
    label = '<img src=x onerror="window.hacked=1"><b>bold</b>'
    load(served, "objects:\n  - {type: Nut, color: green, position: [0.36, 0.1, 0.003], "
                 f"label: '{label}'}}\n")
    page = open_page(served.url + "/")
    ready(page)
    listed = page.find_element(By.CSS_SELECTOR, "#scene-list li").text
    assert label in listed  # the characters, as they are
    assert page.find_elements(By.CSS_SELECTOR, "#scene-list b, #scene-list img, "
                                               "#scene-view img") == []
    node = page.execute_script("return window.semmem.cy.getElementById('obj:nut_1')"
                               ".data('label')")
    assert label in node  # drawn on the canvas as text
    page.execute_script("window.semmem.cy.getElementById('obj:nut_1').emit('tap')")
    assert label in page.find_element(By.ID, "details").text

    # 200 KB of instruction: refused with the reason, nothing run
    page.execute_script("document.getElementById('instruction').value = 'pick the nut '"
                        ".repeat(16000)")
    page.find_element(By.ID, "run").click()
    refused = wait_for(page, "const e = document.querySelector('#result .error');"
                             " return e && e.textContent;")
    assert "the instruction has 208000 characters; at most 2000 are accepted" in refused
    # markup in an instruction: refused, and shown as text
    box = page.find_element(By.ID, "instruction")
    box.clear()
    box.send_keys('pick <img src=x onerror="window.hacked=1"> the nut')
    page.find_element(By.ID, "run").click()
    wait_for(page, "const e = document.querySelector('#result .error');"
                   " return e && e.textContent.includes(\"'<'\");")
    assert page.find_elements(By.CSS_SELECTOR, "#result img") == []
    # markup in an answer: not learned, the question asked again with it, as text
    load(served, (SCENES / "experiment3.yaml").read_text())
    box.clear()
    box.send_keys("YuMi, pick the new object!")
    page.find_element(By.ID, "run").click()
    wait_for(page, "return document.querySelector('#questions input.free-answer')")
    answer = page.find_element(By.CSS_SELECTOR, "#questions input.free-answer")
    answer.send_keys('<img src=x onerror="window.hacked=1"> is a part')
    answer.submit()
    again = wait_for(page, "const q = document.querySelector('#questions .question');"
                           " return q && q.textContent.includes('Not learned') && q.textContent;")
    assert "I did not understand '<img src=x onerror=\"window.hacked=1\"> is a part'" in again
    assert page.find_elements(By.CSS_SELECTOR, "#questions img") == []
    # and the page goes on: the object named a nut by a click, the nut picked
    wait_for(page, "return [...document.querySelectorAll('#questions button.proposal')]"
                   ".find(b => b.textContent === 'Nut')").click()
    wait_for(page, "const s = document.querySelector('#result .status');"
                   " return s && s.textContent === 'done';")
    assert page.execute_script("return window.hacked") is None
    screenshot(page, "6-bad-input-as-text")
    assert console_errors(page) == []


EVIL_PAGE = """<!doctype html><html><body><form id="f" method="post" enctype="text/plain"
action="SERVICE/run"><input name='{"instruction": "pick the green nut", "x": "' value='"}'>
</form><script>
window.outcome = "pending";
fetch("SERVICE/run", {method: "POST", mode: "no-cors", headers: {"Content-Type": "text/plain"},
  body: JSON.stringify({instruction: "pick the green nut"})})
  .then(() => { window.outcome = "sent"; }, () => { window.outcome = "failed"; });
</script></body></html>"""


def test_another_sites_page_cannot_run_an_instruction(
        served: Service, open_page: OpenPage, tmp_path: Path) -> None:
    load(served, SCENES / "experiment1.yaml")
    site = tmp_path / "site"
    site.mkdir()
    (site / "evil.html").write_text(EVIL_PAGE.replace("SERVICE", served.url))
    handler = partial(http.server.SimpleHTTPRequestHandler, directory=str(site))
    other = http.server.ThreadingHTTPServer(("127.0.0.1", 0), handler)
    thread = threading.Thread(target=other.serve_forever, daemon=True)
    thread.start()
    try:
        page = open_page(f"http://127.0.0.1:{other.server_address[1]}/evil.html")
        wait_for(page, "return window.outcome !== 'pending'")
        page.execute_script("document.getElementById('f').submit()")  # a form, too
        refusal = wait_for(page, "return location.pathname === '/run' && "
                                 "document.body.textContent;")
        assert "CrossOriginRefused" in refusal
        screenshot(page, "7-other-site-refused")
    finally:
        other.shutdown()
        other.server_close()
    assert served.json("GET", "/history")["episodes"] == []  # nothing was run
