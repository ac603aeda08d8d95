"""Conventions every builder keeps (ARCHITECTURE convention 10): title, units on every axis, meta kind
and units, default size, strict JSON, no external resources, small embedded template."""

from __future__ import annotations

import json
import re
from collections.abc import Callable

import numpy as np
import plotly.graph_objects as go
import pytest

from dmhub.figures import (
    ComplianceAxis,
    LineSeries,
    WorstSpeed,
    campbell_figure,
    compliance_figure,
    margin_vs_speed_figure,
    moving_statistics_figure,
    requirement_figure,
    spectrogram_figure,
    spectrum_figure_from_arrays,
    statistics_figure,
    stem_figure,
    timeseries_figure,
    to_json_dict,
    validity_figure,
    waterfall_figure,
    waterfall_speed_figure,
    waveform_figure,
    waveform_fourier_figure,
)
from dmhub.science.dynamics.stepper import ideal_waveform, ideal_waveform_fourier
from dmhub.science.dynamics.wheel import campbell_diagram
from dmhub.science.envelope import type_m_wheel_requirement
from dmhub.science.stats import moving_statistics, time_statistics
from dmhub.science.timefreq import spectrogram
from tests.figures.test_campbell import SPEEDS, WHEEL
from tests.figures.test_gyro import _map
from tests.figures.test_waterfall import synthetic_waterfall

RNG = np.random.default_rng(0)
X = RNG.standard_normal((2, 6000))
FREQ = np.linspace(1.0, 1000.0, 3000)


def _builders() -> dict[str, Callable[[], go.Figure]]:
    wf = synthetic_waterfall(n_speeds=6, n_channels=1)
    stats = time_statistics(X[0], 1000.0, unit="N")
    return {
        "spectrum": lambda: spectrum_figure_from_arrays(FREQ, 1.0 / FREQ, quantity="psd", unit="N"),
        "waterfall": lambda: waterfall_figure(wf, orders={"1N": 1}),
        "waterfall-slice": lambda: waterfall_speed_figure(wf, speed=1000.0, orders={"1N": 1}),
        "margin-vs-speed": lambda: margin_vs_speed_figure(
            np.linspace(1000.0, 6000.0, 11),
            -np.linspace(-3.0, 2.0, 11),
            worst=WorstSpeed(6000.0, -2.0, 100.0, "Fx"),
            point_kinds=["end"] + ["uniform"] * 4 + ["breakpoint"] + ["uniform"] * 4 + ["end"],
        ),
        "campbell": lambda: campbell_figure(campbell_diagram(WHEEL, SPEEDS, [1.0, 2.0])),
        "line-stems": lambda: stem_figure(LineSeries("Fx", [10.0, 20.0], [1.0, 0.5], unit="N")),
        "compliance": lambda: compliance_figure(
            ComplianceAxis(
                "Fx", FREQ, 1.0 / FREQ, np.full(FREQ.size, 0.01), np.where(1.0 / FREQ > 0.01, "fail", "pass")
            )
        ),
        "timeseries": lambda: timeseries_figure(X, 1000.0, units="N"),
        "spectrogram": lambda: spectrogram_figure(spectrogram(X[0], 1000.0, segment_samples=256, unit="N")),
        "statistics": lambda: statistics_figure(X[0], 1000.0, stats),
        "moving-statistics": lambda: moving_statistics_figure(
            moving_statistics(X[0], 1000.0, window_s=1.0, unit="N")
        ),
        "waveform": lambda: waveform_figure(
            ideal_waveform("rectangular", 1000.0, 1.0, h_m_n_m_s=1e-3, tau_m_s=0.1, period_s=0.25)
        ),
        "waveform-lines": lambda: waveform_fourier_figure(
            ideal_waveform_fourier("rectangular", h_m_n_m_s=1e-3, tau_m_s=0.1, period_s=0.25)
        ),
        "gyro-validity": lambda: validity_figure(_map()),
        "requirement": lambda: requirement_figure(type_m_wheel_requirement().lines),
    }


BUILDERS = _builders()
_UNIT_IN_TITLE = re.compile(r"\[[^\]]+\]$")


@pytest.mark.parametrize("kind", list(BUILDERS))
def test_builder_conventions(kind: str) -> None:
    fig = BUILDERS[kind]()
    text = json.dumps(to_json_dict(fig), allow_nan=False)
    out = json.loads(text)
    layout = out["layout"]
    assert layout["meta"]["kind"] == kind
    assert layout["meta"]["units"]["x"] and layout["meta"]["units"]["y"]
    assert layout["title"]["text"]
    assert 300 <= layout["width"] <= 2000 and 300 <= layout["height"] <= 2000
    axes = [k for k in layout if re.fullmatch(r"[xy]axis\d*", k)]
    assert axes
    titled = [layout[k]["title"]["text"] for k in axes if layout[k].get("title", {}).get("text")]
    assert titled and all(_UNIT_IN_TITLE.search(t) for t in titled), titled
    # every trace says what it is
    assert out["data"] and all((t.get("meta") or {}).get("role") for t in out["data"])
    # nothing to fetch: no URL, no MathJax
    assert "http" not in text and "$$" not in text
    # our small template, not plotly's 7 kB default
    assert len(json.dumps(layout["template"])) < 1500
