"""Figures of the dynamics results (``GET …/dynamics/results/{id}/figure``), built from the stored arrays.

* ``gyro_validity``: the E_s heatmap per β with the validity contour of
  :func:`dmhub.figures.gyro.validity_figure` (the stored map is turned back into a
  :class:`~dmhub.science.dynamics.gyro.ValidityMap`).
* ``dynamics_evaluate``: the evaluated time series (min/max envelope, :func:`dmhub.figures.timeseries_figure`),
  spectrum (per-bucket maxima, :func:`dmhub.figures.spectrum_figure_from_arrays`) or lines (stems) of every
  axis, or of one.
* ``wheel_fit``: for one component, the 0-p amplitudes of every identified harmonic at the speeds used
  (markers) and the fitted C_i·Ω² (lines) against speed [rpm], log amplitude axis — how well the
  Ω² law holds, and where mode crossings were left out; with fitted structural modes the lines are
  C_i·Ω²·Π|G_m(h_iΩ)|. ``view="amplification"``: A/(C_i·Ω²) against the line frequency with the fitted
  amplification (:func:`dmhub.figures.wheel_modes.amplification_figure`).
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import plotly.graph_objects as go  # type: ignore[import-untyped]

from dmhub.analyses.results import ResultData
from dmhub.figures import (
    LineSeries,
    spectrum_figure_from_arrays,
    stem_figure,
    timeseries_figure,
    to_json_dict,
    validity_figure,
)
from dmhub.figures.style import axis_title, channel_colour, finish_layout, peak_unit
from dmhub.figures.wheel_modes import amplification_figure, fitted_modes_from_summary
from dmhub.science.dynamics.gyro import EtgParameters, ValidityMap
from dmhub.science.units import RPM_PER_RAD_S


def gyro_validity_figure(data: ResultData, *, result_id: str) -> dict[str, Any]:
    resolved = data.metadata.get("resolved", {})
    table = data.table("validity")
    vmap = ValidityMap(
        error_percent=np.asarray(table.array("error_percent").data, dtype=np.float64),
        axis_angle_rad=np.radians(np.asarray(data.axes["axis_angle_deg"].values, dtype=np.float64)),
        amplitude_rad=np.radians(np.asarray(data.axes["amplitude_deg"].values, dtype=np.float64)),
        frequency_hz=np.asarray(data.axes["frequency_hz"].values, dtype=np.float64),
        reference=resolved["reference"],
        start=resolved["start"],
        case_angles=resolved["case_angles"],
        phase_rad=float(resolved["phase_rad"]),
        spin_rad_s=float(resolved["spin_rad_s"]),
        duration_s=float(resolved["duration_s"]),
        sample_interval_s=float(resolved["sample_interval_s"]),
        rtol=float(resolved["rtol"]),
        parameters=EtgParameters(**resolved["parameters"]),
    )
    fig = validity_figure(
        vmap,
        limit_percent=float(resolved.get("limit_percent", 1.0)),
        extra_meta={"dynamics_result_id": result_id, "spin_rad_s": vmap.spin_rad_s},
    )
    return to_json_dict(fig)


def _amplification(modes: Any, h: float, speed: Any) -> Any:
    gain = np.ones(np.shape(speed))
    for mode in modes:
        gain = gain * mode.gain_at(h * np.asarray(speed) / (2.0 * math.pi), speed)
    return gain


def wheel_fit_figure(
    data: ResultData,
    *,
    summary: dict[str, Any],
    result_id: str,
    component: str | None,
    view: str = "amplitude",
) -> dict[str, Any]:
    names = list(data.channels)
    name = component or (names[0] if names else None)
    if name is None or name not in names:
        raise ValueError(f"component={component!r} is not one of the fitted {', '.join(names)}")
    entry = next(c for c in summary["components"] if c["name"] == name)
    unit = str(entry["unit"])
    points = data.table("fit_points")
    comp = points.array("component").data.astype(str)
    h_points = np.asarray(points.array("h").data, dtype=np.float64)
    speed_points = np.asarray(points.array("speed_rad_s").data, dtype=np.float64)
    amp_points = np.asarray(points.array("amplitude").data, dtype=np.float64)
    speeds = np.asarray(data.axes["speed_rad_s"].values, dtype=np.float64)
    grid = np.linspace(0.0, float(speeds.max()) if speeds.size else 1.0, 400)
    modes = fitted_modes_from_summary(entry.get("modes", []))
    if view == "amplification":
        ratios = []
        for harmonic in entry["harmonics"]:
            h = float(harmonic["h"])
            c = float(harmonic["coefficient"]["value"])
            mine = (comp == name) & np.isclose(h_points, h, rtol=0, atol=1e-12)
            s = speed_points[mine]
            ratio = amp_points[mine] / (c * s**2) if c > 0 else np.full(s.size, np.nan)
            ratios.append((str(harmonic["label"]), h, s, ratio))
        lo = float(speeds.min()) if speeds.size else 1.0
        hi = float(speeds.max()) if speeds.size else 1.0
        return to_json_dict(
            amplification_figure(
                ratios,
                modes,
                component=name,
                speed_range_rad_s=(lo, hi),
                extra_meta={"dynamics_result_id": result_id},
            )
        )
    fig = go.Figure()
    for i, harmonic in enumerate(entry["harmonics"]):
        colour = channel_colour(i)
        h = float(harmonic["h"])
        c = float(harmonic["coefficient"]["value"])
        mine = (comp == name) & np.isclose(h_points, h, rtol=0, atol=1e-12)
        fig.add_trace(
            go.Scatter(
                x=speed_points[mine] * RPM_PER_RAD_S,
                y=amp_points[mine],
                mode="markers",
                name=f"{harmonic['label']} measured",
                legendgroup=harmonic["label"],
                marker={"color": colour, "size": 8},
                hovertemplate="%{x:.5g} rpm<br>%{y:.4g} " + peak_unit(unit) + "<extra></extra>",
                meta={"role": "fit-point", "h": h},
            )
        )
        fig.add_trace(
            go.Scatter(
                x=grid[1:] * RPM_PER_RAD_S,
                y=c * grid[1:] ** 2 * _amplification(modes, h, grid[1:]),
                mode="lines",
                name=f"{harmonic['label']}: C = {c:.4g} {harmonic['coefficient']['unit']}",
                legendgroup=harmonic["label"],
                line={"color": colour, "width": 1.8},
                hoverinfo="skip",
                meta={
                    "role": "fit-curve",
                    "h": h,
                    "coefficient": c,
                    "flagged": bool(harmonic.get("flagged")),
                },
            )
        )
    fig.update_layout(
        xaxis={"type": "linear", "title": {"text": axis_title("Speed", "rpm")}},
        yaxis={"type": "log", "title": {"text": axis_title("Line amplitude", peak_unit(unit))}},
    )
    return to_json_dict(
        finish_layout(
            fig,
            kind="wheel-fit",
            title=f"Harmonic model of {name}: A = C·Ω²" + ("·Π|G|" if modes else ""),
            meta={
                "units": {"x": "rpm", "y": peak_unit(unit)},
                "x_log": False,
                "y_log": True,
                "component": name,
                "dynamics_result_id": result_id,
            },
            width=None,
            height=None,
        )
    )


def evaluate_figure(
    data: ResultData,
    *,
    summary: dict[str, Any],
    result_id: str,
    axis: str | None,
    view: str | None,
    max_points: int,
) -> dict[str, Any]:
    """The figure of a ``dynamics_evaluate`` result: one output (``view``, default the first computed) of
    every axis or of ``axis``."""
    outputs = list(summary.get("outputs", list(data.tables)))
    chosen = view or outputs[0]
    if chosen not in data.tables:
        raise ValueError(f"view={view!r}: this result has {', '.join(outputs)}")
    names = list(data.channels)
    if axis is not None and axis not in names:
        raise ValueError(f"component={axis!r} is not one of the evaluated axes {', '.join(names)}")
    index = [names.index(axis)] if axis is not None else list(range(len(names)))
    meta = {"dynamics_result_id": result_id, "view": chosen}
    title_axes = axis if axis is not None else ", ".join(names)
    if chosen == "time_series":
        t = np.asarray(data.axes["time_s"].values, dtype=np.float64)
        values = np.asarray(data.table("time_series").array("value").data, dtype=np.float64)[index]
        fs = float(summary["axes"][index[0]]["time_series"]["fs_hz"])
        fig = timeseries_figure(
            values,
            fs,
            t0_s=float(t[0]) if t.size else 0.0,
            units=[data.channel_units[i] for i in index],
            channel_names=[names[i] for i in index],
            max_points=max_points,
            title=f"Evaluated time series: {title_axes}",
            extra_meta=meta,
        )
        return to_json_dict(fig)
    if chosen == "spectrum":
        freq = np.asarray(data.axes["freq_hz"].values, dtype=np.float64)
        values = np.asarray(data.table("spectrum").array("value").data, dtype=np.float64)[index]
        quantity = str(summary["axes"][index[0]]["spectrum"]["quantity"])
        positive = freq > 0
        fig = spectrum_figure_from_arrays(
            freq[positive],
            np.where(np.isfinite(values), values, 0.0)[:, positive],
            quantity=quantity,  # type: ignore[arg-type]
            unit=[data.channel_units[i] for i in index],
            channel_names=[names[i] for i in index],
            max_points=max_points,
            title=f"Evaluated spectrum: {title_axes}",
            extra_meta=meta,
        )
        return to_json_dict(fig)
    table = data.table("lines")
    channel = table.array("channel").data.astype(str)
    series = []
    for i in index:
        mine = channel == names[i]
        series.append(
            LineSeries(
                names[i],
                np.asarray(table.array("freq_hz").data, dtype=np.float64)[mine],
                np.asarray(table.array("amplitude").data, dtype=np.float64)[mine],
                data.channel_units[i],
                tuple(str(v) or None for v in table.array("label").data.astype(str)[mine]),
            )
        )
    kind = str(summary["axes"][index[0]]["lines"]["quantity"])
    fig = stem_figure(
        series,
        amplitude_kind="rms" if kind == "line_rms" else "0-p",
        title=f"Evaluated lines: {title_axes}",
        extra_meta=meta,
    )
    return to_json_dict(fig)
