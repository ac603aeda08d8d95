"""The claim/lease/reaper machinery on the database (SQLite and PostgreSQL), and the embedded runner's
restart: exclusive claims under concurrency, re-queue and retry of a lost worker's job, "worker lost N
times" once the attempts are used up, a zombie worker's result discarded, shutdown releasing jobs, and a
restart that loses no queued job."""

from __future__ import annotations

import threading
import uuid
from datetime import timedelta
from pathlib import Path
from typing import Any

import pytest
import sqlalchemy as sa
from fastapi.testclient import TestClient

from dmhub.core.config import Settings
from dmhub.core.sqltypes import utcnow
from dmhub.jobs import execution
from dmhub.jobs.execution import Runtime, claim, claim_next, execute, jsonable, reap
from dmhub.jobs.models import Job, JobStatus
from tests.jobs.conftest import jobs_url, make_settings, poll, start, wait_for
from tests.jobs.kinds import result_rows


def _runtime(app: Any) -> Runtime:
    return Runtime(settings=app.state.settings, database=app.state.db, blobs=app.state.blobs)


def _queue(
    app: Any, demo: Any, n: int, *, kind: str = "test.count", params: dict[str, Any] | None = None
) -> list[uuid.UUID]:
    """Insert queued jobs directly (the request side is tested through the API)."""
    ids = []
    with app.state.db.session() as s:
        for i in range(n):
            now = utcnow() + timedelta(microseconds=i)
            job = Job(
                id=uuid.uuid4(),
                kind=kind,
                params=params if params is not None else {"steps": 1},
                inputs=[],
                project_id=demo.project_id,
                organisation_id=None,
                status="queued",
                progress=0.0,
                progress_message="queued",
                cancel_requested=False,
                attempts=0,
                max_attempts=3,
                created_at=now,
                enqueued_at=now,
                history=[],
                request_sha256="0" * 64,
                software_version="test",
            )
            s.add(job)
            ids.append(job.id)
    return ids


def _job(app: Any, job_id: uuid.UUID) -> Job:
    with app.state.db.session() as s:
        job = s.get(Job, job_id)
        assert job is not None
        return job


def test_concurrent_claims_take_each_job_exactly_once(app: Any, demo: Any) -> None:
    runtime = _runtime(app)
    ids = _queue(app, demo, 24)
    claimed: list[uuid.UUID] = []
    lock = threading.Lock()
    barrier = threading.Barrier(6)

    def worker(i: int) -> None:
        barrier.wait()
        while (job_id := claim_next(runtime, owner=f"test/{i}")) is not None:
            with lock:
                claimed.append(job_id)

    threads = [threading.Thread(target=worker, args=(i,)) for i in range(6)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert sorted(claimed) == sorted(ids)  # all taken, none twice
    job = _job(app, ids[0])
    assert job.status == "running" and job.attempts == 1 and job.lease_owner is not None
    assert job.lease_expires_at is not None and job.lease_expires_at > utcnow()
    assert claim(runtime, ids[0], owner="another") is False  # a duplicate Celery message does nothing


def test_claim_takes_the_oldest_first(app: Any, demo: Any) -> None:
    ids = _queue(app, demo, 3)
    runtime = _runtime(app)
    assert [claim_next(runtime, owner="w") for _ in range(4)] == [*ids, None]


def test_a_lost_worker_s_job_is_requeued_then_failed_with_a_reason(app: Any, demo: Any) -> None:
    runtime = _runtime(app)
    (job_id,) = _queue(app, demo, 1)
    lease = timedelta(seconds=runtime.settings.job_lease_seconds)
    for attempt in (1, 2, 3):
        assert claim_next(runtime, owner=f"host/{attempt}") == job_id
        assert reap(runtime).requeued == []  # the lease is fresh: nothing happens
        report = reap(runtime, now=utcnow() + lease * 2)  # ... until it expires
        job = _job(app, job_id)
        if attempt < 3:
            assert report.requeued == [job_id]
            assert job.status == "queued" and job.lease_owner is None and job.attempts == attempt
            assert f"waiting for attempt {attempt + 1} of 3: the worker was lost" in job.progress_message
        else:
            assert report.failed == [job_id]
    assert job.status == "failed" and job.result is None and job.finished_at is not None
    assert job.error is not None and job.error.startswith("worker lost 3 times; last seen 20")
    assert job.error.endswith(" UTC on host/3")
    assert [h["outcome"] for h in job.history] == ["lost", "lost", "failed"]
    assert [h["worker"] for h in job.history] == ["host/1", "host/2", "host/3"]


def test_a_lost_worker_s_cancelled_job_ends_cancelled(app: Any, demo: Any) -> None:
    runtime = _runtime(app)
    (job_id,) = _queue(app, demo, 1)
    claim_next(runtime, owner="w")
    with app.state.db.session() as s:
        s.execute(sa.update(Job).where(Job.id == job_id).values(cancel_requested=True))
    report = reap(runtime, now=utcnow() + timedelta(hours=1))
    assert report.cancelled == [job_id]
    assert _job(app, job_id).status == "cancelled"


def test_a_zombie_worker_s_result_is_discarded(app: Any, demo: Any) -> None:
    """A worker that was given up (its lease expired and the job was re-queued) but is still running
    finds out at its next progress() and stores nothing."""
    runtime = _runtime(app)
    (job_id,) = _queue(app, demo, 1, params={"steps": 40, "step_s": 0.02})
    assert claim_next(runtime, owner="zombie") == job_id
    verdict: list[execution.Verdict] = []
    thread = threading.Thread(target=lambda: verdict.append(execute(runtime, job_id, owner="zombie")))
    thread.start()
    poll_until = utcnow() + timedelta(seconds=10)
    while _job(app, job_id).progress == 0 and utcnow() < poll_until:
        threading.Event().wait(0.01)
    assert reap(runtime, now=utcnow() + timedelta(hours=1)).requeued == [job_id]
    thread.join(10)
    assert verdict == [execution.Verdict("lost")]
    job = _job(app, job_id)
    assert job.status == "queued" and job.result is None
    with app.state.db.session() as s:
        assert result_rows(s, job_id) == []


def test_a_job_of_a_kind_this_worker_does_not_know_fails_with_a_reason(app: Any, demo: Any) -> None:
    runtime = _runtime(app)
    (job_id,) = _queue(app, demo, 1, kind="retired-kind")
    assert claim_next(runtime, owner="w") == job_id
    assert execute(runtime, job_id, owner="w").status == "failed"
    error = _job(app, job_id).error
    assert error is not None and "does not know the job kind 'retired-kind'" in error


def test_shutdown_releases_running_jobs_and_a_restart_loses_none(
    tmp_path: Path, database_url: str, jobs_blob_dir: Path, demo: Any, client_as: Any
) -> None:
    """Stop `dmhub serve` (the app's lifespan) with one job running and three queued, start a new app on
    the same database: every job runs once and succeeds; the interrupted one's attempt is not counted."""
    from dmhub.main import create_app

    # A lease far longer than a stall of a loaded CI machine: this test is about the release at shutdown,
    # and a 1.5 s lease once expired under load on PostgreSQL (the reaper re-queued two running jobs).
    slow_lease = {"job_lease_seconds": 10.0, "job_reaper_seconds": 0.5}
    settings = make_settings(tmp_path, database_url, jobs_blob_dir, embedded_workers=1, **slow_lease)
    first = create_app(settings)
    a = client_as("supplier_a")  # of the fixture's app (no runner): only submits
    with TestClient(first):
        ids = [start(a, demo, "test.count", {"steps": 20, "step_s": 0.05})["id"] for _ in range(4)]
        poll(a, demo, ids[0], lambda j: j["status"] == "running" and j["progress"] > 0)
    after_stop = {j["id"]: j for j in a.get(jobs_url(demo)).json()["items"]}
    assert {j["status"] for j in after_stop.values()} == {"queued"}
    assert after_stop[ids[0]]["attempts"] == 0
    assert [h["outcome"] for h in after_stop[ids[0]]["history"]] == ["released"]
    assert after_stop[ids[0]]["message"].startswith("waiting: its worker embedded@")

    second = create_app(
        make_settings(tmp_path, database_url, jobs_blob_dir, embedded_workers=2, **slow_lease)
    )
    with TestClient(second):
        done = [wait_for(a, demo, job_id) for job_id in ids]
    assert [j["status"] for j in done] == ["succeeded"] * 4
    assert [j["attempts"] for j in done] == [1] * 4, [j["history"] for j in done]
    assert [h["outcome"] for h in done[0]["history"]] == ["released", "succeeded"]
    with first.state.db.session() as s:
        assert [len(result_rows(s, uuid.UUID(i))) for i in ids] == [1] * 4
    first.state.db.dispose()
    second.state.db.dispose()


def test_results_become_json() -> None:
    import numpy as np

    value = {
        "a": np.float64(1.5),
        "b": np.arange(3),
        "c": np.int64(7),
        "d": [float("nan"), np.inf],
        "e": uuid.UUID(int=1),
    }
    assert jsonable(value) == {
        "a": 1.5,
        "b": [0, 1, 2],
        "c": 7,
        "d": [None, None],
        "e": str(uuid.UUID(int=1)),
    }


def test_progress_must_be_a_fraction(app: Any, demo: Any) -> None:
    runtime = _runtime(app)
    (job_id,) = _queue(app, demo, 1)
    claim_next(runtime, owner="w")
    ctx = execution.RunningJob(
        job_id=job_id,
        settings=runtime.settings,
        blobs=runtime.blobs,
        database=runtime.database,
        params={},
        inputs=(),
        owner="w",
    )
    for bad in (-0.1, 1.5, float("nan")):
        with pytest.raises(ValueError, match="between 0 and 1"):
            ctx.progress(bad, "x")
    ctx.progress(0.25, "a quarter")
    job = _job(app, job_id)
    assert (job.progress, job.progress_message) == (0.25, "a quarter")


def test_heartbeat_must_be_shorter_than_the_lease() -> None:
    with pytest.raises(ValueError, match="job_heartbeat_seconds"):
        Settings(job_lease_seconds=5, job_heartbeat_seconds=5)


def test_status_values_are_constrained(app: Any, demo: Any) -> None:
    (job_id,) = _queue(app, demo, 1)
    with pytest.raises(sa.exc.IntegrityError), app.state.db.session() as s:
        s.execute(sa.update(Job).where(Job.id == job_id).values(status="exploded"))
    assert _job(app, job_id).status == JobStatus.QUEUED
