"""Reachability of the configured job backend (the Celery broker), for ``/readyz``; the job *capacity*
(live workers) is the runner's ``health()``."""

from __future__ import annotations

from dmhub.core.config import Settings


def check_job_backend(settings: Settings) -> tuple[bool, str]:
    if settings.job_backend == "embedded":
        return True, f"embedded runner, {settings.embedded_workers} worker(s) in this process"
    import redis

    client = redis.Redis.from_url(settings.redis_url, socket_connect_timeout=1, socket_timeout=2)
    try:
        client.ping()
    except redis.RedisError as exc:
        return False, f"celery broker unreachable at {redact_url(settings.redis_url)}: {type(exc).__name__}"
    finally:
        client.close()
    return True, f"celery broker reachable at {redact_url(settings.redis_url)}"


def redact_url(url: str) -> str:
    """Hide a password in a service URL before it is shown or logged."""
    if "@" in url and "://" in url:
        scheme, rest = url.split("://", 1)
        creds, host = rest.rsplit("@", 1)
        user = creds.split(":", 1)[0]
        return f"{scheme}://{user}:***@{host}" if ":" in creds else f"{scheme}://{user}@{host}"
    return url
