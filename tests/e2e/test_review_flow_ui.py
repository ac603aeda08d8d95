"""The review flow of issue #19 item 4 in the browser (Chromium), against `dmhub serve` with the demo.

A supplier's version (the demo wheel's lines, a written document, one attachment) is submitted and taken
into review (set up through the API). In the browser:

1. the reviewer turns on "Comment on a point" on the line plot and clicks a stem: the review tab opens
   with the new comment anchored to that axis and frequency (a chip, nothing typed); the comment is
   posted; its chip leads back to the figure with the frequency marked; a section's "Comment on this
   section" anchors to the section;
2. the supplier replies under the thread;
3. the reviewer requests changes;
4. the supplier starts a new draft from this version: the draft has the document and the attachment,
   and the live missing list in the editor speaks plain words; it is submitted;
5. (API) the reviewer starts the review and runs the compliance check of the new draft (FAIL, as the
   demo's data fails TYPE-M on Mx and My);
6. the reviewer approves: the dialog warns with the verdict, refuses to go on without the confirmation,
   and approves once it is given.

Screenshots at 1280×800 and 1920×1080, in English and in Japanese: tests/e2e/artifacts/review-flow-*.png.
"""

from __future__ import annotations

import re
import time
from pathlib import Path
from typing import Any

from test_models_ui import DEMO_MODEL, DEMO_PROJECT, DEMO_WHEEL, wait_rendered
from test_ui import api_session, sign_in

SECTIONS = {
    "overview": "The demo wheel RW-M: a **6 N m s** wheel on ball bearings, 0–4000 rpm.",
    "requirements": "Answers the disturbance-vibration item of TYPE-M.",
    "representation": "Line spectrum per axis: frequency and rms amplitude of each line.",
    "usage": "Valid at 3000 rpm in constant-speed mode.",
}
SIZES = {"1280": {"width": 1280, "height": 800}, "1920": {"width": 1920, "height": 1080}}


def _shots(page: Any, artifacts: Path, name: str) -> None:
    """The page at both sizes, in English and Japanese (the language switch), back to en at 1280."""
    for lang in ("en", "ja"):
        page.get_by_test_id("language").select_option(lang)
        page.wait_for_function(f"() => document.documentElement.lang === '{lang}'")
        for size, viewport in SIZES.items():
            page.set_viewport_size(viewport)
            page.wait_for_timeout(300)
            page.screenshot(path=str(artifacts / f"review-flow-{name}-{lang}-{size}.png"))
    page.get_by_test_id("language").select_option("en")
    page.set_viewport_size(SIZES["1280"])


def _setup(browser: Any, url: str, accounts: dict[str, tuple[str, str]]) -> dict[str, Any]:
    ctx, csrf = api_session(browser, url, *accounts["supplier_a"])
    r = ctx.request
    project = next(p for p in r.get(url + "/api/v1/projects").json()["items"] if p["name"] == DEMO_PROJECT)
    base = f"{url}/api/v1/projects/{project['id']}"
    demo = next(m for m in r.get(base + "/models").json()["items"] if m["name"] == DEMO_MODEL)
    # the demo's v2: its Mx and My 1N lines exceed TYPE-M (the demo's compliance check FAILs)
    demo_v = max(r.get(f"{base}/models/{demo['id']}/versions").json()["items"], key=lambda v: v["number"])
    demo_v = r.get(f"{base}/models/{demo['id']}/versions/{demo_v['id']}").json()
    wheel = next(e for e in r.get(base + "/equipment").json()["items"] if e["name"] == DEMO_WHEEL)
    model = r.post(
        f"{base}/equipment/{wheel['id']}/models",
        data={"item": demo["item"], "name": f"e2e review flow {time.time_ns()}"},
        headers=csrf,
    )
    assert model.status == 201, model.text()
    model_id = model.json()["id"]
    version = r.post(
        f"{base}/models/{model_id}/versions",
        data={"representations": demo_v["representations"], "conditions": demo_v["conditions"]},
        headers=csrf,
    )
    assert version.status == 201, version.text()
    vid = version.json()["id"]
    vurl = f"{base}/models/{model_id}/versions/{vid}"
    doc = r.get(vurl + "/document").json()
    fields = [
        {**f, "definition": f["definition"] or f"the {f['name']}", "unit": f["unit"] or "1"}
        for f in doc["fields"]
    ]
    put = r.put(
        vurl + "/document", data={"title": doc["title"], "sections": SECTIONS, "fields": fields}, headers=csrf
    )
    assert put.status == 200, put.text()
    att = r.post(
        vurl + "/attachments",
        multipart={
            "file": {
                "name": "calibration.txt",
                "mimeType": "text/plain",
                "buffer": b"Calibration of 2026-12-01\n",
            },
            "kind": "other",
            "description": "calibration certificate",
        },
        headers=csrf,
    )
    assert att.status == 201, att.text()
    assert r.post(vurl + "/transitions", data={"action": "submit"}, headers=csrf).status == 200
    ctx.close()
    rctx, rcsrf = api_session(browser, url, *accounts["reviewer"])
    assert (
        rctx.request.post(vurl + "/transitions", data={"action": "start_review"}, headers=rcsrf).status == 200
    )
    sets = rctx.request.get(base + "/requirement-sets").json()["items"]
    rctx.close()
    return {
        "base": base,
        "project_id": project["id"],
        "model_id": model_id,
        "version_id": vid,
        "requirement_set_id": next(x["id"] for x in sets if x["name"].startswith("TYPE-M")),
        "page": f"{url}/projects/{project['id']}/models/{model_id}/versions/{vid}",
    }


def _new_page(browser: Any) -> Any:
    return browser.new_context(viewport=SIZES["1280"]).new_page()


def test_review_flow(live_server: str, browser: Any, page: Any, artifacts: Path, demo_accounts: Any) -> None:  # type: ignore[no-untyped-def]
    ids = _setup(browser, live_server, demo_accounts)
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))

    # 1. the reviewer clicks a point of the line plot
    sign_in(page, live_server, *demo_accounts["reviewer"])
    page.goto(ids["page"])
    wait_rendered(page, "version-lines-plot")
    page.get_by_test_id("comment-mode-lines").click()
    assert page.get_by_test_id("comment-mode-lines").get_attribute("aria-pressed") == "true"
    point = page.locator("[data-testid=version-lines-plot] .scatterlayer .trace .points path").first
    point.click(force=True)
    page.wait_for_url(re.compile(r"/review$"))
    chip = page.get_by_test_id("new-comment").get_by_test_id("anchor-preview").locator(".chip")
    chip.wait_for()
    chip_text = chip.text_content() or ""
    assert re.fullmatch(r"[FM][xyz] · [\d.]+ Hz · line plot", chip_text), chip_text
    new = page.get_by_test_id("new-comment")
    new.get_by_label("Comment").fill(
        "This line is 4 dB above the previous unit's: which bearing set was used?"
    )
    _shots(page, artifacts, "1-anchored")
    with page.expect_response(lambda r: r.url.endswith("/comments") and r.request.method == "POST") as posted:
        new.get_by_test_id("post-comment").click()
    assert posted.value.status == 201
    anchor = posted.value.json()["anchor"]
    assert anchor["kind"] == "figure" and anchor["figure"] == "lines" and anchor["freq_hz"] > 0
    thread = page.get_by_test_id("thread").filter(has_text="bearing set")
    thread.wait_for()
    # the chip leads back to the figure with the frequency marked
    thread.get_by_test_id("follow-chip").click()
    page.wait_for_url(re.compile(r"figure=lines"))
    mark = page.get_by_test_id("anchor-mark-lines")
    mark.wait_for()
    wait_rendered(page, "version-lines-plot")
    shapes = page.evaluate(
        "() => (document.querySelector('[data-testid=version-lines-plot]').layout.shapes || []).filter(s => s.name === 'anchor').map(s => s.x0)"
    )
    assert shapes == [anchor["freq_hz"]]
    _shots(page, artifacts, "2-chip-to-figure")
    # a section anchors by its button
    page.get_by_test_id("tab-review").click()
    page.get_by_test_id("comment-section-usage").click()
    assert (
        page.get_by_test_id("new-comment").get_by_test_id("anchor-preview").locator(".chip").text_content()
        == "section ④"
    )
    page.get_by_test_id("clear-anchor").click()

    # 2. the supplier replies
    supplier = _new_page(browser)
    sign_in(supplier, live_server, *demo_accounts["supplier_a"])
    supplier.goto(ids["page"] + "/review")
    s_thread = supplier.get_by_test_id("thread").filter(has_text="bearing set")
    s_thread.get_by_role("button", name="Reply").click()
    s_thread.get_by_label("Reply").fill("Bearing set B (preload 40 N); the line moved with the new cage.")
    s_thread.get_by_role("button", name="Post the reply").click()
    s_thread.locator(".replies").get_by_text("Bearing set B").wait_for()
    _shots(supplier, artifacts, "3-reply")

    # 3. the reviewer requests changes
    page.reload()
    page.get_by_test_id("thread").filter(has_text="bearing set").locator(".replies").get_by_text(
        "Bearing set B"
    ).wait_for()
    page.get_by_test_id("workflow-actions").locator("[data-action=request_changes]").click()
    page.get_by_test_id("reason-dialog").get_by_role("textbox").fill(
        "Explain the bearing change in section ③."
    )
    page.get_by_test_id("reason-dialog").get_by_test_id("confirm-action").click()
    page.wait_for_function(
        "() => document.querySelector('[data-testid=version-page]')?.dataset.state === 'changes_requested'"
    )

    # 4. the supplier starts a new draft from this version
    supplier.reload()
    supplier.get_by_test_id("new-draft").click()
    supplier.wait_for_function(
        "() => document.querySelector('[data-testid=version-page]')?.dataset.state === 'draft'"
    )
    assert ids["version_id"] not in supplier.url
    new_version_id = re.search(r"/versions/([^/]+)/review", supplier.url).group(1)  # type: ignore[union-attr]
    supplier.get_by_test_id("document-rendered").wait_for()
    assert "6 N m s" in (supplier.get_by_test_id("document-rendered").text_content() or "")
    supplier.get_by_text("calibration.txt").first.wait_for()
    supplier.get_by_test_id("edit-document").click()
    live = supplier.get_by_test_id("live-missing")
    live.wait_for()
    usage = supplier.get_by_test_id("section-usage").locator("textarea")
    usage.fill("")
    live.locator("[data-missing='section:usage']").wait_for()
    assert "How to use: not written yet" in (live.text_content() or "")
    assert "sections." not in (live.text_content() or "")
    usage.fill("Valid at 3000 rpm. Bearing set B since v2: see **§3**.")
    assert supplier.get_by_test_id("preview-usage").locator("strong").text_content() == "§3"
    supplier.wait_for_function("() => !document.querySelector(\"[data-missing='section:usage']\")")
    _shots(supplier, artifacts, "4-new-draft-editor")
    supplier.get_by_test_id("save-document").click()
    supplier.wait_for_function(
        "() => document.querySelector('[data-testid=live-missing]')?.dataset.count === '0' || !document.querySelector('[data-testid=live-missing]')"
    )
    supplier.get_by_test_id("workflow-actions").locator("[data-action=submit]").click()
    supplier.get_by_test_id("reason-dialog").get_by_test_id("confirm-action").click()
    supplier.wait_for_function(
        "() => document.querySelector('[data-testid=version-page]')?.dataset.state === 'submitted'"
    )

    # 5. review started and compliance run (API, the reviewer)
    rctx, rcsrf = api_session(browser, live_server, *demo_accounts["reviewer"])
    vurl = f"{ids['base']}/models/{ids['model_id']}/versions/{new_version_id}"
    assert (
        rctx.request.post(vurl + "/transitions", data={"action": "start_review"}, headers=rcsrf).status == 200
    )
    job = rctx.request.post(
        ids["base"] + "/jobs",
        data={
            "kind": "compliance",
            "params": {"requirement_set_id": ids["requirement_set_id"], "model_version_id": new_version_id},
        },
        headers=rcsrf,
    )
    assert job.status == 202, job.text()
    for _ in range(300):
        j = rctx.request.get(f"{ids['base']}/jobs/{job.json()['id']}").json()
        if j["status"] in ("succeeded", "failed", "cancelled"):
            break
        time.sleep(0.2)
    assert j["status"] == "succeeded", j
    pre = rctx.request.get(vurl + "/approval-preflight").json()
    rctx.close()

    # 6. approving warns with the verdict and needs the confirmation
    page.goto(
        f"{live_server}/projects/{ids['project_id']}/models/{ids['model_id']}/versions/{new_version_id}/review"
    )
    page.get_by_test_id("workflow-actions").locator("[data-action=approve]").click()
    dialog = page.get_by_test_id("reason-dialog")
    warning = dialog.get_by_test_id("approve-verdict")
    warning.wait_for()
    assert warning.get_attribute("data-verdict") == pre["verdict"]
    assert pre["verdict"] == "fail" and pre["needs_acknowledgement"] is True, pre
    assert "FAIL" in (warning.text_content() or "")
    dialog.get_by_role("textbox").fill("Approved with the Mx/My exceedance waived by the system team.")
    dialog.get_by_test_id("confirm-action").click()
    dialog.get_by_text("Confirm that you approve despite the verdict.").wait_for()
    assert page.get_by_test_id("version-page").get_attribute("data-state") == "in_review"
    _shots(page, artifacts, "5-approve-warning")
    dialog.get_by_test_id("acknowledge-verdict").check()
    with page.expect_response(
        lambda r: r.url.endswith("/transitions") and r.request.method == "POST"
    ) as approved:
        dialog.get_by_test_id("confirm-action").click()
    assert (
        approved.value.status == 200 and approved.value.request.post_data_json["acknowledge_verdict"] is True
    )
    page.wait_for_function(
        "() => document.querySelector('[data-testid=version-page]')?.dataset.state === 'approved'"
    )
    assert errors == []
    supplier.context.close()
