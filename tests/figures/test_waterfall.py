"""Waterfall figure (dmhub.figures.waterfall): heatmap units and bounds, order lines, speed slice."""

from __future__ import annotations

import json
import math
from typing import Any

import numpy as np
import pytest

from dmhub.figures import to_json_dict
from dmhub.figures.waterfall import (
    nearest_speed_index,
    waterfall_figure,
    waterfall_figure_from_arrays,
    waterfall_speed_figure,
)
from dmhub.science.lines import bearing_frequencies
from dmhub.science.timefreq import RPM_PER_RAD_S, WaterfallResult, order_lines, waterfall_from_runs

FS = 3000.0
NFFT = 8192


def synthetic_waterfall(n_speeds: int = 80, n_channels: int = 2, seed: int = 0) -> WaterfallResult:
    """Floor 1e-8 N²/Hz with a 1N line growing as Ω² and a 2N line, on the rfft grid of 8192 points."""
    rng = np.random.default_rng(seed)
    freq = np.fft.rfftfreq(NFFT, 1.0 / FS)
    speed = np.linspace(300.0, 6000.0, n_speeds) / RPM_PER_RAD_S
    psd = 1e-8 * (1.0 + rng.random((n_channels, n_speeds, freq.size)))
    df = FS / NFFT
    for i, omega in enumerate(speed):
        for h, level in ((1.0, 1e-6), (2.0, 2e-7)):
            k = round(h * omega / (2 * math.pi) / df)
            psd[:, i, k] = level * omega**2
    return WaterfallResult(
        speed_rad_s=speed,
        freq_hz=freq,
        psd=psd,
        n_segments=np.full(n_speeds, 10, dtype=np.int64),
        source_index=np.arange(n_speeds, dtype=np.int64),
        method="constant-speed runs",
        speed_bin_edges_rad_s=None,
        speed_source="given",
        n_segments_unused=0,
        df_hz=df,
        fs_hz=FS,
        window="hanning",
        periodic=False,
        segment_samples=NFFT,
        nfft=NFFT,
        overlap=0.5,
        average="mean",
        unit="N",
    )


@pytest.fixture(scope="module")
def wf() -> WaterfallResult:
    return synthetic_waterfall()


def test_heatmap_axes_units_and_decimated_maxima(wf: WaterfallResult, as_json: Any, by_role: Any) -> None:
    fig = as_json(waterfall_figure(wf, channel=1, channel_name="Fy", max_bins=1024))
    layout = fig["layout"]
    assert layout["meta"]["kind"] == "waterfall"
    assert layout["meta"]["units"] == {"x": "Hz", "y": "rpm", "z": "dB re 1 N²/Hz"}
    assert layout["xaxis"]["title"]["text"] == "Frequency [Hz]" and layout["xaxis"]["type"] == "linear"
    assert layout["yaxis"]["title"]["text"] == "Speed [rpm]" and layout["yaxis"]["type"] == "linear"
    (heat,) = by_role(fig, "heatmap")
    assert heat["type"] == "heatmap"
    assert heat["colorbar"]["title"]["text"] == "PSD [dB re 1 N²/Hz]"
    z = np.array(heat["z"], dtype=float)
    assert z.shape == (80, 820)  # 4097 bins, ceil(4097/1024) = 5 per column
    np.testing.assert_allclose(heat["y"], wf.speed_rpm, rtol=1e-15)
    # each cell is the column maximum in dB, to 0.01 dB
    psd = wf.psd[1]
    expected = 10 * np.log10(np.maximum.reduceat(psd, np.arange(0, psd.shape[1], 5), axis=1))
    np.testing.assert_allclose(z, expected, atol=0.005 + 1e-9)
    # the 1N line keeps its level and lies in the column whose span holds it
    row = 40
    k1 = round(wf.speed_hz[row] / wf.df_hz)
    col = int(np.argmax(z[row]))
    assert z[row, col] == pytest.approx(10 * math.log10(psd[row, k1]), abs=0.005)
    assert abs(heat["x"][col] - wf.freq_hz[k1]) <= 2 * wf.df_hz


def test_order_lines_are_named_toggleable_traces(wf: WaterfallResult, as_json: Any, by_role: Any) -> None:
    bearing = bearing_frequencies(
        1.0, ball_diameter_m=0.00635, pitch_diameter_m=0.0385, contact_angle_rad=math.radians(15), n_balls=12
    )
    orders = {"1N": 1.0, "2N": 2.0, "cage": bearing.cage_hz, "BPFO": bearing.outer_race_hz, "20N": 20.0}
    fig = as_json(waterfall_figure(wf, orders=orders, visible_orders={"1N", "BPFO"}))
    lines = by_role(fig, "order-line")
    assert [t["name"] for t in lines] == ["1N", "2N", "cage", "BPFO", "20N"]
    for t, (label, h) in zip(lines, orders.items(), strict=True):
        assert t["meta"] == {"role": "order-line", "order": h, "label": label, "in_range": True}
        assert t["legendgroup"] == f"order:{label}"
        assert t["visible"] == (True if label in {"1N", "BPFO"} else "legendonly")
        # f = h·Ω/(2π) along the ray, speed in rpm on y
        rpm = np.array(t["y"])
        np.testing.assert_allclose(t["x"], h * rpm / 60.0, rtol=1e-12)
        assert rpm[0] == pytest.approx(wf.speed_rpm[0])
        assert max(t["x"]) <= FS / 2 + 1e-9
    assert lines[3]["x"][-1] == pytest.approx(bearing.outer_race_hz * 100.0)  # BPFO at 6000 rpm = 100 Hz
    # 20N leaves the band (1500 Hz) at 4500 rpm: clipped at the band's top
    assert lines[4]["x"][-1] == pytest.approx(FS / 2) and lines[4]["y"][-1] == pytest.approx(4500.0)
    assert fig["layout"]["meta"]["orders"] == ["1N", "2N", "cage", "BPFO", "20N"]


def test_order_lines_from_order_lines_result_and_out_of_range(
    wf: WaterfallResult, as_json: Any, by_role: Any
) -> None:
    ol = order_lines(wf.speed_rad_s, [1.0, 3.0])
    fig = as_json(waterfall_figure(wf, orders=ol, freq_range_hz=(0.0, 20.0)))
    lines = by_role(fig, "order-line")
    assert [t["name"] for t in lines] == ["1N", "3N"]
    # at 300 rpm the 3N ray is at 15 Hz, the 1N at 5 Hz: both start inside a 20 Hz view, 1N stays longer
    assert lines[0]["y"][-1] > lines[1]["y"][-1]
    fig2 = as_json(waterfall_figure(wf, orders={"high": 500.0}, freq_range_hz=(0.0, 100.0)))
    (high,) = by_role(fig2, "order-line")
    assert high["x"] == [] and high["meta"]["in_range"] is False


def test_narrowband_linear_colour_and_dynamic_range(wf: WaterfallResult, as_json: Any, by_role: Any) -> None:
    fig = as_json(waterfall_figure(wf, quantity="narrowband_rms", colour_scale="linear", max_bins=256))
    (heat,) = by_role(fig, "heatmap")
    assert heat["colorbar"]["title"]["text"] == "Narrowband RMS [N rms]"
    z = np.array(heat["z"], dtype=float)
    assert z.shape[1] <= 256
    expected_max = float(np.sqrt(wf.psd[0].max() * wf.df_hz))
    assert z.max() == pytest.approx(expected_max, rel=5e-4)  # 4 significant digits
    db = as_json(waterfall_figure(wf, dynamic_range_db=60.0))
    (h,) = by_role(db, "heatmap")
    assert h["zmax"] - h["zmin"] == pytest.approx(60.0)
    with pytest.raises(ValueError, match="dynamic_range_db"):
        waterfall_figure(wf, colour_scale="linear", dynamic_range_db=60.0)


def test_real_waterfall_from_runs(as_json: Any, by_role: Any) -> None:
    rng = np.random.default_rng(7)
    t = np.arange(12_000) / FS
    runs = []
    for rpm in (600.0, 1200.0, 1800.0):
        omega = rpm / RPM_PER_RAD_S
        runs.append((rpm, 0.01 * rng.standard_normal(t.size) + 1e-5 * omega**2 * np.sin(omega * t)))
    wf = waterfall_from_runs(runs, FS, speed_unit="rpm", segment_samples=2048, unit="N")
    fig = as_json(waterfall_figure(wf, orders=[1.0]))
    (heat,) = by_role(fig, "heatmap")
    z = np.array(heat["z"], dtype=float)
    x = np.array(heat["x"])
    for row, rpm in enumerate((600.0, 1200.0, 1800.0)):
        assert abs(x[int(np.argmax(z[row]))] - rpm / 60.0) <= 2 * wf.df_hz


def test_speed_slice_figure(wf: WaterfallResult, as_json: Any, by_role: Any) -> None:
    row = nearest_speed_index(wf, 3050.0)
    assert abs(wf.speed_rpm[row] - 3050.0) == np.min(np.abs(wf.speed_rpm - 3050.0))
    fig = as_json(
        waterfall_speed_figure(wf, speed=3050.0, channel=0, channel_name="Fx", orders={"1N": 1, "2N": 2})
    )
    meta = fig["layout"]["meta"]
    assert meta["kind"] == "waterfall-slice" and meta["speed_index"] == row
    assert (
        fig["layout"]["xaxis"]["type"] == "log" and fig["layout"]["yaxis"]["title"]["text"] == "PSD [N²/Hz]"
    )
    (spec,) = by_role(fig, "spectrum")
    assert max(spec["y"]) == wf.psd[0, row].max()
    markers = by_role(fig, "order-marker")
    assert [m["meta"]["label"] for m in markers] == ["1N", "2N"]
    for m in markers:
        assert m["x"][0] == pytest.approx(m["meta"]["order"] * wf.speed_hz[row], rel=1e-12)


def test_payload_of_80_speeds_by_4096_bins_is_under_2_mb(wf: WaterfallResult) -> None:
    fig = waterfall_figure(wf, orders={"1N": 1, "2N": 2, "3N": 3})
    size = len(json.dumps(to_json_dict(fig), allow_nan=False).encode())
    assert size < 2_000_000


def test_validation(wf: WaterfallResult) -> None:
    with pytest.raises(ValueError, match="channel=5"):
        waterfall_figure(wf, channel=5)
    with pytest.raises(ValueError, match="speed_unit='rps'"):
        waterfall_figure(wf, speed_unit="rps")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="values has shape"):
        waterfall_figure_from_arrays([1.0, 2.0], [1.0, 2.0, 3.0], np.ones((2, 2)), quantity="psd", unit="N")
    with pytest.raises(ValueError, match="strictly increasing"):
        waterfall_figure_from_arrays([2.0, 1.0], [1.0, 2.0], np.ones((2, 2)), quantity="psd", unit="N")
    with pytest.raises(ValueError, match="h=-1"):
        waterfall_figure(wf, orders={"bad": -1.0})
