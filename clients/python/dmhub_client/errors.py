"""Typed errors: every error answer of the API is an RFC 9457 problem (``application/problem+json``)."""

from __future__ import annotations

import json
from dataclasses import dataclass, field
from typing import Any


@dataclass
class DmhubProblem(Exception):
    """The API answered with a problem: ``status``, ``title``, ``detail`` and, for a validation problem,
    ``errors`` (one ``{"loc": [...], "msg": ...}`` per invalid field). ``body`` is the whole document."""

    status: int
    title: str
    detail: str
    errors: list[dict[str, Any]] = field(default_factory=list)
    type: str = "about:blank"
    request_id: str | None = None
    body: dict[str, Any] = field(default_factory=dict)

    def __str__(self) -> str:
        text = f"{self.status} {self.title}: {self.detail}"
        for e in self.errors:
            loc = ".".join(str(p) for p in e.get("loc", []))
            text += f"\n  {loc}: {e.get('msg', '')}"
        return text

    @classmethod
    def from_response(cls, status: int, content: bytes, *, reason: str = "") -> DmhubProblem:
        """The problem of an error answer (a body that is not a problem document still gives one)."""
        try:
            body = json.loads(content)
        except ValueError:
            body = None
        if not isinstance(body, dict):
            text = content.decode("utf-8", "replace").strip()[:500]
            return cls(status=status, title=reason or "error", detail=text or f"HTTP {status}")
        return cls(
            status=int(body.get("status", status)),
            title=str(body.get("title", reason or "error")),
            detail=str(body.get("detail", "")),
            errors=list(body.get("errors") or []),
            type=str(body.get("type", "about:blank")),
            request_id=body.get("request_id"),
            body=body,
        )


class JobFailed(Exception):
    """A job ended ``failed`` or ``cancelled``; ``job`` is its last state (``job.error`` says why)."""

    def __init__(self, job: Any) -> None:
        self.job = job
        error = getattr(job, "error", None)
        reason = error if isinstance(error, str) and error else getattr(job, "message", "")
        super().__init__(f"job {job.id} ({job.kind}) ended {job.status}: {reason}")
