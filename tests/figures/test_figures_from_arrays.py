"""The builders that draw a stored result or a recording read block by block: the time-series envelope
from blocks (``decimate_blocks`` = ``decimate_series`` on the whole window, any block lengths, NaN gaps),
the one-row-per-unit arrangement, and the statistics and waterfall-slice figures from plain arrays (the
same figures as their builders from science results)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

from dmhub.figures import to_json_dict
from dmhub.figures.decimate import decimate_series
from dmhub.figures.statistics import (
    moving_statistics_figure,
    moving_statistics_figure_from_arrays,
    statistics_figure,
    statistics_figure_from_arrays,
)
from dmhub.figures.timeseries import decimate_blocks, timeseries_figure
from dmhub.figures.waterfall import waterfall_speed_figure, waterfall_speed_figure_from_arrays
from dmhub.science.stats import moving_statistics, time_statistics
from dmhub.science.timefreq import RPM_PER_RAD_S
from tests.figures.test_waterfall import synthetic_waterfall

FS = 1000.0


def blocks_of(x: np.ndarray, sizes: list[int]) -> list[np.ndarray]:
    out, pos = [], 0
    for s in sizes:
        out.append(x[:, pos : pos + s])
        pos += s
    assert pos == x.shape[1]
    return out


@pytest.mark.parametrize("seed", range(6))
def test_blocks_give_the_envelope_of_the_whole_window(seed: int) -> None:
    rng = np.random.default_rng(seed)
    n = int(rng.integers(2_000, 40_000))
    x = rng.standard_normal((2, n))
    x[0, rng.integers(n)] = 50.0  # a spike
    x[1, rng.integers(n, size=30)] = np.nan  # gaps
    i0 = int(rng.integers(0, n // 3))
    i1 = int(rng.integers(2 * n // 3, n + 1))
    cuts = np.sort(rng.choice(np.arange(1, i1 - i0), size=int(rng.integers(0, 12)), replace=False))
    sizes = np.diff(np.concatenate([[0], cuts, [i1 - i0]])).tolist()
    max_points = int(rng.integers(2, 3000))
    got = decimate_blocks(
        blocks_of(x[:, i0:i1], sizes), fs=FS, t0_s=2.5, start_index=i0, stop_index=i1, max_points=max_points
    )
    for c in range(2):
        want = decimate_series(
            x[c], FS, t0_s=2.5, max_points=max_points, time_range_s=(2.5 + i0 / FS, 2.5 + (i1 - 1) / FS)
        )
        assert (want.start_index, want.stop_index) == (i0, i1)
        np.testing.assert_array_equal(got[c].source_index, want.source_index)
        np.testing.assert_array_equal(got[c].time_s, want.time_s)
        np.testing.assert_array_equal(got[c].value, want.value)  # NaN where a bucket is all gap
        assert got[c].bucket_samples == want.bucket_samples and got[c].decimated == want.decimated
    window = x[0, i0:i1]
    assert np.nanmax(got[0].value) == window.max()


def test_blocks_validation() -> None:
    x = np.zeros((1, 10))
    with pytest.raises(ValueError, match="blocks hold 10 samples, the window 12"):
        decimate_blocks([x], fs=FS, start_index=0, stop_index=12)
    with pytest.raises(ValueError, match="holds no sample"):
        decimate_blocks([], fs=FS, start_index=5, stop_index=5)
    with pytest.raises(ValueError, match="max_points=1"):
        decimate_blocks([x], fs=FS, start_index=0, stop_index=10, max_points=1)


def test_one_row_per_unit(as_json: Any, by_role: Any) -> None:
    x = np.random.default_rng(3).standard_normal((4, 5000))
    fig = as_json(
        timeseries_figure(
            x,
            FS,
            units=["N", "N m", "N", "N m"],
            channel_names=["Fx", "Mx", "Fy", "My"],
            quantity=["Force", "Torque", "Force", "Torque"],
            arrangement="units",
            max_points=500,
        )
    )
    layout = fig["layout"]
    assert [t.get("yaxis", "y") for t in fig["data"]] == ["y", "y2", "y", "y2"]
    assert (
        layout["yaxis"]["title"]["text"] == "Force [N]"
        and layout["yaxis2"]["title"]["text"] == "Torque [N m]"
    )
    assert layout["xaxis2"]["title"]["text"] == "Time [s]" and layout["xaxis"]["title"]["text"] == ""
    assert layout["showlegend"] is True and layout["meta"]["arrangement"] == "units"
    assert layout["height"] == 230 * 2 + 120
    # by default a row is titled with its channels
    fig = as_json(timeseries_figure(x[:2], FS, units="N", channel_names=["Fx", "Fy"], arrangement="units"))
    assert fig["layout"]["yaxis"]["title"]["text"] == "Fx, Fy [N]" and "yaxis2" not in fig["layout"]
    with pytest.raises(ValueError, match="arrangement='rows'"):
        timeseries_figure(x, FS, arrangement="rows")  # type: ignore[arg-type]


def test_statistics_from_stored_values_is_the_statistics_figure() -> None:
    rng = np.random.default_rng(5)
    x = 0.3 + 0.02 * rng.standard_normal((2, 8000))
    stats = time_statistics(x, FS, unit="N", sigma_form="set", spike_method="mad")
    direct = to_json_dict(statistics_figure(x, FS, stats, channel=1, channel_name="Fz", max_points=900))
    values = {
        "mean": float(stats.mean[1]),
        "sigma": float(stats.sigma_set[1]),
        "three_sigma": float(stats.three_sigma[1]),
        "rms": float(stats.rms[1]),
        "time_rate_value": float(stats.time_rate_value[1]),
        "zero_to_peak": float(stats.zero_to_peak[1]),
        "peak_to_peak": float(stats.peak_to_peak[1]),
    }
    stored = to_json_dict(
        statistics_figure_from_arrays(
            x[1],
            FS,
            statistics=values,
            unit="N",
            sigma_form="set",
            time_rate_fraction=0.997,
            spike_method="mad",
            channel_name="Fz",
            max_points=900,
        )
    )
    assert stored == direct
    with pytest.raises(ValueError, match="lacks rms"):
        statistics_figure_from_arrays(
            x[1], FS, statistics={k: v for k, v in values.items() if k != "rms"}, unit="N"
        )
    with pytest.raises(ValueError, match="one series"):
        statistics_figure_from_arrays(x, FS, statistics=values, unit="N")


def test_moving_statistics_from_stored_arrays_is_the_moving_figure() -> None:
    x = np.random.default_rng(6).standard_normal((2, 6000))
    moving = moving_statistics(x, FS, window_s=0.5, step_s=0.25, unit="N m")
    direct = to_json_dict(moving_statistics_figure(moving, channel=0, channel_name="Mz"))
    names = ("mean", "three_sigma", "rms", "zero_to_peak", "peak_to_peak")
    stored = to_json_dict(
        moving_statistics_figure_from_arrays(
            moving.time_s,
            {k: getattr(moving, k)[0] for k in names},
            unit="N m",
            window_s=moving.window_s,
            step_s=moving.step_s,
            sigma_form=moving.sigma_form,
            channel_name="Mz",
        )
    )
    assert stored == direct
    with pytest.raises(ValueError, match="lacks 'rms'"):
        moving_statistics_figure_from_arrays(
            moving.time_s,
            {"mean": moving.mean[0], "three_sigma": moving.three_sigma[0]},
            unit="N m",
            window_s=0.5,
            step_s=0.25,
        )


def test_waterfall_slice_from_arrays_is_the_speed_figure(by_role: Any) -> None:
    wf = synthetic_waterfall(n_speeds=12, n_channels=2)
    direct = to_json_dict(
        waterfall_speed_figure(
            wf,
            speed=2000.0,
            channel=1,
            channel_name="Fy",
            quantity="narrowband_rms",
            orders={"1N": 1, "2N": 2},
        )
    )
    row = int(np.argmin(np.abs(wf.speed_rad_s * RPM_PER_RAD_S - 2000.0)))
    stored = to_json_dict(
        waterfall_speed_figure_from_arrays(
            wf.speed_rad_s,
            wf.freq_hz,
            np.sqrt(wf.psd[1, row] * wf.df_hz),
            speed_index=row,
            quantity="narrowband_rms",
            unit="N",
            channel_name="Fy",
            orders={"1N": 1, "2N": 2},
        )
    )
    assert stored == direct
    speed = wf.speed_rad_s[row] * RPM_PER_RAD_S
    assert stored["layout"]["title"]["text"] == f"Fy at {speed:.5g} rpm"
    assert (
        stored["layout"]["meta"]["speed_index"] == row
        and stored["layout"]["meta"]["kind"] == "waterfall-slice"
    )
    (marker,) = [t for t in by_role(stored, "order-marker") if t["meta"]["label"] == "2N"]
    assert marker["x"][0] == pytest.approx(2 * wf.speed_rad_s[row] / (2 * math.pi), rel=1e-15)
    with pytest.raises(ValueError, match="speed_index=12 must be in 0 … 11"):
        waterfall_speed_figure_from_arrays(
            wf.speed_rad_s, wf.freq_hz, wf.psd[0, 0], speed_index=12, quantity="psd", unit="N"
        )
