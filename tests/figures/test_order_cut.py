"""Order cuts (the RMS of one order against speed) from a waterfall, and the order lines' look: label
placement, the palette's contrast on white, the decimation note's point counts."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

from dmhub.figures.campbell import RAY_COLOURS
from dmhub.figures.spectrum import spectrum_figure_from_arrays
from dmhub.figures.style import ORDER_LINE_COLOURS
from dmhub.figures.waterfall import (
    label_positions,
    order_cut_figure_from_arrays,
    waterfall_figure_from_arrays,
)
from dmhub.science.order_cut import order_cut

FS = 1000.0
N_FREQ = 501  # 0 … 500 Hz, Δf = 1 Hz
DF = 1.0
FLOOR = 1e-10  # N²/Hz
# A bin-centred tone seen through a Hann window: the power of bins k−1, k, k+1 is in the ratio
# 1/4 : 1 : 1/4 (|W| = 1/2 at ±1 bin), and the density is normalised so their sum·Δf is the tone's mean
# square (Parseval) — a closed form, independent of dmhub.
HANN_LOBE = np.array([0.25, 1.0, 0.25]) / 1.5


def synthetic(order: float, rms_of_speed: Any) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    freq = np.arange(N_FREQ) * DF
    speed_rpm = np.arange(600.0, 6001.0, 600.0)  # 1N at 10 … 100 Hz
    speed = speed_rpm * 2 * math.pi / 60.0
    psd = np.full((speed.size, freq.size), FLOOR)
    for i, omega in enumerate(speed):
        f = order * omega / (2 * math.pi)
        k = round(f / DF)
        a = rms_of_speed(speed_rpm[i])
        psd[i, k - 1 : k + 2] += a**2 * HANN_LOBE / DF
    return speed, freq, psd


def test_an_order_cut_reads_the_known_order_rms_at_each_speed() -> None:
    # 2N at 0.01 N rms × (rpm/6000)²: the imbalance law, Ω²
    law = lambda rpm: 0.01 * (rpm / 6000.0) ** 2  # noqa: E731
    speed, freq, psd = synthetic(2.0, law)
    cut = order_cut(speed, freq, psd, 2.0, half_width_bins=2)
    rpm = speed * 60 / (2 * math.pi)
    # the floor adds 5 bins · 1e-10 N²/Hz · 1 Hz to the mean square
    expected = np.sqrt(law(rpm) ** 2 + 5 * FLOOR * DF)
    np.testing.assert_allclose(cut.rms, expected, rtol=1e-12)
    np.testing.assert_allclose(cut.freq_hz, 2 * rpm / 60.0, rtol=1e-12)
    # the other order (1N) holds only the floor
    other = order_cut(speed, freq, psd, 1.0, half_width_bins=2)
    np.testing.assert_allclose(other.rms, math.sqrt(5 * FLOOR * DF), rtol=1e-12)


def test_an_order_above_the_grid_is_a_gap_and_bad_input_is_refused() -> None:
    speed, freq, psd = synthetic(1.0, lambda rpm: 0.001)
    cut = order_cut(speed, freq, psd, 6.0)  # 6N at 6000 rpm = 600 Hz > 500 Hz
    rpm = speed * 60 / (2 * math.pi)
    assert np.all(np.isnan(cut.rms[6 * rpm / 60 > 500.5]))
    assert np.all(np.isfinite(cut.rms[6 * rpm / 60 <= 500]))
    with pytest.raises(ValueError, match="order"):
        order_cut(speed, freq, psd, 0.0)
    with pytest.raises(ValueError, match="shape"):
        order_cut(speed, freq, psd[:, :10], 1.0)
    with pytest.raises(ValueError, match="half_width_bins"):
        order_cut(speed, freq, psd, 1.0, half_width_bins=-1)


def test_the_order_cut_figure(as_json: Any, by_role: Any) -> None:
    speed, freq, psd = synthetic(1.0, lambda rpm: 0.002)
    fig = as_json(
        order_cut_figure_from_arrays(speed, freq, psd, order=1.0, label="1N", unit="N", channel_name="Fx")
    )
    (trace,) = by_role(fig, "order-cut")
    assert fig["layout"]["meta"]["kind"] == "order-cut"
    assert fig["layout"]["xaxis"]["title"]["text"] == "Speed [rpm]"
    assert fig["layout"]["yaxis"]["title"]["text"] == "Order 1N RMS [N rms]"
    np.testing.assert_allclose(trace["x"], np.arange(600.0, 6001.0, 600.0), rtol=1e-12)
    np.testing.assert_allclose(trace["y"], math.sqrt(0.002**2 + 5 * FLOOR), rtol=1e-9)
    assert trace["meta"]["unit"] == "N rms"


def _relative_luminance(colour: str) -> float:
    # WCAG 2.1 definition of relative luminance (sRGB)
    rgb = [int(colour.lstrip("#")[i : i + 2], 16) / 255 for i in (0, 2, 4)]
    lin = [c / 12.92 if c <= 0.04045 else ((c + 0.055) / 1.055) ** 2.4 for c in rgb]
    return 0.2126 * lin[0] + 0.7152 * lin[1] + 0.0722 * lin[2]


def contrast_on_white(colour: str) -> float:
    return (1.0 + 0.05) / (_relative_luminance(colour) + 0.05)


def test_contrast_formula_against_wcag_examples() -> None:
    assert contrast_on_white("#000000") == pytest.approx(21.0)
    assert contrast_on_white("#ffffff") == pytest.approx(1.0)
    assert contrast_on_white("#767676") == pytest.approx(4.54, abs=0.01)  # the WCAG AA grey


@pytest.mark.parametrize("colour", [*ORDER_LINE_COLOURS, *RAY_COLOURS])
def test_every_order_line_colour_reads_on_white(colour: str) -> None:
    assert contrast_on_white(colour) >= 3.0, colour


def test_order_lines_have_an_outline_and_distinct_colours(as_json: Any, by_role: Any) -> None:
    speed, freq, psd = synthetic(1.0, lambda rpm: 0.001)
    orders = {"1N": 1.0, "FTF": 0.42, "2BSF": 4.6, "BPFO": 4.9, "BPFI": 7.1}
    fig = as_json(waterfall_figure_from_arrays(speed, freq, psd, quantity="psd", unit="N", orders=orders))
    lines = by_role(fig, "order-line")
    outlines = by_role(fig, "order-outline")
    assert [t["meta"]["label"] for t in outlines] == list(orders)
    assert all(
        o["showlegend"] is False and o["x"] == line["x"] for o, line in zip(outlines, lines, strict=True)
    )
    colours = [t["line"]["color"] for t in lines]
    assert len(set(colours)) == len(colours) and "#ffffff" not in colours


def test_labels_of_rays_ending_close_together_are_staggered(as_json: Any, by_role: Any) -> None:
    # 2BSF and BPFO end 3 % of the width apart at the top: their labels may not sit on each other
    rays = [(0.0, 0.0, 460.0, 6000.0), (0.0, 0.0, 490.0, 6000.0), (0.0, 0.0, 100.0, 6000.0)]
    t = label_positions(rays, x_span=500.0, y_span=6000.0)
    assert t[0] == 1.0 and t[2] == 1.0 and t[1] < 1.0
    p = [(x0 + ti * (x1 - x0)) / 500.0 for (x0, _, x1, _), ti in zip(rays, t, strict=True)]
    q = [(y0 + ti * (y1 - y0)) / 6000.0 for (_, y0, _, y1), ti in zip(rays, t, strict=True)]
    assert math.hypot(p[0] - p[1], q[0] - q[1]) >= 0.06
    # in the figure: the label is a point on the ray (f = h·Ω/(2π) still holds at every point)
    speed, freq, psd = synthetic(1.0, lambda rpm: 0.001)
    orders = {"2BSF": 4.6, "BPFO": 4.9}
    fig = as_json(waterfall_figure_from_arrays(speed, freq, psd, quantity="psd", unit="N", orders=orders))
    for line, h in zip(by_role(fig, "order-line"), orders.values(), strict=True):
        np.testing.assert_allclose(line["x"], h * np.array(line["y"]) / 60.0, rtol=1e-12)
        assert [v for v in line["text"] if v] == [line["name"]]


def test_decimated_traces_state_their_point_counts(as_json: Any, by_role: Any) -> None:
    freq = np.arange(48_001) * 0.05
    values = 1e-6 * (1.0 + np.sin(freq))
    fig = as_json(spectrum_figure_from_arrays(freq, values, quantity="psd", unit="N", max_points=2000))
    (trace,) = by_role(fig, "spectrum")
    assert trace["meta"]["points"] == {
        "shown": len(trace["x"]),
        "original": 48_000,
    }  # f = 0 left out on log x
    assert len(trace["x"]) <= 2000
    fig = as_json(
        spectrum_figure_from_arrays(freq[:100], values[:100], quantity="psd", unit="N", x_log=False)
    )
    (trace,) = by_role(fig, "spectrum")
    assert trace["meta"]["points"] == {"shown": 100, "original": 100}
