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
