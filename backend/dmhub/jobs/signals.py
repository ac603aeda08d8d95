"""Pushed job-state changes: the event stream waits for a signal instead of reading the job every 0.5 s.

Whoever writes a job's state in this process (the embedded runner's claim, progress, finish, release,
the reaper, a cancel request) calls :func:`notify` after its commit; ``GET …/jobs/{id}/events`` waits on
:func:`subscribe` and reads the row only when told (or after ``job_events_fallback_seconds``, in case a
signal came from somewhere this process cannot hear). With the Celery backend on PostgreSQL the workers
are other processes: their writes also send ``NOTIFY dmhub_jobs, '<job id>'`` (:func:`pg_notify`, in the
transaction that changes the row, so it is delivered exactly when the change is visible) and
:class:`PgListener` — one connection per API process — turns them into local signals. Elsewhere (Celery
on SQLite, which a deployment does not use) the stream polls at ``job_events_poll_seconds``.

A subscriber is an ``asyncio.Event`` with its loop: :func:`notify` sets it from any thread with
``call_soon_threadsafe``, so a waiting stream holds no thread.
"""

from __future__ import annotations

import asyncio
import logging
import threading
import uuid
from collections import defaultdict
from collections.abc import Iterator
from contextlib import contextmanager, suppress
from typing import Any

import sqlalchemy as sa
from sqlalchemy.orm import Session

log = logging.getLogger("dmhub.jobs")

PG_CHANNEL = "dmhub_jobs"

_lock = threading.Lock()
_waiters: defaultdict[uuid.UUID, set[tuple[asyncio.AbstractEventLoop, asyncio.Event]]] = defaultdict(set)


def notify(job_id: uuid.UUID) -> None:
    """Wake every stream following ``job_id`` in this process (cheap when nobody follows it)."""
    with _lock:
        waiters = list(_waiters.get(job_id, ()))
    for loop, event in waiters:
        with suppress(RuntimeError):  # that loop has closed: its stream is gone
            loop.call_soon_threadsafe(event.set)


@contextmanager
def subscribe(job_id: uuid.UUID) -> Iterator[asyncio.Event]:
    """An event set whenever ``job_id`` changes, for the life of the ``with`` (call from a coroutine)."""
    entry = (asyncio.get_running_loop(), asyncio.Event())
    with _lock:
        _waiters[job_id].add(entry)
    try:
        yield entry[1]
    finally:
        with _lock:
            subscribers = _waiters.get(job_id)
            if subscribers is not None:
                subscribers.discard(entry)
                if not subscribers:
                    del _waiters[job_id]


def followed() -> int:
    """How many jobs have a stream waiting on them (the registry is emptied as streams end)."""
    with _lock:
        return len(_waiters)


def pg_notify(session: Session, job_id: uuid.UUID) -> None:
    """On PostgreSQL, ``NOTIFY`` the job's change with the transaction that makes it (nothing elsewhere)."""
    bind = session.get_bind()
    if bind.dialect.name == "postgresql":
        session.execute(sa.select(sa.func.pg_notify(PG_CHANNEL, str(job_id))))


class PgListener:
    """A thread that ``LISTEN``s on :data:`PG_CHANNEL` and signals the local streams (Celery workers
    are other processes; the embedded runner signals directly and needs no listener)."""

    def __init__(self, database_url: str) -> None:
        self.database_url = database_url
        self._stopping = threading.Event()
        self._thread = threading.Thread(target=self._run, name="dmhub-job-listener", daemon=True)

    def start(self) -> None:
        self._thread.start()

    def stop(self) -> None:
        self._stopping.set()
        self._thread.join(5)

    def _connect(self) -> Any:
        import psycopg

        url = sa.engine.make_url(self.database_url).set(drivername="postgresql")
        conn = psycopg.connect(url.render_as_string(hide_password=False), autocommit=True)
        conn.execute(f"LISTEN {PG_CHANNEL}")
        return conn

    def _run(self) -> None:
        while not self._stopping.is_set():
            try:
                with self._connect() as conn:
                    while not self._stopping.is_set():
                        for note in conn.notifies(timeout=1.0):
                            try:
                                notify(uuid.UUID(note.payload))
                            except ValueError:
                                continue
            except Exception:  # the streams fall back to polling meanwhile
                log.warning("job notification listener lost its connection; reconnecting", exc_info=True)
                self._stopping.wait(2.0)
