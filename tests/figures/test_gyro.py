"""Validity map of Craig's solution (dmhub.figures.gyro): E_s heatmap per β with the 1 % contour."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

from dmhub.figures.gyro import validity_figure
from dmhub.science.dynamics.gyro import EtgParameters, ValidityMap

PHI_DEG = np.array([1.0, 5.0, 10.0, 15.0, 20.0])
FREQ = np.array([1.0, 2.0, 5.0, 10.0, 20.0])
BETA = np.array([0.0, math.pi / 4, math.pi / 2])


def _map() -> ValidityMap:
    """E_s ∝ φ₀²·f, scaled per β (largest at 45°, smallest at 90° as in TM-568), 1 % at 20° / 5 Hz for β=0."""
    phi = np.radians(PHI_DEG)
    base = (phi[:, None] / math.radians(20.0)) ** 2 * (FREQ[None, :] / 5.0)
    errors = np.stack([base, 4.0 * base, 0.5 * base])
    return ValidityMap(
        error_percent=errors,
        axis_angle_rad=BETA,
        amplitude_rad=phi,
        frequency_hz=FREQ,
        reference="memo",
        start="inertially_fixed",
        case_angles="eq_2_23",
        phase_rad=0.0,
        spin_rad_s=EtgParameters.table1().tuning_speed_rad_s,
        duration_s=2.0,
        sample_interval_s=1e-3,
        rtol=1e-10,
        parameters=EtgParameters.table1(),
    )


def test_panels_log_colour_and_contour(as_json: Any, by_role: Any) -> None:
    vmap = _map()
    fig = as_json(validity_figure(vmap))
    layout = fig["layout"]
    assert layout["meta"]["kind"] == "gyro-validity"
    assert layout["meta"]["units"] == {"x": "Hz", "y": "deg", "z": "%"}
    heats = by_role(fig, "heatmap")
    assert [round(h["meta"]["beta_deg"]) for h in heats] == [0, 45, 90]
    for h, errs in zip(heats, vmap.error_percent, strict=True):
        np.testing.assert_allclose(h["x"], FREQ)
        np.testing.assert_allclose(h["y"], PHI_DEG, rtol=1e-12)
        np.testing.assert_allclose(h["z"], np.log10(errs), atol=5e-5)  # colour is log10(E_s/1 %)
        np.testing.assert_allclose(h["customdata"], errs, rtol=1e-15)  # hover shows E_s in %
        assert h["coloraxis"] == "coloraxis"
    colorbar = layout["coloraxis"]["colorbar"]
    assert colorbar["title"]["text"] == "E_s [%]"
    assert dict(zip(colorbar["tickvals"], colorbar["ticktext"], strict=True))[0.0] == "1 %"
    contours = by_role(fig, "contour")
    assert len(contours) == 3
    assert all(c["contours"]["start"] == c["contours"]["end"] == 0.0 for c in contours)
    assert contours[0]["name"] == "E_s = 1 %" and [c["showlegend"] for c in contours] == [True, False, False]
    assert (
        layout["xaxis"]["title"]["text"] == "Frequency [Hz]"
        and layout["yaxis"]["title"]["text"] == "Amplitude φ₀ [deg]"
    )
    assert layout["xaxis3"]["title"]["text"] == "Frequency [Hz]"
    panels = layout["meta"]["panels"]
    for p, errs in zip(panels, vmap.error_percent, strict=True):
        assert p["valid_fraction"] == pytest.approx(float(np.mean(errs < 1.0)))
    assert panels[1]["valid_fraction"] < panels[0]["valid_fraction"] < panels[2]["valid_fraction"]


def test_single_panel_other_level_and_validation(as_json: Any, by_role: Any) -> None:
    fig = as_json(validity_figure(_map(), axis_angle_indices=[2], limit_percent=0.1, x_log=True))
    assert len(by_role(fig, "heatmap")) == 1
    (contour,) = by_role(fig, "contour")
    assert contour["contours"]["start"] == pytest.approx(-1.0)
    assert fig["layout"]["xaxis"]["type"] == "log"
    with pytest.raises(ValueError, match="axis_angle_indices"):
        validity_figure(_map(), axis_angle_indices=[3])
    with pytest.raises(ValueError, match="limit_percent"):
        validity_figure(_map(), limit_percent=0.0)
