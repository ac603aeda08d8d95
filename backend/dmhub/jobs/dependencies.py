"""Job permissions as typed dependencies, and the visibility of ``{job_id}`` in paths: a job is visible
to the members of its project, and to a supplier only when its scope is the supplier's organisation."""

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
from dmhub.jobs import service
from dmhub.jobs.models import Job
from dmhub.projects.access import ProjectAccess, require

JobReader = Annotated[ProjectAccess, Depends(require(Permission.ANALYSIS_READ))]
JobStarter = Annotated[ProjectAccess, Depends(require(Permission.ANALYSIS_RUN))]


@path_object("job_id")
def _job_visible(
    session: Session, job_id: uuid.UUID, _principal: Principal, access: ProjectAccess | None
) -> bool:
    return service.visible(session, job_id, access) is not None


def _get(session: Session, job_id: uuid.UUID, access: ProjectAccess) -> Job:
    job = service.visible(session, job_id, access)
    if job is None:
        raise NotFound("job")
    return job


def readable_job(job_id: uuid.UUID, access: JobReader, session: SessionDep) -> Job:
    return _get(session, job_id, access)


def cancellable_job(job_id: uuid.UUID, access: JobStarter, session: SessionDep) -> Job:
    return _get(session, job_id, access)


ReadableJob = Annotated[Job, Depends(readable_job)]
CancellableJob = Annotated[Job, Depends(cancellable_job)]
