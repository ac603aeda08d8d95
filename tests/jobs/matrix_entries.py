"""The jobs routes in the permission matrix (tests/auth/matrix.py): a finished job of supplier A's
organisation (so its event stream ends at once and cancelling it is a no-op), and a start request of a
test kind that any member allowed to run analyses can make."""

from __future__ import annotations

import uuid
from typing import Any

from sqlalchemy.orm import Session

from dmhub.core.sqltypes import utcnow
from dmhub.jobs.models import Job
from tests.auth.matrix import PROJECT_MEMBERS, PathTarget, Persona, World
from tests.jobs import kinds  # noqa: F401  (registers test.count, used by the sample request)


def _finished_job_of_supplier_a(session: Session, world: World) -> None:
    now = utcnow()
    job = Job(
        id=uuid.uuid4(),
        kind="test.count",
        params={"steps": 1},
        inputs=[],
        project_id=world.demo.project_id,
        organisation_id=world.demo.organisation_ids["supplier_a"],
        status="succeeded",
        progress=1.0,
        progress_message="done",
        cancel_requested=False,
        attempts=1,
        max_attempts=3,
        created_at=now,
        enqueued_at=now,
        started_at=now,
        finished_at=now,
        history=[],
        result={"summary": {"count": 1}, "blobs": []},
        request_sha256="0" * 64,
        software_version="matrix",
    )
    session.add(job)
    session.flush()
    world.extra["job_id"] = job.id


WORLD_SETUP = [_finished_job_of_supplier_a]

PATH_TARGETS = {
    # supplier A's job: the other supplier may not see another organisation's jobs.
    "job_id": PathTarget(lambda w, p: str(w.extra["job_id"]), PROJECT_MEMBERS - {"supplier_b"}),
}


def _start(w: World, p: Persona) -> dict[str, Any]:
    return {"json": {"kind": "test.count", "params": {"steps": 1}}}


SAMPLES = {"jobs_create": _start}
