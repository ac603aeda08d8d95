"""Figures of a system disturbance budget result (issue #21; docs/budget.md "Results"):

* :func:`contributions_figure` — per output and metric a stacked bar of the sources' contributions. A
  bar is as tall as the metric's value and is split in proportion to each source's share of Σσ_j²
  (segment_i = share_i · value), so the segments add up to the value that is judged; the requirement is
  a black marker on each bar. The source's own σ_i and its share are in ``customdata``.
* :func:`cumulative_figure` — per output (one row each) the cumulative RMS against frequency,
  √(∫_{f0}^{f} S df + Σ_{f_k ≤ f} |A_k|²/2), of the total and of every source, with each requirement of
  the output as a horizontal line. The cumulative RMS is the unweighted one: it bounds every windowed
  metric from above, so a curve that stays below a limit meets it; a curve above it need not fail.
* :func:`sweep_figure` — the metric values of a speed sweep as a heatmap: x the speed of the swept group
  [rpm] (or the combination's index when several groups are swept), one row per requirement, colour
  log₁₀(value / limit) on a diverging scale centred on 0 (at the limit; red above it, blue below), so a
  dominating source does not flatten the speed dependence; the value itself is in ``customdata``.

Inputs are plain arrays so the functions stay independent of the budget package; the route
(``dmhub.budget.figures``) reads them from the result's HDF5 and summary.

Trace ``meta["role"]``: ``"contribution"`` (``meta["source"]``), ``"requirement"``, ``"total"``,
``"source"`` (``meta["source"]``), ``"limit"``, ``"sweep"``.
"""

from __future__ import annotations

from collections.abc import Mapping, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import plotly.graph_objects as go  # type: ignore[import-untyped]
from numpy.typing import NDArray

from dmhub.figures.style import (
    ENVELOPE_COLOUR,
    VERDICT_COLOURS,
    axis_name,
    axis_ref,
    axis_title,
    channel_colour,
    finish_layout,
    rms_unit,
    rows_figure,
)

FloatArray = NDArray[np.float64]

#: how a metric is named on an axis
METRIC_TITLES: Mapping[str, str] = {
    "rms": "RMS",
    "windowed_mean": "Windowed mean",
    "jitter": "Jitter",
    "stability": "Stability",
    "windowed_stability": "Windowed stability",
}


@dataclass(frozen=True)
class BudgetMetric:
    """One requirement of an output as judged by the budget."""

    output: str
    metric: str
    window_s: float | None
    value: float
    limit: float
    verdict: str
    unit: str

    @property
    def label(self) -> str:
        window = "" if self.window_s is None else f" {self.window_s:g} s"
        return f"{self.output} {METRIC_TITLES.get(self.metric, self.metric)}{window}"


def contributions_figure(
    metrics: Sequence[BudgetMetric],
    sources: Sequence[str],
    sigma: FloatArray,
    share: FloatArray,
    *,
    title: str = "Contributions per source",
    width: int | None = None,
    height: int | None = None,
) -> go.Figure:
    """Stacked contributions. ``sigma`` and ``share`` are ``(len(metrics), len(sources))``."""
    sigma = np.asarray(sigma, dtype=np.float64)
    share = np.asarray(share, dtype=np.float64)
    if sigma.shape != (len(metrics), len(sources)) or share.shape != sigma.shape:
        raise ValueError("sigma and share must be (metrics, sources)")
    units = sorted({m.unit for m in metrics})
    unit = units[0] if len(units) == 1 else ", ".join(units)
    x = [m.label for m in metrics]
    values = np.array([m.value for m in metrics], dtype=np.float64)
    fig = rows_figure(1)
    for i, source in enumerate(sources):
        fig.add_trace(
            go.Bar(
                x=x,
                y=share[:, i] * values,
                name=source,
                marker={"color": channel_colour(i)},
                customdata=np.stack([sigma[:, i], 100.0 * share[:, i]], axis=1),
                hovertemplate=f"{source}<br>σ = %{{customdata[0]:.3g}} {unit}<br>"
                "share of σ² = %{customdata[1]:.1f} %<extra></extra>",
                meta={"role": "contribution", "source": source},
            )
        )
    fig.add_trace(
        go.Scatter(
            x=x,
            y=[m.limit for m in metrics],
            mode="markers",
            name="Requirement",
            marker={"symbol": "line-ew-open", "size": 40, "color": ENVELOPE_COLOUR, "line": {"width": 3}},
            hovertemplate=f"limit %{{y:.3g}} {unit}<extra></extra>",
            meta={"role": "requirement"},
        )
    )
    for k, m in enumerate(metrics):
        fig.add_annotation(
            x=x[k],
            y=max(m.value, m.limit),
            yshift=14,
            text=m.verdict.upper(),
            showarrow=False,
            font={"color": VERDICT_COLOURS.get(m.verdict, "#444444"), "size": 13},
        )
    fig.update_layout(barmode="stack")
    fig.update_xaxes(title_text="Output and metric")
    fig.update_yaxes(title_text=axis_title("Contribution to the metric", unit), rangemode="tozero")
    return finish_layout(
        fig,
        kind="budget-contributions",
        title=title,
        meta={"sources": list(sources), "metrics": x, "unit": unit},
        width=width,
        height=height,
    )


def source_cumulative_rms(
    f_hz: FloatArray, psd: FloatArray, line_f_hz: FloatArray, line_amplitude: FloatArray
) -> FloatArray:
    """√(∫_{f0}^{f} S df + Σ_{f_k ≤ f} |A_k|²/2) for one source: ``psd`` ``(nf, M)``, lines ``(nl,)`` and
    ``(nl, M)`` 0-peak amplitudes; ``(nf, M)``. The continuous part by the trapezoid rule."""
    f = np.asarray(f_hz, dtype=np.float64)
    s = np.asarray(psd, dtype=np.float64)
    steps = 0.5 * (s[1:] + s[:-1]) * np.diff(f)[:, None]
    power = np.concatenate([np.zeros((1, s.shape[1])), np.cumsum(steps, axis=0)])
    for fk, a in zip(np.asarray(line_f_hz), np.asarray(line_amplitude), strict=True):
        power[f >= fk] += np.abs(a) ** 2 / 2.0
    return np.asarray(np.sqrt(power), dtype=np.float64)


def cumulative_figure(
    f_hz: FloatArray,
    outputs: Sequence[str],
    units: Sequence[str],
    total: FloatArray,
    per_source: Mapping[str, FloatArray],
    metrics: Sequence[BudgetMetric],
    *,
    title: str = "Cumulative RMS",
    width: int | None = None,
    height: int | None = None,
) -> go.Figure:
    """Cumulative RMS per output: ``total`` ``(nf, M)``, ``per_source[label]`` ``(nf, M)``."""
    f = np.asarray(f_hz, dtype=np.float64)
    total = np.asarray(total, dtype=np.float64)
    n = len(outputs)
    fig = rows_figure(n, subplot_titles=list(outputs))
    log_x = bool(f.size and f[0] > 0)
    for m, output in enumerate(outputs):
        xa, ya = axis_ref("x", m + 1), axis_ref("y", m + 1)
        unit = rms_unit(units[m])
        for i, (label, cum) in enumerate(per_source.items()):
            fig.add_trace(
                go.Scatter(
                    x=f,
                    y=np.asarray(cum)[:, m],
                    mode="lines",
                    name=label,
                    legendgroup=label,
                    showlegend=m == 0,
                    line={"color": channel_colour(i), "width": 1.5},
                    xaxis=xa,
                    yaxis=ya,
                    hovertemplate=f"{label}<br>%{{x:.4g}} Hz<br>%{{y:.3g}} {unit}<extra></extra>",
                    meta={"role": "source", "source": label, "output": output},
                )
            )
        fig.add_trace(
            go.Scatter(
                x=f,
                y=total[:, m],
                mode="lines",
                name="Total",
                legendgroup="total",
                showlegend=m == 0,
                line={"color": ENVELOPE_COLOUR, "width": 2.5},
                xaxis=xa,
                yaxis=ya,
                hovertemplate=f"total<br>%{{x:.4g}} Hz<br>%{{y:.3g}} {unit}<extra></extra>",
                meta={"role": "total", "output": output},
            )
        )
        for q in (q for q in metrics if q.output == output):
            colour = VERDICT_COLOURS.get(q.verdict, "#444444")
            fig.add_trace(
                go.Scatter(
                    x=[f[0], f[-1]] if f.size else [],
                    y=[q.limit, q.limit],
                    mode="lines",
                    name=f"{q.label} ≤ {q.limit:.3g} {units[m]}",
                    line={"color": colour, "dash": "dash", "width": 1.5},
                    xaxis=xa,
                    yaxis=ya,
                    hovertemplate=f"{q.label}: limit %{{y:.3g}} {units[m]}<extra></extra>",
                    meta={"role": "limit", "output": output, "metric": q.metric},
                )
            )
        fig.update_layout(
            {
                axis_name("y", m + 1): {"title": {"text": axis_title("Cumulative RMS", units[m])}},
                axis_name("x", m + 1): {
                    "type": "log" if log_x else "linear",
                    **({"title": {"text": axis_title("Frequency", "Hz")}} if m == n - 1 else {}),
                },
            }
        )
    return finish_layout(
        fig,
        kind="budget-cumulative",
        title=title,
        meta={"outputs": list(outputs)},
        width=width,
        height=height,
        n_rows=n,
    )


def sweep_figure(
    speeds_rpm: Sequence[Mapping[str, float]],
    values: FloatArray,
    metrics: Sequence[BudgetMetric],
    *,
    title: str = "Metrics against wheel speed",
    width: int | None = None,
    height: int | None = None,
) -> go.Figure:
    """Heatmap of a sweep: ``values`` ``(combinations, len(metrics))`` in each metric's unit."""
    v = np.asarray(values, dtype=np.float64)
    if v.shape != (len(speeds_rpm), len(metrics)):
        raise ValueError("values must be (combinations, metrics)")
    groups = sorted({g for c in speeds_rpm for g in c})
    varying = [g for g in groups if len({c.get(g) for c in speeds_rpm}) > 1]
    if len(varying) == 1:
        g = varying[0]
        x: list[Any] = [float(c[g]) for c in speeds_rpm]
        x_title = axis_title(f"Speed of {g or 'the sources'}", "rpm")
    else:
        x = list(range(len(speeds_rpm)))
        x_title = axis_title("Speed combination (" + ", ".join(varying or groups) + ")", "index")
    limits = np.array([q.limit for q in metrics], dtype=np.float64)
    with np.errstate(divide="ignore"):
        level = np.log10(v / limits[None, :])  # a zero value is -inf: serialised as a gap (null)
    value_text = [[f"{v[c, j]:.3g} {q.unit}" for c in range(v.shape[0])] for j, q in enumerate(metrics)]
    speeds_text = [", ".join(f"{g} {c[g]:g} rpm" for g in groups) for c in speeds_rpm]
    fig = rows_figure(1)
    fig.add_trace(
        go.Heatmap(
            x=x,
            y=[q.label for q in metrics],
            z=level.T,
            colorscale="RdBu",
            reversescale=True,
            zmid=0.0,
            colorbar={"title": {"text": axis_title("log₁₀(metric / limit)", "1")}},
            customdata=[
                [[value_text[j][c], speeds_text[c]] for c in range(v.shape[0])] for j in range(len(metrics))
            ],
            hovertemplate="%{y}<br>%{customdata[1]}<br>%{customdata[0]} (log₁₀ of value / limit: %{z:.2f})<extra></extra>",
            meta={"role": "sweep"},
        )
    )
    fig.update_xaxes(title_text=x_title)
    fig.update_yaxes(title_text="Output and metric")  # categories: no unit
    return finish_layout(
        fig,
        kind="budget-sweep",
        title=title,
        meta={"groups": varying, "metrics": [q.label for q in metrics]},
        width=width,
        height=height if height is not None else max(320, 120 + 60 * len(metrics)),
        showlegend=False,
    )
