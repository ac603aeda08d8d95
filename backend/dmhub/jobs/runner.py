"""The job runners behind one interface: ``start()``, ``stop()``, ``submitted(job_id)``.

- :class:`EmbeddedRunner` (``DMHUB_JOB_BACKEND=embedded``, the default): ``settings.embedded_workers``
  background threads of ``dmhub serve`` that claim queued jobs from the database. Threads, not processes:
  the work is numpy/scipy/h5py, which release the GIL in their inner loops, so threads use the cores
  while sharing the engine, the blob store and the job registry without pickling; a crash of the
  process is handled like any lost worker (the lease expires, the next ``dmhub serve`` — or another one
  sharing the database — re-queues the job). Queued jobs live in the database, so a restart loses none.
- :class:`CeleryDispatcher` (``DMHUB_JOB_BACKEND=celery``): after the job's row is committed the request
  only puts its id in an outbox; a sender thread sends ``dmhub.run_job(job_id)`` to Redis, so a broker
  that is down or slow never holds a request (``POST …/jobs`` answers 202 at once, the job queued).
  A job that could not be sent stays queued: it is sent again at the next reaper tick, and in any case
  by the re-send of jobs queued longer than ``DMHUB_JOB_REQUEUE_SECONDS`` (which also covers a restart
  of the API and a message lost with a broker). ``dmhub worker`` processes claim and run it with the
  same code (:mod:`dmhub.jobs.execution`).

``health()`` is the job capacity ``/readyz`` reports: live embedded threads, or Celery workers heard
through their heartbeats (:mod:`dmhub.jobs.heartbeat`).
"""

from __future__ import annotations

import logging
import queue
import threading
import uuid
from dataclasses import dataclass
from typing import Protocol

from dmhub.core.config import Settings
from dmhub.core.db import Database
from dmhub.core.storage import BlobStore
from dmhub.jobs.execution import (
    PeriodicThread,
    Runtime,
    claim_next,
    execute,
    reap,
    stale_queued,
    worker_name,
)
from dmhub.jobs.registry import load_job_modules

log = logging.getLogger("dmhub.jobs")


@dataclass(frozen=True)
class Capacity:
    """What ``/readyz`` says about the job runner: can queued jobs start?"""

    ok: bool
    detail: str


class JobRunner(Protocol):
    name: str

    def health(self) -> Capacity: ...

    def start(self) -> None: ...

    def stop(self) -> None: ...

    def submitted(self, job_id: uuid.UUID) -> None:
        """A job was queued and its row committed (called after the commit)."""
        ...


class EmbeddedRunner:
    """Worker threads in this process that claim queued jobs from the database, and a reaper."""

    name = "embedded"

    def __init__(self, runtime: Runtime, *, workers: int) -> None:
        self.runtime = runtime
        self.workers = workers
        self._stopping = threading.Event()
        self._wakeup = threading.Condition()
        self._signals = 0
        self._threads: list[threading.Thread] = []
        self._reaper = PeriodicThread("dmhub-job-reaper", runtime.settings.job_reaper_seconds, self._reap)
        self._started = False

    def start(self) -> None:
        if self._started:
            return
        self._started = True
        self._stopping = threading.Event()
        self._reaper = PeriodicThread(
            "dmhub-job-reaper", self.runtime.settings.job_reaper_seconds, self._reap
        )
        self._threads = [
            threading.Thread(
                target=self._work, args=(i, self._stopping), name=f"dmhub-job-worker-{i}", daemon=True
            )
            for i in range(self.workers)
        ]
        for thread in self._threads:
            thread.start()
        self._reaper.start()
        log.info("embedded job runner started", extra={"workers": self.workers})

    def stop(self) -> None:
        """Stop claiming; running jobs stop at their next progress() and go back to the queue."""
        if not self._started:
            return
        self._stopping.set()
        with self._wakeup:
            self._wakeup.notify_all()
        self._reaper.stop()
        grace = self.runtime.settings.job_shutdown_grace_seconds
        for thread in self._threads:
            thread.join(grace)
        busy = [t.name for t in self._threads if t.is_alive()]
        if busy:
            log.warning(
                "job workers still busy at shutdown; their jobs will be retried when their lease expires",
                extra={"threads": busy},
            )
        self._started = False

    def health(self) -> Capacity:
        alive = sum(t.is_alive() for t in self._threads) if self._started else 0
        detail = f"{alive} of {self.workers} embedded worker thread(s) alive"
        if not self._started:
            detail += " (the runner is not started)"
        elif not self._reaper.is_alive():
            return Capacity(False, detail + "; the lease reaper thread has stopped")
        return Capacity(alive == self.workers, detail)

    def submitted(self, job_id: uuid.UUID) -> None:
        with self._wakeup:
            self._signals += 1
            self._wakeup.notify()

    def _wait(self, stopping: threading.Event) -> None:
        with self._wakeup:
            if self._signals == 0 and not stopping.is_set():
                self._wakeup.wait(self.runtime.settings.job_poll_seconds)
            self._signals = max(0, self._signals - 1)

    def _work(self, index: int, stopping: threading.Event) -> None:
        owner = worker_name("embedded", index)
        while not stopping.is_set():
            try:
                job_id = claim_next(self.runtime, owner=owner)
            except Exception:
                log.warning("could not claim a job", exc_info=True)
                stopping.wait(self.runtime.settings.job_poll_seconds)
                continue
            if job_id is None:
                self._wait(stopping)
                continue
            try:
                execute(self.runtime, job_id, owner=owner, shutdown=stopping)
            except Exception:  # the database went away while finishing; the lease will expire
                log.exception("job could not be finished", extra={"job_id": str(job_id)})

    def _reap(self) -> None:
        report = reap(self.runtime)
        for job_id in report.requeued:
            self.submitted(job_id)


class CeleryDispatcher:
    """Hands jobs to Celery workers through Redis, from a sender thread; runs the reaper in the API process."""

    name = "celery"

    def __init__(self, runtime: Runtime) -> None:
        from dmhub.jobs.celery_app import make_celery

        self.runtime = runtime
        self.celery = make_celery(runtime.settings.redis_url, queue=runtime.settings.celery_queue)
        self._reaper = PeriodicThread("dmhub-job-reaper", runtime.settings.job_reaper_seconds, self._reap)
        self._outbox: queue.SimpleQueue[uuid.UUID] = queue.SimpleQueue()
        self._unsent: set[uuid.UUID] = set()  # sends that failed; retried at each reaper tick
        self._unsent_lock = threading.Lock()
        self._stopping = threading.Event()
        self._sender: threading.Thread | None = None
        self._started = False

    def start(self) -> None:
        if not self._started:
            self._started = True
            self._stopping = threading.Event()
            self._sender = threading.Thread(
                target=self._send_loop, args=(self._stopping,), name="dmhub-job-sender", daemon=True
            )
            self._sender.start()
            self._reaper = PeriodicThread(
                "dmhub-job-reaper", self.runtime.settings.job_reaper_seconds, self._reap
            )
            self._reaper.start()

    def stop(self) -> None:
        if self._started:
            self._stopping.set()
            self._reaper.stop()
            if self._sender is not None:
                self._sender.join(5)
            self._started = False

    def submitted(self, job_id: uuid.UUID) -> None:
        """Never blocks: the job's row is committed and queued; the sender thread tells the broker."""
        self._outbox.put(job_id)

    def unsent(self) -> set[uuid.UUID]:
        with self._unsent_lock:
            return set(self._unsent)

    def _send_loop(self, stopping: threading.Event) -> None:
        from dmhub.jobs import celery_app

        while not stopping.is_set():
            try:
                job_id = self._outbox.get(timeout=0.2)
            except queue.Empty:
                continue
            try:
                celery_app.send_run_job(self.celery, job_id)
            except Exception as exc:  # the row is committed and queued: it is sent again later
                pending = [job_id, *self._drain()]  # the broker is away: do not wait on it once per job
                with self._unsent_lock:
                    self._unsent.update(pending)
                log.warning(
                    "could not send jobs to the broker; they stay queued and are sent again",
                    extra={"jobs": [str(j) for j in pending], "error": type(exc).__name__},
                )
            else:
                with self._unsent_lock:
                    self._unsent.discard(job_id)

    def _drain(self) -> list[uuid.UUID]:
        drained = []
        while True:
            try:
                drained.append(self._outbox.get_nowait())
            except queue.Empty:
                return drained

    def _reap(self) -> None:
        report = reap(self.runtime)
        with self._unsent_lock:
            retry, self._unsent = self._unsent, set()
        resend = {
            *retry,
            *report.requeued,
            *stale_queued(self.runtime, older_than_s=self.runtime.settings.job_requeue_seconds),
        }
        for job_id in resend:
            self.submitted(job_id)

    def health(self) -> Capacity:
        from dmhub.jobs.backend import redact_url
        from dmhub.jobs.heartbeat import live_workers, redis_client

        settings = self.runtime.settings
        client = redis_client(settings.redis_url)
        try:
            beats = live_workers(client, settings.celery_queue)
        except Exception as exc:
            return Capacity(
                False,
                f"worker heartbeats unreadable at {redact_url(settings.redis_url)}: {type(exc).__name__}",
            )
        finally:
            client.close()
        unsent = len(self.unsent())
        note = f"; {unsent} job(s) waiting to be sent to the broker" if unsent else ""
        if not beats:
            return Capacity(
                False,
                f"no Celery worker heard on queue {settings.celery_queue!r} within "
                f"{settings.worker_heartbeat_seconds * 3:g} s: jobs stay queued until a `dmhub worker` runs{note}",
            )
        slots = sum(b.concurrency or 1 for b in beats)
        return Capacity(
            True, f"{len(beats)} Celery worker(s), {slots} slot(s) on queue {settings.celery_queue!r}{note}"
        )


def make_runner(settings: Settings, database: Database, blobs: BlobStore) -> JobRunner:
    """The runner of ``settings.job_backend``, after importing the modules that register job kinds."""
    load_job_modules(settings.extra_job_modules)
    runtime = Runtime(settings=settings, database=database, blobs=blobs)
    if settings.job_backend == "celery":
        return CeleryDispatcher(runtime)
    return EmbeddedRunner(runtime, workers=settings.embedded_workers)
