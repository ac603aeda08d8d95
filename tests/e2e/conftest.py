"""Browser tests: a real `dmhub serve` on 127.0.0.1 and Debian's Chromium driven by Playwright.

Chromium is never downloaded (`playwright install` is not used): the tests drive /usr/bin/chromium
(or $BROWSER_PATH). Screenshots go to tests/e2e/artifacts/.

The app's Content-Security-Policy forbids eval: give ``page.wait_for_function`` a function
(``"() => document.querySelector(…)"``), never a bare expression, which Playwright evaluates with eval and
the page refuses ("Evaluating a string as JavaScript violates … 'unsafe-eval'"). ``page.evaluate`` is not
affected.
"""

from __future__ import annotations

import os
import shutil
import socket
import subprocess
import sys
import time
import urllib.request
from collections.abc import Iterator
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
ARTIFACTS = Path(__file__).resolve().parent / "artifacts"
CHROMIUM = os.environ.get("BROWSER_PATH") or shutil.which("chromium") or "/usr/bin/chromium"
CHROMIUM_ARGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--disable-quic",
    "--no-first-run",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
]


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    for item in items:
        if Path(str(item.fspath)).is_relative_to(Path(__file__).parent):
            item.add_marker(pytest.mark.e2e)


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


@pytest.fixture(scope="session")
def live_server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[str]:
    """A migrated `dmhub serve` process with the built frontend and the demo loaded, on a free loopback
    port."""
    if not (ROOT / "frontend" / "dist" / "index.html").is_file():
        pytest.fail(
            "frontend/dist is not built: run `make test` (it builds it) or `npm run build` in frontend/"
        )
    var = tmp_path_factory.mktemp("live")
    port = _free_port()
    env = {
        **os.environ,
        "DMHUB_VAR_DIR": str(var),
        "DMHUB_ENVIRONMENT": "test",
        "DMHUB_PORT": str(port),
        "DMHUB_HOST": "127.0.0.1",
        "DMHUB_JOB_BACKEND": "embedded",
    }
    env.pop("DMHUB_DATABASE_URL", None)
    dmhub = str(Path(sys.executable).with_name("dmhub"))
    subprocess.run([dmhub, "migrate"], env=env, check=True, capture_output=True)
    # The demo: one account per role (demo_accounts) and supplier A's demo wheel campaign.
    subprocess.run([dmhub, "demo"], env=env, check=True, capture_output=True)
    log = open(var / "server.log", "w")  # noqa: SIM115 - closed in the finally below
    proc = subprocess.Popen([dmhub, "serve"], env=env, stdout=log, stderr=subprocess.STDOUT)
    url = f"http://127.0.0.1:{port}"
    try:
        deadline = time.monotonic() + 30
        while True:
            try:
                with urllib.request.urlopen(f"{url}/healthz", timeout=1):
                    break
            except OSError:
                if proc.poll() is not None or time.monotonic() > deadline:
                    raise RuntimeError(
                        f"dmhub serve did not start: {(var / 'server.log').read_text()}"
                    ) from None
                time.sleep(0.2)
        yield url
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
        log.close()


@pytest.fixture(scope="session")
def demo_accounts() -> dict[str, tuple[str, str]]:
    """The demo logins loaded into the live server: account key → (email, password)."""
    from dmhub.demo.service import ACCOUNTS

    return {a.key: (a.email, a.password) for a in ACCOUNTS}


@pytest.fixture(scope="session")
def browser() -> Iterator[object]:
    if not Path(CHROMIUM).exists():
        pytest.skip(f"Chromium not found at {CHROMIUM} (apt-get install chromium; .ci/run installs it)")
    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw:
        b = pw.chromium.launch(executable_path=CHROMIUM, headless=True, args=CHROMIUM_ARGS)
        yield b
        b.close()


@pytest.fixture
def page(browser: object) -> Iterator[object]:
    context = browser.new_context(viewport={"width": 1280, "height": 800})  # type: ignore[attr-defined]
    p = context.new_page()
    yield p
    context.close()


@pytest.fixture(scope="session")
def artifacts() -> Path:
    ARTIFACTS.mkdir(parents=True, exist_ok=True)
    return ARTIFACTS
