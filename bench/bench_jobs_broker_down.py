"""POST /jobs with the Celery broker down (a closed 127.0.0.1 port): the answer must not wait on the broker.
Prints the median and the worst latency of 20 requests, against GET /healthz in the same run (baseline)."""

from __future__ import annotations

import socket
import statistics
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))  # tests.jobs.kinds: the test.count job kind

from fastapi.testclient import TestClient

from dmhub.core.config import Settings
from dmhub.core.migrate import upgrade
from dmhub.demo.service import load_demo
from dmhub.main import create_app


def closed_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def timed(fn: object, n: int = 20) -> list[float]:
    out = []
    for _ in range(n):
        t0 = time.perf_counter()
        fn()  # type: ignore[operator]
        out.append(time.perf_counter() - t0)
    return out


def main() -> None:
    import tests.jobs.kinds  # noqa: F401

    with tempfile.TemporaryDirectory() as tmp:
        settings = Settings(
            environment="test",
            var_dir=Path(tmp),
            log_format="text",
            log_level="ERROR",
            job_backend="celery",
            redis_url=f"redis://127.0.0.1:{closed_port()}/0",
            argon2_time_cost=1,
            argon2_memory_kib=8,
            argon2_parallelism=1,
        )
        upgrade(settings.database_url)
        app = create_app(settings)
        with app.state.db.session() as session:
            demo = load_demo(session, settings=settings)
        account = demo.account("supplier_a")
        with TestClient(app, base_url="http://127.0.0.1") as c:
            r = c.post("/api/v1/auth/sign-in", json={"email": account.email, "password": account.password})
            c.headers["X-CSRF-Token"] = r.json().get("csrf_token") or c.cookies.get("dmhub_csrf", "")
            url = f"/api/v1/projects/{demo.project_id}/jobs"

            def post() -> None:
                resp = c.post(url, json={"kind": "test.count", "params": {"steps": 1}})
                assert resp.status_code == 202, resp.text

            base = timed(lambda: c.get("/healthz"))
            jobs = timed(post)
    print(
        f"GET /healthz            median {statistics.median(base) * 1e3:7.1f} ms  max {max(base) * 1e3:7.1f} ms"
    )
    print(
        f"POST /jobs, broker down median {statistics.median(jobs) * 1e3:7.1f} ms  max {max(jobs) * 1e3:7.1f} ms"
    )
    print(f"ratio of medians {statistics.median(jobs) / statistics.median(base):.1f}; target: max < 1000 ms")


if __name__ == "__main__":
    main()
