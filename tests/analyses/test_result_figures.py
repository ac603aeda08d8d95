"""``GET …/analyses/{id}/figure`` of the kinds the browser used to draw itself: a statistics result
(table 6.3.4-1) — the analysed series with its stored mean, ±σ / ±3σ bands and time-rate value, and the
moving-window statistics — and the spectrum at one speed of a waterfall (``speed_index`` / ``speed_rpm``),
each checked against the stored arrays and the recording read independently of the analysis code."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

from dmhub.figures.decimate import decimate_series
from tests.analyses.conftest import World, analyse, recording_array, result_of

SPEEDS = (500, 1000, 1500, 2000, 2500, 3000, 3500, 4000)


def figure(world: World, analysis_id: str, client: Any = None, **params: Any) -> dict[str, Any]:
    r = (client or world.a).get(f"{world.base}/analyses/{analysis_id}/figure", params=params)
    assert r.status_code == 200, r.text
    body: dict[str, Any] = r.json()
    return body


def problem(world: World, analysis_id: str, **params: Any) -> dict[str, Any]:
    r = world.a.get(f"{world.base}/analyses/{analysis_id}/figure", params=params)
    assert r.status_code == 422, r.text
    assert r.headers["content-type"].startswith("application/problem+json")
    body: dict[str, Any] = r.json()
    return body


def role(fig: dict[str, Any], name: str) -> list[dict[str, Any]]:
    return [t for t in fig["data"] if (t.get("meta") or {}).get("role") == name]


@pytest.fixture(scope="module")
def statistics(world: World) -> dict[str, Any]:
    return analyse(
        world,
        "statistics",
        {"recording_id": world.rec("2500 rpm"), "moving_window_s": 0.5, "spike_method": "mad"},
    )


@pytest.fixture(scope="module")
def waterfall(world: World) -> dict[str, Any]:
    return analyse(world, "waterfall", {"run_ids": [world.run_id(f"{rpm} rpm") for rpm in SPEEDS]})


def test_statistics_series_with_the_stored_bands(world: World, statistics: dict[str, Any]) -> None:
    stored = result_of(world, statistics["id"]).table("whole")
    x, fs = recording_array(world, world.rec("2500 rpm"))
    for i, name, unit in ((0, "Fx", "N"), (5, "Mz", "N m")):
        fig = figure(world, statistics["id"], channel=name, max_points=1000)
        layout = fig["layout"]
        assert layout["meta"]["kind"] == "statistics" and layout["meta"]["analysis_id"] == statistics["id"]
        assert layout["xaxis"]["title"]["text"] == "Time [s]"
        assert layout["yaxis"]["title"]["text"] == f"{name} [{unit}]"
        assert layout["meta"]["units"] == {"x": "s", "y": unit}
        # the samples analysed (no preprocessing for statistics), min/max decimated, t = 0 at sample 0
        (series,) = role(fig, "series")
        want = decimate_series(x[i], fs, max_points=1000)
        assert series["x"] == want.time_s.tolist() and series["y"] == want.value.tolist()
        assert max(series["y"]) == x[i].max() and min(series["y"]) == x[i].min()
        mean = float(stored.array("mean").data[i])
        sigma = float(stored.array("sigma_time").data[i])  # the default σ form: time series
        (mean_trace,) = role(fig, "mean")
        assert mean_trace["y"] == [mean, mean]
        bands = {t["meta"]["band"]: t["meta"] for t in role(fig, "band")}
        assert bands["sigma"]["half_width"] == sigma
        assert bands["three_sigma"]["half_width"] == float(stored.array("three_sigma").data[i])
        assert bands["sigma"]["lower"] == pytest.approx(mean - sigma, rel=1e-15)
        rate = sorted(t["y"][0] for t in role(fig, "time-rate"))
        v = float(stored.array("time_rate_value").data[i])
        assert rate == [pytest.approx(mean - v, rel=1e-15), pytest.approx(mean + v, rel=1e-15)]
        numbers = layout["meta"]["statistics"]
        for key in ("rms", "zero_to_peak", "peak_to_peak"):
            assert numbers[key] == float(stored.array(key).data[i])
        assert layout["meta"]["spike_exclusion"] == "mad" and layout["meta"]["sigma_form"] == "time-series"
    # the first channel by default
    assert figure(world, statistics["id"])["layout"]["meta"]["channel"] == "Fx"


def test_statistics_moving_view_is_the_stored_moving_table(world: World, statistics: dict[str, Any]) -> None:
    stored = result_of(world, statistics["id"])
    fig = figure(world, statistics["id"], channel="Fy", view="moving")
    layout = fig["layout"]
    assert layout["meta"]["kind"] == "moving-statistics"
    assert layout["meta"]["window_s"] == 0.5 and layout["meta"]["step_s"] == 0.25
    assert layout["xaxis"]["title"]["text"] == "Time (window centre) [s]"
    assert layout["yaxis"]["title"]["text"] == "Fy [N]"
    t = stored.axes["time_s"].values
    lines = {tr["meta"]["statistic"]: tr for tr in role(fig, "moving")}
    assert list(lines) == ["mean", "rms", "zero_to_peak", "peak_to_peak"]
    for name, tr in lines.items():
        assert tr["x"] == t.tolist()
        assert tr["y"] == stored.table("moving").array(name).data[1].tolist()
    (band,) = role(fig, "band")
    mean = stored.table("moving").array("mean").data[1]
    three = stored.table("moving").array("three_sigma").data[1]
    np.testing.assert_array_equal(band["y"], mean + three)


def test_statistics_figure_queries_are_checked(world: World, statistics: dict[str, Any]) -> None:
    whole_only = analyse(
        world,
        "statistics",
        {"recording_id": world.rec("500 rpm"), "channels": ["Fz"], "moving_window_s": None},
    )
    body = problem(world, whole_only["id"], view="moving")
    assert "no moving-window statistics" in body["detail"] and body["errors"][0]["loc"] == ["query", "view"]
    assert figure(world, whole_only["id"])["layout"]["yaxis"]["title"]["text"] == "Fz [N]"
    assert problem(world, statistics["id"], quantity="psd")["errors"][0]["loc"] == ["query", "quantity"]
    assert problem(world, statistics["id"], view="spectrum")["errors"]
    assert "Tq" in problem(world, statistics["id"], channel="Tq")["detail"]
    assert problem(world, statistics["id"], speed_index=0)["errors"][0]["loc"] == ["query", "speed_index"]
    # the other supplier does not learn the analysis exists
    r = world.clients["supplier_b"].get(f"{world.base}/analyses/{statistics['id']}/figure")
    assert r.status_code == 404
    assert figure(world, statistics["id"], client=world.clients["reviewer"])["layout"]["meta"]["kind"]


def test_waterfall_spectrum_at_one_speed(world: World, waterfall: dict[str, Any]) -> None:
    stored = result_of(world, waterfall["id"])
    freq = stored.axes["freq_hz"].values
    rms = stored.table("waterfall").array("narrowband_rms").data
    speeds_rpm = stored.axes["speed_rad_s"].values * 60 / (2 * math.pi)
    assert speeds_rpm == pytest.approx(SPEEDS, rel=1e-12)
    fig = figure(world, waterfall["id"], speed_index=3, max_points=20000)
    layout = fig["layout"]
    assert layout["meta"]["kind"] == "waterfall-slice" and layout["meta"]["speed_index"] == 3
    assert (
        layout["meta"]["speed"] == pytest.approx(2000.0, rel=1e-12) and layout["meta"]["speed_unit"] == "rpm"
    )
    assert layout["title"]["text"] == "Fx at 2000 rpm"
    assert layout["xaxis"]["type"] == "log" and layout["yaxis"]["type"] == "log"
    assert layout["xaxis"]["title"]["text"] == "Frequency [Hz]"
    assert layout["yaxis"]["title"]["text"] == "Narrowband RMS [N rms]"
    (spectrum,) = role(fig, "spectrum")
    positive = freq > 0  # a log axis has no 0 Hz
    assert spectrum["x"] == freq[positive].tolist()
    assert spectrum["y"] == rms[0, 3][positive].tolist()  # the stored row, every bin (no decimation asked)
    markers = {t["meta"]["label"]: t["meta"] for t in role(fig, "order-marker")}
    assert {"1N", "2N", "FTF", "BPFO"} <= set(markers)
    assert markers["2N"]["freq_hz"] == pytest.approx(2 * 2000 / 60, rel=1e-12)
    # decimated: per-bucket maxima, so the 1N line keeps its stored value
    small = figure(world, waterfall["id"], speed_index=3, max_points=200)
    (s,) = role(small, "spectrum")
    assert len(s["x"]) <= 200
    k1 = int(np.argmin(np.abs(freq - 2000 / 60)))
    assert max(s["y"]) == rms[0, 3].max() and rms[0, 3][k1] in s["y"]


def test_waterfall_slice_by_rpm_channel_and_quantity(world: World, waterfall: dict[str, Any]) -> None:
    stored = result_of(world, waterfall["id"])
    psd = stored.table("waterfall").array("psd").data
    freq = stored.axes["freq_hz"].values
    fig = figure(world, waterfall["id"], speed_rpm=2740, channel="Mz", quantity="psd", max_points=20000)
    assert fig["layout"]["meta"]["speed_index"] == 4  # 2500 rpm is the nearest
    assert fig["layout"]["title"]["text"] == "Mz at 2500 rpm"
    assert fig["layout"]["yaxis"]["title"]["text"] == "PSD [(N m)²/Hz]"
    (spectrum,) = role(fig, "spectrum")
    assert spectrum["y"] == psd[5, 4][freq > 0].tolist()
    assert figure(world, waterfall["id"], speed_rpm=-100)["layout"]["meta"]["speed_index"] == 0
    body = problem(world, waterfall["id"], speed_index=8)
    assert "0 … 7" in body["detail"] and body["errors"][0]["loc"] == ["query", "speed_index"]
    body = problem(world, waterfall["id"], speed_index=1, speed_rpm=1000)
    assert "not both" in body["detail"]
    assert problem(world, waterfall["id"], speed_rpm="inf")["errors"]
    assert problem(world, waterfall["id"], speed_index=1, quantity="amplitude")["errors"][0]["loc"] == [
        "query",
        "quantity",
    ]
    assert problem(world, waterfall["id"], view="moving")["errors"][0]["loc"] == ["query", "view"]
    # without a speed: the heatmap, as before
    assert figure(world, waterfall["id"], max_points=100)["layout"]["meta"]["kind"] == "waterfall"


def test_a_kind_without_a_standard_figure() -> None:
    from dmhub.analyses.figures import FigureQueryError, figure_for
    from dmhub.analyses.results import ResultData

    result = ResultData("transfer", ("Fx",), ("N",), {}, {})
    with pytest.raises(FigureQueryError, match="no standard figure for a transfer result") as err:
        figure_for(result, analysis_id="x", quantity=None, channel=None, max_points=100)
    assert err.value.parameter == "kind"
