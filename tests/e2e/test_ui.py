"""The browser UI against `dmhub serve` with the demo loaded, in Chromium.

A supplier signs in, opens the demo wheel, creates a run, drops a CSV without units on it, fixes the
mapping (first refused: a torque unit on a force), sees the recording and its time series, zooms and sees
the viewer ask the server for the new window; the other supplier cannot see the demo wheel; the language
switch turns the labels Japanese (the top bar stays one line at 1280 px); API tokens; the audit log.
Screenshots (1280×800) go to tests/e2e/artifacts/.
"""

from __future__ import annotations

import base64
import json
import re
from pathlib import Path
from typing import Any

import numpy as np
import pytest

DEMO_WHEEL = "RW-M demo wheel"
DEMO_PROJECT = "DEMO-SAT"


def unitless_csv(n: int = 6000, fs: float = 1000.0) -> bytes:
    """A CSV whose header names no units ("time,ch1,ch2"): the server asks for a channel mapping."""
    t = np.arange(n) / fs
    ch1 = 0.01 * np.sin(2 * np.pi * 50 * t) + 0.002 * np.sin(2 * np.pi * 3 * t)
    ch2 = 20.0 * np.cos(2 * np.pi * 120 * t)  # in mN: mapped as such, stored as 0.02 N
    lines = ["time,ch1,ch2"] + [f"{a:.6f},{b:.6g},{c:.6g}" for a, b, c in zip(t, ch1, ch2, strict=True)]
    return ("\n".join(lines) + "\n").encode()


def sign_in(page: Any, url: str, email: str, password: str) -> None:
    page.goto(url + "/")
    page.get_by_label("Email").fill(email)
    page.get_by_label("Password").fill(password)
    page.get_by_role("button", name="Sign in").click()
    page.get_by_test_id("whoami").wait_for()


def api_session(browser: Any, url: str, email: str, password: str) -> tuple[Any, dict[str, str]]:
    """A browser context signed in through the API (for setting up and looking things up)."""
    ctx = browser.new_context()
    r = ctx.request.post(url + "/api/v1/auth/sign-in", data={"email": email, "password": password})
    assert r.ok, r.text()
    return ctx, {"X-CSRF-Token": r.json()["csrf_token"]}


def demo_ids(browser: Any, url: str, email: str, password: str) -> dict[str, str]:
    ctx, _ = api_session(browser, url, email, password)
    try:
        project = next(
            p for p in ctx.request.get(url + "/api/v1/projects").json()["items"] if p["name"] == DEMO_PROJECT
        )
        base = f"{url}/api/v1/projects/{project['id']}"
        wheel = next(
            e for e in ctx.request.get(base + "/equipment").json()["items"] if e["name"] == DEMO_WHEEL
        )
        campaign = ctx.request.get(f"{base}/equipment/{wheel['id']}/campaigns").json()["items"][0]
        return {"project_id": project["id"], "equipment_id": wheel["id"], "campaign_id": campaign["id"]}
    finally:
        ctx.close()


def drop_file(page: Any, name: str, content: bytes) -> None:
    """Drop a file on the upload zone the way a browser does (a DataTransfer with a File)."""
    page.evaluate(
        """([name, b64]) => {
            const bytes = Uint8Array.from(atob(b64), (c) => c.charCodeAt(0));
            const dt = new DataTransfer();
            dt.items.add(new File([bytes], name, { type: "text/csv" }));
            const zone = document.querySelector("[data-testid=dropzone]");
            for (const type of ["dragenter", "dragover", "drop"]) {
                zone.dispatchEvent(new DragEvent(type, { bubbles: true, cancelable: true, dataTransfer: dt }));
            }
        }""",
        [name, base64.b64encode(content).decode()],
    )


def topbar_fits_one_line(page: Any) -> bool:
    """Every item of the top bar (brand, links, language, name and role, sign out) on one line, and none
    cut off at the right edge."""
    return bool(
        page.evaluate(
            """(() => {
            const bar = document.querySelector('header.topbar');
            const items = [...bar.querySelectorAll('.brand, .topnav > a, .topbar-right > *')]
                .map((el) => el.getBoundingClientRect());
            const band = Math.min(...items.map((r) => r.bottom)) - Math.max(...items.map((r) => r.top));
            return items.length >= 6 && band > 0 && bar.scrollWidth <= bar.clientWidth
                && items.every((r) => r.right <= window.innerWidth);
        })()"""
        )
    )


def wait_for_plot(page: Any, renders: int = 1) -> None:
    page.wait_for_function(
        f"() => Number(document.querySelector('[data-testid=timeseries-plot]')?.dataset.rendered ?? 0) >= {renders}"
    )


def test_supplier_uploads_maps_and_zooms(  # type: ignore[no-untyped-def]
    live_server: str, page, artifacts: Path, demo_accounts
) -> None:
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    email, password = demo_accounts["supplier_a"]
    page.goto(live_server + "/")
    page.get_by_role("heading", name="Sign in").wait_for()
    page.screenshot(path=str(artifacts / "signin.png"))
    sign_in(page, live_server, email, password)
    assert "Supplier" in page.get_by_test_id("role").text_content()
    page.screenshot(path=str(artifacts / "projects.png"))

    page.get_by_role("link", name=DEMO_PROJECT).click()
    table = page.get_by_test_id("equipment-table")
    table.wait_for()
    # the demo wheel's row: its newest model with its version and state, and the latest compliance verdict
    # (the live server is shared by the e2e modules, so which model and verdict are newest depends on them)
    wheel_row = table.locator("tr", has=page.get_by_role("link", name=DEMO_WHEEL))
    wheel_row.get_by_test_id("latest-verdict").locator("[data-verdict]").first.wait_for()
    state = wheel_row.get_by_test_id("model-state").text_content() or ""
    assert re.search(r"v\d+", state) and "no model yet" not in state, state
    page.screenshot(path=str(artifacts / "dashboard.png"))

    page.get_by_role("link", name=DEMO_WHEEL).click()
    page.get_by_role("heading", name=DEMO_WHEEL).wait_for()
    assert "\u22126,000 … 6,000\u00a0rpm" in page.get_by_test_id("wheel-properties").text_content()
    assert "15\u00a0deg" in page.get_by_test_id("bearing").text_content()
    page.get_by_test_id("runs-table").first.wait_for()
    page.screenshot(path=str(artifacts / "equipment.png"), full_page=True)

    # A new run in the demo campaign, at 2222 rpm with the background before it.
    page.get_by_role("button", name="New run").click()
    form = page.get_by_test_id("run-form")
    form.get_by_label("Run", exact=True).fill("e2e 2222 rpm")
    form.get_by_label("Speed [rpm]").fill("2222")
    form.get_by_label("Direction").select_option("cw")
    form.get_by_label("Sample rate [Hz]").fill("1000")
    form.get_by_label("Background before").select_option(label="background before")
    form.get_by_role("button", name="Create run").click()
    page.get_by_role("heading", name="e2e 2222 rpm").wait_for()
    assert "2,222\u00a0rpm" in page.get_by_test_id("run-properties").text_content()
    assert page.get_by_test_id("no-recordings").is_visible()

    # Drop a CSV without units: after the resumable upload, the server asks for the mapping.
    requests: list[str] = []
    page.on("request", lambda r: requests.append(f"{r.method} {r.url}"))
    drop_file(page, "raw-2222rpm.csv", unitless_csv())
    mapping = page.get_by_test_id("mapping-step")
    mapping.wait_for()
    assert any(re.search(r"POST .*/runs/[^/]+/uploads$", r) for r in requests)
    assert any(re.search(r"PUT .*/uploads/[^/]+/content$", r) for r in requests)
    assert "Time column: time" in mapping.text_content()
    page.screenshot(path=str(artifacts / "mapping.png"), full_page=True)

    # A torque unit on a force is refused, and the refusal is shown on that channel's row.
    page.get_by_label("Name of ch1").fill("Fx")
    page.get_by_label("Quantity of ch1").select_option("force")
    page.get_by_label("Unit of ch1").fill("N m")
    page.get_by_label("Axis of ch1").select_option("x")
    page.get_by_label("Name of ch2").fill("Fz")
    page.get_by_label("Unit of ch2").fill("mN")
    page.get_by_label("Axis of ch2").select_option("z")
    page.get_by_role("button", name="Store the recording with this mapping").click()
    row_error = page.get_by_test_id("mapping-error-ch1")
    row_error.wait_for()
    assert row_error.text_content() == "This unit does not measure the chosen quantity."
    assert "measures torque" in page.get_by_test_id("mapping-reason").text_content()
    assert page.get_by_label("Unit of ch1").get_attribute("aria-invalid") == "true"
    page.screenshot(path=str(artifacts / "mapping-error.png"), full_page=True)

    # Fixed: the refused upload waited on the server (unit_mismatch keeps it), so it is stored at once.
    page.get_by_label("Unit of ch1").fill("N")
    page.get_by_role("button", name="Store the recording with this mapping").click()
    page.get_by_test_id("upload-done").wait_for()
    recordings = page.get_by_test_id("recordings-table")
    recordings.wait_for()
    text = recordings.text_content()
    assert "raw-2222rpm.csv" in text and "Fx [N], Fz [N]" in text
    page.screenshot(path=str(artifacts / "run.png"), full_page=True)

    # The recording, its channels and its time series.
    recordings.get_by_role("link", name="raw-2222rpm.csv").click()
    page.get_by_role("heading", name="raw-2222rpm.csv").wait_for()
    channels = page.get_by_test_id("channels-table").text_content()
    assert "mN" in channels and "0.001" in channels
    props = page.get_by_test_id("recording-properties").text_content()
    assert "1,000\u00a0Hz" in props and "6\u00a0s" in props
    wait_for_plot(page)
    assert page.locator("[data-testid=timeseries-plot] .scatterlayer .trace").count() == 2
    status = page.get_by_test_id("preview-status")
    assert "server requests: 1" in status.text_content()
    page.screenshot(path=str(artifacts / "recording.png"), full_page=True)

    # Zoom by dragging over the plot: the viewer asks the server for the new window, decimated.
    box = page.locator("[data-testid=timeseries-plot] .nsewdrag").first.bounding_box()
    assert box is not None
    y = box["y"] + box["height"] / 2
    with page.expect_request(lambda r: "/figure?" in r.url and "t_start_s=" in r.url) as zoomed:
        page.mouse.move(box["x"] + box["width"] * 0.30, y)
        page.mouse.down()
        page.mouse.move(box["x"] + box["width"] * 0.40, y + 2, steps=5)
        page.mouse.move(box["x"] + box["width"] * 0.45, y + 3, steps=5)
        page.mouse.up()
    query = zoomed.value.url.split("?", 1)[1]
    params = dict(p.split("=", 1) for p in query.split("&"))
    t_start, t_end = float(params["t_start_s"]), float(params["t_end_s"])
    assert 1.2 < t_start < t_end < 3.3 and t_end - t_start < 1.5
    assert 200 <= int(params["max_points"]) <= 20000
    page.wait_for_function(
        "() => document.querySelector('[data-testid=preview-status]').textContent.includes('server requests: 2')"
    )
    wait_for_plot(page, renders=2)
    shown = page.get_by_test_id("preview-status").text_content()
    assert "per channel" in shown
    # The server's figure of the new window: its time axis held where the user put it, units on the axes.
    drawn = page.evaluate(
        """(() => { const gd = document.querySelector('[data-testid=timeseries-plot]');
            return { range: gd.layout.xaxis.range, kind: gd.layout.meta.kind, window: gd.layout.meta.time_range_s,
                     x: gd.layout.xaxis.title.text, y: gd.layout.yaxis.title.text }; })()"""
    )
    assert drawn["kind"] == "timeseries" and drawn["range"] == [t_start, t_end]
    assert t_start <= drawn["window"][0] < drawn["window"][1] <= t_end
    assert drawn["x"] == "Time [s]" and drawn["y"] == "Force [N]"
    page.screenshot(path=str(artifacts / "recording-zoomed.png"), full_page=True)
    assert errors == []


def test_other_supplier_cannot_see_the_demo_wheel(  # type: ignore[no-untyped-def]
    live_server: str, browser, page, artifacts: Path, demo_accounts
) -> None:
    ids = demo_ids(browser, live_server, *demo_accounts["supplier_a"])
    sign_in(page, live_server, *demo_accounts["supplier_b"])
    page.get_by_role("link", name=DEMO_PROJECT).click()
    # supplier B sees its own equipment only (the budget demo's cryocooler), never supplier A's wheel
    page.get_by_test_id("equipment-table").get_by_text("CC-1 demo cryocooler").wait_for()
    assert page.get_by_text(DEMO_WHEEL).count() == 0
    # Not even by its address: the answer is the same "not found" as for an id that does not exist.
    page.goto(f"{live_server}/projects/{ids['project_id']}/equipment/{ids['equipment_id']}")
    problem = page.get_by_test_id("problem")
    problem.wait_for()
    assert "Not found" in problem.text_content()
    assert page.get_by_text(DEMO_WHEEL).count() == 0
    page.screenshot(path=str(artifacts / "supplier-b.png"))


JA_VERSION_STATES = ("下書き", "提出済み", "レビュー中", "承認済み", "修正依頼", "取り下げ", "旧承認版")


def test_language_switch_to_japanese(  # type: ignore[no-untyped-def]
    live_server: str, browser, page, artifacts: Path, demo_accounts
) -> None:
    ids = demo_ids(browser, live_server, *demo_accounts["supplier_a"])
    sign_in(page, live_server, *demo_accounts["reviewer"])
    page.goto(f"{live_server}/projects/{ids['project_id']}")
    page.get_by_role("heading", name="Equipment").wait_for()
    # A reviewer's top bar (five links, language, name with role and organisation, sign out) is one line
    # at 1280 px, in English and in Japanese.
    nav = page.get_by_role("navigation", name="Main")
    for link in ("Projects", "Inbox", "Audit log", "API tokens", "API documentation"):
        assert nav.get_by_role("link", name=link, exact=True).is_visible()
    assert page.get_by_role("button", name="Sign out").is_visible()
    assert topbar_fits_one_line(page)
    page.screenshot(path=str(artifacts / "dashboard-reviewer-1280.png"))
    page.get_by_test_id("language").select_option("ja")
    page.get_by_role("heading", name="機器").wait_for()
    assert topbar_fits_one_line(page)
    header = page.get_by_test_id("equipment-table").locator("thead").text_content()
    assert "擾乱モデル" in header and "適合判定" in header and "製造番号" in header
    states = page.get_by_test_id("model-state").first.text_content() or ""
    assert any(s in states for s in JA_VERSION_STATES), states  # the version state badge is in Japanese
    assert page.get_by_role("link", name="監査ログ").first.is_visible()
    assert "レビュア" in page.get_by_test_id("role").text_content()
    assert page.evaluate("document.documentElement.lang") == "ja"
    page.screenshot(path=str(artifacts / "dashboard-ja.png"))
    # The choice is kept.
    page.goto(f"{live_server}/projects/{ids['project_id']}/equipment/{ids['equipment_id']}")
    page.get_by_role("heading", name="試験キャンペーン").wait_for()
    assert "ホイール回転数範囲" in page.get_by_test_id("wheel-properties").text_content()
    assert "バックグラウンドノイズ" in page.get_by_test_id("runs-table").first.text_content()
    page.screenshot(path=str(artifacts / "equipment-ja.png"), full_page=True)


def test_api_tokens_created_once_and_revoked(  # type: ignore[no-untyped-def]
    live_server: str, browser, artifacts: Path, demo_accounts
) -> None:
    context = browser.new_context(viewport={"width": 1280, "height": 800})
    context.grant_permissions(["clipboard-read", "clipboard-write"], origin=live_server)
    page = context.new_page()
    try:
        sign_in(page, live_server, *demo_accounts["viewer"])
        page.get_by_role("link", name="API tokens").click()
        page.get_by_role("heading", name="API tokens", exact=True).wait_for()
        page.get_by_label("Name").fill("e2e pipeline")
        page.get_by_label("Scope").select_option("read")
        page.get_by_label("Expires in [days]").fill("30")
        page.get_by_role("button", name="Create token").click()
        secret_box = page.get_by_test_id("token-secret")
        secret_box.wait_for()
        secret = page.locator("#token-secret").input_value()
        assert secret.startswith("dmh_") and len(secret) > 40
        page.get_by_role("button", name="Copy").click()
        page.get_by_role("button", name="Copied").wait_for()
        assert page.evaluate("navigator.clipboard.readText()") == secret
        page.screenshot(path=str(artifacts / "tokens.png"), full_page=True)
        # The secret works as a bearer token, read only.
        r = context.request.get(live_server + "/api/v1/me", headers={"Authorization": f"Bearer {secret}"})
        assert r.ok and r.json()["email"] == demo_accounts["viewer"][0]
        # Shown once: after "I have stored it" (or a reload) it is gone from the page.
        page.get_by_role("button", name="I have stored it").click()
        assert page.locator("#token-secret").count() == 0
        row = page.get_by_test_id("tokens-table").locator("tr", has_text="e2e pipeline")
        row.get_by_role("button", name="Revoke e2e pipeline").click()
        row.get_by_text("revoked").wait_for()
        r = context.request.get(live_server + "/api/v1/me", headers={"Authorization": f"Bearer {secret}"})
        assert r.status == 401
    finally:
        context.close()


def test_audit_log_for_reviewers(  # type: ignore[no-untyped-def]
    live_server: str, browser, page, artifacts: Path, demo_accounts
) -> None:
    ids = demo_ids(browser, live_server, *demo_accounts["supplier_a"])
    # Something to find: supplier A creates a run through the API.
    ctx, csrf = api_session(browser, live_server, *demo_accounts["supplier_a"])
    try:
        r = ctx.request.post(
            f"{live_server}/api/v1/projects/{ids['project_id']}/campaigns/{ids['campaign_id']}/runs",
            data=json.dumps({"name": "audit e2e run", "condition": {"speed_rpm": 1234}}),
            headers={**csrf, "Content-Type": "application/json"},
        )
        assert r.status == 201, r.text()
    finally:
        ctx.close()

    sign_in(page, live_server, *demo_accounts["reviewer"])
    page.goto(f"{live_server}/projects/{ids['project_id']}/audit")
    page.get_by_test_id("audit-table").wait_for()
    page.get_by_label("Action").fill("run.")
    page.get_by_label("Actor").select_option(label="Alex Aster <supplier-a@demo.example>")
    page.get_by_role("button", name="Filter", exact=True).click()
    page.wait_for_function(
        "() => [...document.querySelectorAll('[data-testid=audit-table] tbody th')].every(th => th.textContent.startsWith('run.'))"
    )
    table = page.get_by_test_id("audit-table").text_content()
    assert "run.created" in table and "supplier-a@demo.example" in table
    assert "equipment." not in table
    page.screenshot(path=str(artifacts / "audit.png"), full_page=True)


@pytest.mark.parametrize("view", ["dashboard", "recording"])
def test_views_fit_full_hd(  # type: ignore[no-untyped-def]
    live_server: str, browser, artifacts: Path, demo_accounts, view: str
) -> None:
    """At 1920×1080 the views use the width and nothing overflows sideways."""
    ids = demo_ids(browser, live_server, *demo_accounts["supplier_a"])
    context = browser.new_context(viewport={"width": 1920, "height": 1080})
    page = context.new_page()
    try:
        sign_in(page, live_server, *demo_accounts["supplier_a"])
        if view == "dashboard":
            page.goto(f"{live_server}/projects/{ids['project_id']}")
            page.get_by_test_id("equipment-table").wait_for()
        else:
            base = f"{live_server}/api/v1/projects/{ids['project_id']}"
            runs = context.request.get(f"{base}/campaigns/{ids['campaign_id']}/runs").json()["items"]
            run = next(r for r in runs if r["name"] == "3000 rpm")
            rec = context.request.get(f"{base}/runs/{run['id']}/recordings").json()["items"][0]
            page.goto(f"{live_server}/projects/{ids['project_id']}/recordings/{rec['id']}")
            wait_for_plot(page)
            assert page.locator("[data-testid=timeseries-plot] .scatterlayer .trace").count() == 6
        assert page.evaluate("document.documentElement.scrollWidth <= window.innerWidth")
        assert topbar_fits_one_line(page)
        page.screenshot(path=str(artifacts / f"{view}-1920.png"))
    finally:
        context.close()
