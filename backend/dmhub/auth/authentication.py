"""Who is calling: a browser session cookie (with CSRF protection) or a personal API token (bearer).

``optional_principal`` runs at most once per request (FastAPI caches it) and answers:

- ``Authorization: Bearer dmh_…`` → the token's user; an unknown, revoked or expired token is a 401
  (a pipeline must learn that its token is dead, not silently become anonymous). Bearer requests are
  exempt from CSRF: a foreign site cannot make a browser send that header.
- the ``dmhub_session`` cookie → the session's user; an unknown or expired session is anonymous. Any
  state-changing request (not GET/HEAD/OPTIONS) must carry ``X-CSRF-Token`` equal to the token bound to
  the session (returned at sign-in and by ``GET /api/v1/auth/session``), else 403.
- nothing → None.
"""

from __future__ import annotations

import hmac
from typing import Annotated

from fastapi import Depends, Request, Response
from fastapi.security import APIKeyCookie, HTTPBearer

from dmhub.auth import service
from dmhub.auth.models import BrowserSession
from dmhub.core.config import Settings
from dmhub.core.deps import SessionDep, SettingsDep
from dmhub.core.errors import ProblemError
from dmhub.core.principal import SAFE_METHODS, ClientInfo, Principal, TokenScope

SESSION_COOKIE = "dmhub_session"
CSRF_HEADER = "X-CSRF-Token"

# Declared for the OpenAPI document (the "Authorize" dialog of /api/docs); the parsing is done below.
bearer_scheme = HTTPBearer(
    auto_error=False, description="A personal API token: `Authorization: Bearer dmh_…`"
)
cookie_scheme = APIKeyCookie(name=SESSION_COOKIE, auto_error=False, description="The browser session cookie")


def unauthenticated(
    detail: str = "sign in or send a personal API token (Authorization: Bearer …)",
) -> ProblemError:
    return ProblemError(401, detail, headers={"WWW-Authenticate": 'Bearer realm="dmhub"'})


def optional_principal(
    request: Request,
    session: SessionDep,
    settings: SettingsDep,
    _bearer: Annotated[object, Depends(bearer_scheme)],
    _cookie: Annotated[object, Depends(cookie_scheme)],
) -> Principal | None:
    client = ClientInfo.from_request(request)
    authorization = request.headers.get("authorization")
    if authorization:
        scheme, _, credentials = authorization.partition(" ")
        if scheme.lower() != "bearer" or not credentials.strip():
            raise unauthenticated("the Authorization header must be 'Bearer <personal API token>'")
        token = service.resolve_token(session, secret=credentials.strip())
        if token is None:
            raise ProblemError(
                401,
                "the API token is not valid: unknown, revoked or expired",
                slug="invalid-token",
                headers={"WWW-Authenticate": 'Bearer realm="dmhub", error="invalid_token"'},
            )
        return Principal(
            user=token.user, method="token", scope=TokenScope(token.scope), client=client, token_id=token.id
        )
    secret = request.cookies.get(SESSION_COOKIE)
    if not secret:
        return None
    row = service.resolve_session(session, secret=secret, settings=settings)
    if row is None:
        return None
    if request.method not in SAFE_METHODS:
        check_csrf(request, row)
    return Principal(
        user=row.user,
        method="session",
        scope=TokenScope.READ_WRITE,
        client=client,
        session_id=row.id,
        csrf_token=row.csrf_token,
    )


def check_csrf(request: Request, row: BrowserSession) -> None:
    sent = request.headers.get(CSRF_HEADER, "")
    if not hmac.compare_digest(sent.encode("utf-8"), row.csrf_token.encode("utf-8")):
        raise ProblemError(
            403,
            f"missing or wrong {CSRF_HEADER} header: a state-changing request made with the session cookie "
            "must send the token returned at sign-in and by GET /api/v1/auth/session",
            slug="csrf",
        )


OptionalPrincipal = Annotated[Principal | None, Depends(optional_principal)]


def cookie_is_secure(settings: Settings) -> bool:
    return settings.environment not in ("development", "test")


def set_session_cookie(response: Response, secret: str, settings: Settings) -> None:
    response.set_cookie(
        SESSION_COOKIE,
        secret,
        max_age=settings.session_absolute_hours * 3600,
        path="/",
        httponly=True,
        samesite="lax",
        secure=cookie_is_secure(settings),
    )


def clear_session_cookie(response: Response, settings: Settings) -> None:
    response.delete_cookie(
        SESSION_COOKIE, path="/", httponly=True, samesite="lax", secure=cookie_is_secure(settings)
    )
