"""Stem plots of line tables (dmhub.figures.lines)."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

from dmhub.figures.lines import LineSeries, amplitude_unit, line_table_figure, stem_figure
from dmhub.science.lines import extract_lines, harmonic_series, label_lines
from dmhub.science.spectra import psd_welch

FS = 3000.0


@pytest.fixture(scope="module")
def labelled():  # type: ignore[no-untyped-def]
    rng = np.random.default_rng(11)
    t = np.arange(60_000) / FS
    amps = {64.0: 0.007, 128.0: 0.0235, 192.0: 0.0218}  # slew lines of table 10.4.3.3-1, Fx [N rms]
    x = 1e-4 * rng.standard_normal((2, t.size))
    for f, a_rms in amps.items():
        x[0] += a_rms * math.sqrt(2) * np.sin(2 * np.pi * f * t)
        x[1] += 0.5 * a_rms * math.sqrt(2) * np.sin(2 * np.pi * f * t)
    psd = psd_welch(x, FS, segment_s=2.0, window="hanning", unit="N")
    lines = extract_lines(psd, prominence_db=20.0)
    return label_lines(lines, harmonic_series(64.0, 3, name="fp"), tolerance_hz=1.0), amps


def test_line_table_stems_values_and_labels(labelled: Any, as_json: Any, by_role: Any) -> None:
    extraction, amps = labelled
    fig = as_json(line_table_figure(extraction, channel_names=["Fx", "Fy"]))
    layout = fig["layout"]
    assert layout["meta"]["kind"] == "line-stems"
    assert layout["meta"]["units"] == {"x": "Hz", "y": ["N rms", "N rms"]}
    assert layout["yaxis"]["title"]["text"] == "Amplitude [N rms]" and layout["yaxis"]["type"] == "log"
    assert layout["xaxis"]["type"] == "linear" and layout["xaxis2"]["title"]["text"] == "Frequency [Hz]"

    stems = by_role(fig, "stem")
    tips = by_role(fig, "stem-tip")
    assert [t["name"] for t in stems] == ["Fx", "Fy"] and len(tips) == 2
    table = extraction.table(0)
    n = len(table.lines)
    assert n == 3 and stems[0]["meta"]["n_lines"] == 3
    xs, ys = stems[0]["x"], stems[0]["y"]
    assert len(xs) == 3 * n
    floor = ys[0]
    assert floor < min(table.rms)
    for i, line in enumerate(table.lines):
        assert xs[3 * i] == xs[3 * i + 1] == line.frequency_hz
        assert ys[3 * i] == floor and ys[3 * i + 1] == line.rms
        assert xs[3 * i + 2] is None and ys[3 * i + 2] is None  # break between stems
    assert tips[0]["text"] == ["1fp", "2fp", "3fp"]
    assert tips[0]["mode"] == "markers+text"
    np.testing.assert_allclose(tips[0]["y"], list(amps.values()), rtol=2e-3)  # band power over the lobe
    np.testing.assert_allclose(tips[1]["y"], 0.5 * np.array(list(amps.values())), rtol=5e-3)


def test_zero_to_peak_is_root_two_rms(labelled: Any, as_json: Any, by_role: Any) -> None:
    extraction, _ = labelled
    rms = as_json(line_table_figure(extraction.table(0), unit="N"))
    peak = as_json(line_table_figure(extraction.table(0), amplitude="0-p", unit="N", y_log=False))
    assert peak["layout"]["yaxis"]["title"]["text"] == "Amplitude [N 0-p]"
    assert peak["layout"]["yaxis"]["type"] == "linear"
    np.testing.assert_allclose(
        by_role(peak, "stem-tip")[0]["y"],
        math.sqrt(2) * np.array(by_role(rms, "stem-tip")[0]["y"]),
        rtol=1e-14,
    )
    assert by_role(peak, "stem")[0]["y"][0] == 0.0  # linear axis: stems from zero


def test_stem_figure_from_plain_series(as_json: Any, by_role: Any) -> None:
    many = LineSeries("Mz", np.arange(1, 41) * 10.0, np.linspace(1e-3, 1e-1, 40), unit="N m")
    fig = as_json(stem_figure(many, amplitude_kind="3-sigma"))
    assert fig["layout"]["yaxis"]["title"]["text"] == "Amplitude [N m 3σ]"
    (tip,) = by_role(fig, "stem-tip")
    assert tip["mode"] == "markers"  # 40 > max_text_labels: labels only in the hover
    assert amplitude_unit("rms", "") == "rms"
    with pytest.raises(ValueError, match="2 labels for 3 lines"):
        LineSeries("x", np.ones(3), np.ones(3), unit="N", labels=("a", "b"))
    with pytest.raises(ValueError, match="amplitude='peak'"):
        amplitude_unit("peak", "N")
    with pytest.raises(ValueError, match="at least one"):
        stem_figure([])
