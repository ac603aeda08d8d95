"""Running one job by id, the same way in every runner: claim it, hold its lease, run its kind, store the
outcome; and the reaper that notices workers that died.

The jobs table is the single source of truth. Every state change is one conditional UPDATE whose WHERE
clause states what the writer believes (``status = 'running' AND lease_owner = me``), so two writers
can never both win:

- **claim**: ``queued → running``, ``attempts + 1``, ``lease_owner = me``, ``lease_expires_at = now +
  lease``. The embedded runner takes the oldest queued job (``SELECT … FOR UPDATE SKIP LOCKED`` inside the
  UPDATE on PostgreSQL; SQLite runs the statement under its single write lock); a Celery task claims the
  job named in its message, and does nothing when that job is no longer queued (a duplicate message).
- **heartbeat**: while the job runs, a thread of the worker renews the lease every
  ``job_heartbeat_seconds`` and writes the latest progress; it also learns of a cancel request. A job
  that finds its lease taken (the reaper gave it up) stops at its next ``progress()``.
- **finish**: the outcome is stored in the transaction that marks the job succeeded (after re-checking
  the lease), together with the rows the kind's ``commit`` writes; a failed or cancelled job stores no
  result. Blobs written by an attempt that did not finish stay unreferenced, hence invisible.
- **reap**: a running job whose lease expired is re-queued (its worker died: SIGKILL, power, OOM), or —
  once ``max_attempts`` attempts were lost — failed with "worker lost N times; last seen …"; it is never
  left ``running``.
- **release**: a worker that shuts down cleanly puts its job back in the queue without counting the
  attempt.
"""

from __future__ import annotations

import logging
import math
import os
import socket
import threading
import time
import uuid
from collections.abc import Callable
from dataclasses import dataclass, field
from datetime import datetime, timedelta
from typing import Any

import numpy as np
import sqlalchemy as sa
from pydantic_core import to_jsonable_python
from sqlalchemy.orm import Session

from dmhub import __version__
from dmhub.core.config import Settings
from dmhub.core.db import Database
from dmhub.core.sqltypes import utcnow
from dmhub.core.storage import BlobStore
from dmhub.jobs.models import Job, JobStatus
from dmhub.jobs.registry import InputRef, JobCancelled, JobFailed, JobOutcome, get_kind
from dmhub.jobs.signals import notify, pg_notify

log = logging.getLogger("dmhub.jobs")

jobs_table: sa.Table = Job.__table__  # type: ignore[assignment]
MESSAGE_CHARS = 500
RESERVED_RESULT_KEYS = frozenset({"summary", "blobs"})


@dataclass(frozen=True)
class Runtime:
    """What a worker needs to run jobs: the same settings, database and blob store as the API."""

    settings: Settings
    database: Database
    blobs: BlobStore

    @property
    def lease(self) -> timedelta:
        return timedelta(seconds=self.settings.job_lease_seconds)


class StopWork(BaseException):
    """Stops a job's work from inside ``progress()``. A BaseException, so that a kind's ``except
    Exception`` cannot swallow it."""


class LeaseLost(StopWork):
    """Another worker (or the reaper) owns the job now: this attempt's work is thrown away."""


class WorkerShutdown(StopWork):
    """The worker is stopping: the job goes back to the queue."""


def worker_name(runner: str, index: int | None = None) -> str:
    """``embedded@host/pid/w0``: unique among live workers, readable in the job's history."""
    suffix = f"/w{index}" if index is not None else ""
    return f"{runner}@{socket.gethostname()}/{os.getpid()}{suffix}"[:200]


def _fmt(ts: datetime | None) -> str:
    return ts.strftime("%Y-%m-%d %H:%M:%S UTC") if ts is not None else "never"


def _plural(n: int, word: str) -> str:
    return f"{n} {word}" if n == 1 else f"{n} {word}s"


def jsonable(value: Any) -> Any:
    """JSON for a result column: numpy scalars and arrays become numbers and lists, UUIDs and dates
    strings; NaN and ±inf (which JSON cannot carry) become null."""

    def fallback(obj: Any) -> Any:
        if isinstance(obj, np.ndarray | np.generic):
            return obj.tolist()
        raise TypeError(f"{type(obj).__name__} is not JSON serialisable")

    def finite(obj: Any) -> Any:
        if isinstance(obj, float) and not math.isfinite(obj):
            return None
        if isinstance(obj, dict):
            return {k: finite(v) for k, v in obj.items()}
        if isinstance(obj, list):
            return [finite(v) for v in obj]
        return obj

    return finite(to_jsonable_python(value, fallback=fallback))


# --- claiming ----------------------------------------------------------------------------------------


def _announce(session: Session, settings: Settings, job_id: uuid.UUID) -> None:
    """Tell other processes of this change with its transaction (Celery on PostgreSQL: ``NOTIFY``); the
    streams of this process are woken by :func:`notify` once it is committed."""
    if settings.job_backend == "celery":
        pg_notify(session, job_id)


def _claim_values(owner: str, now: datetime, lease: timedelta) -> dict[str, Any]:
    return {
        "status": JobStatus.RUNNING.value,
        "attempts": jobs_table.c.attempts + 1,
        "lease_owner": owner,
        "lease_expires_at": now + lease,
        "heartbeat_at": now,
        "started_at": now,
        "progress": 0.0,
        "software_version": __version__,
    }


def _after_claim(session: Session, job_id: uuid.UUID, owner: str, now: datetime) -> None:
    job = session.get(Job, job_id, populate_existing=True)
    assert job is not None
    job.progress_message = f"running (attempt {job.attempts} of {job.max_attempts})"
    job.history = [
        *job.history,
        {"attempt": job.attempts, "worker": owner, "started_at": now.isoformat(), "ended_at": None},
    ]


def claim_next(runtime: Runtime, *, owner: str) -> uuid.UUID | None:
    """Take the oldest queued job, or None when there is none."""
    now = utcnow()
    oldest = (
        sa.select(jobs_table.c.id)
        .where(jobs_table.c.status == JobStatus.QUEUED.value)
        .order_by(jobs_table.c.created_at, jobs_table.c.id)
        .limit(1)
        .with_for_update(skip_locked=True)  # PostgreSQL; SQLite's single writer makes it atomic anyway
        .scalar_subquery()
    )
    statement = (
        sa.update(jobs_table)
        .where(jobs_table.c.id == oldest, jobs_table.c.status == JobStatus.QUEUED.value)
        .values(**_claim_values(owner, now, runtime.lease))
        .returning(jobs_table.c.id)
    )
    with runtime.database.session() as session:
        job_id = session.execute(statement).scalar_one_or_none()
        if job_id is not None:
            _after_claim(session, job_id, owner, now)
            _announce(session, runtime.settings, job_id)
    if job_id is not None:
        notify(job_id)
    return job_id


def claim(runtime: Runtime, job_id: uuid.UUID, *, owner: str) -> bool:
    """Take this job if it is still queued (a Celery task's job); False when it is not."""
    now = utcnow()
    statement = (
        sa.update(jobs_table)
        .where(jobs_table.c.id == job_id, jobs_table.c.status == JobStatus.QUEUED.value)
        .values(**_claim_values(owner, now, runtime.lease))
        .returning(jobs_table.c.id)
    )
    with runtime.database.session() as session:
        claimed = session.execute(statement).scalar_one_or_none() is not None
        if claimed:
            _after_claim(session, job_id, owner, now)
            _announce(session, runtime.settings, job_id)
    if claimed:
        notify(job_id)
    return claimed


def _lock_owned(session: Session, job_id: uuid.UUID, owner: str, **values: Any) -> Job | None:
    """Write ``values`` to the job if ``owner`` still holds it, and return the row (locked for the rest
    of the transaction); None when the lease was lost."""
    now = utcnow()
    statement = (
        sa.update(jobs_table)
        .where(
            jobs_table.c.id == job_id,
            jobs_table.c.status == JobStatus.RUNNING.value,
            jobs_table.c.lease_owner == owner,
        )
        .values(heartbeat_at=now, **values)
        .returning(jobs_table.c.id)
    )
    if session.execute(statement).scalar_one_or_none() is None:
        return None
    return session.get(Job, job_id, populate_existing=True)


def _close_attempt(job: Job, outcome: str, now: datetime) -> None:
    history = [dict(h) for h in job.history]
    if history and history[-1].get("ended_at") is None:
        history[-1].update(ended_at=now.isoformat(), outcome=outcome)
    job.history = history


def _end(job: Job, status: JobStatus, *, now: datetime, error: str | None, message: str) -> None:
    _close_attempt(job, status.value, now)
    job.status = status.value
    job.error = error
    job.progress_message = message[:MESSAGE_CHARS]
    job.finished_at = now
    job.lease_owner = None
    job.lease_expires_at = None
    if status is JobStatus.SUCCEEDED:
        job.progress = 1.0
    else:
        job.result = None


# --- a running job -----------------------------------------------------------------------------------


@dataclass
class RunningJob:
    """The :class:`dmhub.jobs.registry.JobContext` of one attempt, and its lease."""

    job_id: uuid.UUID
    settings: Settings
    blobs: BlobStore
    database: Database
    params: dict[str, Any]
    inputs: tuple[InputRef, ...]
    owner: str
    shutdown: threading.Event = field(default_factory=threading.Event)
    cancel_seen: bool = False
    lost: bool = False
    _pending: tuple[float, str] | None = None
    _last_write: float = -math.inf
    _last_check: float = field(default_factory=time.monotonic)
    _lock: threading.Lock = field(default_factory=threading.Lock)
    #: Set by a running :class:`Heartbeat`: progress is then written by its thread, not the job's.
    _wake: threading.Event | None = None

    # -- the JobContext API ---------------------------------------------------------------------------

    def progress(self, fraction: float, message: str) -> None:
        if not (0.0 <= fraction <= 1.0):  # also refuses NaN
            raise ValueError(f"progress fraction={fraction} must be between 0 and 1")
        self._raise_if_stopped()
        now = time.monotonic()
        due = now - self._last_write >= self.settings.job_progress_interval_seconds or fraction >= 1.0
        wake = self._wake
        if due and wake is not None:
            # the heartbeat thread writes it at once, so the computation never waits for the database
            with self._lock:
                self._pending = (float(fraction), str(message))
                self._last_write = now
            wake.set()
        elif due:
            try:
                self.renew((float(fraction), str(message)))
            except sa.exc.SQLAlchemyError:  # a database hiccup must not fail the work: the lease decides
                log.warning("progress write failed", exc_info=True, extra={"job_id": str(self.job_id)})
                with self._lock:
                    self._pending = (float(fraction), str(message))
            self._raise_if_stopped()
        else:
            with self._lock:
                self._pending = (float(fraction), str(message))  # written by the next heartbeat

    def check_cancelled(self) -> None:
        self._raise_if_stopped()
        now = time.monotonic()
        if now - self._last_check >= max(self.settings.job_progress_interval_seconds, 0.05):
            self._last_check = now
            try:
                with self.database.session() as session:
                    flag = session.scalar(
                        sa.select(jobs_table.c.cancel_requested).where(jobs_table.c.id == self.job_id)
                    )
            except sa.exc.SQLAlchemyError:
                log.warning("cancel check failed", exc_info=True, extra={"job_id": str(self.job_id)})
                flag = False
            self.cancel_seen = self.cancel_seen or bool(flag)
            self._raise_if_stopped()

    # -- the lease ------------------------------------------------------------------------------------

    def _raise_if_stopped(self) -> None:
        if self.lost:
            raise LeaseLost(f"job {self.job_id}: the lease of {self.owner} was taken over")
        if self.shutdown.is_set():
            raise WorkerShutdown(f"job {self.job_id}: {self.owner} is shutting down")
        if self.cancel_seen:
            raise JobCancelled("cancelled on request")

    def renew(self, progress: tuple[float, str] | None = None) -> None:
        """Extend the lease (and write the latest progress); learn about a cancel or a lost lease."""
        with self._lock:
            if progress is None and self._pending is not None:
                progress = self._pending
            self._pending = None
            now = utcnow()
            values: dict[str, Any] = {"heartbeat_at": now, "lease_expires_at": now + self._lease}
            if progress is not None:
                values.update(progress=progress[0], progress_message=progress[1][:MESSAGE_CHARS])
            statement = (
                sa.update(jobs_table)
                .where(
                    jobs_table.c.id == self.job_id,
                    jobs_table.c.status == JobStatus.RUNNING.value,
                    jobs_table.c.lease_owner == self.owner,
                )
                .values(**values)
                .returning(jobs_table.c.cancel_requested)
            )
            try:
                with self.database.session() as session:
                    row = session.execute(statement).first()
                    if progress is not None and row is not None:
                        _announce(session, self.settings, self.job_id)
            except BaseException:
                self._pending = self._pending or progress  # written by the next successful renewal
                raise
            if progress is not None:
                notify(self.job_id)
            self._last_write = self._last_check = time.monotonic()
            if row is None:
                self.lost = True
            elif row[0]:
                self.cancel_seen = True

    @property
    def _lease(self) -> timedelta:
        return timedelta(seconds=self.settings.job_lease_seconds)


class Heartbeat:
    """A thread that keeps a running job's lease alive, even while the job sits in one long numpy call."""

    def __init__(self, job: RunningJob, interval_s: float) -> None:
        self.job = job
        self.interval_s = interval_s
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name=f"dmhub-heartbeat-{job.job_id}", daemon=True)

    def __enter__(self) -> Heartbeat:
        self._wake = threading.Event()
        self._thread.start()
        self.job._wake = self._wake
        return self

    def __exit__(self, *_exc: object) -> None:
        self.job._wake = None
        self._stop.set()
        self._wake.set()
        self._thread.join()  # a progress still pending is superseded by the job's end (or its release)

    def _run(self) -> None:
        """Renew the lease every ``interval_s``, and at once when the job hands over a progress value."""
        while True:
            self._wake.wait(self.interval_s)
            self._wake.clear()
            if self._stop.is_set():
                return
            try:
                self.job.renew()
            except Exception:  # the database may be briefly away; the lease is the safety net
                log.warning("job heartbeat failed", exc_info=True, extra={"job_id": str(self.job.job_id)})
            if self.job.lost:
                return


# --- running a claimed job ---------------------------------------------------------------------------


@dataclass(frozen=True)
class Verdict:
    status: str  # succeeded | failed | cancelled | lost | released
    error: str | None = None


def execute(
    runtime: Runtime, job_id: uuid.UUID, *, owner: str, shutdown: threading.Event | None = None
) -> Verdict:
    """Run a job this worker has just claimed, to its end (or until the lease is lost / the worker stops)."""
    with runtime.database.session() as session:
        job = session.get(Job, job_id)
        if job is None or job.lease_owner != owner:
            return Verdict("lost")
        kind_name, params = job.kind, dict(job.params)
        inputs = tuple(
            InputRef(kind=i["kind"], id=uuid.UUID(str(i["id"])), sha256=i["sha256"]) for i in job.inputs
        )
    ctx = RunningJob(
        job_id=job_id,
        settings=runtime.settings,
        blobs=runtime.blobs,
        database=runtime.database,
        params=params,
        inputs=inputs,
        owner=owner,
        shutdown=shutdown if shutdown is not None else threading.Event(),
    )
    try:
        kind = get_kind(kind_name)
    except KeyError:
        return _finish(
            runtime,
            ctx,
            JobStatus.FAILED,
            f"the worker {owner} (dmhub {__version__}) does not know the job kind {kind_name!r}; "
            "start workers of the same version as the API",
        )
    log.info("job started", extra={"job_id": str(job_id), "kind": kind_name, "worker": owner})
    started = time.perf_counter()
    outcome: JobOutcome | None = None
    failure: tuple[JobStatus, str] | None = None
    try:
        with Heartbeat(ctx, runtime.settings.job_heartbeat_seconds):
            try:
                outcome = kind.run(ctx)
                if not isinstance(outcome, JobOutcome):
                    raise TypeError(f"the job kind returned {type(outcome).__name__}, not a JobOutcome")
            except JobCancelled:
                failure = (JobStatus.CANCELLED, "cancelled on request")
            except JobFailed as exc:
                failure = (JobStatus.FAILED, exc.reason)
            except Exception as exc:
                log.exception("job raised", extra={"job_id": str(job_id), "kind": kind_name})
                failure = (
                    JobStatus.FAILED,
                    f"{kind_name} stopped on an unexpected error: {type(exc).__name__}: {exc}"[:1000],
                )
    except LeaseLost:
        log.warning("job lease lost; its result is discarded", extra={"job_id": str(job_id), "worker": owner})
        return Verdict("lost")
    except WorkerShutdown:
        return release(runtime, job_id, owner=owner)
    elapsed = time.perf_counter() - started
    if failure is not None:
        verdict = _finish(runtime, ctx, failure[0], failure[1])
    else:
        assert outcome is not None
        verdict = _succeed(runtime, ctx, outcome)
    log.info(
        "job ended",
        extra={
            "job_id": str(job_id),
            "kind": kind_name,
            "status": verdict.status,
            "seconds": round(elapsed, 3),
        },
    )
    return verdict


def _finish(runtime: Runtime, ctx: RunningJob, status: JobStatus, error: str) -> Verdict:
    try:
        return _finish_once(runtime, ctx, status, error)
    finally:
        notify(ctx.job_id)


def _finish_once(runtime: Runtime, ctx: RunningJob, status: JobStatus, error: str) -> Verdict:
    with runtime.database.session() as session:
        job = _lock_owned(session, ctx.job_id, ctx.owner)
        if job is None:
            return Verdict("lost")
        with ctx._lock:
            pending, ctx._pending = ctx._pending, None
        if pending is not None:  # how far it got, handed to the heartbeat but not written yet
            job.progress = pending[0]
        message = "cancelled" if status is JobStatus.CANCELLED else "failed"
        _end(job, status, now=utcnow(), error=error, message=message)
        _announce(session, runtime.settings, ctx.job_id)
    return Verdict(status.value, error)


def _succeed(runtime: Runtime, ctx: RunningJob, outcome: JobOutcome) -> Verdict:
    try:
        return _succeed_once(runtime, ctx, outcome)
    finally:
        notify(ctx.job_id)


def _succeed_once(runtime: Runtime, ctx: RunningJob, outcome: JobOutcome) -> Verdict:
    missing = [name for name, sha in outcome.blobs if not runtime.blobs.exists(sha)]
    if missing:
        return _finish(
            runtime, ctx, JobStatus.FAILED, f"result blob(s) {', '.join(missing)} were not written"
        )
    try:
        with runtime.database.session() as session:
            job = _lock_owned(session, ctx.job_id, ctx.owner)
            if job is None:
                return Verdict("lost")
            now = utcnow()
            _announce(session, runtime.settings, ctx.job_id)
            if job.cancel_requested:  # asked to stop while finishing: a cancel always wins
                _end(job, JobStatus.CANCELLED, now=now, error="cancelled on request", message="cancelled")
                return Verdict(JobStatus.CANCELLED.value, "cancelled on request")
            refs = jsonable(outcome.commit(session)) if outcome.commit is not None else {}
            if not isinstance(refs, dict) or RESERVED_RESULT_KEYS & set(refs):
                raise TypeError(f"commit must return a dict without the keys {sorted(RESERVED_RESULT_KEYS)}")
            job.result = {
                "summary": jsonable(outcome.summary),
                "blobs": [{"name": name, "sha256": sha} for name, sha in outcome.blobs],
                **refs,
            }
            _end(job, JobStatus.SUCCEEDED, now=now, error=None, message="done")
    except Exception as exc:
        log.exception("storing the job result failed", extra={"job_id": str(ctx.job_id)})
        return _finish(
            runtime, ctx, JobStatus.FAILED, f"storing the result failed: {type(exc).__name__}: {exc}"
        )
    return Verdict(JobStatus.SUCCEEDED.value)


def release(runtime: Runtime, job_id: uuid.UUID, *, owner: str) -> Verdict:
    """Put a job back in the queue because its worker is stopping; the attempt does not count."""
    with runtime.database.session() as session:
        job = _lock_owned(session, job_id, owner)
        if job is None:
            return Verdict("lost")
        now = utcnow()
        _close_attempt(job, "released", now)
        job.status = JobStatus.QUEUED.value
        job.attempts = max(0, job.attempts - 1)
        job.lease_owner = None
        job.lease_expires_at = None
        job.enqueued_at = now
        job.progress = 0.0
        job.progress_message = f"waiting: its worker {owner} stopped at {_fmt(now)}; it will run again"
        _announce(session, runtime.settings, job_id)
    notify(job_id)
    log.info("job released at shutdown", extra={"job_id": str(job_id), "worker": owner})
    return Verdict("released")


# --- the reaper --------------------------------------------------------------------------------------


@dataclass
class ReapReport:
    requeued: list[uuid.UUID] = field(default_factory=list)
    failed: list[uuid.UUID] = field(default_factory=list)
    cancelled: list[uuid.UUID] = field(default_factory=list)


def reap(runtime: Runtime, *, now: datetime | None = None) -> ReapReport:
    """Give up the jobs whose worker stopped renewing its lease: re-queue them, or fail them when their
    attempts are used up (or cancel them, if that was asked). Safe to run in many processes at once."""
    now = now or utcnow()
    report = ReapReport()
    expired = (
        sa.or_(jobs_table.c.lease_expires_at < now, jobs_table.c.lease_expires_at.is_(None)),
        jobs_table.c.status == JobStatus.RUNNING.value,
    )
    with runtime.database.session() as session:
        candidates = session.execute(
            sa.select(jobs_table.c.id, jobs_table.c.lease_owner).where(*expired)
        ).all()
    for job_id, owner in candidates:
        with runtime.database.session() as session:
            taken = session.execute(
                sa.update(jobs_table)
                .where(
                    jobs_table.c.id == job_id, jobs_table.c.lease_owner.is_not_distinct_from(owner), *expired
                )
                .values(lease_owner=None, lease_expires_at=None)
                .returning(jobs_table.c.id)
            ).scalar_one_or_none()
            if taken is None:
                continue  # it renewed its lease, or another reaper got there first
            job = session.get(Job, job_id, populate_existing=True)
            assert job is not None
            seen = f"last seen {_fmt(job.heartbeat_at)} on {owner or 'an unknown worker'}"
            if job.cancel_requested:
                _end(
                    job,
                    JobStatus.CANCELLED,
                    now=now,
                    error=f"cancelled on request ({seen})",
                    message="cancelled",
                )
                report.cancelled.append(job_id)
            elif job.attempts >= job.max_attempts:
                reason = f"worker lost {_plural(job.attempts, 'time')}; {seen}"
                _end(job, JobStatus.FAILED, now=now, error=reason, message="failed")
                report.failed.append(job_id)
            else:
                _close_attempt(job, "lost", now)
                job.status = JobStatus.QUEUED.value
                job.enqueued_at = now
                job.progress = 0.0
                job.progress_message = (
                    f"waiting for attempt {job.attempts + 1} of {job.max_attempts}: the worker was lost ({seen})"
                )[:MESSAGE_CHARS]
                report.requeued.append(job_id)
            _announce(session, runtime.settings, job_id)
        notify(job_id)
        log.warning(
            "job worker lost",
            extra={"job_id": str(job_id), "worker": owner, "requeued": job_id in report.requeued},
        )
    return report


def stale_queued(runtime: Runtime, *, older_than_s: float, now: datetime | None = None) -> list[uuid.UUID]:
    """Queued jobs last handed to the broker more than ``older_than_s`` ago (their message may be lost);
    marks them as handed over again now. For the Celery runner, whose duplicates are harmless."""
    now = now or utcnow()
    limit = now - timedelta(seconds=older_than_s)
    with runtime.database.session() as session:
        rows = session.execute(
            sa.select(jobs_table.c.id, jobs_table.c.enqueued_at).where(
                jobs_table.c.status == JobStatus.QUEUED.value, jobs_table.c.enqueued_at < limit
            )
        ).all()
    resend = []
    for job_id, enqueued_at in rows:
        with runtime.database.session() as session:
            updated = session.execute(
                sa.update(jobs_table)
                .where(
                    jobs_table.c.id == job_id,
                    jobs_table.c.status == JobStatus.QUEUED.value,
                    jobs_table.c.enqueued_at == enqueued_at,
                )
                .values(enqueued_at=now)
                .returning(jobs_table.c.id)
            ).scalar_one_or_none()
        if updated is not None:
            resend.append(job_id)
    return resend


class PeriodicThread:
    """Calls ``fn`` every ``interval_s`` in a daemon thread until stopped (the reaper)."""

    def __init__(self, name: str, interval_s: float, fn: Callable[[], None]) -> None:
        self.interval_s = interval_s
        self.fn = fn
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name=name, daemon=True)

    def start(self) -> None:
        self._thread.start()

    def is_alive(self) -> bool:
        return self._thread.is_alive()

    def stop(self, timeout_s: float = 5.0) -> None:
        self._stop.set()
        if self._thread.is_alive():
            self._thread.join(timeout_s)

    def _run(self) -> None:
        while True:
            try:
                self.fn()
            except Exception:
                log.warning("periodic job task failed", exc_info=True, extra={"task": self._thread.name})
            if self._stop.wait(self.interval_s):
                return
