"""Security headers per route class (dmhub.core.security_headers): the web interface and its assets, API
JSON, problem+json errors (401/404/405/422/500), /api/docs and its local Swagger UI, the OpenAPI document,
the sandboxed standalone description document, downloads and /healthz. The same checks in Chromium (zero
CSP violations) are tests/e2e/test_security_ui.py."""

from __future__ import annotations

import base64
import hashlib
import re
import tempfile
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import pytest
from fastapi.testclient import TestClient

from dmhub.core import security_headers as sh
from dmhub.core.config import Settings
from tests.support import empty_all_tables, signed_in

ROOT = Path(__file__).resolve().parents[2]
PLOTLY_JS = ROOT / "frontend" / "node_modules" / "plotly.js-dist-min" / "plotly.min.js"

COMMON = {
    "x-content-type-options": "nosniff",
    "x-frame-options": "DENY",
    "referrer-policy": "no-referrer",
    "cross-origin-opener-policy": "same-origin",
    "cross-origin-resource-policy": "same-origin",
}


def csp(response: Any) -> dict[str, str]:
    """The Content-Security-Policy as directive → value."""
    policy = response.headers["content-security-policy"]
    parts = [p.strip().split(" ", 1) for p in policy.split(";") if p.strip()]
    return {p[0]: (p[1] if len(p) > 1 else "") for p in parts}


def assert_common(response: Any) -> None:
    for name, value in COMMON.items():
        assert response.headers.get(name) == value, (name, response.headers.get(name))
    assert "camera=()" in response.headers["permissions-policy"]
    assert "microphone=()" in response.headers["permissions-policy"]
    assert "strict-transport-security" not in response.headers  # only in production


def assert_app_page(response: Any) -> None:
    assert_common(response)
    policy = csp(response)
    assert policy["default-src"] == "'self'"
    assert policy["script-src"] == "'self'"  # no inline script, no eval, no other host
    assert policy["style-src"] == "'self'"
    assert "'unsafe-inline'" not in policy["style-src-elem"]
    assert policy["style-src-attr"] == "'unsafe-inline'"
    assert policy["img-src"] == "'self' data: blob:"
    assert policy["connect-src"] == "'self'"
    assert policy["object-src"] == "'none'"
    assert policy["base-uri"] == "'none'"
    assert policy["frame-ancestors"] == "'none'"
    assert policy["form-action"] == "'self'"


def assert_resource(response: Any) -> None:
    assert_common(response)
    policy = csp(response)
    assert policy["default-src"] == "'none'" and policy["frame-ancestors"] == "'none'"


@pytest.fixture(scope="module")
def world(database_url: str) -> Iterator[dict[str, Any]]:
    """The whole demo (`dmhub demo`: accounts, wheel campaign, requirement, model versions with their
    documents) behind an app that serves a small built frontend."""
    from dmhub.demo.models import load_demo_models
    from dmhub.demo.requirements import load_demo_requirements
    from dmhub.demo.service import load_demo
    from dmhub.demo.wheel_campaign import load_demo_campaign
    from dmhub.main import create_app

    tmp = Path(tempfile.mkdtemp(prefix="dmhub-headers-"))
    dist = tmp / "dist"
    (dist / "assets").mkdir(parents=True)
    (dist / "index.html").write_text(
        '<!doctype html><div id=root></div><script type=module src="/assets/app.js">'
    )
    (dist / "assets" / "app.js").write_text("console.log('app')")
    settings = Settings(
        environment="test",
        var_dir=tmp,
        database_url=database_url,
        blob_dir=tmp / "blobs",
        log_format="text",
        frontend_dist=dist,
    )
    app = create_app(settings)
    try:
        with TestClient(app, base_url="http://127.0.0.1") as anonymous:
            with app.state.db.session() as s:
                demo = load_demo(s, settings=settings)
                campaign = load_demo_campaign(
                    s,
                    settings=settings,
                    project_id=demo.project_id,
                    organisation_id=demo.organisation_ids["supplier_a"],
                    actor_id=demo.user_ids["supplier_a"],
                )
                requirement = load_demo_requirements(
                    s, project_id=demo.project_id, actor_id=demo.user_ids["reviewer"]
                )
                load_demo_models(
                    s,
                    settings=settings,
                    project_id=demo.project_id,
                    campaign=campaign,
                    supplier_id=demo.user_ids["supplier_a"],
                    reviewer_id=demo.user_ids["reviewer"],
                    requirement_set_id=requirement.requirement_set_id,
                )
            account = demo.account("supplier_a")
            client = signed_in(app, account.email, account.password)
            base = f"/api/v1/projects/{demo.project_id}"
            model = client.get(f"{base}/models").json()["items"][0]
            version = client.get(f"{base}/models/{model['id']}/versions").json()["items"][0]
            run_id = next(iter(campaign.run_ids.values()))
            recording = client.get(f"{base}/runs/{run_id}/recordings").json()["items"][0]
            yield {
                "app": app,
                "client": client,
                "anonymous": anonymous,
                "base": base,
                "version_url": f"{base}/models/{model['id']}/versions/{version['id']}",
                "recording_url": f"{base}/recordings/{recording['id']}",
            }
    finally:
        empty_all_tables(app.state.db)
        app.state.db.dispose()


# --- the web interface ---------------------------------------------------------------------------------


@pytest.mark.parametrize("path", ["/", "/projects/abc/models", "/sign-in"])
def test_the_web_interface_gets_the_strict_app_policy(world: dict[str, Any], path: str) -> None:
    r = world["anonymous"].get(path)
    assert r.status_code == 200 and r.headers["content-type"].startswith("text/html")
    assert_app_page(r)


def test_assets_get_the_no_resource_policy(world: dict[str, Any]) -> None:
    r = world["anonymous"].get("/assets/app.js")
    assert r.status_code == 200 and "javascript" in r.headers["content-type"]
    assert_resource(r)


def test_the_built_index_has_no_inline_script_or_style() -> None:
    """The real build (make test builds it before the browser tests): nothing the strict policy refuses."""
    index = ROOT / "frontend" / "dist" / "index.html"
    if not index.is_file():
        pytest.skip("frontend/dist is not built")
    page = index.read_text()
    scripts = re.findall(r"<script\b[^>]*>", page)
    assert scripts and all("src=" in tag for tag in scripts), scripts
    assert "<style" not in page and "style=" not in page
    assert not re.search(r"""(src|href)=["']?(https?:)?//""", page)  # nothing from another host


# --- the API ---------------------------------------------------------------------------------------------


def test_api_json_gets_the_no_resource_policy(world: dict[str, Any]) -> None:
    r = world["client"].get(world["base"])
    assert r.status_code == 200 and r.headers["content-type"] == "application/json"
    assert_resource(r)
    assert_resource(world["anonymous"].get("/api/v1/openapi.json"))


@pytest.mark.parametrize(
    ("who", "method", "path", "status"),
    [
        ("anonymous", "GET", "/api/v1/projects", 401),
        ("anonymous", "GET", "/api/v1/no-such-thing", 404),
        ("anonymous", "GET", "/assets/missing.js", 404),
        ("anonymous", "DELETE", "/api/v1/auth/sign-in", 405),
        ("anonymous", "POST", "/api/v1/auth/sign-in", 422),
    ],
)
def test_problem_responses_carry_the_headers(
    world: dict[str, Any], who: str, method: str, path: str, status: int
) -> None:
    r = world[who].request(method, path)
    assert r.status_code == status, r.text
    assert r.headers["content-type"] == "application/problem+json"
    assert_resource(r)


def test_an_unhandled_error_500_carries_the_headers(settings: Settings) -> None:
    from dmhub.main import create_app

    app = create_app(settings)

    @app.get("/api/v1/_probe/boom")
    def boom() -> None:
        raise RuntimeError("internal detail")

    routes = app.router.routes
    fallback = next(r for r in routes if getattr(r, "name", "") == "frontend_page")
    routes.remove(fallback)
    routes.append(fallback)
    with TestClient(app, raise_server_exceptions=False) as c:
        r = c.get("/api/v1/_probe/boom")
    assert r.status_code == 500 and r.headers["content-type"] == "application/problem+json"
    assert "internal detail" not in r.text
    assert_resource(r)
    app.state.db.dispose()


def test_healthz(world: dict[str, Any]) -> None:
    r = world["anonymous"].get("/healthz")
    assert r.status_code == 200
    assert_resource(r)


def test_hsts_only_in_production(tmp_path: Path, database_url: str) -> None:
    from dmhub.main import create_app

    prod = Settings(
        environment="production",
        var_dir=tmp_path,
        database_url=database_url,
        blob_dir=tmp_path / "blobs",
        secret_key="k" * 16 + "Q7w9e8r7t6y5u4i3o2p1",
        log_format="text",
    )
    app = create_app(prod)
    with TestClient(app) as c:
        r = c.get("/healthz")
    assert r.headers["strict-transport-security"] == "max-age=31536000; includeSubDomains"
    assert r.headers["x-frame-options"] == "DENY"
    app.state.db.dispose()


# --- /api/docs -------------------------------------------------------------------------------------------


def test_api_docs_are_local_and_have_no_inline_script(world: dict[str, Any]) -> None:
    c = world["anonymous"]
    r = c.get("/api/docs")
    assert r.status_code == 200
    assert_app_page(r)
    page = r.text
    scripts = re.findall(r"<script\b([^>]*)>(.*?)</script>", page, re.S)
    assert [body for _, body in scripts] == ["", ""]  # both load files; nothing inline
    assert "<style" not in page and "style=" not in page
    assert not re.search(r"(https?:)?//", page)  # no CDN, no other host
    urls = re.findall(r'(?:src|href)="([^"]+)"', page)
    assert urls == [
        "/api/docs/static/favicon.png",
        "/api/docs/static/swagger-ui.css",
        "/api/docs/static/swagger-ui-bundle.js",
        "/api/docs/init.js",
    ]
    for url in urls:
        asset = c.get(url)
        assert asset.status_code == 200 and len(asset.content) > 100, url
        assert_resource(asset)
    assert 'data-openapi-url="/api/v1/openapi.json"' in page
    init = c.get("/api/docs/init.js").text
    assert "validatorUrl: null" in init  # Swagger UI's default validator is an outside service
    bundle = c.get("/api/docs/static/swagger-ui-bundle.js").text
    assert "SwaggerUIBundle" in bundle and "OpenAPI3_1" in bundle  # Swagger UI 5: renders OpenAPI 3.1
    assert c.get("/api/v1/openapi.json").json()["openapi"].startswith("3.1")
    # FastAPI's own pages (Swagger UI and ReDoc from a CDN) are not served anywhere
    paths = {getattr(route, "path", "") for route in world["app"].router.routes}
    assert not paths & {"/docs", "/redoc", "/api/docs/oauth2-redirect", "/docs/oauth2-redirect"}


# --- the standalone document --------------------------------------------------------------------------------


def _inline_script_hashes(page: str) -> set[str]:
    """The CSP hash of every inline script the browser would execute (not the JSON data block)."""
    hashes = set()
    for attrs, body in re.findall(r"<script\b([^>]*)>(.*?)</script>", page, re.S):
        if "application/json" in attrs:
            continue
        assert "src=" not in attrs
        hashes.add(f"'sha256-{base64.b64encode(hashlib.sha256(body.encode()).digest()).decode()}'")
    return hashes


def test_the_standalone_document_is_sandboxed_and_runs_only_its_own_scripts(world: dict[str, Any]) -> None:
    r = world["client"].get(f"{world['version_url']}/document/render", params={"format": "html"})
    assert r.status_code == 200 and r.headers["content-type"].startswith("text/html")
    assert r.headers["content-disposition"].startswith("inline;")
    assert_common(r)
    policy = csp(r)
    assert policy["sandbox"] == "allow-scripts allow-downloads"  # an opaque origin: no allow-same-origin
    assert "allow-same-origin" not in r.headers["content-security-policy"]
    assert policy["default-src"] == "'none'"
    assert policy["connect-src" if "connect-src" in policy else "default-src"] == "'none'"
    assert policy["img-src"] == "data: blob:" and policy["frame-ancestors"] == "'none'"
    assert policy["form-action"] == "'none'" and policy["base-uri"] == "'none'"
    script_src = policy["script-src"].split()
    assert "'unsafe-inline'" not in script_src and "'unsafe-eval'" not in script_src
    hashes = _inline_script_hashes(r.text)
    assert len(hashes) == 2 and set(script_src) == hashes  # exactly plotly.js and the drawing script
    # the inlined plotly config offers no cloud
    assert '"showSendToCloud":false' in r.text and '"plotlyServerURL":""' in r.text
    assert '"sendChartToCloud"' in r.text and '"displaylogo":false' in r.text


def test_the_document_json_and_pdf_are_resources(world: dict[str, Any]) -> None:
    r = world["client"].get(f"{world['version_url']}/document/render")
    assert r.status_code == 200
    assert_resource(r)


# --- downloads ---------------------------------------------------------------------------------------------


@pytest.mark.parametrize(
    ("path", "params", "media"),
    [
        ("recording_url", "/original", None),
        ("recording_url", "/canonical", "application/x-hdf5"),
        ("version_url", "/export?format=json", "application/json"),
        ("version_url", "/export?format=csv&axis=Fx", "text/csv"),
    ],
)
def test_downloads_are_attachments_with_nosniff(
    world: dict[str, Any], path: str, params: str, media: str | None
) -> None:
    r = world["client"].get(world[path] + params)
    assert r.status_code == 200, r.text
    assert r.headers["content-disposition"].startswith("attachment;")
    if media:
        assert r.headers["content-type"].startswith(media)
    assert_resource(r)


# --- the policy's plotly allowance --------------------------------------------------------------------------


def test_the_maplibre_style_hash_is_that_of_the_bundled_plotly() -> None:
    """plotly.js adds maplibre's stylesheet as one <style> with content on load; the app policy allows
    exactly that text by its hash. A plotly.js upgrade that changes it fails here with the new hash."""
    if not PLOTLY_JS.is_file():
        pytest.skip("frontend/node_modules is not installed")
    source = PLOTLY_JS.read_text(encoding="utf-8")
    found = re.findall(
        r"createElement\(\"style\"\);\w+\.id=\"[0-9a-f]{64}\",\w+\.textContent='([^'\\]*)'", source
    )
    assert len(found) == 1, "plotly.js no longer injects exactly one constant stylesheet; re-measure"
    digest = base64.b64encode(hashlib.sha256(found[0].encode("utf-8")).digest()).decode()
    assert f"'sha256-{digest}'" == sh.PLOTLY_MAPLIBRE_STYLE_HASH
    assert sh.PLOTLY_MAPLIBRE_STYLE_HASH in sh.APP_CSP


def test_a_route_cannot_be_left_without_a_policy() -> None:
    """Every kind of body gets a policy: HTML the strict one, everything else the no-resource one."""
    assert "script-src 'self'" in sh.APP_CSP and "'unsafe-eval'" not in sh.APP_CSP
    assert "script-src" not in sh.RESOURCE_CSP and "default-src 'none'" in sh.RESOURCE_CSP
    assert "allow-same-origin" not in sh.sandboxed_document_csp(["'sha256-x'"])


def test_a_304_keeps_the_cached_page_s_policy() -> None:
    """A 304 has no content type; its headers replace the stored response's, so it carries no policy of
    its own (a resource policy on it blocked the UI's scripts on the second load of a page)."""
    from starlette.applications import Starlette
    from starlette.responses import Response
    from starlette.routing import Route
    from starlette.testclient import TestClient

    from dmhub.core.security_headers import SecurityHeadersMiddleware

    async def page(request: object) -> Response:
        return Response(status_code=304, headers={"ETag": '"x"'})

    app = Starlette(routes=[Route("/", page)])
    app.add_middleware(SecurityHeadersMiddleware)
    r = TestClient(app).get("/")
    assert r.status_code == 304
    assert "content-security-policy" not in r.headers
    assert r.headers["x-content-type-options"] == "nosniff"
