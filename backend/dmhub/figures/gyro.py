"""Validity map of Craig's linear gyro solution: E_s [%] over case-vibration amplitude φ₀ × frequency f,
with the 1 % contour (NAL TM-568 eq. 3.5, figs. 3-8; DOMAIN §8).

One panel per axis angle β, frequency [Hz] on x, φ₀ [deg] on y. E_s spans decades, so the colour is
``log10(E_s)`` on a shared colour axis whose ticks read in percent (0.01 %, 0.1 %, 1 %, 10 % …); the
contour at ``limit_percent`` (1 %, the memo's criterion) bounds the region where the linear model is
valid. Trace ``meta["role"]``: ``"heatmap"`` and ``"contour"`` (``meta["level_percent"]``).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import plotly.graph_objects as go  # type: ignore[import-untyped]
from numpy.typing import NDArray

from dmhub.figures.serialize import round_decimals
from dmhub.figures.style import HEATMAP_COLOURSCALE, axis_name, axis_title, finish_layout, rows_figure
from dmhub.science.dynamics.gyro import ValidityMap


def _percent_label(value: float) -> str:
    return f"{value:g} %"


def _log_ticks(log_values: NDArray[np.float64]) -> tuple[list[float], list[str]]:
    finite = log_values[np.isfinite(log_values)]
    if finite.size == 0:
        return [0.0], [_percent_label(1.0)]
    lo, hi = math.floor(float(finite.min())), math.ceil(float(finite.max()))
    if lo == hi:
        hi = lo + 1
    vals = [float(k) for k in range(lo, hi + 1)]
    return vals, [_percent_label(10.0**k) for k in range(lo, hi + 1)]


def validity_figure(
    vmap: ValidityMap,
    *,
    limit_percent: float = 1.0,
    axis_angle_indices: Sequence[int] | None = None,
    x_log: bool = False,
    colorscale: str = HEATMAP_COLOURSCALE,
    title: str | None = None,
    width: int | None = None,
    height: int | None = None,
    extra_meta: Mapping[str, Any] | None = None,
) -> go.Figure:
    """E_s heatmap per β with the ``limit_percent`` contour.

    Parameters
    ----------
    vmap : ValidityMap
        From :func:`dmhub.science.dynamics.gyro.validity_map` (``error_percent`` is β × φ₀ × f).
    limit_percent : float
        Contour level [%] (the memo judges Craig's solution valid below 1 %).
    axis_angle_indices : sequence of int, optional
        Which β of the map to draw (default all).
    x_log : bool
        Log frequency axis.
    """
    if not (math.isfinite(limit_percent) and limit_percent > 0):
        raise ValueError(f"limit_percent={limit_percent!r} must be positive [%]")
    errors = np.asarray(vmap.error_percent, dtype=np.float64)
    betas = np.asarray(vmap.axis_angle_rad, dtype=np.float64)
    phi_deg = np.degrees(np.asarray(vmap.amplitude_rad, dtype=np.float64))
    freq = np.asarray(vmap.frequency_hz, dtype=np.float64)
    if errors.shape != (betas.size, phi_deg.size, freq.size):
        raise ValueError(
            f"error_percent has shape {errors.shape}, expected {(betas.size, phi_deg.size, freq.size)}"
        )
    indices = list(range(betas.size)) if axis_angle_indices is None else [int(i) for i in axis_angle_indices]
    if not indices or any(not 0 <= i < betas.size for i in indices):
        raise ValueError(f"axis_angle_indices={axis_angle_indices!r} must index the {betas.size} axis angles")
    with np.errstate(divide="ignore", invalid="ignore"):
        log_err = np.log10(errors)
    log_err[~np.isfinite(log_err)] = np.nan
    tick_vals, tick_text = _log_ticks(log_err[indices])
    level = math.log10(limit_percent)
    titles = [f"β = {math.degrees(betas[i]):g}°" for i in indices]
    n_cols = len(indices)
    fig = rows_figure(1, n_cols=n_cols, shared_xaxes=False, shared_yaxes=True, subplot_titles=titles)
    summary: list[dict[str, Any]] = []
    for c, bi in enumerate(indices, start=1):
        z = round_decimals(log_err[bi], 4)
        kwargs = {"row": 1, "col": c} if n_cols > 1 else {}
        fig.add_trace(
            go.Heatmap(
                x=freq,
                y=phi_deg,
                z=z,
                coloraxis="coloraxis",
                customdata=errors[bi],
                name=titles[c - 1],
                hovertemplate="f %{x:.4g} Hz<br>φ₀ %{y:.4g}°<br>E_s %{customdata:.4g} %<extra></extra>",
                meta={"role": "heatmap", "beta_deg": math.degrees(betas[bi]), "unit": "%"},
            ),
            **kwargs,
        )
        if phi_deg.size >= 2 and freq.size >= 2:
            fig.add_trace(
                go.Contour(
                    x=freq,
                    y=phi_deg,
                    z=z,
                    contours={
                        "start": level,
                        "end": level,
                        "size": 1.0,
                        "coloring": "lines",
                        "showlabels": False,
                    },
                    line={"color": "white", "width": 2.5},
                    colorscale=[
                        [0.0, "#ffffff"],
                        [1.0, "#ffffff"],
                    ],  # with coloring="lines" the scale colours it
                    showscale=False,
                    name=f"E_s = {_percent_label(limit_percent)}",
                    legendgroup="contour",
                    showlegend=c == 1,
                    hoverinfo="skip",
                    meta={
                        "role": "contour",
                        "level_percent": limit_percent,
                        "beta_deg": math.degrees(betas[bi]),
                    },
                ),
                **kwargs,
            )
        valid = errors[bi] < limit_percent
        summary.append(
            {
                "beta_deg": math.degrees(betas[bi]),
                "valid_fraction": float(np.mean(valid)),
                "max_error_percent": float(np.nanmax(errors[bi])),
            }
        )
        fig.update_layout(
            {
                axis_name("x", c): {
                    "type": "log" if x_log else "linear",
                    "title": {"text": axis_title("Frequency", "Hz")},
                },
                axis_name("y", c): {"title": {"text": axis_title("Amplitude φ₀", "deg") if c == 1 else ""}},
            }
        )
    fig.update_layout(
        coloraxis={
            "colorscale": colorscale,
            "colorbar": {
                "title": {"text": axis_title("E_s", "%")},
                "tickvals": tick_vals,
                "ticktext": tick_text,
            },
        },
        # grey behind the legend so the white contour's sample line shows
        legend={"orientation": "h", "x": 0.0, "y": -0.2, "yanchor": "top", "bgcolor": "#bdbdbd"},
    )
    meta: dict[str, Any] = {
        "units": {"x": "Hz", "y": "deg", "z": "%"},
        "colour": "log10(E_s / 1 %)",
        "limit_percent": limit_percent,
        "x_log": x_log,
        "y_log": False,
        "panels": summary,
        "reference": vmap.reference,
        "start": vmap.start,
        "duration_s": vmap.duration_s,
    }
    if extra_meta:
        meta.update(extra_meta)
    return finish_layout(
        fig,
        kind="gyro-validity",
        title=title or f"Craig solution error E_s (valid below {_percent_label(limit_percent)})",
        meta=meta,
        width=width if width is not None else max(520, 420 * n_cols),
        height=height if height is not None else 480,
    )
