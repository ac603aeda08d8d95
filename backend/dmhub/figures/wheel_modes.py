"""Structural amplification of a wheel's harmonics (issue #20; App. V, DOMAIN §6 "structural amplification").

The measured ratio A_ik/(C_i·Ω_k²) of every harmonic (markers, one trace per harmonic, ``meta.role`` =
``"measured-amplification"``) against the line frequency h_i·Ω_k/2π [Hz], with the fitted amplification
Π_m|G_m| (``"fitted-amplification"``): for fixed modes one curve |G(f)| over frequency, shared by all
harmonics; with a whirl branch the gain depends on speed too, so each harmonic gets its own curve along
its ray f = h·Ω/2π. Fitted natural frequencies are vertical dotted lines (``"fitted-mode"``, the fixed
modes only). Log frequency and log amplification axes, ratio 1 = the pure Ω² law.
"""

from __future__ import annotations

import math
from collections.abc import Mapping, Sequence
from typing import Any

import numpy as np
import plotly.graph_objects as go  # type: ignore[import-untyped]
from numpy.typing import ArrayLike

from dmhub.figures.style import axis_title, channel_colour, finish_layout
from dmhub.figures.waterfall import MODE_LINE_COLOUR
from dmhub.science.dynamics.wheel_modes import FittedMode
from dmhub.science.units import RPM_PER_RAD_S

HarmonicRatios = tuple[str, float, ArrayLike, ArrayLike]  # (label, h, speed_rad_s, measured ratio)


def amplification_figure(
    harmonics: Sequence[HarmonicRatios],
    modes: Sequence[FittedMode],
    *,
    component: str = "",
    speed_range_rad_s: tuple[float, float] | None = None,
    n_points: int = 400,
    title: str | None = None,
    width: int | None = None,
    height: int | None = None,
    extra_meta: Mapping[str, Any] | None = None,
) -> go.Figure:
    """Measured amplification per harmonic and the fitted Π|G| of the structural modes.

    Parameters
    ----------
    harmonics : sequence of (label, h, speed_rad_s, ratio)
        Per harmonic its label, harmonic number, the speeds Ω_k [rad/s] used and the measured
        A_ik/(C_i·Ω_k²) [1] at them.
    modes : sequence of FittedMode
        The fitted modes (may be empty: the curve is then 1).
    speed_range_rad_s : (float, float), optional
        Speed range of the campaign [rad/s] (default: that of the points).
    """
    if n_points < 2:
        raise ValueError(f"n_points={n_points} must be >= 2")
    fig = go.Figure()
    all_speeds = [np.asarray(s, dtype=np.float64) for _, _, s, _ in harmonics]
    joined = np.concatenate(all_speeds) if all_speeds else np.empty(0)
    if speed_range_rad_s is None:
        if joined.size == 0:
            raise ValueError("no harmonics and no speed_range_rad_s: nothing to draw")
        speed_range_rad_s = (float(np.min(joined)), float(np.max(joined)))
    s_lo, s_hi = (float(v) for v in speed_range_rad_s)
    if not (0.0 < s_lo <= s_hi and math.isfinite(s_hi)):
        raise ValueError(f"speed_range_rad_s={speed_range_rad_s!r} must be positive and increasing")
    whirl = any(m.kind != "fixed" for m in modes)
    for i, (label, h, speed, ratio) in enumerate(harmonics):
        speed_a = np.asarray(speed, dtype=np.float64)
        fig.add_trace(
            go.Scatter(
                x=float(h) * speed_a / (2.0 * math.pi),
                y=np.asarray(ratio, dtype=np.float64),
                mode="markers",
                name=f"{label} measured",
                legendgroup=label,
                marker={"color": channel_colour(i), "size": 8},
                customdata=speed_a * RPM_PER_RAD_S,
                hovertemplate=f"{label}<br>%{{x:.4g}} Hz (%{{customdata:.5g}} rpm)<br>A/(CΩ²) = %{{y:.3g}}<extra></extra>",
                meta={"role": "measured-amplification", "h": float(h), "label": label},
            )
        )
        if whirl:  # the gain depends on speed: one curve per harmonic along its ray
            grid = np.linspace(s_lo, s_hi, n_points)
            f = float(h) * grid / (2.0 * math.pi)
            gain = np.ones(grid.size)
            for mode in modes:
                gain = gain * mode.gain_at(f, grid)
            fig.add_trace(
                go.Scatter(
                    x=f,
                    y=gain,
                    mode="lines",
                    name=f"{label} fitted Π|G|",
                    legendgroup=label,
                    line={"color": channel_colour(i), "width": 1.6},
                    hoverinfo="skip",
                    meta={"role": "fitted-amplification", "h": float(h), "label": label},
                )
            )
    h_values = [float(h) for _, h, _, _ in harmonics] or [1.0]
    f_lo = min(h_values) * s_lo / (2.0 * math.pi)
    f_hi = max(h_values) * s_hi / (2.0 * math.pi)
    if not whirl:
        f = np.geomspace(f_lo / 1.2, f_hi * 1.2, n_points)
        gain = np.ones(f.size)
        for mode in modes:
            gain = gain * mode.gain_at(f, np.zeros(f.size))
        fig.add_trace(
            go.Scatter(
                x=f,
                y=gain,
                mode="lines",
                name="fitted |G(f)|" if modes else "no mode (Ω² law)",
                line={"color": "#333333", "width": 2.0},
                hoverinfo="skip",
                meta={"role": "fitted-amplification", "h": None, "label": "all"},
            )
        )
    for mode in modes:
        if mode.kind != "fixed":
            continue
        fig.add_trace(
            go.Scatter(
                x=[mode.freq_hz, mode.freq_hz],
                y=[0.1, 100.0],
                mode="lines",
                name=f"f_n = {mode.freq_hz:.4g} ± {mode.freq_standard_uncertainty_hz:.2g} Hz, ζ = {mode.damping_ratio:.3g}",
                line={"color": MODE_LINE_COLOUR, "width": 1.5, "dash": "dot"},
                hoverinfo="skip",
                meta={"role": "fitted-mode", "kind": mode.kind, "freq_hz": mode.freq_hz},
            )
        )
    ratios = [np.asarray(r, dtype=np.float64) for _, _, _, r in harmonics]
    finite = np.concatenate([r[np.isfinite(r) & (r > 0)] for r in ratios]) if ratios else np.empty(0)
    y_lo = min(0.5, float(np.min(finite)) / 1.5) if finite.size else 0.5
    y_hi = max(2.0, float(np.max(finite)) * 1.5) if finite.size else 2.0
    fig.update_layout(
        xaxis={"type": "log", "title": {"text": axis_title("Line frequency", "Hz")}},
        yaxis={
            "type": "log",
            "title": {"text": axis_title("Amplification A/(C·Ω²)", "1")},
            "range": [math.log10(y_lo), math.log10(y_hi)],
        },
    )
    meta: dict[str, Any] = {
        "units": {"x": "Hz", "y": "1"},
        "x_log": True,
        "y_log": True,
        "component": component,
        "modes": [
            {
                "kind": m.kind,
                "freq_hz": m.freq_hz,
                "freq_standard_uncertainty_hz": m.freq_standard_uncertainty_hz,
                "damping_ratio": m.damping_ratio,
                "damping_standard_uncertainty": m.damping_standard_uncertainty,
                "inertia_ratio": m.inertia_ratio,
            }
            for m in modes
        ],
    }
    if extra_meta:
        meta.update(extra_meta)
    name = f"{component}: " if component else ""
    return finish_layout(
        fig,
        kind="wheel-amplification",
        title=title or f"{name}structural amplification of the harmonics",
        meta=meta,
        width=width,
        height=height,
    )


def fitted_modes_from_summary(entries: Sequence[Mapping[str, Any]]) -> tuple[FittedMode, ...]:
    """The :class:`FittedMode` of a stored summary (``wheel_fit`` ``components[].modes``)."""
    return tuple(
        FittedMode(
            kind=str(e["kind"]),
            freq_hz=float(e["freq_hz"]),
            freq_standard_uncertainty_hz=float(e.get("freq_standard_uncertainty_hz", math.nan)),
            damping_ratio=float(e["damping_ratio"]),
            damping_standard_uncertainty=float(e.get("damping_standard_uncertainty", math.nan)),
            inertia_ratio=None if e.get("inertia_ratio") is None else float(e["inertia_ratio"]),
            inertia_ratio_standard_uncertainty=None
            if e.get("inertia_ratio_standard_uncertainty") is None
            else float(e["inertia_ratio_standard_uncertainty"]),
            gain=str(e.get("gain", "compliance")),
            detected=bool(e.get("detected", True)),
        )
        for e in entries
    )
