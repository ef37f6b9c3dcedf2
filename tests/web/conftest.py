"""A real browser on the real service: uvicorn in a subprocess on a free port, Playwright
driving Debian's chromium (``executable_path``; Playwright's own browser download is not
used).  Every page records console errors and any request that would leave 127.0.0.1
(such a request is aborted), and the test fails on either."""

from __future__ import annotations

import os
import re
import shutil
import signal
import socket
import subprocess
import sys
import time
import urllib.request
from pathlib import Path
from urllib.parse import urlsplit

import pytest
from playwright import sync_api as playwright_api

SCREENSHOTS = Path(__file__).resolve().parents[2] / "build" / "screenshots"
DESKTOP = {"width": 1280, "height": 800}
NARROW = {"width": 390, "height": 844}


def chromium_path() -> str:
    path = os.environ.get("ADVCOORD_CHROMIUM") or shutil.which("chromium") or shutil.which("chromium-browser")
    if not path:
        pytest.fail(
            "the browser tests need Debian's chromium: `make test` installs it (apt-get install chromium), "
            "or set ADVCOORD_CHROMIUM to a Chromium binary"
        )
    return path


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="session")
def server(tmp_path_factory):
    """The service as a user runs it (`make serve`), on its own store."""
    port = _free_port()
    store = tmp_path_factory.mktemp("web") / "jobs.sqlite3"
    env = {
        **os.environ,
        "ADVCOORD_JOB_STORE": str(store),
        "ADVCOORD_WORKERS": "2",
        "ADVCOORD_DASK_WORKERS": "1",
        "ADVCOORD_JOB_BATCH_S": "0.01",
    }
    proc = subprocess.Popen(
        [sys.executable, "-m", "uvicorn", "app.main:app", "--host", "127.0.0.1", "--port", str(port)],
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
    )
    base = f"http://127.0.0.1:{port}"
    deadline = time.monotonic() + 120
    while True:
        assert proc.poll() is None, "the server exited"
        try:
            with urllib.request.urlopen(f"{base}/readyz", timeout=5) as r:
                if r.status == 200:
                    break
        except OSError:
            pass
        assert time.monotonic() < deadline, "the server did not start"
        time.sleep(0.2)
    yield base
    os.killpg(proc.pid, signal.SIGTERM)
    try:
        proc.wait(20)
    except subprocess.TimeoutExpired:
        os.killpg(proc.pid, signal.SIGKILL)
        proc.wait(10)


@pytest.fixture(scope="session")
def browser():
    with playwright_api.sync_playwright() as p:
        b = p.chromium.launch(executable_path=chromium_path(), args=["--no-sandbox", "--disable-gpu"])
        yield b
        b.close()


class Watch:
    """Console errors, page errors and requests that left (or tried to leave) 127.0.0.1."""

    def __init__(self):
        self.errors: list[str] = []
        self.outside: list[str] = []
        self.requests: list[str] = []
        self.allow_client_errors = False  # a test that sends bad input on purpose expects 4xx answers

    def console(self, message) -> None:
        text = message.text
        if message.type != "error":
            return
        if self.allow_client_errors and re.match(r"Failed to load resource: .* status of 4\d\d", text):
            return
        self.errors.append(text)


def _open(browser, server, viewport):
    context = browser.new_context(viewport=viewport, base_url=server)
    watch = Watch()

    def guard(route):
        url = route.request.url
        watch.requests.append(url)
        if urlsplit(url).hostname != "127.0.0.1" and not url.startswith("data:"):
            watch.outside.append(url)
            return route.abort()
        return route.continue_()

    context.route("**/*", guard)
    page = context.new_page()
    page.on("console", watch.console)
    page.on("pageerror", lambda e: watch.errors.append(f"page error: {e}"))
    page.watch = watch
    return context, page


@pytest.fixture
def page(browser, server):
    context, page = _open(browser, server, DESKTOP)
    yield page
    context.close()
    assert page.watch.errors == [], page.watch.errors
    assert page.watch.outside == [], page.watch.outside


@pytest.fixture
def narrow_page(browser, server):
    context, page = _open(browser, server, NARROW)
    yield page
    context.close()
    assert page.watch.errors == [] and page.watch.outside == []


@pytest.fixture(scope="session")
def screenshots():
    SCREENSHOTS.mkdir(parents=True, exist_ok=True)
    return SCREENSHOTS
