"""The Celery application of the distributed job backend (``DMHUB_JOB_BACKEND=celery``).

Workers are started with ``dmhub worker``; they connect to ``DMHUB_REDIS_URL`` as broker and result
backend, and to the same database and blob store as the API (``DMHUB_DATABASE_URL``,
``DMHUB_BLOB_DIR``). The task ``dmhub.run_job(job_id)`` claims the job in the database and runs it with
the code the embedded runner uses (:mod:`dmhub.jobs.execution`). A message is only a wake-up call: the
database decides who runs what, so a duplicate or redelivered message is harmless, and a job whose
worker was killed is found by the reaper (lease expired), re-queued and sent again. Every worker runs
the reaper in a thread of its main process, so no beat scheduler is needed.
"""

from __future__ import annotations

import logging
import os
import threading
import uuid
from typing import Any

from celery import Celery, signals

from dmhub import __version__

log = logging.getLogger("dmhub.jobs")

RUN_JOB = "dmhub.run_job"
# A send gives up after ~3 s when the broker is away (the job stays queued and is re-sent); it runs on the
# API's sender thread, never on a request.
_SEND_RETRY = {"max_retries": 2, "interval_start": 0, "interval_step": 0.2, "interval_max": 0.5}
CONNECT_TIMEOUT_S = 1.0


def make_celery(redis_url: str, queue: str = "dmhub") -> Celery:
    app = Celery("dmhub", broker=redis_url, backend=redis_url)
    app.conf.update(
        task_acks_late=True,  # a task whose worker dies is redelivered, not lost
        task_reject_on_worker_lost=True,
        worker_prefetch_multiplier=1,
        task_serializer="json",
        result_serializer="json",
        accept_content=["json"],
        broker_connection_retry_on_startup=True,
        # A closed or unroutable broker fails a connection in about a second instead of hanging.
        broker_connection_timeout=CONNECT_TIMEOUT_S,
        broker_transport_options={"socket_connect_timeout": CONNECT_TIMEOUT_S},
        redis_socket_connect_timeout=CONNECT_TIMEOUT_S,
        result_expires=3600,
        task_default_queue=queue,
        worker_hijack_root_logger=False,
    )

    @app.task(name="dmhub.ping")
    def ping() -> dict[str, str]:
        """Round trip used by readiness checks and tests to prove a worker is consuming."""
        return {"pong": "ok", "version": __version__}

    @app.task(name=RUN_JOB, ignore_result=True)
    def run_job(job_id: str) -> None:
        """Claim the job if it is still queued, run it, store its outcome."""
        run_job_in_worker(app, uuid.UUID(job_id))

    return app


def send_run_job(app: Celery, job_id: uuid.UUID) -> None:
    # No result is kept for a job message: the database has the outcome (and the result backend is
    # not contacted, so a send fails fast when Redis is down).
    app.send_task(RUN_JOB, args=[str(job_id)], retry=True, retry_policy=_SEND_RETRY, ignore_result=True)


# --- the worker side ---------------------------------------------------------------------------------

_runtimes: dict[int, Any] = {}
_runtime_lock = threading.Lock()
_shutting_down = threading.Event()
_reaper: Any = None
_heartbeat: Any = None


def worker_runtime() -> Any:
    """Settings, database and blob store of this worker process (one engine per process: a prefork
    child must not share its parent's connections)."""
    from dmhub.core.config import get_settings
    from dmhub.core.db import Database
    from dmhub.core.storage import BlobStore
    from dmhub.jobs.execution import Runtime
    from dmhub.jobs.registry import load_job_modules

    pid = os.getpid()
    with _runtime_lock:
        if pid not in _runtimes:
            settings = get_settings()
            load_job_modules(settings.extra_job_modules)
            _runtimes[pid] = Runtime(
                settings=settings,
                database=Database(settings.database_url),
                blobs=BlobStore(settings.blob_path),
            )
        return _runtimes[pid]


def run_job_in_worker(app: Celery, job_id: uuid.UUID) -> None:
    from dmhub.jobs.execution import claim, execute, worker_name

    runtime = worker_runtime()
    owner = worker_name("celery")
    if not claim(runtime, job_id, owner=owner):
        log.info(
            "job is not queued (already taken, finished or cancelled): message ignored",
            extra={"job_id": str(job_id)},
        )
        return
    verdict = execute(runtime, job_id, owner=owner, shutdown=_shutting_down)
    if verdict.status == "released":  # this worker is stopping: let another one take it
        try:
            send_run_job(app, job_id)
        except Exception:  # still queued: a reaper re-sends it after job_requeue_seconds
            log.exception("could not re-send a released job", extra={"job_id": str(job_id)})


@signals.worker_ready.connect(weak=False, dispatch_uid="dmhub-job-reaper-start")
def _start_reaper(sender: Any = None, **_kwargs: Any) -> None:
    global _reaper, _heartbeat
    from dmhub.jobs.execution import PeriodicThread, reap, stale_queued
    from dmhub.jobs.heartbeat import HeartbeatThread

    runtime = worker_runtime()
    app = sender.app if sender is not None else None
    settings = runtime.settings
    controller = getattr(sender, "controller", None)
    _heartbeat = HeartbeatThread(
        settings.redis_url,
        settings.celery_queue,
        interval_s=settings.worker_heartbeat_seconds,
        nodename=str(getattr(sender, "hostname", None) or "celery"),
        concurrency=getattr(controller, "concurrency", None),
    )
    try:
        _heartbeat.beat()  # counted at once, not one interval later
    except Exception:
        log.warning("could not write the first worker heartbeat", exc_info=True)
    _heartbeat.start()

    def _reap() -> None:
        report = reap(runtime)
        resend = [*report.requeued, *stale_queued(runtime, older_than_s=runtime.settings.job_requeue_seconds)]
        for job_id in resend:
            if app is not None:
                send_run_job(app, job_id)

    _reaper = PeriodicThread("dmhub-job-reaper", runtime.settings.job_reaper_seconds, _reap)
    _reaper.start()


@signals.worker_shutting_down.connect(weak=False, dispatch_uid="dmhub-job-shutdown")
def _stop_jobs(**_kwargs: Any) -> None:
    """A warm shutdown: running jobs stop at their next progress() and go back to the queue."""
    _shutting_down.set()
    if _heartbeat is not None:
        _heartbeat.stop()  # no longer counted as capacity
    if _reaper is not None:
        _reaper.stop()
