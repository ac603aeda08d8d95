"""With the Celery broker down, ``POST …/jobs`` still answers 202 at once: the job's row is committed as
queued and the request only hands its id to the dispatcher's sender thread. A job that could not be sent
stays queued and is sent when the broker is back (here: a TCP relay to the test Redis that starts
listening later). Timing goes in ``bench/bench_jobs_broker_down.py``; these tests assert order and state."""

from __future__ import annotations

import contextlib
import socket
import threading
import time
import uuid
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
import sqlalchemy as sa

from dmhub.core.config import Settings
from dmhub.jobs.models import Job
from tests.jobs.conftest import REDIS_URL, free_port, jobs_url, make_settings, start, wait_for


def until(predicate: Any, timeout: float = 20.0, what: str = "condition") -> None:
    deadline = time.monotonic() + timeout
    while not predicate():
        if time.monotonic() > deadline:
            raise AssertionError(f"{what} not reached in {timeout} s")
        time.sleep(0.05)


class Relay:
    """A TCP relay 127.0.0.1:port → the test Redis, started and stopped by the test: "the broker"."""

    def __init__(self, port: int, target: tuple[str, int]) -> None:
        self.port, self.target = port, target
        self._server: socket.socket | None = None
        self._threads: list[threading.Thread] = []

    def start(self) -> None:
        server = socket.socket()
        server.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
        server.bind(("127.0.0.1", self.port))
        server.listen(16)
        self._server = server
        self._spawn(self._accept)

    def _spawn(self, fn: Any, *args: Any) -> None:
        t = threading.Thread(target=fn, args=args, daemon=True)
        t.start()
        self._threads.append(t)

    def _accept(self) -> None:
        assert self._server is not None
        while True:
            try:
                conn, _ = self._server.accept()
            except OSError:
                return
            upstream = socket.create_connection(self.target)
            self._spawn(self._pipe, conn, upstream)
            self._spawn(self._pipe, upstream, conn)

    @staticmethod
    def _pipe(src: socket.socket, dst: socket.socket) -> None:
        try:
            while data := src.recv(65536):
                dst.sendall(data)
        except OSError:
            pass
        finally:
            for s in (src, dst):
                with contextlib.suppress(OSError):
                    s.shutdown(socket.SHUT_RDWR)

    def stop(self) -> None:
        if self._server is not None:
            self._server.close()


@pytest.fixture
def broker_port() -> int:
    return free_port()  # nothing listens on it until a test starts a Relay there


@pytest.fixture
def settings(
    tmp_path: Path, database_url: str, jobs_blob_dir: Path, celery_queue: str, broker_port: int
) -> Settings:
    return make_settings(
        tmp_path,
        database_url,
        jobs_blob_dir,
        job_backend="celery",
        celery_queue=celery_queue,
        redis_url=f"redis://127.0.0.1:{broker_port}/15",
    )


@pytest.fixture
def sends(monkeypatch: pytest.MonkeyPatch, app: Any) -> Iterator[list[dict[str, Any]]]:
    """Every attempt to send a job to the broker: which thread, and the job's committed state then."""
    from dmhub.jobs import celery_app

    attempts: list[dict[str, Any]] = []
    real = celery_app.send_run_job

    def recording(celery: Any, job_id: uuid.UUID) -> None:
        with app.state.db.session() as session:
            status = session.scalar(sa.select(Job.status).where(Job.id == job_id))
        attempts.append({"job": str(job_id), "thread": threading.current_thread().name, "status": status})
        real(celery, job_id)

    monkeypatch.setattr(celery_app, "send_run_job", recording)
    yield attempts


def test_post_jobs_answers_with_the_broker_down_and_the_job_stays_queued(
    app: Any, sends: list[dict[str, Any]], client: Any, client_as: Any, demo: Any
) -> None:
    a = client_as("supplier_a")
    job = start(a, demo, "test.count", {"steps": 2})  # 202
    assert job["status"] == "queued"
    runner = app.state.jobs
    until(lambda: uuid.UUID(job["id"]) in runner.unsent(), what="a failed send")
    # The send was tried after the commit (the row was visible, queued) and not on the request's thread.
    assert sends[0] == {"job": job["id"], "thread": "dmhub-job-sender", "status": "queued"}
    assert a.get(jobs_url(demo, f"/{job['id']}")).json()["status"] == "queued"
    # Another request is not held by the broker either, and is queued too.
    second = start(a, demo, "test.count", {"steps": 1})
    until(lambda: uuid.UUID(second["id"]) in runner.unsent(), what="the second failed send")
    assert all(s["thread"] == "dmhub-job-sender" for s in sends)
    ready = client.get("/readyz")
    assert ready.status_code == 200 and ready.json()["status"] == "degraded"
    assert "job backend" in {c["name"] for c in ready.json()["checks"] if not c["ok"]}


@pytest.mark.celery
@pytest.mark.skipif(not REDIS_URL, reason="DMHUB_TEST_REDIS_URL not set")
def test_a_job_not_sent_is_sent_when_the_broker_is_back(
    app: Any,
    sends: list[dict[str, Any]],
    client: Any,
    client_as: Any,
    demo: Any,
    broker_port: int,
    celery_worker: Any,
) -> None:
    a = client_as("supplier_a")
    job = start(a, demo, "test.count", {"steps": 2})
    runner = app.state.jobs
    until(lambda: uuid.UUID(job["id"]) in runner.unsent(), what="a failed send")
    assert a.get(jobs_url(demo, f"/{job['id']}")).json()["status"] == "queued"

    assert REDIS_URL
    host_port = REDIS_URL.split("://", 1)[1].split("/", 1)[0]
    relay = Relay(broker_port, (host_port.split(":")[0], int(host_port.split(":")[1])))
    relay.start()  # the broker is back; the shared `dmhub worker` consumes the same Redis queue
    try:
        done = wait_for(a, demo, job["id"], timeout=60)
    finally:
        relay.stop()
    assert done["status"] == "succeeded", done
    assert runner.unsent() == set()
    assert len([s for s in sends if s["job"] == job["id"]]) >= 2  # failed once, sent again by the reaper
