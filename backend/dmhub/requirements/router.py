"""HTTP routes of requirement sets: reviewers create and edit them, every member reads them and evaluates
their envelopes on a grid (saved sets, or lines being edited)."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, Query, Request, Response

from dmhub.audit import service as audit
from dmhub.core.deps import SessionDep
from dmhub.core.i18n import language_of
from dmhub.core.paging import PageDep
from dmhub.disturbance_models.schemas import RequirementItem
from dmhub.figures import requirement_figure, to_json_dict
from dmhub.figures.localize import localize_figure
from dmhub.requirements import service
from dmhub.requirements.dependencies import (
    EditableRequirementSet,
    ReadableRequirementSet,
    RequirementReader,
    RequirementWriter,
)
from dmhub.requirements.schemas import (
    EnvelopeEvaluation,
    EnvelopePreview,
    GridSpec,
    RequirementSetCreate,
    RequirementSetPage,
    RequirementSetRead,
    RequirementSetUpdate,
)
from dmhub.science.envelope import EnvelopeLine

router = APIRouter(prefix="/projects/{project_id}", tags=["requirements"])


@router.get("/requirement-sets")
def requirements_list(
    access: RequirementReader,
    session: SessionDep,
    page: PageDep,
    item: Annotated[RequirementItem | None, Query(description="only this requirement item")] = None,
) -> RequirementSetPage:
    """The project's requirement sets (envelopes per requirement item), oldest first."""
    rows, total = service.list_sets(session=session, project_id=access.project.id, page=page, item=item)
    return RequirementSetPage.of([service.read(r) for r in rows], total=total, **page.model_dump())


@router.post("/requirement-sets", status_code=201)
def requirements_create(
    body: RequirementSetCreate, access: RequirementWriter, session: SessionDep
) -> RequirementSetRead:
    """A requirement set: envelope lines per axis for one requirement item. Each line, axis and segment
    is checked (a bad one answers 422 naming ``["body", "lines", i, "axes", j, "segments", k, field]``)."""
    row = service.create(
        session=session, project_id=access.project.id, data=body, actor_id=access.principal.user.id
    )
    audit.record(
        session,
        access.principal,
        "requirement_set.created",
        row,
        details={"name": row.name, "item": row.item},
    )
    return service.read(row)


@router.post("/envelopes/evaluate")
def requirements_preview(
    request: Request, body: EnvelopePreview, _access: RequirementReader
) -> EnvelopeEvaluation:
    """Envelope values of lines being edited (not saved) on a grid, with their vertices and joins, for the
    editor's live plot; with ``figure: true`` also the requirement figure the editor draws."""
    lines = service.parse_lines(body.lines)
    out = service.evaluate(lines, body, where="body")
    if body.figure:
        figure = to_json_dict(requirement_figure(lines))
        out.figure = localize_figure(figure, language_of(request.headers))  # Accept-Language
    return out


@router.get("/requirement-sets/{requirement_set_id}")
def requirements_get(row: ReadableRequirementSet) -> RequirementSetRead:
    """One requirement set with its envelopes."""
    return service.read(row)


@router.get("/requirement-sets/{requirement_set_id}/envelope")
def requirements_envelope(
    row: ReadableRequirementSet, grid: Annotated[GridSpec, Query()]
) -> EnvelopeEvaluation:
    """The set's envelopes on a grid: ``n_points`` log- or linearly spaced in [f_min_hz, f_max_hz] (default
    the band), or the bins k·Δf with ``delta_f_hz``; null outside the band."""
    return service.evaluate([EnvelopeLine.from_dict(d) for d in row.lines], grid)


@router.patch("/requirement-sets/{requirement_set_id}")
def requirements_update(
    body: RequirementSetUpdate, row: EditableRequirementSet, access: RequirementWriter, session: SessionDep
) -> RequirementSetRead:
    """Edit a set. Compliance results keep the snapshot of the requirement they were judged against."""
    row = service.update(session=session, row=row, data=body)
    audit.record(
        session,
        access.principal,
        "requirement_set.updated",
        row,
        details={"fields": sorted(body.model_fields_set)},
    )
    return service.read(row)


@router.delete("/requirement-sets/{requirement_set_id}", status_code=204)
def requirements_delete(
    row: EditableRequirementSet, access: RequirementWriter, session: SessionDep
) -> Response:
    """Delete a requirement set."""
    audit.record(session, access.principal, "requirement_set.deleted", row, details={"name": row.name})
    session.delete(row)
    session.flush()
    return Response(status_code=204)
