"""A real browser for the operator page's tests: Debian's headless Chromium driven by
Selenium through Debian's chromium-driver (``scripts/setup.sh`` installs both). Tests skip,
saying why, where either is missing. Screenshots are kept as test artefacts in
``$SEMMEM_ARTEFACTS`` (default: ``.artefacts/browser`` in the checkout)."""

from __future__ import annotations

import os
import shutil
import tempfile
import time
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import pytest

webdriver = pytest.importorskip("selenium.webdriver", reason="the browser tests need selenium "
                                "(pip install -e '.[dev]')")
from selenium.webdriver.chrome.service import Service as DriverService  # noqa: E402
from selenium.webdriver.remote.webdriver import WebDriver  # noqa: E402

ROOT = Path(__file__).resolve().parents[2]
ARTEFACTS = Path(os.environ.get("SEMMEM_ARTEFACTS", ROOT / ".artefacts")) / "browser"


def _program(*names: str) -> str | None:
    for name in names:
        found = shutil.which(name)
        if found:
            return found
    return None


CHROMIUM = _program("chromium", "chromium-browser")
DRIVER = _program("chromedriver", "chromium-driver")


@pytest.fixture
def open_page() -> Iterator[Callable[[str], WebDriver]]:
    """Opens a page in a fresh headless Chromium (each its own browser); all closed after.
    The driver and the browser keep their temporary folders in a folder of their own (TMPDIR),
    removed after, so that none is left in /tmp. Not the test's ``tmp_path``: Chromium puts a
    Unix socket in it, and under pytest-xdist that path passes the 107 bytes a socket's path
    may have (the browser then exits at once: "session not created")."""
    if CHROMIUM is None or DRIVER is None:
        pytest.skip("headless Chromium and its driver are not installed (Debian: apt-get "
                    "install chromium chromium-driver; scripts/setup.sh does it as root)")
    drivers: list[WebDriver] = []
    scratch = tempfile.mkdtemp(prefix="semmem-browser-")

    def open_one(url: str) -> WebDriver:
        options = webdriver.ChromeOptions()
        options.binary_location = CHROMIUM
        for argument in ("--headless=new", "--no-sandbox", "--disable-dev-shm-usage",
                         "--window-size=1600,1800", "--disable-gpu",
                         "--disable-background-timer-throttling",
                         "--disable-renderer-backgrounding"):
            options.add_argument(argument)
        options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
        service = DriverService(DRIVER, env={**os.environ, "TMPDIR": scratch})
        driver = webdriver.Chrome(service=service, options=options)
        drivers.append(driver)
        driver.get(url)
        return driver

    try:
        yield open_one
    finally:
        for driver in drivers:
            driver.quit()
        shutil.rmtree(scratch, ignore_errors=True)


def screenshot(driver: WebDriver, name: str) -> Path:
    """Keep a screenshot of the page as a test artefact."""
    ARTEFACTS.mkdir(parents=True, exist_ok=True)
    path = ARTEFACTS / f"{name}.png"
    driver.save_screenshot(str(path))
    return path


def wait_for(driver: WebDriver, script: str, timeout: float = 30.0, *args: Any) -> Any:
    """Run ``script`` (JavaScript returning a value) until it returns something truthy."""
    deadline = time.monotonic() + timeout
    value = None
    while time.monotonic() < deadline:
        value = driver.execute_script(script, *args)
        if value:
            return value
        time.sleep(0.05)
    logs = [e["message"] for e in driver.get_log("browser")]
    raise AssertionError(f"waited {timeout} s for: {script}\n(last value {value!r}; "
                         f"console: {logs[-10:]})")


def console_errors(driver: WebDriver) -> list[str]:
    """What the page's console reported as errors: script errors and violations of its
    security policy (not the HTTP errors the service answers bad input with)."""
    return [e["message"] for e in driver.get_log("browser")
            if e["level"] == "SEVERE" and e.get("source") != "network"]
