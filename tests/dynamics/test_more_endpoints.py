"""The remaining instant dynamics endpoints of issue 8: loss torque from a tach channel and the zero-crossing
step of an uploaded recording, the isolator identification and the coupled response (JSON and HDF5) — each
against the science function called directly, closed forms (a known sinusoidal speed variation, two single
masses), 422s naming the field or dataset, and supplier isolation."""

from __future__ import annotations

import io
import math
from typing import Any

import h5py
import numpy as np
import pytest

from dmhub.analyses.inputs import tach_pulse_times
from dmhub.science import mass as sci_mass
from dmhub.science.dynamics import isolator as sci_isolator
from dmhub.science.dynamics import wheel as sci_wheel
from tests.dynamics.conftest import World, locs

FS = 8000.0
DURATION = 20.0
OMEGA0 = 300.0  # rad/s (47.7 rev/s: the central difference at the revolution rate loses 0.3 % at 1 Hz)
VAR_AMP = 0.5  # rad/s
VAR_HZ = 1.0
PPR = 16
IZZ = 0.02
FRICTION = 0.01  # N m
RPM = 2 * math.pi / 60


def _signals() -> dict[str, np.ndarray]:
    t = np.arange(round(FS * DURATION)) / FS
    theta = OMEGA0 * t - VAR_AMP / (2 * math.pi * VAR_HZ) * np.cos(2 * math.pi * VAR_HZ * t)
    speed_rpm = np.linspace(-300.0, 300.0, t.size) + 0.3  # crosses zero mid-record
    torque = FRICTION * np.sign(speed_rpm) + 1e-3 * np.sin(2 * math.pi * 37.0 * t)
    return {"tach": np.sin(PPR * theta), "speed": speed_rpm, "Mz": torque, "Fx": speed_rpm.copy()}


@pytest.fixture(scope="module")
def rec(world: World) -> dict[str, Any]:
    a = world.a
    eq = a.post(
        f"{world.base}/equipment",
        json={
            "kind": "reaction_wheel",
            "name": "Loss-torque RW",
            "properties": {
                "kind": "wheel",
                "speed_min_rpm": -6000,
                "speed_max_rpm": 6000,
                "rotor_izz_kgm2": IZZ,
            },
        },
    )
    assert eq.status_code == 201, eq.text
    camp = a.post(
        f"{world.base}/equipment/{eq.json()['id']}/campaigns",
        json={"name": "loss torque", "date": "2026-12-01", "method": "dynamometer_6axis"},
    )
    assert camp.status_code == 201, camp.text
    run = a.post(f"{world.base}/campaigns/{camp.json()['id']}/runs", json={"name": "coast"})
    assert run.status_code == 201, run.text
    sig = _signals()
    buf = io.BytesIO()
    np.savez(
        buf,
        data=np.vstack([sig["tach"], sig["speed"], sig["Mz"], sig["Fx"]]),
        channel_names=np.array(["tach", "speed", "Mz", "Fx"]),
        units=np.array(["V", "rpm", "N m", "N"]),
        fs_hz=np.array(FS),
    )
    up = a.post(
        f"{world.base}/runs/{run.json()['id']}/recordings",
        params={"filename": "coast.npz"},
        content=buf.getvalue(),
        headers={"content-type": "application/octet-stream"},
    )
    assert up.status_code == 201, up.text
    return {
        "id": up.json()["id"],
        "signals": sig,
        "url": f"{world.base}/recordings/{up.json()['id']}/dynamics",
    }


# --- loss torque ----------------------------------------------------------------------------------------


def test_loss_torque_recovers_a_sinusoidal_speed_variation(world: World, rec: dict[str, Any]) -> None:
    body = {"tach_channel": "tach", "pulses_per_rev": PPR, "band_hz": [0.3, 4.0], "edge_trim_s": 5.0}
    r = world.a.post(f"{rec['url']}/loss-torque", json=body)
    assert r.status_code == 200, r.text
    out = r.json()
    assert out["i_zz_source"] == "equipment" and out["i_zz_kg_m2"] == IZZ  # from the wheel's rotor_izz
    assert out["unit"] == "N m"
    # the science function on the same pulses
    pulses = tach_pulse_times(rec["signals"]["tach"], FS, None)
    direct = sci_wheel.loss_torque_from_tach(
        pulses, pulses_per_rev=PPR, i_zz_kg_m2=IZZ, band_hz=(0.3, 4.0), edge_trim_s=5.0
    )
    assert out["n_pulses"] == pulses.size
    assert out["max_minus_min_n_m"] == pytest.approx(direct.max_minus_min_n_m, rel=1e-9)
    assert out["rms_n_m"] == pytest.approx(float(np.sqrt(np.mean(direct.torque_n_m**2))), rel=1e-9)
    assert out["mean_speed_rad_s"] == pytest.approx(direct.mean_speed_rad_s, rel=1e-9)
    # the closed form: ΔT = I_zz·a·2πf·cos(2πf t)
    amplitude = IZZ * VAR_AMP * 2 * math.pi * VAR_HZ
    assert out["max_minus_min_n_m"] == pytest.approx(2 * amplitude, rel=0.02)
    assert out["rms_n_m"] == pytest.approx(amplitude / math.sqrt(2), rel=0.02)
    assert out["mean_speed_rad_s"] == pytest.approx(OMEGA0, rel=1e-3)
    spec = out["spectrum_n_m"]
    peak = spec["x"][int(np.argmax(spec["value"]))]
    assert abs(peak - VAR_HZ) <= 0.15
    assert len(out["torque_n_m"]["value"]) <= 4000 and out["torque_n_m"]["n_points"] == direct.torque_n_m.size
    # an explicit I_zz scales ΔT
    r2 = world.a.post(f"{rec['url']}/loss-torque", json={**body, "i_zz_kg_m2": 2 * IZZ})
    assert r2.json()["i_zz_source"] == "body"
    assert r2.json()["max_minus_min_n_m"] == pytest.approx(2 * out["max_minus_min_n_m"], rel=1e-9)


def test_loss_torque_422s_name_the_field(world: World, rec: dict[str, Any]) -> None:
    url = f"{rec['url']}/loss-torque"
    r = world.a.post(url, json={"tach_channel": "nope", "pulses_per_rev": PPR})
    assert r.status_code == 422 and ["body", "tach_channel"] in locs(r.json())
    r = world.a.post(url, json={"tach_channel": "tach", "pulses_per_rev": PPR, "band_hz": [0.3, 400.0]})
    assert r.status_code == 422 and ["body", "band_hz"] in locs(r.json()), r.text
    r = world.a.post(url, json={"tach_channel": "tach", "pulses_per_rev": PPR, "edge_trim_s": 100.0})
    assert r.status_code == 422 and ["body", "edge_trim_s"] in locs(r.json()), r.text
    r = world.a.post(url, json={"tach_channel": "tach", "pulses_per_rev": 0})
    assert r.status_code == 422 and any("pulses_per_rev" in loc for loc in locs(r.json()))


# --- zero crossing --------------------------------------------------------------------------------------


def test_zero_crossing_against_the_science(world: World, rec: dict[str, Any]) -> None:
    sig = rec["signals"]
    body = {"torque_channel": "Mz", "speed_channel": "speed", "window_rad_s": 5.0, "exclude_rad_s": 0.5}
    r = world.a.post(f"{rec['url']}/zero-crossing", json={**body, "lowpass_hz": 20.0})
    assert r.status_code == 200, r.text
    out = r.json()
    direct = sci_wheel.zero_crossing_torque(
        sig["Mz"], sig["speed"] * RPM, FS, window_rad_s=5.0, exclude_rad_s=0.5, lowpass_hz=20.0
    )
    assert out["speed_unit"] == "rad/s" and out["torque_unit"] == "N m"
    for key in ("step_n_m", "ripple_before_p_p_n_m", "ripple_after_p_p_n_m", "max_minus_min_n_m"):
        assert out[key] == pytest.approx(getattr(direct, key), rel=1e-9, abs=1e-12)
    assert out["crossing_time_s"] == pytest.approx(direct.crossing_time_s, rel=1e-9)
    assert out["step_n_m"] == pytest.approx(2 * FRICTION, rel=0.01)  # the friction jump −c → +c
    # a non-speed channel holding rpm values, with the unit stated, gives the same
    r2 = world.a.post(
        f"{rec['url']}/zero-crossing",
        json={**body, "lowpass_hz": 20.0, "speed_channel": "Fx", "speed_unit": "rpm"},
    )
    assert r2.status_code == 200, r2.text
    assert r2.json()["step_n_m"] == pytest.approx(out["step_n_m"], rel=1e-9)


def test_zero_crossing_422s_name_the_field(world: World, rec: dict[str, Any]) -> None:
    url = f"{rec['url']}/zero-crossing"
    body = {"torque_channel": "Mz", "speed_channel": "speed", "window_rad_s": 5.0}
    r = world.a.post(url, json={**body, "speed_channel": "Fx"})
    assert r.status_code == 422 and ["body", "speed_unit"] in locs(r.json())
    r = world.a.post(url, json={**body, "speed_unit": "rpm"})
    assert r.status_code == 422 and ["body", "speed_unit"] in locs(r.json())
    r = world.a.post(url, json={**body, "torque_channel": "Tq"})
    assert r.status_code == 422 and ["body", "torque_channel"] in locs(r.json())
    r = world.a.post(url, json={**body, "exclude_rad_s": 6.0})
    assert r.status_code == 422 and ["body", "exclude_rad_s"] in locs(r.json())
    r = world.a.post(url, json={**body, "lowpass_hz": 5000.0})
    assert r.status_code == 422 and ["body", "lowpass_hz"] in locs(r.json())


def test_the_other_supplier_gets_404_on_the_recording_routes(world: World, rec: dict[str, Any]) -> None:
    b = world.clients["supplier_b"]
    r = b.post(f"{rec['url']}/loss-torque", json={"tach_channel": "tach", "pulses_per_rev": PPR})
    assert r.status_code == 404
    r = b.post(
        f"{rec['url']}/zero-crossing",
        json={"torque_channel": "Mz", "speed_channel": "speed", "window_rad_s": 5},
    )
    assert r.status_code == 404
    r = world.clients["viewer"].post(
        f"{rec['url']}/zero-crossing",
        json={"torque_channel": "Mz", "speed_channel": "speed", "window_rad_s": 5},
    )
    assert r.status_code == 200, r.text


# --- isolator identification ------------------------------------------------------------------------------


def test_isolator_identify_magnitude_and_complex(world: World) -> None:
    freq = np.geomspace(5.0, 500.0, 300)
    t = sci_isolator.transmissibility_complex(freq, natural_freq_hz=60.0, damping_ratio=0.05)
    noisy = np.abs(t) * np.exp(np.random.default_rng(3).normal(scale=0.01, size=freq.size))
    url = f"{world.base}/dynamics/isolator/identify"
    r = world.a.post(url, json={"freq_hz": freq.tolist(), "transmissibility": noisy.tolist()})
    assert r.status_code == 200, r.text
    out = r.json()
    direct = sci_isolator.identify_isolator(freq, noisy, kind="magnitude", method="least_squares")
    assert out["natural_freq_hz"] == pytest.approx(direct.natural_freq_hz, rel=1e-9)
    assert out["damping_ratio"] == pytest.approx(direct.damping_ratio, rel=1e-9)
    assert out["natural_freq_hz"] == pytest.approx(60.0, rel=0.01)
    assert out["damping_ratio"] == pytest.approx(0.05, rel=0.05)
    fitted = sci_isolator.transmissibility(
        freq, natural_freq_hz=direct.natural_freq_hz, damping_ratio=direct.damping_ratio
    )
    np.testing.assert_allclose(out["fitted_transmissibility"], fitted, rtol=1e-9)
    r = world.a.post(
        url,
        json={
            "freq_hz": freq.tolist(),
            "frf_re": t.real.tolist(),
            "frf_im": t.imag.tolist(),
            "method": "half_power",
        },
    )
    assert r.status_code == 200, r.text
    out = r.json()
    direct = sci_isolator.identify_isolator(freq, t, kind="complex", method="half_power")
    assert out["kind"] == "complex" and out["method"] == "half_power"
    assert out["natural_freq_hz"] == pytest.approx(direct.natural_freq_hz, rel=1e-12)
    assert out["damping_ratio"] == pytest.approx(direct.damping_ratio, rel=1e-12)


def test_isolator_identify_422s(world: World) -> None:
    url = f"{world.base}/dynamics/isolator/identify"
    freq = [10.0, 20.0, 30.0, 40.0, 50.0, 60.0]
    r = world.a.post(url, json={"freq_hz": freq, "transmissibility": [1.0] * 5})
    assert r.status_code == 422 and ["body", "transmissibility"] in locs(r.json())
    r = world.a.post(url, json={"freq_hz": freq, "frf_re": [1.0] * 6})
    assert r.status_code == 422 and ["body", "frf_im"] in locs(r.json())
    r = world.a.post(url, json={"freq_hz": freq})
    assert r.status_code == 422 and ["body", "transmissibility"] in locs(r.json())
    r = world.a.post(url, json={"freq_hz": freq[::-1], "transmissibility": [1.0] * 6})
    assert r.status_code == 422 and ["body", "freq_hz"] in locs(r.json())
    r = world.a.post(url, json={"freq_hz": freq, "transmissibility": [1.0, 2.0, 3.0, 4.0, 5.0, 6.0]})
    assert r.status_code == 422 and ["body", "transmissibility"] in locs(r.json())  # no resonance in range


# --- coupled response ---------------------------------------------------------------------------------------


def _random_case(nf: int = 3, n_src: int = 2, m: int = 4) -> dict[str, np.ndarray]:
    rng = np.random.default_rng(11)
    n = 6 * n_src

    def c(*shape: int) -> np.ndarray:
        return rng.normal(size=shape) + 1j * rng.normal(size=shape)

    sm = c(nf, n, n) + 10 * np.eye(n)
    blocks = c(n_src, nf, 6, 6) + 10 * np.eye(6)
    return {
        "freq_hz": np.array([10.0, 20.0, 30.0][:nf]),
        "structure_dynamic_mass": sm,
        "source_dynamic_mass": sci_mass.block_diagonal(list(blocks), nf),
        "blocks": blocks,
        "blocked_force": c(nf, n),
        "structure_transfer": c(nf, m, n),
    }


def _cx(a: np.ndarray) -> dict[str, Any]:
    return {"re": a.real.tolist(), "im": a.imag.tolist()}


def _h5(arrays: dict[str, np.ndarray]) -> bytes:
    buf = io.BytesIO()
    with h5py.File(buf, "w") as f:
        for k, v in arrays.items():
            f.create_dataset(k, data=v)
    return buf.getvalue()


def test_coupled_response_json_and_hdf5_against_the_science(world: World) -> None:
    case = _random_case()
    direct = sci_mass.coupled_response(
        case["freq_hz"],
        structure_dynamic_mass=case["structure_dynamic_mass"],
        source_dynamic_mass=case["source_dynamic_mass"],
        blocked_force=case["blocked_force"],
        structure_transfer=case["structure_transfer"],
    )
    body = {
        "freq_hz": case["freq_hz"].tolist(),
        **{
            k: _cx(case[k])
            for k in ("structure_dynamic_mass", "source_dynamic_mass", "blocked_force", "structure_transfer")
        },
    }
    r = world.a.post(f"{world.base}/dynamics/coupled-response", json=body)
    assert r.status_code == 200, r.text
    out = r.json()
    assert out["n_sources"] == 2 and out["n_interface_dof"] == 12 and out["n_evaluation_dof"] == 4

    def back(x: dict[str, Any]) -> np.ndarray:
        return np.asarray(x["re"]) + 1j * np.asarray(x["im"])

    np.testing.assert_allclose(back(out["interface_force"]), direct.interface_force, rtol=1e-12)
    np.testing.assert_allclose(back(out["interface_acceleration"]), direct.interface_acceleration, rtol=1e-12)
    assert direct.evaluation_acceleration is not None
    np.testing.assert_allclose(
        back(out["evaluation_acceleration"]), direct.evaluation_acceleration, rtol=1e-12
    )
    # the same as HDF5, ᴰM given as its per-source blocks (N, n_freq, 6, 6)
    arrays = {
        k: case[k] for k in ("freq_hz", "structure_dynamic_mass", "blocked_force", "structure_transfer")
    }
    r = world.a.post(
        f"{world.base}/dynamics/coupled-response/hdf5",
        params={"filename": "coupled.h5"},
        content=_h5({**arrays, "source_dynamic_mass": case["blocks"]}),
    )
    assert r.status_code == 200, r.text
    np.testing.assert_allclose(back(r.json()["interface_force"]), direct.interface_force, rtol=1e-12)
    np.testing.assert_allclose(
        back(r.json()["evaluation_acceleration"]), direct.evaluation_acceleration, rtol=1e-12
    )


def test_coupled_response_two_single_masses(world: World) -> None:
    """Structure and source as rigid masses m_s, m_d: F₂ = m_s/(m_s + m_d)·W, A₂ = W/(m_s + m_d)."""
    ms, md, nf = 40.0, 8.0, 2
    eye = np.broadcast_to(np.eye(6), (nf, 6, 6))
    w = np.array([[1.0, 2.0, 3.0, 0.1, 0.2, 0.3], [0.5, 0.0, -1.0, 0.0, 0.05, 0.0]])
    body = {
        "freq_hz": [5.0, 50.0],
        "structure_dynamic_mass": {"re": (ms * eye).tolist()},
        "source_dynamic_mass": {"re": (md * eye).tolist()},
        "blocked_force": {"re": w.tolist()},
    }
    r = world.a.post(f"{world.base}/dynamics/coupled-response", json=body)
    assert r.status_code == 200, r.text
    out = r.json()
    np.testing.assert_allclose(out["interface_force"]["re"], ms / (ms + md) * w, rtol=1e-12)
    np.testing.assert_allclose(out["interface_force"]["im"], 0.0, atol=1e-15)
    np.testing.assert_allclose(out["interface_acceleration"]["re"], w / (ms + md), rtol=1e-12)
    assert out["evaluation_acceleration"] is None and out["n_evaluation_dof"] is None
    # one DOF per source: the scalar case
    r = world.a.post(
        f"{world.base}/dynamics/coupled-response",
        json={
            "freq_hz": [5.0],
            "structure_dynamic_mass": {"re": [[[ms]]]},
            "source_dynamic_mass": {"re": [[[md]]]},
            "blocked_force": {"re": [[1.0]]},
            "dof_per_source": 1,
        },
    )
    assert r.status_code == 200, r.text
    assert r.json()["interface_force"]["re"][0][0] == pytest.approx(ms / (ms + md), rel=1e-12)


def test_coupled_response_422s_name_the_dataset(world: World) -> None:
    case = _random_case(nf=2, n_src=1)
    body = {
        "freq_hz": case["freq_hz"].tolist(),
        **{k: _cx(case[k]) for k in ("structure_dynamic_mass", "source_dynamic_mass", "blocked_force")},
    }
    url = f"{world.base}/dynamics/coupled-response"
    r = world.a.post(url, json={**body, "blocked_force": _cx(case["blocked_force"][:, :5])})
    assert r.status_code == 422 and ["body", "blocked_force"] in locs(r.json()), r.text
    r = world.a.post(url, json={**body, "freq_hz": [1.0, 2.0, 3.0]})
    assert r.status_code == 422 and ["body", "structure_dynamic_mass"] in locs(r.json())
    r = world.a.post(url, json={**body, "structure_transfer": _cx(case["structure_transfer"][:, :, :3])})
    assert r.status_code == 422 and ["body", "structure_transfer"] in locs(r.json())
    bad_im = {
        "re": case["source_dynamic_mass"].real.tolist(),
        "im": case["source_dynamic_mass"].imag[:1].tolist(),
    }
    r = world.a.post(url, json={**body, "source_dynamic_mass": bad_im})
    assert r.status_code == 422 and ["body", "source_dynamic_mass"] in locs(r.json())
    h5url = f"{world.base}/dynamics/coupled-response/hdf5"
    arrays = {
        k: case[k] for k in ("freq_hz", "structure_dynamic_mass", "source_dynamic_mass", "blocked_force")
    }
    r = world.a.post(
        h5url,
        params={"filename": "x.h5"},
        content=_h5({k: v for k, v in arrays.items() if k != "blocked_force"}),
    )
    assert r.status_code == 422 and ["body", "blocked_force"] in locs(r.json()), r.text
    r = world.a.post(
        h5url,
        params={"filename": "x.h5"},
        content=_h5({**arrays, "source_dynamic_mass": case["source_dynamic_mass"][:, :3, :3]}),
    )
    assert r.status_code == 422 and ["body", "source_dynamic_mass"] in locs(r.json())
    r = world.a.post(h5url, params={"filename": "x.h5"}, content=b"not hdf5 at all")
    assert r.status_code == 422
