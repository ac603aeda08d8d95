"""The dynamic mass from modal data (eq. II.1-35): the science's :func:`modal_dynamic_mass` against the
two-DOF closed form of eq. II.1-42, ``POST …/dynamics/dynamic-mass`` against the science (JSON and HDF5), and
the loop closed — ᴰM computed from modal data fed to ``…/dynamics/coupled-response`` (JSON and HDF5) gives
the force of the direct two-body solution, and F₂ = m_s/(m_s + m_d)·W at low frequency."""

from __future__ import annotations

import io
import json
import math
from typing import Any

import h5py
import numpy as np
import pytest

from dmhub.science import mass as sci_mass
from tests.dynamics.conftest import World

# the free two-mass oscillator of fig. II.1-2: m1 at the interface, m2 on a spring k and damper c
M1, M2, K, C = 2.0, 3.0, 4.0e4, 12.0
W1 = math.sqrt(K / M2)
ZETA1 = C / (2.0 * M2 * W1)
F1 = W1 / (2.0 * math.pi)
FREQ = [0.0, 0.01, 1.0, 10.0, F1 * 0.999, F1, 25.0, 40.0, 200.0]


def _two_dof_modal(**extra: Any) -> dict[str, Any]:
    """The two-DOF source as modal data: M_S = m1 + m2, one mode f1, ζ1 with δ = m2, μ = m2 (M_e = m2)."""
    return {
        "freq_hz": FREQ,
        "static_mass": [[M1 + M2]],
        "modes": [
            {"natural_freq_hz": F1, "damping_ratio": ZETA1, "participation": [M2], "modal_mass_kg": M2}
        ],
        **extra,
    }


def _complex(read: dict[str, Any]) -> np.ndarray:
    return np.asarray(read["re"]) + 1j * np.asarray(read["im"])


# --- science ------------------------------------------------------------------------------------------------


def test_modal_dynamic_mass_is_eq_II_1_42_for_two_dof() -> None:
    closed = sci_mass.two_dof_dynamic_mass(FREQ, m1_kg=M1, m2_kg=M2, k_n_m=K, c_n_s_m=C)
    from_static = sci_mass.modal_dynamic_mass(
        FREQ, natural_freq_hz=[F1], damping_ratio=[ZETA1], effective_mass=[[[M2]]], static_mass=[[M1 + M2]]
    )
    from_residual = sci_mass.modal_dynamic_mass(
        FREQ, natural_freq_hz=[F1], damping_ratio=[ZETA1], effective_mass=[[[M2]]], residual_mass=[[M1]]
    )
    for result in (from_static, from_residual):
        np.testing.assert_allclose(result.matrix[:, 0, 0], closed, rtol=1e-12)
        assert result.static_mass[0, 0] == M1 + M2 and result.residual_mass is not None
        assert result.residual_mass[0, 0] == M1
    # M(0) = M_S, M(∞) → M_R = m1 (fig. II.1-4), |M| peaks at the fixed-interface frequency ω1
    assert from_static.matrix[0, 0, 0] == M1 + M2
    far = sci_mass.modal_dynamic_mass(
        [1e6], natural_freq_hz=[F1], damping_ratio=[ZETA1], effective_mass=[[[M2]]], static_mass=[[M1 + M2]]
    )
    assert far.matrix[0, 0, 0].real == pytest.approx(M1, rel=1e-6)
    assert FREQ[int(np.argmax(np.abs(from_static.matrix[:, 0, 0])))] == pytest.approx(F1, rel=2e-3)
    # the participation form (sci_mass.dynamic_mass) is the same computation
    direct = sci_mass.dynamic_mass(
        FREQ, [[M1 + M2]], natural_freq_hz=[F1], damping_ratio=[ZETA1], participation=[[M2]], modal_mass=[M2]
    )
    np.testing.assert_array_equal(direct.matrix, from_static.matrix)


def test_modal_dynamic_mass_refuses_bad_input() -> None:
    kw: dict[str, Any] = {"natural_freq_hz": [F1], "damping_ratio": [ZETA1], "effective_mass": [[[M2]]]}
    with pytest.raises(ValueError, match="not both or neither"):
        sci_mass.modal_dynamic_mass(FREQ, **kw)
    with pytest.raises(ValueError, match="not both or neither"):
        sci_mass.modal_dynamic_mass(FREQ, static_mass=[[5.0]], residual_mass=[[2.0]], **kw)
    with pytest.raises(ValueError, match="static_mass must be symmetric"):
        sci_mass.modal_dynamic_mass(
            FREQ, **{**kw, "effective_mass": np.zeros((1, 2, 2))}, static_mass=[[1, 2], [3, 1]]
        )
    with pytest.raises(ValueError, match="effective_mass has shape"):
        sci_mass.modal_dynamic_mass(
            FREQ, **{**kw, "effective_mass": np.zeros((2, 1, 1))}, static_mass=[[5.0]]
        )
    with pytest.raises(ValueError, match="natural_freq_hz must be finite and > 0"):
        sci_mass.modal_dynamic_mass(FREQ, **{**kw, "natural_freq_hz": [0.0]}, static_mass=[[5.0]])


# --- the endpoint -------------------------------------------------------------------------------------------


def test_two_dof_from_modal_data_through_the_api(world: World) -> None:
    r = world.a.post(f"{world.base}/dynamics/dynamic-mass", json=_two_dof_modal())
    assert r.status_code == 200, r.text
    out = r.json()
    closed = sci_mass.two_dof_dynamic_mass(FREQ, m1_kg=M1, m2_kg=M2, k_n_m=K, c_n_s_m=C)
    got = _complex(out["dynamic_mass"])[:, 0, 0]
    np.testing.assert_allclose(got, closed, rtol=1e-12)
    np.testing.assert_allclose(np.asarray(out["dynamic_mass"]["abs"])[:, 0, 0], np.abs(closed), rtol=1e-12)
    np.testing.assert_allclose(
        np.asarray(out["dynamic_mass"]["phase_deg"])[:, 0, 0], np.degrees(np.angle(closed)), atol=1e-9
    )
    assert out["n_dof"] == 1 and out["dof"] == ["translation"] and out["unit"] == [["kg"]]
    assert out["static_mass"] == [[M1 + M2]] and out["residual_mass"] == [[M1]]
    assert out["modes"] == [{"natural_freq_hz": F1, "damping_ratio": ZETA1, "effective_mass": [[M2]]}]
    assert "II.1-35" in out["equation"] and out["role"] == "source"
    # the same from the residual mass and the effective mass
    body = {
        "freq_hz": FREQ,
        "residual_mass": [[M1]],
        "modes": [{"natural_freq_hz": F1, "damping_ratio": ZETA1, "effective_mass": [[M2]]}],
    }
    r = world.a.post(f"{world.base}/dynamics/dynamic-mass", json=body)
    assert r.status_code == 200, r.text
    np.testing.assert_allclose(_complex(r.json()["dynamic_mass"])[:, 0, 0], closed, rtol=1e-12)


def test_six_dof_against_the_science(world: World) -> None:
    rng = np.random.default_rng(8)
    ms = sci_mass.static_mass_matrix(
        5.2, [0.01, -0.02, 0.061], np.diag([0.041, 0.043, 0.06]), inertia_about="centre_of_mass"
    ).matrix
    delta = rng.normal(size=(3, 6)) * np.array([1.0, 1.0, 1.0, 0.1, 0.1, 0.1])
    mu = np.array([1.0, 0.7, 2.5])
    fn, zeta = np.array([85.0, 140.0, 390.0]), np.array([0.02, 0.05, 0.01])
    freq = np.geomspace(1.0, 2000.0, 60)
    body = {
        "freq_hz": freq.tolist(),
        "static_mass": ms.tolist(),
        "modes": [
            {"natural_freq_hz": f, "damping_ratio": z, "participation": d.tolist(), "modal_mass_kg": m}
            for f, z, d, m in zip(fn, zeta, delta, mu, strict=True)
        ],
    }
    r = world.a.post(f"{world.base}/dynamics/dynamic-mass", json=body)
    assert r.status_code == 200, r.text
    out = r.json()
    direct = sci_mass.dynamic_mass(
        freq, ms, natural_freq_hz=fn, damping_ratio=zeta, participation=delta, modal_mass=mu
    )
    np.testing.assert_array_equal(_complex(out["dynamic_mass"]), direct.matrix)
    assert out["dof"] == ["translation"] * 3 + ["rotation"] * 3
    assert out["unit"][0][0] == "kg" and out["unit"][0][4] == "kg m" and out["unit"][5][3] == "kg m^2"
    np.testing.assert_array_equal(out["residual_mass"], ms - direct.effective_mass.sum(axis=0))
    # the HDF5 answer holds the same numbers and the layout of the coupled-response input
    r = world.a.post(
        f"{world.base}/dynamics/dynamic-mass", params={"format": "h5"}, json={**body, "role": "structure"}
    )
    assert r.status_code == 200 and r.headers["content-type"] == "application/x-hdf5"
    with h5py.File(io.BytesIO(r.content), "r") as f:
        assert f.attrs["dmhub_format"] == "dmhub.dynamic-mass" and f.attrs["role"] == "structure"
        assert "source_dynamic_mass" not in f
        np.testing.assert_array_equal(f["structure_dynamic_mass"][()], direct.matrix)
        assert f["structure_dynamic_mass"].dtype == np.complex128
        np.testing.assert_array_equal(f["freq_hz"][()], freq)
        np.testing.assert_array_equal(f["effective_mass"][()], direct.effective_mass)
        np.testing.assert_array_equal(f["natural_freq_hz"][()], fn)
        assert json.loads(f.attrs["unit_json"])[3][3] == "kg m^2"
    again = world.a.post(
        f"{world.base}/dynamics/dynamic-mass", params={"format": "h5"}, json={**body, "role": "structure"}
    )
    assert again.content == r.content  # no timestamps


# --- closing the loop: ᴰM from modal data → coupled response ------------------------------------------------

MS = 40.0  # the structure: a rigid mass at the interface


def _direct_two_body(freq: np.ndarray, w: complex) -> np.ndarray:
    """Interface force into the structure from the equations of motion of the coupled system, solved
    directly: (m1 + m_s) at the interface driven by the blocked force W, m2 on the spring–damper. In the
    interface acceleration A₁ and the spring's stretch U = X₂ − X₁ (well conditioned down to ω → 0):
    (m1 + m_s)·A₁ − (k + jωc)·U = W and m2·A₁ + (k + jωc − ω²m2)·U = 0; F₂ = m_s·A₁."""
    out = []
    for f in freq:
        om = 2.0 * math.pi * f
        z = K + 1j * om * C
        a = np.array([[M1 + MS, -z], [M2, z - om**2 * M2]])
        a1 = np.linalg.solve(a, np.array([w, 0.0]))[0]
        out.append(MS * a1)
    return np.asarray(out)


def test_dynamic_mass_from_modal_data_drives_the_coupled_response(world: World) -> None:
    freq = np.array([0.001, 0.5, 5.0, 15.0, F1, 30.0, 120.0])
    w = 1.0 + 0.5j
    nf = freq.size
    # as HDF5: the dynamic-mass file, the structure and the blocked force added, sent to coupled-response
    r = world.a.post(
        f"{world.base}/dynamics/dynamic-mass",
        params={"format": "h5"},
        json=_two_dof_modal(freq_hz=freq.tolist()),
    )
    assert r.status_code == 200, r.text
    buffer = io.BytesIO(r.content)
    with h5py.File(buffer, "a") as f:
        f["structure_dynamic_mass"] = np.full((nf, 1, 1), MS, dtype=np.complex128)
        f["blocked_force"] = np.full((nf, 1), w, dtype=np.complex128)
    r = world.a.post(
        f"{world.base}/dynamics/coupled-response/hdf5",
        params={"filename": "two-body.h5", "dof_per_source": 1},
        content=buffer.getvalue(),
    )
    assert r.status_code == 200, r.text
    force = _complex(r.json()["interface_force"])[:, 0]
    np.testing.assert_allclose(force, _direct_two_body(freq, w), rtol=1e-10)
    # low frequency: both sources move as one rigid mass m_d = m1 + m2
    assert force[0] == pytest.approx(MS / (MS + M1 + M2) * w, rel=1e-7)
    # as JSON: the re/im of the answer are the source_dynamic_mass of the JSON coupled response
    r = world.a.post(f"{world.base}/dynamics/dynamic-mass", json=_two_dof_modal(freq_hz=freq.tolist()))
    dm = r.json()["dynamic_mass"]
    r = world.a.post(
        f"{world.base}/dynamics/coupled-response",
        json={
            "freq_hz": freq.tolist(),
            "structure_dynamic_mass": {"re": np.full((nf, 1, 1), MS).tolist()},
            "source_dynamic_mass": {"re": dm["re"], "im": dm["im"]},
            "blocked_force": {"re": [[w.real]] * nf, "im": [[w.imag]] * nf},
            "dof_per_source": 1,
        },
    )
    assert r.status_code == 200, r.text
    np.testing.assert_array_equal(_complex(r.json()["interface_force"])[:, 0], force)


# --- 422s ---------------------------------------------------------------------------------------------------


def _locs(r: Any) -> list[list[Any]]:
    assert r.status_code == 422, r.text
    assert r.headers["content-type"].startswith("application/problem+json")
    return [e["loc"] for e in r.json()["errors"]]


def test_dynamic_mass_422s_name_the_field(world: World) -> None:
    url = f"{world.base}/dynamics/dynamic-mass"
    base = _two_dof_modal()
    assert _locs(world.a.post(url, json={**base, "residual_mass": [[M1]]})) == [["body"]]
    no_mass = {k: v for k, v in base.items() if k != "static_mass"}
    assert _locs(world.a.post(url, json=no_mass)) == [["body"]]
    mode = base["modes"][0]
    r = world.a.post(url, json={**base, "modes": [{**mode, "effective_mass": [[M2]]}]})
    assert _locs(r) == [["body", "modes", 0]]
    r = world.a.post(url, json={**base, "modes": [{**mode, "participation": [M2, 1.0]}]})
    assert _locs(r) == [["body", "modes", 0, "participation"]]
    two = {"freq_hz": [1.0], "static_mass": [[5.0, 0.0], [0.0, 5.0]]}
    asym = {"natural_freq_hz": 10.0, "damping_ratio": 0.1, "effective_mass": [[1.0, 0.5], [0.4, 1.0]]}
    ok = {"natural_freq_hz": 20.0, "damping_ratio": 0.1, "effective_mass": [[1.0, 0.5], [0.5, 1.0]]}
    r = world.a.post(url, json={**two, "modes": [ok, asym]})
    assert _locs(r) == [["body", "modes", 1, "effective_mass"]] and "symmetric" in r.json()["detail"]
    r = world.a.post(url, json={**two, "static_mass": [[5.0, 0.1], [0.0, 5.0]]})
    assert _locs(r) == [["body", "static_mass"]]
    r = world.a.post(url, json={**two, "static_mass": [[5.0, 0.0], [0.0]]})
    assert _locs(r) == [["body", "static_mass"]] and "square" in r.json()["detail"]
    r = world.a.post(url, json={**two, "modes": [{**ok, "effective_mass": [[1.0]]}]})
    assert _locs(r) == [["body", "modes", 0, "effective_mass"]]
    assert _locs(world.a.post(url, json={**two, "dof": ["translation"]})) == [["body", "dof"]]
    r = world.a.post(url, json={**base, "modes": [{**mode, "natural_freq_hz": 0.0}]})
    assert _locs(r) == [["body", "modes", 0, "natural_freq_hz"]]
    big = {"freq_hz": list(np.linspace(0, 100, 20000)), "static_mass": np.eye(8).tolist()}
    r = world.a.post(url, json=big)
    assert _locs(r) == [["body", "freq_hz"]] and "format=h5" in r.json()["detail"]
