"""Review permissions as typed dependencies, and the visibility of ``{comment_id}``: a comment is visible
exactly when its version is (its model's organisation, for a supplier; 404 otherwise, as for a comment
that does not exist).

A transition's permission depends on the action asked for (suppliers submit and withdraw with
``model:write``, reviewers decide with ``model:review``): the route requires ``review:write`` — taking part
in a review, which both roles hold and viewers and admins do not — and the service checks the action's
own permission (403)."""

from __future__ import annotations

import uuid
from typing import Annotated

from fastapi import Depends
from sqlalchemy.orm import Session

from dmhub.auth.roles import Permission
from dmhub.core.deps import SessionDep
from dmhub.disturbance_models.dependencies import visible_version
from dmhub.disturbance_models.models import DisturbanceModel, ModelVersion
from dmhub.projects.access import ProjectAccess, found_or_404, require, visible_path_object
from dmhub.reviews.models import ReviewComment

ReviewReader = Annotated[ProjectAccess, Depends(require(Permission.REVIEW_READ))]
ReviewWriter = Annotated[ProjectAccess, Depends(require(Permission.REVIEW_WRITE))]


@visible_path_object("comment_id")
def visible_comment(
    session: Session, comment_id: uuid.UUID, access: ProjectAccess | None
) -> tuple[ReviewComment, ModelVersion, DisturbanceModel] | None:
    comment = session.get(ReviewComment, comment_id)
    if comment is None:
        return None
    found = visible_version(session, comment.version_id, access)
    if found is None:
        return None
    version, model = found
    return comment, version, model


def writable_comment(
    comment_id: uuid.UUID, access: ReviewWriter, session: SessionDep
) -> tuple[ReviewComment, ModelVersion, DisturbanceModel]:
    return found_or_404(visible_comment(session, comment_id, access), "comment")


WritableComment = Annotated[tuple[ReviewComment, ModelVersion, DisturbanceModel], Depends(writable_comment)]
