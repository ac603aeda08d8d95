"""Unknown query parameters are a 422 naming them, on every API route (issue #17: ``GET /models?state=…``
once answered drafts too)."""

from __future__ import annotations

from fastapi.testclient import TestClient

from dmhub.core.errors import PROBLEM_JSON
from tests.core.test_routing import _filled


def test_every_api_operation_refuses_an_unknown_query_parameter(client: TestClient) -> None:
    spec = client.get("/api/v1/openapi.json").json()
    checked = 0
    for template, operations in spec["paths"].items():
        if not template.startswith("/api/v1/"):
            continue  # the health probes are not the API
        for method, operation in operations.items():
            declared = {p["name"] for p in operation.get("parameters", []) if p["in"] == "query"}
            assert "no_such_filter" not in declared
            resp = client.request(method.upper(), _filled(template), params={"no_such_filter": "1"})
            assert resp.status_code == 422, (method, template, resp.status_code, resp.text)
            assert resp.headers["content-type"].startswith(PROBLEM_JSON)
            body = resp.json()
            assert body["errors"] == [
                {"loc": ["query", "no_such_filter"], "msg": body["errors"][0]["msg"]}
            ], (method, template)
            for name in declared:  # the answer lists what the operation does accept
                assert name in body["detail"], (method, template, name)
            checked += 1
    assert checked > 100


def test_declared_parameters_are_still_accepted(bearer_as, demo) -> None:  # type: ignore[no-untyped-def]
    reader = bearer_as("reviewer")
    ok = reader.get(f"/api/v1/projects/{demo.project_id}/jobs", params={"limit": 5, "status": "queued"})
    assert ok.status_code == 200, ok.text
    bad = reader.get(f"/api/v1/projects/{demo.project_id}/jobs", params={"limit": 5, "sate": "queued"})
    assert bad.status_code == 422
    assert [e["loc"] for e in bad.json()["errors"]] == [["query", "sate"]]
    assert "status" in bad.json()["detail"]
