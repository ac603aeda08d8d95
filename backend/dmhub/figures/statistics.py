"""Statistics figures (§6.3.4, table 6.3.4-1): a time series with its mean and ±σ / ±3σ bands, and
moving statistics against time.

* :func:`statistics_figure` — the series (min/max preview) with the mean line, the ±σ and ±3σ bands
  (the σ of the result's ``sigma_form``) and, optionally, the 99.7 % time-rate value ±v around the mean;
  every number of table 6.3.4-1 is in ``layout.meta["statistics"]``.
* :func:`moving_statistics_figure` — window centres on x: the moving mean with its ±3σ band and the
  moving RMS, 0-p and p-p, optionally over the raw series.

:func:`statistics_figure_from_arrays` and :func:`moving_statistics_figure_from_arrays` draw the same from
plain values (a stored result: ``GET …/analyses/{id}/figure`` of a statistics analysis).

Trace ``meta["role"]``: ``"series"``, ``"mean"``, ``"band"`` (``meta["band"]`` ``"sigma"`` /
``"three_sigma"``), ``"time-rate"``, ``"moving"`` (``meta["statistic"]``).
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any, Literal

import numpy as np
import plotly.graph_objects as go  # type: ignore[import-untyped]
from numpy.typing import ArrayLike, NDArray

from dmhub.figures.decimate import decimate_series
from dmhub.figures.style import axis_title, channel_colour, finish_layout
from dmhub.science.stats import MovingStatisticsResult, StatisticsResult

Band = Literal["sigma", "three_sigma"]
MovingQuantity = Literal["mean", "three_sigma", "rms", "zero_to_peak", "peak_to_peak", "time_rate_value"]

_BAND_FILLS = {"sigma": "rgba(0,114,178,0.22)", "three_sigma": "rgba(0,114,178,0.10)"}
_BAND_LABELS = {"sigma": "mean ± σ", "three_sigma": "mean ± 3σ"}
_MOVING_LABELS = {
    "mean": "mean",
    "three_sigma": "3σ",
    "rms": "RMS",
    "zero_to_peak": "0-p",
    "peak_to_peak": "p-p",
    "time_rate_value": "99.7 % value",
}
_MOVING_COLOURS = {
    "mean": "#0072B2",
    "three_sigma": "#56B4E9",
    "rms": "#E69F00",
    "zero_to_peak": "#CC79A7",
    "peak_to_peak": "#882255",
    "time_rate_value": "#44AA99",
}


def _index(channel: int | tuple[int, ...]) -> tuple[int, ...]:
    return (channel,) if isinstance(channel, int) else tuple(channel)


def _pick(values: NDArray[Any], channel: tuple[int, ...], lead: tuple[int, ...], what: str) -> float:
    arr = np.asarray(values)
    if arr.shape != lead:
        raise ValueError(f"{what} has shape {arr.shape}, the statistics have {lead}")
    if arr.ndim == 0:
        if channel not in ((), (0,)):
            raise ValueError(f"channel={channel!r}: the statistics are of a single channel")
        return float(arr)
    if len(channel) != arr.ndim or any(not 0 <= c < n for c, n in zip(channel, arr.shape, strict=True)):
        raise ValueError(f"channel={channel!r} is not an index into the channel axes {arr.shape}")
    return float(arr[channel])


def _series_row(x: ArrayLike, channel: tuple[int, ...]) -> NDArray[np.float64]:
    arr = np.asarray(x, dtype=np.float64)
    if arr.ndim == 1:
        if channel not in ((), (0,)):
            raise ValueError(f"channel={channel!r}: x has a single channel")
        return arr
    return np.asarray(arr[channel], dtype=np.float64).ravel()


def _sigma(stats: StatisticsResult | MovingStatisticsResult) -> NDArray[np.float64]:
    return np.asarray(stats.sigma_time if stats.sigma_form == "time-series" else stats.sigma_set)


def _band_trace(
    t0: float, t1: float, lo: float, hi: float, *, band: str, value: float, unit: str
) -> go.Scatter:
    return go.Scatter(
        x=[t0, t1, t1, t0, t0],
        y=[lo, lo, hi, hi, lo],
        mode="lines",
        fill="toself",
        fillcolor=_BAND_FILLS[band],
        line={"width": 0},
        name=_BAND_LABELS[band],
        hoverinfo="skip",
        meta={"role": "band", "band": band, "half_width": value, "lower": lo, "upper": hi, "unit": unit},
    )


#: The numbers of table 6.3.4-1 a statistics figure states (``sigma`` is the σ of the result's form).
STATISTIC_NAMES: tuple[str, ...] = (
    "mean",
    "sigma",
    "three_sigma",
    "rms",
    "time_rate_value",
    "zero_to_peak",
    "peak_to_peak",
)


def statistics_figure(
    x: ArrayLike,
    fs: float,
    stats: StatisticsResult,
    *,
    channel: int | tuple[int, ...] = (),
    channel_name: str = "",
    t0_s: float = 0.0,
    bands: Sequence[Band] = ("three_sigma", "sigma"),
    show_time_rate: bool = True,
    max_points: int = 4000,
    time_range_s: tuple[float, float] | None = None,
    title: str | None = None,
    width: int | None = None,
    height: int | None = None,
    extra_meta: Mapping[str, Any] | None = None,
) -> go.Figure:
    """Time series with the statistics of :func:`dmhub.science.stats.time_statistics`.

    Parameters
    ----------
    x : array_like
        The samples the statistics were computed from, ``(..., n)``.
    fs : float
        Sampling frequency [Hz].
    stats : StatisticsResult
    channel : int or tuple of int
        Index into the leading axes of ``x`` (and of the statistics); ``()`` for a single series.
    bands : sequence of {"sigma", "three_sigma"}
        Bands around the mean, drawn in the given order (the wider one first reads best).
    show_time_rate : bool
        Dashed lines at mean ± the 99.7 % time-rate value.
    """
    idx = _index(channel)
    lead = np.asarray(stats.mean).shape
    series = _series_row(x, idx)
    values = {
        "mean": _pick(stats.mean, idx, lead, "mean"),
        "sigma": _pick(_sigma(stats), idx, lead, "sigma"),
        "three_sigma": _pick(stats.three_sigma, idx, lead, "three_sigma"),
        "rms": _pick(stats.rms, idx, lead, "rms"),
        "time_rate_value": _pick(stats.time_rate_value, idx, lead, "time_rate_value"),
        "zero_to_peak": _pick(stats.zero_to_peak, idx, lead, "zero_to_peak"),
        "peak_to_peak": _pick(stats.peak_to_peak, idx, lead, "peak_to_peak"),
    }
    return statistics_figure_from_arrays(
        series,
        fs,
        statistics=values,
        unit=stats.unit,
        sigma_form=stats.sigma_form,
        time_rate_fraction=stats.time_rate_fraction,
        spike_method=stats.spikes.method if stats.spikes is not None else "none",
        channel_name=channel_name,
        t0_s=t0_s,
        bands=bands,
        show_time_rate=show_time_rate,
        max_points=max_points,
        time_range_s=time_range_s,
        title=title,
        width=width,
        height=height,
        extra_meta=extra_meta,
    )


def statistics_figure_from_arrays(
    x: ArrayLike,
    fs: float,
    *,
    statistics: Mapping[str, float],
    unit: str,
    sigma_form: str = "time-series",
    time_rate_fraction: float = 0.997,
    spike_method: str = "none",
    channel_name: str = "",
    t0_s: float = 0.0,
    bands: Sequence[Band] = ("three_sigma", "sigma"),
    show_time_rate: bool = True,
    max_points: int = 4000,
    time_range_s: tuple[float, float] | None = None,
    title: str | None = None,
    width: int | None = None,
    height: int | None = None,
    extra_meta: Mapping[str, Any] | None = None,
) -> go.Figure:
    """The statistics figure of one series from plain values (a stored statistics result).

    Parameters
    ----------
    x : array_like
        ``(n,)`` the samples the statistics were computed from (sample ``i`` at ``t0_s + i/fs``).
    fs : float
        Sampling frequency [Hz].
    statistics : mapping
        The numbers of :data:`STATISTIC_NAMES` in ``unit``: ``mean``, ``sigma`` (the σ of ``sigma_form``),
        ``three_sigma``, ``rms``, ``time_rate_value``, ``zero_to_peak``, ``peak_to_peak``.
    unit : str
        Unit of ``x`` (``"N"``).
    sigma_form, time_rate_fraction, spike_method
        How the statistics were computed (stated in ``layout.meta``; ``time_rate_fraction`` names the
        time-rate lines).
    Other parameters as :func:`statistics_figure`.
    """
    missing = [k for k in STATISTIC_NAMES if k not in statistics]
    if missing:
        raise ValueError(f"statistics lacks {', '.join(missing)} (needs {', '.join(STATISTIC_NAMES)})")
    values = {k: float(statistics[k]) for k in STATISTIC_NAMES}
    mean, sigma, three = values["mean"], values["sigma"], values["three_sigma"]
    series = np.asarray(x, dtype=np.float64)
    if series.ndim != 1:
        raise ValueError(f"x must be one series (n,), got shape {series.shape}")
    d = decimate_series(series, fs, t0_s=t0_s, max_points=max_points, time_range_s=time_range_s)
    t_first = float(d.time_s[0]) if d.time_s.size else t0_s
    t_last = float(d.time_s[-1]) if d.time_s.size else t0_s
    fig = go.Figure()
    for band in bands:
        if band not in _BAND_LABELS:
            raise ValueError(f"band={band!r} must be 'sigma' or 'three_sigma'")
        half = sigma if band == "sigma" else three
        fig.add_trace(
            _band_trace(t_first, t_last, mean - half, mean + half, band=band, value=half, unit=unit)
        )
    fig.add_trace(
        go.Scatter(
            x=d.time_s,
            y=d.value,
            mode="lines",
            name=channel_name or "series",
            line={"color": channel_colour(0), "width": 1},
            hovertemplate=f"%{{x:.6g}} s<br>%{{y:.4g}} {unit}<extra></extra>",
            meta={
                "role": "series",
                "unit": unit,
                "decimated": d.decimated,
                "bucket_samples": d.bucket_samples,
            },
        )
    )
    fig.add_trace(
        go.Scatter(
            x=[t_first, t_last],
            y=[mean, mean],
            mode="lines",
            name="mean",
            line={"color": "#000000", "width": 1.5},
            hovertemplate=f"mean {mean:.4g} {unit}<extra></extra>",
            meta={"role": "mean", "value": mean, "unit": unit},
        )
    )
    if show_time_rate:
        v = values["time_rate_value"]
        pct = f"{100.0 * time_rate_fraction:g} %"
        for sign, show in ((1.0, True), (-1.0, False)):
            fig.add_trace(
                go.Scatter(
                    x=[t_first, t_last],
                    y=[mean + sign * v, mean + sign * v],
                    mode="lines",
                    name=f"mean ± {pct} value",
                    legendgroup="time-rate",
                    showlegend=show,
                    line={"color": "#882255", "dash": "dash", "width": 1.2},
                    hovertemplate=f"mean {'+' if sign > 0 else '−'} {pct} value<br>%{{y:.4g}} {unit}<extra></extra>",
                    meta={"role": "time-rate", "value": v, "sign": sign, "unit": unit},
                )
            )
    quantity = channel_name or "Value"
    fig.update_layout(
        xaxis={"title": {"text": axis_title("Time", "s")}},
        yaxis={"title": {"text": axis_title(quantity, unit)}},
    )
    meta: dict[str, Any] = {
        "units": {"x": "s", "y": unit},
        "channel": channel_name,
        "statistics": values,
        "sigma_form": sigma_form,
        "time_rate_fraction": time_rate_fraction,
        "spike_exclusion": spike_method,
        "decimated": d.decimated,
    }
    if extra_meta:
        meta.update(extra_meta)
    label = f"{channel_name} " if channel_name else ""
    return finish_layout(
        fig,
        kind="statistics",
        title=title or f"{label}statistics: mean {mean:.4g}, σ {sigma:.4g}, 3σ {three:.4g} {unit}",
        meta=meta,
        width=width,
        height=height,
    )


def moving_statistics_figure(
    moving: MovingStatisticsResult,
    *,
    channel: int | tuple[int, ...] = (),
    channel_name: str = "",
    quantities: Sequence[MovingQuantity] = ("mean", "rms", "zero_to_peak", "peak_to_peak"),
    three_sigma_band: bool = True,
    x: ArrayLike | None = None,
    t0_s: float = 0.0,
    max_points: int = 4000,
    title: str | None = None,
    width: int | None = None,
    height: int | None = None,
    extra_meta: Mapping[str, Any] | None = None,
) -> go.Figure:
    """Moving statistics of :func:`dmhub.science.stats.moving_statistics` against the window centres.

    Parameters
    ----------
    moving : MovingStatisticsResult
    channel : int or tuple of int
        Index into the leading axes (``()`` for a single series).
    quantities : sequence
        Statistics drawn as lines (all in the signal's unit).
    three_sigma_band : bool
        Shade moving mean ± 3σ.
    x : array_like, optional
        The raw samples (at ``moving.fs_hz``, first at ``t0_s``), drawn light grey underneath.
    """
    idx = _index(channel)
    n_windows = np.asarray(moving.time_s).shape

    def row(values: NDArray[Any], what: str) -> NDArray[np.float64]:
        arr = np.asarray(values, dtype=np.float64)
        if arr.ndim == 1:
            if idx not in ((), (0,)):
                raise ValueError(f"channel={channel!r}: the statistics are of a single channel")
            return arr
        try:
            out = np.asarray(arr[idx], dtype=np.float64)
        except IndexError:
            raise ValueError(f"channel={channel!r} is not an index into {arr.shape[:-1]}") from None
        if out.shape != n_windows:
            raise ValueError(f"{what}[channel] has shape {out.shape}, expected {n_windows}")
        return out

    wanted = dict.fromkeys([*quantities, *(("mean", "three_sigma") if three_sigma_band else ("mean",))])
    values = {}
    for q in wanted:
        if q not in _MOVING_LABELS:
            raise ValueError(f"quantity {q!r} must be one of {', '.join(_MOVING_LABELS)}")
        values[q] = row(getattr(moving, q), q)
    return moving_statistics_figure_from_arrays(
        moving.time_s,
        values,
        unit=moving.unit,
        window_s=moving.window_s,
        step_s=moving.step_s,
        sigma_form=moving.sigma_form,
        channel_name=channel_name,
        quantities=quantities,
        three_sigma_band=three_sigma_band,
        x=None if x is None else _series_row(x, idx),
        fs_hz=moving.fs_hz,
        t0_s=t0_s,
        max_points=max_points,
        title=title,
        width=width,
        height=height,
        extra_meta=extra_meta,
    )


def moving_statistics_figure_from_arrays(
    time_s: ArrayLike,
    values: Mapping[str, ArrayLike],
    *,
    unit: str,
    window_s: float,
    step_s: float,
    sigma_form: str = "time-series",
    channel_name: str = "",
    quantities: Sequence[MovingQuantity] = ("mean", "rms", "zero_to_peak", "peak_to_peak"),
    three_sigma_band: bool = True,
    x: ArrayLike | None = None,
    fs_hz: float | None = None,
    t0_s: float = 0.0,
    max_points: int = 4000,
    title: str | None = None,
    width: int | None = None,
    height: int | None = None,
    extra_meta: Mapping[str, Any] | None = None,
) -> go.Figure:
    """The moving-statistics figure of one channel from plain arrays (a stored statistics result).

    Parameters
    ----------
    time_s : array_like
        ``(n_windows,)`` window centres [s], sample 0 at t = 0 (``t0_s`` is added).
    values : mapping
        ``(n_windows,)`` moving statistics by name (``mean``, ``three_sigma``, ``rms``, ``zero_to_peak``,
        ``peak_to_peak``, ``time_rate_value``) in ``unit``; those drawn must be present.
    window_s, step_s : float
        Window length and step [s] (in the title and ``layout.meta``).
    x, fs_hz : optional
        The raw ``(n,)`` samples at ``fs_hz``, drawn light grey underneath.
    Other parameters as :func:`moving_statistics_figure`.
    """
    t = np.asarray(time_s, dtype=np.float64).ravel() + t0_s

    def row(name: str) -> NDArray[np.float64]:
        if name not in _MOVING_LABELS:
            raise ValueError(f"quantity {name!r} must be one of {', '.join(_MOVING_LABELS)}")
        if name not in values:
            raise ValueError(f"values lacks {name!r} (has {', '.join(values)})")
        out = np.asarray(values[name], dtype=np.float64)
        if out.shape != t.shape:
            raise ValueError(f"{name} has shape {out.shape}, expected {t.shape}")
        return out

    fig = go.Figure()
    if x is not None:
        if fs_hz is None:
            raise ValueError("x needs fs_hz, the sampling frequency of the samples [Hz]")
        d = decimate_series(np.asarray(x, dtype=np.float64), fs_hz, t0_s=t0_s, max_points=max_points)
        fig.add_trace(
            go.Scatter(
                x=d.time_s,
                y=d.value,
                mode="lines",
                name="series",
                line={"color": "#c7c7c7", "width": 1},
                hoverinfo="skip",
                meta={"role": "series", "unit": unit, "decimated": d.decimated},
            )
        )
    if three_sigma_band:
        mean = row("mean")
        three = row("three_sigma")
        fig.add_trace(
            go.Scatter(
                x=t,
                y=mean - three,
                mode="lines",
                line={"width": 0},
                name="mean − 3σ",
                showlegend=False,
                legendgroup="band",
                hoverinfo="skip",
                meta={"role": "band-edge", "band": "three_sigma", "edge": "lower"},
            )
        )
        fig.add_trace(
            go.Scatter(
                x=t,
                y=mean + three,
                mode="lines",
                line={"width": 0},
                fill="tonexty",
                fillcolor=_BAND_FILLS["three_sigma"],
                name="mean ± 3σ",
                legendgroup="band",
                hoverinfo="skip",
                meta={"role": "band", "band": "three_sigma", "unit": unit},
            )
        )
    for q in quantities:
        y = row(q)
        fig.add_trace(
            go.Scatter(
                x=t,
                y=y,
                mode="lines+markers" if t.size <= 60 else "lines",
                name=_MOVING_LABELS[q],
                line={"color": _MOVING_COLOURS[q], "width": 1.6},
                marker={"size": 4},
                hovertemplate=f"%{{x:.5g}} s<br>%{{y:.4g}} {unit}<extra>{_MOVING_LABELS[q]}</extra>",
                meta={"role": "moving", "statistic": q, "unit": unit},
            )
        )
    fig.update_layout(
        xaxis={"title": {"text": axis_title("Time (window centre)", "s")}},
        yaxis={"title": {"text": axis_title(channel_name or "Value", unit)}},
    )
    meta: dict[str, Any] = {
        "units": {"x": "s", "y": unit},
        "channel": channel_name,
        "window_s": window_s,
        "step_s": step_s,
        "n_windows": int(t.size),
        "sigma_form": sigma_form,
        "quantities": list(quantities),
    }
    if extra_meta:
        meta.update(extra_meta)
    label = f"{channel_name} " if channel_name else ""
    return finish_layout(
        fig,
        kind="moving-statistics",
        title=title or f"{label}moving statistics ({window_s:g} s windows)",
        meta=meta,
        width=width,
        height=height,
    )
