"""Compliance permissions and the visibility of ``{compliance_id}``: a result belongs to the organisation
of the equipment it judged (a supplier sees only its own). Reading results needs ``analysis:read``;
starting a check (``POST …/jobs`` with kind ``compliance``) needs ``analysis:run``."""

from __future__ import annotations

import uuid
from typing import Annotated

from fastapi import Depends
from sqlalchemy.orm import Session

from dmhub.auth.permissions import path_object
from dmhub.auth.roles import Permission
from dmhub.compliance.models import ComplianceResult
from dmhub.compliance.service import visible_result
from dmhub.core.deps import SessionDep
from dmhub.core.errors import NotFound
from dmhub.core.principal import Principal
from dmhub.projects.access import ProjectAccess, require

ComplianceReader = Annotated[ProjectAccess, Depends(require(Permission.ANALYSIS_READ))]


@path_object("compliance_id")
def _compliance_visible(
    session: Session, compliance_id: uuid.UUID, _principal: Principal, access: ProjectAccess | None
) -> bool:
    return visible_result(session, compliance_id, access) is not None


def readable_result(
    compliance_id: uuid.UUID, access: ComplianceReader, session: SessionDep
) -> ComplianceResult:
    row = visible_result(session, compliance_id, access)
    if row is None:
        raise NotFound("compliance result")
    return row


ReadableResult = Annotated[ComplianceResult, Depends(readable_result)]
