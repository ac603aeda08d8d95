"""Start a new draft from a version whose review is over ("changes requested" → continue in a new draft).

The new draft is the model's next version with the old version's content (conditions, representations,
variation, cross spectra, notes), its provenance plus ``continued_from`` {version_id, number}, a copy of
its description document (title, the four sections, the field definitions — when it has a stored one)
and a copy of every attachment row (the blobs are content-addressed and shared: nothing is copied in the
store). The old version is not touched: its state, document, attachments and comment threads stay as they
were. A version is continued once: a second request answers 409 naming the draft that continues it.
"""

from __future__ import annotations

import copy
import uuid
from typing import Any

import sqlalchemy as sa
from sqlalchemy.orm import Session

from dmhub.audit import service as audit
from dmhub.core.errors import ProblemError
from dmhub.core.principal import Principal
from dmhub.core.sqltypes import utcnow
from dmhub.disturbance_models import lifecycle
from dmhub.disturbance_models import service as models_service
from dmhub.disturbance_models.models import DisturbanceModel, ModelVersion
from dmhub.model_documents.models import ModelAttachment, ModelDocument


def continuation_of(session: Session, version: ModelVersion) -> ModelVersion | None:
    """The newer version of the model that was started from ``version``, if any."""
    newer = session.scalars(
        sa.select(ModelVersion)
        .where(ModelVersion.model_id == version.model_id, ModelVersion.number > version.number)
        .order_by(ModelVersion.number)
    ).all()
    for v in newer:
        source = (v.provenance or {}).get("continued_from") or {}
        if isinstance(source, dict) and source.get("version_id") == str(version.id):
            return v
    return None


def new_draft(
    *, session: Session, version: ModelVersion, model: DisturbanceModel, actor: Principal
) -> ModelVersion:
    """The new draft continuing ``version`` (see the module); 409 unless its review is over or when it
    was already continued."""
    lifecycle.ensure_continuable(version)
    existing = continuation_of(session, version)
    if existing is not None:
        raise ProblemError(
            409,
            f"version {version.number} is already continued in version {existing.number} "
            f"({existing.state.replace('_', ' ')}): work on that one",
            extra={
                "state": version.state,
                "continued_in": str(existing.id),
                "continued_in_number": existing.number,
            },
        )
    provenance: dict[str, Any] = copy.deepcopy(dict(version.provenance or {}))
    provenance["continued_from"] = {"version_id": str(version.id), "number": version.number}
    draft = models_service.create_version(
        session=session,
        model=model,
        new=models_service.NewVersion(
            representations=copy.deepcopy(list(version.representations)),
            conditions=copy.deepcopy(dict(version.conditions)),
            variation=copy.deepcopy(version.variation),
            provenance=provenance,
            notes=version.notes,
            cross_spectra=copy.deepcopy(version.cross_spectra),
        ),
        actor_id=actor.user.id,
    )
    now = utcnow()
    document = session.scalar(sa.select(ModelDocument).where(ModelDocument.version_id == version.id))
    if document is not None:
        session.add(
            ModelDocument(
                id=uuid.uuid4(),
                version_id=draft.id,
                title=document.title,
                sections=copy.deepcopy(dict(document.sections)),
                fields=copy.deepcopy(list(document.fields)),
                updated_by_id=actor.user.id,
                created_at=now,
                updated_at=now,
            )
        )
    attachments = session.scalars(
        sa.select(ModelAttachment)
        .where(ModelAttachment.version_id == version.id)
        .order_by(ModelAttachment.created_at, ModelAttachment.id)
    ).all()
    for a in attachments:
        session.add(
            ModelAttachment(
                id=uuid.uuid4(),
                version_id=draft.id,
                filename=a.filename,
                media_type=a.media_type,
                kind=a.kind,
                description=a.description,
                size_bytes=a.size_bytes,
                sha256=a.sha256,
                uploaded_by_id=a.uploaded_by_id,
                created_at=a.created_at,
            )
        )
    session.flush()
    audit.record(
        session,
        actor,
        "model_version.created",
        draft,
        project_id=model.project_id,
        details={
            "model_id": str(model.id),
            "number": draft.number,
            "method": provenance.get("method"),
            "content_sha256": draft.content_sha256,
            "continued_from": provenance["continued_from"],
            "document_copied": document is not None,
            "attachments_copied": len(attachments),
        },
    )
    return draft
