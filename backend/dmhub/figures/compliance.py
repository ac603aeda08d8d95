"""Compliance figure: measured spectrum against the requirement per axis, exceeding ranges in red,
not-assessable bins grey, a PASS / FAIL badge per axis and the worst-margin point (DOMAIN §7).

The input is deliberately simple — one :class:`ComplianceAxis` per component, everything bin by bin on
one frequency grid, in the compared quantity (narrowband RMS, line amplitude, PSD …) — so whatever the
compliance computation returns can be adapted to it in a few lines:

* ``measured`` and ``limit`` in the same unit (``limit`` NaN where no requirement applies; those bins
  are drawn but not judged);
* ``verdict`` per bin: ``"pass"``, ``"fail"`` or ``"not_assessable"`` (below the background);
* margins ``20·log10(limit / measured)`` dB (``10·log10`` with ``power_quantity`` for a PSD).

The axis verdict is ``"fail"`` if any judged bin fails, else ``"pass"`` if any passes, else
``"not_assessable"`` — unless given. The requirement line is coloured by the axis verdict (pass green,
fail red, not assessable grey), the exceedance trace red, the not-assessable trace grey.

Trace ``meta["role"]``: ``"measured"``, ``"background"``, ``"envelope"`` (``meta["verdict"]`` on the
judged requirement), ``"exceedance"``, ``"not-assessable"``, ``"worst-margin"``. Shapes named
``"exceeding"`` / ``"not assessable"`` shade the ranges; one annotation per axis is the badge.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import plotly.graph_objects as go  # type: ignore[import-untyped]
from numpy.typing import ArrayLike, NDArray

from dmhub.figures.decimate import FrequencyScale, KeepMode, decimate_spectrum
from dmhub.figures.spectrum import EnvelopeLine, add_envelope, add_mask_shapes
from dmhub.figures.style import (
    BACKGROUND_COLOUR,
    VERDICT_COLOURS,
    VERDICT_FILLS,
    VERDICT_TEXT,
    VERDICTS,
    axis_name,
    axis_ref,
    axis_title,
    channel_colour,
    finish_layout,
    rows_figure,
)
from dmhub.science.compliance import worst_index

FloatArray = NDArray[np.float64]


def overall_verdict(verdicts: ArrayLike) -> str:
    """``"fail"`` if any bin fails, else ``"pass"`` if any passes, else ``"not_assessable"``."""
    v = np.asarray(verdicts, dtype=str)
    if np.any(v == "fail"):
        return "fail"
    if np.any(v == "pass"):
        return "pass"
    return "not_assessable"


@dataclass(frozen=True)
class ComplianceAxis:
    """One component judged against its requirement, bin by bin.

    Attributes
    ----------
    name : str
        Component (``"Fx"`` … ``"Mz"``).
    freq_hz : NDArray[np.float64]
        ``(n,)`` increasing frequencies [Hz].
    measured : NDArray[np.float64]
        ``(n,)`` measured value in ``unit``.
    limit : NDArray[np.float64]
        ``(n,)`` requirement at each bin in ``unit``; NaN where no requirement applies (not judged).
    verdict : NDArray[np.str_]
        ``(n,)`` ``"pass"``, ``"fail"`` or ``"not_assessable"`` per bin (ignored where ``limit`` is NaN).
    quantity : str
        Axis label of the compared quantity (``"Narrowband RMS"``, ``"Line amplitude"``, ``"PSD"``).
    unit : str
        Unit of ``measured`` and ``limit`` as displayed (``"N rms"``, ``"N m 0-p"``, ``"N²/Hz"``).
    power_quantity : bool
        True for a power quantity (PSD): margins are ``10·log10`` instead of ``20·log10``.
    limit_label : str
        Legend name of the judged requirement line.
    other_limits : tuple[EnvelopeLine, ...]
        Further lines drawn but not judged (e.g. the manufacturing target, dotted).
    background : NDArray[np.float64] | None
        Background in the same quantity, drawn dashed grey.
    axis_verdict : str | None
        Overall verdict if the compliance computation decided it; derived from the bins otherwise.
    """

    name: str
    freq_hz: FloatArray
    measured: FloatArray
    limit: FloatArray
    verdict: NDArray[np.str_]
    quantity: str = "Narrowband RMS"
    unit: str = "N rms"
    power_quantity: bool = False
    limit_label: str = "requirement"
    other_limits: tuple[EnvelopeLine, ...] = ()
    background: FloatArray | None = None
    axis_verdict: str | None = None

    def __post_init__(self) -> None:
        freq = np.asarray(self.freq_hz, dtype=np.float64).ravel()
        n = freq.size
        if n == 0 or not np.all(np.isfinite(freq)) or np.any(np.diff(freq) <= 0):
            raise ValueError(f"axis {self.name!r}: freq_hz must be non-empty, finite and strictly increasing")

        def same(name: str, values: ArrayLike) -> FloatArray:
            arr = np.asarray(values, dtype=np.float64).ravel()
            if arr.size != n:
                raise ValueError(f"axis {self.name!r}: {name} has {arr.size} bins, freq_hz has {n}")
            return arr

        verdict = np.asarray(self.verdict, dtype=str).ravel()
        if verdict.size != n:
            raise ValueError(f"axis {self.name!r}: verdict has {verdict.size} bins, freq_hz has {n}")
        unknown = sorted(set(np.unique(verdict).tolist()) - set(VERDICTS))
        if unknown:
            raise ValueError(f"axis {self.name!r}: verdicts {unknown} are not one of {', '.join(VERDICTS)}")
        if self.axis_verdict is not None and self.axis_verdict not in VERDICTS:
            raise ValueError(
                f"axis {self.name!r}: axis_verdict={self.axis_verdict!r} is not one of {VERDICTS}"
            )
        object.__setattr__(self, "freq_hz", freq)
        object.__setattr__(self, "measured", same("measured", self.measured))
        object.__setattr__(self, "limit", same("limit", self.limit))
        object.__setattr__(self, "verdict", verdict)
        object.__setattr__(self, "other_limits", tuple(self.other_limits))
        if self.background is not None:
            object.__setattr__(self, "background", same("background", self.background))

    @property
    def judged(self) -> NDArray[np.bool_]:
        """Bins where a requirement applies (finite limit)."""
        return np.asarray(np.isfinite(self.limit))

    @property
    def verdict_overall(self) -> str:
        if self.axis_verdict is not None:
            return self.axis_verdict
        return overall_verdict(self.verdict[self.judged])

    @property
    def margin_db(self) -> FloatArray:
        """``20·log10(limit/measured)`` [dB] per bin (10·log10 for a power quantity); NaN if undefined."""
        factor = 10.0 if self.power_quantity else 20.0
        with np.errstate(divide="ignore", invalid="ignore"):
            margin = factor * np.log10(self.limit / self.measured)
        ok = self.judged & (self.limit > 0) & (self.measured > 0)
        return np.where(ok, margin, np.nan)

    def worst(self) -> tuple[int, float] | None:
        """Bin and margin [dB] of the smallest margin over judged, assessable bins (None if none)."""
        margin = self.margin_db
        index = worst_index(margin, np.isfinite(margin) & (self.verdict != "not_assessable"))
        return None if index is None else (index, float(margin[index]))

    def counts(self) -> dict[str, int]:
        judged = self.verdict[self.judged]
        return {v: int(np.count_nonzero(judged == v)) for v in VERDICTS}


def _overlay(
    freq: FloatArray,
    values: FloatArray,
    mask: NDArray[np.bool_],
    *,
    max_points: int,
    scale: FrequencyScale,
    freq_range_hz: tuple[float, float] | None,
) -> tuple[FloatArray, FloatArray]:
    """The flagged bins of ``values``, one NaN between runs — every bin exactly when they fit in
    ``max_points``, else the per-bucket maxima of the masked curve (gaps kept)."""
    sel = mask.copy()
    if freq_range_hz is not None:
        sel &= (freq >= freq_range_hz[0]) & (freq <= freq_range_hz[1])
    if scale == "log":
        sel &= freq > 0
    index = np.flatnonzero(sel)
    breaks = np.flatnonzero(np.diff(index) > 1)
    if index.size + breaks.size <= max_points:
        x = np.insert(freq[index], breaks + 1, np.nan)
        y = np.insert(values[index], breaks + 1, np.nan)
        # the gap's x is only a separator: give it the next run's start so x stays sorted
        gaps = np.isnan(x)
        x[gaps] = freq[index[breaks + 1]]
        return x, y
    d = decimate_spectrum(
        freq, np.where(sel, values, np.nan), max_points=max_points, scale=scale, freq_range_hz=freq_range_hz
    )
    return d.freq_hz, d.value


def _badge_text(axis: ComplianceAxis, worst: tuple[int, float] | None) -> str:
    verdict = axis.verdict_overall
    text = f"<b>{axis.name}: {VERDICT_TEXT[verdict]}</b>"
    if worst is not None:
        index, margin = worst
        text += f"  worst margin {margin:+.1f} dB at {axis.freq_hz[index]:.4g} Hz"
    n_na = axis.counts()["not_assessable"]
    if n_na:
        text += f"  ({n_na} bins not assessable)"
    return text


def compliance_figure(
    axes: ComplianceAxis | Sequence[ComplianceAxis],
    *,
    x_log: bool = True,
    y_log: bool = True,
    max_points: int = 2000,
    freq_range_hz: tuple[float, float] | None = None,
    title: str | None = None,
    width: int | None = None,
    height: int | None = None,
    extra_meta: Mapping[str, Any] | None = None,
) -> go.Figure:
    """One row per axis: measured vs requirement with verdict colours, badge and worst margin.

    Parameters
    ----------
    axes : ComplianceAxis or sequence of them
    x_log, y_log : bool
        Axis types (default log-log).
    max_points : int
        Points per trace after decimation: the measured curve keeps per-bucket maxima, the requirement
        its minima and maxima; the exceedance and not-assessable overlays hold every flagged bin exactly
        while they fit in ``max_points`` (else per-bucket maxima — no exceeding bucket disappears).
    freq_range_hz : (float, float), optional
        Frequency span to draw (zoom).

    Returns
    -------
    plotly.graph_objects.Figure
        ``layout.meta["axes"]`` lists per axis: ``name``, ``verdict``, ``worst_margin_db``,
        ``worst_freq_hz``, ``counts`` and ``unit``; ``layout.meta["verdict"]`` is the overall verdict.
    """
    items = [axes] if isinstance(axes, ComplianceAxis) else list(axes)
    if not items:
        raise ValueError("axes must hold at least one ComplianceAxis")
    names = [a.name for a in items]
    if len(set(names)) != len(names):
        raise ValueError(f"axis names must be unique, got {names}")
    n_rows = len(items)
    scale: FrequencyScale = "log" if x_log else "linear"
    fig = rows_figure(n_rows, subplot_titles=None)
    summaries: list[dict[str, Any]] = []
    legend_seen: set[str] = set()

    def legend_once(key: str) -> bool:
        first = key not in legend_seen
        legend_seen.add(key)
        return first

    for i, axis in enumerate(items):
        r = i + 1
        row = r if n_rows > 1 else None
        col = 1 if row else None
        verdict = axis.verdict_overall
        worst = axis.worst()
        judged = axis.judged
        fail = judged & (axis.verdict == "fail")
        na = judged & (axis.verdict == "not_assessable")
        in_range = np.ones(axis.freq_hz.size, dtype=bool)
        if freq_range_hz is not None:
            in_range = (axis.freq_hz >= freq_range_hz[0]) & (axis.freq_hz <= freq_range_hz[1])

        def decim(
            values: FloatArray, keep: KeepMode = "max", freq: FloatArray = axis.freq_hz
        ) -> tuple[FloatArray, FloatArray]:
            d = decimate_spectrum(
                freq, values, max_points=max_points, scale=scale, keep=keep, freq_range_hz=freq_range_hz
            )
            return d.freq_hz, d.value

        def hover(what: str, unit: str = axis.unit, name: str = axis.name) -> str:
            return f"%{{x:.5g}} Hz<br>%{{y:.4g}} {unit}<extra>{name} {what}</extra>"

        add_mask_shapes(
            fig,
            axis.freq_hz,
            fail & in_range,
            row_index=r,
            fill=VERDICT_FILLS["fail"],
            name="exceeding",
            legendgroup="exceeding-range",
            showlegend=False,
            x_log=x_log,
        )
        add_mask_shapes(
            fig,
            axis.freq_hz,
            na & in_range,
            row_index=r,
            fill=VERDICT_FILLS["not_assessable"],
            name="not assessable",
            legendgroup="not-assessable-range",
            showlegend=False,
            x_log=x_log,
        )
        fx, fy = decim(axis.measured)
        fig.add_trace(
            go.Scatter(
                x=fx,
                y=fy,
                mode="lines",
                name=f"{axis.name} measured",
                legendgroup=f"measured:{axis.name}",
                line={"color": channel_colour(i), "width": 1.4},
                hovertemplate=hover("measured"),
                meta={"role": "measured", "axis": axis.name, "unit": axis.unit},
            ),
            row=row,
            col=col,
        )
        if axis.background is not None:
            bx, by = decim(axis.background)
            fig.add_trace(
                go.Scatter(
                    x=bx,
                    y=by,
                    mode="lines",
                    name="background",
                    legendgroup="background",
                    showlegend=legend_once("background"),
                    line={"color": BACKGROUND_COLOUR, "dash": "dash", "width": 1.1},
                    hovertemplate=hover("background"),
                    meta={"role": "background", "axis": axis.name, "unit": axis.unit},
                ),
                row=row,
                col=col,
            )
        lx, ly = decim(axis.limit, "minmax")
        fig.add_trace(
            go.Scatter(
                x=lx,
                y=ly,
                mode="lines",
                name=f"{axis.name} {axis.limit_label}",
                legendgroup=f"limit:{axis.name}",
                line={"color": VERDICT_COLOURS[verdict], "width": 2.4},
                hovertemplate=hover(axis.limit_label),
                meta={
                    "role": "envelope",
                    "axis": axis.name,
                    "label": axis.limit_label,
                    "verdict": verdict,
                    "judged": True,
                    "unit": axis.unit,
                },
            ),
            row=row,
            col=col,
        )
        for env in axis.other_limits:
            add_envelope(
                fig,
                env,
                row=row,
                showlegend=legend_once(f"env:{env.label}"),
                y_unit=axis.unit,
                x_range=freq_range_hz,
            )
        for verdict_bins, trace_name, group, code, line_width, marker_size in (
            (fail, "exceeding", "exceeding", "fail", 2.6, 4),
            (na, "not assessable", "not-assessable", "not_assessable", 2.0, 3),
        ):
            ox, oy = _overlay(
                axis.freq_hz,
                axis.measured,
                verdict_bins,
                max_points=max_points,
                scale=scale,
                freq_range_hz=freq_range_hz,
            )
            fig.add_trace(
                go.Scatter(
                    x=ox,
                    y=oy,
                    mode="lines+markers",
                    name=trace_name,
                    legendgroup=group,
                    showlegend=legend_once(group),
                    line={"color": VERDICT_COLOURS[code], "width": line_width},
                    marker={"color": VERDICT_COLOURS[code], "size": marker_size},
                    connectgaps=False,
                    hovertemplate=hover(trace_name),
                    meta={
                        "role": "exceedance" if code == "fail" else group,
                        "axis": axis.name,
                        "verdict": code,
                        "n_bins": int(verdict_bins.sum()),
                    },
                ),
                row=row,
                col=col,
            )
        summary: dict[str, Any] = {
            "name": axis.name,
            "verdict": verdict,
            "unit": axis.unit,
            "quantity": axis.quantity,
            "counts": axis.counts(),
            "worst_margin_db": None,
            "worst_freq_hz": None,
        }
        if worst is not None:
            index, margin = worst
            f_w = float(axis.freq_hz[index])
            summary.update(
                {
                    "worst_margin_db": margin,
                    "worst_freq_hz": f_w,
                    "worst_measured": float(axis.measured[index]),
                }
            )
            bin_verdict = str(axis.verdict[index])
            fig.add_trace(
                go.Scatter(
                    x=[f_w],
                    y=[float(axis.measured[index])],
                    mode="markers",
                    name="worst margin",
                    legendgroup="worst-margin",
                    showlegend=legend_once("worst-margin"),
                    marker={
                        "symbol": "diamond",
                        "size": 11,
                        "color": VERDICT_COLOURS[bin_verdict],
                        "line": {"color": "#000000", "width": 1},
                    },
                    hovertemplate=f"worst margin {margin:+.2f} dB<br>%{{x:.5g}} Hz<br>%{{y:.4g}} {axis.unit}"
                    f"<extra>{axis.name}</extra>",
                    meta={
                        "role": "worst-margin",
                        "axis": axis.name,
                        "margin_db": margin,
                        "freq_hz": f_w,
                        "verdict": bin_verdict,
                    },
                ),
                row=row,
                col=col,
            )
        summaries.append(summary)
        fig.add_annotation(
            text=_badge_text(axis, worst),
            xref=f"{axis_ref('x', r)} domain",
            yref=f"{axis_ref('y', r)} domain",
            x=1.0,
            y=1.0,
            xanchor="right",
            yanchor="bottom",
            showarrow=False,
            font={"color": "white", "size": 12},
            bgcolor=VERDICT_COLOURS[verdict],
            borderpad=3,
            name=f"verdict:{axis.name}",
        )
        fig.update_layout(
            {
                axis_name("x", r): {
                    "type": "log" if x_log else "linear",
                    "title": {"text": axis_title("Frequency", "Hz") if r == n_rows else ""},
                    "range": (
                        None
                        if freq_range_hz is None
                        else ([math.log10(v) for v in freq_range_hz] if x_log else list(freq_range_hz))
                    ),
                },
                axis_name("y", r): {
                    "type": "log" if y_log else "linear",
                    "title": {"text": axis_title(axis.quantity, axis.unit)},
                },
            }
        )
    overall = overall_verdict([s["verdict"] for s in summaries])
    meta: dict[str, Any] = {
        "verdict": overall,
        "axes": summaries,
        "units": {"x": "Hz", "y": [a.unit for a in items]},
        "x_log": x_log,
        "y_log": y_log,
        "max_points": max_points,
    }
    if extra_meta:
        meta.update(extra_meta)
    return finish_layout(
        fig,
        kind="compliance",
        title=title or f"Compliance — {VERDICT_TEXT[overall]}",
        meta=meta,
        width=width,
        height=height,
        n_rows=n_rows,
    )
