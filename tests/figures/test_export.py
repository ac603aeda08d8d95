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
