"""No outside calls and zero Content-Security-Policy violations, in Chromium against `dmhub serve` with the
demo loaded (issue #15 items 2 and 3).

(a) A supplier's whole journey — sign in → equipment → a run → a recording's figure → an analysis result
    → a model version → its review page → the standalone description document (opened from its link) —
    with every request of every page recorded: each must go to the app's own origin (requests to other
    hosts are also aborted, so a miss cannot leak), no CSP violation is reported (a
    ``securitypolicyviolation`` listener in every document, and Chromium's console), plotly's mode bar
    offers no "Share chart" and no logo link, and the standalone document runs in an opaque origin
    (sandbox) and still draws its figures.
(b) ``/api/docs`` with every non-loopback request blocked: Swagger UI renders the operations list from
    local files, with zero CSP violations.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any
from urllib.parse import urlsplit

from test_analysis_ui import run_analysis
from test_models_ui import demo_model, wait_rendered
from test_ui import demo_ids, sign_in

# Reports every CSP violation of every document (the sandboxed one too) to the test.
REPORT_VIOLATIONS = """
document.addEventListener('securitypolicyviolation', (e) => window.__dmhubCsp(
  `${e.violatedDirective} blocked ${e.blockedURI || 'inline'} in ${document.location.href} `
  + `(${e.sourceFile}:${e.lineNumber}) ${e.sample}`));
"""


class Watch:
    """Every request and CSP violation of a browser context; requests to other hosts are aborted."""

    def __init__(self, context: Any, origin: str) -> None:
        self.origin = origin
        self.requests: list[str] = []
        self.outside: list[str] = []
        self.violations: list[str] = []
        self.console: list[str] = []
        context.expose_function("__dmhubCsp", self.violations.append)
        context.add_init_script(REPORT_VIOLATIONS)
        context.route("**/*", self._route)
        context.on("console", self._console)

    def _route(self, route: Any) -> None:
        url = route.request.url
        self.requests.append(url)
        parts = urlsplit(url)
        if parts.scheme in ("data", "blob") or f"{parts.scheme}://{parts.netloc}" == self.origin:
            route.continue_()
        else:
            self.outside.append(url)
            route.abort()

    def _console(self, message: Any) -> None:
        text = message.text
        if "Content Security Policy" in text or "Content-Security-Policy" in text or "strict CSP" in text:
            self.console.append(text)

    def assert_clean(self) -> None:
        assert self.outside == [], f"requests to other hosts: {self.outside}"
        assert self.violations == [], f"CSP violations: {self.violations}"
        assert self.console == [], f"CSP console messages: {self.console}"


def assert_no_cloud_buttons(page: Any, test_id: str) -> None:
    plot = page.get_by_test_id(test_id)
    plot.hover()
    titles = plot.locator(".modebar-btn").evaluate_all("bs => bs.map(b => b.getAttribute('data-title'))")
    assert titles, "the mode bar was not drawn"
    assert not [t for t in titles if t and ("Share" in t or "Cloud" in t or "Chart Studio" in t)], titles
    assert plot.locator("a[href*='plotly']").count() == 0  # no logo link


def test_a_supplier_journey_contacts_no_other_host_and_violates_no_policy(  # type: ignore[no-untyped-def]
    live_server: str, browser, artifacts: Path, demo_accounts
) -> None:
    account = demo_accounts["supplier_a"]
    analysis_url = run_analysis(browser, live_server, account, "statistics", {"run_names": ["3000 rpm"]})
    ids = demo_ids(browser, live_server, *account)
    context = browser.new_context(viewport={"width": 1280, "height": 800})
    watch = Watch(context, live_server)
    errors: list[str] = []
    try:
        page = context.new_page()
        page.on("pageerror", lambda e: errors.append(str(e)))
        sign_in(page, live_server, *account)
        project = f"{live_server}/projects/{ids['project_id']}"

        page.goto(f"{project}/equipment/{ids['equipment_id']}")
        page.get_by_test_id("runs-table").first.wait_for()
        page.get_by_test_id("runs-table").first.get_by_role("link", name="3000 rpm", exact=True).click()
        page.get_by_test_id("recordings-table").wait_for()
        page.get_by_test_id("recordings-table").locator("a").first.click()
        wait_rendered(page, "timeseries-plot")
        assert_no_cloud_buttons(page, "timeseries-plot")

        page.goto(analysis_url)
        wait_rendered(page, "statistics-plot")
        assert_no_cloud_buttons(page, "statistics-plot")

        demo = demo_model(page, live_server)
        version = demo["versions"][max(demo["versions"])]
        version_url = f"{project}/models/{demo['model']['id']}/versions/{version['id']}"
        page.goto(version_url)
        wait_rendered(page, "version-lines-plot")
        assert_no_cloud_buttons(page, "version-lines-plot")

        page.goto(f"{version_url}/review")
        page.get_by_test_id("review-tab").wait_for()
        page.get_by_test_id("document-rendered").wait_for()
        page.screenshot(path=str(artifacts / "security-review.png"))

        with context.expect_page() as opened:
            page.get_by_test_id("document-html").click()
        doc = opened.value
        doc.on("pageerror", lambda e: errors.append(str(e)))
        doc.wait_for_load_state("load")
        doc.wait_for_function(
            "() => document.querySelectorAll('.dmhub-figure .main-svg').length > 0", timeout=30_000
        )
        sandbox = doc.evaluate(
            """() => { let cookie; try { cookie = document.cookie; } catch (e) { cookie = e.name; }
                       return { origin: window.origin, cookie }; }"""
        )
        assert sandbox == {"origin": "null", "cookie": "SecurityError"}  # an opaque origin
        titles = doc.locator(".modebar-btn").evaluate_all("bs => bs.map(b => b.getAttribute('data-title'))")
        assert not [t for t in titles if t and ("Share" in t or "Cloud" in t)], titles
        doc.screenshot(path=str(artifacts / "security-document.png"))
    finally:
        context.close()
    hosts = {urlsplit(u).netloc for u in watch.requests if urlsplit(u).scheme in ("http", "https")}
    assert hosts == {urlsplit(live_server).netloc}
    assert len(watch.requests) > 20  # the journey really loaded pages, assets and API calls
    watch.assert_clean()
    assert errors == []


def test_api_docs_render_from_local_files_without_violations(  # type: ignore[no-untyped-def]
    live_server: str, browser, artifacts: Path
) -> None:
    context = browser.new_context(viewport={"width": 1280, "height": 800})
    watch = Watch(context, live_server)
    try:
        page = context.new_page()
        errors: list[str] = []
        page.on("pageerror", lambda e: errors.append(str(e)))
        response = page.goto(live_server + "/api/docs")
        assert response is not None and response.status == 200
        page.locator(".opblock").first.wait_for(timeout=30_000)
        assert page.locator(".opblock").count() > 50  # the operations list, one block per route
        assert "Disturbance Model Hub API" in page.locator(".info .title").text_content()
        page.locator(".opblock-tag").first.wait_for()
        page.screenshot(path=str(artifacts / "security-api-docs.png"))
        assert errors == []
    finally:
        context.close()
    watch.assert_clean()
    assert any(u.endswith("/api/docs/static/swagger-ui-bundle.js") for u in watch.requests)
