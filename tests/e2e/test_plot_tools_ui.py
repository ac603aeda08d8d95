"""The plot tools in Chromium against `dmhub serve` with the demo (issue 19, items 1 and 2).

A supplier opens a spectrum of the demo's 2000 rpm run: moves over the stacked panels (one crosshair, a
readout of frequency and values with units), places a harmonic cursor on the 1N line and a delta cursor
between two points, switches the value axis to dB (re 1 N²/Hz on the axis title), types an axis range,
reads the peak table and the decimation note. Then the demo waterfall: order lines and their palette,
the 3D surface view, an order cut. Screenshots at 1280×800 and 1920×1080 go to tests/e2e/artifacts/
(``plot-tools-*.png``) — they are looked at, not only asserted.
"""

from __future__ import annotations

import math
import re
from pathlib import Path
from typing import Any

import pytest

from tests.e2e.test_analysis_ui import DEMO_RUNS, plot_json, rendered, run_analysis, sign_in, wait_rendered


def layout_of(page: Any, test_id: str) -> dict[str, Any]:
    """What plotly draws: the axes, shapes and annotations of the layout, and each trace's role and axes."""
    return page.evaluate(
        f"""(() => {{
            const gd = document.querySelector('[data-testid={test_id}]');
            const L = gd.layout;
            const axes = Object.fromEntries(Object.keys(L).filter(k => /^[xy]axis\\d*$/.test(k))
                .map(k => [k, {{ type: L[k].type, title: L[k].title, visible: L[k].visible, range: L[k].range,
                                  showspikes: L[k].showspikes, spikemode: L[k].spikemode }}]));
            return JSON.parse(JSON.stringify({{
                hovermode: L.hovermode, hoversubplots: L.hoversubplots, axes,
                shapes: (L.shapes || []).map(s => ({{ name: s.name, x0: s.x0 }})),
                annotations: (L.annotations || []).map(a => ({{ name: a.name, text: a.text }})),
                traces: gd.data.map(t => ({{ type: t.type, role: (t.meta || {{}}).role, xaxis: t.xaxis, yaxis: t.yaxis,
                                              colour: (t.line || {{}}).color, name: t.name }})),
            }}));
        }})()"""
    )


def hover_and_click(page: Any, test_id: str, fx: float, fy: float, *, click: bool = False) -> None:
    """Move to (and click) the point at fractions (fx, fy) of the plot area of the top panel."""
    box = page.locator(f"[data-testid={test_id}] .nsewdrag").first.bounding_box()
    x = box["x"] + fx * box["width"]
    y = box["y"] + fy * box["height"]
    page.mouse.move(x, y)
    if click:
        page.mouse.click(x, y)


@pytest.mark.parametrize("width,height", [(1280, 800), (1920, 1080)])
def test_spectrum_and_waterfall_plot_tools(  # type: ignore[no-untyped-def]
    live_server: str, browser, artifacts: Path, demo_accounts, width: int, height: int
) -> None:
    account = demo_accounts["supplier_a"]
    spectrum = run_analysis(browser, live_server, account, "spectrum", {"run_names": ["2000 rpm"]})
    context = browser.new_context(viewport={"width": width, "height": height})
    page = context.new_page()
    try:
        sign_in(page, live_server, *account)
        page.goto(spectrum)
        wait_rendered(page, "spectrum-plot")
        drawn = layout_of(page, "spectrum-plot")
        # one crosshair over the six stacked panels: one frequency axis, unified hover, spikes across
        assert drawn["hovermode"] == "x unified" and drawn["hoversubplots"] == "axis"
        spectra = [t for t in drawn["traces"] if t["role"] == "spectrum"]
        assert len(spectra) == 6 and len({t["xaxis"] for t in spectra}) == 1
        bottom = "xaxis" + spectra[0]["xaxis"][1:]
        assert drawn["axes"][bottom]["showspikes"] and drawn["axes"][bottom]["spikemode"] == "across"

        # the decimation note states the points shown and the points they stand for — when the server
        # decimated (the demo's 1 Hz grid of 1500 bins is drawn whole, and then there is no note)
        points = [(t.get("meta") or {}).get("points") for t in plot_json(page, "spectrum-plot")["data"]]
        decimated = [p for p in points if p and p["shown"] < p["original"]]
        if decimated:
            note = page.get_by_test_id("decimation-note").text_content()
            assert re.search(r"shown [\d,]+ of [\d,]+ points", note), note
        else:
            assert all(p for p in points[:6]) and page.get_by_test_id("decimation-note").count() == 0

        # the readout: frequency and values with their units
        hover_and_click(page, "spectrum-plot", 0.5, 0.5)
        page.wait_for_function(
            "() => document.querySelector('[data-testid=plot-readout] b') !== null", timeout=10_000
        )
        readout = page.get_by_test_id("plot-readout").text_content()
        assert "Hz" in readout and "N²/Hz" in readout, readout
        page.screenshot(path=str(artifacts / f"plot-tools-hover-{width}.png"))

        # harmonic cursor: a click gives f₀, h·f₀ marked and labelled
        tools = page.get_by_test_id("spectrum-plot-tools")
        tools.get_by_test_id("cursor-mode").get_by_label("harmonic").check()
        before = rendered(page, "spectrum-plot")
        hover_and_click(page, "spectrum-plot", 0.35, 0.5, click=True)
        wait_rendered(page, "spectrum-plot", before + 1)
        marks = [s for s in layout_of(page, "spectrum-plot")["shapes"] if s.get("name") == "cursor:harmonic"]
        assert len(marks) >= 2
        f0 = marks[0]["x0"]
        assert [round(m["x0"] / f0, 6) for m in marks] == list(range(1, len(marks) + 1))
        assert "harmonics marked" in page.get_by_test_id("harmonic-readout").text_content()
        page.screenshot(path=str(artifacts / f"plot-tools-harmonic-{width}.png"))
        page.get_by_test_id("harmonic-clear").click()
        page.wait_for_function(
            "() => !(document.querySelector('[data-testid=spectrum-plot]').layout.shapes || [])"
            ".some(s => s.name === 'cursor:harmonic')",
            timeout=10_000,
        )

        # delta cursor: two clicks, Δf and the ratio in dB
        tools.get_by_test_id("cursor-mode").get_by_label("delta").check()
        hover_and_click(page, "spectrum-plot", 0.3, 0.5, click=True)
        page.get_by_test_id("delta-readout").filter(has_text="Click point B").wait_for()
        hover_and_click(page, "spectrum-plot", 0.6, 0.5, click=True)
        page.get_by_test_id("delta-readout").filter(has_text="Δ =").wait_for()
        text = page.get_by_test_id("delta-readout").text_content()
        assert "Hz" in text and "dB" in text, text
        page.screenshot(path=str(artifacts / f"plot-tools-delta-{width}.png"))

        # dB: the reference on the axis title, then a typed range in dB
        before = rendered(page, "spectrum-plot")
        tools.get_by_test_id("y-scale").get_by_label("dB").check()
        wait_rendered(page, "spectrum-plot", before + 1)
        axes = layout_of(page, "spectrum-plot")["axes"]
        assert axes["yaxis"]["title"]["text"] == "PSD [dB re 1 N²/Hz]" and axes["yaxis"]["type"] == "linear"
        page.get_by_test_id("range-xMin").fill("1")
        page.get_by_test_id("range-xMax").fill("400")
        page.get_by_test_id("range-yMin").fill("-160")
        page.get_by_test_id("range-yMax").fill("-20")
        before = rendered(page, "spectrum-plot")
        page.get_by_test_id("range-apply").click()
        wait_rendered(page, "spectrum-plot", before + 1)
        axes = layout_of(page, "spectrum-plot")["axes"]
        assert axes["yaxis"]["range"] == [-160, -20]
        assert [round(v, 6) for v in axes[bottom]["range"]] == [0.0, round(math.log10(400), 6)]
        page.get_by_test_id("range-xMin").fill("0")  # not on a log axis
        page.get_by_test_id("range-apply").click()
        page.get_by_test_id("range-error").wait_for()

        # peaks: the table with frequency, value, S/N and a label on the plot
        page.get_by_test_id("range-auto").click()
        page.get_by_test_id("show-peaks").check()
        page.get_by_test_id("peak-table").wait_for()
        rows = page.get_by_test_id("peak-table").locator("tbody tr")
        assert rows.count() >= 6
        labels = [
            a for a in layout_of(page, "spectrum-plot")["annotations"] if a.get("name") == "cursor:peak"
        ]
        assert labels and labels[0]["text"] == "P1"
        page.screenshot(path=str(artifacts / f"plot-tools-db-peaks-{width}.png"), full_page=True)
        assert page.evaluate("document.documentElement.scrollWidth <= window.innerWidth")

        # --- the waterfall ---------------------------------------------------------------------------
        waterfall = run_analysis(browser, live_server, account, "waterfall", {"run_names": list(DEMO_RUNS)})
        page.goto(waterfall)
        wait_rendered(page, "waterfall-plot")
        assert page.get_by_role("heading", level=1).text_content().startswith("Waterfall of ")
        drawn = layout_of(page, "waterfall-plot")
        colours = [t["colour"] for t in drawn["traces"] if t["role"] == "order-line"]
        assert colours and "#ffffff" not in colours and "#c7c7c7" not in colours
        assert sum(t["role"] == "order-outline" for t in drawn["traces"]) == len(colours)
        page.screenshot(path=str(artifacts / f"plot-tools-waterfall-{width}.png"), full_page=True)

        before = rendered(page, "waterfall-plot")
        page.get_by_test_id("waterfall-view").get_by_label("3D surface").check()
        wait_rendered(page, "waterfall-plot", before + 1)
        types = {t["type"] for t in layout_of(page, "waterfall-plot")["traces"]}
        assert "surface" in types and "scatter3d" in types and "heatmap" not in types
        page.locator("[data-testid=waterfall-plot]").scroll_into_view_if_needed()
        page.screenshot(path=str(artifacts / f"plot-tools-surface-{width}.png"))

        # the order cut: 1N against speed, computed on the server
        page.get_by_test_id("order-cut-order").select_option("1N")
        wait_rendered(page, "order-cut-plot")
        cut = plot_json(page, "order-cut-plot")
        (trace,) = [t for t in cut["data"] if (t.get("meta") or {}).get("role") == "order-cut"]
        assert trace["n"] == len(DEMO_RUNS)
        assert cut["layout"]["xaxis"]["title"]["text"] == "Speed [rpm]"
        page.locator("[data-testid=order-cut-plot]").scroll_into_view_if_needed()
        page.screenshot(path=str(artifacts / f"plot-tools-order-cut-{width}.png"))

        # the slice at one speed carries the same tools
        page.get_by_test_id("slice-speed").select_option(label="3,000\u00a0rpm")
        wait_rendered(page, "waterfall-slice")
        page.get_by_test_id("waterfall-slice-tools").wait_for()
        assert page.evaluate("document.documentElement.scrollWidth <= window.innerWidth")
    finally:
        context.close()
