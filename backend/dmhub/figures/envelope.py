"""Requirement envelope figure: the envelope lines of a requirement set against frequency (DOMAIN §7), as
the requirements editor draws them while they are edited and as a report shows a requirement set.

One row per displayed unit (forces ``N rms`` above torques ``N m rms``, a PSD requirement in its own row),
one trace per (line, axis): the colour is the axis's, the dash the line's (the first line solid, then
dotted, dashed … — the wheel's manufacturing target and the target after the environmental tests of
fig. 10.1.3.1-2). Log-log by default: a power law ``c·f^p`` is straight there.

Each trace is the envelope as :meth:`~dmhub.science.envelope.AxisEnvelope.evaluate` defines it — sampled
log-spaced over the band plus just inside and outside every segment end, so the drawn curve is exact at
the ends on any axis scale, a step at a discontinuous join is drawn (nearly) vertical and a gap is a break
(NaN → ``null``, not connected). Segment end points are marked (``meta["role"] = "envelope-vertex"``).

Trace ``meta``: ``{"role": "envelope", "line", "axis", "unit", "quantity", "band_hz", "continuous"}``.
``layout.meta["axes"]`` lists per (line, axis) the unit, band and continuity; ``layout.meta["rows"]`` the
unit of each row.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import plotly.graph_objects as go  # type: ignore[import-untyped]

from dmhub.figures.style import (
    DashName,
    axis_name,
    axis_title,
    channel_colour,
    finish_layout,
    rows_figure,
)
from dmhub.science.envelope import AxisEnvelope, EnvelopeLine

LINE_DASHES: tuple[DashName, ...] = ("solid", "dot", "dash", "longdash", "dashdot", "longdashdot")
#: Relative offset of the samples placed just inside / outside each segment end.
_EDGE_OFFSET = 1e-9


def _pretty(unit: str) -> str:
    """``(N m)^2/Hz`` → ``(N m)²/Hz`` (the quantity's display unit, as the other figures write it)."""
    return unit.replace("^2", "²")


def envelope_curve(envelope: AxisEnvelope, *, n_points: int = 256) -> tuple[np.ndarray, np.ndarray]:
    """Frequencies and limits drawing ``envelope`` exactly: ``n_points`` log-spaced over the band (linear
    when it starts at 0 Hz) plus every segment end and its neighbours ``f·(1 ± 1e-9)``; NaN where the
    envelope is undefined (gaps)."""
    lo, hi = envelope.f_min_hz, envelope.f_max_hz
    base = np.geomspace(lo, hi, n_points) if lo > 0.0 else np.linspace(lo, hi, n_points)
    ends = np.array([f for s in envelope.segments for f in (s.f_min_hz, s.f_max_hz)], dtype=np.float64)
    near = np.concatenate([ends, ends * (1.0 - _EDGE_OFFSET), ends * (1.0 + _EDGE_OFFSET)])
    freq = np.unique(np.concatenate([base, near[(near >= lo) & (near <= hi)]]))
    return freq, envelope.evaluate(freq)


def _vertices(envelope: AxisEnvelope) -> tuple[np.ndarray, np.ndarray]:
    """Segment end points with the limit each segment has there (open ends included: they are drawn)."""
    fs, vs = [], []
    for s in envelope.segments:
        for f in (s.f_min_hz, s.f_max_hz):
            fs.append(f)
            vs.append(float(s.limit(np.array([f]))[0]))
    return np.asarray(fs, dtype=np.float64), np.asarray(vs, dtype=np.float64)


def requirement_figure(
    lines: Sequence[EnvelopeLine],
    *,
    x_log: bool = True,
    y_log: bool = True,
    n_points: int = 256,
    title: str | None = None,
    width: int | None = None,
    height: int | None = None,
    extra_meta: Mapping[str, Any] | None = None,
) -> go.Figure:
    """The envelope lines, one row per displayed unit.

    Parameters
    ----------
    lines : sequence of EnvelopeLine
        The requirement's lines (at least one).
    x_log, y_log : bool
        Axis types (default log-log; frequencies ≤ 0 are then not drawn by plotly).
    n_points : int
        Log-spaced samples per axis envelope (plus the segment ends).
    """
    items = list(lines)
    if not items:
        raise ValueError("lines must hold at least one EnvelopeLine")
    if n_points < 2:
        raise ValueError(f"n_points={n_points} must be at least 2")
    rows: list[str] = []
    for line in items:
        for env in line.axes:
            if env.quantity.display_unit not in rows:
                rows.append(env.quantity.display_unit)
    axis_order: list[str] = []
    for line in items:
        for env in line.axes:
            if env.axis not in axis_order:
                axis_order.append(env.axis)
    n_rows = len(rows)
    fig = rows_figure(n_rows)
    row_quantity: dict[str, str] = {}
    summaries: list[dict[str, Any]] = []
    for li, line in enumerate(items):
        dash = LINE_DASHES[li % len(LINE_DASHES)]
        for env in line.axes:
            unit = env.quantity.display_unit
            r = rows.index(unit) + 1
            row_quantity.setdefault(unit, env.quantity.label)
            freq, limit = envelope_curve(env, n_points=n_points)
            colour = channel_colour(axis_order.index(env.axis))
            where = {"row": r, "col": 1} if n_rows > 1 else {}
            trace_meta = {
                "line": line.name,
                "axis": env.axis,
                "unit": unit,
                "quantity": env.quantity.to_dict(),
                "band_hz": [env.f_min_hz, env.f_max_hz],
                "continuous": env.is_continuous(),
            }
            name = f"{env.axis} {line.name}" if len(items) > 1 else env.axis
            fig.add_trace(
                go.Scatter(
                    x=freq,
                    y=limit,
                    mode="lines",
                    name=name,
                    legendgroup=f"{line.name}:{env.axis}",
                    line={"color": colour, "dash": dash, "width": 2.2},
                    connectgaps=False,
                    hovertemplate=f"%{{x:.5g}} Hz<br>%{{y:.4g}} {_pretty(unit)}<extra>{env.axis} {line.name}</extra>",
                    meta={"role": "envelope", **trace_meta},
                ),
                **where,
            )
            vf, vl = _vertices(env)
            fig.add_trace(
                go.Scatter(
                    x=vf,
                    y=vl,
                    mode="markers",
                    name=f"{name} segment ends",
                    legendgroup=f"{line.name}:{env.axis}",
                    showlegend=False,
                    marker={"color": colour, "size": 6, "symbol": "circle"},
                    hovertemplate=f"segment end %{{x:.5g}} Hz<br>%{{y:.4g}} {_pretty(unit)}<extra>{env.axis}</extra>",
                    meta={"role": "envelope-vertex", "line": line.name, "axis": env.axis, "unit": unit},
                ),
                **where,
            )
            summaries.append(
                {
                    "line": line.name,
                    "axis": env.axis,
                    "unit": unit,
                    "band_hz": [env.f_min_hz, env.f_max_hz],
                    "continuous": env.is_continuous(),
                    "description": env.describe(),
                }
            )
    for r, unit in enumerate(rows, start=1):
        fig.layout[axis_name("y", r)].update(
            type="log" if y_log else "linear", title={"text": axis_title(row_quantity[unit], _pretty(unit))}
        )
        fig.layout[axis_name("x", r)].update(
            type="log" if x_log else "linear",
            title={"text": axis_title("Frequency", "Hz") if r == n_rows else ""},
        )
    meta: dict[str, Any] = {
        "units": {"x": "Hz", "y": rows if n_rows > 1 else rows[0]},
        "x_log": x_log,
        "y_log": y_log,
        "rows": rows,
        "lines": [line.name for line in items],
        "axes": summaries,
    }
    if extra_meta:
        meta.update(extra_meta)
    return finish_layout(
        fig,
        kind="requirement",
        title=title or "Requirement envelopes",
        meta=meta,
        width=width,
        height=height,
        n_rows=n_rows,
    )
