"""The Celery application of the distributed job backend (``DMHUB_JOB_BACKEND=celery``).

Workers are started with ``dmhub worker``; they connect to ``DMHUB_REDIS_URL`` as broker and result
backend.
"""

from __future__ import annotations

from celery import Celery

from dmhub import __version__


def make_celery(redis_url: str) -> Celery:
    app = Celery("dmhub", broker=redis_url, backend=redis_url)
    app.conf.update(
        task_acks_late=True,  # a task whose worker dies is redelivered, not lost
        task_reject_on_worker_lost=True,
        worker_prefetch_multiplier=1,
        task_serializer="json",
        result_serializer="json",
        accept_content=["json"],
        broker_connection_retry_on_startup=True,
        result_expires=3600,
    )

    @app.task(name="dmhub.ping")
    def ping() -> dict[str, str]:
        """Round trip used by readiness checks and tests to prove a worker is consuming."""
        return {"pong": "ok", "version": __version__}

    return app
