"""The ``budget.analyse`` job end to end on the demo budget (issue #21, items 3 and 4): the nominal
scenario fails, the job's numbers agree with the science called directly on the same inputs (and with
the exact FRF of the analytic structure), applying the allocation scale to the worst source makes it
pass, the speed sweep gives jitter against speed, results go stale when a model version is superseded."""

from __future__ import annotations

import io
from typing import Any

import h5py
import numpy as np
import pytest

from dmhub.budget import transfer_files
from dmhub.demo import budget as demo_budget
from dmhub.science.budget.frames import rotation_from_euler_deg, wrench_transform
from dmhub.science.budget.metrics import jitter_weight, metric_rms
from dmhub.science.budget.propagation import propagate_lines, propagate_psd
from dmhub.science.representations import representation_from_dict
from dmhub.science.units import rpm_to_rad_s
from tests.budget.world import World, problem_locs
from tests.support import start_job, wait_job


def _run(world: World, params: dict[str, Any]) -> dict[str, Any]:
    job = start_job(world.reviewer, world.base, "budget.analyse", params)
    done = wait_job(world.reviewer, world.base, job["id"], timeout=120.0)
    assert done["status"] == "succeeded", done
    r = world.reviewer.get(f"{world.b}/results/{done['result']['budget_result_id']}")
    assert r.status_code == 200, r.text
    body: dict[str, Any] = r.json()
    return body


def _params(world: World, scenario: str, **kw: Any) -> dict[str, Any]:
    return {
        "scenario_id": str(world.budget.scenario_ids[scenario]),
        "transfer_function_id": str(world.budget.transfer_function_id),
        **kw,
    }


def _direct(world: World, scale: dict[str, float] | None = None, *, exact: bool = False) -> dict[str, float]:
    """The jitter of each LOS output computed here from the demo's definitions with the science functions:
    every source's lines (wheels at 3000 rpm, 1× lines at 50 Hz of the four wheels in power) and PSD."""
    scale = scale or {}
    f = demo_budget.demo_grid()
    H = demo_budget.demo_structure().frf(f)
    out = {}
    sources = []
    for k in range(4):
        angle = 45.0 + 90.0 * k
        r = (np.cos(np.radians(angle)) * 0.5, np.sin(np.radians(angle)) * 0.5, -0.2)
        R = rotation_from_euler_deg(0.0, demo_budget.PYRAMID_TILT_DEG, angle)
        sources.append((f"RW{k + 1}", wrench_transform(r, R), demo_budget.wheel_representations(), 3000.0))
    sources.append(
        ("CC1", wrench_transform((0.0, 0.4, 0.6), np.eye(3)), demo_budget.cryocooler_representations(), None)
    )
    lines_by_f: dict[float, list[np.ndarray]] = {}
    psd = np.zeros((f.size, 2))
    for label, T, reps, rpm in sources:
        W: dict[float, np.ndarray] = {}
        S = np.zeros((f.size, 6, 6))
        for raw in reps:
            rep = representation_from_dict(raw)
            dof = transfer_files.DOFS.index(raw["axis"])
            if raw["kind"] == "continuous_spectrum":
                S[:, dof, dof] = rep.to_spectrum(quantity="psd", freq_hz=f).value
                continue
            got = rep.to_lines(quantity="line_0p", speed_rad_s=None if rpm is None else rpm_to_rad_s(rpm))
            for fk, a in zip(got.freq_hz, got.amplitude, strict=True):
                W.setdefault(round(float(fk), 9), np.zeros(6, complex))[dof] += a * scale.get(label, 1.0)
        psd += np.real(np.einsum("fmm->fm", propagate_psd(H, T, S))) * scale.get(label, 1.0) ** 2
        freqs = np.array(sorted(W))
        if exact:
            Hk = demo_budget.demo_structure().frf(freqs)
            y = np.einsum("nmk,kl,nl->nm", Hk, T, np.array([W[x] for x in freqs]))
        else:
            y = propagate_lines(f, H, T, freqs, np.array([W[x] for x in freqs]))
        for x, yk in zip(freqs, y, strict=True):
            lines_by_f.setdefault(float(x), []).append(yk)
    lf = np.array(sorted(lines_by_f))
    amp = np.array([np.sqrt(np.sum(np.abs(np.array(lines_by_f[x])) ** 2, axis=0)) for x in lf])
    for m, name in enumerate(("camera.los_x", "camera.los_y")):
        out[name] = metric_rms(f, psd[:, m], lambda x: jitter_weight(x, 1.0), lf, amp[:, m])
    return out


def test_the_nominal_scenario_fails_and_agrees_with_the_science(world: World) -> None:
    result = _run(world, _params(world, "nominal"))
    s = result["summary"]
    assert result["verdict"] == "fail" and result["draft"] is False and result["stale"] is False
    values = {m["output"]: m["value"] for m in s["metrics"]}
    direct = _direct(world)
    for name, value in values.items():
        assert value == pytest.approx(direct[name], rel=1e-9), (name, value, direct[name])
    exact = _direct(world, exact=True)  # the FRF at the line frequencies, not interpolated on the grid
    for name, value in values.items():
        assert value == pytest.approx(exact[name], rel=0.03)
    assert any(m["verdict"] == "fail" for m in s["metrics"])
    top = s["contributions"][0]
    assert top["source"] == "CC1" and top["share"] > 0.5
    # provenance: every version's content hash, the transfer function's blob, the configuration
    kinds = {i["kind"] for i in result["inputs"]}
    assert {"model_version", "budget_transfer_function", "budget_configuration"} <= kinds
    tf = world.reviewer.get(f"{world.b}/transfer-functions/{world.budget.transfer_function_id}").json()
    assert {"kind": "budget_transfer_function", "id": tf["id"], "sha256": tf["sha256"]} in result["inputs"]
    assert "dmhub" in result["software_version"]
    # the arrays
    raw = world.reviewer.get(f"{world.b}/results/{result['id']}/data")
    assert raw.status_code == 200 and raw.headers["content-type"] == "application/x-hdf5"
    with h5py.File(io.BytesIO(raw.content), "r") as h:
        assert h["psd_source"].shape == (5, h["f_hz"].shape[0], 2)
        cum = h["cumulative_rms"][()]
        assert np.all(np.diff(cum, axis=0) >= -1e-18)
    csv = world.reviewer.get(f"{world.b}/results/{result['id']}/data", params={"format": "csv"})
    assert csv.status_code == 200 and csv.text.startswith("f_hz,psd_camera.los_x")
    world.extra["nominal"] = result


def test_the_allocation_of_the_worst_source_makes_it_pass(world: World) -> None:
    result = world.extra.get("nominal") or _run(world, _params(world, "nominal"))
    s = result["summary"]
    failing = [m for m in s["metrics"] if m["verdict"] == "fail"]
    worst = max(failing, key=lambda m: m["value"] / m["limit"])
    scales = {
        a["source"]: a["scale"]
        for a in s["allocation"]
        if a["output"] == worst["output"] and a["metric"] == worst["metric"]
    }
    assert scales["CC1"] is not None and 0 < scales["CC1"] < 1
    # the smallest scale over the failing metrics, applied to the cryocooler alone: every metric passes
    k = min(
        a["scale"]
        for a in s["allocation"]
        if a["source"] == "CC1"
        and any(m["output"] == a["output"] and m["verdict"] == "fail" for m in failing)
    )
    scaled = _direct(world, {"CC1": k * (1 - 1e-9)})
    for m in s["metrics"]:
        assert scaled[m["output"]] <= m["limit"] * (1 + 1e-12), (m, scaled)
    at_limit = _direct(world, {"CC1": k})
    assert max(at_limit[m["output"]] / m["limit"] for m in failing) == pytest.approx(1.0, rel=1e-9)


def test_the_speed_sweep_gives_jitter_against_speed(world: World) -> None:
    result = _run(world, _params(world, "wheel speed sweep", summation="coherent_worst"))
    sweep = result["summary"]["sweep"]
    assert len(sweep["speeds_rpm"]) == 13 and len(sweep["values"]) == 13
    speeds = [c["RWA"] for c in sweep["speeds_rpm"]]
    assert speeds == [1000.0 + 250.0 * k for k in range(13)]
    worst = sweep["worst"]
    values = np.array(sweep["values"])
    assert np.max(values[:, 0]) >= values[worst, 0] - 1e-18 or np.max(values[:, 1]) >= values[worst, 1]
    # each metric at its own worst speed; the arrays at the overall worst combination, stated
    for j, m in enumerate(result["summary"]["metrics"]):
        assert m["worst_speeds_rpm"] == sweep["speeds_rpm"][int(np.argmax(values[:, j]))]
        assert m["value"] == pytest.approx(float(np.max(values[:, j])), rel=1e-12)
    assert result["summary"]["computed_at_speeds_rpm"] == sweep["speeds_rpm"][worst]


def test_bad_parameters_are_422_naming_the_field(world: World) -> None:
    for params, field in (
        ({**_params(world, "nominal"), "scenario_id": str(world.budget.point_id)}, "scenario_id"),
        (
            {**_params(world, "nominal"), "transfer_function_id": str(world.budget.point_id)},
            "transfer_function_id",
        ),
        ({**_params(world, "nominal"), "coupling": "dynamic_mass"}, "coupling"),
        ({**_params(world, "nominal"), "f_max_hz": 1e5}, "f_max_hz"),
        ({**_params(world, "nominal"), "summation": "max"}, "summation"),
    ):
        r = world.reviewer.post(f"{world.base}/jobs", json={"kind": "budget.analyse", "params": params})
        assert r.status_code == 422, (params, r.text)
        assert any(field in [str(x) for x in loc] for loc in problem_locs(r.json())), r.json()
    r = world.clients["supplier_a"].post(
        f"{world.base}/jobs", json={"kind": "budget.analyse", "params": _params(world, "nominal")}
    )
    assert r.status_code == 403


def test_a_result_goes_stale_when_a_version_it_used_is_superseded(world: World) -> None:
    """Approving version 2 of the cryocooler's model (review workflow: submit, start review, approve)
    supersedes version 1: the earlier result reads stale, naming it; a new analysis uses version 2."""
    from dmhub.disturbance_models import service as dm_service
    from dmhub.disturbance_models.models import DisturbanceModel, ModelVersion
    from dmhub.model_documents import service as doc_service
    from dmhub.reviews import service as reviews

    result = world.extra.get("nominal") or _run(world, _params(world, "nominal"))
    assert result["stale"] is False
    with world.app.state.db.session() as s:
        model = s.get(DisturbanceModel, world.budget.cryo_model_id)
        assert model is not None
        v1 = s.query(ModelVersion).filter_by(model_id=model.id, number=1).one()
        v1_id = str(v1.id)
        v2 = dm_service.create_version(
            session=s,
            model=model,
            new=dm_service.NewVersion(
                representations=v1.representations,
                conditions=v1.conditions,
                variation=None,
                provenance={"method": "manual", "sources": [], "parameters": {}},
                notes="version 2 (same lines, re-issued)",
            ),
            actor_id=None,
        )
        doc_service.save(s, version=v2, data=demo_budget._document(model, v2, "CC-1 v2"), actor_id=None)
        s.flush()
        for action in ("submit", "start_review", "approve"):
            reviews.apply_transition(
                session=s, version=v2, model=model, action=action, actor=None, reason="re-issued", access=None
            )
            s.refresh(v2)
        v2_id = str(v2.id)
    assert v2_id != v1_id
    again = world.reviewer.get(f"{world.b}/results/{result['id']}").json()
    assert again["stale"] is True and again["stale_versions"] == [v1_id]
    listed = world.reviewer.get(f"{world.b}/results").json()["items"]
    assert next(r for r in listed if r["id"] == result["id"])["stale"] is True
    fresh = _run(world, _params(world, "nominal"))
    assert fresh["stale"] is False and v2_id in fresh["summary"]["configuration"]["sources"][-1]["version_id"]


def _upload_coupled(world: World, name: str, m_s: float, m_d: float) -> str:
    labels = ["RW1", "RW2", "RW3", "RW4", "CC1"]
    data = demo_budget.demo_transfer_function(labels)
    k = 6 * len(labels)
    eye = np.broadcast_to(np.eye(k), (data.f_hz.size, k, k))
    buffer = io.BytesIO()
    with h5py.File(buffer, "w") as f:
        f["f_hz"] = data.f_hz
        f["H"] = data.H
        f["outputs"] = np.array(data.outputs, dtype=h5py.string_dtype())
        f["inputs"] = np.array(data.inputs, dtype=h5py.string_dtype())
        f["units"] = np.array(data.units, dtype=h5py.string_dtype())
        f["SM"] = m_s * eye
        f["DM"] = m_d * eye
    r = world.reviewer.post(
        f"{world.b}/transfer-functions",
        files={"file": ("coupled.h5", io.BytesIO(buffer.getvalue()))},
        data={"name": name},
    )
    assert r.status_code == 201, r.text
    assert r.json()["has_structure_mass"] and r.json()["has_source_mass"]
    return str(r.json()["id"])


def test_dynamic_mass_coupling_scales_by_the_mass_ratio(world: World) -> None:
    """ˢM = m_s·I, ᴰM = m_d·I: eq. 6.4-1 gives H·m_s/(m_s + m_d), so every metric scales by that ratio;
    with ᴰM = 0 the coupled form is the uncoupled one."""
    base = _run(world, _params(world, "nominal"))
    base_values = {m["output"]: m["value"] for m in base["summary"]["metrics"]}
    for name, m_s, m_d in (("coupled none", 50.0, 0.0), ("coupled heavy", 50.0, 30.0)):
        tf_id = _upload_coupled(world, name, m_s, m_d)
        result = _run(
            world, {**_params(world, "nominal", coupling="dynamic_mass"), "transfer_function_id": tf_id}
        )
        assert result["summary"]["coupling"] == "dynamic_mass"
        for m in result["summary"]["metrics"]:
            assert m["value"] == pytest.approx(base_values[m["output"]] * m_s / (m_s + m_d), rel=1e-9)


def test_a_grid_not_covering_the_models_frequencies_is_refused(world: World) -> None:
    """The cryocooler's lines at 90 and 135 Hz and its 1 … 500 Hz PSD lie beyond a 1 … 60 Hz grid: 422 on
    transfer_function_id; with an explicit band they are left out and the job runs."""
    data = demo_budget.demo_transfer_function(["RW1", "RW2", "RW3", "RW4", "CC1"])
    keep = data.f_hz <= 60.0
    buffer = io.BytesIO()
    with h5py.File(buffer, "w") as f:
        f["f_hz"] = data.f_hz[keep]
        f["H"] = data.H[keep]
        for name in ("outputs", "inputs", "units"):
            f[name] = np.array(getattr(data, name), dtype=h5py.string_dtype())
    r = world.reviewer.post(
        f"{world.b}/transfer-functions",
        files={"file": ("short.h5", io.BytesIO(buffer.getvalue()))},
        data={"name": "short grid"},
    )
    assert r.status_code == 201, r.text
    params = {**_params(world, "nominal"), "transfer_function_id": r.json()["id"]}
    r = world.reviewer.post(f"{world.base}/jobs", json={"kind": "budget.analyse", "params": params})
    assert r.status_code == 422, r.text
    assert ["body", "params", "transfer_function_id"] in problem_locs(r.json())
    assert "outside the transfer function's grid" in r.json()["detail"] or "beyond" in r.json()["detail"]
    result = _run(world, {**params, "f_min_hz": 1.0, "f_max_hz": 59.5})
    assert result["summary"]["band_hz"] == [1.0, 59.5]
    r = world.reviewer.post(
        f"{world.base}/jobs", json={"kind": "budget.analyse", "params": {**params, "f_max_hz": 60.0}}
    )
    assert r.status_code == 422 and ["body", "params", "f_max_hz"] in problem_locs(r.json())
