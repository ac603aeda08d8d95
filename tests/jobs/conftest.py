"""Fixtures of the job tests: settings with short leases, the runner under test (embedded always; a real
``dmhub worker`` process with DMHUB_TEST_REDIS_URL), and helpers to start and follow jobs.

Start a job in a test::

    def test_something(client, client_as, demo):          # `client` runs the app's lifespan: the runner
        a = client_as("supplier_a")
        job = start(a, demo, "test.count", {"steps": 3})   # POST …/jobs → 202
        done = wait_for(a, demo, job["id"])                 # polls until it has finished
        assert done["status"] == "succeeded"

and ``@pytest.mark.parametrize("job_backend", BOTH, indirect=True)`` runs the test on both runners.
"""

from __future__ import annotations

import os
import signal
import socket
import subprocess
import sys
import time
import uuid
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any

import httpx
import pytest

from dmhub.core.config import Settings
from tests.jobs import kinds  # noqa: F401  (registers the test kinds in this process)

REDIS_URL = os.environ.get("DMHUB_TEST_REDIS_URL")
REPO_ROOT = Path(__file__).resolve().parents[2]
DMHUB = Path(sys.executable).with_name("dmhub")

# Short leases keep the suite fast: a lost worker is noticed within ~1.5 s.
FAST: dict[str, Any] = {
    "job_lease_seconds": 1.5,
    "job_heartbeat_seconds": 0.2,
    "job_reaper_seconds": 0.25,
    "job_poll_seconds": 0.2,
    "job_progress_interval_seconds": 0.05,
    "job_events_poll_seconds": 0.05,
    "job_shutdown_grace_seconds": 5.0,
    "job_requeue_seconds": 30.0,
}
BOTH = [
    "embedded",
    pytest.param(
        "celery",
        marks=[pytest.mark.celery, pytest.mark.skipif(not REDIS_URL, reason="DMHUB_TEST_REDIS_URL not set")],
    ),
]


@pytest.fixture(scope="session")
def jobs_blob_dir(tmp_path_factory: pytest.TempPathFactory) -> Path:
    """One blob folder for the session, shared with the worker processes."""
    return tmp_path_factory.mktemp("job-blobs")


@pytest.fixture(scope="session")
def celery_queue() -> str:
    return f"dmhub-test-{uuid.uuid4().hex[:10]}"  # other test runs on the same Redis never see it


@pytest.fixture
def job_backend(request: pytest.FixtureRequest) -> str:
    return str(getattr(request, "param", "embedded"))


@pytest.fixture
def settings(
    tmp_path: Path, database_url: str, jobs_blob_dir: Path, job_backend: str, celery_queue: str
) -> Settings:
    return make_settings(
        tmp_path, database_url, jobs_blob_dir, job_backend=job_backend, celery_queue=celery_queue
    )


def make_settings(tmp_path: Path, database_url: str, blob_dir: Path, **overrides: Any) -> Settings:
    values: dict[str, Any] = {
        "environment": "test",
        "var_dir": tmp_path,
        "database_url": database_url,
        "blob_dir": blob_dir,
        "log_format": "text",
        "embedded_workers": 2,
        "redis_url": REDIS_URL or "redis://127.0.0.1:6379/0",
        **FAST,
    }
    values.update(overrides)
    return Settings(**values)


@pytest.fixture
def runner_started(request: pytest.FixtureRequest, job_backend: str) -> None:
    """The runner under test is consuming: the app's lifespan is running (``client``), and for Celery a
    ``dmhub worker`` process is up."""
    request.getfixturevalue("client")
    if job_backend == "celery":
        request.getfixturevalue("celery_worker")


# --- processes -------------------------------------------------------------------------------------


def process_env(settings: Settings, **extra: str) -> dict[str, str]:
    """The environment of a `dmhub` process that shares the test's database, blobs and queue."""
    env = {
        **os.environ,
        "PYTHONPATH": os.pathsep.join([str(REPO_ROOT), os.environ.get("PYTHONPATH", "")]),
        "DMHUB_ENVIRONMENT": "test",
        "DMHUB_DATABASE_URL": settings.database_url,
        "DMHUB_BLOB_DIR": str(settings.blob_path),
        "DMHUB_VAR_DIR": str(settings.var_dir),
        "DMHUB_REDIS_URL": settings.redis_url,
        "DMHUB_CELERY_QUEUE": settings.celery_queue,
        "DMHUB_JOB_BACKEND": settings.job_backend,
        "DMHUB_EXTRA_JOB_MODULES": "tests.jobs.kinds",
        "DMHUB_LOG_FORMAT": "text",
        "DMHUB_LOG_LEVEL": "WARNING",
    }
    for name in FAST:
        env[f"DMHUB_{name.upper()}"] = str(getattr(settings, name))
    env.update(extra)
    return env


def serve(settings: Settings, log_path: Path, **env: str) -> tuple[subprocess.Popen[str], str]:
    """A real `dmhub serve` on the test's database and blobs (``env``: more variables), answering
    ``/healthz`` when this returns; its output is appended to ``log_path``. Returns it and its base URL."""
    port = free_port()
    with open(log_path, "a") as log:
        proc = subprocess.Popen(
            [str(DMHUB), "serve"],
            env=process_env(settings, DMHUB_PORT=str(port), **env),
            cwd=REPO_ROOT,
            stdout=log,
            stderr=subprocess.STDOUT,
            text=True,
        )
    base_url = f"http://127.0.0.1:{port}"
    deadline = time.monotonic() + 60
    while True:
        try:
            if httpx.get(f"{base_url}/healthz", timeout=1).status_code == 200:
                return proc, base_url
        except httpx.HTTPError:
            pass
        if proc.poll() is not None or time.monotonic() > deadline:
            stop_process(proc)
            raise AssertionError(f"dmhub serve did not start:\n{log_path.read_text()}")
        time.sleep(0.1)


def start_workers(settings: Settings, *names: str) -> list[subprocess.Popen[str]]:
    """Real `dmhub worker` processes (solo pool: a SIGKILL takes the job with it), started side by side
    and all consuming when this returns. Their logs go to ``<var_dir>/<name>.log``."""
    assert REDIS_URL
    from dmhub.jobs.celery_app import make_celery

    workers, hostnames = [], {}
    for name in names:
        hostname = f"{name}-{os.getpid()}@127.0.0.1"
        with open(Path(settings.var_dir) / f"{name}.log", "w") as log:
            workers.append(
                subprocess.Popen(
                    [str(DMHUB), "worker", "--pool", "solo", "--loglevel", "WARNING", "--hostname", hostname],
                    env=process_env(settings),
                    cwd=REPO_ROOT,
                    stdout=log,
                    stderr=subprocess.STDOUT,
                    text=True,
                )
            )
        hostnames[hostname] = name
    app = make_celery(REDIS_URL, queue=settings.celery_queue)
    deadline = time.monotonic() + 60
    answered: set[str] = set()
    while set(hostnames) - answered:
        answered |= {h for reply in app.control.ping(timeout=0.5) or [] for h in reply}
        if time.monotonic() > deadline or any(w.poll() is not None for w in workers):
            for w in workers:
                stop_process(w)
            logs = "\n".join((Path(settings.var_dir) / f"{n}.log").read_text() for n in names)
            raise AssertionError(f"the workers did not start:\n{logs}")
    return workers


def start_worker(settings: Settings, name: str) -> subprocess.Popen[str]:
    return start_workers(settings, name)[0]


def worker_of(workers: list[subprocess.Popen[str]], job: dict[str, Any]) -> subprocess.Popen[str]:
    """The worker process running ``job`` (its lease owner is ``celery@host/<pid>``)."""
    pid = int(job["worker"].rsplit("/", 1)[1])
    return next(w for w in workers if w.pid == pid)


def stop_process(proc: subprocess.Popen[str], sig: int = signal.SIGTERM) -> None:
    if proc.poll() is None:
        proc.send_signal(sig)
        try:
            proc.wait(timeout=20)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


@pytest.fixture(scope="session")
def celery_worker(
    tmp_path_factory: pytest.TempPathFactory, database_url: str, jobs_blob_dir: Path, celery_queue: str
) -> Iterator[subprocess.Popen[str]]:
    """One `dmhub worker` for the session's Celery tests (started when the first one needs it)."""
    settings = make_settings(
        tmp_path_factory.mktemp("worker"),
        database_url,
        jobs_blob_dir,
        job_backend="celery",
        celery_queue=celery_queue,
    )
    worker = start_worker(settings, "shared")
    yield worker
    stop_process(worker)


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


# --- following jobs --------------------------------------------------------------------------------


def jobs_url(demo: Any, suffix: str = "") -> str:
    return f"/api/v1/projects/{demo.project_id}/jobs{suffix}"


def start(client: Any, demo: Any, kind: str, params: dict[str, Any], **kwargs: Any) -> dict[str, Any]:
    r = client.post(jobs_url(demo), json={"kind": kind, "params": params}, **kwargs)
    assert r.status_code == 202, r.text
    body: dict[str, Any] = r.json()
    return body


def poll(
    client: Any, demo: Any, job_id: str, until: Callable[[dict[str, Any]], bool], timeout: float = 30.0
) -> dict[str, Any]:
    deadline = time.monotonic() + timeout
    while True:
        r = client.get(jobs_url(demo, f"/{job_id}"))
        assert r.status_code == 200, r.text
        job: dict[str, Any] = r.json()
        if until(job):
            return job
        if time.monotonic() > deadline:
            raise AssertionError(f"job {job_id} did not get there in {timeout} s: {job}")
        time.sleep(0.05)


def wait_for(client: Any, demo: Any, job_id: str, timeout: float = 30.0) -> dict[str, Any]:
    """Poll until the job has finished (succeeded, failed or cancelled)."""
    return poll(client, demo, job_id, lambda j: j["status"] in ("succeeded", "failed", "cancelled"), timeout)
