"""The demo model and its PDF (issue 9, "must show"): "RW-A disturbance lines" with version 1 approved and
version 2 in review, both documents complete, version 2's compliance FAIL on Mx and My; the PDF of
version 2 — rendered once for the module (kaleido starts Chromium) — has the four section titles, the
parameter tables with their units, and vector figures (no raster image, path drawing operators, the axis
titles as extractable text)."""

from __future__ import annotations

import io
import time
from typing import Any

import pytest
from pypdf import PdfReader
from pypdf.generic import ContentStream

from dmhub.compliance.models import ComplianceResult
from dmhub.compliance.service import table_rows
from dmhub.demo.models import DEMO_MODEL_NAME, DemoModels, load_demo_models
from tests.disturbance_models.world import World

TITLES = (
    "① Device overview",
    "② Requirement items answered",
    "③ Representation per item",
    "④ How to use the model",
)


def _load(world: World) -> DemoModels:
    with world.app.state.db.session() as s:
        return load_demo_models(
            s,
            settings=world.app.state.settings,
            project_id=world.demo.project_id,
            campaign=world.campaign,
            supplier_id=world.demo.user_ids["supplier_a"],
            reviewer_id=world.demo.user_ids["reviewer"],
            requirement_set_id=world.requirement_set_id,
        )


@pytest.fixture(scope="module")
def demo(world: World) -> DemoModels:
    return _load(world)


def _url(world: World, demo: DemoModels, number: int) -> str:
    return f"{world.base}/models/{demo.model_id}/versions/{demo.version_ids[number]}"


@pytest.fixture(scope="module")
def pdf(world: World, demo: DemoModels) -> dict[str, Any]:
    started = time.perf_counter()
    r = world.reviewer.get(f"{_url(world, demo, 2)}/document/render", params={"format": "pdf"})
    elapsed = time.perf_counter() - started
    assert r.status_code == 200, r.text
    assert r.headers["content-type"] == "application/pdf"
    print(
        f"\ndemo PDF: {len(r.content)} bytes in {elapsed:.2f} s (server: {r.headers['x-render-seconds']} s)"
    )
    reader = PdfReader(io.BytesIO(r.content))
    pages = [p.extract_text() for p in reader.pages]
    return {"reader": reader, "pages": pages, "text": "\n".join(pages)}


def test_the_demo_model_is_reviewed_and_documented(world: World, demo: DemoModels) -> None:
    assert demo.states == {1: "approved", 2: "in_review"}
    for number in (1, 2):
        doc = world.reviewer.get(f"{_url(world, demo, number)}/document").json()
        assert (doc["stored"], doc["complete"], doc["missing"], doc["editable"]) == (True, True, [], False)
    models = world.a.get(
        f"{world.base}/models", params={"equipment_id": str(world.campaign.equipment_id)}
    ).json()["items"]
    assert DEMO_MODEL_NAME in [m["name"] for m in models]
    again = _load(world)
    assert (again.changes, again.version_ids, again.compliance_id) == (
        0,
        demo.version_ids,
        demo.compliance_id,
    )


def test_version_2_changes_only_the_mx_and_my_1n_lines(world: World, demo: DemoModels) -> None:
    v1, v2 = (world.a.get(_url(world, demo, n)).json()["representations"] for n in (1, 2))
    changed = {
        (a["axis"], f, x, y)
        for a, b in zip(v1, v2, strict=True)
        for f, x, y in zip(a["freq_hz"], a["amplitude"], b["amplitude"], strict=True)
        if x != y
    }
    assert {(axis, f) for axis, f, *_ in changed} == {("Mx", 50.0), ("My", 50.0)}
    # U_d Ω² at 3000 rpm: 2.4e-6 kg m² × (100π rad/s)² = 0.2369 N m, times the 140 Hz mode's gain at 50 Hz
    assert {round(y, 4) for *_, y in changed} == {0.2371}


def test_version_2_fails_the_torque_requirement_on_mx_and_my(world: World, demo: DemoModels) -> None:
    with world.app.state.db.session() as s:
        row = s.get(ComplianceResult, demo.compliance_id)
        assert row is not None and row.verdict == "fail"
        verdicts = {r["axis"]: r["verdict"] for r in table_rows(row)}
        worst = {r["axis"]: r["worst_freq_hz"] for r in table_rows(row)}
    assert verdicts == {"Fx": "pass", "Fy": "pass", "Fz": "pass", "Mx": "fail", "My": "fail", "Mz": "pass"}
    assert worst["Mx"] == worst["My"] == 50.0
    listed = world.reviewer.get(f"{world.base}/compliance", params={"subject_id": str(demo.version_ids[2])})
    assert listed.status_code == 200 and listed.json()["items"]


def test_the_pdf_has_the_four_sections_the_parameter_table_and_the_units(pdf: dict[str, Any]) -> None:
    text = pdf["text"]
    for title in TITLES:
        assert title in text
    positions = [text.index(title) for title in TITLES]
    assert positions == sorted(positions)
    for axis, unit in (("Fx", "N"), ("Fy", "N"), ("Fz", "N"), ("Mx", "N m"), ("My", "N m"), ("Mz", "N m")):
        assert f"{axis} — line spectrum [{unit}]" in text
    assert "Frequency [Hz]" in text
    assert "Amplitude [N 0-p (worst window)]" in text and "Amplitude [N m 0-p (worst window)]" in text
    assert "0.2371" in text and "1N (dynamic imbalance)" in text  # Mx, My 1N of version 2
    assert "Field of the electronic data" in text and "representations[line_spectrum].amplitude" in text
    assert "Speed range" in text and "rpm" in text and "°C" in text
    # the title block and the compliance summary
    assert DEMO_MODEL_NAME in text and "in review" in text and "RW-M demo wheel" in text
    assert "FAIL" in text and "-4.49" in text


def _xobjects(resources: Any) -> list[Any]:
    out = []
    for ref in ((resources or {}).get("/XObject") or {}).values():
        obj = ref.get_object()
        out.append(obj)
        if obj.get("/Subtype") == "/Form":
            out.extend(_xobjects(obj.get("/Resources")))
    return out


def test_the_figures_are_vector(pdf: dict[str, Any]) -> None:
    reader: PdfReader = pdf["reader"]
    objects = [x for page in reader.pages for x in _xobjects(page.get("/Resources"))]
    assert objects, "the figure is drawn in form XObjects"
    assert [x for x in objects if x.get("/Subtype") == "/Image"] == []  # no raster image anywhere
    figure_page = next(i for i, t in enumerate(pdf["pages"]) if "Figure 1." in t)
    page = reader.pages[figure_page]
    operators: dict[bytes, int] = {}
    for x in [page, *_xobjects(page.get("/Resources"))]:
        content = x.get_contents() if x is page else x
        if content is None:
            continue
        for _, op in ContentStream(content, reader).operations:
            operators[op] = operators.get(op, 0) + 1
    # stems, grid lines and axes are path segments (m/l), stroked (S)
    assert operators.get(b"m", 0) > 50 and operators.get(b"l", 0) > 50 and operators.get(b"S", 0) > 20
    # the axis titles are text, not pixels
    figure_text = pdf["pages"][figure_page]
    assert "Frequency [Hz]" in figure_text
    assert "Amplitude [N 0-p]" in figure_text and "Amplitude [N m 0-p]" in figure_text
    assert "1N (dynamic imbalance)" in figure_text


def test_the_ui_gets_the_same_document_as_json(world: World, demo: DemoModels) -> None:
    r = world.reviewer.get(f"{_url(world, demo, 2)}/document/render")
    body = r.json()
    assert '<div class="dmhub-figure" data-figure="fig-1"></div>' in body["html"]
    assert body["figures"]["fig-1"]["layout"]["meta"]["kind"] == "line-stems"
    assert 'dmhub-verdict-fail">FAIL</span>' in body["html"]
