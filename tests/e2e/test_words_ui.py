"""Words, language and layout in the browser (issue #19 items 5–7), in Japanese at 1280×800 and
1920×1080: a server figure drawn in Japanese (axis titles, legend), a run with a 200-character name
without spaces that truncates with its tooltip and leaves the page no wider than the window. Screenshots
go to tests/e2e/artifacts/words-*.png."""

from __future__ import annotations

from pathlib import Path
from typing import Any

import pytest

from tests.e2e.test_analysis_ui import (
    DEMO_PROJECT,
    DEMO_WHEEL,
    plot_json,
    run_analysis,
    sign_in,
    wait_rendered,
)

LONG_NAME = "Run" + "X" * 197  # 200 characters, no place to break


def _long_run(browser: Any, url: str, account: tuple[str, str]) -> tuple[str, str]:
    """A run named LONG_NAME in the demo wheel's campaign (through the API): (project id, run id)."""
    ctx = browser.new_context()
    try:
        r = ctx.request.post(url + "/api/v1/auth/sign-in", data={"email": account[0], "password": account[1]})
        assert r.ok, r.text()
        csrf = {"X-CSRF-Token": r.json()["csrf_token"]}
        project = next(
            p for p in ctx.request.get(url + "/api/v1/projects").json()["items"] if p["name"] == DEMO_PROJECT
        )
        base = f"{url}/api/v1/projects/{project['id']}"
        wheel = next(
            e for e in ctx.request.get(base + "/equipment").json()["items"] if e["name"] == DEMO_WHEEL
        )
        campaign = ctx.request.get(f"{base}/equipment/{wheel['id']}/campaigns").json()["items"][0]
        runs = ctx.request.get(f"{base}/campaigns/{campaign['id']}/runs").json()["items"]
        existing = next((x for x in runs if x["name"] == LONG_NAME), None)
        if existing is None:
            created = ctx.request.post(
                f"{base}/campaigns/{campaign['id']}/runs",
                data={"name": LONG_NAME, "condition": {"speed_rpm": 1234, "mode": "constant_speed"}},
                headers=csrf,
            )
            assert created.status == 201, created.text()
            existing = created.json()
        return project["id"], existing["id"]
    finally:
        ctx.close()


def _no_sideways_scroll(page: Any) -> None:
    widths = page.evaluate("[document.documentElement.scrollWidth, window.innerWidth]")
    assert widths[0] <= widths[1], f"the page is {widths[0]} px wide in a {widths[1]} px window"


@pytest.mark.parametrize(("width", "height"), [(1280, 800), (1920, 1080)])
def test_japanese_figures_and_long_names(  # type: ignore[no-untyped-def]
    live_server: str, browser, artifacts: Path, demo_accounts, width: int, height: int
) -> None:
    account = demo_accounts["supplier_a"]
    target = run_analysis(browser, live_server, account, "statistics", {"run_names": ["2000 rpm"]})
    project_id, run_id = _long_run(browser, live_server, account)
    context = browser.new_context(viewport={"width": width, "height": height})
    page = context.new_page()
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    figure_requests: list[str] = []
    page.on("request", lambda r: figure_requests.append(r.url) if "/figure" in r.url else None)
    try:
        sign_in(page, live_server, *account)
        page.evaluate("localStorage.setItem('dmhub.lang', 'ja')")
        # a server figure, drawn in Japanese
        page.goto(target)
        page.get_by_test_id("analysis-statistics").wait_for()
        wait_rendered(page, "statistics-plot")
        fig = plot_json(page, "statistics-plot")
        assert fig["layout"]["xaxis"]["title"]["text"] == "時間 [s]", fig["layout"]["xaxis"]
        names = {t["name"] for t in fig["data"] if t.get("name")}
        assert "平均" in names and "mean" not in names, names
        assert figure_requests and all("lang=ja" in u for u in figure_requests), figure_requests
        assert page.evaluate("document.documentElement.lang") == "ja"
        _no_sideways_scroll(page)
        page.screenshot(path=str(artifacts / f"words-figure-ja-{width}x{height}.png"), full_page=True)
        # a 200-character name without spaces: one line, cut, whole in the tooltip; the page keeps its width
        page.goto(f"{live_server}/projects/{project_id}/runs/{run_id}")
        name = page.get_by_test_id("run-name")
        name.wait_for()
        assert name.get_attribute("title") == LONG_NAME
        box = name.bounding_box()
        assert box is not None and box["width"] <= width, box
        assert page.evaluate(
            "(() => { const e = document.querySelector('[data-testid=run-name]'); return e.scrollWidth > e.clientWidth; })()"
        ), "the long name should be cut (it is wider than its box)"
        _no_sideways_scroll(page)
        page.screenshot(path=str(artifacts / f"words-long-name-ja-{width}x{height}.png"), full_page=True)
        # the runs table of the equipment keeps its columns in view
        page.get_by_role("navigation").get_by_role("link", name=DEMO_WHEEL).first.click()
        page.get_by_test_id("runs-table").first.wait_for()
        _no_sideways_scroll(page)
        page.screenshot(path=str(artifacts / f"words-runs-table-ja-{width}x{height}.png"), full_page=True)
        assert errors == []
    finally:
        context.close()
