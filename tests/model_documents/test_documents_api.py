"""Description documents through the API: the template before the first save, saving and what is missing,
the previous version's copy, 409 once the version is no longer a draft, who may read and write, raw HTML
in the Markdown escaped, the directives expanded (units in the parameter table), the standalone HTML page,
and attachments (content sniffing, size limit, delete)."""

from __future__ import annotations

import io
import json
import re
import uuid
from typing import Any

import pytest
from PIL import Image
from pypdf import PdfWriter
from sqlalchemy import select

from dmhub.audit.models import AuditEvent
from dmhub.core.security_headers import ATTACHMENT_CSP
from dmhub.disturbance_models.models import ModelVersion
from dmhub.model_documents.models import ModelDocument
from dmhub.science.representations import LineSpectrum
from tests.disturbance_models.world import World, new_model, new_version

LINES = [
    LineSpectrum(
        axis=axis,
        unit=unit,
        freq_hz=(20.07, 50.0),
        amplitude=(0.0123, 0.2371),
        amplitude_meaning="0-p worst window",
        labels=("cage (FTF)", "1N"),
    ).to_dict()
    for axis, unit in (("Fx", "N"), ("Mx", "N m"))
]
CONDITIONS = {"speed_min_rpm": 3000, "speed_max_rpm": 3000, "mode": "constant speed", "temperature_min_c": 15}
WRITTEN = {
    "overview": "A reaction wheel, serial EM-001.",
    "requirements": "Disturbance vibration, Fx and Mx.\n\n{{compliance}}\n",
    "representation": "Line spectra, 0-p in the worst window.\n\n{{parameters}}\n\n{{figure:lines}}\n",
    "usage": "Use at 3000 rpm only.\n\n{{conditions}}\n\n{{fields}}\n\n{{provenance}}\n",
}


def _url(world: World, model_id: str, version_id: str) -> str:
    return f"{world.base}/models/{model_id}/versions/{version_id}"


def _draft(world: World, name: str) -> tuple[str, str, str]:
    model_id = new_model(world, name=name)
    version = new_version(world, model_id, {"representations": LINES, "conditions": CONDITIONS})
    return model_id, str(version["id"]), _url(world, model_id, str(version["id"]))


def _set_state(world: World, version_id: str, state: str) -> None:
    """Move a version out of draft directly (the transitions themselves are the review workflow's tests)."""
    with world.app.state.db.session() as s:
        version = s.get(ModelVersion, uuid.UUID(version_id))
        assert version is not None
        version.state = state


def _complete(doc: dict[str, Any], **sections: str) -> dict[str, Any]:
    return {"title": "RW test lines", "sections": {**WRITTEN, **sections}, "fields": doc["fields"]}


@pytest.fixture(scope="module")
def draft(world: World) -> tuple[str, str, str]:
    return _draft(world, "documented lines")


def test_before_the_first_save_the_template_is_proposed_and_nothing_is_stored(
    world: World, draft: tuple[str, str, str]
) -> None:
    _, version_id, url = draft
    r = world.a.get(f"{url}/document")
    assert r.status_code == 200, r.text
    doc = r.json()
    assert (doc["stored"], doc["source"], doc["editable"], doc["complete"]) == (
        False,
        "template",
        True,
        False,
    )
    assert doc["updated_at"] is None
    assert "{{parameters}}" in doc["sections"]["representation"]
    assert doc["sections"]["overview"].lstrip().startswith("<!--")
    names = [f["name"] for f in doc["fields"]]
    assert names[:9] == [
        f"conditions.{k}"
        for k in (
            "speed_min_rad_s",
            "speed_max_rad_s",
            "speed_min_rpm",
            "speed_max_rpm",
            "mode",
            "temperature_min_c",
            "temperature_max_c",
            "notes",
            "units",
        )
    ]
    assert "representations[line_spectrum].amplitude" in names
    amplitude = next(f for f in doc["fields"] if f["name"] == "representations[line_spectrum].amplitude")
    assert amplitude["unit"] == "N 0-p (worst window) (Fx); N m 0-p (worst window) (Mx)"
    # the template's fields are all defined by the schema: only the four sections are missing (and saving)
    assert doc["missing"][0] == {
        "loc": ["document"],
        "msg": "not saved yet: this is the template proposal; complete it and save it",
    }
    assert doc["missing"][1:] == [
        {"loc": ["document", "sections", s], "msg": m}
        for s, m in (
            (
                "overview",
                "section ① Device overview has only the template's guidance and directives: write it",
            ),
            (
                "requirements",
                "section ② Requirement items answered has only the template's guidance and directives: write it",
            ),
            (
                "representation",
                "section ③ Representation per item has only the template's guidance and directives: write it",
            ),
            (
                "usage",
                "section ④ How to use the model has only the template's guidance and directives: write it",
            ),
        )
    ]
    with world.app.state.db.session() as s:
        assert (
            s.scalar(select(ModelDocument).where(ModelDocument.version_id == uuid.UUID(version_id))) is None
        )
    reviewer = world.reviewer.get(f"{url}/document")
    assert reviewer.status_code == 200 and reviewer.json()["editable"] is False
    assert world.clients["supplier_b"].get(f"{url}/document").status_code == 404


def test_saving_lists_exactly_what_is_missing_and_is_audited(
    world: World, draft: tuple[str, str, str]
) -> None:
    model_id, version_id, url = draft
    doc = world.a.get(f"{url}/document").json()
    fields = [dict(f) for f in doc["fields"] if f["name"] != "conditions.notes"]
    for f in fields:
        if f["name"] == "representations[line_spectrum].labels":
            f["definition"] = ""
    body = _complete(doc, representation="<!-- still to write -->\n{{parameters}}")
    body["fields"] = fields
    r = world.a.put(f"{url}/document", json=body)
    assert r.status_code == 200, r.text
    saved = r.json()
    assert (saved["stored"], saved["source"], saved["complete"]) == (True, "stored", False)
    assert saved["missing"] == [
        {
            "loc": ["document", "sections", "representation"],
            "msg": "section ③ Representation per item has only the template's guidance and directives: write it",
        },
        {
            "loc": ["document", "fields", "conditions.notes"],
            "msg": "not defined: add its definition and unit",
        },
        {
            "loc": ["document", "fields", "representations[line_spectrum].labels"],
            "msg": "definition is blank",
        },
    ]
    r = world.a.put(f"{url}/document", json=_complete(doc))
    assert r.status_code == 200, r.text
    assert (r.json()["complete"], r.json()["missing"]) == (True, [])
    assert world.a.get(f"{url}/document").json()["sections"] == WRITTEN
    with world.app.state.db.session() as s:
        events = s.scalars(
            select(AuditEvent)
            .where(AuditEvent.action.in_(["model_document.created", "model_document.updated"]))
            .order_by(AuditEvent.occurred_at)
        ).all()
        mine = [e for e in events if e.details.get("version_id") == version_id]
    assert [(e.action, e.details["created"], e.details["complete"]) for e in mine] == [
        ("model_document.created", True, False),
        ("model_document.updated", False, True),
    ]
    assert all(e.details["model_id"] == model_id for e in mine)
    assert all(e.object_type == "model_document" for e in mine)


def test_bad_documents_are_refused_naming_the_problem(world: World, draft: tuple[str, str, str]) -> None:
    _, _, url = draft
    doc = world.a.get(f"{url}/document").json()
    r = world.a.put(f"{url}/document", json=_complete(doc, usage="text\n\n{{paramters}}\n"))
    assert r.status_code == 422
    assert r.json()["errors"][0]["loc"] == ["body", "sections", "usage"]
    assert "unknown directive {{paramters}}" in r.json()["errors"][0]["msg"]
    twice = _complete(doc)
    twice["fields"] = [*doc["fields"], doc["fields"][0]]
    r = world.a.put(f"{url}/document", json=twice)
    assert r.status_code == 422 and "defined twice" in r.text
    r = world.a.put(f"{url}/document", json={"title": "x", "sections": {"overview": "a"}, "bogus": 1})
    assert r.status_code == 422


def test_only_the_models_supplier_writes(world: World, draft: tuple[str, str, str]) -> None:
    _, _, url = draft
    doc = world.a.get(f"{url}/document").json()
    assert world.reviewer.put(f"{url}/document", json=_complete(doc)).status_code == 403
    assert world.clients["viewer"].put(f"{url}/document", json=_complete(doc)).status_code == 403
    assert world.clients["supplier_b"].put(f"{url}/document", json=_complete(doc)).status_code == 404


@pytest.mark.parametrize("state", ["submitted", "in_review", "approved", "changes_requested"])
def test_a_version_that_is_not_a_draft_answers_409(world: World, state: str) -> None:
    _, version_id, url = _draft(world, f"frozen {state}")
    doc = world.a.get(f"{url}/document").json()
    assert world.a.put(f"{url}/document", json=_complete(doc)).status_code == 200
    pdf = _pdf_bytes()
    attached = world.a.post(f"{url}/attachments", files={"file": ("r.pdf", pdf, "application/pdf")})
    assert attached.status_code == 201, attached.text
    _set_state(world, version_id, state)
    r = world.a.put(f"{url}/document", json=_complete(doc, overview="changed"))
    assert r.status_code == 409, r.text
    assert r.json()["state"] == state
    assert "cannot be changed" in r.json()["detail"]
    r = world.a.post(f"{url}/attachments", files={"file": ("s.pdf", pdf, "application/pdf")})
    assert r.status_code == 409
    assert world.a.delete(f"{url}/attachments/{attached.json()['id']}").status_code == 409
    after = world.a.get(f"{url}/document").json()
    assert after["editable"] is False and after["sections"]["overview"] == WRITTEN["overview"]
    assert world.a.get(f"{url}/document/render").status_code == 200  # reading still works


def test_the_next_version_starts_from_the_previous_document(world: World) -> None:
    model_id, _, url1 = _draft(world, "two versions")
    doc = world.a.get(f"{url1}/document").json()
    custom = [*doc["fields"], {"name": "bench.id", "definition": "the test bench", "unit": "—"}]
    body = _complete(doc)
    body["fields"] = custom
    assert world.a.put(f"{url1}/document", json=body).status_code == 200
    v2 = new_version(world, model_id, {"representations": LINES[:1], "conditions": CONDITIONS})
    r = world.a.get(f"{_url(world, model_id, str(v2['id']))}/document")
    copy = r.json()
    assert (copy["stored"], copy["source"], copy["based_on_version"]) == (False, "previous_version", 1)
    assert copy["sections"] == WRITTEN
    names = [f["name"] for f in copy["fields"]]
    assert "bench.id" in names  # the supplier's own field is kept
    assert "representations[line_spectrum].amplitude" in names
    amplitude = next(f for f in copy["fields"] if f["name"] == "representations[line_spectrum].amplitude")
    assert amplitude["unit"] == "N 0-p (worst window) (Fx); N m 0-p (worst window) (Mx)"  # v1's definition


# --- rendering -------------------------------------------------------------------------------------------

XSS = (
    'Overview <script>alert("x")</script> and <img src=x onerror="alert(1)"> '
    "[click](javascript:alert(1)) <b>bold?</b>\n\n"
    "Inline `{{parameters}}` stays text.\n\n```\n{{fields}}\n```\n"
)


@pytest.fixture(scope="module")
def rendered(world: World) -> dict[str, Any]:
    _, version_id, url = _draft(world, "rendered lines")
    doc = world.a.get(f"{url}/document").json()
    assert world.a.put(f"{url}/document", json=_complete(doc, overview=XSS)).status_code == 200
    r = world.reviewer.get(f"{url}/document/render")
    assert r.status_code == 200, r.text
    page = world.reviewer.get(f"{url}/document/render", params={"format": "html"})
    assert page.status_code == 200 and page.headers["content-type"].startswith("text/html")
    return {"json": r.json(), "page": page.text, "url": url, "version_id": version_id}


def test_raw_html_in_the_markdown_is_escaped(rendered: dict[str, Any]) -> None:
    html = rendered["json"]["html"]
    assert "<script" not in html
    assert "&lt;script&gt;alert(&quot;x&quot;)&lt;/script&gt;" in html
    assert "<img" not in html and "<b>" not in html
    assert 'href="javascript' not in html
    page = rendered["page"]
    assert '<script>alert("x")' not in page
    assert "&lt;script&gt;alert(&quot;x&quot;)&lt;/script&gt;" in page


def test_directives_expand_into_tables_with_units(rendered: dict[str, Any]) -> None:
    html = rendered["json"]["html"]
    assert '<h4 class="dmhub-axis">Fx — line spectrum [N]</h4>' in html
    assert '<h4 class="dmhub-axis">Mx — line spectrum [N m]</h4>' in html
    assert "<th>Frequency [Hz]</th><th>Amplitude [N 0-p (worst window)]</th><th>Label</th>" in html
    assert "<th>Amplitude [N m 0-p (worst window)]</th>" in html
    assert "<td>0.2371</td>" in html and "<td>cage (FTF)</td>" in html
    # conditions, fields, provenance, compliance
    assert "<td>Speed range</td>" in html and "<td>3000</td><td>rpm</td>" in html
    assert "<code>representations[line_spectrum].freq_hz</code>" in html
    assert "Content SHA-256" in html
    assert "No compliance check of this version has been run yet." in html
    # directives in code are shown as written, not expanded
    assert "<code>{{parameters}}</code>" in html
    assert "<pre><code>{{fields}}\n</code></pre>" in html
    # the four section titles
    for title in (
        "① Device overview",
        "② Requirement items answered",
        "③ Representation per item",
        "④ How to use the model",
    ):
        assert f"<h2>{title}</h2>" in html


def test_figures_are_placed_for_the_ui(rendered: dict[str, Any]) -> None:
    html, figures = rendered["json"]["html"], rendered["json"]["figures"]
    assert re.findall(r'<div class="dmhub-figure" data-figure="(fig-\d+)"></div>', html) == ["fig-1"]
    fig = figures["fig-1"]
    assert fig["layout"]["meta"]["kind"] == "line-stems"
    assert {t["meta"]["role"] for t in fig["data"]} >= {"stem"}
    assert fig["layout"]["xaxis"]["title"]["text"].startswith("Frequency [Hz]") or any(
        "Frequency [Hz]" in str(v.get("title", {}).get("text", ""))
        for k, v in fig["layout"].items()
        if k.startswith("xaxis")
    )


def test_the_document_is_rendered_in_the_readers_language(world: World, rendered: dict[str, Any]) -> None:
    """Issue #19 item 6: the generated headings, table headings and figures in Japanese; the user's own
    text as written; no JSON dump anywhere (the build's parameters are a table)."""
    url = rendered["url"]
    ja = world.reviewer.get(f"{url}/document/render", params={"lang": "ja"})
    by_header = world.reviewer.get(f"{url}/document/render", headers={"Accept-Language": "ja-JP,ja;q=0.9"})
    assert ja.status_code == by_header.status_code == 200, ja.text
    html = ja.json()["html"]
    for title in ("① 機器の概要", "② 対応する要求項目", "③ 項目ごとの表現", "④ モデルの使い方"):
        assert f"<h2>{title}</h2>" in html
    assert "Device overview" not in html and "<th>パラメータ</th><th>値</th><th>単位</th>" in html
    assert "擾乱モデル説明書（§9.1 B）" in html and "<td>回転数範囲</td>" in html
    assert "&lt;script&gt;alert(&quot;x&quot;)&lt;/script&gt;" in html  # the supplier's text as written
    assert by_header.json()["html"] == html
    fig = ja.json()["figures"]["fig-1"]
    titles = [
        str(v.get("title", {}).get("text", "")) for k, v in fig["layout"].items() if k.startswith("xaxis")
    ]
    assert any("周波数 [Hz]" in t for t in titles) and not any("Frequency" in t for t in titles)
    page = world.reviewer.get(f"{url}/document/render", params={"format": "html", "lang": "ja"}).text
    assert '<html lang="ja">' in page and "<h2>① 機器の概要</h2>" in page
    for text in (html, rendered["json"]["html"]):
        assert "dmhub-json" not in text and '{"' not in text
    assert world.reviewer.get(f"{url}/document/render", params={"lang": "fr"}).status_code == 422


def test_the_standalone_page_works_offline(rendered: dict[str, Any]) -> None:
    page = rendered["page"]
    assert page.startswith("<!DOCTYPE html>")
    assert not re.search(r"<script[^>]*\bsrc=", page)  # nothing fetched: plotly.js is inlined
    assert "<link" not in page and "@import" not in page
    assert len(page) > 1_000_000 and "Plotly.newPlot" in page
    data = re.search(r'<script type="application/json" id="dmhub-figures">(.*?)</script>', page, re.S)
    assert data is not None
    assert json.loads(data.group(1)) == rendered["json"]["figures"]


def test_a_pdf_fetches_nothing_a_user_links(world: World) -> None:
    """Images in the Markdown are never fetched for the PDF (no network, no server files)."""
    _, _, url = _draft(world, "linked images")
    doc = world.a.get(f"{url}/document").json()
    linked = "See ![x](file:///etc/passwd) and ![y](http://127.0.0.1:9/y.png).\n"
    body = _complete(doc, overview=linked, representation="Lines.\n\n{{parameters}}\n")  # no figure: fast
    assert world.a.put(f"{url}/document", json=body).status_code == 200
    r = world.a.get(f"{url}/document/render", params={"format": "pdf"})
    assert r.status_code == 200, r.text
    from pypdf import PdfReader

    reader = PdfReader(io.BytesIO(r.content))
    assert not _image_xobjects(reader)
    assert "root:" not in "".join(p.extract_text() for p in reader.pages)


def _image_xobjects(reader: Any) -> list[str]:
    found: list[str] = []

    def walk(resources: Any, where: str) -> None:
        xobjects = (resources or {}).get("/XObject") or {}
        for name, ref in xobjects.items():
            obj = ref.get_object()
            if obj.get("/Subtype") == "/Image":
                found.append(f"{where}{name}")
            elif obj.get("/Subtype") == "/Form":
                walk(obj.get("/Resources"), f"{where}{name}/")

    for i, page in enumerate(reader.pages):
        walk(page.get("/Resources"), f"page {i + 1}: ")
    return found


# --- attachments -----------------------------------------------------------------------------------------


def _pdf_bytes() -> bytes:
    writer = PdfWriter()
    writer.add_blank_page(width=200, height=200)
    out = io.BytesIO()
    writer.write(out)
    return out.getvalue()


def _png_bytes() -> bytes:
    out = io.BytesIO()
    Image.new("RGB", (4, 3), (200, 30, 30)).save(out, format="PNG")
    return out.getvalue()


def _jpeg_bytes() -> bytes:
    out = io.BytesIO()
    Image.new("RGB", (4, 3), (20, 30, 230)).save(out, format="JPEG")
    return out.getvalue()


@pytest.fixture(scope="module")
def attach_url(world: World) -> str:
    return _draft(world, "attachments")[2]


@pytest.mark.parametrize(
    ("filename", "content", "media_type"),
    [
        ("calibration certificate.pdf", _pdf_bytes(), "application/pdf"),
        ("set-up photo.png", _png_bytes(), "image/png"),
        ("plate.jpeg", _jpeg_bytes(), "image/jpeg"),
        ("notes.txt", "Kistler 9253B, 22 °C, 擾乱\n".encode(), "text/plain"),
        ("sensitivities.csv", b"axis,pC/N\nFx,-7.9\nFz,-3.8\n", "text/csv"),
        ("no-extension", b"%PDF-1.7\n%\xe2\xe3\n", "application/pdf"),
    ],
)
def test_accepted_files_are_stored_as_uploaded(
    world: World, attach_url: str, filename: str, content: bytes, media_type: str
) -> None:
    r = world.a.post(
        f"{attach_url}/attachments",
        files={"file": (filename, content, "application/octet-stream")},
        data={"kind": "certificate", "description": "as delivered"},
    )
    assert r.status_code == 201, r.text
    row = r.json()
    assert (row["filename"], row["media_type"], row["size_bytes"]) == (filename, media_type, len(content))
    assert row["kind"] == "certificate" and row["description"] == "as delivered"
    listed = world.reviewer.get(f"{attach_url}/attachments").json()["items"]
    assert row["id"] in [a["id"] for a in listed]
    got = world.reviewer.get(f"{attach_url}/attachments/{row['id']}/content")
    assert got.status_code == 200 and got.content == content
    assert got.headers["content-type"].startswith(media_type)
    assert got.headers["x-content-type-options"] == "nosniff"
    assert got.headers["content-disposition"].startswith("attachment;")
    assert got.headers["content-security-policy"] == ATTACHMENT_CSP  # its own, kept by the middleware
    assert got.headers["x-frame-options"] == "DENY"
    shown = world.reviewer.get(f"{attach_url}/attachments/{row['id']}/content", params={"inline": True})
    assert shown.headers["content-disposition"].startswith("inline;")
    assert shown.headers["content-security-policy"] == ATTACHMENT_CSP
    assert world.clients["supplier_b"].get(f"{attach_url}/attachments/{row['id']}/content").status_code == 404


@pytest.mark.parametrize(
    ("filename", "content", "status", "says"),
    [
        ("setup.exe", b"MZ\x90\x00\x03" + b"\x00" * 64, 415, "the content is a Windows executable"),
        ("data.zip", b"PK\x03\x04" + b"\x00" * 64, 415, "the content is a ZIP archive"),
        ("report.docx", b"PK\x03\x04" + b"\x00" * 64, 415, "ZIP archive"),
        ("tool.sh", b"#!/bin/sh\necho hi\n", 415, ".sh files are not accepted"),
        ("report.pdf", _png_bytes(), 415, "the name says PDF but the content is PNG"),
        ("photo.png", b"just some text", 415, "the name says PNG but the content is not one"),
        ("photo.jpg", _png_bytes(), 415, "the name says JPEG but the content is PNG"),
        ("notes.txt", b"caf\xe9 latin-1\n", 415, "not UTF-8 text"),
        ("notes.txt", b"abc" + b"\x00" * 10, 415, "not PDF, PNG, JPEG, plain text (UTF-8) or CSV"),
        ("empty.pdf", b"", 422, "the file is empty"),
    ],
)
def test_refused_files_say_why_and_leave_nothing(
    world: World, attach_url: str, filename: str, content: bytes, status: int, says: str
) -> None:
    before = world.a.get(f"{attach_url}/attachments").json()["items"]
    r = world.a.post(f"{attach_url}/attachments", files={"file": (filename, content, "application/pdf")})
    assert r.status_code == status, r.text
    assert says in r.json()["detail"] and filename in r.json()["detail"]
    assert r.json()["errors"][0]["loc"] == ["body", "file"]
    assert world.a.get(f"{attach_url}/attachments").json()["items"] == before


def test_a_long_text_file_is_checked_to_the_end(world: World, attach_url: str) -> None:
    content = b"x" * (3 * 1024 * 1024) + b"\xff"  # valid for the first MiBs
    r = world.a.post(f"{attach_url}/attachments", files={"file": ("long.txt", content, "text/plain")})
    assert r.status_code == 415 and f"byte {3 * 1024 * 1024}" in r.json()["detail"]


def test_oversize_files_are_refused_with_413(world: World, attach_url: str) -> None:
    settings = world.app.state.settings
    limit = settings.attachment_max_bytes
    settings.attachment_max_bytes = 1000
    try:
        r = world.a.post(f"{attach_url}/attachments", files={"file": ("big.csv", b"a,b\n" * 300, "text/csv")})
        assert r.status_code == 413, r.text
        assert "1000 bytes" in r.json()["detail"]
        ok = world.a.post(
            f"{attach_url}/attachments", files={"file": ("small.csv", b"a,b\n" * 200, "text/csv")}
        )
        assert ok.status_code == 201
    finally:
        settings.attachment_max_bytes = limit


def test_bad_forms_are_refused(world: World, attach_url: str) -> None:
    r = world.a.post(f"{attach_url}/attachments", data={"kind": "report"})
    assert r.status_code == 422 and r.json()["errors"][0]["loc"] == ["body", "file"]
    r = world.a.post(
        f"{attach_url}/attachments",
        files={"file": ("a.pdf", _pdf_bytes(), "application/pdf")},
        data={"kind": "invoice"},
    )
    assert r.status_code == 422 and r.json()["errors"][0]["loc"] == ["body", "kind"]
    r = world.a.post(f"{attach_url}/attachments", json={"file": "x"})
    assert r.status_code == 415
    r = world.reviewer.post(f"{attach_url}/attachments", files={"file": ("a.pdf", _pdf_bytes(), "x")})
    assert r.status_code == 403


def test_deleting_an_attachment(world: World, attach_url: str) -> None:
    r = world.a.post(
        f"{attach_url}/attachments", files={"file": ("gone.pdf", _pdf_bytes(), "application/pdf")}
    )
    attachment_id = r.json()["id"]
    assert world.reviewer.delete(f"{attach_url}/attachments/{attachment_id}").status_code == 403
    assert world.a.delete(f"{attach_url}/attachments/{attachment_id}").status_code == 204
    assert attachment_id not in [a["id"] for a in world.a.get(f"{attach_url}/attachments").json()["items"]]
    assert world.a.get(f"{attach_url}/attachments/{attachment_id}/content").status_code == 404
    with world.app.state.db.session() as s:
        event = s.scalar(
            select(AuditEvent).where(
                AuditEvent.action == "model_attachment.deleted", AuditEvent.object_id == attachment_id
            )
        )
        assert event is not None and event.details["filename"] == "gone.pdf" and event.details["model_id"]
