"""Time-series preview: min/max envelope per channel, time [s] and the channel's unit on the axes.

A recording of 6 channels × 240 000 samples reaches the browser as at most ``max_points`` points per
channel (:func:`dmhub.figures.decimate.decimate_series`): each bucket's minimum and maximum in time order,
so the line traces the envelope and no spike is lost. The viewer zooms by asking again with
``time_range_s`` — the server decimates just that window, down to the raw samples when few enough.

* :func:`timeseries_figure` — from the samples in memory.
* :func:`decimate_blocks` + :func:`timeseries_figure_from_series` — the same figure from a recording read
  block by block (``GET …/recordings/{id}/figure``): the envelope of each bucket is found as the blocks go
  by, so the whole record is never in memory, and the points are exactly those of
  :func:`~dmhub.figures.decimate.decimate_series` on the whole window.

Arrangements: ``"subplots"`` one row per channel, ``"overlay"`` one axis (one unit), ``"units"`` one row
per unit (forces in N together, torques in N m together) sharing the time axis.
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping, Sequence
from typing import Any, Literal

import numpy as np
import plotly.graph_objects as go  # type: ignore[import-untyped]
from numpy.typing import ArrayLike, NDArray

from dmhub.figures.decimate import (
    DecimatedSeries,
    _kept_indices,
    decimate_series,
    points_meta,
    sample_window,
)
from dmhub.figures.serialize import round_decimals
from dmhub.figures.style import axis_name, axis_title, channel_colour, finish_layout, rows_figure

Arrangement = Literal["subplots", "overlay", "units"]
ARRANGEMENTS: tuple[str, ...] = ("subplots", "overlay", "units")


def decimate_blocks(
    blocks: Iterable[ArrayLike],
    *,
    fs: float,
    t0_s: float = 0.0,
    start_index: int,
    stop_index: int,
    max_points: int = 4000,
) -> list[DecimatedSeries]:
    """Min/max envelopes of the samples ``start_index … stop_index-1`` given as consecutive blocks.

    Parameters
    ----------
    blocks : iterable of array_like
        ``(n_channels, b)`` blocks, in order, covering exactly the window (any block lengths).
    fs : float
        Sampling frequency [Hz].
    t0_s : float
        Time of sample 0 of the record [s].
    start_index, stop_index : int
        The window's sample span ``[start_index, stop_index)`` in the record.
    max_points : int
        Points per channel at most (``max_points // 2`` buckets of equal sample count).

    Returns
    -------
    list of DecimatedSeries
        One per channel, equal (bit for bit) to :func:`decimate_series` of the whole record with the
        window's ``time_range_s``: the buckets start at the window's first sample, each keeps its minimum
        and maximum (NaN ignored) in time order.
    """
    if isinstance(max_points, bool) or int(max_points) != max_points or max_points < 2:
        raise ValueError(f"max_points={max_points!r} must be an integer >= 2")
    if not (math.isfinite(fs) and fs > 0):
        raise ValueError(f"fs={fs!r} must be a positive sampling frequency [Hz]")
    n = stop_index - start_index
    if start_index < 0 or n <= 0:
        raise ValueError(f"the window [{start_index}, {stop_index}) holds no sample")
    max_points = int(max_points)
    bucket = 1 if n <= max_points else math.ceil(n / (max_points // 2))
    kept: list[list[NDArray[np.int64]]] = []
    values: list[list[NDArray[np.float64]]] = []
    done = 0  # window samples already reduced

    def reduce(chunk: NDArray[np.float64], offset: int) -> None:
        m = chunk.shape[1]
        starts = np.arange(0, m, bucket, dtype=np.int64)
        for c in range(chunk.shape[0]):
            k = np.arange(m, dtype=np.int64) if bucket == 1 else _kept_indices(chunk[c], starts, "minmax")
            kept[c].append(k + offset)
            values[c].append(chunk[c][k])

    carry: NDArray[np.float64] | None = None
    for block in blocks:
        arr = np.asarray(block, dtype=np.float64)
        if arr.ndim != 2:
            raise ValueError(f"blocks must be (n_channels, b), got shape {arr.shape}")
        if not kept:
            kept = [[] for _ in range(arr.shape[0])]
            values = [[] for _ in range(arr.shape[0])]
        buf = arr if carry is None or carry.shape[1] == 0 else np.concatenate([carry, arr], axis=1)
        whole = (buf.shape[1] // bucket) * bucket  # complete buckets now; the rest waits for the next block
        if whole:
            reduce(buf[:, :whole], done)
            done += whole
        carry = buf[:, whole:]
    if carry is not None and carry.shape[1]:
        reduce(carry, done)
        done += carry.shape[1]
    if done != n:
        raise ValueError(f"the blocks hold {done} samples, the window {n}")
    out = []
    for c in range(len(kept)):
        index = np.concatenate(kept[c]) + start_index
        out.append(
            DecimatedSeries(
                time_s=t0_s + index / fs,
                value=np.concatenate(values[c]),
                source_index=index,
                bucket_samples=bucket,
                start_index=start_index,
                stop_index=stop_index,
                max_points=max_points,
                decimated=bucket > 1,
            )
        )
    return out


def _rows(arrangement: str, units: Sequence[str]) -> list[int]:
    """Row (0-based) of each channel."""
    if arrangement == "subplots":
        return list(range(len(units)))
    if arrangement == "overlay":
        return [0] * len(units)
    order: list[str] = []
    for u in units:
        if u not in order:
            order.append(u)
    return [order.index(u) for u in units]


def timeseries_figure_from_series(
    series: Sequence[DecimatedSeries],
    *,
    fs: float,
    n_samples: int,
    t0_s: float = 0.0,
    units: str | Sequence[str] = "",
    channel_names: Sequence[str] | None = None,
    quantity: str | Sequence[str] | None = None,
    arrangement: Arrangement = "subplots",
    title: str | None = None,
    width: int | None = None,
    height: int | None = None,
    extra_meta: Mapping[str, Any] | None = None,
) -> go.Figure:
    """The time-series figure of envelopes already decimated (one :class:`DecimatedSeries` per channel,
    all of the same window). Parameters as :func:`timeseries_figure`; ``n_samples`` is the record's."""
    n_ch = len(series)
    if n_ch == 0:
        raise ValueError("series is empty: no channel to draw")
    if arrangement not in ARRANGEMENTS:
        raise ValueError(f"arrangement={arrangement!r} must be one of {', '.join(ARRANGEMENTS)}")
    names = list(channel_names) if channel_names is not None else [f"ch {i + 1}" for i in range(n_ch)]
    if len(names) != n_ch:
        raise ValueError(f"channel_names has {len(names)} names for {n_ch} channels")
    unit_list = [units] * n_ch if isinstance(units, str) else list(units)
    if len(unit_list) != n_ch:
        raise ValueError(f"units has {len(unit_list)} entries for {n_ch} channels")
    if arrangement == "overlay" and len(set(unit_list)) > 1:
        raise ValueError(f"arrangement='overlay' needs one unit, got {sorted(set(unit_list))}")
    if quantity is None:
        quantities = names if arrangement != "overlay" else ["Value"] * n_ch
    else:
        quantities = [quantity] * n_ch if isinstance(quantity, str) else list(quantity)
        if len(quantities) != n_ch:
            raise ValueError(f"quantity has {len(quantities)} entries for {n_ch} channels")
    row_of = _rows(arrangement, unit_list)
    n_rows = max(row_of) + 1
    fig = rows_figure(n_rows)
    bucket = 1
    decimated = False
    for i, d in enumerate(series):
        bucket = max(bucket, d.bucket_samples)
        decimated |= d.decimated
        row = row_of[i] + 1 if n_rows > 1 else None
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
                    "points": points_meta(d.value.size, d.n_input),
                },
            ),
            row=row,
            col=1 if row else None,
        )
    for r in range(n_rows):
        members = [i for i in range(n_ch) if row_of[i] == r]
        labels = list(dict.fromkeys(quantities[i] for i in members))
        fig.update_layout(
            {
                axis_name("x", r + 1): {
                    "title": {"text": axis_title("Time", "s") if r == n_rows - 1 else ""}
                },
                axis_name("y", r + 1): {
                    "title": {"text": axis_title(", ".join(labels), unit_list[members[0]])}
                },
            }
        )
    i0, i1 = series[0].start_index, series[0].stop_index
    t_lo = t0_s + i0 / fs
    t_hi = t0_s + max(i1 - 1, i0) / fs
    meta: dict[str, Any] = {
        "units": {"x": "s", "y": unit_list},
        "channels": names,
        "arrangement": arrangement,
        "fs_hz": float(fs),
        "n_samples": int(n_samples),
        "window_samples": [int(i0), int(i1)],
        "time_range_s": [t_lo, t_hi],
        "bucket_samples": bucket,
        "decimated": decimated,
        "max_points": series[0].max_points,
    }
    if extra_meta:
        meta.update(extra_meta)
    shared_row = any(row_of.count(r) > 1 for r in range(n_rows))
    return finish_layout(
        fig,
        kind="timeseries",
        title=title or "Time series",
        meta=meta,
        width=width,
        height=height,
        n_rows=n_rows,
        showlegend=shared_row,
    )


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
        y-axis quantity per channel (default the channel name, e.g. ``Fx [N]``; with
        ``arrangement="units"`` the row's channel names, ``Fx, Fy [N]``).
    max_points : int
        Points per channel at most (min/max pairs).
    time_range_s : (float, float), optional
        Window to draw [s] (zoom).
    arrangement : {"subplots", "overlay", "units"}
        One row per channel with a shared time axis, one axis (same unit only), or one row per unit.

    Returns
    -------
    plotly.graph_objects.Figure
        ``layout.meta``: ``units``, ``channels``, ``n_samples``, ``bucket_samples``, ``time_range_s``,
        ``window_samples``, ``decimated``.
    """
    arr = np.asarray(x, dtype=np.float64)
    if arr.ndim == 1:
        arr = arr[np.newaxis, :]
    if arr.ndim != 2 or arr.shape[1] == 0:
        raise ValueError(f"x must be (n,) or (n_channels, n) with n > 0, got shape {np.shape(x)}")
    if arrangement not in ARRANGEMENTS:
        raise ValueError(f"arrangement={arrangement!r} must be one of {', '.join(ARRANGEMENTS)}")
    n = arr.shape[1]
    sample_window(n, fs, t0_s=t0_s, time_range_s=time_range_s)  # validates fs and the window first
    series = [
        decimate_series(row, fs, t0_s=t0_s, max_points=max_points, time_range_s=time_range_s) for row in arr
    ]
    return timeseries_figure_from_series(
        series,
        fs=fs,
        n_samples=n,
        t0_s=t0_s,
        units=units,
        channel_names=channel_names,
        quantity=quantity,
        arrangement=arrangement,
        title=title,
        width=width,
        height=height,
        extra_meta=extra_meta,
    )
