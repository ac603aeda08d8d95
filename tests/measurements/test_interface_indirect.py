"""Indirect methods at ingest (spring-suspended table §7.2.2.1, air-bearing table §7.2.2.2) and the
campaign set-up's sensitivities as the default for voltage channels, through the API."""

from __future__ import annotations

import numpy as np
import pytest

from dmhub.measurements import interface
from dmhub.science import sensors
from tests.equipment.test_equipment_api import WHEEL
from tests.measurements.test_interface import canonical_data, npz_bytes, upload

TABLE = {
    "mass_kg": 38.0,
    "cg_m": [0.01, -0.02, -0.12],
    "inertia_kgm2": [[1.9, 0.05, -0.02], [0.05, 2.3, 0.03], [-0.02, 0.03, 3.1]],
    "inertia_about": "cg",
}
ACC_NAMES = ["Ax", "Ay", "Az", "alpha_x", "alpha_y", "alpha_z"]
ACC_UNITS = ["m/s^2"] * 3 + ["rad/s^2"] * 3


def mass_matrix_ii_1_38(props: dict) -> np.ndarray:
    """Eq. II.1-38 written out, from mass properties with the inertia tensor about the centre of mass."""
    m = props["mass_kg"]
    x, y, z = props["cg_m"]
    c = np.array([x, y, z])
    tensor = np.array(props["inertia_kgm2"], dtype=float)
    if props["inertia_about"] == "cg":
        tensor = tensor + m * (c @ c * np.eye(3) - np.outer(c, c))
    return np.array(
        [
            [m, 0, 0, 0, m * z, -m * y],
            [0, m, 0, -m * z, 0, m * x],
            [0, 0, m, m * y, -m * x, 0],
            [0, -m * z, m * y, *tensor[0]],
            [m * z, 0, -m * x, *tensor[1]],
            [-m * y, m * x, 0, *tensor[2]],
        ]
    )


def derive(a, setup, rec_id: str, body: dict):  # type: ignore[no-untyped-def]
    return a.post(f"{setup.base}/recordings/{rec_id}/interface", json=body)


def assert_problem(r, field: str, needle: str) -> None:  # type: ignore[no-untyped-def]
    assert r.status_code == 422, r.text
    body = r.json()
    assert needle in body["detail"], body["detail"]
    assert any(e["loc"][-1] == field or field in e["loc"] for e in body["errors"]), body["errors"]


def spring_recording(a, setup, w: np.ndarray, total: np.ndarray) -> dict:  # type: ignore[no-untyped-def]
    acc = np.linalg.solve(total, w)  # A = (ᵀM + ᴰM)⁻¹ W
    return upload(a, setup, "table.npz", npz_bytes(ACC_NAMES, acc, 500.0, ACC_UNITS))


# ---------------------------------------------------------------------------------------------------
# spring-suspended table, eq. 7.2.2.1-2


def test_spring_table_gives_back_the_wrench(client_as, wheel_setup) -> None:  # type: ignore[no-untyped-def]
    rng = np.random.default_rng(21)
    n = 4000
    w = rng.normal(size=(6, n)) * np.array([1.0, 2.0, 0.5, 0.1, 0.2, 0.05])[:, None]
    total = mass_matrix_ii_1_38(TABLE) + mass_matrix_ii_1_38(WHEEL["mass_properties"])
    a = client_as("supplier_a")
    src = spring_recording(a, wheel_setup, w, total)
    r = derive(
        a,
        wheel_setup,
        src["id"],
        {"method": "spring_table", "acceleration_channels": ACC_NAMES, "table_mass_properties": TABLE},
    )
    assert r.status_code == 201, r.text
    out = r.json()
    assert [c["name"] for c in out["channels"]] == ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]
    got = canonical_data(a, wheel_setup, out["id"])
    np.testing.assert_allclose(got, w, rtol=1e-9, atol=1e-9 * np.abs(w).max())
    prov = out["provenance"]
    assert prov["software"].startswith("dmhub ")
    params = prov["parameters"]
    assert params["method"].startswith("eq. 7.2.2.1-2")
    assert params["table_mass_origin"] == "request"
    assert params["source_mass_origin"] == f"equipment {wheel_setup.equipment_id}"
    np.testing.assert_allclose(params["table_mass_matrix"], mass_matrix_ii_1_38(TABLE), rtol=1e-12)
    np.testing.assert_allclose(
        params["source_mass_matrix"], mass_matrix_ii_1_38(WHEEL["mass_properties"]), rtol=1e-12, atol=1e-15
    )


def test_spring_table_takes_the_table_from_the_campaign_setup(client_as, wheel_setup) -> None:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")
    setup = a.get(f"{wheel_setup.base}/campaigns/{wheel_setup.campaign_id}").json()["setup"]
    p = a.patch(
        f"{wheel_setup.base}/campaigns/{wheel_setup.campaign_id}",
        json={"setup": {**setup, "table_mass_properties": TABLE}},
    )
    assert p.status_code == 200, p.text
    assert p.json()["setup"]["table_mass_properties"]["mass_kg"] == 38.0
    rng = np.random.default_rng(5)
    w = rng.normal(size=(6, 1000))
    total = mass_matrix_ii_1_38(TABLE) + mass_matrix_ii_1_38(WHEEL["mass_properties"])
    src = spring_recording(a, wheel_setup, w, total)
    r = derive(a, wheel_setup, src["id"], {"method": "spring_table", "acceleration_channels": ACC_NAMES})
    assert r.status_code == 201, r.text
    assert r.json()["provenance"]["parameters"]["table_mass_origin"] == "campaign set-up"
    np.testing.assert_allclose(canonical_data(a, wheel_setup, r.json()["id"]), w, rtol=1e-9, atol=1e-9)


@pytest.mark.parametrize(
    ("names", "units", "needle"),
    [
        (["Fx", *ACC_NAMES[1:]], ["N", *ACC_UNITS[1:]], "'Fx' (A_x) is force in N, not an acceleration"),
        (ACC_NAMES, ["m/s^2"] * 6, "(alpha_x) is acceleration in m/s^2, not an acceleration in rad/s^2"),
    ],
)
def test_spring_table_refuses_channels_that_are_not_the_accelerations(  # type: ignore[no-untyped-def]
    client_as, wheel_setup, names, units, needle
) -> None:
    a = client_as("supplier_a")
    src = upload(a, wheel_setup, "bad.npz", npz_bytes(names, np.ones((6, 100)), 100.0, units))
    r = derive(
        a,
        wheel_setup,
        src["id"],
        {"method": "spring_table", "acceleration_channels": names, "table_mass_properties": TABLE},
    )
    assert_problem(r, "acceleration_channels", needle)


def test_spring_table_needs_the_table_mass(client_as, wheel_setup) -> None:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")
    src = upload(a, wheel_setup, "t.npz", npz_bytes(ACC_NAMES, np.ones((6, 100)), 100.0, ACC_UNITS))
    r = derive(a, wheel_setup, src["id"], {"method": "spring_table", "acceleration_channels": ACC_NAMES})
    assert_problem(r, "table_mass_properties", "table's mass properties")


def _run_of_equipment_without_mass(a, setup) -> str:  # type: ignore[no-untyped-def]
    bare = {k: v for k, v in WHEEL.items() if k != "mass_properties"}
    eq = a.post(f"{setup.base}/equipment", json={**bare, "name": "RW-no-mass", "serial": "SN-404"})
    assert eq.status_code == 201, eq.text
    camp = a.post(
        f"{setup.base}/equipment/{eq.json()['id']}/campaigns",
        json={"name": "air table", "date": "2026-11-03", "method": "air_bearing_2d"},
    )
    assert camp.status_code == 201, camp.text
    run = a.post(f"{setup.base}/campaigns/{camp.json()['id']}/runs", json={"name": "slew"})
    assert run.status_code == 201, run.text
    return str(run.json()["id"])


def test_missing_mass_properties_on_the_equipment(client_as, wheel_setup) -> None:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")
    run_id = _run_of_equipment_without_mass(a, wheel_setup)

    def up(names: list[str], units: list[str]) -> str:
        r = a.post(
            f"{wheel_setup.base}/runs/{run_id}/recordings",
            params={"filename": "x.npz"},
            content=npz_bytes(names, np.ones((len(names), 64)), 10.0, units),
        )
        assert r.status_code == 201, r.text
        return str(r.json()["id"])

    rec = up(ACC_NAMES, ACC_UNITS)
    body = {"method": "spring_table", "acceleration_channels": ACC_NAMES, "table_mass_properties": TABLE}
    assert_problem(
        derive(a, wheel_setup, rec, body), "source_mass_properties", "'RW-no-mass' has no mass_properties"
    )
    # The request may state the device's masses instead.
    r = derive(a, wheel_setup, rec, {**body, "source_mass_properties": WHEEL["mass_properties"]})
    assert r.status_code == 201, r.text
    assert r.json()["provenance"]["parameters"]["source_mass_origin"] == "request"

    rec = up(["dx"], ["m"])
    body = {"method": "air_bearing", "air_bearing_axes": [{"axis": "x", "channel": "dx", "slider_mass": 10}]}
    assert_problem(derive(a, wheel_setup, rec, body), "source_mass_properties", "has no mass_properties")
    axes = [{"axis": "x", "channel": "dx", "slider_mass": 10, "source_mass": 5.2}]
    assert derive(a, wheel_setup, rec, {**body, "air_bearing_axes": axes}).status_code == 201


# ---------------------------------------------------------------------------------------------------
# air-bearing table, eq. 7.2.2.2-3


def _h(f_hz: float, mass: float, damping: float, stiffness: float) -> complex:
    w = 2 * np.pi * f_hz
    return complex(-(w**2) * mass + 1j * w * damping + stiffness)


def _amplitude_phase(x: np.ndarray, bin_: int) -> tuple[float, float]:
    c = 2.0 / x.size * np.fft.rfft(x)[bin_]
    return float(abs(c)), float(np.angle(c))


FS, N = 20.0, 2000  # 100 s at 20 Hz: bins of 0.01 Hz


def test_air_bearing_one_axis_force_sine(client_as, wheel_setup) -> None:  # type: ignore[no-untyped-def]
    f0, amp, phase = 0.5, 1e-3, 0.7  # 0.5 Hz is bin 50: an integer number of periods in the record
    slider, damping, stiffness = 12.0, 0.3, 2.0
    m = WHEEL["mass_properties"]["mass_kg"] + slider  # ᴰM from the equipment + ᴬM
    t = np.arange(N) / FS
    x_c = amp * np.exp(1j * phase) / _h(f0, m, damping, stiffness)  # X = F / H
    x = np.abs(x_c) * np.cos(2 * np.pi * f0 * t + np.angle(x_c))
    a = client_as("supplier_a")
    src = upload(a, wheel_setup, "laser.npz", npz_bytes(["dx"], x[None, :], FS, ["m"]))
    body = {
        "method": "air_bearing",
        "air_bearing_axes": [
            {"axis": "x", "channel": "dx", "slider_mass": slider, "damping": damping, "stiffness": stiffness}
        ],
    }
    r = derive(a, wheel_setup, src["id"], body)
    assert r.status_code == 201, r.text
    out = r.json()
    assert [(c["name"], c["unit"]) for c in out["channels"]] == [("Fx", "N")]
    assert out["original_filename"].endswith("(interface Fx)")
    got = canonical_data(a, wheel_setup, out["id"])
    assert got.shape == (1, N)
    got_amp, got_phase = _amplitude_phase(got[0], int(f0 * N / FS))
    assert got_amp == pytest.approx(amp, rel=1e-6)
    assert got_phase == pytest.approx(phase, rel=1e-6)
    np.testing.assert_allclose(got[0], amp * np.cos(2 * np.pi * f0 * t + phase), atol=1e-9 * amp)
    params = out["provenance"]["parameters"]
    assert params["method"].startswith("eq. 7.2.2.2-3") and params["max_samples"] == 2**22
    assert params["axes"][0]["source_mass"] == WHEEL["mass_properties"]["mass_kg"]
    assert params["mass_matrix"] == [[m]]


def test_air_bearing_two_axes_x_and_rz(client_as, wheel_setup) -> None:  # type: ignore[no-untyped-def]
    """A 2-axis table measuring Fx and Mz; rz is listed first and the output is still Fx, Mz."""
    t = np.arange(N) / FS
    fx, ax, px = 0.25, 2e-3, -1.1
    fz, az, pz = 1.7, 5e-4, 2.4
    m_x = WHEEL["mass_properties"]["mass_kg"] + 12.0
    i_z = 0.06 + 0.8  # Izz about the reference (cg on the z axis) + slider inertia
    x_c = ax * np.exp(1j * px) / _h(fx, m_x, 0.0, 0.0)
    th_c = az * np.exp(1j * pz) / _h(fz, i_z, 0.05, 0.4)
    x = np.abs(x_c) * np.cos(2 * np.pi * fx * t + np.angle(x_c))
    th = np.abs(th_c) * np.cos(2 * np.pi * fz * t + np.angle(th_c))
    a = client_as("supplier_a")
    # the file states x in mm: stored in m
    src = upload(
        a,
        wheel_setup,
        "laser2.npz",
        npz_bytes(["dx", "theta_z"], np.vstack([x * 1e3, th]), FS, ["mm", "rad"]),
    )
    body = {
        "method": "air_bearing",
        "air_bearing_axes": [
            {"axis": "rz", "channel": "theta_z", "slider_mass": 0.8, "damping": 0.05, "stiffness": 0.4},
            {"axis": "x", "channel": "dx", "slider_mass": 12.0},
        ],
    }
    r = derive(a, wheel_setup, src["id"], body)
    assert r.status_code == 201, r.text
    out = r.json()
    assert [(c["name"], c["unit"]) for c in out["channels"]] == [("Fx", "N"), ("Mz", "N m")]
    got = canonical_data(a, wheel_setup, out["id"])
    for row, (f0, amp, phase) in enumerate([(fx, ax, px), (fz, az, pz)]):
        got_amp, got_phase = _amplitude_phase(got[row], round(f0 * N / FS))
        assert got_amp == pytest.approx(amp, rel=1e-6)
        assert got_phase == pytest.approx(phase, rel=1e-6)
    assert out["provenance"]["parameters"]["axes"][1]["source_mass"] == pytest.approx(0.06, rel=1e-12)


def test_air_bearing_record_too_long(client_as, wheel_setup, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    monkeypatch.setattr(interface, "AIR_BEARING_MAX_SAMPLES", 1000)
    a = client_as("supplier_a")
    src = upload(a, wheel_setup, "long.npz", npz_bytes(["dx"], np.zeros((1, 2000)), FS, ["m"]))
    body = {"method": "air_bearing", "air_bearing_axes": [{"axis": "x", "channel": "dx", "slider_mass": 1}]}
    assert_problem(derive(a, wheel_setup, src["id"], body), "method", "at most 1000 samples per channel")


@pytest.mark.parametrize(
    ("axes", "field", "needle"),
    [
        ([{"axis": "q", "channel": "dx", "slider_mass": 1}], "axis", "Input should be"),
        (
            [
                {"axis": "x", "channel": "dx", "slider_mass": 1},
                {"axis": "x", "channel": "dy", "slider_mass": 1},
            ],
            "air_bearing_axes",
            "axis 'x' given more than once",
        ),
        ([{"axis": "rz", "channel": "dx", "slider_mass": 1}], "air_bearing_axes", "not an angle in rad"),
        ([{"axis": "y", "channel": "acc", "slider_mass": 1}], "air_bearing_axes", "not a displacement in m"),
        ([{"axis": "y", "channel": "nope", "slider_mass": 1}], "air_bearing_axes", "'nope' is not in"),
    ],
)
def test_air_bearing_bad_axes(client_as, wheel_setup, axes, field, needle) -> None:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")
    src = upload(
        a, wheel_setup, "ab.npz", npz_bytes(["dx", "dy", "acc"], np.ones((3, 64)), FS, ["m", "m", "g"])
    )
    r = derive(a, wheel_setup, src["id"], {"method": "air_bearing", "air_bearing_axes": axes})
    assert r.status_code == 422, r.text
    errors = r.json()["errors"]
    assert any(field in map(str, e["loc"]) and needle in (e["msg"] + r.json()["detail"]) for e in errors), (
        errors
    )


def test_indirect_methods_take_no_sensitivities(client_as, wheel_setup) -> None:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")
    src = upload(a, wheel_setup, "t.npz", npz_bytes(ACC_NAMES, np.ones((6, 100)), 100.0, ACC_UNITS))
    body = {
        "method": "spring_table",
        "acceleration_channels": ACC_NAMES,
        "table_mass_properties": TABLE,
        "sensitivities": [{"channel": "Ax", "sensitivity_mv_per_n": 1.0}],
    }
    assert_problem(derive(a, wheel_setup, src["id"], body), "sensitivities", "takes no sensitivities")


# ---------------------------------------------------------------------------------------------------
# the whole-record operator alone (dmhub.science.sensors)


def test_series_operator_matches_the_spectral_form_for_coupled_axes() -> None:
    rng = np.random.default_rng(9)
    x = rng.normal(size=(2, 257))  # odd length: no Nyquist bin
    mass = np.array([[3.0, 0.4], [0.4, 1.5]])
    damping, stiffness = np.diag([0.2, 0.1]), np.array([[5.0, -1.0], [-1.0, 2.0]])
    got = sensors.air_bearing_blocked_force_series(
        x, 50.0, source_mass=mass, slider_mass=[1.0, 0.5], damping=damping, stiffness=stiffness
    )
    freq = np.fft.rfftfreq(257, 1 / 50.0)
    spec = np.fft.rfft(x, axis=1)
    w = 2 * np.pi * freq
    total = mass + np.diag([1.0, 0.5])
    expected = np.empty_like(spec)
    for k in range(freq.size):
        expected[:, k] = (-(w[k] ** 2) * total + 1j * w[k] * damping + stiffness) @ spec[:, k]
    np.testing.assert_allclose(got.force, np.fft.irfft(expected, n=257, axis=1), rtol=1e-10, atol=1e-9)
    with pytest.raises(ValueError, match="at most 100"):
        sensors.air_bearing_blocked_force_series(x, 50.0, source_mass=1.0, slider_mass=1.0, max_samples=100)


# ---------------------------------------------------------------------------------------------------
# campaign sensitivities as the default for voltage channels


def test_voltage_channels_take_the_campaign_sensitivities(client_as, wheel_setup) -> None:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")
    url = f"{wheel_setup.base}/campaigns/{wheel_setup.campaign_id}"
    setup = a.get(url).json()["setup"]
    sens = [
        {"sensor": str(i), "axis": ax, "value": 7.8 + 0.1 * i, "unit": "pC/N"}
        for i in range(1, 5)
        for ax in "xyz"
    ]
    p = a.patch(url, json={"setup": {**setup, "sensitivities": sens, "amplifier_gain_mv_per_pc": 10.0}})
    assert p.status_code == 200, p.text
    rng = np.random.default_rng(13)
    n = 1500
    f = rng.normal(size=(4, 3, n))
    names = [f"{i}{ax}" for i in range(1, 5) for ax in "xyz"]  # "1x": sensor 1, axis x
    volts = np.array(
        [f[i - 1, "xyz".index(ax)] * (7.8 + 0.1 * i) * 10.0 * 1e-3 for i in range(1, 5) for ax in "xyz"]
    )
    volts[0] = f[0, 0] * 2.0 * 1e-3  # channel 1x: a voltage sensor of 2 mV/N, stated in the request
    src = upload(a, wheel_setup, "v.npz", npz_bytes(names, volts, 2000.0, ["V"] * 12))
    assert src["channels"][0]["sensor"] == "1" and src["channels"][0]["axis"] == "x"
    body = {
        "method": "kistler",
        "sensor_channels": [[f"{i}x", f"{i}y", f"{i}z"] for i in range(1, 5)],
        "sensitivities": [{"channel": "1x", "sensitivity_mv_per_n": 2.0}],
    }
    r = derive(a, wheel_setup, src["id"], body)
    assert r.status_code == 201, r.text
    got = canonical_data(a, wheel_setup, r.json()["id"])
    np.testing.assert_allclose(got[:3], f.sum(axis=0), rtol=1e-12, atol=1e-12)
    used = r.json()["provenance"]["parameters"]["sensitivities"]
    assert len(used) == 12 and used[0]["origin"] == "request"
    assert used[1]["origin"] == "campaign set-up (sensor '1', axis y)"
    assert used[1]["sensitivity_pc_per_n"] == pytest.approx(7.9) and used[1]["charge_gain_mv_per_pc"] == 10.0


def test_campaign_sensitivities_need_sensor_and_axis_on_the_channel(client_as, wheel_setup) -> None:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")
    url = f"{wheel_setup.base}/campaigns/{wheel_setup.campaign_id}"
    setup = a.get(url).json()["setup"]
    sens = [{"sensor": str(i), "axis": ax, "value": 7.8, "unit": "pC/N"} for i in range(1, 5) for ax in "xyz"]
    assert a.patch(url, json={"setup": {**setup, "sensitivities": sens}}).status_code == 200
    names = [f"V{ax}{i}" for i in range(1, 5) for ax in "xyz"]  # no sensor inferred from these names
    src = upload(a, wheel_setup, "v.npz", npz_bytes(names, np.ones((12, 100)), 100.0, ["V"] * 12))
    body = {"method": "kistler", "sensor_channels": [[f"Vx{i}", f"Vy{i}", f"Vz{i}"] for i in range(1, 5)]}
    assert_problem(derive(a, wheel_setup, src["id"], body), "sensor_channels", "matched by sensor and axis")
    # "1x" … name sensor and axis, but the set-up's pC/N needs its charge-amplifier gain
    names = [f"{i}{ax}" for i in range(1, 5) for ax in "xyz"]
    src = upload(a, wheel_setup, "w.npz", npz_bytes(names, np.ones((12, 100)), 100.0, ["V"] * 12))
    body = {"method": "kistler", "sensor_channels": [[f"{i}x", f"{i}y", f"{i}z"] for i in range(1, 5)]}
    assert_problem(derive(a, wheel_setup, src["id"], body), "sensitivities", "no amplifier_gain_mv_per_pc")
