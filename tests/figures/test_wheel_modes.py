"""Figures of the fitted structural modes: amplification curve, mode lines on the waterfall and Campbell."""

from __future__ import annotations

import math

import numpy as np
import plotly.graph_objects as go  # type: ignore[import-untyped]
import pytest

from dmhub.figures.campbell import campbell_figure
from dmhub.figures.waterfall import waterfall_figure_from_arrays
from dmhub.figures.wheel_modes import amplification_figure, fitted_modes_from_summary
from dmhub.science.dynamics.wheel import WheelStructure, campbell_diagram
from dmhub.science.dynamics.wheel_modes import FittedMode, fit_harmonics_with_modes, mode_gain

RPM = 2 * math.pi / 60


def _fixed(f: float = 150.0, z: float = 0.03) -> FittedMode:
    return FittedMode("fixed", f, 0.1, z, 0.002, None, None, "compliance", True)


def _whirl() -> FittedMode:
    return FittedMode("backward_whirl", 110.0, 0.2, 0.04, 0.003, 1.2, 0.01, "compliance", True)


def _roles(fig: go.Figure) -> list[str]:
    return [t.meta["role"] for t in fig.data]


def test_amplification_figure_of_a_joint_fit() -> None:
    speed = np.linspace(1000, 4000, 12) * RPM
    h = np.array([1.0, 2.0, 4.7])
    f = np.outer(h, speed) / (2 * math.pi)
    amp = np.array([5e-6, 3e-7, 8e-8])[:, None] * speed**2 * mode_gain("fixed", 150.0, 0.03, None, f, speed)
    fit = fit_harmonics_with_modes(speed, h, amp)
    ratios = [(f"{hm.h:g}N", hm.h, hm.speed_rad_s, hm.measured_amplification) for hm in fit.harmonics]
    fig = amplification_figure(ratios, fit.modes, component="Fx")
    roles = _roles(fig)
    assert roles.count("measured-amplification") == 3
    assert roles.count("fitted-amplification") == 1 and roles.count("fitted-mode") == 1
    assert fig.layout.xaxis.type == "log" and fig.layout.yaxis.type == "log"
    assert "[Hz]" in fig.layout.xaxis.title.text
    assert fig.layout.meta["units"] == {"x": "Hz", "y": "1"}
    # the 4.7N markers sit at h·Ω/2π and, noise-free, on the fitted curve |G(f)|
    marker = fig.data[2]
    np.testing.assert_allclose(marker.x, 4.7 * speed / (2 * math.pi), rtol=1e-12)
    np.testing.assert_allclose(marker.y, fit.modes[0].gain_at(marker.x, 0.0), rtol=1e-3)
    curve = next(t for t in fig.data if t.meta["role"] == "fitted-amplification")
    assert float(np.max(curve.y)) == pytest.approx(1 / (2 * 0.03), rel=0.1)  # peak ≈ 1/(2ζ)
    line = next(t for t in fig.data if t.meta["role"] == "fitted-mode")
    assert list(line.x) == pytest.approx([fit.modes[0].freq_hz] * 2)


def test_amplification_figure_with_a_whirl_branch_draws_one_curve_per_harmonic() -> None:
    speed = np.linspace(100.0, 400.0, 5)
    ratios = [("2N", 2.0, speed, np.ones(5)), ("4.7N", 4.7, speed, np.ones(5))]
    fig = amplification_figure(ratios, [_whirl()])
    assert _roles(fig).count("fitted-amplification") == 2
    assert "fitted-mode" not in _roles(fig)


def test_mode_lines_on_the_waterfall() -> None:
    speed = np.linspace(1000, 4000, 7) * RPM
    freq = np.arange(0.0, 400.0, 0.5)
    fig = waterfall_figure_from_arrays(
        speed, freq, np.ones((7, freq.size)), quantity="psd", unit="N", modes=[_fixed(), _whirl()]
    )
    lines = [t for t in fig.data if t.meta["role"] == "fitted-mode"]
    assert len(lines) == 2
    fixed, whirl = lines
    assert list(fixed.x) == [150.0, 150.0]  # frequency on x: a vertical line at f_n
    assert list(fixed.y) == pytest.approx([1000.0, 4000.0])  # rpm
    # whirl: ω_b(Ω) falls with speed (eq. V-9) and starts below f₀
    assert whirl.x[0] < 110.0 and np.all(np.diff(whirl.x) < 0)
    assert fig.layout.meta["fitted_modes"][0]["freq_hz"] == 150.0


def test_mode_lines_on_the_campbell_diagram() -> None:
    structure = WheelStructure(
        5.0,
        4.4e6,
        30.0,
        0.02,
        0.024,
        9.5e3,
        0.3,
    )
    diagram = campbell_diagram(structure, np.linspace(0.0, 600.0, 50), [1.0, 2.0])
    fig = campbell_figure(diagram, fitted_modes=[_fixed(140.0), _whirl()])
    lines = [t for t in fig.data if t.meta["role"] == "fitted-mode"]
    assert len(lines) == 2
    assert list(lines[0]["y"]) == [140.0, 140.0]  # speed on x: horizontal at f_n
    expected = _whirl().natural_freq_hz(np.asarray(lines[1]["x"]) * RPM)
    np.testing.assert_allclose(lines[1]["y"], expected, rtol=1e-12)


def test_fitted_modes_round_trip_through_a_summary() -> None:
    mode = _whirl()
    entry = {k: getattr(mode, k) for k in mode.__dataclass_fields__}
    assert fitted_modes_from_summary([entry]) == (mode,)
