"""The overlay of two model versions (dmhub.figures.diff): stems for line tables and narrowband RMS for
continuous spectra, the older version grey, units on every axis, log axes as the spectrum figures, one
row per axis with the axes only one version has named."""

from __future__ import annotations

import json
import re
from typing import Any

import numpy as np
import pytest

from dmhub.figures import to_json_dict
from dmhub.figures.diff import AxisPair, as_version_axis, version_diff_figure
from dmhub.figures.style import BACKGROUND_COLOUR, channel_colour


def _lines(freq: list[float], amp: list[float], labels: list[str] | None = None, unit: str = "N") -> Any:
    return as_version_axis("lines", freq, amp, unit, labels)


def test_line_tables_overlay_as_stems(as_json: Any, by_role: Any) -> None:
    old = _lines([10.0, 37.0, 120.0], [0.1, 0.03, 0.05], ["1N", "", "2N"])
    new = _lines([10.0, 120.0, 250.0], [0.1, 0.055, 0.007], ["1N", "2N", ""])
    fig = as_json(version_diff_figure([AxisPair("Fx", old, new)], from_name="v1", to_name="v2"))
    layout = fig["layout"]
    assert layout["meta"]["kind"] == "version-diff"
    assert layout["meta"]["units"] == {"x": "Hz", "y": ["N rms"]}
    assert (layout["meta"]["from"], layout["meta"]["to"], layout["meta"]["status"]) == ("v1", "v2", ["both"])
    assert layout["title"]["text"] == "v1 → v2"
    assert layout["xaxis"]["type"] == "linear" and layout["yaxis"]["type"] == "log"  # as the stem plots
    assert layout["xaxis"]["title"]["text"] == "Frequency [Hz]"
    assert layout["yaxis"]["title"]["text"] == "Amplitude [N rms]"
    stems = {t["meta"]["version"]: t for t in by_role(fig, "stem")}
    tips = {t["meta"]["version"]: t for t in by_role(fig, "stem-tip")}
    assert set(stems) == set(tips) == {"from", "to"}
    assert stems["from"]["line"]["color"] == BACKGROUND_COLOUR and stems["to"]["line"][
        "color"
    ] == channel_colour(0)
    assert [t["name"] for t in by_role(fig, "stem")] == ["v1 Fx", "v2 Fx"]
    assert tips["from"]["x"] == [10.0, 37.0, 120.0] and tips["to"]["y"] == [0.1, 0.055, 0.007]
    assert tips["to"]["text"] == ["1N", "2N", ""]
    # both versions' stems start at one floor: a decade below the smallest line of either (0.007 → 1e-4)
    floors = {stems[s]["y"][0] for s in stems}
    assert floors == {1e-4}
    xs, ys = stems["to"]["x"], stems["to"]["y"]
    assert xs[3:6] == [120.0, 120.0, None] and ys[3:6] == [1e-4, 0.055, None]
    assert all(t["meta"]["channel"] == "Fx" and t["meta"]["unit"] == "N rms" for t in fig["data"])


def test_continuous_spectra_overlay_log_log_and_decimated(as_json: Any, by_role: Any) -> None:
    freq = np.arange(1, 20001) * 0.5
    rng = np.random.default_rng(9)
    old = 1e-4 * (1 + 0.1 * rng.random(freq.size))
    new = old.copy()
    new[12345] = 3e-2  # a new peak must survive decimation
    fig = as_json(
        version_diff_figure(
            [
                AxisPair(
                    "Fy", as_version_axis("bins", freq, old, "N"), as_version_axis("bins", freq, new, "N")
                )
            ],
            max_points=500,
            delta_f_hz=0.5,
        )
    )
    layout = fig["layout"]
    assert layout["xaxis"]["type"] == "log" and layout["yaxis"]["type"] == "log"  # as the spectrum figures
    assert layout["yaxis"]["title"]["text"] == "Narrowband RMS [N rms]"
    assert layout["meta"]["delta_f_hz"] == 0.5
    traces = {t["meta"]["version"]: t for t in by_role(fig, "spectrum")}
    assert traces["from"]["line"]["dash"] == "dash" and traces["to"]["line"]["dash"] == "solid"
    for t in traces.values():
        assert len(t["x"]) <= 500 and t["meta"]["decimated"] and t["meta"]["n_input"] == freq.size
    assert max(traces["to"]["y"]) == pytest.approx(3e-2, rel=0, abs=0)
    assert traces["to"]["x"][int(np.argmax(traces["to"]["y"]))] == freq[12345]
    assert max(traces["from"]["y"]) < 1.2e-4


def test_mixed_kinds_and_axes_only_in_one_version(as_json: Any, by_role: Any) -> None:
    freq = np.linspace(1.0, 100.0, 100)
    pairs = [
        AxisPair("Fx", _lines([10.0], [0.1]), as_version_axis("bins", freq, np.full(100, 1e-3), "N")),
        AxisPair("Mz", None, _lines([5.0], [1e-3], unit="N m")),
        AxisPair("Fz", _lines([10.0], [0.05]), None),
    ]
    fig = as_json(version_diff_figure(pairs, from_name="v3", to_name="v4"))
    layout = fig["layout"]
    assert layout["meta"]["channels"] == ["Fx", "Mz", "Fz"]
    assert layout["meta"]["status"] == ["both", "added", "removed"]
    assert layout["meta"]["units"]["y"] == ["N rms", "N m rms", "N rms"]
    assert layout["xaxis"]["type"] == "log"  # a continuous spectrum is drawn
    assert layout["yaxis"]["title"]["text"] == "Narrowband RMS / line amplitude [N rms]"
    assert layout["yaxis2"]["title"]["text"] == "Amplitude [N m rms]"
    assert layout["xaxis3"]["title"]["text"] == "Frequency [Hz]" and layout["xaxis"]["title"]["text"] == ""
    titles = [a["text"] for a in layout["annotations"]]
    assert titles == ["Fx", "Mz (only in v4)", "Fz (only in v3)"]
    versions = [(t["meta"]["channel"], t["meta"]["version"], t["meta"]["role"]) for t in fig["data"]]
    assert versions == [
        ("Fx", "from", "stem"),
        ("Fx", "from", "stem-tip"),
        ("Fx", "to", "spectrum"),
        ("Mz", "to", "stem"),
        ("Mz", "to", "stem-tip"),
        ("Fz", "from", "stem"),
        ("Fz", "from", "stem-tip"),
    ]


def test_figure_conventions() -> None:
    fig = version_diff_figure(
        [AxisPair("Fx", _lines([10.0], [0.1]), _lines([10.0], [0.2]))], title="RW v1 → v2"
    )
    text = json.dumps(to_json_dict(fig), allow_nan=False)
    out = json.loads(text)
    layout = out["layout"]
    assert layout["title"]["text"] == "RW v1 → v2"
    assert 300 <= layout["width"] <= 2000 and 300 <= layout["height"] <= 2000
    titled = [
        layout[k]["title"]["text"]
        for k in layout
        if re.fullmatch(r"[xy]axis\d*", k) and layout[k]["title"]["text"]
    ]
    assert titled and all(re.search(r"\[[^\]]+\]$", t) for t in titled)
    assert all((t.get("meta") or {}).get("role") for t in out["data"])
    assert "http" not in text and len(json.dumps(layout["template"])) < 1500


def test_bad_input_is_refused() -> None:
    with pytest.raises(ValueError, match="at least one"):
        version_diff_figure([])
    with pytest.raises(ValueError, match="neither version"):
        AxisPair("Fx", None, None)
    with pytest.raises(ValueError, match="3 frequencies but 2 values"):
        as_version_axis("lines", [1.0, 2.0, 3.0], [1.0, 2.0], "N")
    with pytest.raises(ValueError, match="basis"):
        as_version_axis("stems", [1.0], [1.0], "N")  # type: ignore[arg-type]
