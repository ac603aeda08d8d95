"""Permission-matrix entries for description documents (see tests/auth/matrix.py): a saved document and
one attachment (its blob in the matrix app's blob folder) on supplier A's matrix model version (a draft,
made by tests/disturbance_models/matrix_entries.py), and sample bodies for the document and the upload."""

from __future__ import annotations

from typing import Any

from sqlalchemy.orm import Session

from dmhub.core.storage import BlobStore
from dmhub.disturbance_models.models import ModelVersion
from dmhub.model_documents import service
from dmhub.model_documents.models import ModelAttachment
from dmhub.model_documents.schemas import DocumentWrite
from tests.auth.matrix import PROJECT_MEMBERS, PathTarget, Persona, World

PDF = b"%PDF-1.4\n1 0 obj<</Type/Catalog>>endobj\ntrailer<</Root 1 0 R>>\n%%EOF\n"
SECTIONS = {
    "overview": "The matrix wheel.",
    "requirements": "Disturbance vibration.",
    "representation": "Line spectra.\n\n{{parameters}}",
    "usage": "Constant speed.\n\n{{fields}}",
}


def _document_of_supplier_a(session: Session, world: World) -> None:
    version = session.get(ModelVersion, world.extra["version_id"])
    assert version is not None
    fields = [f.as_dict() for f in service.electronic_fields(version)]
    body = DocumentWrite.model_validate({"title": "Matrix document", "sections": SECTIONS, "fields": fields})
    service.save(session, version=version, data=body, actor_id=world.demo.user_ids["supplier_a"])
    info = BlobStore(world.extra["settings"].blob_path).write_bytes(PDF)
    attachment = ModelAttachment(
        version_id=version.id,
        filename="certificate.pdf",
        media_type="application/pdf",
        kind="certificate",
        description="matrix",
        size_bytes=info.size_bytes,
        sha256=info.sha256,
    )
    session.add(attachment)
    session.flush()
    world.extra["document_body"] = body.model_dump()
    world.extra["attachment_id"] = attachment.id


WORLD_SETUP = [_document_of_supplier_a]  # after the model entries (loaded in directory order)

PATH_TARGETS = {
    "attachment_id": PathTarget(lambda w, p: str(w.extra["attachment_id"]), PROJECT_MEMBERS - {"supplier_b"}),
}


def _upload(w: World, p: Persona) -> dict[str, Any]:
    return {
        "files": {"file": ("report.pdf", PDF, "application/pdf")},
        "data": {"kind": "report", "description": f"uploaded by {p.key}"},
    }


SAMPLES = {
    "documents_update": lambda w, p: {"json": w.extra["document_body"]},
    "documents_attachments_create": _upload,
}
