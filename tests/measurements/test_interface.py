"""The 6-component interface recording derived from sensor channels through the API."""

from __future__ import annotations

import io

import h5py
import numpy as np
import pytest


def npz_bytes(names: list[str], data: np.ndarray, fs: float, units: list[str]) -> bytes:
    buf = io.BytesIO()
    np.savez(buf, data=data, channel_names=np.array(names), units=np.array(units), fs_hz=np.array(fs))
    return buf.getvalue()


def upload(a, setup, name: str, content: bytes) -> dict:  # type: ignore[no-untyped-def]
    r = a.post(f"{setup.base}/runs/{setup.run_id}/recordings", params={"filename": name}, content=content)
    assert r.status_code == 201, r.text
    return r.json()


def canonical_data(a, setup, rec_id: str) -> np.ndarray:  # type: ignore[no-untyped-def]
    with h5py.File(io.BytesIO(a.get(f"{setup.base}/recordings/{rec_id}/canonical").content)) as f:
        return f["data"][:]


def test_kistler_combination_matches_eq_7_2_1_1_1(client_as, wheel_setup) -> None:  # type: ignore[no-untyped-def]
    rng = np.random.default_rng(7)
    n = 5000
    f = rng.normal(size=(4, 3, n))  # sensors 1..4 × (x, y, z)
    names = [f"F{ax}{i}" for i in range(1, 5) for ax in "xyz"]
    a = client_as("supplier_a")
    src = upload(a, wheel_setup, "kistler.npz", npz_bytes(names, f.reshape(12, n), 2000.0, ["N"] * 12))
    r = a.post(
        f"{wheel_setup.base}/recordings/{src['id']}/interface",
        json={"method": "kistler", "sensor_channels": [[f"Fx{i}", f"Fy{i}", f"Fz{i}"] for i in range(1, 5)]},
    )
    assert r.status_code == 201, r.text
    out = r.json()
    assert out["kind"] == "interface"
    assert [c["name"] for c in out["channels"]] == ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]
    assert out["provenance"]["inputs"] == [
        {"recording_id": src["id"], "content_sha256": src["content_sha256"]}
    ]
    geometry = out["provenance"]["parameters"]["geometry"]
    assert geometry == {"a_m": 0.1, "b_m": 0.1, "h_m": 0.03, "d_m": 0.01}  # from the campaign's set-up
    got = canonical_data(a, wheel_setup, out["id"])
    a_, b_, hd = 0.1, 0.1, 0.04
    fx, fy, fz = f[:, 0], f[:, 1], f[:, 2]
    expected = np.array(
        [
            fx.sum(0),
            fy.sum(0),
            fz.sum(0),
            b_ * (fz[0] + fz[1] - fz[2] - fz[3]) - hd * fy.sum(0),
            a_ * (-fz[0] + fz[1] + fz[2] - fz[3]) + hd * fx.sum(0),
            b_ * (-fx[0] - fx[1] + fx[2] + fx[3]) + a_ * (fy[0] - fy[1] - fy[2] + fy[3]),
        ]
    )
    np.testing.assert_allclose(got, expected, rtol=1e-12, atol=1e-13)


def test_three_force_links_at_stated_positions(client_as, wheel_setup) -> None:  # type: ignore[no-untyped-def]
    rng = np.random.default_rng(11)
    n = 3000
    f = rng.normal(size=(3, 3, n))
    pos = [[0.1, 0.0, -0.02], [-0.05, 0.0866, -0.02], [-0.05, -0.0866, -0.02]]
    names = [f"L{i}{ax}" for i in range(3) for ax in "xyz"]
    a = client_as("supplier_a")
    src = upload(a, wheel_setup, "links.npz", npz_bytes(names, f.reshape(9, n), 1000.0, ["N"] * 9))
    r = a.post(
        f"{wheel_setup.base}/recordings/{src['id']}/interface",
        json={
            "method": "sensors",
            "sensor_channels": [[f"L{i}x", f"L{i}y", f"L{i}z"] for i in range(3)],
            "positions_m": pos,
        },
    )
    assert r.status_code == 201, r.text
    got = canonical_data(a, wheel_setup, r.json()["id"])
    torque = np.zeros((3, n))
    for i, (x, y, z) in enumerate(pos):  # r × f written out component by component
        torque[0] += y * f[i, 2] - z * f[i, 1]
        torque[1] += z * f[i, 0] - x * f[i, 2]
        torque[2] += x * f[i, 1] - y * f[i, 0]
    np.testing.assert_allclose(got[:3], f.sum(axis=0), rtol=1e-12, atol=1e-13)
    np.testing.assert_allclose(got[3:], torque, rtol=1e-12, atol=1e-13)


@pytest.mark.parametrize(
    ("body", "needle"),
    [
        ({"method": "kistler", "sensor_channels": [["Fx1", "Fy1", "Fz1"]]}, "exactly 4 sensors"),
        (
            {"method": "kistler", "sensor_channels": [["Fx1", "Fy1", "Nope"]] * 4},
            "'Nope' is not in the recording",
        ),
        ({"method": "sensors", "sensor_channels": [["Fx1", "Fy1", "Fz1"]]}, "one position per sensor"),
    ],
)
def test_bad_requests_name_the_problem(client_as, wheel_setup, body, needle) -> None:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")
    names = [f"F{ax}{i}" for i in range(1, 5) for ax in "xyz"]
    src = upload(a, wheel_setup, "k.npz", npz_bytes(names, np.ones((12, 100)), 100.0, ["N"] * 12))
    r = a.post(f"{wheel_setup.base}/recordings/{src['id']}/interface", json=body)
    assert r.status_code == 422
    assert needle in r.json()["detail"]


def test_reviewer_cannot_derive(client_as, wheel_setup) -> None:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")
    names = [f"F{ax}{i}" for i in range(1, 5) for ax in "xyz"]
    src = upload(a, wheel_setup, "k.npz", npz_bytes(names, np.ones((12, 100)), 100.0, ["N"] * 12))
    r = client_as("reviewer").post(
        f"{wheel_setup.base}/recordings/{src['id']}/interface", json={"method": "kistler"}
    )
    assert r.status_code == 403


def test_voltage_channels_with_sensitivities(client_as, wheel_setup) -> None:  # type: ignore[no-untyped-def]
    """Volts → newtons with a charge sensitivity and amplifier gain, then eq. 7.2.1.1-1."""
    rng = np.random.default_rng(3)
    n = 2000
    f = rng.normal(size=(4, 3, n))
    names = [f"V{ax}{i}" for i in range(1, 5) for ax in "xyz"]
    # piezo sensors of -7.8 pC/N... here +7.8 pC/N, charge amplifier 1 mV/pC, gain 10: V = F·7.8e-3·10
    volts = f.reshape(12, n) * 7.8e-3 * 10
    a = client_as("supplier_a")
    src = upload(a, wheel_setup, "volts.npz", npz_bytes(names, volts, 2000.0, ["V"] * 12))
    body = {
        "method": "kistler",
        "sensor_channels": [[f"Vx{i}", f"Vy{i}", f"Vz{i}"] for i in range(1, 5)],
        "sensitivities": [
            {"channel": c, "sensitivity_pc_per_n": 7.8, "charge_gain_mv_per_pc": 1.0, "gain": 10.0}
            for c in names
        ],
    }
    r = a.post(f"{wheel_setup.base}/recordings/{src['id']}/interface", json=body)
    assert r.status_code == 201, r.text
    got = canonical_data(a, wheel_setup, r.json()["id"])
    np.testing.assert_allclose(got[:3], f.sum(axis=0), rtol=1e-12, atol=1e-12)
    # Without the sensitivities a voltage cannot be combined.
    r = a.post(f"{wheel_setup.base}/recordings/{src['id']}/interface", json={**body, "sensitivities": []})
    assert r.status_code == 422 and "give its sensitivity" in r.json()["detail"]


# --- signed sensitivities -------------------------------------------------------------------------------


def test_a_negative_charge_sensitivity_flips_the_force_exactly(client_as, wheel_setup) -> None:  # type: ignore[no-untyped-def]
    """Kistler piezo sensors often have negative charge sensitivities (9253B: about −7.8 pC/N on Fx, −3.7
    pC/N on Fz): the sign is the polarity, so the same volts with −S give exactly −F."""
    rng = np.random.default_rng(17)
    n = 2000
    f = rng.normal(size=(4, 3, n))
    names = [f"V{ax}{i}" for i in range(1, 5) for ax in "xyz"]
    sens = {"x": -7.8, "y": -7.8, "z": -3.7}
    volts = np.array([f[i - 1, "xyz".index(ax)] * sens[ax] * 1e-3 * 10 for i in range(1, 5) for ax in "xyz"])
    a = client_as("supplier_a")
    src = upload(a, wheel_setup, "neg.npz", npz_bytes(names, volts, 2000.0, ["V"] * 12))
    url = f"{wheel_setup.base}/recordings/{src['id']}/interface"

    def body(sign: float) -> dict:
        return {
            "method": "kistler",
            "sensor_channels": [[f"Vx{i}", f"Vy{i}", f"Vz{i}"] for i in range(1, 5)],
            "sensitivities": [
                {
                    "channel": c,
                    "sensitivity_pc_per_n": sign * sens[c[1]],
                    "charge_gain_mv_per_pc": 1.0,
                    "gain": 10.0,
                }
                for c in names
            ],
        }

    negative = a.post(url, json=body(1.0))  # the sensors' own (negative) sensitivities
    assert negative.status_code == 201, negative.text
    got = canonical_data(a, wheel_setup, negative.json()["id"])
    np.testing.assert_allclose(got[:3], f.sum(axis=0), rtol=1e-12, atol=1e-12)
    used = negative.json()["provenance"]["parameters"]["sensitivities"]
    assert used[0]["sensitivity_pc_per_n"] == -7.8 and used[2]["sensitivity_pc_per_n"] == -3.7
    positive = a.post(url, json=body(-1.0))  # the same magnitudes with the wrong polarity
    assert positive.status_code == 201, positive.text
    np.testing.assert_array_equal(canonical_data(a, wheel_setup, positive.json()["id"]), -got)
    # a voltage sensor's negative mV/N flips the sign as well
    mv = {**body(1.0), "sensitivities": [{"channel": c, "sensitivity_mv_per_n": -78.0} for c in names]}
    assert a.post(url, json=mv).status_code == 201


@pytest.mark.parametrize(
    "sensitivity",
    [
        {"sensitivity_pc_per_n": 0.0, "charge_gain_mv_per_pc": 1.0},
        {"sensitivity_mv_per_n": 0},
        {"sensitivity_mv_per_n": "NaN"},
        {"sensitivity_pc_per_n": "-Infinity", "charge_gain_mv_per_pc": 1.0},
    ],
)
def test_a_zero_or_infinite_sensitivity_is_refused(client_as, wheel_setup, sensitivity) -> None:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")
    names = [f"V{ax}{i}" for i in range(1, 5) for ax in "xyz"]
    src = upload(a, wheel_setup, "z.npz", npz_bytes(names, np.ones((12, 100)), 100.0, ["V"] * 12))
    body = {
        "method": "kistler",
        "sensor_channels": [[f"Vx{i}", f"Vy{i}", f"Vz{i}"] for i in range(1, 5)],
        "sensitivities": [{"channel": c, **sensitivity} for c in names],
    }
    r = a.post(f"{wheel_setup.base}/recordings/{src['id']}/interface", json=body)
    assert r.status_code == 422, r.text
    errors = r.json()["errors"]
    assert errors[0]["loc"][:3] == ["body", "sensitivities", 0] and errors[0]["loc"][-1] in sensitivity
    if sensitivity.get("sensitivity_mv_per_n") == 0 or sensitivity.get("sensitivity_pc_per_n") == 0.0:
        assert "a sensitivity of 0 cannot be inverted" in errors[0]["msg"]


def test_the_campaign_set_up_takes_negative_sensitivities_and_refuses_zero(client_as, wheel_setup) -> None:  # type: ignore[no-untyped-def]
    a = client_as("supplier_a")
    url = f"{wheel_setup.base}/campaigns/{wheel_setup.campaign_id}"
    setup = a.get(url).json()["setup"]
    sens = [
        {"sensor": str(i), "axis": ax, "value": -3.7 if ax == "z" else -7.8, "unit": "pC/N"}
        for i in range(1, 5)
        for ax in "xyz"
    ]
    zero = a.patch(url, json={"setup": {**setup, "sensitivities": [{**sens[0], "value": 0}]}})
    assert zero.status_code == 422, zero.text
    assert zero.json()["errors"][0]["loc"][-1] == "value"
    assert "a sensitivity of 0 cannot be inverted" in zero.json()["errors"][0]["msg"]
    p = a.patch(url, json={"setup": {**setup, "sensitivities": sens, "amplifier_gain_mv_per_pc": 10.0}})
    assert p.status_code == 200, p.text
    assert p.json()["setup"]["sensitivities"][2]["value"] == -3.7
    rng = np.random.default_rng(19)
    n = 1000
    f = rng.normal(size=(4, 3, n))
    names = [f"{i}{ax}" for i in range(1, 5) for ax in "xyz"]  # "1x": sensor 1, axis x
    volts = np.array(
        [
            f[i - 1, "xyz".index(ax)] * (-3.7 if ax == "z" else -7.8) * 10.0 * 1e-3
            for i in range(1, 5)
            for ax in "xyz"
        ]
    )
    src = upload(a, wheel_setup, "cs.npz", npz_bytes(names, volts, 2000.0, ["V"] * 12))
    body = {"method": "kistler", "sensor_channels": [[f"{i}x", f"{i}y", f"{i}z"] for i in range(1, 5)]}
    r = a.post(f"{wheel_setup.base}/recordings/{src['id']}/interface", json=body)
    assert r.status_code == 201, r.text
    got = canonical_data(a, wheel_setup, r.json()["id"])
    np.testing.assert_allclose(got[:3], f.sum(axis=0), rtol=1e-12, atol=1e-12)


# --- plane_shift channel checks ----------------------------------------------------------------------


PLANE = ["Fxp", "Fyp", "Fzp", "Txp", "Typ", "Tzp"]


def test_plane_shift_moves_sensor_plane_forces_and_torques(client_as, wheel_setup) -> None:  # type: ignore[no-untyped-def]
    from dmhub.science.sensors import kistler_plane_shift

    rng = np.random.default_rng(23)
    x = rng.normal(size=(6, 1000))
    a = client_as("supplier_a")
    src = upload(a, wheel_setup, "plane.npz", npz_bytes(PLANE, x, 1000.0, ["N"] * 3 + ["N m"] * 3))
    r = a.post(
        f"{wheel_setup.base}/recordings/{src['id']}/interface",
        json={"method": "plane_shift", "plane_channels": PLANE},
    )
    assert r.status_code == 201, r.text
    expected = kistler_plane_shift(x[:3], x[3:], h_m=0.03, d_m=0.01).stacked()  # the campaign's geometry
    np.testing.assert_allclose(
        canonical_data(a, wheel_setup, r.json()["id"]), expected, rtol=1e-12, atol=1e-13
    )


@pytest.mark.parametrize(
    ("units", "channel", "needle"),
    [
        (["V"] * 3 + ["N m"] * 3, "Fxp", "is voltage in V, not a force in N"),
        (["N"] * 3 + ["m/s^2"] + ["N m"] * 2, "Txp", "is acceleration in m/s^2, not a torque in N m"),
        (["N"] * 4 + ["N m"] * 2, "Txp", "is force in N, not a torque in N m"),
        (["N m"] + ["N"] * 2 + ["N m"] * 3, "Fxp", "is torque in N m, not a force in N"),
    ],
)
def test_plane_shift_refuses_channels_that_are_not_forces_and_torques(  # type: ignore[no-untyped-def]
    client_as, wheel_setup, units, channel, needle
) -> None:
    a = client_as("supplier_a")
    src = upload(a, wheel_setup, "p.npz", npz_bytes(PLANE, np.ones((6, 100)), 100.0, units))
    r = a.post(
        f"{wheel_setup.base}/recordings/{src['id']}/interface",
        json={"method": "plane_shift", "plane_channels": PLANE},
    )
    assert r.status_code == 422, r.text
    body = r.json()
    assert f"channel '{channel}'" in body["detail"] and needle in body["detail"], body["detail"]
    assert body["errors"][0]["loc"] == ["body", "plane_channels"]


def test_plane_shift_refuses_sensitivities(client_as, wheel_setup) -> None:  # type: ignore[no-untyped-def]
    """plane_shift reads forces and torques; a sensitivity given with it would be silently unused."""
    a = client_as("supplier_a")
    src = upload(
        a, wheel_setup, "ps.npz", npz_bytes(PLANE, np.ones((6, 100)), 100.0, ["N"] * 3 + ["N m"] * 3)
    )
    r = a.post(
        f"{wheel_setup.base}/recordings/{src['id']}/interface",
        json={
            "method": "plane_shift",
            "plane_channels": PLANE,
            "sensitivities": [{"channel": "Fxp", "sensitivity_mv_per_n": 2.0}],
        },
    )
    assert r.status_code == 422, r.text
    assert r.json()["errors"][0]["loc"] == ["body", "sensitivities"]
    assert "plane_shift takes no sensitivities" in r.json()["detail"]
