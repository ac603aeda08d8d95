"""The ``gyro_validity`` job through the API: a small E_s map (2 amplitudes × 2 frequencies × 3 axis angles,
short simulations) of the TM-568 table-1 gyro equal to the science called directly, progress after every
grid point, the heatmap figure, 422s naming the field and who may see the result."""

from __future__ import annotations

import math
import uuid
from typing import Any

import numpy as np
import pytest

from dmhub.dynamics.kinds import run_gyro_validity
from dmhub.dynamics.schemas import GyroValidityParams
from dmhub.science.dynamics.gyro import CaseVibration, EtgParameters, craig_error, tuning_speed_rad_s
from tests.dynamics.conftest import World, locs, memory_limit, refused, refused_for_memory, run_job

PARAMS: dict[str, Any] = {
    "amplitudes_deg": [0.5, 5.0],
    "frequencies_hz": [0.5, 5.0],
    "duration_s": 0.2,  # E_s over 200 samples at 1 ms: a fraction of the memo's 2 s keeps the test short
    "rtol": 1e-9,
}


@pytest.fixture(scope="module")
def vmap(world: World) -> dict[str, Any]:
    job = run_job(world.a, world, "gyro_validity", PARAMS)
    r = world.a.get(f"{world.base}/dynamics/results/{job['result']['dynamics_result_id']}")
    assert r.status_code == 200, r.text
    return {"job": job, "result": r.json()}


def test_the_map_is_the_science_at_every_point(vmap: dict[str, Any]) -> None:
    summary = vmap["result"]["summary"]
    errors = np.array(summary["error_percent"]["value"])
    assert errors.shape == (3, 2, 2) and summary["error_percent"]["unit"] == "%"
    assert summary["axis_angles_deg"] == [0.0, 45.0, 90.0] and summary["n_points"] == 12
    table1 = EtgParameters.table1()
    assert summary["spin_rad_s"] == pytest.approx(tuning_speed_rad_s(table1), rel=1e-15)
    # two corners computed here with the science function, bit for bit the job's numbers
    for i, j, k in ((0, 0, 0), (2, 1, 1)):
        direct = craig_error(
            table1,
            CaseVibration(
                math.radians(PARAMS["amplitudes_deg"][j]),
                PARAMS["frequencies_hz"][k],
                math.radians([0.0, 45.0, 90.0][i]),
            ),
            duration_s=0.2,
            rtol=1e-9,
        )
        assert errors[i, j, k] == direct.error_percent
    # the small-amplitude points are far inside the memo's 1 % validity limit
    assert np.all(errors[:, 0, 0] < 0.1)
    assert [p["beta_deg"] for p in summary["panels"]] == [0.0, 45.0, 90.0]
    resolved = vmap["result"]["resolved"]
    assert resolved["parameters_source"] == "TM-568 table 1" and resolved["reference"] == "memo"
    assert resolved["start"] == "inertially_fixed" and resolved["duration_s"] == 0.2


def test_the_heatmap_figure(world: World, vmap: dict[str, Any]) -> None:
    r = world.a.get(f"{world.base}/dynamics/results/{vmap['result']['id']}/figure")
    assert r.status_code == 200, r.text
    figure = r.json()
    assert figure["layout"]["meta"]["kind"] == "gyro-validity"
    heatmaps = [t for t in figure["data"] if t["meta"]["role"] == "heatmap"]
    assert [t["meta"]["beta_deg"] for t in heatmaps] == pytest.approx([0.0, 45.0, 90.0])
    assert len([t for t in figure["data"] if t["meta"]["role"] == "contour"]) == 3
    assert figure["layout"]["meta"]["limit_percent"] == 1.0
    csv = world.a.get(f"{world.base}/dynamics/results/{vmap['result']['id']}/data", params={"format": "csv"})
    assert csv.status_code == 200 and csv.text.splitlines()[0].startswith(
        "axis_angle_deg [deg],amplitude_deg [deg]"
    )


def test_progress_is_reported_after_every_grid_point(world: World) -> None:
    class Recorder:
        job_id = uuid.uuid4()
        settings = world.app.state.settings
        blobs = world.app.state.blobs
        database = world.app.state.db
        inputs = ()

        def __init__(self) -> None:
            self.params = GyroValidityParams.model_validate(
                {**PARAMS, "amplitudes_deg": [1.0], "duration_s": 0.05}
            ).model_dump(mode="json")
            self.calls: list[tuple[float, str]] = []

        def progress(self, fraction: float, message: str) -> None:
            self.calls.append((fraction, message))

        def check_cancelled(self) -> None:
            return None

    ctx = Recorder()
    outcome = run_gyro_validity(ctx)  # type: ignore[arg-type]
    points = [c for c in ctx.calls if "E_s=" in c[1]]
    assert len(points) == 6  # 1 amplitude × 2 frequencies × 3 axis angles
    fractions = [f for f, _ in points]
    assert fractions == sorted(fractions) and fractions[-1] == pytest.approx(0.95)
    assert points[0][1].startswith("beta=0° phi0=1° f=0.5 Hz: E_s=")
    assert outcome.summary["n_points"] == 6


def test_gyro_validity_422s_name_the_field(world: World) -> None:
    p = refused(world.a, world, "gyro_validity", {**PARAMS, "amplitudes_deg": [0.5, 95.0]})
    assert locs(p) == [["body", "params", "amplitudes_deg", 1]]
    p = refused(world.a, world, "gyro_validity", {**PARAMS, "duration_s": 0.2005})
    assert "does not divide duration_s" in p["errors"][0]["msg"]
    p = refused(
        world.a,
        world,
        "gyro_validity",
        {**PARAMS, "frequencies_hz": list(np.arange(1.0, 51.0)), "amplitudes_deg": [1, 2, 3]},
    )
    assert "at most 400 per job" in p["errors"][0]["msg"]
    p = refused(world.a, world, "gyro_validity", {**PARAMS, "reference": "craig"})
    assert locs(p) == [["body", "params", "reference"]]
    stiff_gimbal = {
        "rotor_a_nms2": 5.7e-5,
        "rotor_b_nms2": 5.7e-5,
        "rotor_c_nms2": 1.06e-4,
        "gimbal_a1_nms2": 1e-7,
        "gimbal_b1_nms2": 1e-7,
        "gimbal_c1_nms2": 5e-7,  # A1 + B1 < C1: no tuning speed exists
        "stiffness_x1_nm_per_rad": 0.08,
        "stiffness_y1_nm_per_rad": 0.08,
    }
    p = refused(world.a, world, "gyro_validity", {**PARAMS, "parameters": stiff_gimbal})
    assert locs(p) == [["body", "params", "parameters"]] and "A1 + B1 - C1" in p["errors"][0]["msg"]
    p = refused(
        world.a, world, "gyro_validity", {**PARAMS, "parameters": {**stiff_gimbal, "rotor_a_nms2": -1}}
    )
    assert locs(p) == [["body", "params", "parameters", "rotor_a_nms2"]]
    wheel = world.a.post(f"{world.base}/equipment", json={"kind": "reaction_wheel", "name": "not a gyro"})
    p = refused(world.a, world, "gyro_validity", {**PARAMS, "equipment_id": wheel.json()["id"]})
    assert locs(p) == [["body", "params", "equipment_id"]] and "not an iru_gyro" in p["errors"][0]["msg"]


def test_a_suppliers_map_is_its_own(world: World, vmap: dict[str, Any]) -> None:
    result = vmap["result"]
    assert result["organisation_id"] == str(world.demo.organisation_ids["supplier_a"])
    assert result["equipment_id"] is None
    assert world.clients["supplier_b"].get(f"{world.base}/dynamics/results/{result['id']}").status_code == 404
    assert world.clients["viewer"].get(f"{world.base}/dynamics/results/{result['id']}").status_code == 200
    gyro = world.a.post(f"{world.base}/equipment", json={"kind": "iru_gyro", "name": "IRU-A"}).json()
    p = refused(world.clients["supplier_b"], world, "gyro_validity", {**PARAMS, "equipment_id": gyro["id"]})
    assert locs(p) == [["body", "params", "equipment_id"]]  # B cannot name A's gyro


def test_a_map_beyond_the_memory_limit_is_refused_and_one_within_runs(world: World) -> None:
    """Issue #15: one simulation holds ≈ 400 bytes per sample; with 1 MiB, 20 001 samples (8 MB) are
    refused naming sample_interval_s, the size and the limit, and the 201 samples of PARAMS run."""
    with memory_limit(world, 2**20):
        p = refused(world.a, world, "gyro_validity", {**PARAMS, "sample_interval_s": 1e-5})
        msg = refused_for_memory(p, ["sample_interval_s"], "1 MiB")
        assert "20001 samples" in msg and "MiB of working memory" in msg
        run_job(world.a, world, "gyro_validity", {**PARAMS, "amplitudes_deg": [1.0], "frequencies_hz": [1.0]})
