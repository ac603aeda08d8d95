"""Campbell figure (dmhub.figures.campbell): whirl branches, rays and crossings against speed."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

from dmhub.figures.campbell import campbell_figure
from dmhub.science.dynamics.wheel import WheelStructure, campbell_diagram
from dmhub.science.timefreq import RPM_PER_RAD_S

WHEEL = WheelStructure(
    rotor_mass_kg=4.0,
    radial_stiffness_n_m=4.0 * (2 * math.pi * 400.0) ** 2,
    radial_damping_n_s_m=2 * 0.02 * 4.0 * 2 * math.pi * 400.0,
    i_rr_kg_m2=0.01,
    i_zz_kg_m2=0.018,
    rocking_stiffness_n_m_rad=0.01 * (2 * math.pi * 100.0) ** 2,
    rocking_damping_n_m_s_rad=2 * 0.03 * 0.01 * 2 * math.pi * 100.0,
)
SPEEDS = np.linspace(0.0, 6000.0, 301) / RPM_PER_RAD_S
HARMONICS = [1.0, 2.0, 3.0, 5.3]


def test_branches_rays_and_crossings(as_json: Any, by_role: Any) -> None:
    diagram = campbell_diagram(WHEEL, SPEEDS, HARMONICS)
    fig = as_json(campbell_figure(diagram, ray_labels={5.3: "BPFO"}, visible_orders={"1N", "2N"}))
    layout = fig["layout"]
    assert layout["meta"]["kind"] == "campbell"
    assert layout["xaxis"]["title"]["text"] == "Speed [rpm]" and layout["xaxis"]["type"] == "linear"
    assert layout["yaxis"]["title"]["text"] == "Frequency [Hz]" and layout["yaxis"]["type"] == "linear"

    whirl = by_role(fig, "whirl")
    assert [t["meta"]["branch"] for t in whirl] == ["forward", "backward"]
    np.testing.assert_allclose(whirl[0]["x"], SPEEDS * RPM_PER_RAD_S, rtol=1e-15)
    np.testing.assert_allclose(whirl[0]["y"], diagram.forward_hz, rtol=1e-15)
    # identity of eq. V-9: ω_f·ω_b = k_θ/I_rr at every speed
    prod = np.array(whirl[0]["y"]) * np.array(whirl[1]["y"]) * (2 * math.pi) ** 2
    np.testing.assert_allclose(prod, WHEEL.rocking_freq_rad_s**2, rtol=1e-12)
    (radial,) = by_role(fig, "radial-mode")
    assert radial["y"] == [pytest.approx(400.0)] * 2

    rays = by_role(fig, "order-line")
    assert [t["name"] for t in rays] == ["1N", "2N", "3N", "BPFO"]
    assert [t["visible"] for t in rays] == [True, True, "legendonly", "legendonly"]
    for t in rays:
        np.testing.assert_allclose(t["y"], t["meta"]["order"] * np.array(t["x"]) / 60.0, rtol=1e-12)
        assert max(t["y"]) <= layout["yaxis"]["range"][1] + 1e-9

    (crossings,) = by_role(fig, "crossing")
    top = layout["yaxis"]["range"][1]
    expected = [
        c
        for c in diagram.crossings
        if SPEEDS[0] <= c.speed_closed_form_rad_s <= SPEEDS[-1] and c.freq_hz <= top
    ]
    assert crossings["meta"]["count"] == len(expected) == len(crossings["x"]) > 0
    for x, y, (label, branch), c in zip(
        crossings["x"], crossings["y"], crossings["customdata"], expected, strict=True
    ):
        assert x == pytest.approx(c.speed_closed_form_rad_s * RPM_PER_RAD_S, rel=1e-12)
        assert y == pytest.approx(c.h * x / 60.0, rel=1e-12)  # on its ray
        assert branch == c.branch
        assert label == ("BPFO" if c.h == 5.3 else f"{c.h:g}N")
    backward_1n = next(c for c in layout["meta"]["crossings"] if c["h"] == 1.0 and c["branch"] == "backward")
    w0 = WHEEL.rocking_freq_rad_s
    assert backward_1n["speed"] == pytest.approx(
        w0 / math.sqrt(1.0 * (1.0 + WHEEL.inertia_ratio)) * RPM_PER_RAD_S, rel=1e-12
    )


def test_speed_in_hz_and_no_radial(as_json: Any, by_role: Any) -> None:
    diagram = campbell_diagram(WHEEL, SPEEDS, [2.0])
    fig = as_json(campbell_figure(diagram, speed_unit="Hz", show_radial=False, freq_max_hz=300.0))
    assert fig["layout"]["xaxis"]["title"]["text"] == "Rotation frequency [Hz]"
    assert by_role(fig, "radial-mode") == []
    (ray,) = by_role(fig, "order-line")
    np.testing.assert_allclose(ray["y"], 2.0 * np.array(ray["x"]), rtol=1e-12)  # f = h·n with n in Hz
    assert all(c["branch"] != "radial" for c in fig["layout"]["meta"]["crossings"])
    with pytest.raises(ValueError, match="freq_max_hz"):
        campbell_figure(diagram, freq_max_hz=-1.0)
