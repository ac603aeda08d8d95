"""Spectrogram figure (dmhub.figures.spectrogram): time × frequency heatmap, bounds, units."""

from __future__ import annotations

from typing import Any

import numpy as np
import pytest
from scipy.signal import chirp

from dmhub.figures.spectrogram import spectrogram_figure
from dmhub.science.timefreq import spectrogram

FS = 3000.0


@pytest.fixture(scope="module")
def result():  # type: ignore[no-untyped-def]
    rng = np.random.default_rng(2)
    t = np.arange(int(60 * FS)) / FS
    x = np.vstack([chirp(t, 10.0, t[-1], 1000.0), 0.01 * rng.standard_normal(t.size)])
    return spectrogram(x, FS, segment_samples=1024, overlap=0.5, unit="N m")


def test_heatmap_axes_units_and_bounds(result: Any, as_json: Any, by_role: Any) -> None:
    fig = as_json(
        spectrogram_figure(result, channel=0, channel_name="Mz", max_freq_bins=200, max_time_bins=150)
    )
    layout = fig["layout"]
    assert layout["meta"]["kind"] == "spectrogram"
    assert layout["meta"]["units"] == {"x": "s", "y": "Hz", "z": "dB re 1 (N m)²/Hz"}
    assert (
        layout["xaxis"]["title"]["text"] == "Time [s]"
        and layout["yaxis"]["title"]["text"] == "Frequency [Hz]"
    )
    (heat,) = by_role(fig, "heatmap")
    assert heat["colorbar"]["title"]["text"] == "PSD [dB re 1 (N m)²/Hz]"
    z = np.array(heat["z"], dtype=float)
    assert z.shape[0] <= 200 and z.shape[1] <= 150
    assert z.shape == (len(heat["y"]), len(heat["x"]))
    assert layout["meta"]["input_shape"] == list(result.psd.shape[1:])
    # maximum hold over both axes: the overall maximum is kept to 0.01 dB
    assert np.nanmax(z) == pytest.approx(10 * np.log10(result.psd[0].max()), abs=0.005)
    # the chirp's ridge rises with time
    ridge = np.array(heat["y"])[np.nanargmax(z, axis=0)]
    assert ridge[-1] > ridge[0] + 800.0


def test_linear_colour_log_frequency_and_zoom(result: Any, as_json: Any, by_role: Any) -> None:
    fig = as_json(
        spectrogram_figure(
            result,
            channel=1,
            colour_scale="linear",
            y_log=True,
            freq_range_hz=(100.0, 200.0),
            time_range_s=(10, 20),
        )
    )
    (heat,) = by_role(fig, "heatmap")
    assert fig["layout"]["yaxis"]["type"] == "log"
    assert heat["colorbar"]["title"]["text"] == "PSD [(N m)²/Hz]"
    assert min(heat["y"]) >= 100.0 and max(heat["y"]) <= 200.0
    assert min(heat["x"]) >= 10.0 and max(heat["x"]) <= 20.0
    with pytest.raises(ValueError, match="channel=3"):
        spectrogram_figure(result, channel=3)
