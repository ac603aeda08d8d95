"""Time-series preview: min/max envelope per channel, time [s] and the channel's unit on the axes.

A recording of 6 channels × 240 000 samples reaches the browser as at most ``max_points`` points per
channel (:func:`dmhub.figures.decimate.decimate_series`): each bucket's minimum and maximum in time order,
so the line traces the envelope and no spike is lost. The viewer zooms by asking again with
``time_range_s`` — the server decimates just that window, down to the raw samples when few enough.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any, Literal

import numpy as np
import plotly.graph_objects as go  # type: ignore[import-untyped]
from numpy.typing import ArrayLike

from dmhub.figures.decimate import decimate_series, sample_window
from dmhub.figures.serialize import round_decimals
from dmhub.figures.style import axis_name, axis_title, channel_colour, finish_layout, rows_figure

Arrangement = Literal["subplots", "overlay"]


def timeseries_figure(
    x: ArrayLike,
    fs: float,
    *,
    t0_s: float = 0.0,
    units: str | Sequence[str] = "",
    channel_names: Sequence[str] | None = None,
    quantity: str | Sequence[str] | None = None,
    max_points: int = 4000,
    time_range_s: tuple[float, float] | None = None,
    arrangement: Arrangement = "subplots",
    title: str | None = None,
    width: int | None = None,
    height: int | None = None,
    extra_meta: Mapping[str, Any] | None = None,
) -> go.Figure:
    """Min/max preview of one or more channels.

    Parameters
    ----------
    x : array_like
        ``(n,)`` or ``(n_channels, n)`` samples (sample ``i`` at ``t0_s + i/fs``).
    fs : float
        Sampling frequency [Hz].
    t0_s : float
        Time of the first sample [s].
    units : str or sequence of str
        Unit of each channel (``"N"``, ``"N m"``).
    channel_names : sequence of str, optional
        ``"Fx"`` …; default ``"ch 1"`` ….
    quantity : str or sequence of str, optional
        y-axis quantity per channel (default the channel name, e.g. ``Fx [N]``).
    max_points : int
        Points per channel at most (min/max pairs).
    time_range_s : (float, float), optional
        Window to draw [s] (zoom).
    arrangement : {"subplots", "overlay"}
        One row per channel with a shared time axis, or one axis (same unit only).

    Returns
    -------
    plotly.graph_objects.Figure
        ``layout.meta``: ``units``, ``channels``, ``n_samples``, ``bucket_samples``, ``time_range_s``,
        ``decimated``.
    """
    arr = np.asarray(x, dtype=np.float64)
    if arr.ndim == 1:
        arr = arr[np.newaxis, :]
    if arr.ndim != 2 or arr.shape[1] == 0:
        raise ValueError(f"x must be (n,) or (n_channels, n) with n > 0, got shape {np.shape(x)}")
    if arrangement not in ("subplots", "overlay"):
        raise ValueError(f"arrangement={arrangement!r} must be 'subplots' or 'overlay'")
    n_ch, n = arr.shape
    names = list(channel_names) if channel_names is not None else [f"ch {i + 1}" for i in range(n_ch)]
    if len(names) != n_ch:
        raise ValueError(f"channel_names has {len(names)} names for {n_ch} channels")
    unit_list = [units] * n_ch if isinstance(units, str) else list(units)
    if len(unit_list) != n_ch:
        raise ValueError(f"units has {len(unit_list)} entries for {n_ch} channels")
    if quantity is None:
        quantities = names if arrangement == "subplots" else ["Value"] * n_ch
    else:
        quantities = [quantity] * n_ch if isinstance(quantity, str) else list(quantity)
    if arrangement == "overlay" and len(set(unit_list)) > 1:
        raise ValueError(f"arrangement='overlay' needs one unit, got {sorted(set(unit_list))}")
    i0, i1 = sample_window(n, fs, t0_s=t0_s, time_range_s=time_range_s)
    n_rows = n_ch if arrangement == "subplots" else 1
    fig = rows_figure(n_rows)
    bucket = 1
    decimated = False
    for i in range(n_ch):
        d = decimate_series(arr[i], fs, t0_s=t0_s, max_points=max_points, time_range_s=time_range_s)
        bucket = max(bucket, d.bucket_samples)
        decimated |= d.decimated
        row = i + 1 if n_rows > 1 else None
        fig.add_trace(
            go.Scatter(
                x=round_decimals(d.time_s, 9),  # ns: exact enough, and a third of the payload saved
                y=d.value,
                mode="lines",
                name=names[i],
                line={"color": channel_colour(i), "width": 1},
                hovertemplate=f"%{{x:.6g}} s<br>%{{y:.4g}} {unit_list[i]}<extra>{names[i]}</extra>",
                meta={
                    "role": "series",
                    "channel": names[i],
                    "unit": unit_list[i],
                    "envelope": "min/max" if d.decimated else "samples",
                    "bucket_samples": d.bucket_samples,
                },
            ),
            row=row,
            col=1 if row else None,
        )
    for r in range(1, n_rows + 1):
        fig.update_layout(
            {
                axis_name("x", r): {"title": {"text": axis_title("Time", "s") if r == n_rows else ""}},
                axis_name("y", r): {"title": {"text": axis_title(quantities[r - 1], unit_list[r - 1])}},
            }
        )
    t_lo = t0_s + i0 / fs
    t_hi = t0_s + max(i1 - 1, i0) / fs
    meta: dict[str, Any] = {
        "units": {"x": "s", "y": unit_list},
        "channels": names,
        "fs_hz": float(fs),
        "n_samples": int(n),
        "window_samples": [int(i0), int(i1)],
        "time_range_s": [t_lo, t_hi],
        "bucket_samples": bucket,
        "decimated": decimated,
        "max_points": max_points,
    }
    if extra_meta:
        meta.update(extra_meta)
    return finish_layout(
        fig,
        kind="timeseries",
        title=title or "Time series",
        meta=meta,
        width=width,
        height=height,
        n_rows=n_rows,
        showlegend=n_rows == 1 and n_ch > 1,
    )
