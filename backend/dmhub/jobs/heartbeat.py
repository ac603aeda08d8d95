"""Heartbeats of Celery workers, so ``/readyz`` can tell job *capacity* from a reachable broker.

Each ``dmhub worker`` (its main process) writes a Redis key ``dmhub:worker:<queue>:<machine>:<pid>`` every
``DMHUB_WORKER_HEARTBEAT_SECONDS`` with a time-to-live of three beats, and deletes it at a warm shutdown.
A live key is a worker that consumes the queue; a killed or hung worker's key expires by itself, so no
table needs cleaning. ``/readyz`` counts the live keys of its queue; ``dmhub worker-health`` (the compose
healthcheck) looks for the key of its own machine.
"""

from __future__ import annotations

import json
import logging
import os
import socket
import threading
import time
from dataclasses import dataclass
from typing import Any

log = logging.getLogger("dmhub.jobs")

KEY_PREFIX = "dmhub:worker"
TTL_BEATS = 3  # a key outlives two missed beats


def heartbeat_key(queue: str, machine: str, pid: int) -> str:
    return f"{KEY_PREFIX}:{queue}:{machine}:{pid}"


def redis_client(url: str, *, timeout_s: float = 1.0) -> Any:
    import redis

    return redis.Redis.from_url(url, socket_connect_timeout=timeout_s, socket_timeout=timeout_s)


@dataclass(frozen=True)
class WorkerBeat:
    key: str
    nodename: str
    machine: str
    pid: int
    concurrency: int | None
    version: str
    age_s: float


def live_workers(client: Any, queue: str, *, machine: str | None = None) -> list[WorkerBeat]:
    """The workers of ``queue`` whose heartbeat has not expired (only ``machine``'s when given)."""
    pattern = heartbeat_key(queue, machine or "*", 0).rsplit(":", 1)[0] + ":*"
    beats = []
    now = time.time()
    for key in client.scan_iter(match=pattern, count=100):
        raw = client.get(key)
        if raw is None:  # expired between SCAN and GET
            continue
        try:
            value = json.loads(raw)
            beats.append(
                WorkerBeat(
                    key=key.decode() if isinstance(key, bytes) else str(key),
                    nodename=str(value["nodename"]),
                    machine=str(value["machine"]),
                    pid=int(value["pid"]),
                    concurrency=value.get("concurrency"),
                    version=str(value.get("version", "")),
                    age_s=max(0.0, now - float(value["at"])),
                )
            )
        except (ValueError, KeyError, TypeError):
            log.warning("ignoring a malformed worker heartbeat", extra={"key": str(key)})
    return sorted(beats, key=lambda b: b.nodename)


class HeartbeatThread:
    """Writes this worker's heartbeat every ``interval_s`` until :meth:`stop` (which deletes it)."""

    def __init__(
        self, redis_url: str, queue: str, *, interval_s: float, nodename: str, concurrency: int | None
    ) -> None:
        from dmhub import __version__

        self.interval_s = interval_s
        self.machine = socket.gethostname()
        self.pid = os.getpid()
        self.key = heartbeat_key(queue, self.machine, self.pid)
        self._client = redis_client(redis_url, timeout_s=max(0.5, min(2.0, interval_s)))
        self._value = {
            "nodename": nodename,
            "machine": self.machine,
            "pid": self.pid,
            "concurrency": concurrency,
            "version": __version__,
        }
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._run, name="dmhub-worker-heartbeat", daemon=True)

    def beat(self) -> None:
        ttl_ms = max(1000, int(self.interval_s * TTL_BEATS * 1000))
        self._client.set(self.key, json.dumps({**self._value, "at": time.time()}), px=ttl_ms)

    def start(self) -> None:
        self._thread.start()

    def _run(self) -> None:
        while not self._stop.is_set():
            try:
                self.beat()
            except Exception:  # the broker is away: the key expires, readiness says so
                log.warning("could not write the worker heartbeat", exc_info=True)
            self._stop.wait(self.interval_s)

    def stop(self) -> None:
        self._stop.set()
        if self._thread.is_alive():
            self._thread.join(self.interval_s + 2)
        try:
            self._client.delete(self.key)  # gone at once, not after the TTL
        except Exception:
            log.warning("could not delete the worker heartbeat", exc_info=True)
        finally:
            self._client.close()
