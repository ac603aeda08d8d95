"""``dmhub worker-health``: the container healthcheck of a Celery worker (docker-compose ``worker``).

Exit 0 when a ``dmhub worker`` of this machine (container) and queue has a live heartbeat in Redis, 1 when
none has (Docker's "unhealthy"; it reserves 2). See :mod:`dmhub.jobs.heartbeat`.
"""

from __future__ import annotations

import argparse
import socket
import sys

from dmhub.core.commands import extension


def cmd_worker_health(args: argparse.Namespace) -> int:
    from dmhub.core.config import get_settings
    from dmhub.jobs.backend import redact_url
    from dmhub.jobs.heartbeat import live_workers, redis_client

    settings = get_settings()
    machine = args.machine or socket.gethostname()
    client = redis_client(settings.redis_url, timeout_s=2.0)
    try:
        beats = live_workers(client, settings.celery_queue, machine=machine)
    except Exception as exc:
        print(
            f"dmhub worker-health: Redis unreachable at {redact_url(settings.redis_url)} ({type(exc).__name__})",
            file=sys.stderr,
        )
        return 1
    finally:
        client.close()
    if not beats:
        print(
            f"dmhub worker-health: no live worker heartbeat of {machine} on queue {settings.celery_queue!r}",
            file=sys.stderr,
        )
        return 1
    for beat in beats:
        print(f"{beat.nodename} pid {beat.pid}: alive, last heartbeat {beat.age_s:.1f} s ago")
    return 0


@extension
def add_job_commands(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    p = sub.add_parser(
        "worker-health",
        help="exit 0 if a `dmhub worker` of this machine has a live heartbeat (a healthcheck)",
    )
    p.add_argument("--machine", default=None, help="host name of the worker (default: this machine's)")
    p.set_defaults(handler=cmd_worker_health)
