"""Requirement envelope figure (dmhub.figures.envelope): rows by unit, exact values at the segment ends,
steps and gaps drawn as they are, log-log axes with units."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

from dmhub.figures import requirement_figure
from dmhub.figures.envelope import envelope_curve
from dmhub.science.envelope import (
    AxisEnvelope,
    EnvelopeLine,
    PowerLawSegment,
    TableSegment,
    type_m_wheel_requirement,
)
from dmhub.science.representations import SpectralQuantity


def _at(trace: dict[str, Any], f: float) -> float | None:
    """The drawn value at exactly ``f`` (the curve holds every segment end)."""
    x = np.asarray(trace["x"], dtype=float)
    (i,) = np.flatnonzero(np.isclose(x, f, rtol=1e-15, atol=0))
    return trace["y"][i]


def test_type_m_two_rows_log_log_exact_at_the_ends(as_json: Any, by_role: Any) -> None:
    requirement = type_m_wheel_requirement(manufacturing_margin_db=6.0)
    fig = as_json(requirement_figure(requirement.lines))
    layout = fig["layout"]
    assert layout["meta"]["kind"] == "requirement"
    assert layout["meta"]["rows"] == ["N rms", "N m rms"]
    assert layout["yaxis"]["title"]["text"] == "Narrowband RMS [N rms]"
    assert layout["yaxis2"]["title"]["text"] == "Narrowband RMS [N m rms]"
    assert layout["xaxis2"]["title"]["text"] == "Frequency [Hz]"
    assert all(layout[k]["type"] == "log" for k in ("xaxis", "yaxis", "xaxis2", "yaxis2"))

    envelopes = by_role(fig, "envelope")
    assert len(envelopes) == 12  # 2 lines × 6 axes
    by_key = {(t["meta"]["line"], t["meta"]["axis"]): t for t in envelopes}
    spec_mx = by_key[("specification", "Mx")]
    # the lines in their order: the first solid, the second dotted
    assert layout["meta"]["lines"] == ["manufacturing target", "specification"]
    assert spec_mx["yaxis"] == "y2" and spec_mx["line"]["dash"] == "dot"
    assert by_key[("manufacturing target", "Mx")]["line"]["dash"] == "solid"
    assert spec_mx["meta"]["unit"] == "N m rms" and spec_mx["meta"]["band_hz"] == [10.0, 200.0]
    # 4e-5·f² N m on [10, 100] Hz, 0.4 N m on (100, 200] Hz: exact at the ends, straight in between.
    assert _at(spec_mx, 10.0) == pytest.approx(4e-3, rel=1e-12)
    assert _at(spec_mx, 100.0) == pytest.approx(0.4, rel=1e-12)
    assert _at(spec_mx, 200.0) == pytest.approx(0.4, rel=1e-12)
    x, y = np.asarray(spec_mx["x"], float), np.asarray(spec_mx["y"], float)
    low = (x >= 10) & (x <= 100)
    np.testing.assert_allclose(y[low], 4e-5 * x[low] ** 2, rtol=1e-12)
    np.testing.assert_allclose(y[x > 100.0], 0.4, rtol=1e-12)
    spec_fx = by_key[("specification", "Fx")]
    assert spec_fx["yaxis"] == "y" and spec_fx["line"]["color"] != spec_mx["line"]["color"]
    # 6 dB below: a factor 10^(-6/20)
    manuf = by_key[("manufacturing target", "Mx")]
    assert _at(manuf, 100.0) == pytest.approx(0.4 * 10 ** (-6 / 20), rel=1e-12)
    # the segment ends are marked
    vertices = [t for t in by_role(fig, "envelope-vertex") if t["meta"]["axis"] == "Mx"]
    assert sorted(vertices[0]["x"]) == [10.0, 100.0, 100.0, 200.0]
    assert len(fig["data"]) == 24


def test_a_step_is_drawn_and_a_gap_is_a_break(as_json: Any, by_role: Any) -> None:
    psd = SpectralQuantity("psd", "N")
    env = AxisEnvelope(
        "Fz",
        psd,
        (
            PowerLawSegment(1e-4, 0.0, 10.0, 50.0, include_max=True),
            PowerLawSegment(1e-3, -1.0, 50.0, 80.0, include_min=False),  # a jump at 50 Hz: 1e-4 → 2e-5
            TableSegment((100.0, 1000.0), (1e-6, 1e-4)),  # after a gap 80–100 Hz
        ),
        allow_gaps=True,
    )
    fig = as_json(requirement_figure([EnvelopeLine("spec", (env,))], x_log=False, y_log=True))
    (trace,) = by_role(fig, "envelope")
    assert fig["layout"]["xaxis"]["type"] == "linear" and fig["layout"]["yaxis"]["type"] == "log"
    assert fig["layout"]["yaxis"]["title"]["text"] == "PSD [N²/Hz]"
    assert trace["meta"]["continuous"] is False and trace["connectgaps"] is False
    assert _at(trace, 50.0) == pytest.approx(1e-4)  # owned by the left segment
    x = np.asarray(trace["x"], float)
    y = np.array([math.nan if v is None else v for v in trace["y"]])
    just_after = np.flatnonzero(np.isclose(x, 50.0 * (1 + 1e-9), rtol=1e-13))[0]
    assert y[just_after] == pytest.approx(1e-3 / 50.0, rel=1e-6)  # the step, drawn within 1e-9·f
    gap = (x > 80.0 * (1 + 1e-8)) & (x < 100.0 * (1 - 1e-8))
    assert gap.any() and np.all(np.isnan(y[gap]))
    # log-log interpolation of the table: 1e-6 · (f/100)² between 100 and 1000 Hz
    table = (x >= 100.0) & (x <= 1000.0)
    np.testing.assert_allclose(y[table], 1e-6 * (x[table] / 100.0) ** 2, rtol=1e-9)


def test_curve_samples_and_validation() -> None:
    env = type_m_wheel_requirement().lines[0].axis("Fx")
    freq, limit = envelope_curve(env, n_points=50)
    assert freq[0] == 10.0 and freq[-1] == 200.0 and np.all(np.diff(freq) > 0)
    assert np.all(np.isfinite(limit))
    with pytest.raises(ValueError, match="at least one"):
        requirement_figure([])
    with pytest.raises(ValueError, match="n_points"):
        requirement_figure(type_m_wheel_requirement().lines, n_points=1)
