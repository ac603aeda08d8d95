"""Figure → plain JSON dict, and the number rounding that keeps heatmap payloads small.

``to_json_dict`` is the one form a figure leaves the server in: the API's ``…/figure`` endpoints return
it, the browser passes it to ``Plotly.react``, the SVG export renders it. It contains only dicts, lists,
str, int, float, bool and None:

* numpy arrays and scalars become lists and Python numbers; plotly's base64 typed arrays
  (``{"dtype": "f8", "bdata": …, "shape": …}``, which plotly ≥ 6 emits for numpy input) are decoded
  to nested lists, so the frontend's own code (picking a speed row, reading a bin) needs no decoder;
* NaN and ±inf become ``None`` — strict JSON has no NaN (``JSON.parse`` rejects it) and plotly.js draws
  ``null`` as a gap, which is what a NaN means in these figures.

``json.dumps(to_json_dict(fig), allow_nan=False)`` therefore always succeeds.
"""

from __future__ import annotations

import base64
import math
from collections.abc import Mapping
from typing import Any

import numpy as np
import plotly.graph_objects as go  # type: ignore[import-untyped]
from numpy.typing import ArrayLike, NDArray

_TYPED_ARRAY_KEYS = frozenset({"dtype", "bdata", "shape"})
_PLOTLY_DTYPES = {
    "f8": np.float64,
    "f4": np.float32,
    "i1": np.int8,
    "u1": np.uint8,
    "i2": np.int16,
    "u2": np.uint16,
    "i4": np.int32,
    "u4": np.uint32,
}


def _array_to_list(arr: NDArray[Any]) -> Any:
    if arr.dtype.kind in "fc":
        if arr.dtype.kind == "c":
            raise TypeError("complex arrays cannot be drawn; pass magnitude or phase")
        if not np.all(np.isfinite(arr)):
            obj = arr.astype(object)
            obj[~np.isfinite(arr)] = None
            return obj.tolist()
        return arr.tolist()
    if arr.dtype.kind in "iub":
        return arr.tolist()
    if arr.dtype.kind in "UO":
        return [_plain(v) for v in arr.tolist()] if arr.ndim == 1 else _plain(arr.tolist())
    if arr.dtype.kind == "M":
        return np.datetime_as_string(arr).tolist()
    raise TypeError(f"cannot serialise an array of dtype {arr.dtype}")


def _decode_typed_array(spec: Mapping[str, Any]) -> Any:
    dtype = _PLOTLY_DTYPES.get(str(spec["dtype"]))
    if dtype is None:
        raise TypeError(f"unknown plotly typed-array dtype {spec['dtype']!r}")
    arr = np.frombuffer(base64.b64decode(spec["bdata"]), dtype=dtype)
    shape = spec.get("shape")
    if shape is not None:
        dims = [int(s) for s in str(shape).split(",")] if isinstance(shape, str) else [int(s) for s in shape]
        arr = arr.reshape(dims)
    return _array_to_list(arr)


def _plain(obj: Any) -> Any:
    if isinstance(obj, np.generic):  # before float/int: np.float64 is a float subclass
        return _plain(obj.item())
    if obj is None or isinstance(obj, (str, bool, int)):
        return obj
    if isinstance(obj, float):
        return float(obj) if math.isfinite(obj) else None
    if isinstance(obj, Mapping):
        keys = set(obj)
        if "bdata" in keys and "dtype" in keys and keys <= _TYPED_ARRAY_KEYS:
            return _decode_typed_array(obj)
        return {str(k): _plain(v) for k, v in obj.items()}
    if isinstance(obj, (list, tuple)):
        return [_plain(v) for v in obj]
    if isinstance(obj, np.ndarray):
        return _array_to_list(obj)
    if hasattr(obj, "to_plotly_json"):
        return _plain(obj.to_plotly_json())
    raise TypeError(f"cannot serialise {type(obj).__name__} in a figure")


def to_json_dict(fig: go.Figure | Mapping[str, Any]) -> dict[str, Any]:
    """The figure as a plain, strictly JSON-serialisable dict ``{"data": [...], "layout": {...}}``.

    Parameters
    ----------
    fig : plotly.graph_objects.Figure or a figure dict (e.g. ``fig.to_plotly_json()``)

    Returns
    -------
    dict
        Only dicts, lists, str, int, float, bool and None; non-finite numbers are ``None``.
    """
    raw = fig.to_plotly_json() if isinstance(fig, go.Figure) else fig
    out = _plain(raw)
    if not isinstance(out, dict):
        raise TypeError("a figure must be a mapping with 'data' and 'layout'")
    out.setdefault("data", [])
    out.setdefault("layout", {})
    return out


def round_decimals(values: ArrayLike, decimals: int) -> NDArray[np.float64]:
    """Round to ``decimals`` places so each number prints short (``-123.45``, not 17 digits).

    ``rint(v·10^d) / 10^d`` divides two exact doubles, so the result is the double nearest the decimal
    and Python's shortest repr prints exactly ``d`` decimals. Non-finite values pass through.
    """
    arr = np.asarray(values, dtype=np.float64)
    scale = 10.0**decimals
    with np.errstate(invalid="ignore", over="ignore"):
        return np.asarray(np.rint(arr * scale) / scale, dtype=np.float64)


def round_significant(values: ArrayLike, digits: int) -> NDArray[np.float64]:
    """Round to ``digits`` significant digits with a short repr (``1.234e-05``); 0 and non-finite pass.

    As in :func:`round_decimals` the last operation is a division (or multiplication) of exact
    integers by an exact power of ten whenever that power is at most 1e22, which covers the levels of
    any physical spectrum.
    """
    if digits < 1:
        raise ValueError(f"digits={digits} must be >= 1")
    arr = np.asarray(values, dtype=np.float64)
    out = arr.copy()
    ok = np.isfinite(arr) & (arr != 0.0)
    if not np.any(ok):
        return out
    v = arr[ok]
    exponent = digits - 1 - np.floor(np.log10(np.abs(v))).astype(np.int64)
    exponent = np.clip(exponent, -22, 22)
    pos = exponent >= 0
    res = np.empty_like(v)
    scale_pos = 10.0 ** exponent[pos].astype(np.float64)
    res[pos] = np.rint(v[pos] * scale_pos) / scale_pos
    scale_neg = 10.0 ** (-exponent[~pos]).astype(np.float64)
    res[~pos] = np.rint(v[~pos] / scale_neg) * scale_neg
    out[ok] = res
    return out
