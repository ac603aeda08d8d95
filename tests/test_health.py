"""/healthz, /readyz, OpenAPI and the served web interface."""

from __future__ import annotations

import os
import uuid

import pytest
from fastapi.testclient import TestClient

from dmhub.core.config import Settings
from dmhub.main import create_app


def test_liveness(client: TestClient) -> None:
    r = client.get("/healthz")
    assert r.status_code == 200
    assert r.json()["status"] == "ok"


def test_readiness_embedded(client: TestClient) -> None:
    r = client.get("/readyz")
    assert r.status_code == 200
    body = r.json()
    assert body["status"] == "ready"
    assert {c["name"]: (c["ok"], c["required"]) for c in body["checks"]} == {
        "database": (True, True),
        "blob store": (True, True),
        "job backend": (True, False),
        "job workers": (True, False),
    }
    workers = next(c for c in body["checks"] if c["name"] == "job workers")
    assert workers["detail"] == "2 of 2 embedded worker thread(s) alive"


def test_readiness_is_degraded_when_the_embedded_runner_is_not_running(settings: Settings) -> None:
    c = TestClient(create_app(settings))  # no lifespan: the runner's threads were never started
    r = c.get("/readyz")
    assert r.status_code == 200  # reads are still served: stay in the load balancer
    body = r.json()
    assert body["status"] == "degraded"
    failing = [c for c in body["checks"] if not c["ok"]]
    assert [c["name"] for c in failing] == ["job workers"]
    assert failing[0]["detail"].startswith("0 of 2 embedded worker thread(s) alive")


def test_readiness_is_degraded_with_an_unreachable_broker(settings: Settings) -> None:
    app = create_app(
        settings.model_copy(update={"job_backend": "celery", "redis_url": "redis://:pw@127.0.0.1:1/0"})
    )
    with TestClient(app) as c:
        r = c.get("/readyz")
    assert r.status_code == 200
    assert r.json()["status"] == "degraded"
    checks = {c["name"]: c for c in r.json()["checks"]}
    assert checks["database"]["ok"] is True and checks["blob store"]["ok"] is True
    assert checks["job backend"]["ok"] is False
    assert "unreachable" in checks["job backend"]["detail"]
    assert "pw" not in checks["job backend"]["detail"]  # the password is redacted
    assert checks["job workers"] == {
        "name": "job workers",
        "ok": False,
        "detail": "unknown: the broker is unreachable",
        "required": False,
    }


def test_readiness_is_503_without_the_database(settings: Settings) -> None:
    url = "postgresql://dmhub@127.0.0.1:1/dmhub"  # nothing listens on port 1
    c = TestClient(create_app(settings.model_copy(update={"database_url": url})))
    r = c.get("/readyz")
    assert r.status_code == 503
    assert r.json()["status"] == "not ready"
    assert {c["name"] for c in r.json()["checks"] if not c["ok"]} >= {"database"}


@pytest.mark.skipif(not os.environ.get("DMHUB_TEST_REDIS_URL"), reason="DMHUB_TEST_REDIS_URL not set")
def test_readiness_counts_worker_heartbeats(settings: Settings) -> None:
    from dmhub.jobs.heartbeat import HeartbeatThread

    queue = f"readyz-{uuid.uuid4().hex[:8]}"  # no worker consumes it
    redis_url = os.environ["DMHUB_TEST_REDIS_URL"]
    app = create_app(
        settings.model_copy(update={"job_backend": "celery", "redis_url": redis_url, "celery_queue": queue})
    )
    with TestClient(app) as c:
        r = c.get("/readyz")
        assert r.status_code == 200 and r.json()["status"] == "degraded", r.text
        checks = {c["name"]: c for c in r.json()["checks"]}
        assert checks["job backend"]["ok"] is True
        assert checks["job workers"]["ok"] is False
        assert f"no Celery worker heard on queue '{queue}'" in checks["job workers"]["detail"]

        beat = HeartbeatThread(redis_url, queue, interval_s=5, nodename="w1@test", concurrency=3)
        beat.beat()
        try:
            r = c.get("/readyz")
            assert r.json()["status"] == "ready", r.text
            workers = next(c for c in r.json()["checks"] if c["name"] == "job workers")
            assert workers["detail"] == f"1 Celery worker(s), 3 slot(s) on queue '{queue}'"
        finally:
            beat.stop()  # a warm shutdown deletes the heartbeat: capacity is gone at once
        assert c.get("/readyz").json()["status"] == "degraded"


def test_openapi_and_docs(client: TestClient) -> None:
    spec = client.get("/api/v1/openapi.json").json()
    assert spec["info"]["title"] == "Disturbance Model Hub API"
    op_ids = [op["operationId"] for path in spec["paths"].values() for op in path.values()]
    assert "health_liveness" in op_ids and "health_readiness" in op_ids
    assert len(op_ids) == len(set(op_ids))
    for op_id in op_ids:  # readable: snake_case words, no path/method noise FastAPI adds by default
        assert op_id.replace("_", "").isalnum() and "__" not in op_id, op_id
    docs = client.get("/api/docs")
    assert docs.status_code == 200 and "swagger" in docs.text.lower()


def test_frontend_is_served_at_root(tmp_path, settings: Settings) -> None:  # type: ignore[no-untyped-def]
    dist = tmp_path / "dist"
    (dist / "assets").mkdir(parents=True)
    (dist / "index.html").write_text("<!doctype html><div id=root></div>")
    (dist / "assets" / "app.js").write_text("console.log(1)")
    (dist / "favicon.svg").write_text("<svg/>")
    with TestClient(create_app(settings.model_copy(update={"frontend_dist": dist}))) as c:
        assert c.get("/").text.startswith("<!doctype html>")
        assert c.get("/projects/1/equipment").text.startswith("<!doctype html>")  # client-side route
        assert c.get("/assets/app.js").text == "console.log(1)"
        assert c.get("/favicon.svg").text == "<svg/>"
        assert c.get("/../../etc/passwd").status_code in (200, 404)  # never a file outside dist
        assert "root:" not in c.get("/..%2f..%2fetc/passwd").text
        assert c.get("/api/v1/unknown").headers["content-type"].startswith("application/problem+json")


def test_unbuilt_frontend_says_how_to_build(tmp_path, settings: Settings) -> None:  # type: ignore[no-untyped-def]
    with TestClient(create_app(settings.model_copy(update={"frontend_dist": tmp_path / "none"}))) as c:
        r = c.get("/")
    assert r.status_code == 404
    assert "make run" in r.json()["detail"]
