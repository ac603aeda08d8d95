"""Time-series preview (dmhub.figures.timeseries): min/max envelope, units, zoom window."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest

from dmhub.figures.timeseries import timeseries_figure

FS = 3000.0
COMPONENTS = ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]
UNITS = ["N", "N", "N", "N m", "N m", "N m"]


@pytest.fixture(scope="module")
def record() -> np.ndarray:
    rng = np.random.default_rng(4)
    x = 0.01 * rng.standard_normal((6, 240_000))
    x[2, 123_456] = 7.5  # a pulse of the paddle drive, one sample wide
    x[5, 5] = -3.0
    return x


def test_six_channels_are_decimated_with_units(record: np.ndarray, as_json: Any, by_role: Any) -> None:
    fig = as_json(
        timeseries_figure(record, FS, t0_s=1.5, units=UNITS, channel_names=COMPONENTS, max_points=3000)
    )
    layout = fig["layout"]
    meta = layout["meta"]
    assert meta["kind"] == "timeseries" and meta["units"] == {"x": "s", "y": UNITS}
    assert meta["decimated"] and meta["bucket_samples"] == 160 and meta["n_samples"] == 240_000
    series = by_role(fig, "series")
    assert [t["name"] for t in series] == COMPONENTS
    assert all(len(t["x"]) <= 3000 for t in series)
    assert layout["yaxis"]["title"]["text"] == "Fx [N]" and layout["yaxis6"]["title"]["text"] == "Mz [N m]"
    assert layout["xaxis6"]["title"]["text"] == "Time [s]"
    fz = series[2]
    assert max(fz["y"]) == 7.5
    assert fz["x"][fz["y"].index(7.5)] == pytest.approx(1.5 + 123_456 / FS, abs=1e-9)  # times to the ns
    assert min(series[5]["y"]) == -3.0
    for i, t in enumerate(series):
        assert max(t["y"]) == record[i].max() and min(t["y"]) == record[i].min()
    assert meta["time_range_s"] == [1.5, pytest.approx(1.5 + 239_999 / FS)]


def test_zoom_window_returns_raw_samples(record: np.ndarray, as_json: Any, by_role: Any) -> None:
    fig = as_json(
        timeseries_figure(record[2], FS, units="N", channel_names=["Fz"], time_range_s=(41.0, 41.5))
    )
    (t,) = by_role(fig, "series")
    assert t["meta"]["envelope"] == "samples"
    i0 = 41 * 3000
    np.testing.assert_array_equal(t["y"], record[2, i0 : i0 + 1501])
    assert t["x"][0] == pytest.approx(41.0) and t["x"][-1] == pytest.approx(41.5)
    assert fig["layout"]["meta"]["window_samples"] == [i0, i0 + 1501]
    assert not fig["layout"]["meta"]["decimated"]


def test_overlay_and_validation(record: np.ndarray, as_json: Any) -> None:
    fig = as_json(timeseries_figure(record[:3], FS, units="N", arrangement="overlay", quantity="Force"))
    assert fig["layout"]["yaxis"]["title"]["text"] == "Force [N]" and "yaxis2" not in fig["layout"]
    assert fig["layout"]["showlegend"] is True
    with pytest.raises(ValueError, match="one unit"):
        timeseries_figure(record, FS, units=UNITS, arrangement="overlay")
    with pytest.raises(ValueError, match="units has 2 entries"):
        timeseries_figure(record, FS, units=["N", "N"])
    with pytest.raises(ValueError, match="fs=-1"):
        timeseries_figure(record, -1.0)
