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
