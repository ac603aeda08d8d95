"""HTTP routes: sign-in/out, the session, password change, the caller's tokens, and users."""

from __future__ import annotations

import uuid

from fastapi import APIRouter, Request, Response

from dmhub.auth import service
from dmhub.auth.authentication import (
    SESSION_COOKIE,
    OptionalPrincipal,
    clear_session_cookie,
    set_session_cookie,
)
from dmhub.auth.dependencies import CurrentPrincipal, SessionPrincipal, SiteAdminPrincipal
from dmhub.auth.models import ApiToken, BrowserSession
from dmhub.auth.permissions import PUBLIC
from dmhub.auth.schemas import (
    PasswordChange,
    SessionRead,
    SignInRequest,
    TokenCreate,
    TokenCreated,
    TokenPage,
    TokenRead,
    UserCreate,
    UserPage,
    UserRead,
    UserUpdate,
)
from dmhub.core.config import Settings
from dmhub.core.deps import DatabaseDep, SessionDep, SettingsDep
from dmhub.core.errors import NotFound
from dmhub.core.openapi import problem_responses
from dmhub.core.paging import PageDep
from dmhub.core.principal import ClientInfo, TokenScope

auth_router = APIRouter(prefix="/auth", tags=["auth"])
tokens_router = APIRouter(prefix="/me/tokens", tags=["tokens"])
users_router = APIRouter(prefix="/users", tags=["users"])

_REFUSED = {"description": "the same generic answer for an unknown account and a wrong password"}


def _session_read(row: BrowserSession, settings: Settings) -> SessionRead:
    return SessionRead(
        user=UserRead.model_validate(row.user),
        csrf_token=row.csrf_token,
        created_at=row.created_at,
        expires_at=row.expires_at,
        idle_expires_at=service.idle_expiry(row, settings),
    )


def _token_read(token: ApiToken) -> TokenRead:
    return TokenRead(
        id=token.id,
        name=token.name,
        scope=TokenScope(token.scope),
        prefix=token.prefix,
        created_at=token.created_at,
        expires_at=token.expires_at,
        last_used_at=token.last_used_at,
        revoked_at=token.revoked_at,
        status=service.token_status(token),
    )


# --- sign-in, sign-out, session, password ------------------------------------------------------------


@auth_router.post(
    "/sign-in",
    dependencies=[PUBLIC],
    responses={401: _REFUSED, 429: {"description": "too many failed attempts; see Retry-After"}},
)
def auth_sign_in(
    body: SignInRequest,
    request: Request,
    response: Response,
    session: SessionDep,
    database: DatabaseDep,
    settings: SettingsDep,
) -> SessionRead:
    """Open a browser session: sets the HttpOnly session cookie and returns the CSRF token to send as
    ``X-CSRF-Token`` on state-changing requests."""
    row, secret = service.sign_in(
        session,
        database=database,
        email=body.email,
        password=body.password.get_secret_value(),
        client=ClientInfo.from_request(request),
        settings=settings,
        previous_secret=request.cookies.get(SESSION_COOKIE),
    )
    set_session_cookie(response, secret, settings)
    return _session_read(row, settings)


@auth_router.post(
    "/sign-out",
    status_code=204,
    dependencies=[PUBLIC],
    # The credentials are optional (signing out without a session is a no-op 204): the empty requirement
    # says so in the OpenAPI (FastAPI appends it to the bearer/cookie alternatives it derives).
    openapi_extra={"security": [{}]},
)
def auth_sign_out(
    principal: OptionalPrincipal, response: Response, session: SessionDep, settings: SettingsDep
) -> None:
    """End the browser session (if any) and clear its cookie."""
    if principal is not None and principal.method == "session":
        service.sign_out(session, principal=principal)
    clear_session_cookie(response, settings)


@auth_router.get("/session")
def auth_read_session(principal: SessionPrincipal, session: SessionDep, settings: SettingsDep) -> SessionRead:
    """The current browser session, with its CSRF token and expiry times."""
    row = session.get(BrowserSession, principal.session_id)
    if row is None:  # ended by a concurrent request
        raise NotFound("session")
    return _session_read(row, settings)


@auth_router.post(
    "/password",
    status_code=204,
    responses={403: {"description": "wrong current password"}, **problem_responses(429)},
)
def auth_change_password(
    body: PasswordChange,
    principal: SessionPrincipal,
    session: SessionDep,
    database: DatabaseDep,
    settings: SettingsDep,
) -> None:
    """Change the password (re-authenticating with the current one); every other session ends."""
    service.change_password(
        session,
        database=database,
        principal=principal,
        current_password=body.current_password.get_secret_value(),
        new_password=body.new_password.get_secret_value(),
        settings=settings,
    )


# --- personal API tokens -----------------------------------------------------------------------------


@tokens_router.get("")
def tokens_list(principal: CurrentPrincipal, session: SessionDep, page: PageDep) -> TokenPage:
    """The caller's tokens, newest first (never their secrets)."""
    return TokenPage.from_list(
        [_token_read(t) for t in service.list_tokens(session, user_id=principal.user.id)], page
    )


@tokens_router.post("", status_code=201)
def tokens_create(body: TokenCreate, principal: SessionPrincipal, session: SessionDep) -> TokenCreated:
    """Create a token. The secret is in this response only; it is stored as a hash and cannot be shown
    again. Needs a browser session (a token cannot mint tokens)."""
    token, secret = service.create_token(
        session,
        user=principal.user,
        name=body.name,
        scope=body.scope,
        expires_days=body.expires_days,
        actor=principal,
    )
    return TokenCreated(**_token_read(token).model_dump(), secret=secret)


@tokens_router.delete("/{token_id}", status_code=204)
def tokens_revoke(token_id: uuid.UUID, principal: CurrentPrincipal, session: SessionDep) -> None:
    """Revoke one of the caller's tokens (idempotent); it is refused from now on."""
    token = service.get_token_or_raise(session, token_id=token_id, user_id=principal.user.id)
    service.revoke_token(session, token=token, actor=principal)


# --- users (site administrators) ---------------------------------------------------------------------


@users_router.get("")
def users_list(_: SiteAdminPrincipal, session: SessionDep, page: PageDep) -> UserPage:
    """Every user account (site administrators only)."""
    return UserPage.from_list([UserRead.model_validate(u) for u in service.list_users(session)], page)


@users_router.post("", status_code=201)
def users_create(
    body: UserCreate, principal: SiteAdminPrincipal, session: SessionDep, settings: SettingsDep
) -> UserRead:
    """Create a user account (site administrators only)."""
    user = service.create_user(
        session,
        email=body.email,
        display_name=body.display_name,
        password=body.password.get_secret_value() if body.password else None,
        is_site_admin=body.is_site_admin,
        settings=settings,
        actor=principal,
    )
    return UserRead.model_validate(user)


@users_router.get("/{user_id}")
def users_get(user_id: uuid.UUID, _: SiteAdminPrincipal, session: SessionDep) -> UserRead:
    """One user account (site administrators only)."""
    return UserRead.model_validate(service.get_user_or_raise(session, user_id=user_id))


@users_router.patch("/{user_id}")
def users_update(
    user_id: uuid.UUID,
    body: UserUpdate,
    principal: SiteAdminPrincipal,
    session: SessionDep,
    settings: SettingsDep,
) -> UserRead:
    """Rename, promote, deactivate or set a new password; the last two end the account's sessions."""
    user = service.update_user(
        session,
        user=service.get_user_or_raise(session, user_id=user_id),
        settings=settings,
        actor=principal,
        display_name=body.display_name,
        is_site_admin=body.is_site_admin,
        is_active=body.is_active,
        password=body.password.get_secret_value() if body.password else None,
    )
    return UserRead.model_validate(user)
