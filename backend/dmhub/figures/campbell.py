"""Campbell diagram: whirl branches, the radial mode and harmonic rays against speed, crossings marked
(App. V, eq. V-9/V-21, fig. V-2; DOMAIN §6 "rocking-mode whirl").

Speed on x (rpm by default), frequency [Hz] on y, both linear. Traces and their ``meta["role"]``:
``"whirl"`` (``branch`` ``"forward"`` / ``"backward"``), ``"radial-mode"``, ``"order-line"`` (one per
harmonic h, as in the waterfall, toggled the same way), ``"crossing"`` (one marker trace, a point per
crossing inside the speed range at the closed-form speed, with h and the branch in ``customdata``).
"""

from __future__ import annotations

import math
from collections.abc import Collection, Mapping, Sequence
from typing import Any

import numpy as np
import plotly.graph_objects as go  # type: ignore[import-untyped]

from dmhub.figures.style import axis_title, finish_layout
from dmhub.figures.waterfall import (
    SpeedDisplayUnit,
    add_mode_lines,
    add_order_lines,
    speed_axis_title,
    speed_factor,
)
from dmhub.science.dynamics.wheel import CampbellDiagram
from dmhub.science.dynamics.wheel_modes import FittedMode

BRANCH_COLOURS: dict[str, str] = {"forward": "#0072B2", "backward": "#E69F00", "radial": "#882255"}
#: Every ray colour reads on white (WCAG contrast >= 3 against #fff, tested in tests/figures/test_palette.py).
RAY_COLOURS: tuple[str, ...] = ("#555555", "#0077BB", "#AA3377", "#00796B", "#B8860B", "#332288")


def _ray_label(h: float) -> str:
    return f"{h:g}N"


def campbell_figure(
    diagram: CampbellDiagram,
    *,
    speed_unit: SpeedDisplayUnit = "rpm",
    ray_labels: Mapping[float, str] | None = None,
    visible_orders: Collection[str] | None = None,
    show_radial: bool = True,
    fitted_modes: Sequence[FittedMode] = (),
    freq_max_hz: float | None = None,
    title: str | None = None,
    width: int | None = None,
    height: int | None = None,
    extra_meta: Mapping[str, Any] | None = None,
) -> go.Figure:
    """Campbell diagram of :func:`dmhub.science.dynamics.wheel.campbell_diagram`.

    Parameters
    ----------
    diagram : CampbellDiagram
    speed_unit : {"rpm", "rad/s", "Hz"}
        Unit of the speed axis.
    ray_labels : mapping h → label, optional
        Names of the harmonic rays (default ``"{h:g}N"``).
    visible_orders : collection of str, optional
        Ray labels that start visible (default all).
    show_radial : bool
        Draw the speed-independent radial translation mode ω_r/(2π).
    fitted_modes : sequence of FittedMode
        Structural modes identified from measurements (:func:`dmhub.science.dynamics.wheel_modes.
        fit_harmonics_with_modes`), drawn as dotted red lines (fixed f_n, or the whirl branch of eq. V-9).
    freq_max_hz : float, optional
        Top of the frequency axis (default: the largest branch frequency, rays clipped there).
    """
    factor = speed_factor(speed_unit)
    speed = np.asarray(diagram.speed_rad_s, dtype=np.float64)
    shown = speed * factor
    branch_top = max(float(np.max(diagram.forward_hz)), diagram.radial_hz if show_radial else 0.0)
    f_top = float(freq_max_hz) if freq_max_hz is not None else 1.15 * branch_top
    if not (math.isfinite(f_top) and f_top > 0):
        raise ValueError(f"freq_max_hz={freq_max_hz!r} must be positive")
    fig = go.Figure()
    for branch, values in (("forward", diagram.forward_hz), ("backward", diagram.backward_hz)):
        fig.add_trace(
            go.Scatter(
                x=shown,
                y=np.asarray(values, dtype=np.float64),
                mode="lines",
                name=f"{branch} whirl",
                line={"color": BRANCH_COLOURS[branch], "width": 2.2},
                hovertemplate=f"%{{x:.5g}} {speed_unit}<br>%{{y:.4g}} Hz<extra>{branch} whirl</extra>",
                meta={"role": "whirl", "branch": branch},
            )
        )
    if show_radial:
        fig.add_trace(
            go.Scatter(
                x=[shown[0], shown[-1]],
                y=[diagram.radial_hz, diagram.radial_hz],
                mode="lines",
                name="radial mode",
                line={"color": BRANCH_COLOURS["radial"], "width": 2.0, "dash": "dash"},
                hovertemplate=f"radial mode {diagram.radial_hz:.4g} Hz<extra></extra>",
                meta={"role": "radial-mode", "branch": "radial", "freq_hz": diagram.radial_hz},
            )
        )
    labels = {float(h): (ray_labels or {}).get(float(h), _ray_label(float(h))) for h in diagram.h}
    add_order_lines(
        fig,
        {labels[float(h)]: float(h) for h in diagram.h},
        speed_min_rad_s=float(speed[0]),
        speed_max_rad_s=float(speed[-1]),
        freq_max_hz=f_top,
        speed_unit=speed_unit,
        visible_orders=visible_orders,
        colours=RAY_COLOURS,
        orientation="speed-x",
    )
    if fitted_modes:
        add_mode_lines(
            fig,
            fitted_modes,
            speed_min_rad_s=float(speed[0]),
            speed_max_rad_s=float(speed[-1]),
            speed_unit=speed_unit,
            orientation="speed-x",
        )
    inside = [
        c
        for c in diagram.crossings
        if (c.branch != "radial" or show_radial)
        and speed[0] <= c.speed_closed_form_rad_s <= speed[-1]
        and c.freq_hz <= f_top
    ]
    fig.add_trace(
        go.Scatter(
            x=[c.speed_closed_form_rad_s * factor for c in inside],
            y=[c.freq_hz for c in inside],
            mode="markers",
            name="crossings",
            marker={"symbol": "circle-open", "size": 11, "color": "#d62728", "line": {"width": 2}},
            customdata=[[labels.get(c.h, _ray_label(c.h)), c.branch] for c in inside],
            hovertemplate=(
                f"%{{customdata[0]}} × %{{customdata[1]}}<br>%{{x:.5g}} {speed_unit}<br>%{{y:.4g}} Hz<extra></extra>"
            ),
            meta={"role": "crossing", "count": len(inside)},
        )
    )
    fig.update_layout(
        xaxis={
            "type": "linear",
            "title": {"text": speed_axis_title(speed_unit)},
            "range": [shown[0], shown[-1]],
        },
        yaxis={"type": "linear", "title": {"text": axis_title("Frequency", "Hz")}, "range": [0.0, f_top]},
    )
    meta: dict[str, Any] = {
        "units": {"x": speed_unit, "y": "Hz"},
        "x_log": False,
        "y_log": False,
        "orders": [labels[float(h)] for h in diagram.h],
        "fitted_modes": [
            {"kind": m.kind, "freq_hz": m.freq_hz, "damping_ratio": m.damping_ratio} for m in fitted_modes
        ],
        "crossings": [
            {
                "label": labels.get(c.h, _ray_label(c.h)),
                "h": c.h,
                "branch": c.branch,
                "speed": c.speed_closed_form_rad_s * factor,
                "speed_numerical": c.speed_numerical_rad_s * factor,
                "freq_hz": c.freq_hz,
            }
            for c in inside
        ],
    }
    if extra_meta:
        meta.update(extra_meta)
    return finish_layout(
        fig, kind="campbell", title=title or "Campbell diagram", meta=meta, width=width, height=height
    )
