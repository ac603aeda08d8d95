"""HTTP routes of model description documents (§9.1 B): the document of a version (read, save), its
rendering (JSON for the UI, a standalone HTML page, a PDF) and its attachments.

All under ``/projects/{project_id}/models/{model_id}/versions/{version_id}``. Reading needs
``document:read`` and a version the caller can see; changing needs ``model:write`` and a draft (409
otherwise). Every change is audited with ``model_id`` in the details.
"""

from __future__ import annotations

import time
import uuid
from typing import Annotated, Any, Literal

from fastapi import APIRouter, Query, Request
from fastapi.concurrency import run_in_threadpool
from fastapi.responses import HTMLResponse, Response, StreamingResponse
from starlette.datastructures import UploadFile

from dmhub.audit import service as audit
from dmhub.auth.roles import Permission
from dmhub.core.deps import BlobStoreDep, SessionDep, SettingsDep
from dmhub.core.errors import ProblemError
from dmhub.core.http import content_disposition
from dmhub.core.i18n import LangQuery, language_of
from dmhub.core.openapi import problem_responses
from dmhub.core.paging import PageDep
from dmhub.core.security_headers import ATTACHMENT_CSP
from dmhub.core.storage import BlobNotFound
from dmhub.disturbance_models.lifecycle import EDITABLE_STATES, ensure_editable
from dmhub.disturbance_models.models import DisturbanceModel, ModelVersion
from dmhub.model_documents import attachments, completeness, render, service
from dmhub.model_documents.dependencies import (
    DocumentReader,
    DocumentWriter,
    ReadableAttachment,
    ReadableDocumentVersion,
    WritableAttachment,
    WritableDocumentVersion,
)
from dmhub.model_documents.schemas import (
    AttachmentPage,
    AttachmentRead,
    DocumentRead,
    DocumentWrite,
    RenderedDocument,
)
from dmhub.projects.access import ProjectAccess

router = APIRouter(
    prefix="/projects/{project_id}/models/{model_id}/versions/{version_id}", tags=["documents"]
)

ATTACHMENT_KINDS: tuple[str, ...] = ("certificate", "report", "drawing", "other")
MULTIPART_OVERHEAD_BYTES = 1024 * 1024


def _details(model: DisturbanceModel, version: ModelVersion, **more: Any) -> dict[str, Any]:
    return {
        "model_id": str(model.id),
        "version_id": str(version.id),
        "version_number": version.number,
        **more,
    }


def _read(
    session: SessionDep, version: ModelVersion, model: DisturbanceModel, access: ProjectAccess
) -> DocumentRead:
    _, equipment = service.model_and_equipment(session, version)
    doc = service.effective(session, version, model, equipment)
    missing = completeness.missing_of(doc, version)
    return DocumentRead.model_validate(
        {
            "version_id": version.id,
            "title": doc.title,
            "sections": doc.sections,
            "fields": doc.fields,
            "complete": not missing,
            "missing": missing,
            "editable": version.state in EDITABLE_STATES and access.has(Permission.MODEL_WRITE),
            "stored": doc.stored,
            "source": doc.source,
            "based_on_version": doc.based_on_version,
            "updated_at": doc.updated_at,
        }
    )


@router.get("/document")
def documents_get(
    found: ReadableDocumentVersion, access: DocumentReader, session: SessionDep
) -> DocumentRead:
    """The version's description document; before the first save (``stored`` false, nothing is written)
    the previous version's document, else the template: guidance and directives in each section and every
    field of the electronic data with the definitions and units the schema knows. ``missing`` lists what
    the submit would refuse."""
    version, model = found
    return _read(session, version, model, access)


@router.put("/document")
def documents_update(
    body: DocumentWrite, found: WritableDocumentVersion, access: DocumentWriter, session: SessionDep
) -> DocumentRead:
    """Save the document of a draft version (409 for any other state). It may be saved incomplete;
    ``missing`` says what is left. An unknown directive (``{{paramters}}``) is refused (422)."""
    version, model = found
    ensure_editable(version, "the description document")
    errors = []
    for name in service.SECTIONS:
        for unknown in render.unknown_directives(getattr(body.sections, name)):
            errors.append(
                {
                    "loc": ["body", "sections", name],
                    "msg": f"unknown directive {{{{{unknown}}}}}; known: "
                    + ", ".join("{{" + d + "}}" for d in render.DIRECTIVES),
                }
            )
    if errors:
        raise ProblemError(422, f"section {errors[0]['loc'][2]}: {errors[0]['msg']}", errors=errors)
    row, created = service.save(session, version=version, data=body, actor_id=access.principal.user.id)
    missing = completeness.missing(session, version)
    audit.record(
        session,
        access.principal,
        "model_document.created" if created else "model_document.updated",
        row,
        project_id=access.project.id,
        details=_details(model, version, created=created, complete=not missing, n_missing=len(missing)),
    )
    return _read(session, version, model, access)


@router.get(
    "/document/render",
    response_model=RenderedDocument,
    responses={
        200: {
            "content": {"application/json": {}, "text/html": {}, "application/pdf": {}},
            "description": "json: {html, figures}; html: a standalone page; pdf: the printable document",
        },
        **problem_responses(503, s503="the PDF cannot be made on this server now (figure export, fonts)"),
    },
)
def documents_render(
    request: Request,
    found: ReadableDocumentVersion,
    session: SessionDep,
    format: Annotated[
        Literal["json", "html", "pdf"],
        Query(description="json (fragment + figures, for the UI), html (standalone page) or pdf"),
    ] = "json",
    lang: LangQuery = None,
) -> Any:
    """The document rendered with its directives expanded: the parameter, condition, field, provenance and
    compliance tables and the version's figures. PDF: A4 via WeasyPrint with vector (SVG) figures; takes
    a few seconds (Chromium renders the figures)."""
    version, model = found
    inp = render.load(session, version)
    inp.lang = language_of(request.headers, lang)  # headings, tables and figures in the reader's language
    if format == "json":
        return RenderedDocument.model_validate(render.render_json(inp))
    stem = "".join(c if c.isalnum() or c in "-_." else "_" for c in model.name).strip("_") or "model"
    filename = f"{stem}-v{version.number}-description"
    if format == "html":
        return HTMLResponse(
            render.render_html_page(inp),
            headers={
                "Content-Disposition": content_disposition(f"{filename}.html", inline=True),
                "Content-Security-Policy": render.html_page_csp(),
            },
        )
    from dmhub.figures.export import ExportUnavailableError

    started = time.perf_counter()
    try:
        pdf = render.render_pdf(inp)
    except ExportUnavailableError as exc:
        raise ProblemError(503, f"the PDF's figures cannot be drawn: {exc}") from None
    except OSError as exc:  # WeasyPrint could not load Pango / HarfBuzz
        raise ProblemError(
            503,
            f"the PDF cannot be made on this server: {exc} (install libpango-1.0-0 libpangoft2-1.0-0 "
            "libharfbuzz-subset0)",
        ) from None
    return Response(
        pdf,
        media_type="application/pdf",
        headers={
            "Content-Disposition": content_disposition(f"{filename}.pdf", inline=True),
            "X-Render-Seconds": f"{time.perf_counter() - started:.2f}",
        },
    )


# --- attachments -----------------------------------------------------------------------------------------


@router.get("/attachments")
def documents_attachments_list(
    found: ReadableDocumentVersion, session: SessionDep, page: PageDep
) -> AttachmentPage:
    """The version's attachments (test reports, drawings …), oldest first."""
    return AttachmentPage.from_list(
        [AttachmentRead.model_validate(a) for a in attachments.list_for(session, found[0])], page
    )


_MULTIPART_SCHEMA = {
    "requestBody": {
        "required": True,
        "content": {
            "multipart/form-data": {
                "schema": {
                    "type": "object",
                    "required": ["file"],
                    "properties": {
                        "file": {"type": "string", "format": "binary", "description": "the file"},
                        "kind": {"type": "string", "enum": list(ATTACHMENT_KINDS), "default": "other"},
                        "description": {"type": "string", "maxLength": 4000, "default": ""},
                    },
                }
            }
        },
    }
}


def _form_error(msg: str, field: str) -> ProblemError:
    return ProblemError(422, f"{field}: {msg}", errors=[{"loc": ["body", field], "msg": msg}])


@router.post(
    "/attachments", status_code=201, openapi_extra=_MULTIPART_SCHEMA, responses=problem_responses(413, 415)
)
async def documents_attachments_create(
    request: Request,
    found: WritableDocumentVersion,
    access: DocumentWriter,
    session: SessionDep,
    blobs: BlobStoreDep,
    settings: SettingsDep,
) -> AttachmentRead:
    """Attach a file (multipart: ``file``, ``kind`` certificate | report | drawing | other,
    ``description``) to a draft version's document. The type comes from the content: PDF, PNG, JPEG,
    plain text or CSV (415 otherwise, or when the name says another type); at most
    ``DMHUB_ATTACHMENT_MAX_BYTES`` (413)."""
    version, model = found
    ensure_editable(version, "the attachments")
    limit = settings.attachment_max_bytes
    declared = request.headers.get("content-length")
    if declared is not None and declared.isdigit() and int(declared) > limit + MULTIPART_OVERHEAD_BYTES:
        raise ProblemError(
            413,
            f"the upload is {int(declared)} bytes; an attachment may have at most {limit} bytes",
            errors=[{"loc": ["body", "file"], "msg": f"larger than {limit} bytes"}],
        )
    content_type = request.headers.get("content-type", "")
    if not content_type.startswith(("multipart/form-data", "application/x-www-form-urlencoded")):
        raise ProblemError(
            415,
            "send the attachment as multipart/form-data with the fields file, kind and description",
        )
    form = await request.form(max_files=1, max_fields=8)
    try:
        upload = form.get("file")
        if not isinstance(upload, UploadFile):
            raise _form_error("a file is required (multipart field 'file')", "file")
        kind = form.get("kind") or "other"
        if not isinstance(kind, str) or kind not in ATTACHMENT_KINDS:
            raise _form_error(f"kind must be one of {', '.join(ATTACHMENT_KINDS)}", "kind")
        description = form.get("description") or ""
        if not isinstance(description, str) or len(description) > 4000:
            raise _form_error("description must be text of at most 4000 characters", "description")
        row = await run_in_threadpool(
            attachments.create,
            session,
            blobs=blobs,
            version=version,
            filename=upload.filename or "attachment",
            stream=upload.file,
            kind=kind,
            description=description,
            max_bytes=limit,
            actor_id=access.principal.user.id,
        )
    finally:
        await form.close()
    audit.record(
        session,
        access.principal,
        "model_attachment.created",
        row,
        project_id=access.project.id,
        details=_details(
            model,
            version,
            filename=row.filename,
            media_type=row.media_type,
            size_bytes=row.size_bytes,
            sha256=row.sha256,
            kind=row.kind,
        ),
    )
    return AttachmentRead.model_validate(row)


@router.get(
    "/attachments/{attachment_id}/content",
    response_class=Response,
    responses={200: {"content": {"application/octet-stream": {}}, "description": "the file as uploaded"}},
)
def documents_attachments_content(
    attachment: ReadableAttachment,
    blobs: BlobStoreDep,
    inline: Annotated[bool, Query(description="show in the browser instead of downloading")] = False,
) -> Response:
    """The attached file, byte for byte, with its sniffed media type."""
    try:
        chunks = blobs.iter_chunks(attachment.sha256)
        size = blobs.size(attachment.sha256)
    except BlobNotFound:
        raise ProblemError(500, "the attachment's content is missing from the blob store") from None
    media = attachment.media_type + ("; charset=utf-8" if attachment.media_type.startswith("text/") else "")
    return StreamingResponse(
        chunks,
        media_type=media,
        headers={
            "Content-Disposition": content_disposition(attachment.filename, inline=inline),
            "Content-Length": str(size),
            "ETag": f'"{attachment.sha256}"',
            "Content-Security-Policy": ATTACHMENT_CSP,
        },
    )


@router.delete("/attachments/{attachment_id}", status_code=204)
def documents_attachments_delete(
    attachment: WritableAttachment,
    found: WritableDocumentVersion,
    access: DocumentWriter,
    session: SessionDep,
) -> Response:
    """Remove an attachment of a draft version (409 for any other state)."""
    version, model = found
    ensure_editable(version, "the attachments")
    details = _details(model, version, filename=attachment.filename, sha256=attachment.sha256)
    attachment_id: uuid.UUID = attachment.id
    attachments.delete(session, attachment)
    audit.record(
        session,
        access.principal,
        "model_attachment.deleted",
        attachment,
        project_id=access.project.id,
        details={**details, "attachment_id": str(attachment_id)},
    )
    return Response(status_code=204)
