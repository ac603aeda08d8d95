"""Disturbance models and their review in the browser, against `dmhub serve` with the demo loaded (Chromium).

(a) A supplier signs in, uploads a CSV, fixes a mapping error, runs a spectrum, sees the plot, builds a line
    model from the line table and submits it: the first submit is refused because the description document
    is still the template — the refusal's list is shown at the document's section fields — then the four
    sections are written, saved, and the submit goes through ("submitted").
(b) A reviewer signs in, opens the inbox, the demo model's version 2 (in review): its compliance summary
    FAILs on Mx and My (the demo's check against TYPE-M), the compliance view says FAIL on Mx; the reviewer
    picks Mx as the comment's subject and requests changes with a reason (refused without one); the version
    shows "changes requested" and its history the decision.
Also: the version page's plots, parameter tables and time series (the server's figure), the diff of the
demo's v1 → v2 (only the Mx and My 1N lines changed), the model page, and the views in Japanese.
Screenshots (1280×800) go to tests/e2e/artifacts/models-*.png.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

from test_ui import drop_file, sign_in, unitless_csv  # the upload steps of tests/e2e/test_ui.py

DEMO_PROJECT = "DEMO-SAT"
DEMO_WHEEL = "RW-M demo wheel"
DEMO_MODEL = "RW-A disturbance lines"
SECTIONS = ("overview", "requirements", "representation", "usage")


def wait_rendered(page: Any, test_id: str, at_least: int = 1) -> None:
    page.wait_for_function(
        f"() => Number(document.querySelector('[data-testid={test_id}]')?.dataset.rendered ?? 0) >= {at_least}",
        timeout=30_000,
    )


def plot_traces(page: Any, test_id: str) -> list[dict[str, Any]]:
    return page.evaluate(
        f"""(() => {{
            const gd = document.querySelector('[data-testid={test_id}]');
            return JSON.parse(JSON.stringify(gd.data.map(t => ({{ name: t.name, type: t.type, meta: t.meta,
                n: (t.x || []).length }}))));
        }})()"""
    )


def demo_model(page: Any, url: str) -> dict[str, Any]:
    """Ids of the demo model and its versions, through the signed-in page's API session."""
    r = page.context.request
    project = next(p for p in r.get(url + "/api/v1/projects").json()["items"] if p["name"] == DEMO_PROJECT)
    base = f"{url}/api/v1/projects/{project['id']}"
    model = next(m for m in r.get(base + "/models").json()["items"] if m["name"] == DEMO_MODEL)
    versions = {v["number"]: v for v in r.get(f"{base}/models/{model['id']}/versions").json()["items"]}
    return {"project_id": project["id"], "model": model, "versions": versions}


def test_supplier_builds_a_line_model_and_submits_it(  # type: ignore[no-untyped-def]
    live_server: str, page, artifacts: Path, demo_accounts
) -> None:
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    sign_in(page, live_server, *demo_accounts["supplier_a"])
    page.get_by_role("link", name=DEMO_PROJECT).click()
    page.get_by_role("link", name=DEMO_WHEEL).click()
    page.get_by_role("heading", name=DEMO_WHEEL).wait_for()
    # The equipment page lists its models (the demo's) and offers "Build a model".
    models = page.get_by_test_id("equipment-models")
    models.get_by_role("link", name=DEMO_MODEL).wait_for()
    assert "in review" in models.text_content()

    # A run at 3000 rpm (1N = 50 Hz), and a CSV without units dropped on it.
    page.get_by_role("button", name="New run").first.click()
    form = page.get_by_test_id("run-form")
    form.get_by_label("Run", exact=True).fill("e2e model 3000 rpm")
    form.get_by_label("Speed [rpm]").fill("3000")
    form.get_by_label("Direction").select_option("cw")
    form.get_by_label("Sample rate [Hz]").fill("1000")
    form.get_by_role("button", name="Create run").click()
    page.get_by_role("heading", name="e2e model 3000 rpm").wait_for()
    # 6.2 s, not test_ui.py's 6 s: the same bytes on the same wheel would be refused there as a duplicate
    drop_file(page, "model-3000rpm.csv", unitless_csv(n=6200))
    page.get_by_test_id("mapping-step").wait_for()
    # The mapping error: a torque unit on a force, refused at that channel; then fixed.
    page.get_by_label("Name of ch1").fill("Fx")
    page.get_by_label("Quantity of ch1").select_option("force")
    page.get_by_label("Unit of ch1").fill("N m")
    page.get_by_label("Axis of ch1").select_option("x")
    page.get_by_label("Name of ch2").fill("Fz")
    page.get_by_label("Unit of ch2").fill("mN")
    page.get_by_label("Axis of ch2").select_option("z")
    page.get_by_role("button", name="Store the recording with this mapping").click()
    page.get_by_test_id("mapping-error-ch1").wait_for()
    page.get_by_label("Unit of ch1").fill("N")
    page.get_by_role("button", name="Store the recording with this mapping").click()
    page.get_by_test_id("upload-done").wait_for()
    page.get_by_test_id("recordings-table").wait_for()

    # A spectrum of the new recording: the server's PSD figure is drawn.
    page.get_by_test_id("analyse").click()
    page.get_by_test_id("analysis-form").wait_for()
    page.get_by_test_id("start-analysis").click()
    page.wait_for_url(re.compile(r"/analyses/[^/?]+$"), timeout=60_000)
    wait_rendered(page, "spectrum-plot")
    psd = [t for t in plot_traces(page, "spectrum-plot") if (t.get("meta") or {}).get("role") == "spectrum"]
    assert [t["name"] for t in psd] == ["Fx", "Fz"]
    page.screenshot(path=str(artifacts / "models-a-spectrum.png"))

    # The line table beside it, then "Build a model" from it.
    page.get_by_test_id("find-lines").click()
    page.get_by_test_id("lines-table").wait_for(timeout=60_000)
    assert page.locator("[data-testid=lines-table] tr[data-label='1N']").count() >= 1
    page.get_by_test_id("build-line-model").click()
    build = page.get_by_test_id("build-form")
    build.wait_for()
    assert build.get_by_label("Line tables").is_checked()
    picks = page.get_by_test_id("build-analyses")
    picks.locator("input:checked").wait_for()
    assert "e2e model 3000 rpm" in picks.text_content()
    assert build.get_by_label("Add the version to").input_value() == ""  # a new model
    build.get_by_label("Model", exact=True).fill("e2e line model")
    page.get_by_test_id("build-channels").wait_for()
    assert build.get_by_label("Axis name of Fz").input_value() == "Fz"
    page.screenshot(path=str(artifacts / "models-a-build.png"), full_page=True)
    with page.expect_response(
        lambda r: r.url.endswith("/build-version") and r.request.method == "POST"
    ) as built:
        page.get_by_test_id("build-submit").click()
    assert built.value.status == 201
    page.wait_for_url(re.compile(r"/models/[^/]+/versions/[^/?]+$"))

    # The new version: a draft, its stems drawn (1N at 50 Hz on Fx), its line tables with units.
    assert page.get_by_test_id("version-state").text_content() == "draft"
    wait_rendered(page, "version-lines-plot")
    stems = plot_traces(page, "version-lines-plot")
    assert {"Fx", "Fz"} <= {t["name"] for t in stems}
    fx = page.get_by_test_id("table-Fx")
    assert "Frequency [Hz]" in fx.locator("thead").text_content()
    assert "Amplitude [N rms]" in fx.locator("thead").text_content()
    one_n = fx.locator("tbody tr", has_text="1N").first
    assert abs(float(one_n.locator("td").nth(1).text_content().replace(",", "")) - 50.0) < 0.5
    exports = page.get_by_test_id("exports")
    assert exports.get_by_role("link", name="HDF5").get_attribute("href").endswith("format=h5")
    page.screenshot(path=str(artifacts / "models-a-version.png"))
    page.screenshot(path=str(artifacts / "models-a-version-full.png"), full_page=True)

    # Submit with the template document: refused, and what is missing is shown at the section fields.
    page.get_by_test_id("tab-review").click()
    page.get_by_test_id("document-rendered").wait_for()
    assert page.get_by_test_id("document-status").get_attribute("data-complete") == "false"
    page.get_by_test_id("workflow-actions").get_by_role("button", name="Submit").click()
    dialog = page.get_by_test_id("reason-dialog")
    dialog.wait_for()
    with page.expect_response(lambda r: r.url.endswith("/transitions")) as refused:
        dialog.get_by_test_id("confirm-action").click()
    assert refused.value.status == 409
    notice = page.get_by_test_id("submit-refused")
    notice.wait_for()
    # Never saved: the server's refusal names the document as a whole; the editor opens with what the
    # document still lacks (GET …/document's ``missing``) at each section.
    assert "description document" in notice.text_content()
    editor = page.get_by_test_id("document-editor")
    editor.wait_for()
    for s in SECTIONS:
        box = page.get_by_test_id(f"section-{s}")
        assert box.locator("textarea").get_attribute("aria-invalid") == "true", s
        assert "template's guidance" in box.locator(".field-error").text_content()
    # the template's <!-- guidance --> is not in the text (it is the hint above it); the live list of what
    # is missing speaks plain words (issue #19)
    assert "<!--" not in page.get_by_test_id("section-overview").locator("textarea").input_value()
    live = page.get_by_test_id("live-missing").text_content() or ""
    assert "Overview: not written yet" in live and "sections." not in live
    page.screenshot(path=str(artifacts / "models-a-refused.png"), full_page=True)

    # Write the four sections, save: complete; submit: submitted.
    texts = {
        "overview": "The RW-M demo wheel (EM-001), measured on the Kistler table at 3000 rpm.",
        "requirements": "Disturbance vibration at the mounting interface (Fx, Fz).",
        "representation": "A line spectrum per axis: band-power rms of each line.\n\n{{parameters}}",
        "usage": "Valid at 3000 rpm only. {{conditions}}\n\n{{fields}}",
    }
    for s, text in texts.items():
        area = page.get_by_test_id(f"section-{s}").locator("textarea")
        area.fill(area.input_value() + "\n\n" + text)
    with page.expect_response(lambda r: r.url.endswith("/document") and r.request.method == "PUT") as saved:
        page.get_by_test_id("save-document").click()
    assert saved.value.status == 200 and saved.value.json()["complete"] is True
    page.wait_for_function(
        "() => document.querySelector('[data-testid=document-status]')?.dataset.complete === 'true'"
        " && document.querySelector('[data-testid=document-rendered]')?.textContent.includes('Valid at 3000 rpm only.')"
    )
    assert page.get_by_test_id("submit-refused").count() == 0
    # An attachment (multipart upload), listed with its sniffed type.
    attachments = page.get_by_test_id("attachments")
    attachments.get_by_label("File", exact=True).set_input_files(
        files=[
            {
                "name": "calibration.txt",
                "mimeType": "text/plain",
                "buffer": b"Kistler 9253B calibration, 2026-11-01\n",
            }
        ]
    )
    attachments.get_by_label("Kind").select_option("certificate")
    attachments.get_by_label("Description").fill("dynamometer calibration")
    with page.expect_response(
        lambda r: r.url.endswith("/attachments") and r.request.method == "POST"
    ) as uploaded:
        page.get_by_test_id("upload-attachment").click()
    assert uploaded.value.status == 201
    listed = page.get_by_test_id("attachments-table")
    listed.get_by_role("link", name="calibration.txt").wait_for()
    assert "calibration certificate" in listed.text_content() and "text/plain" in listed.text_content()
    page.get_by_test_id("workflow-actions").get_by_role("button", name="Submit").click()
    with page.expect_response(lambda r: r.url.endswith("/transitions")) as submitted:
        page.get_by_test_id("reason-dialog").get_by_test_id("confirm-action").click()
    assert submitted.value.status == 200
    page.wait_for_function(
        "() => document.querySelector('[data-testid=version-state]').dataset.state === 'submitted'"
    )
    assert page.get_by_test_id("version-state").text_content() == "submitted"
    page.get_by_test_id("transitions-list").locator("li[data-action=submit]").wait_for()
    assert page.get_by_test_id("edit-document").count() == 0  # frozen while it is reviewed
    page.screenshot(path=str(artifacts / "models-a-submitted.png"))

    # The supplier's inbox lists it as waiting.
    page.get_by_test_id("inbox-link").click()
    page.get_by_test_id("inbox-submitted").get_by_role("link", name="e2e line model").wait_for()
    page.screenshot(path=str(artifacts / "models-a-inbox.png"))
    assert errors == []


def test_reviewer_sees_the_fail_and_requests_changes(  # type: ignore[no-untyped-def]
    live_server: str, page, artifacts: Path, demo_accounts
) -> None:
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    sign_in(page, live_server, *demo_accounts["reviewer"])
    demo = demo_model(page, live_server)
    assert demo["versions"][2]["state"] == "in_review"
    page.get_by_role("link", name=DEMO_PROJECT).click()
    page.get_by_test_id("inbox-link").click()
    awaiting = page.get_by_test_id("inbox-awaiting_review")
    awaiting.get_by_role("link", name=DEMO_MODEL).wait_for()
    page.screenshot(path=str(artifacts / "models-b-inbox.png"))
    awaiting.get_by_role("link", name=DEMO_MODEL).click()

    # The review page of v2: the compliance summary FAILs on Mx and My.
    page.wait_for_url(re.compile(r"/versions/[^/]+/review$"))
    assert page.get_by_test_id("version-state").text_content() == "in review"
    compliance = page.get_by_test_id("version-compliance")
    compliance.get_by_test_id("compliance-axes").wait_for()
    assert compliance.get_by_test_id("compliance-verdict").get_attribute("data-verdict") == "fail"
    failing = compliance.locator("tbody tr[data-verdict=fail]").evaluate_all(
        "rs => rs.map(r => r.dataset.axis)"
    )
    assert sorted(failing) == ["Mx", "My"]
    # The description document, its figures drawn into the placeholders.
    page.get_by_test_id("document-rendered").wait_for()
    rendered = page.get_by_test_id("document-rendered").text_content()
    assert "Device overview" in rendered and "How to use the model" in rendered
    figure = page.locator(
        "[data-testid=document-rendered] .dmhub-figure [data-testid^=document-figure-]"
    ).first
    figure.wait_for()
    page.wait_for_function(
        "() => Number(document.querySelector('.dmhub-figure [data-testid^=document-figure-]')?.dataset.rendered ?? 0) >= 1",
        timeout=30_000,
    )
    assert "format=pdf" in (page.get_by_test_id("document-pdf").get_attribute("href") or "")
    page.screenshot(path=str(artifacts / "models-b-review.png"))

    # The compliance view (the compliance pages): FAIL on Mx.
    compliance.get_by_test_id("compliance-link").click()
    page.get_by_test_id("compliance-result").wait_for()
    badge = page.locator("[data-testid=axis-badge][data-axis=Mx]")
    badge.wait_for()
    assert badge.get_attribute("data-verdict") == "fail"
    page.screenshot(path=str(artifacts / "models-b-compliance.png"))
    page.go_back()
    page.get_by_test_id("review-tab").wait_for()

    # A comment anchored to Mx (the chip is checked as typed).
    new = page.get_by_test_id("new-comment")
    new.get_by_label("Comment").fill(
        "Mx exceeds the TYPE-M envelope at the 1N line (50 Hz, −4.5 dB): balance the rotor."
    )
    # the anchor is picked, not typed (issue #19): an axis from the list
    new.get_by_label("About").select_option("Mx")
    with page.expect_response(lambda r: r.url.endswith("/comments") and r.request.method == "POST") as posted:
        page.get_by_test_id("post-comment").click()
    assert posted.value.status == 201 and posted.value.json()["anchor"] == {
        "kind": "axis",
        "figure": None,
        "axis": "Mx",
        "f_min_hz": None,
        "f_max_hz": None,
        "freq_hz": None,
        "section": None,
    }
    thread = page.get_by_test_id("thread").filter(has_text="balance the rotor")
    thread.wait_for()
    assert thread.get_attribute("data-anchor") == "axis:Mx"
    assert thread.locator(".chip").first.text_content() == "Mx"
    page.screenshot(path=str(artifacts / "models-b-comment.png"))

    # Request changes: a reason is required; with one, the version is sent back.
    page.get_by_test_id("workflow-actions").get_by_role("button", name="Request changes").click()
    dialog = page.get_by_test_id("reason-dialog")
    dialog.wait_for()
    dialog.get_by_test_id("confirm-action").click()
    dialog.get_by_text("A reason is required.").wait_for()
    page.screenshot(path=str(artifacts / "models-b-reason.png"))
    dialog.get_by_label("Reason (required)").fill(
        "Mx and My fail TYPE-M at 50 Hz (1N, dynamic imbalance 24 g cm²): rebalance and deliver a new version."
    )
    with page.expect_response(lambda r: r.url.endswith("/transitions")) as sent_back:
        dialog.get_by_test_id("confirm-action").click()
    assert sent_back.value.status == 200 and sent_back.value.json()["state"] == "changes_requested"
    page.wait_for_function(
        "() => document.querySelector('[data-testid=version-state]').dataset.state === 'changes_requested'"
    )
    assert page.get_by_test_id("version-state").text_content() == "changes requested"
    # the rendered document's title block follows the state (it is rendered again, not kept from before)
    page.get_by_test_id("document-rendered").get_by_text("changes requested").first.wait_for()
    history = page.get_by_test_id("transitions-list")
    decision = history.locator("li[data-action=request_changes]")
    decision.wait_for()
    assert "rebalance and deliver a new version" in decision.text_content()
    assert "Rei Reviewer" in decision.text_content()
    assert page.get_by_test_id("workflow-actions").count() == 0  # nothing left for the reviewer to do
    assert page.get_by_test_id("new-comment").count() == 0  # the review is over
    page.get_by_test_id("document-rendered").wait_for()
    page.evaluate("window.scrollTo(0, 0)")
    page.screenshot(path=str(artifacts / "models-b-changes-requested.png"))
    page.screenshot(path=str(artifacts / "models-b-changes-requested-full.png"), full_page=True)
    assert errors == []


def test_demo_model_pages_and_diff(  # type: ignore[no-untyped-def]
    live_server: str, page, artifacts: Path, demo_accounts
) -> None:
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    sign_in(page, live_server, *demo_accounts["viewer"])
    demo = demo_model(page, live_server)
    base = f"{live_server}/projects/{demo['project_id']}"
    model_id = demo["model"]["id"]

    page.goto(f"{base}/models")
    page.get_by_test_id("models-table").get_by_role("link", name=DEMO_MODEL).click()
    page.get_by_test_id("versions-table").wait_for()
    rows = page.get_by_test_id("versions-table").locator("tbody tr")
    assert rows.count() >= 2
    v1 = page.get_by_test_id("versions-table").locator("tr[data-version='1']")
    assert "approved" in v1.text_content() and demo["versions"][1]["content_sha256"][:12] in v1.text_content()
    page.get_by_test_id("model-history").get_by_text("model created").wait_for()
    page.screenshot(path=str(artifacts / "models-model.png"), full_page=True)

    # v1 → v2: only the Mx and My 1N lines changed; the overlay and the document diff.
    page.get_by_role("button", name="Compare").click()
    page.wait_for_url(re.compile(r"/diff\?"))
    page.get_by_test_id("diff-page").get_by_role("heading", name=f"{DEMO_MODEL}: v1 → v2").wait_for()
    changed = page.locator("[data-testid^=line-diff-] tbody tr")
    changed.first.wait_for()
    assert page.locator("[data-testid^=diff-axis-]").evaluate_all("cs => cs.map(c => c.dataset.testid)") == [
        "diff-axis-Mx",
        "diff-axis-My",
    ]
    for axis in ("Mx", "My"):
        row = page.get_by_test_id(f"line-diff-{axis}").locator("tbody tr")
        assert row.count() == 1 and row.get_attribute("data-status") == "changed"
        assert "1N" in row.text_content()
    assert "Fx" in page.get_by_test_id("diff-unchanged-axes").text_content()
    wait_rendered(page, "diff-plot")
    names = {t["name"] for t in plot_traces(page, "diff-plot")}
    assert any(n.startswith("v1") for n in names) and any(n.startswith("v2") for n in names)
    doc = page.get_by_test_id("diff-document")
    assert doc.locator("tr.ud-add").count() > 0 and doc.locator("tr.ud-del").count() > 0
    page.screenshot(path=str(artifacts / "models-diff.png"))
    page.screenshot(path=str(artifacts / "models-diff-full.png"), full_page=True)

    # The approved v1: its plots and parameters; a viewer has no actions.
    page.goto(f"{base}/models/{model_id}/versions/{demo['versions'][1]['id']}")
    wait_rendered(page, "version-lines-plot")
    assert page.get_by_test_id("version-state").text_content() == "approved"
    assert page.get_by_test_id("workflow-actions").count() == 0
    assert (
        "Amplitude [N m 0-p worst window]" in page.get_by_test_id("table-Mx").locator("thead").text_content()
    )
    page.screenshot(path=str(artifacts / "models-version-v1.png"))

    # v1 as a time series: the server's figure (…/time-series/figure), one row per unit with min/max
    # envelopes decimated on the server; without a seed the phase-less lines are refused, naming the seed.
    card = page.get_by_test_id("time-series")
    card.locator("summary").click()
    card.get_by_label("Duration").fill("5")
    card.get_by_role("button", name="Evaluate").click()
    card.get_by_text("give phase_seed").first.wait_for()
    card.get_by_label("Random phase seed").fill("3")
    with page.expect_response(lambda r: "/time-series/figure?" in r.url) as answered:
        card.get_by_role("button", name="Evaluate").click()
    assert answered.value.status == 200 and "phase_seed=3" in answered.value.url
    wait_rendered(page, "version-timeseries-plot")
    drawn = page.evaluate(
        """(() => { const gd = document.querySelector('[data-testid=version-timeseries-plot]');
            return { meta: gd.layout.meta, title: gd.layout.title.text, y: gd.layout.yaxis.title.text,
                     y2: gd.layout.yaxis2.title.text, x2: gd.layout.xaxis2.title.text }; })()"""
    )
    assert drawn["meta"]["kind"] == "timeseries" and drawn["meta"]["decimated"] is True
    assert drawn["title"] == f"{DEMO_MODEL} v1 — time series at 2000 Hz, random phases, seed 3"
    assert (drawn["y"], drawn["y2"], drawn["x2"]) == ("Fx, Fy, Fz [N]", "Mx, My, Mz [N m]", "Time [s]")
    traces = plot_traces(page, "version-timeseries-plot")
    assert [t["name"] for t in traces] == ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]
    assert all(
        t["meta"]["envelope"] == "min/max" and 0 < t["n"] <= drawn["meta"]["max_points"] for t in traces
    )
    assert "Fx: 10000" in card.get_by_test_id("time-series-summary").text_content()
    card.scroll_into_view_if_needed()
    page.screenshot(path=str(artifacts / "models-version-v1-time-series.png"))

    # In Japanese.
    page.get_by_test_id("language").select_option("ja")
    page.get_by_role("heading", name="線スペクトル", exact=True).wait_for()
    assert page.get_by_test_id("version-state").text_content() == "承認済み"
    assert "使用条件" in page.get_by_test_id("conditions").text_content()
    page.get_by_test_id("tab-review").click()
    page.get_by_role("heading", name="擾乱モデル説明書", exact=True).wait_for()
    page.get_by_test_id("document-rendered").wait_for()
    page.get_by_test_id("transitions-list").wait_for()
    page.screenshot(path=str(artifacts / "models-review-ja.png"))
    page.get_by_test_id("language").select_option("en")
    assert page.evaluate("document.documentElement.scrollWidth <= window.innerWidth")
    assert errors == []
