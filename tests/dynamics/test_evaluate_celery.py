"""The ``dynamics_evaluate`` job run by a real Celery worker process (``dmhub worker``, with
DMHUB_TEST_REDIS_URL): the same run function as the embedded runner, so the stored series is bit for bit the
science's; a cancel reaches the worker while the science call runs (:func:`dmhub.dynamics.kinds.interruptible`)."""

from __future__ import annotations

import io
import tempfile
import time
import uuid
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from fastapi.testclient import TestClient
from sqlalchemy import delete

from dmhub.analyses.results import read_hdf5
from dmhub.core.db import Base
from dmhub.demo.service import load_demo
from dmhub.models import import_all_models
from dmhub.science.representations import representation_from_dict
from tests.jobs.conftest import REDIS_URL, make_settings, start_worker, stop_process

pytestmark = pytest.mark.skipif(not REDIS_URL, reason="DMHUB_TEST_REDIS_URL not set")

GYRO = {
    "kind": "isolated_gyro_lines",
    "axis": "Fx",
    "unit": "N",
    "spin_rate_hz": [155.0, 155.3],
    "imbalance_force_n": [0.01, 0.012],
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
}


@pytest.fixture(scope="module")
def celery(database_url: str) -> Iterator[dict[str, Any]]:
    tmp = Path(tempfile.mkdtemp(prefix="dmhub-dynamics-celery-"))
    settings = make_settings(
        tmp,
        database_url,
        tmp / "blobs",
        job_backend="celery",
        celery_queue=f"dmhub-test-{uuid.uuid4().hex[:10]}",
    )
    from dmhub.main import create_app

    app = create_app(settings)
    worker = None
    try:
        with TestClient(app, base_url="http://127.0.0.1") as client:
            with app.state.db.session() as s:
                demo = load_demo(s, settings=settings)
            account = demo.account("supplier_a")
            r = client.post(
                "/api/v1/auth/sign-in", json={"email": account.email, "password": account.password}
            )
            assert r.status_code == 200, r.text
            client.headers["X-CSRF-Token"] = r.json()["csrf_token"]
            worker = start_worker(settings, "dynamics")
            yield {"client": client, "base": f"/api/v1/projects/{demo.project_id}", "worker": worker}
    finally:
        if worker is not None:
            stop_process(worker)
        import_all_models()
        with app.state.db.session() as s:
            for table in reversed(Base.metadata.sorted_tables):
                s.execute(delete(table))
        app.state.db.dispose()


def _wait(c: dict[str, Any], job_id: str, timeout: float = 60.0) -> dict[str, Any]:
    deadline = time.monotonic() + timeout
    while True:
        job: dict[str, Any] = c["client"].get(f"{c['base']}/jobs/{job_id}").json()
        if job["status"] in ("succeeded", "failed", "cancelled"):
            return job
        assert time.monotonic() < deadline, job
        time.sleep(0.05)


def test_a_celery_worker_evaluates_like_the_science(celery: dict[str, Any]) -> None:
    params = {"representation": GYRO, "fs_hz": 2000.0, "duration_s": 10.0, "phase_seed": 3}
    r = celery["client"].post(f"{celery['base']}/jobs", json={"kind": "dynamics_evaluate", "params": params})
    assert r.status_code == 202, r.text
    job = _wait(celery, r.json()["id"])
    assert job["status"] == "succeeded", job
    assert [a["worker"].split("@")[0] for a in job["history"]] == ["celery"]  # run by the Celery worker
    rid = job["result"]["dynamics_result_id"]
    data = read_hdf5(
        io.BytesIO(celery["client"].get(f"{celery['base']}/dynamics/results/{rid}/data").content)
    )
    ts = representation_from_dict(GYRO).to_time_series(fs_hz=2000.0, duration_s=10.0, phase_seed=3)
    np.testing.assert_array_equal(data.table("time_series").array("value").data[0], ts.data)


def test_a_cancel_reaches_the_worker_during_the_science_call(celery: dict[str, Any]) -> None:
    params = {"representation": STEPPER, "fs_hz": 3000.0, "duration_s": 200.0}  # ~4 s of integration
    r = celery["client"].post(f"{celery['base']}/jobs", json={"kind": "dynamics_evaluate", "params": params})
    assert r.status_code == 202, r.text
    job_id = r.json()["id"]
    deadline = time.monotonic() + 30
    while celery["client"].get(f"{celery['base']}/jobs/{job_id}").json()["status"] != "running":
        assert time.monotonic() < deadline
        time.sleep(0.05)
    time.sleep(0.3)
    asked = time.monotonic()
    assert celery["client"].post(f"{celery['base']}/jobs/{job_id}/cancel").status_code == 200
    done = _wait(celery, job_id, timeout=30)
    assert done["status"] == "cancelled" and not done["result"]
    assert time.monotonic() - asked < 3.0  # well before the 4 s the science call takes
