"""The ``dynamics_evaluate`` job: a representation, or the axes of a disturbance-model version, evaluated to a
long time series, a spectrum and lines, stored as an HDF5 result read through ``…/dynamics/results/{id}``
(get, data as HDF5 and CSV, figure) — the numbers bit for bit those of the science's own methods (and of the
instant ``POST …/dynamics/evaluate`` where it may answer); the instant evaluation refuses what is too large
and names the job; progress before every axis × output, and a cancel ends the job while a long science call
runs; 422s name the field; a supplier sees only its own results."""

from __future__ import annotations

import io
import math
import time
import uuid
from typing import Any

import numpy as np
import pytest

from dmhub.analyses.defaults import format_bytes
from dmhub.analyses.results import read_hdf5
from dmhub.dynamics.kinds import run_dynamics_evaluate
from dmhub.dynamics.kinds.evaluate import evaluate_working_bytes
from dmhub.dynamics.schemas import (
    INSTANT_SERIES_SAMPLES,
    INSTANT_SPECTRUM_BINS,
    JOB_SERIES_SAMPLES,
    DynamicsEvaluateParams,
)
from dmhub.jobs.registry import JobCancelled
from dmhub.science.representations import HarmonicModel, LineSpectrum, representation_from_dict
from tests.dynamics.conftest import (
    World,
    locs,
    memory_limit,
    refused,
    refused_for_memory,
    run_job,
    start,
    wait,
)

RPM = 2 * math.pi / 60
GYRO = {
    "kind": "isolated_gyro_lines",
    "axis": "Fx",
    "unit": "N",
    "spin_rate_hz": [155.0, 155.3, 155.7],
    "imbalance_force_n": [0.01, 0.012, 0.009],
    "natural_freq_hz": 60.0,
    "damping_ratio": 0.1,
}
STEPPER = {
    "kind": "stepper_drive",
    "axis": "Mz",
    "unit": "N m",
    "pulse_rate_hz": 64.1,
    "pulse_width_s": 0.005,
    "motor_model": "torque_pulse",
    "pulse_torque_n_m": 0.05,
    "motor_inertia_kg_m2": 2e-5,
    "load_inertia_kg_m2": 5.0,
    "gear_stiffness_n_m_rad": 5e4,
    "gear_damping_n_m_s_rad": 60.0,
    "settle_s": 0.2,
}
GYRO_JOB = {
    "representation": GYRO,
    "outputs": ["time_series", "spectrum", "lines"],
    "fs_hz": 2000.0,
    "duration_s": 25.0,  # 50 000 samples
    "phase_seed": 11,
    "delta_f_hz": 0.1,
    "f_min_hz": 150.0,
    "n_bins": 100,
}
HARMONIC = HarmonicModel(
    axis="Fy", unit="N", h=(1.0, 2.0, 4.87), coefficient=(2.5e-6, 1.5e-7, 3e-8), labels=("1N", "2N", "cage")
)
LINES = LineSpectrum(
    axis="Mz", unit="N m", freq_hz=(12.5, 40.0), amplitude=(1e-3, 5e-4), amplitude_meaning="rms"
)


@pytest.fixture(scope="module")
def gyro(world: World) -> dict[str, Any]:
    job = run_job(world.a, world, "dynamics_evaluate", GYRO_JOB)
    rid = job["result"]["dynamics_result_id"]
    r = world.a.get(f"{world.base}/dynamics/results/{rid}")
    assert r.status_code == 200, r.text
    data = world.a.get(f"{world.base}/dynamics/results/{rid}/data")
    assert data.status_code == 200 and data.headers["content-type"] == "application/x-hdf5"
    return {"job": job, "id": rid, "result": r.json(), "data": read_hdf5(io.BytesIO(data.content))}


@pytest.fixture(scope="module")
def version(world: World) -> dict[str, Any]:
    r = world.a.post(f"{world.base}/equipment", json={"kind": "reaction_wheel", "name": "RW evaluated"})
    assert r.status_code == 201, r.text
    eq = r.json()["id"]
    r = world.a.post(
        f"{world.base}/equipment/{eq}/models", json={"item": "disturbance_vibration", "name": "m"}
    )
    assert r.status_code == 201, r.text
    model_id = r.json()["id"]
    body = {"representations": [HARMONIC.to_dict(), LINES.to_dict()]}
    r = world.a.post(f"{world.base}/models/{model_id}/versions", json=body)
    assert r.status_code == 201, r.text
    return {"equipment_id": eq, "model_id": model_id, "version": r.json()}


# --- a representation ---------------------------------------------------------------------------------------


def test_the_job_is_the_science_bit_for_bit(gyro: dict[str, Any]) -> None:
    rep = representation_from_dict(GYRO)
    data = gyro["data"]
    assert data.kind == "dynamics_evaluate" and data.channels == ("Fx",) and data.channel_units == ("N",)
    ts = rep.to_time_series(fs_hz=2000.0, duration_s=25.0, phase_seed=11)
    np.testing.assert_array_equal(data.table("time_series").array("value").data[0], ts.data)
    np.testing.assert_array_equal(data.axes["time_s"].values, ts.time_s)
    grid = 150.0 + 0.1 * np.arange(100)
    spectrum = rep.to_spectrum(quantity="narrowband_rms", freq_hz=grid, delta_f_hz=0.1)
    np.testing.assert_array_equal(data.table("spectrum").array("value").data[0], spectrum.value)
    np.testing.assert_array_equal(data.axes["freq_hz"].values, grid)
    assert data.table("spectrum").array("value").unit == ("N rms",)
    lines = rep.to_lines(quantity="line_0p")
    table = data.table("lines")
    np.testing.assert_array_equal(table.array("freq_hz").data, lines.freq_hz)
    np.testing.assert_array_equal(table.array("amplitude").data, lines.amplitude)
    assert list(table.array("channel").data) == ["Fx"] * 3 and set(table.array("unit").data) == {"N 0-p"}
    summary = gyro["result"]["summary"]
    fx = summary["axes"][0]
    assert fx["time_series"]["n_samples"] == 50_000 and fx["time_series"]["phase_seed"] == 11
    assert fx["time_series"]["phase_source"] == "random"
    assert fx["time_series"]["max_abs"] == {"value": float(np.max(np.abs(ts.data))), "unit": "N"}
    assert fx["time_series"]["rms"]["value"] == pytest.approx(float(np.sqrt(np.mean(ts.data**2))), rel=1e-15)
    assert fx["spectrum"]["freq_of_max_hz"] == pytest.approx(155.3, abs=0.051)
    assert fx["lines"]["n_lines"] == 3 and summary["outputs"] == ["time_series", "spectrum", "lines"]
    result = gyro["result"]
    assert result["kind"] == "dynamics_evaluate" and result["equipment_id"] is None
    assert result["tables"] == {
        "time_series": ["value"],
        "spectrum": ["value"],
        "lines": ["channel", "freq_hz", "amplitude", "phase_rad", "label", "unit"],
    }
    assert result["resolved"]["n_samples"] == 50_000 and result["inputs"] == []


def test_the_job_equals_the_instant_evaluation(world: World, gyro: dict[str, Any]) -> None:
    r = world.a.post(
        f"{world.base}/dynamics/evaluate",
        json={
            "representation": GYRO,
            "output": "time_series",
            "fs_hz": 2000.0,
            "duration_s": 25.0,
            "phase_seed": 11,
            "max_points": 200_000,  # above the 50 000 samples: the series itself, not an envelope
        },
    )
    assert r.status_code == 200, r.text
    instant = r.json()["time_series"]
    assert instant["decimated"] is False
    np.testing.assert_array_equal(instant["value"], gyro["data"].table("time_series").array("value").data[0])


def test_results_routes_read_the_evaluation(world: World, gyro: dict[str, Any]) -> None:
    url = f"{world.base}/dynamics/results/{gyro['id']}"
    listed = world.a.get(f"{world.base}/dynamics/results", params={"kind": "dynamics_evaluate"})
    assert listed.status_code == 200 and gyro["id"] in [x["id"] for x in listed.json()["items"]]
    r = world.a.get(f"{url}/data", params={"format": "csv", "table": "spectrum"})
    assert r.status_code == 200, r.text
    lines = r.text.splitlines()
    assert lines[0] == "freq_hz [Hz],Fx value [N rms]" and len(lines) == 101
    assert float(lines[1].split(",")[0]) == 150.0
    r = world.a.get(f"{url}/data", params={"format": "csv", "table": "lines"})
    assert r.status_code == 200 and r.text.splitlines()[0].startswith("line,")
    fig = world.a.get(f"{url}/figure").json()  # the first output: the time series
    assert fig["layout"]["meta"]["view"] == "time_series" and fig["layout"]["meta"]["decimated"] is True
    assert sum(len(t["x"]) for t in fig["data"]) <= 4000
    fig = world.a.get(f"{url}/figure", params={"view": "spectrum", "max_points": 50}).json()
    assert (
        fig["layout"]["meta"]["view"] == "spectrum"
        and fig["layout"]["meta"]["dynamics_result_id"] == gyro["id"]
    )
    fig = world.a.get(f"{url}/figure", params={"view": "lines", "component": "Fx"}).json()
    assert fig["layout"]["meta"]["view"] == "lines"
    r = world.a.get(f"{url}/figure", params={"component": "Fy"})
    assert r.status_code == 422 and locs(r.json()) == [["query", "component"]]


# --- a disturbance-model version ----------------------------------------------------------------------------


def test_a_version_is_evaluated_axis_by_axis(world: World, version: dict[str, Any]) -> None:
    v = version["version"]
    params = {
        "model_version_id": v["id"],
        "outputs": ["time_series", "lines"],
        "speed_rpm": 3000.0,
        "fs_hz": 1000.0,
        "duration_s": 4.0,
        "phase_seed": 5,
    }
    job = run_job(world.a, world, "dynamics_evaluate", params)
    rid = job["result"]["dynamics_result_id"]
    result = world.a.get(f"{world.base}/dynamics/results/{rid}").json()
    assert result["equipment_id"] == version["equipment_id"]
    assert result["inputs"] == [{"kind": "model_version", "id": v["id"], "sha256": v["content_sha256"]}]
    assert result["summary"]["source"]["version_number"] == 1
    data = read_hdf5(io.BytesIO(world.a.get(f"{world.base}/dynamics/results/{rid}/data").content))
    assert data.channels == ("Fy", "Mz") and data.channel_units == ("N", "N m")
    speed = 3000.0 * RPM
    for k, rep in enumerate((HARMONIC, LINES)):  # axis k takes phase_seed + k (as the version's time series)
        ts = rep.to_time_series(fs_hz=1000.0, duration_s=4.0, phase_seed=5 + k, speed_rad_s=speed)
        np.testing.assert_array_equal(data.table("time_series").array("value").data[k], ts.data)
        assert result["summary"]["axes"][k]["time_series"]["phase_seed"] == 5 + k
    table = data.table("lines")
    mine = table.array("channel").data == "Fy"
    np.testing.assert_array_equal(
        table.array("amplitude").data[mine], HARMONIC.to_lines(speed_rad_s=speed).amplitude
    )
    # one axis only
    job = run_job(world.a, world, "dynamics_evaluate", {**params, "axes": ["Mz"]})
    data = read_hdf5(
        io.BytesIO(
            world.a.get(f"{world.base}/dynamics/results/{job['result']['dynamics_result_id']}/data").content
        )
    )
    assert data.channels == ("Mz",)
    ts = LINES.to_time_series(fs_hz=1000.0, duration_s=4.0, phase_seed=5)
    np.testing.assert_array_equal(data.table("time_series").array("value").data[0], ts.data)
    # the other supplier may neither evaluate the version nor read the result
    b = world.clients["supplier_b"]
    assert b.get(f"{world.base}/dynamics/results/{rid}").status_code == 404
    p = refused(b, world, "dynamics_evaluate", params)
    assert locs(p) == [["body", "params", "model_version_id"]]


# --- the instant evaluation's limit -------------------------------------------------------------------------


def test_the_instant_evaluation_refuses_what_is_too_large_and_names_the_job(world: World) -> None:
    url = f"{world.base}/dynamics/evaluate"
    body = {"representation": GYRO, "output": "time_series", "fs_hz": 8000.0, "phase_seed": 1}
    r = world.a.post(url, json={**body, "duration_s": INSTANT_SERIES_SAMPLES / 8000.0 + 1.0})
    assert r.status_code == 422 and locs(r.json()) == [["body", "duration_s"]]
    detail = r.json()["detail"]
    assert f"at most {INSTANT_SERIES_SAMPLES} samples" in detail and '"dynamics_evaluate"' in detail
    assert f"up to {JOB_SERIES_SAMPLES} samples" in detail
    r = world.a.post(url, json={**body, "duration_s": INSTANT_SERIES_SAMPLES / 8000.0})  # at the limit: fine
    assert r.status_code == 200, r.text
    r = world.a.post(
        url, json={"representation": STEPPER, "output": "time_series", "fs_hz": 3000.0, "duration_s": 400.0}
    )
    assert r.status_code == 422 and "1000000 samples for a stepper drive" in r.json()["detail"]
    assert "dynamics_evaluate" in r.json()["detail"]
    r = world.a.post(
        url,
        json={
            "representation": GYRO,
            "output": "spectrum",
            "delta_f_hz": 0.01,
            "n_bins": INSTANT_SPECTRUM_BINS + 1,
        },
    )
    assert r.status_code == 422 and locs(r.json()) == [["body", "n_bins"]]
    assert "dynamics_evaluate" in r.json()["detail"]


# --- progress and cancellation (the run function both runners call) -----------------------------------------


class Recorder:
    """The job context of a runner, recording progress; ``cancel_after`` check_cancelled calls raise."""

    def __init__(self, world: World, params: dict[str, Any], cancel_after: int | None = None) -> None:
        self.job_id = uuid.uuid4()
        self.settings = world.app.state.settings
        self.blobs = world.app.state.blobs
        self.database = world.app.state.db
        self.inputs = ()
        self.params = DynamicsEvaluateParams.model_validate(params).model_dump(mode="json")
        self.calls: list[tuple[float, str]] = []
        self.checks = 0
        self.cancel_after = cancel_after

    def progress(self, fraction: float, message: str) -> None:
        self.calls.append((fraction, message))
        self.check_cancelled()

    def check_cancelled(self) -> None:
        self.checks += 1
        if self.cancel_after is not None and self.checks > self.cancel_after:
            raise JobCancelled()


def test_progress_before_every_axis_and_output(world: World) -> None:
    ctx = Recorder(world, {**GYRO_JOB, "duration_s": 1.0})
    outcome = run_dynamics_evaluate(ctx)  # type: ignore[arg-type]
    steps = [m for _, m in ctx.calls if m.startswith("axis Fx")]
    assert steps == [
        "axis Fx (isolated_gyro_lines): time series of 2000 samples",
        "axis Fx (isolated_gyro_lines): spectrum of 100 bins",
        "axis Fx (isolated_gyro_lines): lines",
    ]
    fractions = [f for f, _ in ctx.calls]
    assert fractions == sorted(fractions) and fractions[-1] == pytest.approx(0.97)
    assert outcome.summary["axes"][0]["time_series"]["n_samples"] == 2000


def test_a_cancel_ends_the_job_during_a_long_science_call(world: World) -> None:
    # a stepper drive integrated over 300 000 samples (about 2 s): the cancel comes at the first poll
    params = {"representation": STEPPER, "fs_hz": 3000.0, "duration_s": 100.0}
    ctx = Recorder(world, params, cancel_after=1)
    t0 = time.perf_counter()
    with pytest.raises(JobCancelled):
        run_dynamics_evaluate(ctx)  # type: ignore[arg-type]
    assert time.perf_counter() - t0 < 1.0
    assert [m for _, m in ctx.calls][-1] == "axis Mz (stepper_drive): time series of 300000 samples"


def test_a_cancelled_job_through_the_api_stores_nothing(world: World) -> None:
    params = {"representation": STEPPER, "fs_hz": 3000.0, "duration_s": 100.0}
    job = start(world.a, world, "dynamics_evaluate", params)
    deadline = time.monotonic() + 30
    while world.a.get(f"{world.base}/jobs/{job['id']}").json()["status"] == "queued":
        assert time.monotonic() < deadline
        time.sleep(0.05)
    r = world.a.post(f"{world.base}/jobs/{job['id']}/cancel")
    assert r.status_code == 200, r.text
    done = wait(world.a, world, job["id"], timeout=10)
    assert done["status"] == "cancelled" and not done.get("result")


# --- 422s ---------------------------------------------------------------------------------------------------


def test_dynamics_evaluate_422s_name_the_field(world: World, version: dict[str, Any]) -> None:
    def loc_of(params: dict[str, Any]) -> list[list[Any]]:
        return locs(refused(world.a, world, "dynamics_evaluate", params))

    ts = {"fs_hz": 1000.0, "duration_s": 1.0}
    assert loc_of({**ts}) == [["body", "params"]]  # neither source
    assert loc_of({**ts, "representation": GYRO, "model_version_id": version["version"]["id"]}) == [
        ["body", "params"]
    ]
    assert loc_of({"representation": GYRO}) == [["body", "params"]]  # time series without fs_hz
    assert loc_of({**ts, "representation": {**GYRO, "damping_ratio": 1.5}}) == [
        ["body", "params", "representation", "damping_ratio"]
    ]
    assert loc_of({**ts, "representation": {**GYRO, "kind": "nonsense"}}) == [
        ["body", "params", "representation", "kind"]
    ]
    assert loc_of({"representation": GYRO, "fs_hz": 200.0, "duration_s": 1.0, "phase_seed": 1}) == [
        ["body", "params", "fs_hz"]
    ]  # 155 Hz lines would alias
    assert loc_of({**ts, "representation": GYRO}) == [["body", "params", "phase_seed"]]  # no phases given
    too_long = {"fs_hz": 8000.0, "duration_s": JOB_SERIES_SAMPLES / 8000.0 + 1, "phase_seed": 1}
    assert loc_of({**too_long, "representation": GYRO}) == [["body", "params", "duration_s"]]
    v = version["version"]["id"]
    assert loc_of({**ts, "model_version_id": v, "phase_seed": 1}) == [["body", "params", "speed_rpm"]]
    assert loc_of({**ts, "model_version_id": v, "axes": ["Fy", "Fq"], "speed_rpm": 100}) == [
        ["body", "params", "axes", 1]
    ]
    assert loc_of({**ts, "model_version_id": str(uuid.uuid4())}) == [["body", "params", "model_version_id"]]
    psd = {"representation": GYRO, "outputs": ["spectrum"], "spectrum_quantity": "psd", "delta_f_hz": 1.0}
    assert loc_of(psd) == [["body", "params", "spectrum_quantity"]]
    assert loc_of({"representation": STEPPER, "outputs": ["lines"]}) == [["body", "params", "f_max_hz"]]
    assert loc_of({**ts, "representation": GYRO, "phase_seed": 1, "equipment_id": str(uuid.uuid4())}) == [
        ["body", "params", "equipment_id"]
    ]


def test_an_evaluation_beyond_the_memory_limit_is_refused_and_one_within_runs(world: World) -> None:
    """Issue #15: every axis's series and spectrum are kept until the result is assembled
    (evaluate_working_bytes). With 8 MiB, 500 000 samples (≈ 34 MiB) are refused naming duration_s, the
    size and the limit; the 50 000 samples of GYRO_JOB (≈ 3.5 MiB) run."""
    small = evaluate_working_bytes(n_axes=1, n_samples=50_000, n_bins=100)
    large = evaluate_working_bytes(n_axes=1, n_samples=500_000, n_bins=100)
    assert small < 2**23 < large
    with memory_limit(world, 2**23):
        p = refused(world.a, world, "dynamics_evaluate", {**GYRO_JOB, "duration_s": 250.0})
        msg = refused_for_memory(p, ["duration_s"], "8 MiB")
        assert f"needs ≈ {format_bytes(large)}" in msg and "500000 samples" in msg
        run_job(world.a, world, "dynamics_evaluate", GYRO_JOB)
