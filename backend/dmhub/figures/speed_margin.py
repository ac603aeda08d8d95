"""Margin against speed: a speed-dependent model judged at every speed of its range (DOMAIN §6, §7;
:mod:`dmhub.science.speed_compliance`).

Speed [rpm] on x, margin [dB] on y (both linear); the zero-margin line is the requirement. Traces and their
``meta["role"]``: ``"margin"`` (the minimum over the axes at each speed, coloured by the sign of the margin
at the worst case), ``"axis-margin"`` (one per axis, dotted, hidden when there is one axis),
``"crossing"`` (markers at the grid's line / breakpoint and line / mode crossings), ``"worst-case"`` (one
marker at the worst speed, with its margin, frequency and axis in the hover text and an annotation). The
region below 0 dB is shaded red (shape named ``"failing"``).
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import plotly.graph_objects as go  # type: ignore[import-untyped]
from numpy.typing import ArrayLike, NDArray

from dmhub.figures.style import VERDICT_COLOURS, axis_title, channel_colour, finish_layout

FloatArray = NDArray[np.float64]


@dataclass(frozen=True)
class WorstSpeed:
    """The worst case over speed: speed [rpm], margin [dB], frequency [Hz] and axis."""

    speed_rpm: float
    margin_db: float
    freq_hz: float
    axis: str


def _finite_or_none(values: FloatArray) -> list[float | None]:
    return [float(v) if math.isfinite(v) else None for v in values]


def margin_vs_speed_figure(
    speed_rpm: ArrayLike,
    margin_db: ArrayLike,
    *,
    worst: WorstSpeed | None,
    axis_margins: Mapping[str, ArrayLike] | None = None,
    point_kinds: Sequence[str] | None = None,
    title: str | None = None,
    width: int | None = None,
    height: int | None = None,
    extra_meta: Mapping[str, Any] | None = None,
) -> go.Figure:
    """Margin [dB] against speed [rpm] with the worst case marked.

    Parameters
    ----------
    speed_rpm, margin_db : array_like
        ``(n,)`` the speed grid [rpm] and the margin at each speed [dB] (NaN: nothing judged there; a gap).
    worst : WorstSpeed or None
        The worst case (``None`` when nothing was judged).
    axis_margins : mapping axis → ``(n,)`` margins, optional
        Per-axis margins, drawn dotted when there are several axes.
    point_kinds : sequence of str, optional
        Why each speed is in the grid (``"breakpoint"``, ``"mode"`` … :data:`~dmhub.science.
        speed_compliance.SPEED_POINT_KINDS`); the crossings get markers.
    """
    speed = np.asarray(speed_rpm, dtype=np.float64).ravel()
    margin = np.asarray(margin_db, dtype=np.float64).ravel()
    if speed.size == 0 or speed.shape != margin.shape:
        raise ValueError(
            f"speed_rpm {speed.shape} and margin_db {margin.shape} must be the same non-empty shape"
        )
    fig = go.Figure()
    verdict = "not_assessable" if worst is None else ("fail" if worst.margin_db < 0 else "pass")
    axes = dict(axis_margins or {})
    if len(axes) > 1:
        for i, (name, values) in enumerate(axes.items()):
            fig.add_trace(
                go.Scatter(
                    x=speed,
                    y=_finite_or_none(np.asarray(values, dtype=np.float64).ravel()),
                    mode="lines",
                    name=name,
                    line={"color": channel_colour(i), "width": 1.2, "dash": "dot"},
                    hovertemplate=f"%{{x:.5g}} rpm<br>%{{y:.2f}} dB<extra>{name}</extra>",
                    meta={"role": "axis-margin", "axis": name},
                )
            )
    fig.add_trace(
        go.Scatter(
            x=speed,
            y=_finite_or_none(margin),
            mode="lines",
            name="margin (worst axis)" if len(axes) > 1 else "margin",
            line={"color": VERDICT_COLOURS[verdict], "width": 2.4},
            connectgaps=False,
            hovertemplate="%{x:.5g} rpm<br>%{y:.2f} dB<extra>margin</extra>",
            meta={"role": "margin", "verdict": verdict},
        )
    )
    kinds = list(point_kinds or [])
    if kinds:
        if len(kinds) != speed.size:
            raise ValueError(f"point_kinds has {len(kinds)} entries but there are {speed.size} speeds")
        idx = [i for i, k in enumerate(kinds) if k in ("breakpoint", "mode")]
        fig.add_trace(
            go.Scatter(
                x=speed[idx],
                y=_finite_or_none(margin[idx]),
                mode="markers",
                name="line crossings",
                marker={"symbol": "diamond-open", "size": 8, "color": "#555555"},
                customdata=[kinds[i] for i in idx],
                hovertemplate="%{customdata} crossing<br>%{x:.5g} rpm<br>%{y:.2f} dB<extra></extra>",
                meta={"role": "crossing", "count": len(idx)},
            )
        )
    annotations: list[dict[str, Any]] = []
    if worst is not None:
        text = f"worst {worst.margin_db:.2f} dB at {worst.speed_rpm:.5g} rpm, {worst.freq_hz:.4g} Hz ({worst.axis})"
        fig.add_trace(
            go.Scatter(
                x=[worst.speed_rpm],
                y=[worst.margin_db],
                mode="markers",
                name="worst case",
                marker={
                    "symbol": "x",
                    "size": 13,
                    "color": VERDICT_COLOURS["fail" if worst.margin_db < 0 else "pass"],
                },
                hovertemplate=f"{text}<extra></extra>",
                meta={"role": "worst-case", **worst.__dict__},
            )
        )
        annotations.append(
            {
                "x": worst.speed_rpm,
                "y": worst.margin_db,
                "text": text,
                "showarrow": True,
                "arrowhead": 2,
                "ax": 0,
                "ay": -36,
            }
        )
    finite = margin[np.isfinite(margin)]
    lo = min(-3.0, float(finite.min()) - 3.0) if finite.size else -10.0
    hi = max(3.0, float(finite.max()) + 3.0) if finite.size else 10.0
    fig.update_layout(
        xaxis={
            "type": "linear",
            "title": {"text": axis_title("Speed", "rpm")},
            "range": [speed[0], speed[-1]],
        },
        yaxis={
            "type": "linear",
            "title": {"text": axis_title("Margin", "dB")},
            "range": [lo, hi],
            "zeroline": True,
        },
        shapes=[
            {
                "type": "rect",
                "name": "failing",
                "xref": "paper",
                "x0": 0,
                "x1": 1,
                "yref": "y",
                "y0": lo,
                "y1": 0.0,
                "fillcolor": "rgba(214, 39, 40, 0.08)",
                "line": {"width": 0},
                "layer": "below",
            }
        ],
        annotations=annotations,
    )
    meta: dict[str, Any] = {
        "units": {"x": "rpm", "y": "dB"},
        "x_log": False,
        "y_log": False,
        "verdict": verdict,
        "worst": None if worst is None else dict(worst.__dict__),
    }
    if extra_meta:
        meta.update(extra_meta)
    return finish_layout(
        fig,
        kind="margin-vs-speed",
        title=title or "Margin against speed",
        meta=meta,
        width=width,
        height=height,
    )


__all__ = ["WorstSpeed", "margin_vs_speed_figure"]
