"""The analysis part of the browser UI against `dmhub serve` with the demo loaded, in Chromium.

A supplier opens the demo's 2000 rpm run, opens "Analyse": a spectrum pre-filled with the wheel's defaults
(Kistler case: Hanning, 1 Hz, 50 %) with the run's own background runs and an S/N threshold; a refused
parameter (a 20 s segment of an 8 s record) is shown at its field; started, the live progress bar follows
the job's event stream; the result draws the server's PSD figure (a trace per channel, axis titles with
units, the not-assessable bins shaded), switches the value axis log ↔ linear, exports a PNG, and extracts
the labelled line table (1N at the shaft frequency). Then a waterfall over the demo campaign's
constant-speed runs: the 2N order line toggled off and on (the trace's visibility follows), a click on a
speed row asks the server for that speed's spectrum (``…/figure?speed_index=``) and draws it with the order
frequencies marked; the result in Japanese. A statistics result draws the server's figures: the analysed
series with its mean, ±σ / ±3σ bands, and the moving-window statistics.

Screenshots (1280×800, and 1920×1080 of the dashboard, a waterfall and a statistics result) go to
tests/e2e/artifacts/. The first test checks, without a browser, that the
frontend's mirror of the processing defaults and parameter fields matches the backend.
"""

from __future__ import annotations

import json
import re
import time
from pathlib import Path
from typing import Any

import pytest

ROOT = Path(__file__).resolve().parents[2]
FRONTEND_ANALYSIS = ROOT / "frontend" / "src" / "features" / "analysis"
DEMO_PROJECT = "DEMO-SAT"
DEMO_WHEEL = "RW-M demo wheel"


def test_the_frontend_keeps_no_copy_of_the_server_defaults() -> None:
    """The form takes its defaults from ``GET …/analysis-defaults`` (issue #17 removed the mirror of
    defaults.py): no source file of the app holds a case of the table; the unit tests' fixture is what the
    endpoint answers."""
    from dmhub.analyses import defaults
    from dmhub.analyses.service import analysis_defaults

    assert not (FRONTEND_ANALYSIS / "backendMirror.json").exists()
    cases = [c.case for c in vars(defaults).values() if isinstance(c, defaults.ProcessingDefaults)]
    assert len(cases) == 8
    for source in (ROOT / "frontend" / "src").rglob("*"):
        if (
            source.suffix not in (".ts", ".tsx", ".json")
            or "client" in source.parts
            or "testing" in source.parts
            or source.name == "messages.ts"  # the cases' translated names (defaults.case.<key>)
        ):
            continue
        text = source.read_text(encoding="utf-8")
        assert not any(case in text for case in cases), source
    fixture = json.loads(
        (FRONTEND_ANALYSIS / "testing" / "defaults.fixture.json").read_text(encoding="utf-8")
    )
    asked = {
        "wheel_kistler": ("reaction_wheel", "dynamometer_6axis"),
        "wheel_air": ("reaction_wheel", "air_bearing_1d"),
    }
    for key, (kind, method) in {**asked, "drive": ("paddle_drive", None)}.items():
        assert fixture[key] == analysis_defaults(equipment_kind=kind, method=method).model_dump(
            mode="json"
        ), key


# --- browser ---------------------------------------------------------------------------------------------


def sign_in(page: Any, url: str, email: str, password: str) -> None:
    page.goto(url + "/")
    page.get_by_label("Email").fill(email)
    page.get_by_label("Password").fill(password)
    page.get_by_role("button", name="Sign in").click()
    page.get_by_test_id("whoami").wait_for()


def rendered(page: Any, test_id: str) -> int:
    return int(
        page.evaluate(f"Number(document.querySelector('[data-testid={test_id}]')?.dataset.rendered ?? 0)")
    )


def wait_rendered(page: Any, test_id: str, at_least: int = 1) -> None:
    page.wait_for_function(
        f"() => Number(document.querySelector('[data-testid={test_id}]')?.dataset.rendered ?? 0) >= {at_least}",
        timeout=30_000,
    )


def plot_json(page: Any, test_id: str) -> dict[str, Any]:
    """The figure plotly is drawing (``gd.data``/``gd.layout`` of the plot's element), as plain JSON."""
    return page.evaluate(
        f"""(() => {{
            const gd = document.querySelector('[data-testid={test_id}]');
            return JSON.parse(JSON.stringify({{ data: gd.data.map(t => ({{name: t.name, type: t.type,
                visible: t.visible === undefined ? true : t.visible, meta: t.meta, n: (t.x || []).length }})),
                layout: {{ yaxis: gd.layout.yaxis, xaxis: gd.layout.xaxis, xaxis6: gd.layout.xaxis6,
                           title: gd.layout.title, shapes: (gd.layout.shapes || []).map(s => ({{ group: s.legendgroup,
                           visible: s.visible === undefined ? true : s.visible }})) }} }}));
        }})()"""
    )


def open_demo_wheel(page: Any) -> None:
    page.get_by_role("link", name=DEMO_PROJECT).click()
    page.get_by_role("link", name=DEMO_WHEEL).click()
    page.get_by_role("heading", name=DEMO_WHEEL).wait_for()
    page.get_by_test_id("runs-table").first.wait_for()


def open_analyse_form(page: Any, url: str, account: tuple[str, str]) -> None:
    """Sign in and open the analysis form of the demo wheel's 2000 rpm run."""
    sign_in(page, url, *account)
    open_demo_wheel(page)
    page.get_by_test_id("runs-table").first.get_by_role("link", name="2000 rpm", exact=True).click()
    page.get_by_role("heading", name="2000 rpm").wait_for()
    page.get_by_test_id("analyse").click()


def run_analysis(browser: Any, url: str, account: tuple[str, str], kind: str, params: dict[str, Any]) -> str:
    """Start an analysis job of the demo project through the API, wait for it; the analysis page's URL."""
    ctx = browser.new_context()
    try:
        r = ctx.request.post(url + "/api/v1/auth/sign-in", data={"email": account[0], "password": account[1]})
        assert r.ok, r.text()
        csrf = {"X-CSRF-Token": r.json()["csrf_token"]}
        project = next(
            p for p in ctx.request.get(url + "/api/v1/projects").json()["items"] if p["name"] == DEMO_PROJECT
        )
        base = f"{url}/api/v1/projects/{project['id']}"
        if "run_names" in params:
            wheel = next(
                e for e in ctx.request.get(base + "/equipment").json()["items"] if e["name"] == DEMO_WHEEL
            )
            campaign = ctx.request.get(f"{base}/equipment/{wheel['id']}/campaigns").json()["items"][0]
            runs = {
                r["name"]: r
                for r in ctx.request.get(f"{base}/campaigns/{campaign['id']}/runs").json()["items"]
            }
            names = params.pop("run_names")
            if kind == "waterfall":
                params["run_ids"] = [runs[n]["id"] for n in names]
            else:
                (name,) = names
                recordings = ctx.request.get(f"{base}/runs/{runs[name]['id']}/recordings").json()["items"]
                params["recording_id"] = recordings[0]["id"]
        job = ctx.request.post(f"{base}/jobs", data={"kind": kind, "params": params}, headers=csrf)
        assert job.status == 202, job.text()
        job_id = job.json()["id"]
        for _ in range(600):
            state = ctx.request.get(f"{base}/jobs/{job_id}").json()
            if state["status"] in ("succeeded", "failed", "cancelled"):
                break
            time.sleep(0.1)
        assert state["status"] == "succeeded", state
        return f"{url}/projects/{project['id']}/analyses/{state['result']['analysis_id']}"
    finally:
        ctx.close()


DEMO_RUNS = [f"{rpm} rpm" for rpm in (500, 1000, 1500, 2000, 2500, 3000, 3500, 4000)]


def test_the_form_shows_the_defaults_the_endpoint_answers(  # type: ignore[no-untyped-def]
    live_server: str, page, demo_accounts
) -> None:
    """Change the endpoint's answer on the way (overlap 37 %, a 0.25 Hz resolution): the form shows that,
    so its defaults can only come from ``GET …/analysis-defaults``."""
    asked: list[str] = []

    def altered(route: Any) -> None:
        asked.append(route.request.url)
        answer = route.fetch()
        body = answer.json()
        body.update(overlap=0.37, resolution_hz=0.25)
        route.fulfill(response=answer, json=body)

    page.route("**/analysis-defaults?*", altered)
    open_analyse_form(page, live_server, demo_accounts["supplier_a"])
    form = page.get_by_test_id("analysis-form")
    form.wait_for()
    assert len(asked) == 1 and "equipment_kind=reaction_wheel" in asked[0], asked
    assert form.get_by_label("Overlap r [%]").input_value() == "37"
    assert form.get_by_label("Frequency resolution Δf [Hz]").input_value() == "0.25"


def test_supplier_runs_a_spectrum_with_backgrounds_and_lines(  # type: ignore[no-untyped-def]
    live_server: str, page, artifacts: Path, demo_accounts
) -> None:
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    open_analyse_form(page, live_server, demo_accounts["supplier_a"])

    form = page.get_by_test_id("analysis-form")
    form.wait_for()
    assert form.get_by_label("Spectrum", exact=True).is_checked()
    backgrounds = page.get_by_test_id("background-fields")
    assert backgrounds.get_by_label(re.compile("^background before")).is_checked()
    assert backgrounds.get_by_label(re.compile("^background after")).is_checked()
    assert form.get_by_label("S/N threshold [dB]").input_value() == "6"
    # Pre-filled with the wheel's defaults (Kistler case), and what the server will make of them.
    assert form.get_by_label("Window", exact=True).input_value() == "hanning"
    assert form.get_by_label("Frequency resolution Δf [Hz]").input_value() == "1"
    assert form.get_by_label("Overlap r [%]").input_value() == "50"
    resolved = page.get_by_test_id("resolved").text_content()
    assert (
        "6-axis dynamometer" in resolved
        and "3,000 (1\u00a0s)" in resolved
        and "Segments averaged K15" in resolved
    )
    # The design calculator beside it: the server's forward design, and this 8 s record's accuracy.
    page.get_by_test_id("design-result").wait_for()
    assert "Samples N300,000" in page.get_by_test_id("design-result").text_content()
    assert "35.36\u00a0%" in page.get_by_test_id("design-reverse").text_content()
    page.screenshot(path=str(artifacts / "analysis-form.png"), full_page=True)

    # A 20 s segment of an 8 s record: the server's 422 names the field, shown there.
    segment = form.get_by_label("Frequency resolution Δf [Hz]")
    segment.fill("0.05")
    page.get_by_test_id("start-analysis").click()
    field_error = form.locator(".field-invalid .field-error").first
    field_error.wait_for()
    assert "longer than the record" in field_error.text_content()
    assert segment.get_attribute("aria-invalid") == "true"
    assert page.evaluate("document.activeElement.getAttribute('aria-invalid')") == "true"  # focus moved there
    page.screenshot(path=str(artifacts / "analysis-form-error.png"), full_page=True)
    segment.fill("1")

    # Start: 202, then the live progress bar from the event stream; the result opens when it is done.
    with page.expect_response(lambda r: r.url.endswith("/jobs") and r.request.method == "POST") as started:
        page.get_by_test_id("start-analysis").click()
    assert started.value.status == 202
    progress = page.get_by_test_id("job-progress")
    progress.wait_for()
    page.wait_for_function(
        "() => ['queued','running','succeeded'].includes(document.querySelector('[data-testid=job-progress]')?.dataset.status)"
    )
    page.screenshot(path=str(artifacts / "analysis-progress.png"))
    page.wait_for_function(
        "() => document.querySelector('[data-testid=job-progress]')?.dataset.status === 'succeeded'",
        timeout=30_000,
    )
    assert progress.get_attribute("data-transport") == "sse"
    assert int(progress.get_attribute("data-updates")) >= 1
    assert page.locator("[data-testid=job-progress] progress").get_attribute("value") == "100"
    page.wait_for_url(re.compile(r"/analyses/[^/?]+$"), timeout=15_000)

    # The PSD: the server's figure, log-log, background overlaid, not-assessable bins shaded.
    page.get_by_test_id("analysis-spectrum").wait_for()
    wait_rendered(page, "spectrum-plot")
    fig = plot_json(page, "spectrum-plot")
    psd = [t for t in fig["data"] if (t.get("meta") or {}).get("role") == "spectrum"]
    assert [t["name"] for t in psd] == ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]
    assert all(t["n"] > 100 for t in psd)
    assert sum((t.get("meta") or {}).get("role") == "background" for t in fig["data"]) == 6
    assert fig["layout"]["yaxis"]["title"]["text"] == "PSD [N²/Hz]"
    assert fig["layout"]["xaxis6"]["title"]["text"] == "Frequency [Hz]"
    assert fig["layout"]["xaxis"]["type"] == "log" and fig["layout"]["yaxis"]["type"] == "log"
    shading = [s for s in fig["layout"]["shapes"] if s["group"] == "not-assessable"]
    assert shading and all(s["visible"] for s in shading)
    assert "2 background run(s)" in page.get_by_test_id("background-note").text_content()
    page.screenshot(path=str(artifacts / "psd.png"), full_page=True)

    # The shading of the not-assessable bins off and on.
    before = rendered(page, "spectrum-plot")
    page.get_by_test_id("shade-not-assessable").uncheck()
    wait_rendered(page, "spectrum-plot", before + 1)
    shapes = plot_json(page, "spectrum-plot")["layout"]["shapes"]
    assert not any(s["visible"] for s in shapes if s["group"] == "not-assessable")
    page.get_by_test_id("shade-not-assessable").check()
    wait_rendered(page, "spectrum-plot", before + 2)

    # log ↔ linear on the value axis.
    before = rendered(page, "spectrum-plot")
    page.get_by_test_id("y-scale").get_by_label("linear").check()
    wait_rendered(page, "spectrum-plot", before + 1)
    assert plot_json(page, "spectrum-plot")["layout"]["yaxis"]["type"] == "linear"
    page.get_by_test_id("y-scale").get_by_label("log").check()
    wait_rendered(page, "spectrum-plot", before + 2)
    assert plot_json(page, "spectrum-plot")["layout"]["yaxis"]["type"] == "log"

    # Export: PNG through plotly, CSV from the server with units in the header.
    with page.expect_download() as png:
        page.get_by_test_id("export-spectrum").get_by_role("button", name="PNG").click()
    assert png.value.suggested_filename == "spectrum-2000-rpm-psd.png"
    csv_href = page.get_by_test_id("csv-spectrum").first.get_attribute("href")
    csv = page.request.get(live_server + csv_href)
    assert csv.ok and "Fx psd [N^2/Hz]" in csv.text().splitlines()[0]

    # The line table, labelled from the run's speed: 1N at 2000/60 Hz.
    page.get_by_test_id("find-lines").click()
    table = page.get_by_test_id("lines-table")
    table.wait_for(timeout=30_000)
    assert re.search(r"/analyses/[^/?]+\?lines=", page.url)
    one_n = table.locator("tr[data-label='1N']").first
    cells = one_n.locator("td").all_text_contents()
    assert one_n.locator("th").text_content() == "Fx"
    assert abs(float(cells[0].replace(",", "")) - 2000 / 60) < 0.1
    assert "N rms" in cells[1] and "N 0-p" in cells[2]
    labels = table.locator("tbody tr").evaluate_all("rows => rows.map(r => r.dataset.label)")
    assert {"1N", "2N", "FTF", "BPFO"} <= set(labels)
    page.get_by_test_id("lines-section").screenshot(path=str(artifacts / "lines.png"))
    assert errors == []


def test_supplier_runs_a_waterfall_and_picks_a_speed(  # type: ignore[no-untyped-def]
    live_server: str, page, artifacts: Path, demo_accounts
) -> None:
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    sign_in(page, live_server, *demo_accounts["supplier_a"])
    open_demo_wheel(page)
    page.get_by_test_id("waterfall-link").first.click()
    form = page.get_by_test_id("waterfall-form")
    form.wait_for()
    runs = page.get_by_test_id("waterfall-runs")
    for rpm in (500, 1000, 1500, 2000, 2500, 3000, 3500, 4000):
        assert runs.get_by_label(f"Use {rpm} rpm", exact=True).is_checked()
    page.screenshot(path=str(artifacts / "waterfall-form.png"), full_page=True)
    with page.expect_response(lambda r: r.url.endswith("/jobs") and r.request.method == "POST") as started:
        page.get_by_test_id("start-analysis").click()
    assert started.value.status == 202
    page.wait_for_url(re.compile(r"/analyses/[^/?]+$"), timeout=30_000)

    page.get_by_test_id("analysis-waterfall").wait_for()
    wait_rendered(page, "waterfall-plot")
    fig = plot_json(page, "waterfall-plot")
    assert fig["data"][0]["type"] == "heatmap"
    lines = {t["name"]: t for t in fig["data"] if (t.get("meta") or {}).get("role") == "order-line"}
    assert {"1N", "2N", "3N", "FTF", "BPFO", "BPFI"} <= set(lines)
    assert fig["layout"]["yaxis"]["title"]["text"] == "Speed [rpm]"
    assert fig["layout"]["xaxis"]["title"]["text"] == "Frequency [Hz]"
    page.screenshot(path=str(artifacts / "waterfall.png"), full_page=True)

    # The 2N order line off and on: the checkbox drives the trace's visibility.
    def visibility(name: str) -> Any:
        return next(t for t in plot_json(page, "waterfall-plot")["data"] if t["name"] == name)["visible"]

    assert visibility("2N") is True
    toggle = page.get_by_test_id("order-lines").locator("input[data-order='2N']")
    before = rendered(page, "waterfall-plot")
    toggle.uncheck()
    wait_rendered(page, "waterfall-plot", before + 1)
    assert visibility("2N") == "legendonly"
    assert visibility("1N") is True
    toggle.check()
    wait_rendered(page, "waterfall-plot", before + 2)
    assert visibility("2N") is True

    # A click on a speed row: that speed's spectrum with the order frequencies marked.
    box = page.locator("[data-testid=waterfall-plot] .nsewdrag").first.bounding_box()
    assert box is not None
    page.mouse.click(box["x"] + box["width"] * 0.3, box["y"] + box["height"] * 0.45)
    wait_rendered(page, "waterfall-slice")
    sliced = plot_json(page, "waterfall-slice")
    title = sliced["layout"]["title"]["text"]
    speed = float(re.search(r"at ([\d.]+) rpm", title).group(1))
    assert speed in (2000, 2500)  # the row under the click
    assert sliced["layout"]["yaxis"]["title"]["text"] == "Narrowband RMS [N rms]"
    markers = {
        t["meta"]["label"]: t for t in sliced["data"] if (t.get("meta") or {}).get("role") == "order-marker"
    }
    assert abs(markers["2N"]["meta"]["freq_hz"] - 2 * speed / 60) < 1e-9
    page.get_by_test_id("slice-section").screenshot(path=str(artifacts / "waterfall-slice.png"))
    # The same by keyboard: the speed picker.
    before = rendered(page, "waterfall-slice")
    page.get_by_test_id("slice-speed").select_option(label="4,000\u00a0rpm")
    wait_rendered(page, "waterfall-slice", before + 1)
    assert "at 4000 rpm" in plot_json(page, "waterfall-slice")["layout"]["title"]["text"]

    # In Japanese.
    page.get_by_test_id("language").select_option("ja")
    page.get_by_role("heading", name="1つの回転数でのスペクトル").wait_for()
    assert "表示する次数線" in page.get_by_test_id("order-lines").text_content()
    page.screenshot(path=str(artifacts / "waterfall-ja.png"), full_page=True)
    page.get_by_test_id("language").select_option("en")

    # Issue #20 item 1: a wheel fit of this waterfall, its modes over the waterfall, its own page.
    analysis_id = page.url.rstrip("/").split("/")[-1]
    start_wheel_fit(page.context.browser, live_server, demo_accounts["supplier_a"], analysis_id)
    page.reload()
    wait_rendered(page, "waterfall-plot")
    picker = page.get_by_test_id("fitted-modes-fit")
    picker.wait_for()
    before = rendered(page, "waterfall-plot")
    picker.select_option(index=1)
    wait_rendered(page, "waterfall-plot", before + 1)
    page.get_by_test_id("fitted-modes-shown").wait_for()
    modes = [
        t
        for t in plot_json(page, "waterfall-plot")["data"]
        if (t.get("meta") or {}).get("role") == "fitted-mode"
    ]
    assert modes and all(m["meta"]["kind"] == "fixed" for m in modes)
    # (the demo's 140 Hz mode is a "peaking" section, not the fitted gain shapes: f_n is whatever the fit
    # says; the science tests check the recovery, this one that the page draws what the server fitted)
    assert all(m["meta"]["freq_hz"] > 0 for m in modes)
    assert "modes_from=" in page.url
    page.screenshot(path=str(artifacts / "waterfall-modes.png"), full_page=True)
    page.get_by_test_id("fitted-modes-open").click()
    page.get_by_test_id("wheel-fit-harmonics").wait_for()
    wait_rendered(page, "wheel-fit-plot")
    amp = plot_json(page, "wheel-fit-plot")
    roles = [(t.get("meta") or {}).get("role") for t in amp["data"]]
    assert "measured-amplification" in roles and "fitted-amplification" in roles and "fitted-mode" in roles
    assert (
        amp["layout"]["xaxis"]["type"] == "log"
        and amp["layout"]["xaxis"]["title"]["text"] == "Line frequency [Hz]"
    )
    assert page.get_by_test_id("wheel-fit-modes").locator("tbody tr").count() >= 1
    assert "±" in page.get_by_test_id("wheel-fit-modes").text_content()
    page.screenshot(path=str(artifacts / "wheel-fit-amplification.png"), full_page=False)
    page.screenshot(path=str(artifacts / "wheel-fit-full.png"), full_page=True)
    page.get_by_test_id("language").select_option("ja")
    page.get_by_role("heading", name="Fx の高調波テーブル").wait_for()
    page.screenshot(path=str(artifacts / "wheel-fit-ja.png"), full_page=True)
    page.get_by_test_id("language").select_option("en")
    assert errors == []


def start_wheel_fit(browser: Any, url: str, account: tuple[str, str], waterfall_analysis_id: str) -> str:
    """A wheel_fit job of a waterfall analysis through the API (the demo wheel's 140 Hz mode as the start
    value of the joint fit); the dynamics result id."""
    ctx = browser.new_context()
    try:
        r = ctx.request.post(url + "/api/v1/auth/sign-in", data={"email": account[0], "password": account[1]})
        assert r.ok, r.text()
        csrf = {"X-CSRF-Token": r.json()["csrf_token"]}
        project = next(
            p for p in ctx.request.get(url + "/api/v1/projects").json()["items"] if p["name"] == DEMO_PROJECT
        )
        base = f"{url}/api/v1/projects/{project['id']}"
        params = {
            "waterfall_analysis_id": waterfall_analysis_id,
            "mode_model": "fit",
            "mode_freq_hz": [140.0],
        }
        job = ctx.request.post(f"{base}/jobs", data={"kind": "wheel_fit", "params": params}, headers=csrf)
        assert job.status == 202, job.text()
        for _ in range(600):
            state = ctx.request.get(f"{base}/jobs/{job.json()['id']}").json()
            if state["status"] in ("succeeded", "failed", "cancelled"):
                break
            time.sleep(0.1)
        assert state["status"] == "succeeded", state
        return str(state["result"]["dynamics_result_id"])
    finally:
        ctx.close()


@pytest.mark.parametrize("width,height", [(1920, 1080)])
def test_analysis_form_fits_full_hd(  # type: ignore[no-untyped-def]
    live_server: str, browser, artifacts: Path, demo_accounts, width: int, height: int
) -> None:
    context = browser.new_context(viewport={"width": width, "height": height})
    page = context.new_page()
    try:
        sign_in(page, live_server, *demo_accounts["supplier_a"])
        open_demo_wheel(page)
        page.get_by_test_id("runs-table").first.get_by_role("link", name="3000 rpm", exact=True).click()
        page.get_by_test_id("analyse").click()
        page.get_by_test_id("analysis-form").get_by_label("Line table", exact=True).check()
        page.get_by_test_id("lines-fields").wait_for()
        assert page.get_by_label("Shaft speed for the labels [rpm]").input_value() == "3000"
        page.get_by_label("Speed unit").select_option("rad/s")
        assert (
            abs(float(page.get_by_label("Shaft speed for the labels [rad/s]").input_value()) - 314.159265)
            < 1e-5
        )
        assert page.evaluate("document.documentElement.scrollWidth <= window.innerWidth")
        page.screenshot(path=str(artifacts / "analysis-form-1920.png"))
    finally:
        context.close()


def test_statistics_result_draws_the_servers_figures(  # type: ignore[no-untyped-def]
    live_server: str, browser, page, artifacts: Path, demo_accounts
) -> None:
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    target = run_analysis(
        browser,
        live_server,
        demo_accounts["supplier_a"],
        "statistics",
        {"run_names": ["3000 rpm"], "moving_window_s": 0.5},
    )
    sign_in(page, live_server, *demo_accounts["supplier_a"])
    page.goto(target)
    page.get_by_test_id("analysis-statistics").wait_for()
    wait_rendered(page, "statistics-plot")
    fig = plot_json(page, "statistics-plot")
    roles = [(t.get("meta") or {}).get("role") for t in fig["data"]]
    assert roles.count("band") == 2 and "series" in roles and "mean" in roles and "time-rate" in roles
    assert fig["layout"]["xaxis"]["title"]["text"] == "Time [s]"
    assert fig["layout"]["yaxis"]["title"]["text"] == "Fx [N]"
    wait_rendered(page, "statistics-moving-plot")
    moving = plot_json(page, "statistics-moving-plot")
    assert [
        t["meta"]["statistic"] for t in moving["data"] if (t.get("meta") or {}).get("role") == "moving"
    ] == [
        "mean",
        "rms",
        "zero_to_peak",
        "peak_to_peak",
    ]
    page.get_by_test_id("statistics-table").wait_for()
    page.screenshot(path=str(artifacts / "statistics.png"), full_page=True)
    # Another channel: the server's figure of that channel, in its unit.
    before = rendered(page, "statistics-plot")
    page.get_by_test_id("statistics-channel").select_option("Mz")
    wait_rendered(page, "statistics-plot", before + 1)
    assert plot_json(page, "statistics-plot")["layout"]["yaxis"]["title"]["text"] == "Mz [N m]"
    assert errors == []


@pytest.mark.parametrize("view", ["waterfall", "statistics"])
def test_results_fit_full_hd(  # type: ignore[no-untyped-def]
    live_server: str, browser, artifacts: Path, demo_accounts, view: str
) -> None:
    """At 1920×1080 the result views use the width and nothing overflows sideways."""
    if view == "waterfall":
        target = run_analysis(
            browser, live_server, demo_accounts["supplier_a"], "waterfall", {"run_names": DEMO_RUNS}
        )
    else:
        target = run_analysis(
            browser, live_server, demo_accounts["supplier_a"], "statistics", {"run_names": ["2000 rpm"]}
        )
    context = browser.new_context(viewport={"width": 1920, "height": 1080})
    page = context.new_page()
    try:
        sign_in(page, live_server, *demo_accounts["supplier_a"])
        page.goto(target)
        if view == "waterfall":
            wait_rendered(page, "waterfall-plot")
            page.get_by_test_id("slice-speed").select_option(label="3,000\u00a0rpm")
            wait_rendered(page, "waterfall-slice")
            assert "at 3000 rpm" in plot_json(page, "waterfall-slice")["layout"]["title"]["text"]
        else:
            wait_rendered(page, "statistics-plot")
            wait_rendered(page, "statistics-moving-plot")
        assert page.evaluate("document.documentElement.scrollWidth <= window.innerWidth")
        page.screenshot(path=str(artifacts / f"{view}-1920.png"))
        page.screenshot(path=str(artifacts / f"{view}-1920-full.png"), full_page=True)
    finally:
        context.close()
