"""Permissions of the results API and the visibility of ``{analysis_id}`` in paths: an analysis belongs to
its equipment's organisation, so a supplier sees only its own (404 otherwise, as for one that does not
exist)."""

from __future__ import annotations

import uuid
from typing import Annotated

from fastapi import Depends

from dmhub.auth.roles import Permission
from dmhub.core.deps import SessionDep
from dmhub.jobs.results import visible_rows
from dmhub.projects.access import ProjectAccess, found_or_404, require

from .models import Analysis

AnalysisReader = Annotated[ProjectAccess, Depends(require(Permission.ANALYSIS_READ))]

#: ``visible_analysis(session, analysis_id, access)``: the analysis when the caller may see it, else None.
visible_analysis = visible_rows("analysis_id", Analysis)


def readable_analysis(analysis_id: uuid.UUID, access: AnalysisReader, session: SessionDep) -> Analysis:
    return found_or_404(visible_analysis(session, analysis_id, access), "analysis")


ReadableAnalysis = Annotated[Analysis, Depends(readable_analysis)]
