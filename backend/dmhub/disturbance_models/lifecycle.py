"""The states of a model version and who may move it between them (issue 9).

::

    draft ──submit──▶ submitted ──start_review──▶ in_review ──approve──▶ approved ──(next approval)──▶ superseded
      │                   │                          │
      └──withdraw──▶ withdrawn ◀──withdraw───────────┤
                                                     └──request_changes──▶ changes_requested

A version whose review is over (:data:`CONTINUABLE_STATES`: changes requested, withdrawn, approved,
superseded) can be continued in a new draft: the next version of the model with the same content,
description document and attachments (:func:`ensure_continuable`;
:mod:`dmhub.reviews.continuation`), the old version untouched.

Only a draft is editable (its description document and attachments); every other state answers 409 to
a change (:func:`ensure_editable`). Suppliers (``model:write``) submit and withdraw, reviewers
(``model:review``) start reviews, approve and request changes (:data:`TRANSITIONS`). Approving a version
moves the previously approved version of the same equipment and requirement item to ``superseded``: that
is the system's own :data:`SUPERSEDE` action, never asked for by a caller. The service that applies a
transition (locks, checks, decision record, audit) is :func:`dmhub.reviews.service.apply_transition`.

This module is pure: no database and no web, so the policy can be read (and tested) on its own.
"""

from __future__ import annotations

from collections.abc import Collection
from dataclasses import dataclass

from dmhub.auth.roles import Permission
from dmhub.core.errors import ProblemError
from dmhub.disturbance_models.models import ModelVersion
from dmhub.disturbance_models.schemas import VERSION_STATES

# the states are the VersionState enum of the API (one list, in disturbance_models.schemas)
STATES: tuple[str, ...] = VERSION_STATES
EDITABLE_STATES: frozenset[str] = frozenset({"draft"})
# states in which the review is over: nothing about the version changes any more (comments included)
CLOSED_STATES: frozenset[str] = frozenset({"approved", "changes_requested", "withdrawn", "superseded"})
# waiting for a reviewer: a model has at most one version in these states at a time
OPEN_REVIEW_STATES: frozenset[str] = frozenset({"submitted", "in_review"})

# states from which a new draft may continue the version ("start a new draft from this version")
CONTINUABLE_STATES: frozenset[str] = CLOSED_STATES

#: The system's action on the previously approved version when another one is approved.
SUPERSEDE = "supersede"
#: Longest decision record (reason) accepted [characters].
MAX_REASON_CHARS = 10_000


@dataclass(frozen=True)
class Transition:
    """``action`` moves a version in one of ``from_states`` to ``to_state``; the caller needs
    ``permission``; ``reason_required``: the decision record must say why (non-blank)."""

    action: str
    from_states: frozenset[str]
    to_state: str
    permission: Permission
    reason_required: bool


def _t(
    action: str, from_states: Collection[str], to_state: str, permission: Permission, reason: bool
) -> Transition:
    return Transition(action, frozenset(from_states), to_state, permission, reason)


#: Every transition a caller may ask for, in the order the UI offers them.
TRANSITIONS: dict[str, Transition] = {
    t.action: t
    for t in (
        _t("submit", {"draft"}, "submitted", Permission.MODEL_WRITE, False),
        _t("start_review", {"submitted"}, "in_review", Permission.MODEL_REVIEW, False),
        _t("approve", {"in_review"}, "approved", Permission.MODEL_REVIEW, True),
        _t("request_changes", {"in_review"}, "changes_requested", Permission.MODEL_REVIEW, True),
        _t("withdraw", {"draft", "submitted", "in_review"}, "withdrawn", Permission.MODEL_WRITE, True),
    )
}
ACTIONS: tuple[str, ...] = tuple(TRANSITIONS)


def allowed_actions(state: str, permissions: Collection[Permission]) -> list[str]:
    """The actions a caller holding ``permissions`` may apply to a version in ``state`` (table order)."""
    return [t.action for t in TRANSITIONS.values() if state in t.from_states and t.permission in permissions]


def actions_from(state: str) -> list[str]:
    """Every action defined from ``state``, whoever may apply it."""
    return [t.action for t in TRANSITIONS.values() if state in t.from_states]


def ensure_editable(version: ModelVersion, what: str) -> None:
    """409 unless the version is a draft: ``what`` names the change refused (e.g. "the document")."""
    if version.state not in EDITABLE_STATES:
        hint = (
            "approved versions are immutable"
            if version.state in ("approved", "superseded")
            else "only a draft can be changed"
        )
        raise ProblemError(
            409,
            f"version {version.number} is {version.state.replace('_', ' ')}: {hint}; "
            f"{what} cannot be changed — continue in a new draft version",
            extra={"state": version.state},
        )


def ensure_continuable(version: ModelVersion) -> None:
    """409 unless the version's review is over (:data:`CONTINUABLE_STATES`): a draft is edited in place
    and a version under review waits for its decision."""
    if version.state not in CONTINUABLE_STATES:
        hint = (
            "edit the draft itself"
            if version.state in EDITABLE_STATES
            else "wait for the decision, or withdraw it first"
        )
        raise ProblemError(
            409,
            f"version {version.number} is {version.state.replace('_', ' ')}: a new draft continues a version "
            f"whose review is over (changes requested, withdrawn, approved or superseded) — {hint}",
            extra={"state": version.state},
        )


def ensure_open_for_comments(version: ModelVersion) -> None:
    """409 when the version's review is over (:data:`CLOSED_STATES`): its comment threads are frozen."""
    if version.state in CLOSED_STATES:
        raise ProblemError(
            409,
            f"version {version.number} is {version.state.replace('_', ' ')}: its review is closed and its "
            "comments can no longer change — comment on a newer version",
            extra={"state": version.state},
        )
