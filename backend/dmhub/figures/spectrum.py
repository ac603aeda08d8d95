"""Spectrum figure: PSD, narrowband RMS or amplitude per channel, with background, envelopes and the
bins where the measurement is not above the background shaded (§5, §7.3.1, DOMAIN §5 and §7).

* log-log by default (the field's convention for PSD and narrowband plots), linear axes as options;
* units in every axis title: ``Frequency [Hz]``, ``PSD [N²/Hz]``, ``Narrowband RMS [N rms]``,
  ``Amplitude [N 0-p]``;
* the background run dashed grey, requirement envelopes as named lines (e.g. the manufacturing target
  dotted and the post-environment target solid, fig. 10.1.3.1-2);
* not-assessable bins (S/N below the threshold) as grey rectangles behind the data, one legend entry;
* every trace decimated on the server to at most ``max_points`` points with per-bucket maxima, so no
  line is lost (:func:`dmhub.figures.decimate.decimate_spectrum`).

Trace ``meta["role"]`` tells the frontend what a trace is: ``"spectrum"``, ``"background"``,
``"envelope"``; the shading is in ``layout.shapes`` with ``name`` ``"not assessable …"``.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from typing import Any, Literal

import numpy as np
import plotly.graph_objects as go  # type: ignore[import-untyped]
from numpy.typing import ArrayLike, NDArray

from dmhub.figures.decimate import decimate_spectrum, mask_ranges, points_meta
from dmhub.figures.style import (
    BACKGROUND_COLOUR,
    ENVELOPE_COLOUR,
    VERDICT_FILLS,
    DashName,
    axis_name,
    axis_ref,
    axis_title,
    channel_colour,
    finish_layout,
    peak_unit,
    psd_unit,
    rms_unit,
    rows_figure,
)
from dmhub.science.background import BackgroundComparison
from dmhub.science.spectra import (
    AmplitudeSpectrumResult,
    NarrowbandResult,
    PsdResult,
    amplitude_from_psd,
)

FloatArray = NDArray[np.float64]
SpectrumQuantity = Literal["psd", "narrowband_rms", "amplitude"]
Arrangement = Literal["subplots", "overlay"]

QUANTITY_LABELS: dict[str, str] = {
    "psd": "PSD",
    "narrowband_rms": "Narrowband RMS",
    "amplitude": "Amplitude",
}


def quantity_unit(quantity: str, unit: str) -> str:
    """Display unit of ``quantity`` of a signal in ``unit``: ``N²/Hz``, ``N rms``, ``N 0-p``."""
    if quantity == "psd":
        return psd_unit(unit)
    if quantity == "narrowband_rms":
        return rms_unit(unit)
    if quantity == "amplitude":
        return peak_unit(unit)
    raise ValueError(f"quantity={quantity!r} must be one of {', '.join(QUANTITY_LABELS)}")


@dataclass(frozen=True)
class EnvelopeLine:
    """A requirement line to draw: vertices ``(freq_hz, limit)`` in the plotted quantity's unit.

    On log-log axes a power law ``c·f^p`` is straight, so its band end points suffice; on linear axes
    pass enough points. ``applies_to`` names the channels (rows) it belongs to (``None`` = all).
    """

    label: str
    freq_hz: FloatArray
    limit: FloatArray
    dash: DashName = "solid"
    colour: str = ENVELOPE_COLOUR
    applies_to: tuple[str, ...] | None = None
    width: float = 2.0

    def __post_init__(self) -> None:
        freq = np.asarray(self.freq_hz, dtype=np.float64).ravel()
        limit = np.asarray(self.limit, dtype=np.float64).ravel()
        if freq.size != limit.size or freq.size < 1:
            raise ValueError(
                f"envelope {self.label!r}: freq_hz ({freq.size}) and limit ({limit.size}) must have the "
                "same, non-zero length"
            )
        object.__setattr__(self, "freq_hz", freq)
        object.__setattr__(self, "limit", limit)
        if self.applies_to is not None:
            object.__setattr__(self, "applies_to", tuple(self.applies_to))


@dataclass(frozen=True)
class _Panel:
    name: str
    unit: str
    values: FloatArray
    background: FloatArray | None
    not_assessable: NDArray[np.bool_] | None
    colour: str
    meta: dict[str, Any] = field(default_factory=dict)


def _channels(values: ArrayLike, n_freq: int, name: str) -> FloatArray:
    arr = np.asarray(values, dtype=np.float64)
    if arr.ndim == 0 or arr.shape[-1] != n_freq:
        raise ValueError(
            f"{name} must have the frequency grid ({n_freq} bins) on its last axis, got {arr.shape}"
        )
    return arr.reshape(-1, n_freq)


def _names(names: Sequence[str] | None, n: int, what: str = "ch") -> list[str]:
    if names is None:
        return [f"{what} {i + 1}" for i in range(n)]
    out = [str(v) for v in names]
    if len(out) != n:
        raise ValueError(f"channel_names has {len(out)} names for {n} channels")
    return out


def _units(unit: str | Sequence[str], n: int) -> list[str]:
    if isinstance(unit, str):
        return [unit] * n
    out = [str(u) for u in unit]
    if len(out) != n:
        raise ValueError(f"units has {len(out)} entries for {n} channels")
    return out


def _hover(x_unit: str, y_unit: str, name: str) -> str:
    return f"%{{x:.5g}} {x_unit}<br>%{{y:.4g}} {y_unit}<extra>{name}</extra>"


def _axis_type(log: bool) -> str:
    return "log" if log else "linear"


def _range(values: tuple[float, float] | None, log: bool) -> list[float] | None:
    if values is None:
        return None
    lo, hi = values
    if log:
        if lo <= 0:
            raise ValueError(f"range {values!r} must be positive on a log axis")
        return [math.log10(lo), math.log10(hi)]
    return [float(lo), float(hi)]


def add_mask_shapes(
    fig: go.Figure,
    freq_hz: FloatArray,
    mask: NDArray[np.bool_],
    *,
    row_index: int,
    fill: str,
    name: str,
    legendgroup: str,
    showlegend: bool,
    x_log: bool,
    max_ranges: int = 100,
) -> int:
    """Rectangles over the flagged bins, full height of the row; returns how many were added."""
    ranges = mask_ranges(freq_hz, mask, max_ranges=max_ranges, scale="log" if x_log else "linear")
    # One layout update for all rectangles: fig.add_shape re-validates the whole layout each call, which
    # is quadratic in the number of shapes (hundreds of ranges took a minute).
    shapes = [
        {
            "type": "rect",
            "xref": axis_ref("x", row_index),
            "yref": f"{axis_ref('y', row_index)} domain",
            "x0": float(lo),
            "x1": float(hi),
            "y0": 0.0,
            "y1": 1.0,
            "fillcolor": fill,
            "line": {"width": 0},
            "layer": "below",
            "name": name,
            "legendgroup": legendgroup,
            "showlegend": bool(showlegend and i == 0),
        }
        for i, (lo, hi) in enumerate(ranges)
    ]
    if shapes:
        fig.update_layout(shapes=[*fig.layout.shapes, *shapes])
    return int(ranges.shape[0])


def add_envelope(
    fig: go.Figure,
    envelope: EnvelopeLine,
    *,
    row: int | None,
    showlegend: bool,
    y_unit: str,
    x_range: tuple[float, float] | None = None,
) -> None:
    freq = envelope.freq_hz
    limit = envelope.limit
    if x_range is not None:
        keep = (freq >= x_range[0]) & (freq <= x_range[1])
        freq, limit = freq[keep], limit[keep]
    trace = go.Scatter(
        x=freq,
        y=limit,
        mode="lines",
        name=envelope.label,
        legendgroup=f"envelope:{envelope.label}",
        showlegend=showlegend,
        line={"color": envelope.colour, "dash": envelope.dash, "width": envelope.width},
        hovertemplate=_hover("Hz", y_unit, envelope.label),
        meta={"role": "envelope", "label": envelope.label, "dash": envelope.dash},
    )
    if row is None:
        fig.add_trace(trace)
    else:
        fig.add_trace(trace, row=row, col=1)


def spectrum_figure_from_arrays(
    freq_hz: ArrayLike,
    values: ArrayLike,
    *,
    quantity: SpectrumQuantity,
    unit: str | Sequence[str],
    channel_names: Sequence[str] | None = None,
    background: ArrayLike | None = None,
    not_assessable: ArrayLike | None = None,
    snr_threshold_db: float | None = None,
    envelopes: Sequence[EnvelopeLine] = (),
    arrangement: Arrangement = "subplots",
    x_log: bool = True,
    y_log: bool = True,
    max_points: int = 2000,
    freq_range_hz: tuple[float, float] | None = None,
    title: str | None = None,
    width: int | None = None,
    height: int | None = None,
    extra_meta: Mapping[str, Any] | None = None,
) -> go.Figure:
    """Spectrum figure from plain arrays.

    Parameters
    ----------
    freq_hz : array_like
        ``(n_freq,)`` increasing frequencies [Hz].
    values : array_like
        ``(..., n_freq)`` spectra, already in ``quantity`` (PSD [unit²/Hz], narrowband RMS [unit rms] or
        0-p amplitude [unit]); the leading axes are the channels.
    quantity : {"psd", "narrowband_rms", "amplitude"}
        What ``values`` are; sets the axis title and unit.
    unit : str or sequence of str
        Unit of the signal (``"N"``, ``"N m"``), one for all channels or one per channel.
    channel_names : sequence of str, optional
        Channel labels (``"Fx"`` …), default ``"ch 1"`` ….
    background : array_like, optional
        Background spectra of the same shape and quantity, drawn dashed grey.
    not_assessable : array_like of bool, optional
        ``(..., n_freq)`` bins to shade grey (S/N below ``snr_threshold_db``).
    snr_threshold_db : float, optional
        Threshold named in the shading's legend entry.
    envelopes : sequence of EnvelopeLine
        Requirement lines in the plotted quantity's unit.
    arrangement : {"subplots", "overlay"}
        One row per channel (shared frequency axis) or all channels on one axis (same unit only;
        shading is then the union over channels).
    x_log, y_log : bool
        Log axes (default log-log).
    max_points : int
        Points per trace after decimation (per-bucket maxima).
    freq_range_hz : (float, float), optional
        Frequency span to draw (and to decimate for — a zoomed view asks for it).
    title, width, height : optional
        Figure title and size [px].
    extra_meta : mapping, optional
        Added to ``layout.meta`` (provenance such as the analysis id).

    Returns
    -------
    plotly.graph_objects.Figure
    """
    if quantity not in QUANTITY_LABELS:
        raise ValueError(f"quantity={quantity!r} must be one of {', '.join(QUANTITY_LABELS)}")
    if arrangement not in ("subplots", "overlay"):
        raise ValueError(f"arrangement={arrangement!r} must be 'subplots' or 'overlay'")
    freq = np.asarray(freq_hz, dtype=np.float64).ravel()
    vals = _channels(values, freq.size, "values")
    n_ch = vals.shape[0]
    names = _names(channel_names, n_ch)
    units = _units(unit, n_ch)
    display_units = [quantity_unit(quantity, u) for u in units]
    bg = None if background is None else _channels(background, freq.size, "background")
    if bg is not None and bg.shape != vals.shape:
        raise ValueError(f"background has shape {bg.shape}, values {vals.shape}")
    na = None
    if not_assessable is not None:
        na_arr = np.asarray(not_assessable, dtype=bool)
        na = np.broadcast_to(na_arr.reshape(-1, freq.size), vals.shape)
    if arrangement == "overlay" and len(set(display_units)) > 1:
        raise ValueError(
            f"arrangement='overlay' needs one unit, got {sorted(set(display_units))}; use 'subplots'"
        )

    scale: Literal["log", "linear"] = "log" if x_log else "linear"
    panels = [
        _Panel(
            name=names[i],
            unit=display_units[i],
            values=vals[i],
            background=None if bg is None else bg[i],
            not_assessable=None if na is None else na[i],
            colour=channel_colour(i),
        )
        for i in range(n_ch)
    ]
    n_rows = n_ch if arrangement == "subplots" else 1
    fig = rows_figure(n_rows, subplot_titles=names if arrangement == "subplots" and n_ch > 1 else None)
    label = QUANTITY_LABELS[quantity]
    na_label = (
        f"not assessable (S/N < {snr_threshold_db:g} dB)"
        if snr_threshold_db is not None
        else "not assessable"
    )
    decimated_any = False
    shapes_drawn = False
    shown_envelopes: set[str] = set()
    for i, panel in enumerate(panels):
        row = i + 1 if arrangement == "subplots" else 1
        row_arg = row if n_rows > 1 else None
        d = decimate_spectrum(
            freq, panel.values, max_points=max_points, scale=scale, freq_range_hz=freq_range_hz
        )
        decimated_any |= d.decimated
        trace = go.Scatter(
            x=d.freq_hz,
            y=d.value,
            mode="lines",
            name=panel.name,
            legendgroup=f"channel:{panel.name}",
            line={"color": panel.colour, "width": 1.4},
            hovertemplate=_hover("Hz", panel.unit, panel.name),
            meta={
                "role": "spectrum",
                "channel": panel.name,
                "unit": panel.unit,
                "decimated": d.decimated,
                "n_input": d.n_input,
                "points": points_meta(d.freq_hz.size, d.n_input),
            },
        )
        fig.add_trace(trace, row=row_arg, col=1 if row_arg else None)
        if panel.background is not None:
            db = decimate_spectrum(
                freq, panel.background, max_points=max_points, scale=scale, freq_range_hz=freq_range_hz
            )
            bg_name = "background" if arrangement == "subplots" else f"{panel.name} background"
            fig.add_trace(
                go.Scatter(
                    x=db.freq_hz,
                    y=db.value,
                    mode="lines",
                    name=bg_name,
                    legendgroup="background" if arrangement == "subplots" else f"background:{panel.name}",
                    showlegend=(i == 0) or arrangement == "overlay",
                    line={"color": BACKGROUND_COLOUR, "dash": "dash", "width": 1.2},
                    hovertemplate=_hover("Hz", panel.unit, bg_name),
                    meta={
                        "role": "background",
                        "channel": panel.name,
                        "unit": panel.unit,
                        "points": points_meta(db.freq_hz.size, db.n_input),
                    },
                ),
                row=row_arg,
                col=1 if row_arg else None,
            )
        if panel.not_assessable is not None and arrangement == "subplots":
            sel = np.ones(freq.size, dtype=bool)
            if freq_range_hz is not None:
                sel = (freq >= freq_range_hz[0]) & (freq <= freq_range_hz[1])
            added = add_mask_shapes(
                fig,
                freq,
                panel.not_assessable & sel,
                row_index=row,
                fill=VERDICT_FILLS["not_assessable"],
                name=na_label,
                legendgroup="not-assessable",
                showlegend=not shapes_drawn,
                x_log=x_log,
            )
            shapes_drawn |= added > 0
        for env in envelopes:
            if arrangement == "overlay" and i > 0:
                break
            if arrangement == "subplots" and env.applies_to is not None and panel.name not in env.applies_to:
                continue
            add_envelope(
                fig,
                env,
                row=row_arg,
                showlegend=env.label not in shown_envelopes,
                y_unit=panel.unit,
                x_range=freq_range_hz,
            )
            shown_envelopes.add(env.label)
    if na is not None and arrangement == "overlay":
        union = np.any(na, axis=0)
        if freq_range_hz is not None:
            union = union & (freq >= freq_range_hz[0]) & (freq <= freq_range_hz[1])
        add_mask_shapes(
            fig,
            freq,
            union,
            row_index=1,
            fill=VERDICT_FILLS["not_assessable"],
            name=na_label,
            legendgroup="not-assessable",
            showlegend=True,
            x_log=x_log,
        )

    for r in range(1, n_rows + 1):
        unit_r = panels[r - 1].unit if arrangement == "subplots" else panels[0].unit
        fig.update_layout(
            {
                axis_name("x", r): {
                    "type": _axis_type(x_log),
                    "title": {"text": axis_title("Frequency", "Hz") if r == n_rows else ""},
                    "range": _range(freq_range_hz, x_log),
                },
                axis_name("y", r): {"type": _axis_type(y_log), "title": {"text": axis_title(label, unit_r)}},
            }
        )
    meta: dict[str, Any] = {
        "quantity": quantity,
        "units": {"x": "Hz", "y": display_units if arrangement == "subplots" else display_units[0]},
        "channels": names,
        "arrangement": arrangement,
        "x_log": x_log,
        "y_log": y_log,
        "max_points": max_points,
        "decimated": decimated_any,
        "freq_range_hz": list(freq_range_hz) if freq_range_hz is not None else None,
    }
    if snr_threshold_db is not None:
        meta["snr_threshold_db"] = snr_threshold_db
    if extra_meta:
        meta.update(extra_meta)
    return finish_layout(
        fig,
        kind="spectrum",
        title=title or label,
        meta=meta,
        width=width,
        height=height,
        n_rows=n_rows,
    )


def _same_grid(a: FloatArray, b: FloatArray, what: str) -> None:
    if a.shape != b.shape or not np.allclose(a, b, rtol=1e-12, atol=0.0):
        raise ValueError(
            f"{what} is on a different frequency grid ({b.size} bins) than the spectrum ({a.size})"
        )


def spectrum_figure(
    spectrum: PsdResult | NarrowbandResult | AmplitudeSpectrumResult,
    *,
    quantity: SpectrumQuantity | None = None,
    background: PsdResult | BackgroundComparison | None = None,
    channel_names: Sequence[str] | None = None,
    units: Sequence[str] | None = None,
    envelopes: Sequence[EnvelopeLine] = (),
    arrangement: Arrangement = "subplots",
    x_log: bool = True,
    y_log: bool = True,
    max_points: int = 2000,
    freq_range_hz: tuple[float, float] | None = None,
    title: str | None = None,
    width: int | None = None,
    height: int | None = None,
    extra_meta: Mapping[str, Any] | None = None,
) -> go.Figure:
    """Spectrum figure from a science result.

    Parameters
    ----------
    spectrum : PsdResult, NarrowbandResult or AmplitudeSpectrumResult
        A PSD can be drawn as ``"psd"`` (default), ``"narrowband_rms"`` (``sqrt(PSD·Δf)``, the manual's
        ``rms_average``) or ``"amplitude"`` (coherent-gain-corrected 0-p, :func:`amplitude_from_psd`);
        the other two results only as themselves.
    background : PsdResult or BackgroundComparison, optional
        A background PSD (drawn dashed, converted to the same quantity), or a comparison, which also
        gives the not-assessable bins (``~assessable``) and the threshold for the legend.
    units : sequence of str, optional
        Per-channel signal units (default the result's ``unit`` for all).
    Other parameters
        As :func:`spectrum_figure_from_arrays`.
    """
    freq = np.asarray(spectrum.freq_hz, dtype=np.float64)
    values: FloatArray
    if isinstance(spectrum, PsdResult):
        q: SpectrumQuantity = quantity or "psd"
        if q == "psd":
            values = spectrum.psd
        elif q == "narrowband_rms":
            values = np.sqrt(spectrum.psd * spectrum.df_hz)
        else:
            values = amplitude_from_psd(spectrum).amplitude
    elif isinstance(spectrum, NarrowbandResult):
        q = quantity or "narrowband_rms"
        if q != "narrowband_rms":
            raise ValueError(f"a NarrowbandResult can only be drawn as 'narrowband_rms', not {q!r}")
        values = spectrum.rms
    elif isinstance(spectrum, AmplitudeSpectrumResult):
        q = quantity or "amplitude"
        if q != "amplitude":
            raise ValueError(f"an AmplitudeSpectrumResult can only be drawn as 'amplitude', not {q!r}")
        values = spectrum.amplitude
    else:
        raise TypeError(
            f"spectrum must be a PsdResult, NarrowbandResult or AmplitudeSpectrumResult, got {type(spectrum)}"
        )

    df_hz = float(getattr(spectrum, "df_hz", np.median(np.diff(freq)) if freq.size > 1 else 1.0))
    bg_values: FloatArray | None = None
    not_assessable: NDArray[np.bool_] | None = None
    threshold: float | None = None
    if isinstance(background, BackgroundComparison):
        _same_grid(freq, background.freq_hz, "background")
        bg_psd = background.background_psd
        op_psd = background.operating_psd
        not_assessable = ~background.assessable
        threshold = background.threshold_db
        if q == "psd":
            bg_values = bg_psd
        elif q == "narrowband_rms":
            bg_values = np.sqrt(bg_psd * df_hz)
        else:
            # amplitude ∝ sqrt(PSD) bin by bin with the same window factors
            with np.errstate(divide="ignore", invalid="ignore"):
                bg_values = np.asarray(values, dtype=np.float64) * np.sqrt(bg_psd / op_psd)
    elif isinstance(background, PsdResult):
        _same_grid(freq, background.freq_hz, "background")
        if q == "psd":
            bg_values = background.psd
        elif q == "narrowband_rms":
            bg_values = np.sqrt(background.psd * background.df_hz)
        else:
            bg_values = amplitude_from_psd(background).amplitude
    elif background is not None:
        raise TypeError(f"background must be a PsdResult or BackgroundComparison, got {type(background)}")

    meta: dict[str, Any] = {"source": type(spectrum).__name__}
    if isinstance(spectrum, PsdResult):
        meta.update({"df_hz": spectrum.df_hz, "window": spectrum.window, "n_segments": spectrum.n_segments})
    if extra_meta:
        meta.update(extra_meta)
    return spectrum_figure_from_arrays(
        freq,
        values,
        quantity=q,
        unit=list(units) if units is not None else spectrum.unit,
        channel_names=channel_names,
        background=bg_values,
        not_assessable=not_assessable,
        snr_threshold_db=threshold,
        envelopes=envelopes,
        arrangement=arrangement,
        x_log=x_log,
        y_log=y_log,
        max_points=max_points,
        freq_range_hz=freq_range_hz,
        title=title,
        width=width,
        height=height,
        extra_meta=meta,
    )
