"""Permissions of the results API and the visibility of ``{analysis_id}`` in paths: an analysis belongs to
its equipment's organisation, so a supplier sees only its own (404 otherwise, as for one that does not
exist)."""

from __future__ import annotations

import uuid
from typing import Annotated

from fastapi import Depends
from sqlalchemy.orm import Session

from dmhub.auth.permissions import path_object
from dmhub.auth.roles import Permission
from dmhub.core.deps import SessionDep
from dmhub.core.errors import NotFound
from dmhub.core.principal import Principal
from dmhub.jobs.results import visible_row
from dmhub.projects.access import ProjectAccess, require

from .models import Analysis

AnalysisReader = Annotated[ProjectAccess, Depends(require(Permission.ANALYSIS_READ))]


def visible_analysis(
    session: Session, analysis_id: uuid.UUID, access: ProjectAccess | None
) -> Analysis | None:
    return visible_row(session, Analysis, analysis_id, access)


@path_object("analysis_id")
def _analysis_visible(
    session: Session, analysis_id: uuid.UUID, _principal: Principal, access: ProjectAccess | None
) -> bool:
    return visible_analysis(session, analysis_id, access) is not None


def readable_analysis(analysis_id: uuid.UUID, access: AnalysisReader, session: SessionDep) -> Analysis:
    analysis = visible_analysis(session, analysis_id, access)
    if analysis is None:
        raise NotFound("analysis")
    return analysis


ReadableAnalysis = Annotated[Analysis, Depends(readable_analysis)]
