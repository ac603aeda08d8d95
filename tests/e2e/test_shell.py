"""The UI shell loads in Chromium from `dmhub serve` and shows the server's readiness."""

from __future__ import annotations

from pathlib import Path


def test_shell_loads_and_reports_ready(live_server: str, page, artifacts: Path) -> None:  # type: ignore[no-untyped-def]
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    page.goto(live_server + "/")
    status = page.get_by_test_id("readiness")
    status.wait_for()
    page.wait_for_function(
        "() => document.querySelector('[data-testid=readiness]').textContent.includes('ready')"
    )
    assert status.text_content().startswith("All systems ready")
    assert page.title() == "Disturbance Model Hub"
    assert page.get_by_role("link", name="API documentation").get_attribute("href") == "/api/docs"
    page.screenshot(path=str(artifacts / "shell.png"), full_page=True)
    assert errors == []


def test_api_docs_page_loads(live_server: str, page) -> None:  # type: ignore[no-untyped-def]
    resp = page.goto(live_server + "/api/docs")
    assert resp is not None and resp.status == 200
    assert "Disturbance Model Hub API" in page.content() or page.title()
