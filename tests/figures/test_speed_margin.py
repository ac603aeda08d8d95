"""Margin-vs-speed figure: the margin trace on a speed axis in rpm and a dB axis, the worst case marked
with its speed, margin, frequency and axis, crossings as markers, per-axis traces, failing region red."""

from __future__ import annotations

import math

import numpy as np
import pytest

from dmhub.figures import WorstSpeed, margin_vs_speed_figure, to_json_dict
from dmhub.figures.style import VERDICT_COLOURS


def test_margin_against_speed_marks_the_worst_case_and_the_crossings() -> None:
    speed = np.linspace(1000.0, 6000.0, 6)
    margin = 20 * np.log10(0.5 / (2.5e-6 * (speed * 2 * math.pi / 60) ** 2))  # a line C·Ω² under a flat limit
    fx, fy = margin, margin + 3.0
    worst = WorstSpeed(6000.0, float(margin[-1]), 100.0, "Fx")
    fig = to_json_dict(
        margin_vs_speed_figure(
            speed,
            margin,
            worst=worst,
            axis_margins={"Fx": fx, "Fy": fy},
            point_kinds=["end", "uniform", "breakpoint", "uniform", "mode", "end"],
        )
    )
    roles = [t["meta"]["role"] for t in fig["data"]]
    assert roles == ["axis-margin", "axis-margin", "margin", "crossing", "worst-case"]
    main = fig["data"][2]
    np.testing.assert_allclose(main["x"], speed)
    np.testing.assert_allclose(main["y"], margin, atol=1e-6)
    assert main["meta"]["verdict"] == "fail" and main["line"]["color"] == VERDICT_COLOURS["fail"]
    assert fig["data"][3]["x"] == [3000.0, 5000.0] and fig["data"][3]["meta"]["count"] == 2
    marker = fig["data"][4]
    assert marker["x"] == [6000.0] and marker["y"][0] == pytest.approx(worst.margin_db, abs=1e-6)
    assert marker["meta"]["axis"] == "Fx" and marker["meta"]["freq_hz"] == 100.0
    layout = fig["layout"]
    assert layout["meta"]["kind"] == "margin-vs-speed" and layout["meta"]["units"] == {"x": "rpm", "y": "dB"}
    assert (
        layout["xaxis"]["title"]["text"] == "Speed [rpm]"
        and layout["yaxis"]["title"]["text"] == "Margin [dB]"
    )
    assert "at 6000 rpm, 100 Hz (Fx)" in layout["annotations"][0]["text"]
    failing = layout["shapes"][0]
    assert failing["name"] == "failing" and failing["y1"] == 0.0 and failing["y0"] < float(margin.min())


def test_speeds_where_nothing_was_judged_are_gaps_and_a_passing_sweep_is_green() -> None:
    speed = np.array([100.0, 200.0, 300.0])
    margin = np.array([np.nan, 4.0, 2.0])
    fig = to_json_dict(margin_vs_speed_figure(speed, margin, worst=WorstSpeed(300.0, 2.0, 50.0, "Fx")))
    main = next(t for t in fig["data"] if t["meta"]["role"] == "margin")
    assert main["y"][0] is None and main["meta"]["verdict"] == "pass"
    assert main["line"]["color"] == VERDICT_COLOURS["pass"]
    with pytest.raises(ValueError, match="same non-empty shape"):
        margin_vs_speed_figure(speed, margin[:2], worst=None)
