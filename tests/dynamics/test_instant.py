"""The instant dynamics evaluations through the API, each against closed forms written out here: bearing
frequencies and the static mass matrix of an equipment, whirl and the Campbell crossing speeds, the isolator,
the cryocooler residual force, the stepper lines, and representation evaluation — with their 422s and
supplier isolation."""

from __future__ import annotations

import math
from typing import Any

import numpy as np
import pytest

from dmhub.science.dynamics.representations import WheelAnalyticalModel
from tests.dynamics.conftest import World

RPM = 2 * math.pi / 60
STRUCTURE = {
    "rotor_mass_kg": 3.2,
    "radial_stiffness_n_m": 2.0e7,
    "radial_damping_n_s_m": 350.0,
    "i_rr_kg_m2": 0.011,
    "i_zz_kg_m2": 0.0195,
    "rocking_stiffness_n_m_rad": 9.0e3,
    "rocking_damping_n_m_s_rad": 0.6,
}
WHEEL = {
    "kind": "reaction_wheel",
    "name": "RW with bearing",
    "mass_properties": {
        "mass_kg": 5.2,
        "cg_m": [0.01, -0.02, 0.061],
        "inertia_kgm2": [[0.041, 0.001, 0.0], [0.001, 0.043, -0.002], [0.0, -0.002, 0.06]],
        "inertia_about": "cg",
    },
    "properties": {
        "kind": "wheel",
        "speed_min_rpm": -6000,
        "speed_max_rpm": 6000,
        "bearing": {
            "ball_diameter_m": 0.00635,
            "pitch_diameter_m": 0.0385,
            "contact_angle_deg": 15,
            "ball_count": 12,
            "rotating_ring": "inner",
        },
    },
}


def _error_locs(r: Any) -> list[list[Any]]:
    assert r.status_code == 422, r.text
    assert r.headers["content-type"].startswith("application/problem+json")
    return [e["loc"] for e in r.json()["errors"]]


@pytest.fixture(scope="module")
def wheel(world: World) -> str:
    r = world.a.post(f"{world.base}/equipment", json=WHEEL)
    assert r.status_code == 201, r.text
    return str(r.json()["id"])


# --- equipment ----------------------------------------------------------------------------------------------


def test_bearing_frequencies_of_the_equipment(world: World, wheel: str) -> None:
    r = world.a.get(
        f"{world.base}/equipment/{wheel}/dynamics/bearing-frequencies", params={"speed_rpm": -3000}
    )
    assert r.status_code == 200, r.text
    body = r.json()
    n = 50.0  # |−3000 rpm|
    gamma = 0.00635 * math.cos(math.radians(15)) / 0.0385
    ftf = (1 - gamma) / 2 * n
    bsf = 0.0385 / (2 * 0.00635) * (1 - gamma**2) * n
    expected = {
        "cage": ftf,
        "ball_spin": bsf,
        "ball_defect": 2 * bsf,
        "outer_race": 12 * ftf,
        "inner_race": 12 * (n - ftf),
    }
    got = {line["name"]: line["freq_hz"] for line in body["lines"]}
    assert got == pytest.approx(expected, rel=1e-12)
    assert body["gamma"] == pytest.approx(gamma, rel=1e-12) and body["shaft_hz"] == n
    assert {line["name"]: line["order"] for line in body["lines"]} == pytest.approx(
        {k: v / n for k, v in expected.items()}
    )
    outer = world.a.get(
        f"{world.base}/equipment/{wheel}/dynamics/bearing-frequencies",
        params={"speed_rpm": 3000, "rotating_ring": "outer"},
    ).json()
    assert next(x["freq_hz"] for x in outer["lines"] if x["name"] == "cage") == pytest.approx(
        (1 + gamma) / 2 * n
    )
    bare = world.a.post(
        f"{world.base}/equipment", json={"kind": "reaction_wheel", "name": "no bearing"}
    ).json()
    r = world.a.get(
        f"{world.base}/equipment/{bare['id']}/dynamics/bearing-frequencies", params={"speed_rpm": 3000}
    )
    assert _error_locs(r) == [["path", "equipment_id"]]
    r = world.a.get(f"{world.base}/equipment/{wheel}/dynamics/bearing-frequencies", params={"speed_rpm": 0})
    assert _error_locs(r) == [["query", "speed_rpm"]]
    b = world.clients["supplier_b"]
    assert (
        b.get(
            f"{world.base}/equipment/{wheel}/dynamics/bearing-frequencies", params={"speed_rpm": 3000}
        ).status_code
        == 404
    )


def test_static_mass_matrix_is_eq_II_1_38(world: World, wheel: str) -> None:
    r = world.a.get(f"{world.base}/equipment/{wheel}/dynamics/static-mass-matrix")
    assert r.status_code == 200, r.text
    body = r.json()
    m = 5.2
    x, y, z = 0.01, -0.02, 0.061
    tensor_cg = np.array(WHEEL["mass_properties"]["inertia_kgm2"])  # type: ignore[index]
    r_c = np.array([x, y, z])
    inertia = tensor_cg + m * (r_c @ r_c * np.eye(3) - np.outer(r_c, r_c))  # about the reference point
    expected = np.array(
        [
            [m, 0, 0, 0, m * z, -m * y],
            [0, m, 0, -m * z, 0, m * x],
            [0, 0, m, m * y, -m * x, 0],
            [0, -m * z, m * y, *inertia[0]],
            [m * z, 0, -m * x, *inertia[1]],
            [-m * y, m * x, 0, *inertia[2]],
        ]
    )
    np.testing.assert_allclose(np.array(body["matrix"]), expected, rtol=1e-14, atol=1e-15)
    assert body["row_units"] == ["N", "N", "N", "N m", "N m", "N m"]
    bare = world.a.post(f"{world.base}/equipment", json={"kind": "cryocooler", "name": "no mass"}).json()
    assert _error_locs(world.a.get(f"{world.base}/equipment/{bare['id']}/dynamics/static-mass-matrix")) == [
        ["path", "equipment_id"]
    ]


# --- wheel structure ----------------------------------------------------------------------------------------


def test_whirl_identities(world: World) -> None:
    speeds = [0.0, 1000.0, 3500.0, 6000.0]
    r = world.a.post(f"{world.base}/dynamics/whirl", json={"structure": STRUCTURE, "speeds_rpm": speeds})
    assert r.status_code == 200, r.text
    body = r.json()
    k_over_i = STRUCTURE["rocking_stiffness_n_m_rad"] / STRUCTURE["i_rr_kg_m2"]
    ratio = STRUCTURE["i_zz_kg_m2"] / STRUCTURE["i_rr_kg_m2"]
    wf = 2 * math.pi * np.array(body["forward_hz"])
    wb = 2 * math.pi * np.array(body["backward_hz"])
    np.testing.assert_allclose(wf * wb, k_over_i, rtol=1e-12)
    np.testing.assert_allclose(wf - wb, np.array(speeds) * RPM * ratio, rtol=1e-12, atol=1e-9)
    assert body["rocking_freq_at_rest_hz"] == pytest.approx(math.sqrt(k_over_i) / (2 * math.pi))
    r = world.a.post(f"{world.base}/dynamics/whirl", json={"structure": STRUCTURE, "speeds_rpm": [100, -5]})
    assert _error_locs(r) == [["body", "speeds_rpm", 1]]
    # issue #15 (fuzzing): false was read as 0 rpm; a number is required
    r = world.a.post(f"{world.base}/dynamics/whirl", json={"structure": STRUCTURE, "speeds_rpm": [False]})
    assert _error_locs(r) == [["body", "speeds_rpm", 0]]
    # at the extremes of the physical bounds every number is finite (never null)
    extreme = {**STRUCTURE, "i_rr_kg_m2": 1e-12, "i_zz_kg_m2": 1e6, "rocking_stiffness_n_m_rad": 1e15}
    r = world.a.post(f"{world.base}/dynamics/whirl", json={"structure": extreme, "speeds_rpm": [0, 1e6]})
    assert r.status_code == 200, r.text
    numbers = [v for v in r.json().values() if not isinstance(v, str)]
    flat = [x for v in numbers for x in (v if isinstance(v, list) else [v])]
    assert all(isinstance(x, float) and math.isfinite(x) for x in flat)


def test_campbell_crossing_speeds_are_the_closed_forms(world: World) -> None:
    harmonics = [0.5, 1.0, 2.0, 3.3]
    r = world.a.post(
        f"{world.base}/dynamics/campbell",
        json={"structure": STRUCTURE, "speed_max_rpm": 12000, "n_speeds": 1201, "harmonics": harmonics},
    )
    assert r.status_code == 200, r.text
    body = r.json()
    w0 = math.sqrt(STRUCTURE["rocking_stiffness_n_m_rad"] / STRUCTURE["i_rr_kg_m2"])
    wr = math.sqrt(STRUCTURE["radial_stiffness_n_m"] / STRUCTURE["rotor_mass_kg"])
    ratio = STRUCTURE["i_zz_kg_m2"] / STRUCTURE["i_rr_kg_m2"]  # 1.77: h = 2 and 3.3 also cross forward
    expected: dict[tuple[float, str], float] = {}
    for h in harmonics:
        expected[(h, "backward")] = w0 / math.sqrt(h * (h + ratio))
        if h > ratio:
            expected[(h, "forward")] = w0 / math.sqrt(h * (h - ratio))
        expected[(h, "radial")] = wr / h
    got = {(c["h"], c["branch"]): c for c in body["crossings"]}
    assert set(got) == set(expected)
    for key, speed in expected.items():
        c = got[key]
        assert c["speed_rad_s"] == pytest.approx(speed, rel=1e-13)
        assert c["speed_rpm"] == pytest.approx(speed / RPM, rel=1e-13)
        assert c["freq_hz"] == pytest.approx(key[0] * speed / (2 * math.pi), rel=1e-13)
        assert c["in_range"] == (speed / RPM <= 12000)
        if c["in_range"]:
            # the ray meets the branch there: the grid root agrees with the closed form
            assert c["speed_numerical_rpm"] == pytest.approx(c["speed_rpm"], rel=1e-9)
    figure = body["figure"]
    assert figure["layout"]["meta"]["kind"] == "campbell"
    crossing_trace = next(t for t in figure["data"] if t["meta"]["role"] == "crossing")
    assert crossing_trace["meta"]["count"] == sum(
        1
        for c in body["crossings"]
        if c["in_range"] and c["freq_hz"] <= figure["layout"]["yaxis"]["range"][1]
    )
    r = world.a.post(
        f"{world.base}/dynamics/campbell",
        json={"structure": {**STRUCTURE, "i_zz_kg_m2": 0}, "speed_max_rpm": 100},
    )
    assert _error_locs(r) == [["body", "structure", "i_zz_kg_m2"]]
    r = world.a.post(
        f"{world.base}/dynamics/campbell",
        json={"structure": STRUCTURE, "speed_min_rpm": 500, "speed_max_rpm": 100},
    )
    assert "must be below speed_max_rpm" in r.json()["errors"][0]["msg"]


# --- isolator, cryocooler, stepper --------------------------------------------------------------------------


def test_isolator_curve_lines_and_gyro_sum(world: World) -> None:
    r = world.a.post(
        f"{world.base}/dynamics/isolator",
        json={
            "natural_freq_hz": 60.0,
            "damping_ratio": 0.1,
            "f_min_hz": 1.0,
            "f_max_hz": 1000.0,
            "n_points": 301,
            "lines": [{"freq_hz": 155.0, "amplitude_n": 0.02}],
            "gyro_sum": {"amplitudes_n": [1.0, 1.0, 1.0], "spin_axes": [[1, 0, 0], [0, 1, 0], [0, 0, 1]]},
        },
    )
    assert r.status_code == 200, r.text
    body = r.json()
    ratio = np.array(body["freq_hz"]) / 60.0
    expected = np.sqrt((1 + (0.2 * ratio) ** 2) / ((1 - ratio**2) ** 2 + (0.2 * ratio) ** 2))
    np.testing.assert_allclose(body["transmissibility"], expected, rtol=1e-13)
    rp = math.sqrt((math.sqrt(1 + 8 * 0.01) - 1) / (4 * 0.01))  # the true peak of |T|, below ω_n
    assert body["peak_freq_hz"] == pytest.approx(60.0 * rp, rel=1e-12)
    assert body["displacement_peak_freq_hz"] == pytest.approx(60.0 * math.sqrt(1 - 2 * 0.01), rel=1e-12)
    r155 = 155.0 / 60.0
    gain = math.sqrt((1 + (0.2 * r155) ** 2) / ((1 - r155**2) ** 2 + (0.2 * r155) ** 2))
    assert body["lines"][0]["output_amplitude_n"] == pytest.approx(0.02 * gain, rel=1e-13)
    # three orthogonal gyros: any one axis sees at most 2×, the vector sum √6× one gyro
    assert body["gyro_sum"]["axis_ratio_to_single"] == pytest.approx([2.0, 2.0, 2.0], rel=1e-9)
    assert body["gyro_sum"]["ratio_to_single"] == pytest.approx(math.sqrt(6), rel=1e-6)
    physical = world.a.post(
        f"{world.base}/dynamics/isolator",
        json={
            "mass_kg": 0.8,
            "stiffness_n_m": 0.8 * (2 * math.pi * 60) ** 2,
            "damping_n_s_m": 0.2 * 0.8 * 2 * math.pi * 60,
            "n_points": 301,
        },
    ).json()
    assert physical["natural_freq_hz"] == pytest.approx(60.0) and physical["damping_ratio"] == pytest.approx(
        0.1
    )
    np.testing.assert_allclose(physical["transmissibility"], expected, rtol=1e-9)
    r = world.a.post(f"{world.base}/dynamics/isolator", json={"natural_freq_hz": 60.0, "damping_ratio": 1.5})
    assert _error_locs(r) == [["body", "damping_ratio"]]
    r = world.a.post(f"{world.base}/dynamics/isolator", json={"natural_freq_hz": 60.0, "mass_kg": 1.0})
    assert "give natural_freq_hz and damping_ratio, or" in r.json()["errors"][0]["msg"]


def test_cryocooler_residual_force_closed_form(world: World) -> None:
    body = {
        "drive_freq_hz": 50.0,
        "mass_kg": 0.5,
        "damping_n_s_m": 20.0,
        "stiffness_n_m": 4e4,
        "force_amplitude_n": 30.0,
        "delta_mass_kg": 0.01,
        "delta_force_n": 0.2,
    }
    r = world.a.post(f"{world.base}/dynamics/cryocooler", json=body)
    assert r.status_code == 200, r.text
    out = r.json()
    w = 2 * math.pi * 50.0

    def base_force(sign: float) -> complex:
        m, f = 0.5 + sign * 0.005, 30.0 + sign * 0.1
        return w**2 * m * (-1j * f / (4e4 - m * w**2 + 1j * w * 20.0))

    residual = abs(base_force(1) - base_force(-1))
    assert out["closed_form"]["residual_amplitude_n"] == pytest.approx(residual, rel=1e-12)
    assert [line["freq_hz"] for line in out["lines"]["lines"]] == [50.0]
    assert out["lines"]["lines"][0]["amplitude"] == pytest.approx(residual, rel=1e-12)
    assert out["lines"]["unit"] == "N 0-p" and out["representation"]["kind"] == "cryocooler_opposed_pair"
    cubic = world.a.post(
        f"{world.base}/dynamics/cryocooler", json={**body, "cubic_stiffness_n_m3": 1e9, "n_harmonics": 5}
    ).json()
    assert [line["label"] for line in cubic["lines"]["lines"]] == ["1f", "3f", "5f"]
    r = world.a.post(f"{world.base}/dynamics/cryocooler", json={**body, "delta_mass_kg": 2.0})
    assert _error_locs(r) == [["body", "delta_mass_kg"]]
    r = world.a.post(f"{world.base}/dynamics/cryocooler", json={**body, "mass_kg": -1})
    assert _error_locs(r) == [["body", "mass_kg"]]
    # issue #15 (fuzzing): without a drive force the cancellation ratio is undefined: null, as documented
    # (it was NaN, serialised as null against a schema of numbers)
    r = world.a.post(
        f"{world.base}/dynamics/cryocooler", json={**body, "force_amplitude_n": 0.0, "delta_force_n": 0.0}
    )
    assert r.status_code == 200, r.text
    closed = r.json()["closed_form"]
    assert closed["cancellation_ratio"] is None
    assert all(
        isinstance(v, float) and math.isfinite(v) for k, v in closed.items() if k != "cancellation_ratio"
    )
    schema = world.app.openapi()["components"]["schemas"]["CryocoolerRead"]["properties"]["closed_form"]
    assert {"type": "null"} in schema["additionalProperties"]["anyOf"]
    # a boolean is not a number (pydantic would read false as 0.0)
    r = world.a.post(f"{world.base}/dynamics/cryocooler", json={**body, "cubic_stiffness_n_m3": False})
    assert _error_locs(r) == [["body", "cubic_stiffness_n_m3"]]
    r = world.a.post(f"{world.base}/dynamics/cryocooler", json={**body, "quadratic_stiffness_n_m2": True})
    assert _error_locs(r) == [["body", "quadratic_stiffness_n_m2"]]


def test_stepper_waveform_and_lines_at_pulse_rate_multiples(world: World) -> None:
    body = {
        "pulse_rate_hz": 1 / 0.0156,
        "pulse_width_s": 0.0156,
        "motor_model": "magnetic_spring",
        "motor_inertia_kg_m2": 2e-5,
        "load_inertia_kg_m2": 5.0,
        "gear_stiffness_n_m_rad": 5e4,
        "gear_damping_n_m_s_rad": 60.0,
        "gear_ratio": 100.0,
        "motor_damping_n_m_s_rad": 2e-3,
        "step_angle_rad": math.radians(1.8),
        "energized_stiffness_n_m_rad": 2.0,
        "detent_stiffness_n_m_rad": 2.0,
        "settle_s": 4.0,
        "fs_hz": 3000.0,
        "duration_s": 2.0,
        "f_max_hz": 250.0,
        "max_points": 1000,
    }
    r = world.a.post(f"{world.base}/dynamics/stepper", json=body)
    assert r.status_code == 200, r.text
    out = r.json()
    freqs = [line["freq_hz"] for line in out["lines"]["lines"]]
    assert freqs == pytest.approx([64.1026, 128.2051, 192.3077], rel=1e-5)  # 64 / 128 / 193 Hz of §10.4
    amplitudes = [line["amplitude"] for line in out["lines"]["lines"]]
    assert amplitudes == sorted(amplitudes, reverse=True) and out["lines"]["unit"] == "N m 0-p"
    wave = out["waveform"]
    assert wave["n_samples"] == 6000 and wave["decimated"] and len(wave["value"]) <= 1000
    assert out["gear_torsion_freq_hz"] == pytest.approx(math.sqrt(5e4 / 5.0) / (2 * math.pi))
    r = world.a.post(f"{world.base}/dynamics/stepper", json={**body, "pulse_width_s": 0.02})
    assert _error_locs(r) == [["body", "pulse_width_s"]]
    r = world.a.post(f"{world.base}/dynamics/stepper", json={**body, "step_angle_rad": 0.0})
    assert _error_locs(r) == [["body", "step_angle_rad"]]
    # issue #15 (fuzzing): a pulse rate of 5e-324 Hz made f_max/rate infinite, an OverflowError (500)
    r = world.a.post(
        f"{world.base}/dynamics/stepper", json={**body, "pulse_rate_hz": 5e-324, "pulse_width_s": 1e-3}
    )
    assert r.status_code == 422 and _error_locs(r) == [["body", "f_max_hz"]], r.text
    # every frequency, inertia and stiffness is physically bounded: a 422 naming it, before any work
    for field, value in (("fs_hz", 1e300), ("motor_inertia_kg_m2", 1e300), ("gear_stiffness_n_m_rad", 1e300)):
        r = world.a.post(f"{world.base}/dynamics/stepper", json={**body, field: value})
        assert r.status_code == 422 and _error_locs(r) == [["body", field]], (field, r.text)


# --- representations ----------------------------------------------------------------------------------------


def test_evaluate_any_representation(world: World) -> None:
    model = WheelAnalyticalModel(
        axis="Mx", unit="N m", **STRUCTURE, h=(1.0, 2.0), coefficient=(4e-7, 4e-8), phase_rad=(0.0, 1.0)
    )
    r = world.a.post(
        f"{world.base}/dynamics/evaluate",
        json={
            "representation": model.to_dict(),
            "output": "lines",
            "speed_rpm": 3000,
            "quantity": "line_rms",
        },
    )
    assert r.status_code == 200, r.text
    body = r.json()
    direct = model.to_lines(quantity="line_rms", speed_rad_s=3000 * RPM)
    assert [x["amplitude"] for x in body["lines"]["lines"]] == pytest.approx(
        list(direct.amplitude), rel=1e-14
    )
    assert body["kind"] == "wheel_analytical_model" and body["lines"]["unit"] == "N m rms"
    spectrum = world.a.post(
        f"{world.base}/dynamics/evaluate",
        json={
            "representation": model.to_dict(),
            "output": "spectrum",
            "speed_rpm": 3000,
            "delta_f_hz": 0.5,
            "n_bins": 400,
        },
    ).json()["spectrum"]
    assert spectrum["quantity"] == "narrowband_rms" and np.count_nonzero(spectrum["value"]) == 2
    series = world.a.post(
        f"{world.base}/dynamics/evaluate",
        json={
            "representation": model.to_dict(),
            "output": "time_series",
            "speed_rpm": 3000,
            "fs_hz": 2000,
            "duration_s": 0.5,
        },
    ).json()["time_series"]
    assert series["n_samples"] == 1000 and series["phase_source"] == "given"
    core = {"kind": "harmonic_model", "axis": "Fx", "unit": "N", "h": [1.0], "coefficient": [2.5e-6]}
    lines = world.a.post(
        f"{world.base}/dynamics/evaluate", json={"representation": core, "speed_rpm": 3000}
    ).json()["lines"]["lines"]
    assert lines[0]["amplitude"] == pytest.approx(2.5e-6 * (3000 * RPM) ** 2, rel=1e-14)
    # 422s name the field of the representation, or of the request
    bad = {**model.to_dict(), "rocking_damping_n_m_s_rad": -1.0}
    r = world.a.post(f"{world.base}/dynamics/evaluate", json={"representation": bad, "speed_rpm": 3000})
    assert _error_locs(r) == [["body", "representation", "rocking_damping_n_m_s_rad"]]
    missing = {k: v for k, v in model.to_dict().items() if k != "i_rr_kg_m2"}
    r = world.a.post(f"{world.base}/dynamics/evaluate", json={"representation": missing, "speed_rpm": 3000})
    assert _error_locs(r) == [["body", "representation", "i_rr_kg_m2"]]
    r = world.a.post(f"{world.base}/dynamics/evaluate", json={"representation": {"kind": "gyro"}})
    assert _error_locs(r) == [["body", "representation", "kind"]]
    r = world.a.post(f"{world.base}/dynamics/evaluate", json={"representation": model.to_dict()})
    assert _error_locs(r) == [["body", "speed_rpm"]]
    r = world.a.post(
        f"{world.base}/dynamics/evaluate",
        json={
            "representation": model.to_dict(),
            "output": "spectrum",
            "speed_rpm": 3000,
            "quantity": "psd",
            "delta_f_hz": 1,
        },
    )
    assert _error_locs(r) == [["body", "quantity"]] and "no psd" in r.json()["errors"][0]["msg"]
    r = world.a.post(
        f"{world.base}/dynamics/evaluate",
        json={
            "representation": model.to_dict(),
            "output": "time_series",
            "speed_rpm": 3000,
            "fs_hz": 100,
            "duration_s": 1,
        },
    )
    assert _error_locs(r) == [["body"]] and "Nyquist" in r.json()["errors"][0]["msg"]


@pytest.mark.parametrize(
    ("change", "loc"),
    [
        ({"speed_max_rpm": 5e-324}, ["body"]),  # the rpm → rad/s grid was not strictly increasing
        ({"speed_min_rpm": 0.9999999999999999, "speed_max_rpm": 1.0}, ["body"]),
        ({"speed_max_rpm": 1e308}, ["body", "speed_max_rpm"]),  # whirl frequencies overflowed to inf
        ({"structure": {**STRUCTURE, "rotor_mass_kg": 5e-324}}, ["body", "structure", "rotor_mass_kg"]),
        ({"structure": {**STRUCTURE, "i_rr_kg_m2": 5e-324}}, ["body", "structure", "i_rr_kg_m2"]),
        ({"harmonics": [5e-324]}, ["body", "harmonics", 0]),
    ],
)
def test_campbell_of_tiny_or_degenerate_inputs_is_a_422_naming_the_parameter(
    world: World, change: dict[str, Any], loc: list[Any]
) -> None:
    """Issue #15: these were ValueErrors of the science (a 500)."""
    body = {"structure": STRUCTURE, "speed_max_rpm": 6000.0, **change}
    r = world.a.post(f"{world.base}/dynamics/campbell", json=body)
    assert r.status_code == 422, r.text
    assert r.json()["errors"][0]["loc"] == loc
