"""HTTP routes of the review workflow: transitions and the decision record, a model's history, the inbox,
comment threads, the diff of two versions (and its overlay figure), and the approved versions of an
equipment for analysis pipelines. See :mod:`dmhub.disturbance_models.lifecycle` for the states."""

from __future__ import annotations

import uuid
from typing import Annotated, Any

from fastapi import APIRouter, Query, Request

from dmhub.core.bounds import MAX_FREQUENCY_HZ
from dmhub.core.deps import SessionDep
from dmhub.core.errors import ProblemError
from dmhub.core.i18n import LangQuery, language_of
from dmhub.core.paging import PageDep
from dmhub.disturbance_models import lifecycle
from dmhub.disturbance_models import service as models_service
from dmhub.disturbance_models.dependencies import (
    EditableModel,
    FMaxQuery,
    FMinQuery,
    ModelReader,
    ModelWriter,
    ReadableModel,
    ReadableVersion,
    SpeedQuery,
    visible_version,
)
from dmhub.disturbance_models.models import DisturbanceModel, ModelVersion
from dmhub.disturbance_models.schemas import RequirementItem, VersionRead
from dmhub.equipment.dependencies import ReadableEquipment
from dmhub.figures.diff import AxisPair, VersionAxis, as_version_axis, version_diff_figure
from dmhub.figures.localize import localize_figure
from dmhub.figures.serialize import to_json_dict
from dmhub.reviews import approval, comments, continuation, diff, service
from dmhub.reviews.dependencies import ReviewReader, ReviewWriter, WritableComment
from dmhub.reviews.models import ReviewComment, VersionTransition
from dmhub.reviews.schemas import (
    AnchorRead,
    ApprovalPreflight,
    ApprovedVersionPage,
    ApprovedVersionRead,
    CommentCreate,
    CommentUpdate,
    HistoryEventRead,
    HistoryPage,
    InboxItem,
    InboxRead,
    ReviewCommentRead,
    ReviewThreadPage,
    ReviewThreadRead,
    TransitionPage,
    TransitionRead,
    TransitionRequest,
    UserRef,
    VerdictRead,
    VersionDiff,
)

router = APIRouter(prefix="/projects/{project_id}", tags=["reviews"])
VERSION = "/models/{model_id}/versions/{version_id}"


def _model_of(session: SessionDep, version: ModelVersion) -> DisturbanceModel:
    model = models_service.get_model(session=session, model_id=version.model_id)
    assert model is not None
    return model


def _user(users: dict[uuid.UUID, Any], user_id: uuid.UUID | None) -> UserRef | None:
    user = users.get(user_id) if user_id is not None else None
    return UserRef(id=user.id, display_name=user.display_name) if user is not None else None


# --- transitions -----------------------------------------------------------------------------------------


@router.post(f"{VERSION}/transitions")
def reviews_transition(
    body: TransitionRequest, version: ReadableVersion, access: ReviewWriter, session: SessionDep
) -> VersionRead:
    """Move the version on (see the states in the README): suppliers ``submit`` (the description document
    must be complete: 409 listing what is missing) and ``withdraw``; reviewers ``start_review``, ``approve``
    (supersedes the previously approved version of the same equipment and item) and ``request_changes``.
    ``reason`` is required for approve, request_changes and withdraw. A role without the action's
    permission gets 403; an action that does not apply in the current state 409 with ``state`` and
    ``allowed_actions``. Approving a version whose latest compliance verdict is fail or not assessable
    (see ``…/approval-preflight``) needs ``acknowledge_verdict=true``: without it 409 with ``verdict``
    and ``results``."""
    service.apply_transition(
        session=session,
        version=version,
        model=_model_of(session, version),
        action=body.action,
        actor=access.principal,
        reason=body.reason,
        access=access,
        acknowledge_verdict=body.acknowledge_verdict,
    )
    return models_service.version_read(version, lifecycle.allowed_actions(version.state, access.permissions))


@router.get(f"{VERSION}/approval-preflight")
def reviews_approval_preflight(
    version: ReadableVersion, _access: ReviewReader, session: SessionDep
) -> ApprovalPreflight:
    """What a reviewer must see before approving: the version's latest compliance verdict per requirement
    set (worst first), the worst of them (null: never checked) and whether ``approve`` needs
    ``acknowledge_verdict=true`` (fail or not assessable)."""
    verdicts = approval.latest_verdicts(session, version)
    worst = approval.worst(verdicts)
    return ApprovalPreflight(
        verdict=worst,  # type: ignore[arg-type]
        needs_acknowledgement=worst in approval.NEEDS_ACKNOWLEDGEMENT,
        results=[
            VerdictRead(
                compliance_id=v.compliance_id,
                requirement_set_id=v.requirement_set_id,
                requirement_name=v.requirement_name,
                verdict=v.verdict,  # type: ignore[arg-type]
                created_at=v.created_at,
            )
            for v in verdicts
        ],
    )


@router.post(f"{VERSION}/new-draft", status_code=201)
def reviews_new_draft(
    version: ReadableVersion, model: EditableModel, access: ModelWriter, session: SessionDep
) -> VersionRead:
    """Start a new draft from this version (its review over: changes requested, withdrawn, approved or
    superseded): the model's next version with the same content, a copy of the description document and
    of every attachment, and ``provenance.continued_from``; the old version is unchanged. 409 for a
    version still in draft or under review, or one already continued (``continued_in``)."""
    draft = continuation.new_draft(session=session, version=version, model=model, actor=access.principal)
    return models_service.version_read(draft, lifecycle.allowed_actions(draft.state, access.permissions))


def _transition_read(t: VersionTransition, users: dict[uuid.UUID, Any]) -> TransitionRead:
    return TransitionRead(
        id=t.id,
        version_id=t.version_id,
        action=t.action,
        from_state=t.from_state,
        to_state=t.to_state,
        reason=t.reason,
        details=t.details or {},
        actor=_user(users, t.actor_id),
        created_at=t.created_at,
    )


@router.get(f"{VERSION}/transitions")
def reviews_transitions_list(
    version: ReadableVersion, _access: ReviewReader, session: SessionDep, page: PageDep
) -> TransitionPage:
    """The version's decision record: every state change, oldest first, with actor and reason."""
    rows = service.list_transitions(session=session, version=version)
    users = service.user_refs(session, (t.actor_id for t in rows))
    return TransitionPage.from_list([_transition_read(t, users) for t in rows], page)


@router.get("/models/{model_id}/history")
def reviews_history(
    model: ReadableModel, _access: ReviewReader, session: SessionDep, page: PageDep
) -> HistoryPage:
    """The model's history, oldest first: created, versions created, document edits, transitions with their
    reasons, comments and resolved threads."""
    events = service.history(session=session, model=model)
    users = service.user_refs(session, (e.actor_id for e in events))
    return HistoryPage.from_list(
        [
            HistoryEventRead(
                at=e.at,
                event=e.event,
                version_number=e.version_number,
                actor=_user(users, e.actor_id),
                details=e.details,
            )
            for e in events
        ],
        page,
    )


@router.get("/equipment/{equipment_id}/approved-models")
def reviews_approved_models(
    equipment: ReadableEquipment,
    _access: ModelReader,
    session: SessionDep,
    page: PageDep,
    item: Annotated[RequirementItem | None, Query(description="only this requirement item")] = None,
) -> ApprovedVersionPage:
    """The current approved version of each disturbance model of the equipment (at most one per
    requirement item) — what analysis pipelines fetch (a ``read`` API token is enough)."""
    return ApprovedVersionPage.from_list(
        [
            ApprovedVersionRead(
                **models_service.version_read(v).model_dump(),
                model_name=m.name,
                item=m.item,  # type: ignore[arg-type]
                equipment_id=m.equipment_id,
            )
            for v, m in service.approved_versions(session=session, equipment=equipment, item=item)
        ],
        page,
    )


# --- inbox -----------------------------------------------------------------------------------------------


@router.get("/inbox")
def reviews_inbox(access: ModelReader, session: SessionDep) -> InboxRead:
    """What waits for the caller: reviewers the versions submitted or in review; suppliers their
    organisation's versions sent back (not yet continued in a newer version) and those waiting for a
    decision. Viewers and admins have nothing to act on (empty lists)."""
    boxes = service.inbox(session=session, access=access)

    def item(e: service.InboxEntry) -> InboxItem:
        return InboxItem(
            model_id=e.model.id,
            model_name=e.model.name,
            item=e.model.item,
            equipment_id=e.equipment.id,
            equipment_name=e.equipment.name,
            version_id=e.version.id,
            number=e.version.number,
            state=e.version.state,
            state_changed_at=e.version.state_changed_at,
            open_threads=e.open_threads,
        )

    return InboxRead(**{box: [item(e) for e in entries] for box, entries in boxes.items()})


# --- comments --------------------------------------------------------------------------------------------


def _comment_read(c: ReviewComment, users: dict[uuid.UUID, Any]) -> ReviewCommentRead:
    return ReviewCommentRead(
        id=c.id,
        version_id=c.version_id,
        parent_id=c.parent_id,
        body=c.body,
        anchor=AnchorRead.model_validate(c.anchor) if c.anchor else None,
        author=_user(users, c.author_id),
        created_at=c.created_at,
        updated_at=c.updated_at,
        resolved_at=c.resolved_at,
        resolved_by=_user(users, c.resolved_by_id),
    )


def _thread_read(
    root: ReviewComment, replies: list[ReviewComment], users: dict[uuid.UUID, Any]
) -> ReviewThreadRead:
    return ReviewThreadRead(
        **_comment_read(root, users).model_dump(), replies=[_comment_read(r, users) for r in replies]
    )


@router.get(f"{VERSION}/comments")
def reviews_comments_list(
    version: ReadableVersion, _access: ReviewReader, session: SessionDep, page: PageDep
) -> ReviewThreadPage:
    """The version's comment threads, oldest first, each with its replies."""
    threads = comments.list_threads(session=session, version=version)
    users = service.user_refs(session, comments.authors(threads))
    return ReviewThreadPage.from_list([_thread_read(root, replies, users) for root, replies in threads], page)


@router.post(f"{VERSION}/comments", status_code=201)
def reviews_comments_create(
    body: CommentCreate, version: ReadableVersion, access: ReviewWriter, session: SessionDep
) -> ReviewCommentRead:
    """A new thread (optionally anchored: an axis of the version, a frequency range, a line, a section of
    the document) or, with ``parent_id``, a reply. 409 once the version's review is over."""
    comment = comments.create(
        session=session, version=version, model=_model_of(session, version), data=body, actor=access.principal
    )
    return _comment_read(comment, service.user_refs(session, [comment.author_id]))


@router.patch("/comments/{comment_id}")
def reviews_comments_update(
    body: CommentUpdate, found: WritableComment, access: ReviewWriter, session: SessionDep
) -> ReviewCommentRead:
    """Edit a comment's text (its author only; 403 for anyone else)."""
    comment, version, model = found
    comments.update(
        session=session, comment=comment, version=version, model=model, body=body.body, actor=access.principal
    )
    return _comment_read(comment, service.user_refs(session, [comment.author_id, comment.resolved_by_id]))


def _resolution(
    found: WritableComment, access: ReviewWriter, session: SessionDep, resolved: bool
) -> ReviewThreadRead:
    comment, version, model = found
    comments.set_resolved(
        session=session,
        comment=comment,
        version=version,
        model=model,
        resolved=resolved,
        actor=access.principal,
    )
    replies = comments.replies_of(session, comment)
    users = service.user_refs(session, comments.authors([(comment, replies)]))
    return _thread_read(comment, replies, users)


@router.post("/comments/{comment_id}/resolve")
def reviews_comments_resolve(
    found: WritableComment, access: ReviewWriter, session: SessionDep
) -> ReviewThreadRead:
    """Resolve a thread (at its first comment; resolving a resolved thread changes nothing)."""
    return _resolution(found, access, session, True)


@router.post("/comments/{comment_id}/reopen")
def reviews_comments_reopen(
    found: WritableComment, access: ReviewWriter, session: SessionDep
) -> ReviewThreadRead:
    """Reopen a resolved thread (at its first comment; reopening an open thread changes nothing)."""
    return _resolution(found, access, session, False)


# --- diff ------------------------------------------------------------------------------------------------

Against = Annotated[uuid.UUID, Query(description="the other version of the same model (the older side)")]


def _other(
    session: SessionDep, access: ModelReader, version: ModelVersion, against: uuid.UUID
) -> ModelVersion:
    found = visible_version(session, against, access)
    if found is None or found[0].model_id != version.model_id:
        raise ProblemError(
            422,
            f"against: there is no version {against} of this model",
            errors=[{"loc": ["query", "against"], "msg": "not a version of this model"}],
        )
    return found[0]


@router.get(f"{VERSION}/diff")
def reviews_diff(
    version: ReadableVersion, access: ModelReader, session: SessionDep, against: Against
) -> VersionDiff:
    """What changed from version ``against`` to this one: conditions, each axis (scalar fields, line
    tables matched by frequency, other arrays) and the description document's text (unified diffs)."""
    other = _other(session, access, version, against)
    return diff.diff_versions(session, other, version)


LINE_KINDS = frozenset({"line_spectrum", "sine_series", "fourier_series", "harmonic_model"})


def _overlay_axis(
    version: ModelVersion,
    rep: dict[str, Any],
    *,
    f_min_hz: float,
    f_max_hz: float,
    delta_f_hz: float,
    speed_rpm: float | None,
    skipped: list[dict[str, Any]],
) -> VersionAxis | None:
    axis = str(rep.get("axis"))
    quantity = "line_rms" if rep.get("kind") in LINE_KINDS else "narrowband_rms"
    try:
        evaluation = models_service.evaluate_spectrum(
            version,
            quantity=quantity,
            f_min_hz=f_min_hz,
            f_max_hz=f_max_hz,
            delta_f_hz=delta_f_hz,
            speed_rpm=speed_rpm,
            axes=[axis],
        )
    except ProblemError as exc:
        if any(e["loc"][-1] in ("speed_rpm", "f_min_hz", "f_max_hz", "delta_f_hz") for e in exc.errors or []):
            raise
        skipped.append({"axis": axis, "version": version.number, "reason": exc.detail})
        return None
    (a,) = evaluation.axes
    return as_version_axis(
        "lines" if a.basis == "lines" else "bins",
        a.freq_hz,
        [float("nan") if v is None else v for v in a.value],
        a.unit,
        a.labels or None,
    )


@router.get(f"{VERSION}/diff/figure")
def reviews_diff_figure(
    request: Request,
    version: ReadableVersion,
    access: ModelReader,
    session: SessionDep,
    against: Against,
    f_min_hz: FMinQuery = 0.0,
    f_max_hz: FMaxQuery = 1000.0,
    delta_f_hz: Annotated[
        float, Query(gt=0, le=MAX_FREQUENCY_HZ, description="bin width of the narrowband RMS [Hz]")
    ] = 1.0,
    speed_rpm: SpeedQuery = None,
    max_points: Annotated[int, Query(ge=16, le=20000)] = 2000,
    lang: LangQuery = None,
) -> dict[str, object]:
    """Both versions overlaid, one row per axis: line tables as stems (rms), continuous spectra as the
    narrowband RMS per bin of ``delta_f_hz`` — the older version grey, the newer in colour. Axes that
    cannot be drawn as a spectrum (statistics, waveforms without one) are listed in
    ``layout.meta.not_drawn``."""
    other = _other(session, access, version, against)
    model = _model_of(session, version)
    skipped: list[dict[str, Any]] = []

    def evaluated(v: ModelVersion) -> dict[str, VersionAxis | None]:
        return {
            str(r.get("axis")): _overlay_axis(
                v,
                r,
                f_min_hz=f_min_hz,
                f_max_hz=f_max_hz,
                delta_f_hz=delta_f_hz,
                speed_rpm=speed_rpm,
                skipped=skipped,
            )
            for r in v.representations
        }

    old, new = evaluated(other), evaluated(version)
    pairs = [
        AxisPair(axis=a, old=old.get(a), new=new.get(a))
        for a in dict.fromkeys([*new, *old])
        if old.get(a) is not None or new.get(a) is not None
    ]
    if not pairs:
        raise ProblemError(
            422,
            "no axis of either version can be drawn as a spectrum or lines: "
            + "; ".join(f"v{s['version']} {s['axis']}: {s['reason']}" for s in skipped),
        )
    fig = version_diff_figure(
        pairs,
        from_name=f"v{other.number}",
        to_name=f"v{version.number}",
        delta_f_hz=delta_f_hz,
        max_points=max_points,
        title=f"{model.name}: v{other.number} → v{version.number}",
        extra_meta={
            "from_version_id": str(other.id),
            "to_version_id": str(version.id),
            "speed_rpm": speed_rpm,
            "not_drawn": skipped,
        },
    )
    return localize_figure(to_json_dict(fig), language_of(request.headers, lang))
