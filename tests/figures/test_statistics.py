"""Statistics figures (dmhub.figures.statistics): bands at mean ± σ / 3σ, time-rate value, moving stats."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

from dmhub.figures.statistics import moving_statistics_figure, statistics_figure
from dmhub.science.stats import moving_statistics, time_statistics

FS = 1000.0


@pytest.fixture(scope="module")
def signal() -> np.ndarray:
    rng = np.random.default_rng(9)
    t = np.arange(20_000) / FS
    x = np.vstack([0.2 + 0.05 * rng.standard_normal(t.size), 1e-3 * np.sin(2 * np.pi * 3.0 * t)])
    return x


def test_bands_and_statistics_match_the_result(signal: np.ndarray, as_json: Any, by_role: Any) -> None:
    stats = time_statistics(signal, FS, unit="N m")
    fig = as_json(statistics_figure(signal, FS, stats, channel=0, channel_name="Mz", max_points=2000))
    layout = fig["layout"]
    assert layout["meta"]["kind"] == "statistics" and layout["meta"]["units"] == {"x": "s", "y": "N m"}
    assert layout["xaxis"]["title"]["text"] == "Time [s]" and layout["yaxis"]["title"]["text"] == "Mz [N m]"
    mean, sigma = float(stats.mean[0]), float(stats.sigma_time[0])
    (mean_trace,) = by_role(fig, "mean")
    assert mean_trace["y"] == [mean, mean]
    bands = {t["meta"]["band"]: t for t in by_role(fig, "band")}
    assert set(bands) == {"sigma", "three_sigma"}
    assert bands["sigma"]["meta"]["lower"] == pytest.approx(mean - sigma, rel=1e-15)
    assert bands["sigma"]["meta"]["upper"] == pytest.approx(mean + sigma, rel=1e-15)
    assert bands["three_sigma"]["meta"]["half_width"] == pytest.approx(3 * sigma, rel=1e-15)
    assert (
        min(bands["three_sigma"]["y"]) == pytest.approx(mean - 3 * sigma)
        and bands["sigma"]["fill"] == "toself"
    )
    rate = by_role(fig, "time-rate")
    assert sorted(t["y"][0] for t in rate) == [
        pytest.approx(mean - float(stats.time_rate_value[0])),
        pytest.approx(mean + float(stats.time_rate_value[0])),
    ]
    (series,) = by_role(fig, "series")
    assert len(series["x"]) <= 2000
    assert max(series["y"]) == signal[0].max() and min(series["y"]) == signal[0].min()
    numbers = layout["meta"]["statistics"]
    assert numbers["peak_to_peak"] == pytest.approx(float(stats.peak_to_peak[0]))
    assert numbers["zero_to_peak"] == pytest.approx(float(stats.peak_to_peak[0]) / 2)
    assert numbers["three_sigma"] == pytest.approx(3 * numbers["sigma"])
    # a Gaussian's 99.7 % value is close to its 3σ
    assert numbers["time_rate_value"] == pytest.approx(numbers["three_sigma"], rel=0.05)


def test_set_sigma_and_single_channel(signal: np.ndarray, as_json: Any, by_role: Any) -> None:
    stats = time_statistics(signal[1], FS, sigma_form="set", unit="N")
    fig = as_json(statistics_figure(signal[1], FS, stats, bands=("sigma",), show_time_rate=False))
    (band,) = by_role(fig, "band")
    assert band["meta"]["half_width"] == pytest.approx(float(stats.sigma_set), rel=1e-15)
    assert float(stats.sigma_set) == pytest.approx(1e-3 / math.sqrt(2), rel=1e-3)
    assert by_role(fig, "time-rate") == []
    with pytest.raises(ValueError, match="single channel"):
        statistics_figure(signal[1], FS, stats, channel=1)
    with pytest.raises(ValueError, match="band='two_sigma'"):
        statistics_figure(signal[1], FS, stats, bands=("two_sigma",))  # type: ignore[arg-type]


def test_moving_statistics_figure(signal: np.ndarray, as_json: Any, by_role: Any) -> None:
    moving = moving_statistics(signal, FS, window_s=2.0, step_s=1.0, unit="N m")
    fig = as_json(moving_statistics_figure(moving, channel=0, channel_name="Mz", x=signal))
    layout = fig["layout"]
    assert layout["meta"]["kind"] == "moving-statistics"
    assert layout["xaxis"]["title"]["text"] == "Time (window centre) [s]"
    assert layout["yaxis"]["title"]["text"] == "Mz [N m]"
    lines = {t["meta"]["statistic"]: t for t in by_role(fig, "moving")}
    assert list(lines) == ["mean", "rms", "zero_to_peak", "peak_to_peak"]
    np.testing.assert_allclose(lines["rms"]["y"], moving.rms[0], rtol=1e-15)
    np.testing.assert_allclose(lines["mean"]["x"], moving.time_s, rtol=1e-15)
    (band,) = by_role(fig, "band")
    (edge,) = by_role(fig, "band-edge")
    np.testing.assert_allclose(
        np.array(band["y"]) - np.array(edge["y"]), 2 * moving.three_sigma[0], rtol=1e-12
    )
    assert band["fill"] == "tonexty"
    assert len(by_role(fig, "series")) == 1
