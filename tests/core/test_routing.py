"""Routing of the API against the web interface's catch-all (issue #15): an API path never falls into the
UI fallback, so a known path with a method it lacks is a 405 whose ``Allow`` lists exactly the path's
methods, an unknown API path is a 404 problem whatever the method, and non-API GETs still get the UI."""

from __future__ import annotations

import re
import uuid
from pathlib import Path

import pytest
from fastapi.testclient import TestClient

from dmhub.core.config import Settings
from dmhub.core.errors import PROBLEM_JSON
from dmhub.main import create_app, is_api_path

METHODS = ("GET", "POST", "PUT", "PATCH", "DELETE", "OPTIONS")


def _filled(template: str) -> str:
    return re.sub(r"\{[^}]+\}", lambda _m: str(uuid.uuid4()), template)


def test_every_api_path_answers_405_with_its_real_allow_header(client: TestClient) -> None:
    spec = client.get("/api/v1/openapi.json").json()
    checked = 0
    for template, operations in spec["paths"].items():
        documented = {m.upper() for m in operations if m.upper() in METHODS}
        path = _filled(template)
        for method in METHODS:
            if method in documented:
                continue
            resp = client.request(method, path)
            assert resp.status_code == 405, (method, template, resp.status_code, resp.text)
            assert resp.headers["content-type"].startswith(PROBLEM_JSON)
            allow = {m.strip() for m in resp.headers["allow"].split(",")}
            assert allow - {"HEAD"} == documented, (method, template, resp.headers["allow"])
            assert resp.json()["status"] == 405
            checked += 1
    assert checked > 200  # every path, including GET on the POST-only ones


def test_a_path_with_several_routes_allows_the_union_of_their_methods(client: TestClient) -> None:
    # /api/v1/auth/tokens/{token_id}-like paths are served by one route per method
    spec = client.get("/api/v1/openapi.json").json()
    template, operations = next((t, ops) for t, ops in spec["paths"].items() if len(ops) >= 2)
    resp = client.request("PUT" if "put" not in operations else "OPTIONS", _filled(template))
    assert resp.status_code == 405
    assert {m.strip().lower() for m in resp.headers["allow"].split(",")} >= set(operations)


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("path", ["/api", "/api/", "/api/v1/no-such-thing", "/api/v1/projects/x/y/z/w"])
def test_unknown_api_path_is_a_404_problem_for_every_method(
    client: TestClient, method: str, path: str
) -> None:
    resp = client.request(method, path)
    assert resp.status_code == 404, (method, path, resp.status_code)
    assert resp.headers["content-type"].startswith(PROBLEM_JSON)


def test_the_ui_catch_all_still_serves_index_html(tmp_path: Path, settings: Settings) -> None:
    dist = tmp_path / "dist"
    (dist / "assets").mkdir(parents=True)
    (dist / "index.html").write_text("<!doctype html><div id=root></div>")
    with TestClient(create_app(settings.model_copy(update={"frontend_dist": dist}))) as c:
        for path in ("/", "/projects/1/equipment", "/apiary", "/sign-in"):
            resp = c.get(path)
            assert resp.status_code == 200 and resp.text.startswith("<!doctype html>"), path
        assert c.head("/projects/1").status_code == 200
        post = c.post("/projects/1")  # a UI page is only read
        assert post.status_code == 405 and post.headers["allow"] == "GET, HEAD"
        for path in ("/api/v1/nothing", "/assets/missing.js", "/api"):
            resp = c.get(path)
            assert resp.status_code == 404 and resp.headers["content-type"].startswith(PROBLEM_JSON), path
        # a POST-only API path read with GET: a 405, never the UI
        get = c.get("/api/v1/auth/sign-in")
        assert get.status_code == 405 and "POST" in get.headers["allow"]


def test_is_api_path() -> None:
    assert all(is_api_path(p) for p in ("api", "api/", "api/v1/x", "healthz", "readyz", "assets/a.js"))
    assert not any(is_api_path(p) for p in ("", "apiary", "projects/api", "healthzz"))


def test_every_documented_query_fits_in_a_url_the_server_parses(
    client: TestClient, monkeypatch: pytest.MonkeyPatch
) -> None:
    """Issue #15 (fuzzing): a single-request upload with ``mapping`` at its maxLength (100 000 characters)
    was refused by the HTTP parser (httptools: URLs up to 65 535 bytes; h11: heads up to 16 KiB by
    default) as a bare 400 "Invalid HTTP request received.". Every string query parameter has a
    maxLength, and all of an operation's at their longest, percent-encoded, fit in both limits."""
    import argparse

    import httptools
    import uvicorn

    from dmhub import cli

    spec = client.get("/api/v1/openapi.json").json()
    longest = 0
    for path, operations in spec["paths"].items():
        for method, operation in operations.items():
            query = [p for p in operation.get("parameters", []) if p["in"] == "query"]
            values = []
            for parameter in query:
                schema = parameter.get("schema", {})
                alternatives = [schema, *schema.get("anyOf", [])]
                if any(s.get("type") == "string" and not {"enum", "format"} & set(s) for s in alternatives):
                    assert any("maxLength" in s for s in alternatives), (method, path, parameter["name"])
                n = max(s.get("maxLength", 24) for s in alternatives)
                values.append(f"{parameter['name']}={'%7B' * n}")
            url = _filled(path) + "?" + "&".join(values)
            longest = max(longest, len(url))
            httptools.parse_url(url.encode())  # raises HttpParserInvalidURLError beyond 65 535 bytes
    assert longest > 40_000
    assert longest + 64 * 1024 <= cli.MAX_REQUEST_HEAD_BYTES  # h11, with 64 KiB of headers
    seen: dict[str, object] = {}
    monkeypatch.setattr(uvicorn, "run", lambda *a, **kw: seen.update(kw))
    cli.cmd_serve(argparse.Namespace(host=None, port=None, migrate=False))
    assert seen["h11_max_incomplete_event_size"] == cli.MAX_REQUEST_HEAD_BYTES
