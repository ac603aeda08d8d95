"""Figures of the dynamics results (``GET …/dynamics/results/{id}/figure``), built from the stored arrays.

* ``gyro_validity``: the E_s heatmap per β with the validity contour of
  :func:`dmhub.figures.gyro.validity_figure` (the stored map is turned back into a
  :class:`~dmhub.science.dynamics.gyro.ValidityMap`).
* ``wheel_fit``: for one component, the 0-p amplitudes of every identified harmonic at the speeds used
  (markers) and the fitted C_i·Ω² (lines) against speed [rpm], log amplitude axis — how well the
  Ω² law holds, and where mode crossings were left out.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import plotly.graph_objects as go  # type: ignore[import-untyped]

from dmhub.analyses.results import ResultData
from dmhub.figures import to_json_dict, validity_figure
from dmhub.figures.style import axis_title, channel_colour, finish_layout, peak_unit
from dmhub.science.dynamics.gyro import EtgParameters, ValidityMap

RPM_PER_RAD_S = 60.0 / (2.0 * math.pi)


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


def wheel_fit_figure(
    data: ResultData, *, summary: dict[str, Any], result_id: str, component: str | None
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
    grid = np.linspace(0.0, float(speeds.max()) if speeds.size else 1.0, 200)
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
                y=c * grid[1:] ** 2,
                mode="lines",
                name=f"{harmonic['label']}: C = {c:.4g} {harmonic['coefficient']['unit']}",
                legendgroup=harmonic["label"],
                line={"color": colour, "width": 1.8},
                hoverinfo="skip",
                meta={"role": "fit-curve", "h": h, "coefficient": c},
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
            title=f"Harmonic model of {name}: A = C·Ω²",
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
