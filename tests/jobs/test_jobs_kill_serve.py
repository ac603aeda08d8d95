"""SIGKILL of a real `dmhub serve` (the embedded runner) in the middle of long jobs, then a new server on
the same database: the interrupted job is retried and succeeds with the same result as an undisturbed
run, one whose attempts are used up fails with "worker lost …", the queued jobs all run, and nothing of
the killed attempts is ever visible."""

from __future__ import annotations

import signal
import subprocess
import time
import uuid
from pathlib import Path
from typing import Any

import pytest
import sqlalchemy as sa
from fastapi.testclient import TestClient

from dmhub.jobs.models import Job
from tests.jobs.conftest import (
    make_settings,
    poll,
    serve,
    start,
    stop_process,
    wait_for,
)
from tests.jobs.kinds import result_rows

LONG = {"n_channels": 8, "n_samples": 50_000, "segment_samples": 2048, "seed": 3, "pause_s": 0.3}


def _serve(settings: Any, log_path: Path) -> tuple[subprocess.Popen[str], int]:
    proc, base_url = serve(settings, log_path, DMHUB_EMBEDDED_WORKERS=str(settings.embedded_workers))
    return proc, int(base_url.rsplit(":", 1)[1])


def _rows(app: Any, job_id: str) -> int:
    with app.state.db.session() as s:
        return len(result_rows(s, uuid.UUID(job_id)))


@pytest.mark.slow
def test_sigkill_of_dmhub_serve_mid_job(
    app: Any, client_as: Any, demo: Any, tmp_path: Path, database_url: str, jobs_blob_dir: Path
) -> None:
    a = client_as("supplier_a")  # the test's app only submits (its lifespan, hence its runner, is off)
    served = make_settings(tmp_path / "served", database_url, jobs_blob_dir, embedded_workers=2)
    proc, _port = _serve(served, tmp_path / "serve.log")
    try:
        undisturbed = wait_for(a, demo, start(a, demo, "test.spectra", {**LONG, "pause_s": 0})["id"])
        assert undisturbed["status"] == "succeeded", undisturbed
        killed = start(a, demo, "test.spectra", LONG)["id"]
        exhausted = start(a, demo, "test.spectra", {**LONG, "seed": 4})["id"]
        queued = [start(a, demo, "test.count", {"steps": 2})["id"] for _ in range(3)]
        for job_id in (killed, exhausted):
            poll(a, demo, job_id, lambda j: j["status"] == "running" and j["progress"] >= 0.25)
        with app.state.db.session() as s:  # this one has no attempt left after the one running now
            s.execute(sa.update(Job).where(Job.id == uuid.UUID(exhausted)).values(max_attempts=1))
        proc.send_signal(signal.SIGKILL)
        proc.wait(10)
        killed_at = time.monotonic()
    finally:
        stop_process(proc)

    # the dead server's jobs look running until their lease expires; nothing half-written is visible
    during = a.get(f"/api/v1/projects/{demo.project_id}/jobs/{killed}").json()
    assert during["status"] == "running" and during["result"] is None
    assert _rows(app, killed) == 0
    assert {a.get(f"/api/v1/projects/{demo.project_id}/jobs/{q}").json()["status"] for q in queued} == {
        "queued"
    }

    from dmhub.main import create_app

    second = create_app(make_settings(tmp_path / "second", database_url, jobs_blob_dir, embedded_workers=2))
    with TestClient(second):
        seen_partial = []

        def check(j: dict[str, Any]) -> bool:
            # Rows first, then the status read after them: the rows and 'succeeded' are committed together,
            # so rows seen before a later 'not succeeded' would be a half-visible result.
            rows_seen = _rows(app, killed)
            status_after = a.get(f"/api/v1/projects/{demo.project_id}/jobs/{killed}").json()["status"]
            half_visible = rows_seen and status_after != "succeeded"
            if (j["status"] != "succeeded" and j["result"] is not None) or half_visible:
                seen_partial.append(j)
            return j["status"] in ("succeeded", "failed", "cancelled")

        retried = poll(a, demo, killed, check, timeout=30)
        recovered_s = time.monotonic() - killed_at
        failed = wait_for(a, demo, exhausted)
        after = [wait_for(a, demo, q) for q in queued]
    second.state.db.dispose()

    assert retried["status"] == "succeeded", retried
    assert not seen_partial
    assert retried["attempts"] == 2
    assert [h["outcome"] for h in retried["history"]] == ["lost", "succeeded"]
    assert retried["history"][0]["worker"].startswith("embedded@")
    assert retried["result"]["summary"] == undisturbed["result"]["summary"]
    assert retried["result"]["blobs"] == undisturbed["result"]["blobs"]  # bit for bit the same PSDs
    assert _rows(app, killed) == 1
    # noticed within the lease (+ the reaper's period), then one undisturbed run of the job
    lease = served.job_lease_seconds + served.job_reaper_seconds
    assert recovered_s < lease + 8 * LONG["pause_s"] + 5.0, recovered_s

    assert failed["status"] == "failed" and failed["result"] is None
    assert failed["error"].startswith("worker lost 1 time; last seen 20"), failed["error"]
    assert " UTC on embedded@" in failed["error"]
    assert _rows(app, exhausted) == 0
    assert [j["status"] for j in after] == ["succeeded"] * 3
