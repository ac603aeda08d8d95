"""Spectrum figure (dmhub.figures.spectrum): units, log axes, background, envelopes, shading, peaks."""

from __future__ import annotations

import math
from collections.abc import Callable
from typing import Any

import numpy as np
import plotly.graph_objects as go
import pytest

from dmhub.figures.spectrum import EnvelopeLine, spectrum_figure, spectrum_figure_from_arrays
from dmhub.figures.style import BACKGROUND_COLOUR, VERDICT_FILLS, psd_unit
from dmhub.science.background import compare_with_background
from dmhub.science.spectra import PsdResult, amplitude_from_psd, narrowband_rms, psd_welch

FS = 3000.0
N = 120_000


@pytest.fixture(scope="module")
def runs() -> tuple[PsdResult, PsdResult]:
    rng = np.random.default_rng(42)
    t = np.arange(N) / FS
    f_line = 175 * FS / 8192  # on a bin
    x = 0.01 * rng.standard_normal((3, N))
    x[0] += 0.5 * np.sin(2 * np.pi * f_line * t)
    background = 0.01 * rng.standard_normal((3, N))
    background[:, :] *= np.where(np.arange(3)[:, None] == 2, 3.0, 1.0)  # Fz: background above the run
    op = psd_welch(x, FS, segment_samples=8192, unit="N")
    bg = psd_welch(background, FS, segment_samples=8192, unit="N")
    return op, bg


def test_psd_figure_log_log_with_units_and_traces(
    runs: tuple[PsdResult, PsdResult], as_json: Callable[[go.Figure], dict[str, Any]], by_role: Any
) -> None:
    op, bg = runs
    cmp = compare_with_background(op, [bg], threshold_db=6.0)
    envelopes = [
        EnvelopeLine(
            "manufacturing target", np.array([10.0, 100.0, 200.0]), np.array([2e-4, 2e-2, 2e-2]), dash="dot"
        ),
        EnvelopeLine("after environment", np.array([10.0, 100.0, 200.0]), np.array([4e-4, 4e-2, 4e-2])),
    ]
    fig = as_json(
        spectrum_figure(
            op, background=cmp, channel_names=["Fx", "Fy", "Fz"], envelopes=envelopes, max_points=1500
        )
    )
    layout = fig["layout"]
    assert layout["meta"]["kind"] == "spectrum"
    assert layout["meta"]["units"] == {"x": "Hz", "y": ["N²/Hz"] * 3}
    assert layout["title"]["text"]
    for r in ("", "2", "3"):
        assert layout[f"xaxis{r}"]["type"] == "log" and layout[f"yaxis{r}"]["type"] == "log"
        assert layout[f"yaxis{r}"]["title"]["text"] == "PSD [N²/Hz]"
    assert layout["xaxis3"]["title"]["text"] == "Frequency [Hz]"

    spectra = by_role(fig, "spectrum")
    assert [t["name"] for t in spectra] == ["Fx", "Fy", "Fz"]
    assert all(len(t["x"]) <= 1500 for t in fig["data"])
    # the line's bin is kept exactly, at its own frequency
    k = int(np.argmax(op.psd[0]))
    fx = spectra[0]
    assert max(fx["y"]) == op.psd[0, k]
    assert fx["x"][fx["y"].index(max(fx["y"]))] == op.freq_hz[k]

    backgrounds = by_role(fig, "background")
    assert len(backgrounds) == 3
    assert all(t["line"]["dash"] == "dash" and t["line"]["color"] == BACKGROUND_COLOUR for t in backgrounds)
    assert [t["showlegend"] for t in backgrounds] == [True, False, False]

    env = by_role(fig, "envelope")
    assert len(env) == 6  # two lines on each of three rows
    dashes = {t["name"]: t["line"]["dash"] for t in env}
    assert dashes == {"manufacturing target": "dot", "after environment": "solid"}
    assert sum(t["showlegend"] for t in env) == 2

    # Fz's background is above the run: most of its row is shaded grey
    shapes = layout["shapes"]
    assert shapes and all(s["fillcolor"] == VERDICT_FILLS["not_assessable"] for s in shapes)
    assert sum(1 for s in shapes if s.get("showlegend")) == 1
    assert shapes[0]["name"] == "not assessable (S/N < 6 dB)"
    fz_shapes = [s for s in shapes if s["xref"] == "x3"]
    assert fz_shapes and all(s["yref"] == "y3 domain" for s in fz_shapes)
    covered = sum(s["x1"] - s["x0"] for s in fz_shapes)
    assert covered > 0.9 * (FS / 2)
    # on the line's row, the line's bin is assessable: not under any rectangle
    f_line = op.freq_hz[k]
    assert not any(s["x0"] <= f_line <= s["x1"] for s in shapes if s["xref"] == "x")


def test_narrowband_and_amplitude_quantities(
    runs: tuple[PsdResult, PsdResult], as_json: Any, by_role: Any
) -> None:
    op, bg = runs
    nb = as_json(
        spectrum_figure(op, quantity="narrowband_rms", background=bg, channel_names=["Fx", "Fy", "Fz"])
    )
    assert nb["layout"]["yaxis"]["title"]["text"] == "Narrowband RMS [N rms]"
    assert nb["layout"]["meta"]["units"]["y"][0] == "N rms"
    k = int(np.argmax(op.psd[0]))
    assert max(by_role(nb, "spectrum")[0]["y"]) == pytest.approx(
        math.sqrt(op.psd[0, k] * op.df_hz), rel=1e-15
    )
    assert max(by_role(nb, "background")[0]["y"]) == pytest.approx(
        float(np.sqrt(bg.psd[0, 1:] * bg.df_hz).max()), rel=1e-15
    )
    # the same figure from the NarrowbandResult
    nb2 = as_json(spectrum_figure(narrowband_rms(op), channel_names=["Fx", "Fy", "Fz"]))
    assert by_role(nb2, "spectrum")[0]["y"] == by_role(nb, "spectrum")[0]["y"]

    amp = as_json(spectrum_figure(amplitude_from_psd(op), channel_names=["Fx", "Fy", "Fz"]))
    assert amp["layout"]["yaxis"]["title"]["text"] == "Amplitude [N 0-p]"
    assert max(by_role(amp, "spectrum")[0]["y"]) == pytest.approx(
        0.5, rel=2e-3
    )  # coherent-gain corrected: an on-bin sine reads A


def test_amplitude_background_from_a_comparison(
    runs: tuple[PsdResult, PsdResult], as_json: Any, by_role: Any
) -> None:
    op, bg = runs
    cmp = compare_with_background(op, bg, threshold_db=3.0)
    fig = as_json(spectrum_figure(op, quantity="amplitude", background=cmp))
    expected = amplitude_from_psd(bg).amplitude[0]
    got = by_role(fig, "background")[0]
    # the points kept are input bins: compare at their frequencies
    idx = np.searchsorted(op.freq_hz, got["x"])
    np.testing.assert_allclose(got["y"], expected[idx], rtol=1e-12)


def test_linear_axes_overlay_and_range(as_json: Any, by_role: Any) -> None:
    freq = np.linspace(0.0, 500.0, 5001)
    values = np.vstack([np.exp(-freq / 100.0), np.exp(-freq / 50.0)])
    fig = as_json(
        spectrum_figure_from_arrays(
            freq,
            values,
            quantity="psd",
            unit="N m",
            channel_names=["Mx", "My"],
            arrangement="overlay",
            x_log=False,
            y_log=False,
            freq_range_hz=(100.0, 200.0),
            not_assessable=np.vstack([freq > 190.0, freq < 105.0]),
        )
    )
    layout = fig["layout"]
    assert layout["xaxis"]["type"] == "linear" and layout["yaxis"]["type"] == "linear"
    assert layout["yaxis"]["title"]["text"] == "PSD [(N m)²/Hz]"
    assert layout["xaxis"]["range"] == [100.0, 200.0]
    spectra = by_role(fig, "spectrum")
    assert [t["name"] for t in spectra] == ["Mx", "My"]
    assert all(100.0 <= x <= 200.0 for t in spectra for x in t["x"])
    assert len(layout["shapes"]) == 2  # union of both channels' shading, inside the range
    assert "xaxis2" not in layout


def test_validation() -> None:
    freq = np.arange(10.0)
    with pytest.raises(ValueError, match="overlay"):
        spectrum_figure_from_arrays(
            freq, np.ones((2, 10)), quantity="psd", unit=["N", "N m"], arrangement="overlay"
        )
    with pytest.raises(ValueError, match="quantity='power'"):
        spectrum_figure_from_arrays(freq, np.ones(10), quantity="power", unit="N")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="channel_names has 1 names for 2 channels"):
        spectrum_figure_from_arrays(freq, np.ones((2, 10)), quantity="psd", unit="N", channel_names=["Fx"])
    with pytest.raises(ValueError, match="last axis"):
        spectrum_figure_from_arrays(freq, np.ones((2, 9)), quantity="psd", unit="N")
    with pytest.raises(ValueError, match="same, non-zero length"):
        EnvelopeLine("x", np.array([1.0, 2.0]), np.array([1.0]))


def test_psd_unit_strings() -> None:
    assert psd_unit("N") == "N²/Hz"
    assert psd_unit("N m") == "(N m)²/Hz"
    assert psd_unit("m/s²") == "(m/s²)²/Hz"
    assert psd_unit("") == "1/Hz"
