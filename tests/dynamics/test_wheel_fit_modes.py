"""Issue #20 item 1 through the API: a ``wheel_fit`` on a synthetic 12-speed campaign whose Fx/Fy lines pass
a 150 Hz radial mode (transmissibility, ζ = 0.03) reports the fitted mode with its uncertainties and
per-harmonic flags; the waterfall figure (``…/analyses/{id}/figure?wheel_fit_id=``) and the Campbell diagram
(``POST …/dynamics/campbell`` with ``wheel_fit_id``) draw the fitted mode; what a caller may not read is
refused like what does not exist."""

from __future__ import annotations

import math
import tempfile
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from dmhub.science.dynamics.wheel import HarmonicTable
from dmhub.science.synth import StructuralMode, SynthWheelRun, WheelSynthSpec, synth_wheel_campaign
from tests.dynamics.conftest import World, run_job

RPM = 2 * math.pi / 60
MODE_HZ, ZETA = 150.0, 0.03
SPEEDS_RPM = np.linspace(1000.0, 4000.0, 12)
C_TRUE = {1.0: 5e-6, 2.0: 3e-7, 4.7: 8e-8}  # kg m; 4.7N crosses 150 Hz at 1915 rpm, 2N at 4500 rpm (flank)
STRUCTURE = {
    "rotor_mass_kg": 4.0,
    "radial_stiffness_n_m": 2.0e7,
    "i_rr_kg_m2": 0.02,
    "i_zz_kg_m2": 0.03,
    "rocking_stiffness_n_m_rad": 2.0e4,
}


def _npz(run: SynthWheelRun) -> bytes:
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "run.npz"
        np.savez(
            path,
            data=run.data,
            channel_names=np.array(run.channels),
            units=np.array(run.units),
            fs_hz=np.array(run.fs_hz),
        )
        return path.read_bytes()


@pytest.fixture(scope="module")
def fits(world: World) -> dict[str, Any]:
    """Supplier A's wheel, 12 constant-speed runs uploaded through the API, their waterfall, the joint
    fit with the mode (``mode_model`` auto, transmissibility gain) and the classic Ω² fit (``exclude``)."""
    a = world.a
    eq = a.post(
        f"{world.base}/equipment",
        json={
            "kind": "reaction_wheel",
            "name": "Mode RW",
            "properties": {"kind": "wheel", "speed_min_rpm": -6000, "speed_max_rpm": 6000},
        },
    )
    assert eq.status_code == 201, eq.text
    camp = a.post(
        f"{world.base}/equipment/{eq.json()['id']}/campaigns",
        json={"name": "mode campaign", "date": "2026-12-02", "method": "dynamometer_6axis"},
    )
    assert camp.status_code == 201, camp.text
    spec = WheelSynthSpec(
        harmonics=(
            HarmonicTable(
                "Fx", "N", h=np.array([2.0, 4.7]), coefficient=np.array([C_TRUE[2.0], C_TRUE[4.7]])
            ),
        ),
        static_imbalance_kg_m=C_TRUE[1.0],
        structural_modes=(StructuralMode(MODE_HZ, ZETA, kind="transmissibility", components=("Fx", "Fy")),),
        sensor_noise_rms=1e-3,
        broadband_rms=2e-3,
    )
    runs = synth_wheel_campaign(spec, SPEEDS_RPM * RPM, fs_hz=3000.0, duration_s=8.0, seed=20)
    run_ids = []
    for speed, run in zip(SPEEDS_RPM, runs, strict=True):
        r = a.post(
            f"{world.base}/campaigns/{camp.json()['id']}/runs",
            json={
                "name": f"{speed:.0f} rpm",
                "condition": {"speed_rpm": float(speed), "mode": "constant_speed"},
            },
        )
        assert r.status_code == 201, r.text
        run_ids.append(r.json()["id"])
        up = a.post(
            f"{world.base}/runs/{run_ids[-1]}/recordings",
            params={"filename": f"run-{speed:.0f}.npz"},
            content=_npz(run),
            headers={"content-type": "application/octet-stream"},
        )
        assert up.status_code == 201, up.text
    waterfall = run_job(
        a, world, "waterfall", {"run_ids": run_ids, "segment_s": 2.0, "window": "hanning", "overlap": 0.5}
    )
    waterfall_id = waterfall["result"]["analysis_id"]
    common = {
        "waterfall_analysis_id": waterfall_id,
        "components": ["Fx"],
        "static_imbalance_components": ["Fx"],
    }
    out: dict[str, Any] = {"equipment_id": eq.json()["id"], "waterfall_id": waterfall_id}
    for name, extra in (
        ("joint", {"mode_gain": "transmissibility"}),
        ("classic", {"mode_model": "exclude", "mode_freq_hz": [MODE_HZ]}),
    ):
        job = run_job(a, world, "wheel_fit", {**common, **extra})
        r = a.get(f"{world.base}/dynamics/results/{job['result']['dynamics_result_id']}")
        assert r.status_code == 200, r.text
        out[name] = r.json()
    return out


def _fx(result: dict[str, Any]) -> dict[str, Any]:
    return next(c for c in result["summary"]["components"] if c["name"] == "Fx")


def _by_h(component: dict[str, Any], h: float) -> dict[str, Any]:
    return min(component["harmonics"], key=lambda e: abs(e["h"] - h))


def test_the_joint_fit_reports_the_mode_with_uncertainties(fits: dict[str, Any]) -> None:
    fx = _fx(fits["joint"])
    assert fx["mode_model"] == "auto"
    assert len(fx["modes"]) == 1
    mode = fx["modes"][0]
    assert mode["kind"] == "fixed" and mode["gain"] == "transmissibility" and mode["detected"] is True
    assert mode["freq_hz"] == pytest.approx(MODE_HZ, rel=0.01)
    assert mode["damping_ratio"] == pytest.approx(ZETA, rel=0.25)
    # standard uncertainties: positive, finite and consistent with the error actually made
    assert 0 < mode["freq_standard_uncertainty_hz"] < 0.02 * MODE_HZ
    assert abs(mode["freq_hz"] - MODE_HZ) < 5 * mode["freq_standard_uncertainty_hz"] + 0.2
    assert 0 < mode["damping_standard_uncertainty"] < ZETA
    assert mode["inertia_ratio"] is None
    assert 0 <= fx["relative_residual"] < 0.1
    assert fx["n_flagged"] == 0
    for h, c in C_TRUE.items():
        entry = _by_h(fx, h)
        assert entry["coefficient"]["value"] == pytest.approx(c, rel=0.03)
        assert 0 < entry["coefficient_standard_error"]["value"] < 0.05 * c
        assert entry["coefficient_standard_error"]["unit"] == "kg m"
        assert entry["flagged"] is False and entry["flag_reason"] in (None, "")
        assert entry["speed_exponent"] == pytest.approx(2.0, abs=0.25)
        assert 0 <= entry["relative_residual"] < 0.1


def test_the_classic_fit_flags_the_harmonics_the_mode_bends(fits: dict[str, Any]) -> None:
    fx = _fx(fits["classic"])
    assert fx["mode_model"] == "exclude" and fx["modes"] == []
    assert fx["n_flagged"] >= 1
    flagged = [e for e in fx["harmonics"] if e["flagged"]]
    assert len(flagged) == fx["n_flagged"]
    assert all(isinstance(e["flag_reason"], str) and e["flag_reason"] for e in flagged)
    # 2N climbs the flank of the mode (r up to 0.89): its exponent is far from the Ω² law
    assert _by_h(fx, 2.0)["flagged"] is True
    assert _by_h(fx, 2.0)["speed_exponent"] > 2.5


def test_the_waterfall_figure_draws_the_fitted_mode(world: World, fits: dict[str, Any]) -> None:
    fit_id = fits["joint"]["id"]
    url = f"{world.base}/analyses/{fits['waterfall_id']}/figure"
    plain = world.a.get(url, params={"channel": "Fx"})
    assert plain.status_code == 200, plain.text
    assert not [t for t in plain.json()["data"] if t.get("meta", {}).get("role") == "fitted-mode"]
    r = world.a.get(url, params={"channel": "Fx", "wheel_fit_id": fit_id})
    assert r.status_code == 200, r.text
    figure = r.json()
    lines = [t for t in figure["data"] if t.get("meta", {}).get("role") == "fitted-mode"]
    assert len(lines) == 1
    mode = _fx(fits["joint"])["modes"][0]
    line = lines[0]
    assert line["meta"]["kind"] == "fixed"
    assert line["meta"]["freq_hz"] == pytest.approx(mode["freq_hz"])
    assert line["meta"]["freq_standard_uncertainty_hz"] == pytest.approx(mode["freq_standard_uncertainty_hz"])
    assert line["x"] == pytest.approx([mode["freq_hz"]] * 2)  # frequency on x [Hz], speed on y [rpm]
    assert line["y"] == pytest.approx([1000.0, 4000.0])
    assert "Hz" in line["name"] and "ζ" in line["name"]
    meta = figure["layout"]["meta"]
    assert meta["units"]["x"] == "Hz" and meta["units"]["y"] == "rpm"
    assert meta["fitted_modes_source"] == {"wheel_fit_id": fit_id, "component": "Fx"}
    assert meta["fitted_modes"][0]["freq_hz"] == pytest.approx(mode["freq_hz"])
    assert "Hz" in figure["layout"]["xaxis"]["title"]["text"]
    # the waterfall's Fy has no fit: the fit's only component is used, and said so
    r = world.a.get(url, params={"channel": "Fy", "wheel_fit_id": fit_id})
    assert r.status_code == 200 and r.json()["layout"]["meta"]["fitted_modes_source"]["component"] == "Fx"


def test_the_campbell_diagram_draws_the_fitted_mode(world: World, fits: dict[str, Any]) -> None:
    body = {"structure": STRUCTURE, "speed_max_rpm": 4000.0, "n_speeds": 81, "harmonics": [1, 2, 4.7]}
    plain = world.a.post(f"{world.base}/dynamics/campbell", json=body)
    assert plain.status_code == 200, plain.text
    r = world.a.post(f"{world.base}/dynamics/campbell", json={**body, "wheel_fit_id": fits["joint"]["id"]})
    assert r.status_code == 200, r.text
    figure = r.json()["figure"]
    lines = [t for t in figure["data"] if t["meta"]["role"] == "fitted-mode"]
    assert len(lines) == 1
    f_n = _fx(fits["joint"])["modes"][0]["freq_hz"]
    assert lines[0]["y"] == pytest.approx([f_n, f_n])  # speed on x [rpm], frequency on y [Hz]
    assert lines[0]["x"] == pytest.approx([0.0, 4000.0])
    meta = figure["layout"]["meta"]
    assert meta["units"] == {"x": "rpm", "y": "Hz"}
    assert meta["fitted_modes_source"]["component"] == "Fx"
    assert figure["layout"]["yaxis"]["range"][1] > f_n  # the mode is on the axis
    assert r.json()["crossings"] == plain.json()["crossings"]  # the diagram itself is unchanged


def _loc(r: Any) -> list[Any]:
    assert r.status_code == 422, r.text
    assert r.headers["content-type"].startswith("application/problem+json")
    return [e["loc"] for e in r.json()["errors"]]


def test_fitted_modes_the_caller_may_not_read_are_refused(world: World, fits: dict[str, Any]) -> None:
    fit_id = fits["joint"]["id"]
    url = f"{world.base}/analyses/{fits['waterfall_id']}/figure"
    # supplier B sees neither the waterfall nor the fit; another organisation's fit over a figure B may read
    # is refused exactly like an id that does not exist
    assert world.clients["supplier_b"].get(url, params={"wheel_fit_id": fit_id}).status_code == 404
    body = {"structure": STRUCTURE, "speed_max_rpm": 4000.0, "wheel_fit_id": fit_id}
    b = world.clients["supplier_b"].post(f"{world.base}/dynamics/campbell", json=body)
    missing = world.a.post(
        f"{world.base}/dynamics/campbell",
        json={**body, "wheel_fit_id": "00000000-0000-4000-8000-000000000000"},
    )
    assert _loc(b) == _loc(missing) == [["body", "wheel_fit_id"]]
    assert b.json()["detail"].replace(fit_id, "X") == missing.json()["detail"].replace(
        "00000000-0000-4000-8000-000000000000", "X"
    )
    # reviewers and viewers read every organisation's
    for persona in ("reviewer", "viewer"):
        r = world.clients[persona].get(url, params={"wheel_fit_id": fit_id})
        assert r.status_code == 200, (persona, r.text)
    assert _loc(world.a.get(url, params={"wheel_fit_id": fit_id, "wheel_fit_component": "Mz"})) == [
        ["query", "wheel_fit_component"]
    ]
    assert _loc(world.a.get(url, params={"wheel_fit_component": "Fx"})) == [["query", "wheel_fit_component"]]
    assert _loc(world.a.get(url, params={"wheel_fit_id": fit_id, "speed_index": 2})) == [
        ["query", "wheel_fit_id"]
    ]
    assert _loc(world.a.get(url, params={"wheel_fit_id": "not-a-uuid"})) == [["query", "wheel_fit_id"]]


def test_the_amplification_view_of_the_joint_fit(world: World, fits: dict[str, Any]) -> None:
    r = world.a.get(
        f"{world.base}/dynamics/results/{fits['joint']['id']}/figure",
        params={"component": "Fx", "view": "amplification"},
    )
    assert r.status_code == 200, r.text
    figure = r.json()
    roles = [t["meta"]["role"] for t in figure["data"]]
    assert roles.count("measured-amplification") == 3 and "fitted-amplification" in roles
    assert roles.count("fitted-mode") == 1
    assert figure["layout"]["meta"]["units"] == {"x": "Hz", "y": "1"}
    assert figure["layout"]["xaxis"]["type"] == "log" and figure["layout"]["yaxis"]["type"] == "log"
