"""Requests and responses of the review API: transitions and the decision record, a model's history, the
inbox, comment threads with anchors, version diffs and the approved versions pipelines fetch."""

from __future__ import annotations

import uuid
from datetime import datetime
from typing import Annotated, Any, Literal, get_args

from pydantic import BaseModel, ConfigDict, Field, field_validator

from dmhub.core.paging import Page
from dmhub.disturbance_models.lifecycle import MAX_REASON_CHARS
from dmhub.disturbance_models.schemas import RequirementItem, VersionRead

TransitionAction = Literal["submit", "start_review", "approve", "request_changes", "withdraw"]
AnchorKind = Literal["axis", "frequency_range", "line", "section", "figure"]
#: The figures of a version's page a comment can point into (``figure`` anchors): the line stems, the
#: continuous spectra, the speed spectra and the speed map (the heatmap of the measured rows).
FigureName = Literal["lines", "spectrum", "speed", "speed_map"]
FIGURE_NAMES: tuple[str, ...] = get_args(FigureName)
DocumentSection = Literal["overview", "requirements", "representation", "usage"]
DOCUMENT_SECTIONS: tuple[str, ...] = get_args(DocumentSection)
MAX_COMMENT_CHARS = 20_000


class _Body(BaseModel):
    model_config = ConfigDict(extra="forbid")


class UserRef(BaseModel):
    id: uuid.UUID
    display_name: str


# --- transitions -----------------------------------------------------------------------------------------


class TransitionRequest(_Body):
    """Move the version on: suppliers ``submit`` / ``withdraw``, reviewers ``start_review`` / ``approve`` /
    ``request_changes``. ``reason`` is the decision record, required (non-blank) for approve, request_changes
    and withdraw."""

    action: TransitionAction
    reason: str = Field(default="", max_length=MAX_REASON_CHARS, description="why (the decision record)")
    acknowledge_verdict: bool = Field(
        default=False,
        description="approve only: the reviewer has seen that the latest compliance verdict of the version "
        "is fail or not assessable (without it such an approval answers 409 naming the verdict; "
        "see the approval preflight)",
    )


class TransitionRead(BaseModel):
    id: uuid.UUID
    version_id: uuid.UUID
    action: str = Field(description="the action, or supersede (the system, when another version is approved)")
    from_state: str
    to_state: str
    reason: str
    details: dict[str, Any] = Field(
        description="e.g. supersedes (ids) on approve, superseded_by on supersede"
    )
    actor: UserRef | None = Field(description="who decided (null: the system or a deleted account)")
    created_at: datetime


class HistoryEventRead(BaseModel):
    at: datetime
    event: str = Field(
        description="model_created, version_created, document_edited, attachment_<verb>, a transition "
        "action (submit, start_review, approve, request_changes, withdraw, supersede), comment, reply, "
        "thread_resolved"
    )
    version_number: int | None
    actor: UserRef | None
    details: dict[str, Any]


class ApprovedVersionRead(VersionRead):
    """A current approved version with the model it belongs to (what analysis pipelines fetch)."""

    model_name: str
    item: RequirementItem
    equipment_id: uuid.UUID


# --- inbox -----------------------------------------------------------------------------------------------


class InboxItem(BaseModel):
    model_id: uuid.UUID
    model_name: str
    item: str
    equipment_id: uuid.UUID
    equipment_name: str
    version_id: uuid.UUID
    number: int
    state: str
    state_changed_at: datetime | None
    open_threads: int = Field(description="comment threads not resolved yet")


class InboxRead(BaseModel):
    awaiting_review: list[InboxItem] = Field(description="submitted and in review (reviewers)")
    sent_back: list[InboxItem] = Field(
        description="changes requested and not yet continued in a newer version (the supplier's organisation)"
    )
    submitted: list[InboxItem] = Field(
        description="the supplier organisation's versions waiting for a decision"
    )


# --- comments --------------------------------------------------------------------------------------------


def _not_blank(value: str) -> str:
    if not value.strip():
        raise ValueError("must not be blank")
    return value


class AnchorIn(_Body):
    """Where a comment points: ``axis`` {axis}; ``frequency_range`` {f_min_hz, f_max_hz, axis?};
    ``line`` {axis, freq_hz}; ``section`` {section: overview | requirements | representation | usage};
    ``figure`` {figure: lines | spectrum | speed | speed_map, axis, freq_hz} — a point clicked in one of
    the version's figures."""

    kind: AnchorKind
    figure: FigureName | None = Field(default=None, description="figure anchors: the figure clicked")
    axis: str | None = Field(default=None, min_length=1, max_length=32)
    f_min_hz: float | None = Field(default=None, description="[Hz], ≥ 0")
    f_max_hz: float | None = Field(default=None, description="[Hz], > f_min_hz")
    freq_hz: float | None = Field(default=None, description="the line's frequency [Hz]")
    section: str | None = Field(default=None, max_length=32, description="a section of the document")


class AnchorRead(BaseModel):
    kind: AnchorKind
    figure: FigureName | None = None
    axis: str | None = None
    f_min_hz: float | None = None
    f_max_hz: float | None = None
    freq_hz: float | None = None
    section: str | None = None


class CommentCreate(_Body):
    body: Annotated[str, Field(min_length=1, max_length=MAX_COMMENT_CHARS, description="Markdown text")]
    anchor: AnchorIn | None = Field(default=None, description="what the thread is about (roots only)")
    parent_id: uuid.UUID | None = Field(default=None, description="reply to this thread")

    _body = field_validator("body")(_not_blank)


class CommentUpdate(_Body):
    body: Annotated[str, Field(min_length=1, max_length=MAX_COMMENT_CHARS)]

    _body = field_validator("body")(_not_blank)


class ReviewCommentRead(BaseModel):
    id: uuid.UUID
    version_id: uuid.UUID
    parent_id: uuid.UUID | None = Field(description="the thread's root (null for the root itself)")
    body: str
    anchor: AnchorRead | None
    author: UserRef | None
    created_at: datetime
    updated_at: datetime
    resolved_at: datetime | None = Field(description="roots only: when the thread was resolved")
    resolved_by: UserRef | None


class ReviewThreadRead(ReviewCommentRead):
    replies: list[ReviewCommentRead]


# --- approval preflight -----------------------------------------------------------------------------------

Verdict = Literal["pass", "fail", "not_assessable"]


class VerdictRead(BaseModel):
    """The latest compliance result of the version against one requirement set."""

    compliance_id: uuid.UUID
    requirement_set_id: uuid.UUID | None = Field(description="null when the set was deleted since")
    requirement_name: str
    verdict: Verdict
    created_at: datetime


class ApprovalPreflight(BaseModel):
    """What a reviewer must know before approving: the version's latest compliance verdicts (the newest
    result per requirement set) and the worst of them."""

    verdict: Verdict | None = Field(
        description="the worst latest verdict: fail, then not_assessable, then pass; null: never checked"
    )
    needs_acknowledgement: bool = Field(
        description="approve needs acknowledge_verdict=true (the verdict is fail or not assessable)"
    )
    results: list[VerdictRead]


# --- diff ------------------------------------------------------------------------------------------------


class VersionRef(BaseModel):
    version_id: uuid.UUID
    number: int


class FieldChange(BaseModel):
    field: str
    old: Any = None
    new: Any = None


class DiffLineRead(BaseModel):
    freq_hz: float
    amplitude: float
    label: str


class LineChange(BaseModel):
    freq_hz_old: float
    freq_hz_new: float
    amplitude_old: float
    amplitude_new: float
    label: str = Field(description="the new label")
    label_old: str


class LinesDiff(BaseModel):
    """Lines matched by frequency (|Δf| ≤ 1e-9·max(1, f)); a matched line whose amplitude or label
    changed is ``changed``."""

    added: list[DiffLineRead]
    removed: list[DiffLineRead]
    changed: list[LineChange]
    n_unchanged: int


class AxisDiff(BaseModel):
    axis: str
    status: Literal["added", "removed", "changed", "unchanged"]
    kind_old: str | None
    kind_new: str | None
    fields: list[FieldChange] = Field(
        description="scalar fields that differ (unit, form, amplitude_meaning …)"
    )
    changed_arrays: list[str] = Field(
        description="list or object fields that differ, other than the line table (values, phase_rad …)"
    )
    lines: LinesDiff | None = Field(description="line tables (line spectra, sine series); null otherwise")
    unit: str | None = Field(
        default=None,
        description="unit of the line amplitudes with their meaning (the newer version's), e.g. "
        "'N m 0-p (worst window)'; null without a line table",
    )


class SectionDiff(BaseModel):
    section: str = Field(description="title, the four sections, then fields (the field definitions)")
    diff: str = Field(description="unified diff of the text (empty when equal)")


class VersionDiff(BaseModel):
    model_config = ConfigDict(populate_by_name=True, serialize_by_alias=True)

    from_: VersionRef = Field(alias="from")
    to: VersionRef
    conditions: list[FieldChange]
    axes: list[AxisDiff]
    document: list[SectionDiff]


class TransitionPage(Page[TransitionRead]):
    """A page of a version's transitions."""


class HistoryPage(Page[HistoryEventRead]):
    """A page of a model's history."""


class ApprovedVersionPage(Page[ApprovedVersionRead]):
    """A page of approved versions."""


class ReviewThreadPage(Page[ReviewThreadRead]):
    """A page of comment threads."""
