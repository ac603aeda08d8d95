"""``GET …/versions/{version_id}/time-series/figure``: the version evaluated like ``…/time-series`` and drawn
as the standard time-series figure (dmhub.figures.timeseries) — its points are the evaluated samples (all
of them for a short record, each bucket's minimum and maximum for a long one), one row per unit with the
unit on the value axis, a title naming model, version, sample rate and phases, and the same 422s as
``…/time-series``."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

from dmhub.science.representations import LineSpectrum, MeasuredWaveform
from tests.disturbance_models.world import World, new_model, new_version, problem_locs

FS = 1000.0
FX = LineSpectrum(
    axis="Fx",
    unit="N",
    freq_hz=(37.5, 112.25, 260.0),
    amplitude=(0.2, 0.05, 0.01),
    amplitude_meaning="rms",
    phase_rad=(0.0, 1.0, -2.0),
)
FY = LineSpectrum(
    axis="Fy", unit="N", freq_hz=(50.0,), amplitude=(0.1,), amplitude_meaning="rms", phase_rad=(0.5,)
)
MZ = LineSpectrum(
    axis="Mz", unit="N m", freq_hz=(20.0,), amplitude=(0.003,), amplitude_meaning="rms", phase_rad=(0.0,)
)
MY_NO_PHASES = LineSpectrum(
    axis="My", unit="N m", freq_hz=(30.0, 90.0), amplitude=(0.002, 0.001), amplitude_meaning="rms"
)


def _recorded_fz() -> MeasuredWaveform:
    """3 s of seeded noise at FS starting at t0 = 0.25 s, with one spike up and one down that a plain
    every-n-th decimation would miss."""
    samples = np.random.default_rng(20260511).standard_normal(3000) * 0.01
    samples[777] = 0.5
    samples[1501] = -0.7
    return MeasuredWaveform(axis="Fz", unit="N", fs_hz=FS, samples=tuple(samples), t0_s=0.25)


FZ = _recorded_fz()


@pytest.fixture(scope="module")
def ids(world: World) -> dict[str, str]:
    model_id = new_model(world, name="Figure wheel")
    body = {"representations": [r.to_dict() for r in (FX, FY, FZ, MZ, MY_NO_PHASES)]}
    version = new_version(world, model_id, body)
    return {"model_id": model_id, "version_id": version["id"]}


def _url(world: World, ids: dict[str, str], what: str) -> str:
    return f"{world.base}/models/{ids['model_id']}/versions/{ids['version_id']}/{what}"


def _get(world: World, ids: dict[str, str], what: str, params: dict[str, Any]) -> Any:
    r = world.a.get(_url(world, ids, what), params=params)
    assert r.status_code == 200, r.text
    return r.json()


def _series(trace: dict[str, Any], fs: float, t0_s: float) -> tuple[np.ndarray, np.ndarray]:
    """The sample index and value of each point of a trace."""
    index = np.rint((np.asarray(trace["x"], dtype=float) - t0_s) * fs).astype(np.int64)
    return index, np.asarray(trace["y"], dtype=float)


def test_a_short_record_is_drawn_sample_for_sample(world: World, ids: dict[str, str]) -> None:
    params = {"fs_hz": FS, "duration_s": 0.5, "axis": ["Fx", "Fz"]}
    evaluation = _get(world, ids, "time-series", params)
    fig = _get(world, ids, "time-series/figure", params)
    assert [t["name"] for t in fig["data"]] == ["Fx", "Fz"]
    for trace, axis in zip(fig["data"], evaluation["axes"], strict=True):
        t = axis["t0_s"] + np.arange(500) / FS
        assert trace["y"] == axis["data"]  # every sample, bit for bit
        assert np.allclose(trace["x"], t, rtol=0, atol=1e-9)  # x rounded to ns
        assert trace["meta"]["envelope"] == "samples" and trace["meta"]["unit"] == "N"
    # Fx against the closed form Σ a·√2·sin(2πft + φ); Fz on its own clock (the record starts at 0.25 s)
    t = np.arange(500) / FS
    fx = sum(
        a * math.sqrt(2) * np.sin(2 * np.pi * f * t + p)
        for f, a, p in zip(FX.freq_hz, FX.amplitude, FX.phase_rad, strict=True)
    )
    assert np.allclose(fig["data"][0]["y"], fx, rtol=0, atol=1e-12)
    assert fig["data"][1]["x"][0] == 0.25 and fig["data"][1]["y"] == list(FZ.samples[:500])
    assert fig["layout"]["meta"]["decimated"] is False and fig["layout"]["meta"]["bucket_samples"] == 1


def test_a_long_record_keeps_each_buckets_minimum_and_maximum(world: World, ids: dict[str, str]) -> None:
    params = {"fs_hz": FS, "duration_s": 2.0, "axis": ["Fx", "Fy", "Fz"]}
    evaluation = _get(world, ids, "time-series", params)
    fig = _get(world, ids, "time-series/figure", {**params, "max_points": 300})
    meta = fig["layout"]["meta"]
    bucket = meta["bucket_samples"]
    assert meta["decimated"] is True and bucket == math.ceil(2000 / 150) and meta["max_points"] == 300
    for trace, axis in zip(fig["data"], evaluation["axes"], strict=True):
        data = np.asarray(axis["data"])
        index, y = _series(trace, FS, axis["t0_s"])
        assert 0 < y.size <= 300 and np.all(np.diff(index) > 0)  # in time order, no repeats
        assert np.array_equal(y, data[index])  # each point is an evaluated sample at its time
        for start in range(0, data.size, bucket):
            chunk = data[start : start + bucket]
            kept = y[(index >= start) & (index < start + bucket)]
            assert kept.min() == chunk.min() and kept.max() == chunk.max(), (axis["axis"], start)
        assert trace["meta"] == {
            "role": "series",
            "channel": axis["axis"],
            "unit": "N",
            "envelope": "min/max",
            "bucket_samples": bucket,
            "points": {"original": data.size, "shown": y.size},  # the UI's "shown N of M points"
        }
    fz = fig["data"][2]["y"]
    assert 0.5 in fz and -0.7 in fz  # the spikes survive


def test_one_row_per_unit_with_units_on_the_axes_and_a_title_naming_the_evaluation(
    world: World, ids: dict[str, str]
) -> None:
    fig = _get(world, ids, "time-series/figure", {"fs_hz": FS, "duration_s": 0.2, "axis": ["Fx", "Mz", "Fy"]})
    layout = fig["layout"]
    assert [(t["name"], t.get("yaxis", "y")) for t in fig["data"]] == [("Fx", "y"), ("Mz", "y2"), ("Fy", "y")]
    assert layout["yaxis"]["title"]["text"] == "Fx, Fy [N]"
    assert layout["yaxis2"]["title"]["text"] == "Mz [N m]"
    assert layout["xaxis2"]["title"]["text"] == "Time [s]" and layout["xaxis"]["title"]["text"] == ""
    assert layout["title"]["text"] == "Figure wheel v1 — time series at 1000 Hz, the model's phases"
    assert layout["showlegend"] is True  # two channels share the N row
    meta = layout["meta"]
    assert meta["kind"] == "timeseries" and meta["arrangement"] == "units"
    assert meta["units"] == {"x": "s", "y": ["N", "N m", "N"]}
    assert meta["version_id"] == ids["version_id"] and meta["n_samples"] == 200
    assert [a["phase_source"] for a in meta["axes"]] == ["given"] * 3

    seeded = _get(
        world,
        ids,
        "time-series/figure",
        {"fs_hz": 2500, "duration_s": 0.2, "axis": ["My", "Fx"], "phase_seed": 7},
    )
    evaluation = _get(
        world, ids, "time-series", {"fs_hz": 2500, "duration_s": 0.2, "axis": ["My", "Fx"], "phase_seed": 7}
    )
    assert (
        seeded["layout"]["title"]["text"] == "Figure wheel v1 — time series at 2500 Hz, random phases, seed 7"
    )
    assert seeded["layout"]["yaxis"]["title"]["text"] == "My [N m]"
    assert seeded["layout"]["yaxis2"]["title"]["text"] == "Fx [N]"
    assert [
        (a["axis"], a["phase_source"], a["phase_seed"], a["n_samples"])
        for a in seeded["layout"]["meta"]["axes"]
    ] == [
        ("My", "random", 7, 500),
        ("Fx", "random", 8, 500),
    ]
    assert [t["y"] for t in seeded["data"]] == [a["data"] for a in evaluation["axes"]]  # same seeded draw


@pytest.mark.parametrize(
    "params",
    [
        {"fs_hz": FS, "duration_s": 0.5, "axis": "My"},  # no phases and no seed
        {"fs_hz": 400, "duration_s": 0.5, "axis": "Fx"},  # the 260 Hz line would alias
        {"fs_hz": FS, "duration_s": 0.5, "axis": "Q"},  # unknown axis
        {"fs_hz": FS, "duration_s": 1e-4},  # shorter than one sample
        {"fs_hz": 1_000_000, "duration_s": 100, "axis": "Fx"},  # too many samples
        {"fs_hz": 2000, "duration_s": 0.5, "axis": "Fz"},  # not the record's sample rate
        {"fs_hz": FS, "duration_s": 0.5, "axis": "Fz", "phase_seed": 3},  # a record has no free phases
        {"duration_s": 0.5},  # fs_hz missing
        {"fs_hz": -1, "duration_s": 0.5},
        {"fs_hz": FS, "duration_s": 0.5, "phase_seed": -1},
    ],
)
def test_bad_input_answers_422_like_the_time_series(
    world: World, ids: dict[str, str], params: dict[str, Any]
) -> None:
    series = world.a.get(_url(world, ids, "time-series"), params=params)
    figure = world.a.get(_url(world, ids, "time-series/figure"), params=params)
    assert series.status_code == 422 and figure.status_code == 422, figure.text
    assert problem_locs(figure.json()) == problem_locs(series.json()) != []
    assert figure.json()["detail"] == series.json()["detail"]


@pytest.mark.parametrize("max_points", [1, 20001])
def test_max_points_out_of_range_is_refused(world: World, ids: dict[str, str], max_points: int) -> None:
    r = world.a.get(
        _url(world, ids, "time-series/figure"),
        params={"fs_hz": FS, "duration_s": 0.5, "axis": "Fx", "max_points": max_points},
    )
    assert r.status_code == 422 and problem_locs(r.json()) == [["query", "max_points"]]


def test_another_supplier_does_not_see_the_figure(world: World, ids: dict[str, str]) -> None:
    r = world.clients["supplier_b"].get(
        _url(world, ids, "time-series/figure"), params={"fs_hz": FS, "duration_s": 0.5}
    )
    assert r.status_code == 404
