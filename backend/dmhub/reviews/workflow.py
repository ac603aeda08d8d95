"""The states of a model version and who may move it between them (issue 9).

::

    draft ──submit──▶ submitted ──start_review──▶ in_review ──approve──▶ approved ──(next approval)──▶ superseded
      │                   │                          │
      └──withdraw──▶ withdrawn ◀──withdraw───────────┤
                                                     └──request_changes──▶ changes_requested

Only a draft is editable (its description document and attachments); every other state answers 409 to
a change (:func:`ensure_editable`). The transition table, the role checks and the service that applies a
transition live below this header.
"""

from __future__ import annotations

from dmhub.core.errors import ProblemError
from dmhub.disturbance_models.models import ModelVersion

STATES: tuple[str, ...] = (
    "draft",
    "submitted",
    "in_review",
    "approved",
    "changes_requested",
    "withdrawn",
    "superseded",
)
EDITABLE_STATES: frozenset[str] = frozenset({"draft"})
# states in which the review is over: nothing about the version changes any more (comments included)
CLOSED_STATES: frozenset[str] = frozenset({"approved", "changes_requested", "withdrawn", "superseded"})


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
