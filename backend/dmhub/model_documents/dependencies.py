"""Permissions of the description-document routes and the visibility of ``{attachment_id}``.

A document and its attachments are seen by whoever sees their version (a supplier: its own
organisation's models only; 404 otherwise, as for one that does not exist) and changed by
``model:write`` (the model's supplier) while the version is a draft (409 otherwise, after the permission
check: :func:`dmhub.disturbance_models.lifecycle.ensure_editable`).
"""

from __future__ import annotations

import uuid
from typing import Annotated

from fastapi import Depends
from sqlalchemy.orm import Session

from dmhub.auth.roles import Permission
from dmhub.core.deps import SessionDep
from dmhub.core.errors import NotFound
from dmhub.disturbance_models.dependencies import visible_version
from dmhub.disturbance_models.models import DisturbanceModel, ModelVersion
from dmhub.model_documents.models import ModelAttachment
from dmhub.projects.access import ProjectAccess, require, visible_path_object

DocumentReader = Annotated[ProjectAccess, Depends(require(Permission.DOCUMENT_READ))]
DocumentWriter = Annotated[ProjectAccess, Depends(require(Permission.MODEL_WRITE))]


@visible_path_object("attachment_id")
def visible_attachment(
    session: Session, attachment_id: uuid.UUID, access: ProjectAccess | None
) -> ModelAttachment | None:
    """The attachment, if the caller may see its version."""
    if access is None:
        return None
    attachment = session.get(ModelAttachment, attachment_id)
    if attachment is None or visible_version(session, attachment.version_id, access) is None:
        return None
    return attachment


def _version(
    session: Session, model_id: uuid.UUID, version_id: uuid.UUID, access: ProjectAccess
) -> tuple[ModelVersion, DisturbanceModel]:
    found = visible_version(session, version_id, access)
    if found is None or found[0].model_id != model_id:
        raise NotFound("version")
    return found


def readable_document_version(
    model_id: uuid.UUID, version_id: uuid.UUID, access: DocumentReader, session: SessionDep
) -> tuple[ModelVersion, DisturbanceModel]:
    return _version(session, model_id, version_id, access)


def writable_document_version(
    model_id: uuid.UUID, version_id: uuid.UUID, access: DocumentWriter, session: SessionDep
) -> tuple[ModelVersion, DisturbanceModel]:
    """The version, for a caller with ``model:write`` (whether it is still a draft is the route's check)."""
    return _version(session, model_id, version_id, access)


def _attachment_of(
    session: Session, attachment_id: uuid.UUID, version: ModelVersion, access: ProjectAccess
) -> ModelAttachment:
    attachment = visible_attachment(session, attachment_id, access)
    if attachment is None or attachment.version_id != version.id:
        raise NotFound("attachment")
    return attachment


def readable_attachment(
    attachment_id: uuid.UUID,
    found: Annotated[tuple[ModelVersion, DisturbanceModel], Depends(readable_document_version)],
    access: DocumentReader,
    session: SessionDep,
) -> ModelAttachment:
    return _attachment_of(session, attachment_id, found[0], access)


def writable_attachment(
    attachment_id: uuid.UUID,
    found: Annotated[tuple[ModelVersion, DisturbanceModel], Depends(writable_document_version)],
    access: DocumentWriter,
    session: SessionDep,
) -> ModelAttachment:
    return _attachment_of(session, attachment_id, found[0], access)


ReadableDocumentVersion = Annotated[tuple[ModelVersion, DisturbanceModel], Depends(readable_document_version)]
WritableDocumentVersion = Annotated[tuple[ModelVersion, DisturbanceModel], Depends(writable_document_version)]
ReadableAttachment = Annotated[ModelAttachment, Depends(readable_attachment)]
WritableAttachment = Annotated[ModelAttachment, Depends(writable_attachment)]
