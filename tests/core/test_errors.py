"""Every error is application/problem+json (RFC 9457) with a request id; a 500 leaks nothing."""

import logging

import pytest
from fastapi import FastAPI, Query
from fastapi.testclient import TestClient
from pydantic import BaseModel, Field

from dmhub.core.errors import PROBLEM_JSON, ProblemError


class Body(BaseModel):
    overlap: float = Field(ge=0, lt=1)
    window: str


@pytest.fixture
def app_with_probe_routes(app: FastAPI) -> FastAPI:
    # Probe routes registered by the test: the app has no user routes of its own at this stage.
    @app.post("/api/v1/_probe/validate")
    def validate(body: Body, n: int = Query(gt=0)) -> dict[str, float]:
        return {"overlap": body.overlap}

    @app.get("/api/v1/_probe/boom")
    def boom() -> None:
        raise RuntimeError("secret internal detail: password=hunter2 at /srv/app/x.py")

    @app.get("/api/v1/_probe/conflict")
    def conflict() -> None:
        raise ProblemError(409, "version 3 is approved and cannot change")

    # The catch-all frontend route must stay last for routing; move the probes before it.
    routes = app.router.routes
    fallback = next(r for r in routes if getattr(r, "name", "") == "frontend_page")
    routes.remove(fallback)
    routes.append(fallback)
    return app


def assert_problem(resp, status: int) -> dict:  # type: ignore[no-untyped-def]
    assert resp.status_code == status
    assert resp.headers["content-type"].startswith(PROBLEM_JSON)
    body = resp.json()
    assert body["status"] == status
    assert body["type"].startswith("https://")
    assert body["title"]
    assert body["detail"]
    assert body["request_id"] == resp.headers["x-request-id"]
    return body


def test_404_is_a_problem(client: TestClient) -> None:
    body = assert_problem(client.get("/api/v1/no-such-thing"), 404)
    assert "/api/v1/no-such-thing" in body["detail"]


def test_405_is_a_problem(client: TestClient) -> None:
    resp = client.post("/healthz")
    body = assert_problem(resp, 405)
    assert body["detail"] == "POST is not allowed on /healthz"
    assert resp.headers["allow"] == "GET"


def test_unknown_path_with_other_method_is_404_not_405(client: TestClient) -> None:
    assert_problem(client.delete("/api/v1/nothing/here"), 404)


def test_validation_error_lists_fields(app_with_probe_routes: FastAPI) -> None:
    with TestClient(app_with_probe_routes) as c:
        resp = c.post("/api/v1/_probe/validate?n=0", json={"overlap": 1.5})
    body = assert_problem(resp, 422)
    locs = {tuple(e["loc"]): e["msg"] for e in body["errors"]}
    assert set(locs) == {("query", "n"), ("body", "overlap"), ("body", "window")}
    assert "less than 1" in locs[("body", "overlap")]
    assert body["detail"].startswith("3 invalid fields")


def test_malformed_json_is_a_problem(app_with_probe_routes: FastAPI) -> None:
    with TestClient(app_with_probe_routes) as c:
        resp = c.post(
            "/api/v1/_probe/validate?n=1", content=b"{not json", headers={"content-type": "application/json"}
        )
    body = assert_problem(resp, 422)
    assert body["errors"][0]["loc"][0] == "body"


def test_service_problem(app_with_probe_routes: FastAPI) -> None:
    with TestClient(app_with_probe_routes) as c:
        body = assert_problem(c.get("/api/v1/_probe/conflict"), 409)
    assert body["detail"] == "version 3 is approved and cannot change"


def test_unhandled_exception_leaks_nothing(
    app_with_probe_routes: FastAPI, caplog: pytest.LogCaptureFixture
) -> None:
    with TestClient(app_with_probe_routes, raise_server_exceptions=False) as c:
        with caplog.at_level(logging.ERROR, logger="dmhub.http"):
            resp = c.get("/api/v1/_probe/boom", headers={"x-request-id": "req-42"})
    body = assert_problem(resp, 500)
    assert body["request_id"] == "req-42"
    text = resp.text
    for leaked in ("hunter2", "RuntimeError", "Traceback", "x.py", "secret internal"):
        assert leaked not in text
    # ... but the log has the details, tied to the request id.
    records = [r for r in caplog.records if r.getMessage() == "unhandled error"]
    assert records and records[0].exc_info is not None


def test_request_id_on_success_and_generated_when_absent(client: TestClient) -> None:
    a = client.get("/healthz")
    b = client.get("/healthz")
    assert len(a.headers["x-request-id"]) == 32
    assert a.headers["x-request-id"] != b.headers["x-request-id"]
    c = client.get("/healthz", headers={"x-request-id": "pipeline-run-7"})
    assert c.headers["x-request-id"] == "pipeline-run-7"
    # A hostile id (header injection, absurd length) is replaced, not echoed.
    d = client.get("/healthz", headers={"x-request-id": "x" * 500})
    assert d.headers["x-request-id"] != "x" * 500


def test_json_logs_carry_the_request_id(client: TestClient, capsys: pytest.CaptureFixture[str]) -> None:
    import json

    from dmhub.core.logging import JsonFormatter, request_id_var

    token = request_id_var.set("abc123")
    try:
        record = logging.LogRecord("dmhub.test", logging.INFO, __file__, 1, "hello %s", ("world",), None)
        record.path = "/x"
        line = json.loads(JsonFormatter().format(record))
    finally:
        request_id_var.reset(token)
    assert line["msg"] == "hello world"
    assert line["request_id"] == "abc123"
    assert line["path"] == "/x"
    assert line["level"] == "INFO"


def test_an_unparsable_body_is_the_validation_problem_not_a_400(bearer_as, demo) -> None:  # type: ignore[no-untyped-def]
    """Issue #15: an undocumented 400 ("There was an error parsing the body") for a malformed body."""
    r = bearer_as("supplier_a").post(
        "/api/v1/me/tokens", content=b"\xff{not json", headers={"content-type": "application/json"}
    )
    assert r.status_code == 422, r.text
    assert r.headers["content-type"].startswith("application/problem+json")
    assert r.json()["errors"][0]["loc"][0] == "body"
