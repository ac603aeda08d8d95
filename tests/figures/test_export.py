"""Static export through kaleido and the local Chromium (dmhub.figures.export)."""

from __future__ import annotations

import numpy as np
import pytest

from dmhub.figures import ComplianceAxis, compliance_figure, spectrum_figure_from_arrays
from dmhub.figures.export import (
    ExportUnavailableError,
    browser_available,
    export_figure,
    export_figures,
    resolve_browser_path,
)

needs_chromium = pytest.mark.skipif(
    not browser_available(), reason=f"no Chromium at {resolve_browser_path()} (set BROWSER_PATH)"
)


def _figures() -> tuple[object, object]:
    freq = np.linspace(1.0, 500.0, 3000)
    psd = 1e-6 / freq + 1e-9
    psd[600] = 1e-3
    spectrum = spectrum_figure_from_arrays(freq, psd, quantity="psd", unit="N", channel_names=["Fx"])
    limit = np.full(freq.size, 1e-4)
    verdict = np.where(psd > limit, "fail", "pass")
    compliance = compliance_figure(
        ComplianceAxis("Fx", freq, psd, limit, verdict, quantity="PSD", unit="N²/Hz")
    )
    return spectrum, compliance


@needs_chromium
def test_svg_export_is_vector_and_offline() -> None:
    spectrum, compliance = _figures()
    svg_spectrum, svg_compliance = export_figures([spectrum, compliance], format="svg")
    for svg in (svg_spectrum, svg_compliance):
        text = svg.decode("utf-8")
        assert text.startswith("<svg") and "<path" in text
        assert 'width="900"' in text
    assert "PSD [N²/Hz]" in svg_spectrum.decode("utf-8")  # the axis title is text in the SVG
    assert "Fx: FAIL" in svg_compliance.decode("utf-8")


def test_missing_browser_is_reported(monkeypatch: pytest.MonkeyPatch) -> None:
    spectrum, _ = _figures()
    missing = "/nonexistent/chromium"
    monkeypatch.setenv("BROWSER_PATH", missing)
    assert resolve_browser_path() == missing and not browser_available()
    with pytest.raises(ExportUnavailableError, match="BROWSER_PATH"):
        export_figure(spectrum)
    assert resolve_browser_path("/explicit") == "/explicit"
    monkeypatch.delenv("BROWSER_PATH")
    assert resolve_browser_path() == "/usr/bin/chromium"


@needs_chromium
def test_bad_format_is_rejected_before_starting_a_browser() -> None:
    spectrum, _ = _figures()
    with pytest.raises(ValueError, match="format='gif'"):
        export_figure(spectrum, format="gif")  # type: ignore[arg-type]


@needs_chromium
def test_the_browser_is_kept_alive_between_calls_and_closed_when_idle() -> None:
    from dmhub.figures.export import KeptAliveRenderer, _options
    from dmhub.figures.serialize import to_json_dict

    spectrum, _ = _figures()
    fig = to_json_dict(spectrum)
    specs = [(fig, _options(fig, "svg", None, None, 1.0))]
    kopts = {"n": 1, "timeout": 60.0, "mathjax": False, "path": resolve_browser_path()}
    renderer = KeptAliveRenderer(kopts, idle_s=2.0)
    try:
        first = renderer.render(specs, timeout_s=60)
        second = renderer.render(specs, timeout_s=60)
        assert renderer.sessions_started == 1 and renderer.is_running()
        for svg in (first[0], second[0]):
            assert svg.decode("utf-8").startswith("<svg") and "PSD [N²/Hz]" in svg.decode("utf-8")
        import time

        deadline = time.monotonic() + 20
        while renderer.is_running() and time.monotonic() < deadline:
            time.sleep(0.2)
        assert not renderer.is_running()  # idle for 2 s: the browser was closed
        renderer.render(specs, timeout_s=60)  # ... and a new call starts a fresh one
        assert renderer.sessions_started == 2
    finally:
        renderer.close()
    assert not renderer.is_running()


@needs_chromium
def test_a_one_off_session_gives_the_same_image() -> None:
    spectrum, _ = _figures()
    kept = export_figure(spectrum, format="svg")
    alone = export_figures([spectrum], format="svg", keep_alive=False)[0]
    assert kept.decode("utf-8").count("<path") == alone.decode("utf-8").count("<path")
