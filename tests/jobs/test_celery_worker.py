"""A real Celery worker process (`dmhub worker`) consumes tasks from Redis (with DMHUB_TEST_REDIS_URL)."""

from __future__ import annotations

import os
import signal
import subprocess
import sys
from pathlib import Path

import pytest

from dmhub.jobs.celery_app import make_celery

REDIS_URL = os.environ.get("DMHUB_TEST_REDIS_URL")
pytestmark = pytest.mark.skipif(not REDIS_URL, reason="DMHUB_TEST_REDIS_URL not set")


def test_worker_process_answers_ping(tmp_path: Path) -> None:
    assert REDIS_URL
    env = {
        **os.environ,
        "DMHUB_REDIS_URL": REDIS_URL,
        "DMHUB_JOB_BACKEND": "celery",
        "DMHUB_VAR_DIR": str(tmp_path),
    }
    dmhub = Path(sys.executable).with_name("dmhub")
    worker = subprocess.Popen(
        [str(dmhub), "worker", "--pool", "solo", "--hostname", f"test-{os.getpid()}@127.0.0.1"],
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.PIPE,
        text=True,
    )
    try:
        app = make_celery(REDIS_URL)
        result = app.send_task("dmhub.ping")
        assert result.get(timeout=60) == {"pong": "ok", "version": __import__("dmhub").__version__}
    finally:
        worker.send_signal(signal.SIGTERM)
        try:
            worker.wait(timeout=20)
        except subprocess.TimeoutExpired:
            worker.kill()
            worker.wait()


@pytest.mark.celery
def test_a_real_worker_is_counted_by_readyz_and_passes_worker_health(
    celery_worker: subprocess.Popen[str], settings_celery: object
) -> None:
    from fastapi.testclient import TestClient

    from dmhub.main import create_app
    from tests.jobs.conftest import process_env

    with TestClient(create_app(settings_celery)) as c:  # type: ignore[arg-type]
        body = c.get("/readyz").json()
    workers = next(check for check in body["checks"] if check["name"] == "job workers")
    assert body["status"] == "ready" and workers["ok"] is True
    assert workers["detail"].startswith("1 Celery worker(s), 1 slot(s)")  # the solo pool: one slot
    dmhub = Path(sys.executable).with_name("dmhub")
    health = subprocess.run(
        [str(dmhub), "worker-health"],
        env=process_env(settings_celery),
        capture_output=True,
        text=True,  # type: ignore[arg-type]
    )
    assert health.returncode == 0, health.stderr
    assert f"pid {celery_worker.pid}: alive" in health.stdout
    other = subprocess.run(
        [str(dmhub), "worker-health", "--machine", "elsewhere"],
        env=process_env(settings_celery),  # type: ignore[arg-type]
        capture_output=True,
        text=True,
    )
    assert other.returncode == 1 and "no live worker heartbeat of elsewhere" in other.stderr


@pytest.fixture
def settings_celery(tmp_path: Path, database_url: str, jobs_blob_dir: Path, celery_queue: str) -> object:
    from tests.jobs.conftest import make_settings

    return make_settings(
        tmp_path, database_url, jobs_blob_dir, job_backend="celery", celery_queue=celery_queue
    )
