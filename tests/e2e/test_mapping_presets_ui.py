"""The mapping step's journey of issue 19 item 3, against `dmhub serve` with the demo loaded (Chromium).

A supplier creates a run at 3000 Hz and drops a CSV with the headers ``t, a, b, c, d, e, f`` (t is the
time, the others have no unit). The step shows the first values of every column and says that the sample
rate comes from the time column; one click on the "Fx … Mz" preset describes the six columns. The page is
reloaded mid-mapping: the step comes back by itself with the preset's names, and the file is not sent
again (no request carries its bytes after the reload). In Japanese the step reads in Japanese. Stored:
six channels, Fx … Mz, at the 3000 Hz the time column gives. Screenshots at 1280×800 and 1920×1080 in
English and Japanese go to tests/e2e/artifacts/mapping-presets-*.png.
"""

from __future__ import annotations

from pathlib import Path
from typing import Any

from test_ui import drop_file, sign_in
from test_upload_mapping_ui import DEMO_PROJECT, DEMO_WHEEL, SUBMIT, no_raw_text, shots

N = 600
FS = 3000.0
RUN = "e2e presets journey"


def six_columns_csv() -> bytes:
    lines = ["t,a,b,c,d,e,f"]
    for k in range(N):
        values = [0.01 * (j + 1) * ((k * (j + 3)) % 17 - 8) for j in range(6)]
        lines.append(",".join([f"{k / FS:.7f}", *(f"{v:.4f}" for v in values)]))
    return ("\n".join(lines) + "\n").encode()


NAMES = ["Fx", "Fy", "Fz", "Mx", "My", "Mz"]


def names(page: Any) -> list[str]:
    return [page.get_by_label(f"Name of {k}").input_value() for k in "abcdef"]


def test_preview_preset_reload_and_finish(  # type: ignore[no-untyped-def]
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
    form.get_by_label("Run", exact=True).fill(RUN)
    form.get_by_label("Speed [rpm]").fill("2000")
    form.get_by_label("Sample rate [Hz]").fill("3000")
    form.get_by_role("button", name="Create run").click()
    page.get_by_role("heading", name=RUN).wait_for()

    content = six_columns_csv()
    drop_file(page, "six.csv", content)
    step = page.get_by_test_id("mapping-step")
    step.wait_for()
    assert page.get_by_test_id("mapping-reason").get_attribute("data-code") == "needs_mapping"
    # the value preview: the first values this test wrote, in every column
    first_rows = [line.split(",") for line in content.decode().splitlines()[1:5]]
    preview_a = page.get_by_test_id("mapping-preview-a").inner_text()
    assert [float(v.replace("−", "-")) for v in preview_a.rstrip(" …").split("; ")] == [
        float(r[1]) for r in first_rows
    ]
    assert page.get_by_test_id("mapping-preview-t").inner_text().startswith("0; 0.000333")
    # the time column gives the sample rate: no field to retype it
    assert page.get_by_label("Quantity of t").input_value() == "time"
    assert (
        "Time column: t. The sample rate is derived from it"
        in page.get_by_test_id("fs-from-time").inner_text()
    )
    assert step.get_by_label("Sample rate").count() == 0
    shots(page, artifacts, "presets-open-en", step)

    page.get_by_test_id("preset-forces6").click()
    assert names(page) == NAMES
    assert [page.get_by_label(f"Axis of {k}").input_value() for k in "abcdef"] == [
        "x",
        "y",
        "z",
        "rx",
        "ry",
        "rz",
    ]
    assert page.get_by_label("Unit of d").input_value() == "N m"
    shots(page, artifacts, "presets-applied-en", step)

    # Skipping the time column: the sample rate must be given, and the run's (3000 Hz) is offered, filled in.
    page.get_by_label("Skip t").check()
    fs = step.get_by_label("Sample rate")
    fs.wait_for()
    assert fs.input_value() == "3000"
    assert "3,000 Hz" in step.inner_text() or "3000 Hz" in step.inner_text()
    shots(page, artifacts, "presets-run-rate-en", step)
    page.get_by_label("Skip t").uncheck()  # back to the rate the time column gives
    fs.wait_for(state="detached")

    # Reload mid-mapping: the step comes back with the edits; the file is not sent again.
    sent: list[str] = []
    page.on(
        "request",
        lambda r: (
            sent.append(r.url)
            if r.method in ("PUT", "POST")
            and (
                "/content" in r.url or r.url.endswith(("/recordings", "/uploads")) or "/recordings?" in r.url
            )
            else None
        ),
    )
    page.reload()
    page.get_by_test_id("mapping-restored").wait_for()
    assert "six.csv" in page.get_by_test_id("mapping-restored").inner_text()
    assert names(page) == NAMES
    assert page.get_by_test_id("mapping-preview-f").inner_text()  # the preview survives with the upload
    assert page.get_by_test_id("pending-upload").count() == 0  # the open one is not listed twice
    no_raw_text(page)

    page.get_by_test_id("language").select_option("ja")
    page.get_by_role("button", name="この定義で記録データを保存").wait_for()
    assert "先頭の値" in step.inner_text()
    assert (
        "時刻列: t。サンプリング周波数はこの列から算出します"
        in page.get_by_test_id("fs-from-time").inner_text()
    )
    shots(page, artifacts, "presets-restored-ja", step)
    page.get_by_test_id("preset-accel3").scroll_into_view_if_needed()
    shots(page, artifacts, "presets-ja", page.get_by_test_id("mapping-presets"))
    page.get_by_test_id("language").select_option("en")
    shots(page, artifacts, "presets-restored-en", step)

    page.get_by_role("button", name=SUBMIT).click()
    done = page.get_by_test_id("upload-done")
    done.wait_for()
    assert "Stored six.csv with 6 channel(s)." in done.inner_text()
    assert sent == [], f"the file was sent again after the reload: {sent}"
    row = page.get_by_test_id("recordings-table").locator("tr").filter(has_text="six.csv")
    row.wait_for()
    text = row.inner_text()
    assert "Fx [N], Fy [N], Fz [N], Mx [N·m], My [N·m], Mz [N·m]" in text or "Mz [N m]" in text, text
    assert "3,000" in text or "3000" in text, text
    shots(page, artifacts, "presets-done-en", page.get_by_test_id("recordings-table"))

    # finished: a reload opens no step again
    page.reload()
    page.get_by_test_id("recordings-table").wait_for()
    assert page.get_by_test_id("mapping-step").count() == 0
    assert errors == []
