"""The approval preflight: the latest compliance verdicts of a version, and the rule that approving a
version whose verdict is ``fail`` or ``not_assessable`` must be acknowledged.

"Latest" is per requirement set: the newest compliance result of the version against each set (a result
whose set was deleted since is grouped by the snapshot's hash). The version's verdict is the worst of
them — ``fail`` before ``not_assessable`` before ``pass`` — and null when it was never checked (no
warning: there is nothing to warn about, the UI says "not checked"). An ``approve`` by a caller without
``acknowledge_verdict=true`` on a version whose verdict is fail or not assessable answers 409 with
``verdict`` and ``results`` (the reviewer is shown the verdict, confirms, and sends it again acknowledged).
"""

from __future__ import annotations

import uuid
from dataclasses import dataclass
from datetime import datetime

import sqlalchemy as sa
from sqlalchemy.orm import Session

from dmhub.compliance.models import ComplianceResult
from dmhub.core.errors import ProblemError
from dmhub.disturbance_models.models import ModelVersion

#: worst first
SEVERITY: dict[str, int] = {"fail": 0, "not_assessable": 1, "pass": 2}
NEEDS_ACKNOWLEDGEMENT: frozenset[str] = frozenset({"fail", "not_assessable"})


@dataclass(frozen=True)
class LatestVerdict:
    compliance_id: uuid.UUID
    requirement_set_id: uuid.UUID | None
    requirement_name: str
    verdict: str
    created_at: datetime


def latest_verdicts(session: Session, version: ModelVersion) -> list[LatestVerdict]:
    """The newest compliance result of the version per requirement set, worst verdict first."""
    rows = session.scalars(
        sa.select(ComplianceResult)
        .where(ComplianceResult.subject_kind == "model_version", ComplianceResult.subject_id == version.id)
        .order_by(ComplianceResult.created_at.desc(), ComplianceResult.id.desc())
    ).all()
    seen: set[str] = set()
    out = []
    for row in rows:
        key = str(row.requirement_set_id) if row.requirement_set_id else f"sha:{row.requirement_sha256}"
        if key in seen:
            continue
        seen.add(key)
        out.append(
            LatestVerdict(
                compliance_id=row.id,
                requirement_set_id=row.requirement_set_id,
                requirement_name=str((row.requirement or {}).get("name") or ""),
                verdict=row.verdict,
                created_at=row.created_at,
            )
        )
    out.sort(key=lambda v: (SEVERITY.get(v.verdict, 0), -v.created_at.timestamp()))
    return out


def worst(verdicts: list[LatestVerdict]) -> str | None:
    return verdicts[0].verdict if verdicts else None


def ensure_acknowledged(session: Session, version: ModelVersion, acknowledged: bool) -> None:
    """409 naming the verdict when the version's worst latest verdict needs acknowledging and was not."""
    verdicts = latest_verdicts(session, version)
    verdict = worst(verdicts)
    if acknowledged or verdict not in NEEDS_ACKNOWLEDGEMENT:
        return
    bad = [v for v in verdicts if v.verdict in NEEDS_ACKNOWLEDGEMENT]
    names = ", ".join(
        f"{v.requirement_name or 'a deleted requirement set'}: {v.verdict.replace('_', ' ')}" for v in bad
    )
    raise ProblemError(
        409,
        f"version {version.number}'s latest compliance verdict is {verdict.replace('_', ' ')} ({names}): "
        "approving it needs acknowledge_verdict=true — confirm that it is approved despite the verdict",
        extra={
            "state": version.state,
            "verdict": verdict,
            "results": [
                {
                    "compliance_id": str(v.compliance_id),
                    "requirement_name": v.requirement_name,
                    "verdict": v.verdict,
                }
                for v in bad
            ],
        },
    )
