"""Compliance permissions and the visibility of ``{compliance_id}``: a result belongs to the organisation
of the equipment it judged (a supplier sees only its own). Reading results needs ``analysis:read``;
starting a check (``POST …/jobs`` with kind ``compliance``) needs ``analysis:run``."""

from __future__ import annotations

import uuid
from typing import Annotated

from fastapi import Depends

from dmhub.auth.roles import Permission
from dmhub.compliance.models import ComplianceResult
from dmhub.compliance.service import visible_result
from dmhub.core.deps import SessionDep
from dmhub.projects.access import ProjectAccess, found_or_404, require

ComplianceReader = Annotated[ProjectAccess, Depends(require(Permission.ANALYSIS_READ))]


def readable_result(
    compliance_id: uuid.UUID, access: ComplianceReader, session: SessionDep
) -> ComplianceResult:
    return found_or_404(visible_result(session, compliance_id, access), "compliance result")


ReadableResult = Annotated[ComplianceResult, Depends(readable_result)]
