"""Compliance, requirements and the Campbell diagram in the browser UI, against `dmhub serve` with the demo
loaded, in Chromium at 1280×800.

The reviewer opens the requirements editor on the demo's TYPE-M set: the live envelope plot (the server's
requirement figure, log-log, units on the axes) changes when the coefficient of Mx's 4×10⁻⁵·f² segment is
edited, and a refused value (c = −1) is shown at its cell by the server's 422. A viewer reads the same set
without a way to change it. Then the compliance view: the demo's result if the demo has one that fails,
else one started through the UI — a spectrum of the demo campaign's 3000 rpm run against TYPE-M, which
fails from 1000 rpm on Mx and My — shows FAIL on Mx and My, PASS elsewhere, the server's compliance figure
(envelopes coloured by verdict, exceedances red) with log/linear toggles, the margin table in dB with the
worst frequencies, and its CSV; then the same in Japanese. The dashboard shows the wheel's latest verdict;
the Campbell page draws the wheel's diagram from its properties.

Screenshots go to tests/e2e/artifacts/ (compliance*.png, requirements*.png, campbell.png, dashboard*.png).
"""

from __future__ import annotations

import math
import re
from pathlib import Path
from typing import Any

from tests.e2e.test_analysis_ui import (
    DEMO_PROJECT,
    DEMO_WHEEL,
    open_demo_wheel,
    plot_json,
    rendered,
    sign_in,
    wait_rendered,
)

TYPE_M = "TYPE-M reaction wheel disturbance"
FAIL_RED = "#d62728"


def traces(page: Any, test_id: str) -> list[dict[str, Any]]:
    """x, y and meta of every trace plotly draws in the plot (as plain JSON)."""
    return page.evaluate(
        f"""(() => {{
            const gd = document.querySelector('[data-testid={test_id}]');
            return JSON.parse(JSON.stringify(gd.data.map(t => ({{ name: t.name, meta: t.meta, x: t.x, y: t.y,
                line: t.line, marker: t.marker, yaxis: t.yaxis }}))));
        }})()"""
    )


def envelope_at(page: Any, axis: str, freq_hz: float) -> float:
    (trace,) = [
        t
        for t in traces(page, "envelope-plot")
        if (t.get("meta") or {}).get("role") == "envelope" and t["meta"]["axis"] == axis
    ]
    i = min(range(len(trace["x"])), key=lambda k: abs(trace["x"][k] - freq_hz))
    assert abs(trace["x"][i] - freq_hz) < 1e-9 * freq_hz
    return float(trace["y"][i])


def open_type_m(page: Any) -> None:
    page.get_by_role("link", name=DEMO_PROJECT).click()
    page.get_by_test_id("requirements-link").click()
    page.get_by_test_id("requirements-table").get_by_role("link", name=TYPE_M).click()
    page.get_by_test_id("requirement-editor").wait_for()
    wait_rendered(page, "envelope-plot")


def test_reviewer_edits_an_envelope_and_sees_the_plot_follow(  # type: ignore[no-untyped-def]
    live_server: str, page, artifacts: Path, demo_accounts
) -> None:
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    sign_in(page, live_server, *demo_accounts["reviewer"])
    open_type_m(page)
    fig = plot_json(page, "envelope-plot")
    assert fig["layout"]["xaxis"]["type"] == "log" and fig["layout"]["yaxis"]["type"] == "log"
    assert fig["layout"]["yaxis"]["title"]["text"] == "Narrowband RMS [N rms]"
    titles = page.evaluate(
        "(() => { const l = document.querySelector('[data-testid=envelope-plot]').layout;"
        " return [l.yaxis2.title.text, l.xaxis2.title.text]; })()"
    )
    assert titles == ["Narrowband RMS [N m rms]", "Frequency [Hz]"]

    # The axes by keyboard: the picker is a radio group (arrow keys move between the axes).
    picker = page.get_by_test_id("axis-picker")
    picker.get_by_label("Fz").focus()
    page.keyboard.press("ArrowRight")
    assert picker.get_by_label("Mx").is_checked()
    assert page.get_by_test_id("axis-fields").get_by_label("Axis name").input_value() == "Mx"
    # Mx: 4×10⁻⁵·f² N m over [10, 100] Hz, then 0.4 N m over (100, 200] Hz.
    c = page.get_by_test_id("segment-0-c")
    assert c.input_value() == "0.00004"
    assert "4×10⁻⁵·f² N m rms over [10, 100] Hz" in page.get_by_test_id("segment-0-reads").text_content()
    assert envelope_at(page, "Mx", 10.0) == 4e-3
    assert envelope_at(page, "Mx", 100.0) == 0.4
    page.screenshot(path=str(artifacts / "requirements-editor.png"))

    # Typed as the manual writes it: 8×10⁻⁵ — the server's figure follows (debounced), twice the limit.
    before = rendered(page, "envelope-plot")
    c.fill("8×10⁻⁵")
    wait_rendered(page, "envelope-plot", before + 1)
    page.wait_for_function(
        "() => document.querySelector('[data-testid=plot-status]').dataset.status === 'ok'", timeout=10_000
    )
    assert abs(envelope_at(page, "Mx", 10.0) - 8e-3) < 1e-15
    assert abs(envelope_at(page, "Mx", 100.0) - 0.8) < 1e-12
    assert envelope_at(page, "My", 10.0) == 4e-3  # only Mx was edited
    assert "8×10⁻⁵·f²" in page.get_by_test_id("segment-0-reads").text_content()
    assert page.get_by_test_id("save-status").text_content() == "Unsaved changes"
    page.screenshot(path=str(artifacts / "requirements-edited.png"))

    # A coefficient the server refuses: its 422 is shown at the cell, the plot keeps the last valid one.
    c.fill("-1")
    cell_error = page.locator("[data-testid=segments-table] .cell-error").first
    cell_error.wait_for(timeout=10_000)
    assert "must be > 0" in cell_error.text_content()
    assert c.get_attribute("aria-invalid") == "true"
    assert page.get_by_test_id("plot-status").get_attribute("data-status") == "invalid"
    assert "has errors" in page.get_by_test_id("axis-picker").text_content()
    page.screenshot(path=str(artifacts / "requirements-error.png"))
    # Not a number at all: the client says so before asking the server.
    c.fill("4e")
    page.locator("[data-testid=segments-table] .cell-error", has_text="Not a number").wait_for()
    c.fill("0.00004")
    page.wait_for_function(
        "() => document.querySelector('[data-testid=plot-status]').dataset.status === 'ok'", timeout=10_000
    )
    assert page.locator("[data-testid=segments-table] .cell-error").count() == 0
    assert errors == []


def test_a_viewer_reads_requirements_without_editing(  # type: ignore[no-untyped-def]
    live_server: str, page, demo_accounts
) -> None:
    sign_in(page, live_server, *demo_accounts["viewer"])
    open_type_m(page)
    assert page.get_by_test_id("save-requirement").count() == 0
    assert "set by the reviewers" in page.locator(".readonly-note").text_content()
    c = page.get_by_test_id("segment-0-c")
    assert c.get_attribute("readonly") is not None
    # the axes can still be looked at one by one
    page.get_by_test_id("axis-picker").get_by_label("Mz").check()
    assert page.get_by_test_id("axis-fields").get_by_label("Axis name").input_value() == "Mz"


def _failing_result(page: Any, url: str) -> str | None:
    """A compliance result of the demo with Mx and My failing, if the demo has one."""
    projects = page.request.get(f"{url}/api/v1/projects").json()["items"]
    project = next(p for p in projects if p["name"] == DEMO_PROJECT)
    base = f"{url}/api/v1/projects/{project['id']}"
    for r in page.request.get(f"{base}/compliance").json()["items"]:
        report = page.request.get(f"{base}/compliance/{r['id']}").json()
        for line in report["summary"].get("lines", []):
            verdicts = {a["axis"]: a["verdict"] for a in line["axes"]}
            if verdicts.get("Mx") == "fail" and verdicts.get("My") == "fail":
                return str(r["id"])
    return None


def _check_through_the_ui(page: Any, artifacts: Path) -> None:
    """A spectrum of the 3000 rpm run (the wheel's defaults, its backgrounds), then "Check compliance"
    against TYPE-M from the result page, started as a job with its live progress."""
    open_demo_wheel(page)
    page.get_by_test_id("runs-table").first.get_by_role("link", name="3000 rpm", exact=True).click()
    page.get_by_test_id("analyse").click()
    page.get_by_test_id("analysis-form").wait_for()
    page.get_by_test_id("start-analysis").click()
    page.wait_for_url(re.compile(r"/analyses/[^/?]+$"), timeout=60_000)
    page.get_by_test_id("subject-compliance").wait_for()
    page.get_by_test_id("check-compliance").click()
    form = page.get_by_test_id("compliance-form")
    form.wait_for()
    form.get_by_label("Requirement set").select_option(
        label=f"{TYPE_M} (Disturbance (6 components vs frequency))"
    )
    page.wait_for_function(
        "() => document.querySelector('[data-testid=analysis-select]').value !== ''", timeout=15_000
    )
    assert "3000 rpm" in form.get_by_label("Analysis (spectrum or line table)").evaluate(
        "s => s.options[s.selectedIndex].text"
    )
    page.screenshot(path=str(artifacts / "compliance-start.png"), full_page=True)
    with page.expect_response(lambda r: r.url.endswith("/jobs") and r.request.method == "POST") as started:
        page.get_by_test_id("start-compliance").click()
    assert started.value.status == 202
    page.get_by_test_id("job-progress").wait_for()
    page.wait_for_url(re.compile(r"/compliance/[0-9a-f-]{36}$"), timeout=60_000)


def _axis_verdicts(page: Any) -> dict[str, str]:
    badges = page.get_by_test_id("axis-badge")
    axes = badges.evaluate_all("els => els.map(e => e.dataset.axis)")
    return dict(zip(axes, badges.evaluate_all("els => els.map(e => e.dataset.verdict)"), strict=True))


def test_reviewer_checks_a_spectrum_from_its_result_page(  # type: ignore[no-untyped-def]
    live_server: str, page, artifacts: Path, demo_accounts
) -> None:
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    sign_in(page, live_server, *demo_accounts["reviewer"])
    _check_through_the_ui(page, artifacts)
    page.get_by_test_id("compliance-result").wait_for()
    verdicts = _axis_verdicts(page)
    assert verdicts["Mx"] == "fail" and verdicts["My"] == "fail", verdicts
    assert "Spectrum 3000 rpm" in page.get_by_test_id("subject-link").text_content()
    assert "bins below the S/N threshold" in page.locator(".compliance-meta").text_content()
    wait_rendered(page, "compliance-plot")
    # the band-only view asks the server for the requirement's span
    before = rendered(page, "compliance-plot")
    page.get_by_test_id("band-only").check()
    wait_rendered(page, "compliance-plot", before + 1)
    page.screenshot(path=str(artifacts / "compliance-spectrum.png"))
    # back on the analysis: the result is listed there
    page.get_by_test_id("subject-link").click()
    listed = page.get_by_test_id("subject-compliance")
    listed.locator(".verdict").first.wait_for()
    assert listed.locator(".verdict").first.get_attribute("data-verdict") == "fail"
    assert errors == []


def test_reviewer_sees_fail_on_mx_and_my(  # type: ignore[no-untyped-def]
    live_server: str, page, artifacts: Path, demo_accounts
) -> None:
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    sign_in(page, live_server, *demo_accounts["reviewer"])
    existing = _failing_result(page, live_server)
    if existing is None:
        _check_through_the_ui(page, artifacts)
    else:
        project = next(
            p
            for p in page.request.get(f"{live_server}/api/v1/projects").json()["items"]
            if p["name"] == DEMO_PROJECT
        )
        page.goto(f"{live_server}/projects/{project['id']}/compliance/{existing}")

    page.get_by_test_id("compliance-result").wait_for()
    assert page.get_by_test_id("overall-verdict").text_content() == "FAIL"
    verdicts = _axis_verdicts(page)
    assert verdicts["Mx"] == "fail" and verdicts["My"] == "fail"
    assert set(verdicts) == {"Fx", "Fy", "Fz", "Mx", "My", "Mz"}
    mx = page.locator("[data-testid=axis-badge][data-axis=Mx]")
    assert "FAIL" in mx.text_content()
    assert re.search(r"worst margin \u2212\d+\.\d\d\u00a0dB at \d[\d.]*\u00a0Hz", mx.text_content())

    # The server's figure: per axis the envelope coloured by its verdict, the exceedances red.
    wait_rendered(page, "compliance-plot")
    drawn = traces(page, "compliance-plot")
    envelopes = {t["meta"]["axis"]: t for t in drawn if (t.get("meta") or {}).get("role") == "envelope"}
    assert envelopes["Mx"]["line"]["color"] == FAIL_RED and envelopes["My"]["line"]["color"] == FAIL_RED
    assert envelopes["Mx"]["meta"]["verdict"] == "fail"
    exceeding = [
        t for t in drawn if (t.get("meta") or {}).get("role") == "exceedance" and t["meta"]["axis"] == "Mx"
    ]
    assert exceeding and exceeding[0]["line"]["color"] == FAIL_RED and exceeding[0]["meta"]["n_bins"] >= 1
    fig = plot_json(page, "compliance-plot")
    assert fig["layout"]["xaxis6"]["title"]["text"] == "Frequency [Hz]"
    assert fig["layout"]["yaxis"]["type"] == "log"
    page.screenshot(path=str(artifacts / "compliance.png"))
    page.screenshot(path=str(artifacts / "compliance-full.png"), full_page=True)

    # log ↔ linear on the value axis
    before = rendered(page, "compliance-plot")
    page.get_by_test_id("y-scale").get_by_label("linear").check()
    wait_rendered(page, "compliance-plot", before + 1)
    assert plot_json(page, "compliance-plot")["layout"]["yaxis"]["type"] == "linear"
    page.get_by_test_id("y-scale").get_by_label("log").check()
    wait_rendered(page, "compliance-plot", before + 2)

    # The margin table: dB with a sign, the worst frequency in Hz, the exceeding ranges; its CSV.
    table = page.get_by_test_id("margin-table")
    header = table.locator("thead").text_content()
    assert "Worst margin [dB]" in header and "at [Hz]" in header
    row = table.locator("tr[data-axis=Mx]")
    cells = row.locator("td").all_text_contents()
    assert cells[0] == "FAIL" and cells[1].startswith("\u2212") and cells[1].endswith("\u00a0dB")
    assert cells[2].endswith("\u00a0Hz") and "[N m rms]" in cells[3]
    assert "worst \u2212" in cells[-1]
    csv = page.request.get(live_server + page.get_by_test_id("compliance-csv").get_attribute("href"))
    assert csv.ok and csv.headers["content-type"].startswith("text/csv")
    first, *rows = csv.text().splitlines()
    assert first.startswith("line,axis,quantity,verdict,worst_margin_db,worst_freq_hz")
    assert any(r.split(",")[1] == "Mx" and ",fail," in r for r in rows)

    # In Japanese: 不適合 on Mx and My.
    page.get_by_test_id("language").select_option("ja")
    page.get_by_role("heading", name="マージン").wait_for()
    assert page.locator("[data-testid=axis-badge][data-axis=My] .verdict").text_content() == "不適合"
    page.screenshot(path=str(artifacts / "compliance-ja.png"))
    page.get_by_test_id("language").select_option("en")

    # The dashboard: the wheel's latest verdict, linked.
    page.get_by_role("link", name=DEMO_PROJECT).click()
    verdict = (
        page.get_by_test_id("equipment-table")
        .locator("tr", has_text=DEMO_WHEEL)
        .get_by_test_id("latest-verdict")
    )
    verdict.locator(".verdict").wait_for()
    assert verdict.locator(".verdict").get_attribute("data-verdict") in ("fail", "pass", "not_assessable")
    page.screenshot(path=str(artifacts / "dashboard.png"))
    assert errors == []


def test_campbell_diagram_of_the_demo_wheel(  # type: ignore[no-untyped-def]
    live_server: str, page, artifacts: Path, demo_accounts
) -> None:
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    sign_in(page, live_server, *demo_accounts["supplier_a"])
    open_demo_wheel(page)
    page.get_by_test_id("campbell-link").click()
    form = page.get_by_test_id("campbell-form")
    form.wait_for()
    # from the wheel's properties: I_zz 0.032, I_rr 0.018 kg m², ±6000 rpm
    assert form.get_by_label("Polar inertia I_zz [kg m²]").input_value() == "0.032"
    assert form.get_by_label("Transverse inertia I_rr [kg m²]").input_value() == "0.018"
    assert form.get_by_label("Highest speed [rpm]").input_value() == "6000"
    page.get_by_test_id("draw-campbell").click()
    assert "Required." in form.locator(".field-invalid").first.text_content()
    form.get_by_label("Rotor mass M_t [kg]").fill("3.2")
    form.get_by_label("Radial stiffness k [N/m]").fill("2e7")
    form.get_by_label("Rocking stiffness k_θ [N m/rad]").fill("9000")
    page.get_by_test_id("draw-campbell").click()
    wait_rendered(page, "campbell-plot")
    fig = plot_json(page, "campbell-plot")
    assert fig["layout"]["xaxis"]["title"]["text"] == "Speed [rpm]"
    assert fig["layout"]["yaxis"]["title"]["text"] == "Frequency [Hz]"
    roles = {(t.get("meta") or {}).get("role") for t in fig["data"]}
    assert {"whirl", "order-line", "crossing"} <= roles
    rows = page.get_by_test_id("crossings-table").locator("tbody tr")
    assert rows.count() >= 4
    # ω₀ = sqrt(k_θ/I_rr): the 1N ray crosses the backward whirl at Ω = ω₀/sqrt(1 + I_zz/I_rr)
    w0 = math.sqrt(9000 / 0.018)
    expected_rpm = w0 / math.sqrt(1 * (1 + 0.032 / 0.018)) * 60 / (2 * math.pi)
    backward = page.get_by_test_id("crossings-table").locator("tr", has_text="backward whirl").first
    shown = float(backward.locator("td").nth(2).text_content().replace(",", ""))
    assert abs(shown - expected_rpm) < 1e-5 * expected_rpm
    assert "rotor_mass_kg=3.2" in page.url  # the diagram can be linked to
    page.screenshot(path=str(artifacts / "campbell.png"), full_page=True)
    assert errors == []
