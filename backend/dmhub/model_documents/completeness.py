"""Is a version's description document complete enough to submit? (§9.1 B; issue 9)

:func:`missing` lists what is missing as ``{"loc": [...], "msg": ...}`` items (empty when complete); the
submit transition refuses with that list.
"""

from __future__ import annotations

from typing import Any

from sqlalchemy import select
from sqlalchemy.orm import Session

from dmhub.disturbance_models.models import ModelVersion
from dmhub.model_documents.models import ModelDocument

SECTIONS: tuple[str, ...] = ("overview", "requirements", "representation", "usage")


def missing(session: Session, version: ModelVersion) -> list[dict[str, Any]]:
    doc = session.scalar(select(ModelDocument).where(ModelDocument.version_id == version.id))
    if doc is None:
        return [{"loc": ["document"], "msg": "the version has no description document yet"}]
    out: list[dict[str, Any]] = []
    for name in SECTIONS:
        if not str((doc.sections or {}).get(name) or "").strip():
            out.append({"loc": ["document", "sections", name], "msg": "this section is empty"})
    return out
