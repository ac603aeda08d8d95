"""Figures in the reader's language (issue #19 item 6): every figure kind localized to Japanese keeps no
English word of the server's message table in any text a person reads (titles, axes, legends,
annotations, hover templates), keeps what the interface reads (meta, legend groups, channel names), and
English stays byte-for-byte what the builder drew."""

from __future__ import annotations

import math
import re
from collections.abc import Callable
from typing import Any

import numpy as np
import plotly.graph_objects as go
import pytest

from dmhub.core.i18n import MESSAGES
from dmhub.figures import EnvelopeLine, spectrum_figure_from_arrays, to_json_dict
from dmhub.figures.diff import AxisPair, as_version_axis, version_diff_figure
from dmhub.figures.localize import SKIPPED_KEYS, TEXT_KEYS, localize_figure
from dmhub.figures.wheel_modes import amplification_figure
from dmhub.science.dynamics.wheel_modes import FittedMode
from tests.figures.test_conventions import BUILDERS, FREQ

#: Units and symbols: the same in both languages.
SYMBOLS = frozenset(
    {"Hz", "rpm", "dB", "re", "rms", "RMS", "PSD", "deg", "E_s", "dh_D", "dt", "h_D", "p", "SHA", "Craig"}
)
#: The names the fixtures give their channels, axes and versions (data, not words of the table).
DATA_NAMES = frozenset({"ch", "Fx", "Fy", "Fz", "Mx", "My", "Mz", "spectrum", "torque", "N", "m", "s"})
WORD = re.compile(r"[A-Za-z][A-Za-z_]+")
TEMPLATE_TOKENS = re.compile(r"%\{[^}]*\}|<[^>]*>")


def _table_words() -> frozenset[str]:
    words: set[str] = set()
    for key, entry in MESSAGES.items():
        if key.startswith("figure."):
            words.update(WORD.findall(re.sub(r"\{\w+\}", "", entry["en"])))
    return frozenset(words - SYMBOLS)


TABLE_WORDS = _table_words()


def _more_builders() -> dict[str, Callable[[], go.Figure]]:
    speed = np.linspace(100.0, 400.0, 5)
    whirl = FittedMode("backward_whirl", 110.0, 0.2, 0.04, 0.003, 1.2, 0.01, "compliance", True)
    old = as_version_axis("lines", [10.0, 37.0], [0.1, 0.03], "N", ["1N", ""])
    new = as_version_axis("lines", [10.0, 120.0], [0.1, 0.05], "N", ["1N", "2N"])
    return {
        "spectrum-assessed": lambda: spectrum_figure_from_arrays(
            FREQ,
            1.0 / FREQ,
            quantity="narrowband_rms",
            unit="N",
            channel_names=["Fx"],
            background=0.1 / FREQ,
            not_assessable=FREQ > 900.0,
            snr_threshold_db=6.0,
            envelopes=[EnvelopeLine(label="requirement", freq_hz=FREQ, limit=np.full(FREQ.size, 0.01))],
        ),
        "version-diff": lambda: version_diff_figure(
            [AxisPair("Fx", old, new), AxisPair("Fy", None, new)], from_name="v1", to_name="v2"
        ),
        "amplification": lambda: amplification_figure(
            [("2N", 2.0, speed, np.ones(5)), ("4.7N", 4.7, speed, np.ones(5))], [whirl], component="Fx"
        ),
    }


ALL = {**BUILDERS, **_more_builders()}


def _texts(value: Any, text: bool = False) -> list[str]:
    if isinstance(value, dict):
        return [
            s for k, v in value.items() if k not in SKIPPED_KEYS for s in _texts(v, text or k in TEXT_KEYS)
        ]
    if isinstance(value, list):
        return [s for v in value for s in _texts(v, text)]
    return [value] if text and isinstance(value, str) else []


def _english(texts: list[str]) -> set[str]:
    found = set()
    for t in texts:
        found.update(w for w in WORD.findall(TEMPLATE_TOKENS.sub(" ", t)) if w in TABLE_WORDS)
    return found - DATA_NAMES


@pytest.mark.parametrize("kind", sorted(ALL))
def test_a_japanese_figure_has_no_english_word_of_the_table(kind: str) -> None:
    en = to_json_dict(ALL[kind]())
    assert _english(_texts(en)), f"{kind}: the English figure should use words of the table"
    ja = localize_figure(en, "ja")
    left = _english(_texts(ja))
    assert not left, f"{kind}: English left in the Japanese figure: {sorted(left)}"
    assert ja["layout"]["meta"] == {**en["layout"]["meta"], "language": "ja"}
    assert [t.get("meta") for t in ja["data"]] == [t.get("meta") for t in en["data"]]
    assert [t.get("legendgroup") for t in ja["data"]] == [t.get("legendgroup") for t in en["data"]]
    assert re.search(r"[\u3040-\u30ff\u4e00-\u9fff]", str(ja["layout"]) + str(ja["data"])), kind


@pytest.mark.parametrize("kind", sorted(ALL))
def test_english_is_the_figure_as_drawn(kind: str) -> None:
    en = to_json_dict(ALL[kind]())
    assert localize_figure(en, "en") == en


def test_subplot_titles_that_name_channels_are_kept() -> None:
    fig = to_json_dict(BUILDERS["timeseries"]())
    fig["layout"]["meta"]["channels"] = ["Time"]  # a channel called like a word of the table
    fig["layout"]["annotations"] = [{"text": "Time", "yref": "paper"}]
    assert localize_figure(fig, "ja")["layout"]["annotations"][0]["text"] == "Time"


def test_units_and_numbers_are_not_touched() -> None:
    fig = to_json_dict(BUILDERS["spectrum"]())
    ja = localize_figure(fig, "ja")
    assert ja["layout"]["yaxis"]["title"]["text"].endswith("[N²/Hz]")
    assert ja["data"][0]["x"] == fig["data"][0]["x"] and ja["data"][0]["y"] == fig["data"][0]["y"]
    assert not math.isnan(float(ja["data"][0]["y"][0]))
