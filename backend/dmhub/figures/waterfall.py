"""Waterfall: speed × frequency heatmap with order lines f = h·Ω (§10.1.3.1, fig. 9.2-2, DOMAIN §5).

Speed (rpm by default) on y, linear; frequency [Hz] on x; colour the PSD in dB re 1 unit²/Hz (or the
narrowband RMS, in dB re 1 unit rms or linear) with the unit on the colour bar. Columns are per-bucket
maxima along frequency (:func:`dmhub.figures.decimate.decimate_heatmap`), so 80 speeds × 4096 bins
reach the browser as at most ``max_bins`` columns and no line disappears; dB values are rounded to
0.01 dB (invisible in colour, and it halves the payload).

Each order line (1N, 2N, cage, ball pass …) is its own trace with
``meta = {"role": "order-line", "order": h, "label": "1N"}``, ``legendgroup = "order:<label>"`` and
``visible`` True or ``"legendonly"`` — the UI toggles them without asking the server. Each is drawn over a
white outline trace (``meta.role = "order-outline"``, same label, no legend entry) and carries its label
at a point along it, staggered where rays end close together (:func:`label_positions`); the colours
(``style.ORDER_LINE_COLOURS``) read on the white legend (WCAG contrast ≥ 3, tested).
:func:`order_cut_figure_from_arrays` is the order cut: one order's RMS against speed
(:func:`dmhub.science.order_cut.order_cut`).
:func:`waterfall_speed_figure` (and :func:`waterfall_speed_figure_from_arrays`, from a stored result) is
the spectrum at one speed (a click on the heatmap) with the order frequencies at that speed marked.
"""

from __future__ import annotations

import math
from collections.abc import Collection, Mapping, Sequence
from typing import Any, Literal

import numpy as np
import plotly.graph_objects as go  # type: ignore[import-untyped]
from numpy.typing import ArrayLike, NDArray

from dmhub.figures.decimate import decimate_heatmap, points_meta
from dmhub.figures.serialize import round_decimals, round_significant
from dmhub.figures.spectrum import QUANTITY_LABELS, quantity_unit, spectrum_figure_from_arrays
from dmhub.figures.style import (
    HEATMAP_COLOURSCALE,
    ORDER_LABEL_SHADOW,
    ORDER_LINE_COLOURS,
    ORDER_LINE_OUTLINE,
    axis_title,
    db_unit,
    finish_layout,
)
from dmhub.science.dynamics.wheel_modes import FittedMode
from dmhub.science.order_cut import order_cut
from dmhub.science.timefreq import OrderLines, WaterfallResult
from dmhub.science.units import RPM_PER_RAD_S

FloatArray = NDArray[np.float64]
WaterfallQuantity = Literal["psd", "narrowband_rms"]
ColourScale = Literal["db", "linear"]
SpeedDisplayUnit = Literal["rpm", "rad/s", "Hz"]
Orders = OrderLines | Mapping[str, float] | Sequence[float]

_SPEED_FACTORS: dict[str, float] = {"rpm": RPM_PER_RAD_S, "rad/s": 1.0, "Hz": 1.0 / (2.0 * math.pi)}
_SPEED_LABELS: dict[str, str] = {"rpm": "Speed", "rad/s": "Speed", "Hz": "Rotation frequency"}


def speed_factor(speed_unit: str) -> float:
    """Display speed per rad/s for ``"rpm"``, ``"rad/s"`` or ``"Hz"`` (rotation frequency)."""
    try:
        return _SPEED_FACTORS[speed_unit]
    except KeyError:
        raise ValueError(f"speed_unit={speed_unit!r} must be one of {', '.join(_SPEED_FACTORS)}") from None


def speed_axis_title(speed_unit: str) -> str:
    """``Speed [rpm]``, ``Speed [rad/s]`` or ``Rotation frequency [Hz]``."""
    speed_factor(speed_unit)
    return axis_title(_SPEED_LABELS[speed_unit], speed_unit)


def order_table(orders: Orders) -> list[tuple[str, float]]:
    """``(label, h)`` pairs from :class:`OrderLines`, a mapping label → h, or a sequence of h."""
    if isinstance(orders, OrderLines):
        pairs = [(str(lab), float(h)) for lab, h in zip(orders.labels, orders.orders, strict=True)]
    elif isinstance(orders, Mapping):
        pairs = [(str(k), float(v)) for k, v in orders.items()]
    else:
        pairs = [(f"{float(h):g}N", float(h)) for h in orders]
    for label, h in pairs:
        if not (math.isfinite(h) and h > 0):
            raise ValueError(f"order {label!r}: h={h!r} must be positive and finite")
    return pairs


def level_db(values: FloatArray, *, power: bool) -> FloatArray:
    """``10·log10`` (power) or ``20·log10`` of ``values``; zero and negative give NaN (a gap)."""
    with np.errstate(divide="ignore", invalid="ignore"):
        out = (10.0 if power else 20.0) * np.log10(values)
    out[~np.isfinite(out)] = np.nan
    return np.asarray(out, dtype=np.float64)


def channel_matrix(psd: FloatArray, channel: int | tuple[int, ...]) -> FloatArray:
    """The last two axes of ``psd[channel]`` (``channel`` indexes the leading channel axes)."""
    lead = psd.shape[:-2]
    index = (channel,) if isinstance(channel, int) else tuple(channel)
    if not lead:
        if index not in ((), (0,)):
            raise ValueError(f"channel={channel!r}: the waterfall has a single channel")
        return psd
    if len(index) != len(lead) or any(not 0 <= i < n for i, n in zip(index, lead, strict=True)):
        raise ValueError(f"channel={channel!r} is not an index into the channel axes {lead}")
    return np.asarray(psd[index], dtype=np.float64)


#: Smallest distance between two order labels, as a fraction of the plot's width and height.
LABEL_SPACING = 0.06
#: Where along its ray a label may sit (1 = the ray's top end), tried in this order.
_LABEL_POSITIONS = (1.0, 0.88, 0.76, 0.64, 0.52, 0.94, 0.82, 0.7, 0.58)


def label_positions(
    rays: Sequence[tuple[float, float, float, float]],
    *,
    x_span: float,
    y_span: float,
    spacing: float = LABEL_SPACING,
) -> list[float]:
    """Where along each ray ``(x0, y0, x1, y1)`` its label goes (a fraction ``t``, 1 = the top end).

    Greedy in the given order: each label takes the first position of :data:`_LABEL_POSITIONS` at least
    ``spacing`` (in fractions of ``x_span`` and ``y_span``) away from the labels already placed, else
    the position farthest from them — rays ending close together (2BSF beside BPFO at the top of the plot)
    get their labels staggered down along the line instead of printed over each other.
    """
    placed: list[tuple[float, float]] = []
    out: list[float] = []
    sx = x_span if x_span > 0 else 1.0
    sy = y_span if y_span > 0 else 1.0
    for x0, y0, x1, y1 in rays:
        best_t, best_d = 1.0, -1.0
        for t in _LABEL_POSITIONS:
            px, py = (x0 + t * (x1 - x0)) / sx, (y0 + t * (y1 - y0)) / sy
            d = min((math.hypot(px - qx, py - qy) for qx, qy in placed), default=math.inf)
            if d >= spacing:
                best_t, best_d = t, d
                break
            if d > best_d:
                best_t, best_d = t, d
        out.append(best_t)
        placed.append(((x0 + best_t * (x1 - x0)) / sx, (y0 + best_t * (y1 - y0)) / sy))
    return out


def add_order_lines(
    fig: go.Figure,
    orders: Orders,
    *,
    speed_min_rad_s: float,
    speed_max_rad_s: float,
    freq_max_hz: float,
    speed_unit: str,
    visible_orders: Collection[str] | None = None,
    colours: Sequence[str] = ORDER_LINE_COLOURS,
    orientation: Literal["freq-x", "speed-x"] = "freq-x",
) -> list[str]:
    """Add one trace per order ray f = h·Ω/(2π), clipped to ``f <= freq_max_hz``; returns the labels.

    ``orientation="freq-x"`` puts frequency on x (waterfall), ``"speed-x"`` speed on x (Campbell). Each
    ray carries its label at a point along it (:func:`label_positions`: staggered where rays end close
    together; the point lies on the ray, so the line is unchanged). On a waterfall each ray is drawn over
    a white outline trace (``meta.role = "order-outline"``, same label and visibility, no legend entry),
    so a colour that reads on the white legend also reads on a dark heatmap cell.
    """
    factor = speed_factor(speed_unit)
    labels: list[str] = []
    table = order_table(orders)
    rays: list[tuple[NDArray[np.float64], NDArray[np.float64]]] = []
    for _label, h in table:
        top = min(speed_max_rad_s, 2.0 * math.pi * freq_max_hz / h)
        speeds = np.array([speed_min_rad_s, top]) if top > speed_min_rad_s else np.empty(0)
        freqs = h * speeds / (2.0 * math.pi)
        shown = speeds * factor
        x, y = (freqs, shown) if orientation == "freq-x" else (shown, freqs)
        rays.append((x, y))
    drawn = [(float(x[0]), float(y[0]), float(x[-1]), float(y[-1])) for x, y in rays if x.size]
    x_span = max((max(r[0], r[2]) for r in drawn), default=1.0) - min(
        (min(r[0], r[2]) for r in drawn), default=0.0
    )
    y_span = max((max(r[1], r[3]) for r in drawn), default=1.0) - min(
        (min(r[1], r[3]) for r in drawn), default=0.0
    )
    if orientation == "freq-x":
        x_span = max(x_span, float(freq_max_hz))
    positions = iter(label_positions(drawn, x_span=x_span, y_span=y_span))
    for i, ((label, h), (x, y)) in enumerate(zip(table, rays, strict=True)):
        colour = colours[i % len(colours)]
        visible: bool | str = True if visible_orders is None or label in visible_orders else "legendonly"
        text: list[str] = []
        if x.size:
            t = next(positions)
            if t < 1.0:
                # a third point on the ray carries the label
                x = np.array([x[0], x[0] + t * (x[1] - x[0]), x[1]])
                y = np.array([y[0], y[0] + t * (y[1] - y[0]), y[1]])
                text = ["", label, ""]
            else:
                text = ["", label]
        dash = "dash" if i >= len(colours) else "solid"
        if orientation == "freq-x":
            fig.add_trace(
                go.Scatter(
                    x=x,
                    y=y,
                    mode="lines",
                    name=f"{label} outline",
                    legendgroup=f"order:{label}",
                    showlegend=False,
                    visible=visible,
                    hoverinfo="skip",
                    line={"color": ORDER_LINE_OUTLINE, "width": 4.0},
                    meta={"role": "order-outline", "label": label},
                )
            )
        fig.add_trace(
            go.Scatter(
                x=x,
                y=y,
                mode="lines+text",
                text=text,
                # a ray near the left edge of a waterfall gets its label on its right (not over the ticks)
                textposition=(
                    "top left"
                    if orientation != "freq-x"
                    else "middle right"
                    if x.size and float(x[-1]) < 0.12 * x_span
                    else "middle left"
                ),
                cliponaxis=False,
                textfont={"color": colour, "size": 11, "weight": 600, "shadow": ORDER_LABEL_SHADOW},
                name=label,
                legendgroup=f"order:{label}",
                visible=visible,
                line={"color": colour, "width": 1.8, "dash": dash},
                hovertemplate=f"{label} (h = {h:g})<extra></extra>",
                meta={"role": "order-line", "order": h, "label": label, "in_range": bool(x.size)},
            )
        )
        labels.append(label)
    return labels


MODE_LINE_COLOUR = "#d62728"


def add_mode_lines(
    fig: go.Figure,
    modes: Sequence[FittedMode],
    *,
    speed_min_rad_s: float,
    speed_max_rad_s: float,
    speed_unit: str,
    orientation: Literal["freq-x", "speed-x"] = "freq-x",
    n_points: int = 61,
) -> None:
    """Draw fitted structural modes (:mod:`dmhub.science.dynamics.wheel_modes`): a fixed mode as the
    line f = f_n, a whirl branch as ω_f,b(Ω)/2π (eq. V-9) over the speed range; ``meta.role`` =
    ``"fitted-mode"`` with the kind, f_n [Hz], ζ and their standard uncertainties."""
    factor = speed_factor(speed_unit)
    for i, mode in enumerate(modes):
        n = 2 if mode.kind == "fixed" else int(n_points)
        speeds = np.linspace(float(speed_min_rad_s), float(speed_max_rad_s), n)
        freqs = mode.natural_freq_hz(speeds)
        shown = speeds * factor
        x, y = (freqs, shown) if orientation == "freq-x" else (shown, freqs)
        label = "mode" if mode.kind == "fixed" else mode.kind.replace("_", " ")
        name = f"{label} {mode.freq_hz:.4g} Hz, ζ = {mode.damping_ratio:.3g}"
        fig.add_trace(
            go.Scatter(
                x=x,
                y=y,
                mode="lines",
                name=name,
                legendgroup=f"mode:{i}",
                line={"color": MODE_LINE_COLOUR, "width": 2.0, "dash": "dot"},
                hovertemplate=(
                    f"{label}: f_n = {mode.freq_hz:.4g} ± {mode.freq_standard_uncertainty_hz:.2g} Hz, "
                    f"ζ = {mode.damping_ratio:.3g} ± {mode.damping_standard_uncertainty:.2g}<extra></extra>"
                ),
                meta={
                    "role": "fitted-mode",
                    "kind": mode.kind,
                    "freq_hz": mode.freq_hz,
                    "freq_standard_uncertainty_hz": mode.freq_standard_uncertainty_hz,
                    "damping_ratio": mode.damping_ratio,
                    "damping_standard_uncertainty": mode.damping_standard_uncertainty,
                    "inertia_ratio": mode.inertia_ratio,
                },
            )
        )


def waterfall_figure_from_arrays(
    speed_rad_s: ArrayLike,
    freq_hz: ArrayLike,
    values: ArrayLike,
    *,
    quantity: WaterfallQuantity,
    unit: str,
    channel_name: str = "",
    colour_scale: ColourScale = "db",
    orders: Orders | None = None,
    visible_orders: Collection[str] | None = None,
    modes: Sequence[FittedMode] = (),
    speed_unit: SpeedDisplayUnit = "rpm",
    max_bins: int = 1024,
    freq_range_hz: tuple[float, float] | None = None,
    dynamic_range_db: float | None = None,
    colorscale: str = HEATMAP_COLOURSCALE,
    title: str | None = None,
    width: int | None = None,
    height: int | None = None,
    extra_meta: Mapping[str, Any] | None = None,
) -> go.Figure:
    """Waterfall heatmap from plain arrays.

    Parameters
    ----------
    speed_rad_s : array_like
        ``(n_speeds,)`` strictly increasing speeds Ω [rad/s].
    freq_hz : array_like
        ``(n_freq,)`` increasing frequencies [Hz].
    values : array_like
        ``(n_speeds, n_freq)`` PSD [unit²/Hz] or narrowband RMS [unit rms] (``quantity``).
    quantity : {"psd", "narrowband_rms"}
    unit : str
        Unit of the signal (``"N"``).
    channel_name : str
        Component shown (``"Fx"``), in the title and meta.
    colour_scale : {"db", "linear"}
        Colour as ``10·log10(PSD)`` / ``20·log10(rms)`` (default), or the linear value (4 significant
        digits).
    orders : OrderLines, mapping label → h, or sequence of h, optional
        Order rays to draw; ``visible_orders`` (labels) start visible, the rest ``"legendonly"``
        (default: all visible).
    speed_unit : {"rpm", "rad/s", "Hz"}
        Unit of the speed axis.
    max_bins : int
        Frequency columns at most (per-bucket maxima).
    freq_range_hz : (float, float), optional
        Frequency span to draw and decimate for (zoom).
    dynamic_range_db : float, optional
        With ``colour_scale="db"``: colour range ``[max - dynamic_range_db, max]``.
    colorscale : str
        Plotly colour scale name.

    Returns
    -------
    plotly.graph_objects.Figure
    """
    if quantity not in ("psd", "narrowband_rms"):
        raise ValueError(f"quantity={quantity!r} must be 'psd' or 'narrowband_rms'")
    if colour_scale not in ("db", "linear"):
        raise ValueError(f"colour_scale={colour_scale!r} must be 'db' or 'linear'")
    speed = np.asarray(speed_rad_s, dtype=np.float64).ravel()
    freq = np.asarray(freq_hz, dtype=np.float64).ravel()
    z = np.asarray(values, dtype=np.float64)
    if z.shape != (speed.size, freq.size):
        raise ValueError(
            f"values has shape {z.shape}, expected (n_speeds, n_freq) = {(speed.size, freq.size)}"
        )
    if speed.size == 0 or np.any(~np.isfinite(speed)) or np.any(np.diff(speed) <= 0):
        raise ValueError("speed_rad_s must be non-empty, finite and strictly increasing")
    factor = speed_factor(speed_unit)
    heat = decimate_heatmap(freq, z, max_bins=max_bins, axis=-1, value_range=freq_range_hz)
    value_unit = quantity_unit(quantity, unit)
    label = QUANTITY_LABELS[quantity]
    if colour_scale == "db":
        colour = round_decimals(level_db(heat.z, power=quantity == "psd"), 2)
        colour_unit = db_unit(value_unit)
        z_fmt = ".2f"
    else:
        colour = round_significant(heat.z, 4)
        colour_unit = value_unit
        z_fmt = ".4g"
    zmax = float(np.nanmax(colour)) if np.any(np.isfinite(colour)) else None
    zmin = None
    if dynamic_range_db is not None:
        if colour_scale != "db" or not (dynamic_range_db > 0):
            raise ValueError("dynamic_range_db needs colour_scale='db' and a positive value [dB]")
        zmin = None if zmax is None else zmax - float(dynamic_range_db)
    speed_shown = speed * factor
    speed_title = speed_axis_title(speed_unit)
    fig = go.Figure()
    fig.add_trace(
        go.Heatmap(
            x=heat.axis_values,
            y=speed_shown,
            z=colour,
            zmin=zmin,
            zmax=zmax if zmin is not None else None,
            colorscale=colorscale,
            colorbar={"title": {"text": axis_title(label, colour_unit), "side": "right"}},
            name=channel_name or label,
            showlegend=False,
            hovertemplate=(
                f"%{{x:.5g}} Hz<br>%{{y:.5g}} {speed_unit}<br>%{{z:{z_fmt}}} {colour_unit}<extra></extra>"
            ),
            meta={
                "role": "heatmap",
                "quantity": quantity,
                "colour_scale": colour_scale,
                "unit": colour_unit,
                "bins_per_column": heat.bins_per_column,
                "n_freq_input": heat.stop_index - heat.start_index,
                # frequency columns drawn and the bins they stand for
                "points": points_meta(heat.axis_values.size, heat.stop_index - heat.start_index),
            },
        )
    )
    f_hi = float(heat.upper[-1]) if heat.upper.size else float(freq[-1])
    f_lo = float(heat.lower[0]) if heat.lower.size else float(freq[0])
    order_labels: list[str] = []
    if orders is not None:
        order_labels = add_order_lines(
            fig,
            orders,
            speed_min_rad_s=float(speed[0]),
            speed_max_rad_s=float(speed[-1]),
            freq_max_hz=f_hi,
            speed_unit=speed_unit,
            visible_orders=visible_orders,
        )
    if modes:
        add_mode_lines(
            fig,
            modes,
            speed_min_rad_s=float(speed[0]),
            speed_max_rad_s=float(speed[-1]),
            speed_unit=speed_unit,
            orientation="freq-x",
        )
    fig.update_layout(
        xaxis={"type": "linear", "title": {"text": axis_title("Frequency", "Hz")}, "range": [f_lo, f_hi]},
        yaxis={"type": "linear", "title": {"text": speed_title}},
        legend={"orientation": "h", "x": 0.0, "y": -0.18, "yanchor": "top"},
    )
    meta: dict[str, Any] = {
        "quantity": quantity,
        "colour_scale": colour_scale,
        "channel": channel_name,
        "units": {"x": "Hz", "y": speed_unit, "z": colour_unit},
        "x_log": False,
        "y_log": False,
        "n_speeds": int(speed.size),
        "speeds": (speed_shown).tolist(),
        "max_bins": max_bins,
        "bins_per_column": heat.bins_per_column,
        "decimated": heat.decimated,
        "orders": order_labels,
        "fitted_modes": [
            {"kind": m.kind, "freq_hz": m.freq_hz, "damping_ratio": m.damping_ratio} for m in modes
        ],
        "freq_range_hz": list(freq_range_hz) if freq_range_hz is not None else None,
    }
    if extra_meta:
        meta.update(extra_meta)
    name = f"{channel_name} " if channel_name else ""
    return finish_layout(
        fig,
        kind="waterfall",
        title=title or f"{name}waterfall — {label}",
        meta=meta,
        width=width,
        height=height if height is not None else 560,
    )


def _quantity_matrix(waterfall: WaterfallResult, channel: int | tuple[int, ...], quantity: str) -> FloatArray:
    psd = channel_matrix(np.asarray(waterfall.psd, dtype=np.float64), channel)
    if quantity == "psd":
        return psd
    if quantity == "narrowband_rms":
        return np.sqrt(psd * waterfall.df_hz)
    raise ValueError(f"quantity={quantity!r} must be 'psd' or 'narrowband_rms'")


def waterfall_figure(
    waterfall: WaterfallResult,
    *,
    channel: int | tuple[int, ...] = 0,
    channel_name: str | None = None,
    quantity: WaterfallQuantity = "psd",
    colour_scale: ColourScale = "db",
    orders: Orders | None = None,
    visible_orders: Collection[str] | None = None,
    modes: Sequence[FittedMode] = (),
    speed_unit: SpeedDisplayUnit = "rpm",
    max_bins: int = 1024,
    freq_range_hz: tuple[float, float] | None = None,
    dynamic_range_db: float | None = None,
    colorscale: str = HEATMAP_COLOURSCALE,
    title: str | None = None,
    width: int | None = None,
    height: int | None = None,
    extra_meta: Mapping[str, Any] | None = None,
) -> go.Figure:
    """Waterfall figure of one channel of a :class:`WaterfallResult`.

    ``quantity="narrowband_rms"`` draws ``sqrt(PSD·Δf)`` (the result's ``narrowband_rms``). Other
    parameters as :func:`waterfall_figure_from_arrays`.
    """
    values = _quantity_matrix(waterfall, channel, quantity)
    meta: dict[str, Any] = {
        "method": waterfall.method,
        "speed_source": waterfall.speed_source,
        "df_hz": waterfall.df_hz,
        "window": waterfall.window,
    }
    if extra_meta:
        meta.update(extra_meta)
    return waterfall_figure_from_arrays(
        waterfall.speed_rad_s,
        waterfall.freq_hz,
        values,
        quantity=quantity,
        unit=waterfall.unit,
        channel_name=channel_name if channel_name is not None else "",
        colour_scale=colour_scale,
        orders=orders,
        visible_orders=visible_orders,
        modes=modes,
        speed_unit=speed_unit,
        max_bins=max_bins,
        freq_range_hz=freq_range_hz,
        dynamic_range_db=dynamic_range_db,
        colorscale=colorscale,
        title=title,
        width=width,
        height=height,
        extra_meta=meta,
    )


def nearest_speed_index(
    waterfall: WaterfallResult, speed: float, *, speed_unit: SpeedDisplayUnit = "rpm"
) -> int:
    """Row of the waterfall whose speed is closest to ``speed`` (given in ``speed_unit``)."""
    if not math.isfinite(speed):
        raise ValueError(f"speed={speed!r} must be finite")
    omega = float(speed) / speed_factor(speed_unit)
    return int(np.argmin(np.abs(waterfall.speed_rad_s - omega)))


def waterfall_speed_figure(
    waterfall: WaterfallResult,
    *,
    speed: float,
    speed_unit: SpeedDisplayUnit = "rpm",
    channel: int | tuple[int, ...] = 0,
    channel_name: str | None = None,
    quantity: WaterfallQuantity = "psd",
    orders: Orders | None = None,
    x_log: bool = True,
    y_log: bool = True,
    max_points: int = 2000,
    freq_range_hz: tuple[float, float] | None = None,
    title: str | None = None,
    width: int | None = None,
    height: int | None = None,
) -> go.Figure:
    """The spectrum of the waterfall row nearest ``speed``, with the order frequencies h·Ω/(2π) marked.

    Order markers are vertical traces with ``meta = {"role": "order-marker", "order": h, "label": …,
    "freq_hz": f}``.
    """
    row = nearest_speed_index(waterfall, speed, speed_unit=speed_unit)
    return waterfall_speed_figure_from_arrays(
        waterfall.speed_rad_s,
        waterfall.freq_hz,
        _quantity_matrix(waterfall, channel, quantity)[row],
        speed_index=row,
        quantity=quantity,
        unit=waterfall.unit,
        channel_name=channel_name or "spectrum",
        orders=orders,
        speed_unit=speed_unit,
        x_log=x_log,
        y_log=y_log,
        max_points=max_points,
        freq_range_hz=freq_range_hz,
        title=title,
        width=width,
        height=height,
    )


def waterfall_speed_figure_from_arrays(
    speed_rad_s: ArrayLike,
    freq_hz: ArrayLike,
    values: ArrayLike,
    *,
    speed_index: int,
    quantity: WaterfallQuantity,
    unit: str,
    channel_name: str = "spectrum",
    orders: Orders | None = None,
    speed_unit: SpeedDisplayUnit = "rpm",
    x_log: bool = True,
    y_log: bool = True,
    max_points: int = 2000,
    freq_range_hz: tuple[float, float] | None = None,
    title: str | None = None,
    width: int | None = None,
    height: int | None = None,
    extra_meta: Mapping[str, Any] | None = None,
) -> go.Figure:
    """The spectrum of row ``speed_index`` of a waterfall given as plain arrays (a stored result).

    Parameters
    ----------
    speed_rad_s : array_like
        ``(n_speeds,)`` the waterfall's speeds Ω [rad/s].
    freq_hz : array_like
        ``(n_freq,)`` its frequencies [Hz].
    values : array_like
        ``(n_freq,)`` the row: PSD [unit²/Hz] or narrowband RMS [unit rms] (``quantity``).
    speed_index : int
        Which row ``values`` is (its speed is in the title, ``Fx at 2000 rpm``, and in ``layout.meta``).
    orders : optional
        Order lines whose frequencies h·Ω/(2π) at that speed are marked.
    Other parameters as :func:`spectrum_figure_from_arrays` / :func:`waterfall_figure_from_arrays`.
    """
    speeds = np.asarray(speed_rad_s, dtype=np.float64).ravel()
    if not 0 <= speed_index < speeds.size:
        raise ValueError(f"speed_index={speed_index} must be in 0 … {speeds.size - 1}")
    freq = np.asarray(freq_hz, dtype=np.float64).ravel()
    row_values = np.asarray(values, dtype=np.float64).ravel()
    factor = speed_factor(speed_unit)
    omega = float(speeds[speed_index])
    shown = omega * factor
    meta: dict[str, Any] = {
        "speed": shown,
        "speed_unit": speed_unit,
        "speed_index": speed_index,
        "speed_rad_s": omega,
        "channel": channel_name,
    }
    if extra_meta:
        meta.update(extra_meta)
    fig = spectrum_figure_from_arrays(
        freq,
        row_values,
        quantity=quantity,
        unit=unit,
        channel_names=[channel_name],
        x_log=x_log,
        y_log=y_log,
        max_points=max_points,
        freq_range_hz=freq_range_hz,
        title=title or f"{channel_name} at {shown:.5g} {speed_unit}",
        width=width,
        height=height,
        extra_meta=meta,
    )
    if orders is not None:
        finite = np.isfinite(row_values)
        positive = row_values[finite & (row_values > 0)] if y_log else row_values[finite]
        if positive.size:
            y_span = [float(positive.min()), float(positive.max())]
            f_max = float(freq[-1]) if freq_range_hz is None else float(freq_range_hz[1])
            value_unit = quantity_unit(quantity, unit)
            for i, (label, h) in enumerate(order_table(orders)):
                f = h * omega / (2.0 * math.pi)
                if f > f_max or f <= 0:
                    continue
                colour = ORDER_LINE_COLOURS[i % len(ORDER_LINE_COLOURS)]
                fig.add_trace(
                    go.Scatter(
                        x=[f, f],
                        y=y_span,
                        mode="lines",
                        name=f"{label} ({f:.4g} Hz)",
                        legendgroup=f"order:{label}",
                        line={"color": colour, "dash": "dot", "width": 1},
                        hovertemplate=f"{label}: {f:.5g} Hz<extra></extra>",
                        meta={
                            "role": "order-marker",
                            "order": h,
                            "label": label,
                            "freq_hz": f,
                            "unit": value_unit,
                        },
                    )
                )
    fig.update_layout(meta={**fig.layout.meta, "kind": "waterfall-slice"})
    return fig


def order_cut_figure_from_arrays(
    speed_rad_s: ArrayLike,
    freq_hz: ArrayLike,
    psd: ArrayLike,
    *,
    order: float,
    label: str,
    unit: str,
    channel_name: str = "",
    speed_unit: SpeedDisplayUnit = "rpm",
    half_width_bins: int = 2,
    y_log: bool = True,
    title: str | None = None,
    width: int | None = None,
    height: int | None = None,
    extra_meta: Mapping[str, Any] | None = None,
) -> go.Figure:
    """The order cut of a waterfall: the RMS of order ``label`` (h = ``order``) against speed.

    ``psd`` is the channel's ``(n_speeds, n_freq)`` PSD [unit²/Hz]; the level at each speed is
    :func:`dmhub.science.order_cut.order_cut` (band RMS over the window's main lobe around h·Ω/(2π)), in
    ``unit rms``. The trace (``meta.role = "order-cut"``) has the order frequency [Hz] of each point in
    ``customdata``; speeds where the order lies above the frequency grid are gaps.
    """
    cut = order_cut(speed_rad_s, freq_hz, psd, order, half_width_bins=half_width_bins)
    factor = speed_factor(speed_unit)
    value_unit = quantity_unit("narrowband_rms", unit)
    shown = cut.speed_rad_s * factor
    fig = go.Figure()
    fig.add_trace(
        go.Scatter(
            x=shown,
            y=cut.rms,
            customdata=cut.freq_hz,
            mode="lines+markers",
            name=label,
            line={"color": ORDER_LINE_COLOURS[0], "width": 1.8},
            marker={"size": 5},
            hovertemplate=(
                f"%{{x:.5g}} {speed_unit} (%{{customdata:.5g}} Hz)<br>%{{y:.4g}} {value_unit}"
                f"<extra>{label}</extra>"
            ),
            meta={
                "role": "order-cut",
                "label": label,
                "order": cut.order,
                "unit": value_unit,
                "channel": channel_name,
                "half_width_bins": cut.half_width_bins,
            },
        )
    )
    fig.update_layout(
        xaxis={"type": "linear", "title": {"text": speed_axis_title(speed_unit)}},
        yaxis={
            "type": "log" if y_log else "linear",
            "title": {"text": axis_title(f"Order {label} RMS", value_unit)},
        },
    )
    meta: dict[str, Any] = {
        "quantity": "narrowband_rms",
        "channel": channel_name,
        "order": cut.order,
        "order_label": label,
        "units": {"x": speed_unit, "y": value_unit},
        "x_log": False,
        "y_log": y_log,
        "half_width_bins": cut.half_width_bins,
    }
    if extra_meta:
        meta.update(extra_meta)
    name = f"{channel_name} " if channel_name else ""
    return finish_layout(
        fig,
        kind="order-cut",
        title=title or f"{name}order {label} (h = {cut.order:.4g}) against speed",
        meta=meta,
        width=width,
        height=height,
        showlegend=False,
    )
