"""SIGKILL of a real `dmhub worker` (Celery with Redis) in the middle of a long job: the lease expires,
the reaper re-queues the job and sends it again, another worker runs it, and it succeeds with the same
result as an undisturbed run; nothing of the killed attempt is visible. Needs DMHUB_TEST_REDIS_URL."""

from __future__ import annotations

import signal
import subprocess
import time
import uuid
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest

from dmhub.core.config import Settings
from tests.jobs.conftest import (
    REDIS_URL,
    make_settings,
    poll,
    start,
    start_workers,
    stop_process,
    wait_for,
    worker_of,
)
from tests.jobs.kinds import result_rows

pytestmark = [pytest.mark.celery, pytest.mark.skipif(not REDIS_URL, reason="DMHUB_TEST_REDIS_URL not set")]

LONG = {"n_channels": 8, "n_samples": 50_000, "segment_samples": 2048, "seed": 5, "pause_s": 0.3}


@pytest.fixture(scope="module")
def kill_settings(
    tmp_path_factory: pytest.TempPathFactory, database_url: str, jobs_blob_dir: Path, celery_queue: str
) -> Settings:
    """Celery, on a queue of its own: the session's shared worker must not take these jobs."""
    return make_settings(
        tmp_path_factory.mktemp("kill"),
        database_url,
        jobs_blob_dir,
        job_backend="celery",
        celery_queue=f"{celery_queue}-kill",
    )


@pytest.fixture
def settings(kill_settings: Settings) -> Settings:
    return kill_settings


@pytest.fixture(scope="module")
def workers(kill_settings: Settings) -> Iterator[list[subprocess.Popen[str]]]:
    """Three `dmhub worker` processes on that queue, started side by side once for the module; each
    test stops the one running its job, and the others take over."""
    started = start_workers(kill_settings, "one", "two", "three")
    yield started
    for w in started:
        stop_process(w)


def _alive(workers: list[subprocess.Popen[str]]) -> int:
    return sum(w.poll() is None for w in workers)


def _rows(app: Any, job_id: str) -> int:
    with app.state.db.session() as s:
        return len(result_rows(s, uuid.UUID(job_id)))


@pytest.mark.slow
def test_sigkill_of_a_celery_worker_mid_job(
    app: Any, client: Any, client_as: Any, demo: Any, settings: Settings, workers: list[subprocess.Popen[str]]
) -> None:
    a = client_as("supplier_a")  # `client` runs the API's lifespan: sends tasks and runs a reaper
    assert _alive(workers) >= 2
    undisturbed = wait_for(a, demo, start(a, demo, "test.spectra", {**LONG, "pause_s": 0})["id"])
    assert undisturbed["status"] == "succeeded", undisturbed
    job_id = start(a, demo, "test.spectra", LONG)["id"]
    running = poll(a, demo, job_id, lambda j: j["status"] == "running" and j["progress"] >= 0.25)
    assert running["worker"].startswith("celery@")
    victim = worker_of(workers, running)
    victim.send_signal(signal.SIGKILL)
    victim.wait(10)
    killed_at = time.monotonic()
    partial = []

    def check(j: dict[str, Any]) -> bool:
        # Rows first, then the status read after them: the rows and 'succeeded' are committed together,
        # so rows seen before a later 'not succeeded' would be a half-visible result.
        rows_seen = _rows(app, job_id)
        status_after = a.get(f"/api/v1/projects/{demo.project_id}/jobs/{job_id}").json()["status"]
        half_visible = rows_seen and status_after != "succeeded"
        if (j["status"] != "succeeded" and j["result"] is not None) or half_visible:
            partial.append(j)
        return j["status"] in ("succeeded", "failed", "cancelled")

    done = poll(a, demo, job_id, check, timeout=40)
    recovered_s = time.monotonic() - killed_at
    assert done["status"] == "succeeded", done
    assert not partial
    assert done["attempts"] == 2
    assert [h["outcome"] for h in done["history"]] == ["lost", "succeeded"]
    assert done["history"][0]["worker"] == running["worker"] != done["history"][1]["worker"]
    assert done["result"]["summary"] == undisturbed["result"]["summary"]
    assert done["result"]["blobs"] == undisturbed["result"]["blobs"]  # bit for bit the same PSDs
    assert _rows(app, job_id) == 1
    # noticed within the lease (+ the reaper's period), then one undisturbed run of the job
    limit = settings.job_lease_seconds + settings.job_reaper_seconds + 8 * LONG["pause_s"] + 5
    assert recovered_s < limit, recovered_s


@pytest.mark.slow
def test_a_worker_stopped_cleanly_hands_its_job_back(
    app: Any, client: Any, client_as: Any, demo: Any, settings: Settings, workers: list[subprocess.Popen[str]]
) -> None:
    """SIGTERM (a warm shutdown, e.g. a deployment): the running job stops at its next progress report,
    goes back to the queue without using up an attempt, and the other worker runs it."""
    a = client_as("supplier_a")
    assert _alive(workers) >= 2
    job_id = start(a, demo, "test.count", {"steps": 40, "step_s": 0.05})["id"]
    running = poll(a, demo, job_id, lambda j: j["status"] == "running" and j["progress"] > 0.1)
    leaving = worker_of(workers, running)
    leaving.send_signal(signal.SIGTERM)
    leaving.wait(20)  # it does not wait for the job to finish
    done = wait_for(a, demo, job_id, timeout=30)
    assert done["status"] == "succeeded" and done["attempts"] == 1, done
    assert [h["outcome"] for h in done["history"]] == ["released", "succeeded"]
    assert done["history"][0]["worker"] == running["worker"] != done["history"][1]["worker"]
    assert _rows(app, job_id) == 1
