"""Ideal waveform profiles of fig. 9.2-3 (dmhub.figures.waveform)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

from dmhub.figures.waveform import waveform_figure, waveform_fourier_figure
from dmhub.science.dynamics.stepper import ideal_waveform, ideal_waveform_fourier

H_M = 2e-3  # N m s
TAU_M = 15.6e-3
PERIOD = 46.8e-3 / 3  # 3 pulses per 46.8 ms (slew, table 10.4.3.2-2)


def test_rectangular_impulses_survive_decimation(as_json: Any, by_role: Any) -> None:
    w = ideal_waveform("rectangular", 20_000.0, 2.0, h_m_n_m_s=H_M, tau_m_s=TAU_M * 0.5, period_s=PERIOD)
    fig = as_json(waveform_figure(w, max_points=1000))
    layout = fig["layout"]
    assert layout["meta"]["kind"] == "waveform"
    assert layout["meta"]["units"] == {"x": "s", "y": ["N m s", "N m"]}
    assert layout["yaxis"]["title"]["text"] == "Angular momentum [N m s]"
    assert layout["yaxis2"]["title"]["text"] == "Torque [N m]"
    assert layout["xaxis2"]["title"]["text"] == "Time [s]"
    (h,) = by_role(fig, "momentum")
    (tq,) = by_role(fig, "torque")
    assert len(h["x"]) <= 1000 and len(tq["x"]) <= 1000 and layout["meta"]["decimated"]
    assert max(h["y"]) == H_M and min(h["y"]) == 0.0
    # each impulse is one sample of height h_M·fs: kept by the min/max envelope
    assert max(tq["y"]) == pytest.approx(H_M * 20_000.0) == layout["meta"]["parameters"]["peak_torque_n_m"]
    assert min(tq["y"]) == pytest.approx(-H_M * 20_000.0)
    assert (
        layout["meta"]["parameters"]["kind"] == "rectangular"
        and "tau_0_s" not in layout["meta"]["parameters"]
    )


def test_trapezoidal_plateau_and_ramps(as_json: Any, by_role: Any) -> None:
    w = ideal_waveform(
        "trapezoidal", 10_000.0, 0.1, h_m_n_m_s=H_M, tau_m_s=TAU_M * 0.5, period_s=PERIOD, tau_0_s=1e-3
    )
    fig = as_json(waveform_figure(w))
    (tq,) = by_role(fig, "torque")
    assert not tq["meta"]["decimated"]  # 1000 samples: drawn as they are
    np.testing.assert_array_equal(tq["y"], w.torque_n_m)
    assert max(tq["y"]) == pytest.approx(H_M / 1e-3)  # T_M = h_M/τ_0
    assert fig["layout"]["meta"]["parameters"]["tau_0_s"] == 1e-3


def test_fourier_lines_as_stems(as_json: Any, by_role: Any) -> None:
    f = ideal_waveform_fourier(
        "rectangular", h_m_n_m_s=H_M, tau_m_s=TAU_M * 0.5, period_s=PERIOD, n_harmonics=8
    )
    fig = as_json(waveform_fourier_figure(f))
    assert fig["layout"]["meta"]["kind"] == "waveform-lines"
    assert fig["layout"]["yaxis"]["title"]["text"] == "Amplitude [N m 0-p]"
    assert fig["layout"]["yaxis"]["type"] == "linear"  # the vanishing even harmonics read as zero
    (tip,) = by_role(fig, "stem-tip")
    np.testing.assert_allclose(tip["x"], np.arange(1, 9) / PERIOD, rtol=1e-12)
    np.testing.assert_allclose(tip["y"], f.torque_amplitude_n_m, rtol=1e-15)
    assert tip["text"][0] == "n = 1"
    # impulses +h_M at 0 and −h_M at τ_M: 0-p lines (2h_M/T)·|1 − e^{−jω_nτ_M}| = (4h_M/T)·|sin(πnτ_M/T)|
    # (τ_M = T/2 here: the even harmonics vanish)
    n = np.arange(1, 9)
    expected = 4 * H_M / PERIOD * np.abs(np.sin(math.pi * n * TAU_M * 0.5 / PERIOD))
    np.testing.assert_allclose(tip["y"], expected, rtol=1e-12, atol=1e-12)
