"""to_json_dict and the payload rounding helpers (dmhub.figures.serialize)."""

from __future__ import annotations

import json

import numpy as np
import plotly.graph_objects as go
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from dmhub.figures.serialize import round_decimals, round_significant, to_json_dict


def _walk(obj: object) -> None:
    """Fail on anything but plain JSON types."""
    if isinstance(obj, dict):
        for k, v in obj.items():
            assert isinstance(k, str)
            _walk(v)
    elif isinstance(obj, list):
        for v in obj:
            _walk(v)
    else:
        assert obj is None or type(obj) in (str, int, float, bool), type(obj)


def test_numpy_and_typed_arrays_become_plain_lists() -> None:
    z = np.arange(6, dtype=np.float64).reshape(2, 3)
    z[1, 1] = np.nan
    fig = go.Figure(
        [
            go.Heatmap(x=np.array([1.0, 2.0, 3.0]), y=np.array([10, 20]), z=z),
            go.Scatter(x=np.arange(3), y=np.array([1.0, np.inf, -np.inf]), meta={"order": np.float64(2.5)}),
        ]
    )
    raw = fig.to_plotly_json()
    assert "bdata" in raw["data"][0]["z"]  # plotly >= 6 emits base64 typed arrays for numpy input
    out = to_json_dict(fig)
    _walk(out)
    heat, line = out["data"]
    assert heat["z"] == [[0.0, 1.0, 2.0], [3.0, None, 5.0]]
    assert heat["x"] == [1.0, 2.0, 3.0] and heat["y"] == [10, 20]
    assert line["y"] == [1.0, None, None]
    assert line["meta"] == {"order": 2.5}
    json.dumps(out, allow_nan=False)


def test_accepts_a_figure_dict_and_fills_missing_keys() -> None:
    out = to_json_dict({"data": [{"type": "scatter", "x": (1, 2)}]})
    assert out == {"data": [{"type": "scatter", "x": [1, 2]}], "layout": {}}


def test_rejects_what_cannot_be_drawn() -> None:
    with pytest.raises(TypeError, match="complex"):
        to_json_dict({"data": [{"y": np.array([1j])}], "layout": {}})
    with pytest.raises(TypeError, match="cannot serialise object"):
        to_json_dict({"data": [{"y": object()}], "layout": {}})


def test_round_decimals_prints_short() -> None:
    values = np.array([-123.456789, 0.0049, 1e-9, np.nan])
    out = round_decimals(values, 2)
    assert [repr(float(v)) for v in out[:3]] == ["-123.46", "0.0", "0.0"]
    assert np.isnan(out[3])


@settings(max_examples=50, deadline=None)
@given(
    st.floats(min_value=1e-15, max_value=1e12, allow_nan=False, allow_infinity=False),
    st.sampled_from([1.0, -1.0]),
    st.integers(min_value=1, max_value=6),
)
def test_round_significant_is_close_and_short(value: float, sign: float, digits: int) -> None:
    v = sign * value
    out = float(round_significant(np.array([v]), digits)[0])
    assert out == pytest.approx(v, rel=0.5 * 10.0 ** (1 - digits) * 1.0000001)
    mantissa = repr(out).split("e")[0].lstrip("-").replace(".", "").strip("0")
    assert len(mantissa) <= digits


def test_round_significant_passes_zero_and_nonfinite() -> None:
    out = round_significant(np.array([0.0, np.nan, np.inf, 12345.678]), 3)
    assert out[0] == 0.0 and np.isnan(out[1]) and out[2] == np.inf and out[3] == 12300.0
    with pytest.raises(ValueError, match="digits=0"):
        round_significant([1.0], 0)
