"""Who is calling and how: the signed-in user, the way they authenticated, and where they called from."""

from __future__ import annotations

import uuid
from dataclasses import dataclass
from typing import Literal

from starlette.requests import Request

from dmhub.auth.models import User
from dmhub.auth.roles import TokenScope

SAFE_METHODS = frozenset({"GET", "HEAD", "OPTIONS"})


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

    user: User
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
    def cli(cls, user: User) -> Principal:
        return cls(
            user=user,
            method="cli",
            scope=TokenScope.READ_WRITE,
            client=ClientInfo(ip=None, user_agent="dmhub cli"),
        )
