"""The system disturbance budget in the browser (issue #21 item 5), against `dmhub serve` with the demo
loaded (the demo budget: four wheels in a pyramid and the CC-1 cryocooler, the camera's jitter ≤ 1 µrad).

The system engineer (the demo reviewer) opens the budget from the project page, runs the failing
scenario `nominal`, follows the job's progress and sees FAIL on camera.los_x, the stacked contributions,
the cumulative RMS, the ranked contributions with the cryocooler first, and the allocation: the
cryocooler's scale k ≈ 0.21 marked "tighten". Screenshots at 1280×800 and 1920×1080, in English and in
Japanese, go to tests/e2e/artifacts/budget-*.png.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from tests.e2e.test_analysis_ui import DEMO_PROJECT, sign_in, wait_rendered


def _shoot(page: Any, artifacts: Path, name: str) -> None:
    page.screenshot(path=str(artifacts / f"budget-{name}.png"), full_page=False)
    page.get_by_test_id("budget-result").scroll_into_view_if_needed()
    page.screenshot(path=str(artifacts / f"budget-{name}-result.png"), full_page=True)


def test_system_engineer_runs_the_failing_scenario_and_sees_the_allocation(  # type: ignore[no-untyped-def]
    live_server: str, page, artifacts: Path, demo_accounts
) -> None:
    errors: list[str] = []
    page.on("pageerror", lambda e: errors.append(str(e)))
    sign_in(page, live_server, *demo_accounts["reviewer"])
    page.get_by_role("link", name=DEMO_PROJECT).click()
    page.get_by_test_id("budget-link").click()
    run = page.get_by_test_id("budget-run")
    run.wait_for()
    scenario = run.get_by_label("Scenario")
    value = scenario.evaluate("(s) => [...s.options].find(o => o.textContent.trim() === 'nominal').value")
    scenario.select_option(value)
    page.get_by_test_id("budget-start").click()
    page.get_by_test_id("job-progress").wait_for()
    page.wait_for_function(
        "() => document.querySelector('[data-testid=job-progress]')?.dataset.status === 'succeeded'",
        timeout=120_000,
    )
    result = page.get_by_test_id("budget-result")
    result.wait_for()
    page.wait_for_function(
        "() => document.querySelector('[data-testid=budget-result] h2')?.textContent.includes('nominal')",
        timeout=30_000,
    )
    assert page.get_by_test_id("budget-verdict").get_attribute("data-verdict") == "fail"
    assert page.get_by_test_id("budget-verdict").inner_text() == "FAIL"
    los_x = page.get_by_test_id("budget-verdicts").locator("tr[data-verdict=fail]").first
    assert "camera.los_x" in los_x.inner_text()
    wait_rendered(page, "budget-contributions-plot")
    wait_rendered(page, "budget-cumulative-plot")
    first = page.get_by_test_id("budget-contributions").locator("tbody tr").first
    assert "CC1" in first.inner_text()
    tighten = (
        page.get_by_test_id("budget-allocation").locator("tr[data-advice=tighten]", has_text="CC1").first
    )
    cells = tighten.locator("td").all_inner_texts()
    assert cells[0] == "CC1" and cells[1] == "camera.los_x"
    assert 0.15 < float(cells[3]) < 0.3, cells
    assert page.get_by_test_id("export-hdf5").get_attribute("href").endswith("format=hdf5")
    _shoot(page, artifacts, "en-1280")
    page.set_viewport_size({"width": 1920, "height": 1080})
    page.wait_for_timeout(500)
    _shoot(page, artifacts, "en-1920")

    page.get_by_test_id("language").select_option("ja")
    page.wait_for_function(
        "() => document.querySelector('[data-testid=budget-verdict]')?.textContent.includes('不適合')",
        timeout=10_000,
    )
    assert "配分" in page.get_by_test_id("budget-result").inner_text()
    wait_rendered(page, "budget-contributions-plot")
    _shoot(page, artifacts, "ja-1920")
    page.set_viewport_size({"width": 1280, "height": 800})
    page.wait_for_timeout(500)
    _shoot(page, artifacts, "ja-1280")
    page.get_by_test_id("language").select_option("en")

    # the speed sweep: the heatmap of jitter against the wheel speed
    run = page.get_by_test_id("budget-run")
    scenario = run.get_by_label("Scenario")
    value = scenario.evaluate(
        "(s) => [...s.options].find(o => o.textContent.startsWith('wheel speed sweep')).value"
    )
    scenario.select_option(value)
    page.get_by_test_id("budget-start").click()
    page.wait_for_function(
        "() => document.querySelector('[data-testid=budget-result] h2')?.textContent.includes('sweep')",
        timeout=120_000,
    )
    wait_rendered(page, "budget-sweep-plot")
    page.get_by_test_id("budget-sweep-plot").scroll_into_view_if_needed()
    page.screenshot(path=str(artifacts / "budget-sweep-en-1280.png"), full_page=False)
    page.get_by_test_id("budget-config-link").click()
    page.get_by_test_id("budget-installations").wait_for()
    assert "RW1" in page.get_by_test_id("budget-installations").inner_text()
    # a file that is no transfer function: the server's 422 is shown at the file field
    upload = page.get_by_test_id("tf-upload")
    upload.locator("input[type=file]").set_input_files(
        files=[{"name": "junk.h5", "mimeType": "application/x-hdf5", "buffer": b"not an HDF5 file"}]
    )
    upload.get_by_label("Name").fill("junk")
    upload.get_by_role("button", name="Upload a transfer function").click()
    upload.locator(".field-invalid .field-error").first.wait_for()
    # the client's own check: a scenario without a name
    page.get_by_test_id("scenario-new").click()
    editor = page.get_by_test_id("scenario-editor")
    editor.get_by_role("button", name="Create").click()
    assert editor.locator(".field-error").first.inner_text() == "Required."
    page.screenshot(path=str(artifacts / "budget-config-en-1280.png"), full_page=True)
    assert errors == []
