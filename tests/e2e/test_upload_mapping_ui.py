"""The mapping step for refusals a mapping can fix, and pending uploads that survive a reload (issue 14
item 1, issue 19 item 3), against `dmhub serve` with the demo loaded (Chromium).

A supplier creates a run (1000 Hz), drops tests/data/bad/duplicate_channel.csv (two channels named "Fx")
and tests/data/bad/unknown_unit.csv (a channel in "furlong"): each opens the mapping step with its
reason and the channel it names marked. The page is reloaded: the tab reopens the mapping it was in, the
other upload is listed as waiting for a mapping (also in Japanese); "Continue mapping" opens each with its inspection, the unit is corrected, one
of the repeated channels renamed (a too long sensor first: refused at that field, in plain words), and
both recordings are stored — the files were sent once. A file without a sample rate is offered the run's.
Screenshots at 1280×800 and 1920×1080, in English and Japanese, go to tests/e2e/artifacts/mapping-*.png.
"""

from __future__ import annotations

import re
from pathlib import Path
from typing import Any

from test_ui import drop_file, sign_in

DEMO_PROJECT = "DEMO-SAT"
DEMO_WHEEL = "RW-M demo wheel"
BAD = Path(__file__).resolve().parents[1] / "data" / "bad"
SIZES = ((1280, 800), (1920, 1080))
SUBMIT = "Store the recording with this mapping"
RAW_KEY = re.compile(r"\b(reason|fieldReason|reasonShort|pending|mapping|upload)\.[a-zA-Z_]+\b")


def no_raw_text(page: Any) -> None:
    """No message key, no API path of a field, and nothing wider than the window."""
    text = page.locator("main").inner_text()
    assert not RAW_KEY.search(text), RAW_KEY.search(text)
    assert "body." not in text
    assert page.evaluate("document.documentElement.scrollWidth <= window.innerWidth")


def shots(page: Any, artifacts: Path, name: str, target: Any) -> None:
    for w, h in SIZES:
        page.set_viewport_size({"width": w, "height": h})
        target.scroll_into_view_if_needed()
        no_raw_text(page)
        page.screenshot(path=str(artifacts / f"mapping-{name}-{w}.png"))
    page.set_viewport_size({"width": 1280, "height": 800})


def pending(page: Any, filename: str) -> Any:
    return page.get_by_test_id("pending-upload").filter(has_text=filename)


def test_refusals_open_the_mapping_step_and_survive_a_reload(  # type: ignore[no-untyped-def]
    live_server: str, page, artifacts: Path, demo_accounts
) -> None:
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    sign_in(page, live_server, *demo_accounts["supplier_a"])
    page.get_by_role("link", name=DEMO_PROJECT).click()
    page.get_by_role("link", name=DEMO_WHEEL).click()
    page.get_by_role("heading", name=DEMO_WHEEL).wait_for()
    page.get_by_role("button", name="New run").first.click()
    form = page.get_by_test_id("run-form")
    form.get_by_label("Run", exact=True).fill("e2e mapping journey")
    form.get_by_label("Speed [rpm]").fill("2000")
    form.get_by_label("Sample rate [Hz]").fill("1000")
    form.get_by_role("button", name="Create run").click()
    page.get_by_role("heading", name="e2e mapping journey").wait_for()
    run_url = page.url

    # Two channels named "Fx": the step opens with the reason; the second one is marked for renaming.
    drop_file(page, "duplicate_channel.csv", (BAD / "duplicate_channel.csv").read_bytes())
    step = page.get_by_test_id("mapping-step")
    step.wait_for()
    reason = page.get_by_test_id("mapping-reason")
    assert "two channels are named 'Fx'" in reason.inner_text()
    assert reason.get_attribute("data-code") == "duplicate_channel"
    assert "row-invalid" in (page.get_by_test_id("mapping-row-Fx (column 3)").get_attribute("class") or "")
    assert (
        page.get_by_test_id("mapping-error-Fx (column 3)").inner_text()
        == "Another channel has this name: rename one."
    )
    assert page.get_by_label("Name of Fx (column 2)").input_value() == "Fx"
    assert page.get_by_label("Unit of Fx (column 3)").input_value() == "N"
    shots(page, artifacts, "duplicate-en", step)

    # A unit the server does not know: the step opens for it (the first upload stays waiting).
    drop_file(page, "unknown_unit.csv", (BAD / "unknown_unit.csv").read_bytes())
    page.get_by_test_id("mapping-reason").filter(has_text="furlong").wait_for()
    assert page.get_by_label("Unit of Fx").get_attribute("aria-invalid") == "true"
    assert page.get_by_test_id("mapping-error-Fx").inner_text() == "Unknown unit: use one of the suggestions."
    assert page.get_by_label("Unit of Fx").input_value() == "furlong"
    pending(page, "duplicate_channel.csv").wait_for()  # listed while another one is open

    # Reload: both wait on the server; the tab reopens the mapping it was in (unknown_unit.csv), the
    # other is listed.
    page.reload()
    page.get_by_role("heading", name="e2e mapping journey").wait_for()
    listed = page.get_by_test_id("pending-uploads")
    listed.wait_for()
    page.get_by_test_id("mapping-restored").filter(has_text="unknown_unit.csv").wait_for()
    assert page.get_by_label("Unit of Fx").input_value() == "furlong"
    items = page.get_by_test_id("pending-upload")
    assert items.count() == 1
    assert "duplicate_channel.csv" in items.nth(0).inner_text()
    assert "two channels of the same name" in items.nth(0).inner_text()
    shots(page, artifacts, "pending-en", listed)

    # In Japanese: the list and the step.
    page.get_by_test_id("language").select_option("ja")
    listed.get_by_role("heading", name="未完了のアップロード").wait_for()
    assert "チャンネル定義待ち" in listed.inner_text()
    shots(page, artifacts, "pending-ja", listed)
    pending(page, "duplicate_channel.csv").get_by_role("button", name="チャンネル定義を続ける").click()
    step.wait_for()
    assert "「Fx」という名称のチャンネルが2つあります" in page.get_by_test_id("mapping-reason").inner_text()
    assert (
        page.get_by_test_id("mapping-error-Fx (column 3)").inner_text()
        == "同じ名称のチャンネルがあります。名称を変更してください。"
    )
    shots(page, artifacts, "duplicate-ja", step)
    page.get_by_test_id("language").select_option("en")

    # Rename one; a sensor name longer than the server takes is refused at that field, in plain words.
    page.get_by_label("Sensor of Fx (column 2)").fill("S" * 60)
    page.get_by_label("Name of Fx (column 3)").fill("Fx2")
    page.get_by_role("button", name=SUBMIT).click()
    err = page.get_by_test_id("mapping-error-Fx (column 2)")
    err.wait_for()
    assert err.inner_text() == "Use at most 50 characters."
    assert "Some entries were not accepted" in page.get_by_test_id("mapping-reason").inner_text()
    no_raw_text(page)
    shots(page, artifacts, "field-error-en", step)
    page.get_by_label("Sensor of Fx (column 2)").fill("DYN-1")
    page.get_by_role("button", name=SUBMIT).click()
    page.get_by_test_id("upload-done").wait_for()
    assert (
        "Stored duplicate_channel.csv with 2 channel(s)." in page.get_by_test_id("upload-done").inner_text()
    )

    # The other one: the unit corrected.
    pending(page, "unknown_unit.csv").get_by_role("button", name="Continue mapping").click()
    page.get_by_test_id("mapping-reason").filter(has_text="furlong").wait_for()
    page.get_by_label("Unit of Fx").fill("N")
    page.get_by_role("button", name=SUBMIT).click()
    page.get_by_test_id("upload-done").filter(has_text="unknown_unit.csv").wait_for()
    # the list is fetched again after the store: wait for it to go (both uploads are recordings now)
    page.get_by_test_id("pending-uploads").wait_for(state="detached")
    table = page.get_by_test_id("recordings-table")
    table.filter(has_text="unknown_unit.csv").wait_for()
    assert "duplicate_channel.csv" in table.inner_text()
    assert "Fx2 [N]" in table.inner_text()

    # No sample rate in the file: the step offers the run's (1000 Hz), prefilled.
    drop_file(page, "missing_sample_rate.csv", (BAD / "missing_sample_rate.csv").read_bytes())
    step.wait_for()
    assert page.get_by_test_id("mapping-reason").get_attribute("data-code") == "missing_sample_rate"
    fs = step.get_by_label("Sample rate")
    assert fs.input_value() == "1000"
    assert "1000 Hz" in step.inner_text() or "1,000 Hz" in step.inner_text()
    shots(page, artifacts, "sample-rate-en", step)
    page.get_by_role("button", name=SUBMIT).click()
    page.get_by_test_id("upload-done").filter(has_text="missing_sample_rate.csv").wait_for()

    # A discarded upload is gone after a reload too.
    drop_file(page, "unknown_unit-2.csv", (BAD / "unknown_unit.csv").read_bytes() + b"0.002,1.2\n")
    page.get_by_test_id("mapping-step").wait_for()
    page.goto(run_url)
    page.get_by_test_id("mapping-restored").filter(has_text="unknown_unit-2.csv").wait_for()
    page.get_by_role("button", name="Abandon this upload").click()
    page.get_by_test_id("mapping-step").wait_for(state="detached")
    page.reload()
    page.get_by_role("heading", name="e2e mapping journey").wait_for()
    page.get_by_test_id("recordings-table").wait_for()
    assert page.get_by_test_id("pending-uploads").count() == 0
    assert errors == []
