"""Who is calling and how: the signed-in user, the way they authenticated, and where they called from.

In ``core`` because every domain receives a :class:`Principal` (routes, services, the audit log) while only
``dmhub.auth`` creates one; the account is typed by the :class:`Account` protocol, which
``dmhub.auth.models.User`` satisfies, so this module needs nothing above ``core``.
"""

from __future__ import annotations

import uuid
from dataclasses import dataclass
from enum import StrEnum
from typing import Literal, Protocol

from starlette.requests import Request

SAFE_METHODS = frozenset({"GET", "HEAD", "OPTIONS"})


class TokenScope(StrEnum):
    READ = "read"  # safe methods only (GET, HEAD, OPTIONS)
    READ_WRITE = "read-write"


class Account(Protocol):
    """What the rest of the code reads of a signed-in account (``dmhub.auth.models.User``)."""

    id: uuid.UUID
    email: str
    is_site_admin: bool


@dataclass(frozen=True)
class ClientInfo:
    """Where a request came from, as recorded in the audit log."""

    ip: str | None = None
    user_agent: str | None = None

    @classmethod
    def from_request(cls, request: Request) -> ClientInfo:
        ua = request.headers.get("user-agent")
        return cls(ip=request.client.host if request.client else None, user_agent=ua[:400] if ua else None)


@dataclass(frozen=True)
class Principal:
    """The authenticated caller of one request.

    ``method`` is ``session`` (browser cookie; full rights of the user) or ``token`` (personal API
    token; ``scope`` says whether it may write). ``cli`` is used for commands run on the server.
    """

    user: Account
    method: Literal["session", "token", "cli"]
    scope: TokenScope
    client: ClientInfo
    session_id: str | None = None
    token_id: uuid.UUID | None = None
    csrf_token: str | None = None

    @property
    def can_write(self) -> bool:
        return self.scope is TokenScope.READ_WRITE

    @property
    def is_site_admin(self) -> bool:
        return self.user.is_site_admin

    @classmethod
    def cli(cls, user: Account) -> Principal:
        return cls(
            user=user,
            method="cli",
            scope=TokenScope.READ_WRITE,
            client=ClientInfo(ip=None, user_agent="dmhub cli"),
        )
