"""Ideal waveform profiles (§6.3.2, fig. 9.2-3): the disturbance angular momentum h_D(t) [N m s] and its
derivative, the disturbance torque [N m], for the rectangular and trapezoidal models, and the torque's
Fourier lines (eq. 6.3.2-2) as stems.

The sampled arrays of :func:`dmhub.science.dynamics.stepper.ideal_waveform` are drawn as they are (the
figure shows the model's own data), through the min/max decimation so the rectangular model's torque
impulses — single samples of height h_M·fs — survive any zoom level.
"""

from __future__ import annotations

from collections.abc import Mapping
from typing import Any

import plotly.graph_objects as go  # type: ignore[import-untyped]

from dmhub.figures.decimate import decimate_series
from dmhub.figures.lines import LineSeries, stem_figure
from dmhub.figures.style import axis_name, axis_title, channel_colour, finish_layout, rows_figure
from dmhub.science.dynamics.stepper import IdealWaveform, IdealWaveformFourier


def _parameters(kind: str, h_m: float, tau_m: float, tau_0: float, period: float) -> dict[str, float | str]:
    params: dict[str, float | str] = {"kind": kind, "h_m_n_m_s": h_m, "tau_m_s": tau_m, "period_s": period}
    if kind == "trapezoidal":
        params["tau_0_s"] = tau_0
    return params


def waveform_figure(
    waveform: IdealWaveform,
    *,
    max_points: int = 4000,
    time_range_s: tuple[float, float] | None = None,
    title: str | None = None,
    width: int | None = None,
    height: int | None = None,
    extra_meta: Mapping[str, Any] | None = None,
) -> go.Figure:
    """Two rows on one time axis: h_D(t) [N m s] and the torque dh_D/dt [N m].

    Trace ``meta["role"]``: ``"momentum"`` and ``"torque"``; ``layout.meta["parameters"]`` holds h_M,
    τ_M, (τ_0,) T and ``peak_torque_n_m``.
    """
    fig = rows_figure(2, subplot_titles=["Angular momentum h_D(t)", "Disturbance torque dh_D/dt"])
    fs = waveform.fs_hz
    t0 = float(waveform.time_s[0]) if waveform.time_s.size else 0.0
    rows = (
        ("momentum", waveform.angular_momentum_n_m_s, "N m s", "Angular momentum"),
        ("torque", waveform.torque_n_m, "N m", "Torque"),
    )
    decimated = False
    for r, (role, values, unit, quantity) in enumerate(rows, start=1):
        d = decimate_series(values, fs, t0_s=t0, max_points=max_points, time_range_s=time_range_s)
        decimated |= d.decimated
        fig.add_trace(
            go.Scatter(
                x=d.time_s,
                y=d.value,
                mode="lines",
                name=quantity,
                line={"color": channel_colour(r - 1), "width": 1.6},
                hovertemplate=f"%{{x:.6g}} s<br>%{{y:.4g}} {unit}<extra>{quantity}</extra>",
                meta={"role": role, "unit": unit, "decimated": d.decimated},
            ),
            row=r,
            col=1,
        )
        fig.update_layout(
            {
                axis_name("x", r): {"title": {"text": axis_title("Time", "s") if r == 2 else ""}},
                axis_name("y", r): {"title": {"text": axis_title(quantity, unit)}},
            }
        )
    params = _parameters(
        waveform.kind, waveform.h_m_n_m_s, waveform.tau_m_s, waveform.tau_0_s, waveform.period_s
    )
    meta: dict[str, Any] = {
        "units": {"x": "s", "y": ["N m s", "N m"]},
        "parameters": {**params, "peak_torque_n_m": waveform.peak_torque_n_m, "fs_hz": fs},
        "decimated": decimated,
    }
    if extra_meta:
        meta.update(extra_meta)
    return finish_layout(
        fig,
        kind="waveform",
        title=title or f"Ideal {waveform.kind} waveform (fig. 9.2-3)",
        meta=meta,
        width=width,
        height=height,
        n_rows=2,
        showlegend=False,
    )


def waveform_fourier_figure(
    fourier: IdealWaveformFourier,
    *,
    y_log: bool = False,
    title: str | None = None,
    width: int | None = None,
    height: int | None = None,
) -> go.Figure:
    """Torque lines of the ideal waveform: 0-p amplitude sqrt(a_n² + b_n²) [N m] at n/T (stems)."""
    labels = tuple(f"n = {int(n)}" for n in fourier.harmonic)
    fig = stem_figure(
        LineSeries(
            name="torque",
            freq_hz=fourier.freq_hz,
            amplitude=fourier.torque_amplitude_n_m,
            unit="N m",
            labels=labels,
        ),
        amplitude_kind="0-p",
        y_log=y_log,
        title=title or f"Torque lines of the ideal {fourier.kind} waveform (eq. 6.3.2-2)",
        width=width,
        height=height,
        extra_meta={
            "parameters": _parameters(
                fourier.kind, fourier.h_m_n_m_s, fourier.tau_m_s, fourier.tau_0_s, fourier.period_s
            )
        },
    )
    fig.update_layout(meta={**fig.layout.meta, "kind": "waveform-lines"})
    return fig
