"""Spectrogram: STFT PSD as a time × frequency heatmap (table 8.1-1, transient / non-stationary signals).

Time [s] on x, frequency [Hz] on y, colour the PSD in dB re 1 unit²/Hz (or linear). Both axes are
reduced by per-bucket maxima (:func:`dmhub.figures.decimate.decimate_heatmap`) to at most
``max_freq_bins × max_time_bins`` cells — a maximum-hold, so a short transient or a thin line keeps its
level.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Literal

import numpy as np
import plotly.graph_objects as go  # type: ignore[import-untyped]
from numpy.typing import ArrayLike

from dmhub.figures.decimate import decimate_heatmap
from dmhub.figures.serialize import round_decimals, round_significant
from dmhub.figures.style import HEATMAP_COLOURSCALE, axis_title, db_unit, finish_layout, psd_unit
from dmhub.figures.waterfall import channel_matrix, level_db
from dmhub.science.timefreq import SpectrogramResult


def spectrogram_figure_from_arrays(
    time_s: ArrayLike,
    freq_hz: ArrayLike,
    psd: ArrayLike,
    *,
    unit: str,
    channel_name: str = "",
    colour_scale: Literal["db", "linear"] = "db",
    max_freq_bins: int = 400,
    max_time_bins: int = 300,
    freq_range_hz: tuple[float, float] | None = None,
    time_range_s: tuple[float, float] | None = None,
    y_log: bool = False,
    dynamic_range_db: float | None = None,
    colorscale: str = HEATMAP_COLOURSCALE,
    title: str | None = None,
    width: int | None = None,
    height: int | None = None,
    extra_meta: Mapping[str, Any] | None = None,
) -> go.Figure:
    """Spectrogram heatmap from plain arrays.

    Parameters
    ----------
    time_s : array_like
        ``(n_time,)`` segment centres [s], increasing.
    freq_hz : array_like
        ``(n_freq,)`` frequencies [Hz], increasing.
    psd : array_like
        ``(n_freq, n_time)`` one-sided PSD [unit²/Hz].
    unit : str
        Signal unit.
    colour_scale : {"db", "linear"}
        ``10·log10(PSD)`` (0.01 dB) or the PSD (4 significant digits).
    max_freq_bins, max_time_bins : int
        Cells at most along frequency and time (per-bucket maxima).
    freq_range_hz, time_range_s : optional
        Spans to draw and decimate for (zoom).
    y_log : bool
        Log frequency axis (the DC row is then not drawn by plotly).
    dynamic_range_db : float, optional
        With dB colour: range ``[max - dynamic_range_db, max]``.
    """
    t = np.asarray(time_s, dtype=np.float64).ravel()
    f = np.asarray(freq_hz, dtype=np.float64).ravel()
    z = np.asarray(psd, dtype=np.float64)
    if z.shape != (f.size, t.size):
        raise ValueError(f"psd has shape {z.shape}, expected (n_freq, n_time) = {(f.size, t.size)}")
    if colour_scale not in ("db", "linear"):
        raise ValueError(f"colour_scale={colour_scale!r} must be 'db' or 'linear'")
    by_freq = decimate_heatmap(f, z, max_bins=max_freq_bins, axis=0, value_range=freq_range_hz)
    by_time = decimate_heatmap(t, by_freq.z, max_bins=max_time_bins, axis=1, value_range=time_range_s)
    value_unit = psd_unit(unit)
    if colour_scale == "db":
        colour = round_decimals(level_db(by_time.z, power=True), 2)
        colour_unit = db_unit(value_unit)
        z_fmt = ".2f"
    else:
        colour = round_significant(by_time.z, 4)
        colour_unit = value_unit
        z_fmt = ".4g"
    zmin = zmax = None
    if dynamic_range_db is not None:
        if colour_scale != "db" or not (dynamic_range_db > 0):
            raise ValueError("dynamic_range_db needs colour_scale='db' and a positive value [dB]")
        if np.any(np.isfinite(colour)):
            zmax = float(np.nanmax(colour))
            zmin = zmax - float(dynamic_range_db)
    fig = go.Figure(
        go.Heatmap(
            x=by_time.axis_values,
            y=by_freq.axis_values,
            z=colour,
            zmin=zmin,
            zmax=zmax,
            colorscale=colorscale,
            colorbar={"title": {"text": axis_title("PSD", colour_unit), "side": "right"}},
            name=channel_name or "spectrogram",
            hovertemplate=f"%{{x:.5g}} s<br>%{{y:.5g}} Hz<br>%{{z:{z_fmt}}} {colour_unit}<extra></extra>",
            meta={
                "role": "heatmap",
                "unit": colour_unit,
                "freq_bins_per_cell": by_freq.bins_per_column,
                "time_bins_per_cell": by_time.bins_per_column,
            },
        )
    )
    fig.update_layout(
        xaxis={"type": "linear", "title": {"text": axis_title("Time", "s")}},
        yaxis={"type": "log" if y_log else "linear", "title": {"text": axis_title("Frequency", "Hz")}},
    )
    meta: dict[str, Any] = {
        "colour_scale": colour_scale,
        "channel": channel_name,
        "units": {"x": "s", "y": "Hz", "z": colour_unit},
        "x_log": False,
        "y_log": y_log,
        "shape": [int(colour.shape[0]), int(colour.shape[1])],
        "input_shape": [int(f.size), int(t.size)],
        "decimated": by_freq.decimated or by_time.decimated,
    }
    if extra_meta:
        meta.update(extra_meta)
    name = f"{channel_name} " if channel_name else ""
    return finish_layout(
        fig,
        kind="spectrogram",
        title=title or f"{name}spectrogram",
        meta=meta,
        width=width,
        height=height if height is not None else 520,
    )


def spectrogram_figure(
    result: SpectrogramResult,
    *,
    channel: int | tuple[int, ...] = 0,
    channel_name: str | None = None,
    colour_scale: Literal["db", "linear"] = "db",
    max_freq_bins: int = 400,
    max_time_bins: int = 300,
    freq_range_hz: tuple[float, float] | None = None,
    time_range_s: tuple[float, float] | None = None,
    y_log: bool = False,
    dynamic_range_db: float | None = None,
    title: str | None = None,
    width: int | None = None,
    height: int | None = None,
) -> go.Figure:
    """Spectrogram figure of one channel of a :class:`SpectrogramResult` (``psd[channel]``)."""
    psd = channel_matrix(np.asarray(result.psd, dtype=np.float64), channel)
    return spectrogram_figure_from_arrays(
        result.time_s,
        result.freq_hz,
        psd,
        unit=result.unit,
        channel_name=channel_name or "",
        colour_scale=colour_scale,
        max_freq_bins=max_freq_bins,
        max_time_bins=max_time_bins,
        freq_range_hz=freq_range_hz,
        time_range_s=time_range_s,
        y_log=y_log,
        dynamic_range_db=dynamic_range_db,
        title=title,
        width=width,
        height=height,
        extra_meta={
            "df_hz": result.df_hz,
            "window": result.window,
            "segment_samples": result.segment_samples,
        },
    )
