"""Accounts, browser sessions, sign-in with throttling, password changes and personal API tokens.

Plain functions with a keyword-only ``session``; they never commit (the request's unit of work does),
except where a record must survive a failing request (failed sign-ins, see ``_record_failed_signin``).
"""

from __future__ import annotations

import hashlib
import logging
import math
import re
import secrets
import uuid
from collections.abc import Sequence
from datetime import datetime, timedelta

import sqlalchemy as sa
from sqlalchemy.orm import Session

from dmhub.audit import service as audit
from dmhub.auth.models import ApiToken, BrowserSession, SigninFailure, User
from dmhub.auth.passwords import hash_password, spend_verification_time, verify_password
from dmhub.core.config import Settings
from dmhub.core.db import Database
from dmhub.core.errors import Conflict, NotFound, ProblemError
from dmhub.core.principal import ClientInfo, Principal, TokenScope
from dmhub.core.sqltypes import utcnow

log = logging.getLogger("dmhub.auth")

TOKEN_PREFIX = "dmh_"
TOKEN_DISPLAY_CHARS = 8  # of the random part, kept in clear so people can tell their tokens apart
TOUCH_EVERY = timedelta(seconds=60)  # how often last_seen_at / last_used_at are written
EMAIL_PATTERN = re.compile(r"^[^@\s]+@[^@\s]+\.[^@\s]+$")

SIGNIN_REFUSED = (
    "sign-in failed: the email or password is not correct, or there were too many failed attempts "
    "(then wait a few minutes and try again)"
)


class SignInRefused(ProblemError):
    """Unknown account, wrong password, inactive account: one answer, so nobody learns which."""

    def __init__(self) -> None:
        super().__init__(401, SIGNIN_REFUSED, slug="signin-failed")


class SignInThrottled(ProblemError):
    """Too many failures for this account or address. The same message; the status and Retry-After say
    when to retry. Unknown emails are throttled exactly like real ones, so this reveals no account."""

    def __init__(self, retry_after_s: int) -> None:
        super().__init__(
            429, SIGNIN_REFUSED, slug="signin-failed", headers={"Retry-After": str(retry_after_s)}
        )


# --- users -------------------------------------------------------------------------------------------


def normalise_email(email: str) -> str:
    return email.strip().lower()


def check_email(email: str) -> str:
    email = normalise_email(email)
    if len(email) > 254 or not EMAIL_PATTERN.match(email):
        raise ValueError(f"{email!r} is not an email address")
    return email


def get_user(session: Session, *, user_id: uuid.UUID) -> User | None:
    return session.get(User, user_id)


def get_user_or_raise(session: Session, *, user_id: uuid.UUID) -> User:
    user = get_user(session, user_id=user_id)
    if user is None:
        raise NotFound("user")
    return user


def get_user_by_email(session: Session, *, email: str) -> User | None:
    return session.scalar(sa.select(User).where(User.email == normalise_email(email)))


def list_users(session: Session) -> Sequence[User]:
    return session.scalars(sa.select(User).order_by(User.email)).all()


def create_user(
    session: Session,
    *,
    email: str,
    display_name: str,
    settings: Settings,
    actor: audit.Actor,
    password: str | None = None,
    is_site_admin: bool = False,
    client: ClientInfo | None = None,
    via: str | None = None,
) -> User:
    email = check_email(email)
    if get_user_by_email(session, email=email) is not None:
        raise Conflict(f"an account with the email {email} already exists")
    now = utcnow()
    user = User(
        id=uuid.uuid4(),
        email=email,
        display_name=display_name.strip(),
        password_hash=hash_password(password, settings) if password else None,
        password_changed_at=now if password else None,
        is_site_admin=is_site_admin,
        is_active=True,
        created_at=now,
    )
    session.add(user)
    session.flush()
    audit.record(
        session,
        actor,
        "user.created",
        user,
        details={"email": email, "is_site_admin": is_site_admin, "has_password": password is not None},
        client=client,
        via=via,
    )
    return user


def update_user(
    session: Session,
    *,
    user: User,
    settings: Settings,
    actor: audit.Actor,
    display_name: str | None = None,
    is_site_admin: bool | None = None,
    is_active: bool | None = None,
    password: str | None = None,
    client: ClientInfo | None = None,
    via: str | None = None,
) -> User:
    """Change an account (site administrators, ``dmhub user …``). A new password or deactivation ends its
    sessions."""
    changed: dict[str, object] = {}
    if display_name is not None and display_name.strip() != user.display_name:
        user.display_name = display_name.strip()
        changed["display_name"] = user.display_name
    if is_site_admin is not None and is_site_admin != user.is_site_admin:
        if not is_site_admin and isinstance(actor, Principal) and actor.user.id == user.id:
            raise Conflict("you cannot remove your own site administrator flag; ask another administrator")
        user.is_site_admin = is_site_admin
        changed["is_site_admin"] = is_site_admin
    if is_active is not None and is_active != user.is_active:
        if not is_active and isinstance(actor, Principal) and actor.user.id == user.id:
            raise Conflict("you cannot deactivate your own account")
        user.is_active = is_active
        changed["is_active"] = is_active
    if password is not None:
        user.password_hash = hash_password(password, settings)
        user.password_changed_at = utcnow()
        changed["password_reset"] = True
    if password is not None or is_active is False:
        changed["sessions_ended"] = end_user_sessions(session, user_id=user.id)
    if changed:
        audit.record(session, actor, "user.updated", user, details=changed, client=client, via=via)
    return user


# --- administration from the server's shell (``dmhub user|token|membership …``) -------------------------

CLI_VIA = "cli"


def cli_client() -> ClientInfo:
    """How the audit log names a command run on the server: no address, the operating-system account."""
    import getpass

    try:
        who = getpass.getuser()
    except (KeyError, OSError):  # no passwd entry (a container's arbitrary uid)
        who = "unknown"
    return ClientInfo(ip=None, user_agent=f"dmhub cli (os user {who})")


def get_user_by_email_or_raise(session: Session, *, email: str) -> User:
    user = get_user_by_email(session, email=email)
    if user is None:
        raise NotFound(f"account {normalise_email(email)}")
    return user


def check_new_password(password: str) -> str:
    from dmhub.auth.passwords import MAX_PASSWORD_LENGTH, MIN_PASSWORD_LENGTH

    if not MIN_PASSWORD_LENGTH <= len(password) <= MAX_PASSWORD_LENGTH:
        raise ValueError(f"a password needs {MIN_PASSWORD_LENGTH} to {MAX_PASSWORD_LENGTH} characters")
    return password


def set_user_active(session: Session, *, user: User, active: bool, settings: Settings) -> bool:
    """Activate or deactivate an account from the CLI (deactivation ends its browser sessions; its tokens
    stop working while it is inactive). Returns whether anything changed (audited only then)."""
    if user.is_active == active:
        return False
    update_user(
        session, user=user, settings=settings, actor=None, is_active=active, client=cli_client(), via=CLI_VIA
    )
    return True


def reset_password(session: Session, *, user: User, password: str, settings: Settings) -> None:
    """Set a new password from the CLI (a forgotten one); ends every browser session of the account."""
    update_user(
        session,
        user=user,
        settings=settings,
        actor=None,
        password=check_new_password(password),
        client=cli_client(),
        via=CLI_VIA,
    )


def list_all_tokens(session: Session, *, user_id: uuid.UUID | None = None) -> Sequence[ApiToken]:
    """Every account's tokens (or one account's), by owner then newest first."""
    stmt = sa.select(ApiToken).join(ApiToken.user)
    if user_id is not None:
        stmt = stmt.where(ApiToken.user_id == user_id)
    return session.scalars(stmt.order_by(User.email, ApiToken.created_at.desc())).unique().all()


def get_any_token_or_raise(session: Session, *, token_id: uuid.UUID) -> ApiToken:
    token = session.get(ApiToken, token_id)
    if token is None:
        raise NotFound(f"token {token_id}")
    return token


# --- browser sessions --------------------------------------------------------------------------------


def _digest(value: str) -> str:
    return hashlib.sha256(value.encode("utf-8")).hexdigest()


def create_session(
    session: Session, *, user: User, settings: Settings, client: ClientInfo, now: datetime | None = None
) -> tuple[BrowserSession, str]:
    """A new browser session; returns the row and the cookie secret (which is not stored)."""
    now = now or utcnow()
    secret = secrets.token_urlsafe(32)
    row = BrowserSession(
        id=_digest(secret),
        user_id=user.id,
        user=user,
        csrf_token=secrets.token_urlsafe(32),
        created_at=now,
        last_seen_at=now,
        expires_at=now + timedelta(hours=settings.session_absolute_hours),
        client_ip=client.ip,
        user_agent=client.user_agent,
    )
    session.add(row)
    return row, secret


def idle_expiry(row: BrowserSession, settings: Settings) -> datetime:
    return min(row.last_seen_at + timedelta(minutes=settings.session_idle_minutes), row.expires_at)


def resolve_session(
    session: Session, *, secret: str, settings: Settings, now: datetime | None = None
) -> BrowserSession | None:
    """The live session for a cookie value, or None (unknown, idle too long, too old, user inactive)."""
    if not secret or len(secret) > 128:
        return None
    now = now or utcnow()
    row = session.get(BrowserSession, _digest(secret))
    if row is None or now >= row.expires_at or now >= idle_expiry(row, settings) or not row.user.is_active:
        return None
    if now - row.last_seen_at >= TOUCH_EVERY:
        row.last_seen_at = now
    return row


def end_session(session: Session, *, session_id: str) -> None:
    session.execute(sa.delete(BrowserSession).where(BrowserSession.id == session_id))


def end_user_sessions(session: Session, *, user_id: uuid.UUID, keep_session_id: str | None = None) -> int:
    stmt = sa.delete(BrowserSession).where(BrowserSession.user_id == user_id)
    if keep_session_id is not None:
        stmt = stmt.where(BrowserSession.id != keep_session_id)
    result = session.execute(stmt)
    return int(getattr(result, "rowcount", 0) or 0)


def purge_expired_sessions(session: Session, *, settings: Settings, now: datetime | None = None) -> int:
    """Delete every ended session (run at each sign-in; the table holds a row per signed-in browser)."""
    now = now or utcnow()
    idle_cutoff = now - timedelta(minutes=settings.session_idle_minutes)
    result = session.execute(
        sa.delete(BrowserSession).where(
            sa.or_(BrowserSession.expires_at <= now, BrowserSession.last_seen_at <= idle_cutoff)
        )
    )
    return int(getattr(result, "rowcount", 0) or 0)


# --- sign-in and its throttle -----------------------------------------------------------------------


def _throttle_keys(email: str, client: ClientInfo, settings: Settings) -> list[tuple[str, int]]:
    keys = [(_digest(f"account:{normalise_email(email)}"), settings.signin_max_failures)]
    if client.ip:
        keys.append((_digest(f"address:{client.ip}"), settings.signin_max_failures_per_address))
    return keys


def throttled_until(
    session: Session, *, keys: Sequence[tuple[str, int]], settings: Settings, now: datetime
) -> datetime | None:
    """When the earliest blocked key frees up, if any key has reached its limit within the window."""
    window = timedelta(minutes=settings.signin_window_minutes)
    until: datetime | None = None
    for key, limit in keys:
        recent = session.scalars(
            sa.select(SigninFailure.occurred_at)
            .where(SigninFailure.key == key, SigninFailure.occurred_at > now - window)
            .order_by(SigninFailure.occurred_at.desc())
            .limit(limit)
        ).all()
        if len(recent) >= limit:
            free_at = recent[limit - 1] + window
            until = free_at if until is None else max(until, free_at)
    return until


def _record_failed_signin(
    database: Database,
    *,
    keys: Sequence[tuple[str, int]],
    user: User | None,
    client: ClientInfo,
    reason: str,
    settings: Settings,
    now: datetime,
    count: bool = True,
) -> None:
    """Count the failure and audit it in a transaction of its own: the request itself fails and rolls
    back, but the record of the attempt must stay."""
    with database.session() as own:
        if count:
            own.add_all(SigninFailure(key=key, occurred_at=now) for key, _ in keys)
            cutoff = now - timedelta(minutes=settings.signin_window_minutes)
            own.execute(sa.delete(SigninFailure).where(SigninFailure.occurred_at <= cutoff))
        audit.record(own, user, "auth.signin_failed", user, details={"reason": reason}, client=client)


def _check_throttle(
    session: Session, *, keys: Sequence[tuple[str, int]], settings: Settings, now: datetime
) -> int:
    """Seconds to wait (0: not throttled)."""
    until = throttled_until(session, keys=keys, settings=settings, now=now)
    return 0 if until is None else max(1, math.ceil((until - now).total_seconds()))


def sign_in(
    session: Session,
    *,
    database: Database,
    email: str,
    password: str,
    client: ClientInfo,
    settings: Settings,
    previous_secret: str | None = None,
    now: datetime | None = None,
) -> tuple[BrowserSession, str]:
    """Check the credentials and open a browser session; see ``SignInRefused`` and ``SignInThrottled``.
    A session the browser still carried (``previous_secret``) ends: a sign-in always starts afresh."""
    now = now or utcnow()
    keys = _throttle_keys(email, client, settings)
    user = get_user_by_email(session, email=email)
    wait_s = _check_throttle(session, keys=keys, settings=settings, now=now)
    if wait_s:
        # Not counted again (the window keeps sliding, the lock-out does not grow), but audited.
        _record_failed_signin(
            database,
            keys=keys,
            user=user,
            client=client,
            reason="throttled",
            settings=settings,
            now=now,
            count=False,
        )
        log.warning("sign-in throttled", extra={"client_ip": client.ip})
        raise SignInThrottled(wait_s)
    new_hash: str | None = None
    if user is not None and user.is_active and user.password_hash:
        ok, new_hash = verify_password(password, user.password_hash, settings)
        reason = "wrong_password"
    else:
        spend_verification_time(password, settings)
        ok = False
        reason = "unknown_account" if user is None else "account_disabled"
    if not ok or user is None:
        _record_failed_signin(
            database, keys=keys, user=user, client=client, reason=reason, settings=settings, now=now
        )
        log.info("sign-in failed", extra={"client_ip": client.ip, "reason": reason})
        raise SignInRefused()
    if new_hash:
        user.password_hash = new_hash
    session.execute(sa.delete(SigninFailure).where(SigninFailure.key == keys[0][0]))
    purge_expired_sessions(session, settings=settings, now=now)
    if previous_secret:
        end_session(session, session_id=_digest(previous_secret))
    row, secret = create_session(session, user=user, settings=settings, client=client, now=now)
    audit.record(session, user, "auth.signin", user, client=client, via="session")
    log.info("signed in", extra={"user_id": str(user.id)})
    return row, secret


def sign_out(session: Session, *, principal: Principal) -> None:
    if principal.session_id is None:
        return
    end_session(session, session_id=principal.session_id)
    audit.record(session, principal, "auth.signout", principal.user)


def change_password(
    session: Session,
    *,
    database: Database,
    principal: Principal,
    current_password: str,
    new_password: str,
    settings: Settings,
) -> int:
    """Re-authenticate with the current password, set the new one, end every *other* session of the user.
    Wrong current passwords count towards the sign-in throttle. Returns the number of sessions ended."""
    user = principal.user
    now = utcnow()
    keys = _throttle_keys(user.email, principal.client, settings)
    wait_s = _check_throttle(session, keys=keys, settings=settings, now=now)
    if wait_s:
        raise ProblemError(
            429, "too many wrong passwords; wait and try again", headers={"Retry-After": str(wait_s)}
        )
    ok = bool(user.password_hash) and verify_password(current_password, user.password_hash or "", settings)[0]
    if not ok:
        _record_failed_signin(
            database,
            keys=keys,
            user=user,
            client=principal.client,
            reason="wrong_current_password",
            settings=settings,
            now=now,
        )
        raise ProblemError(403, "the current password is not correct", slug="wrong-password")
    if new_password == current_password:
        raise ProblemError(
            422,
            "the new password must differ from the current one",
            errors=[{"loc": ["body", "new_password"], "msg": "must differ from the current password"}],
        )
    user.password_hash = hash_password(new_password, settings)
    user.password_changed_at = now
    ended = end_user_sessions(session, user_id=user.id, keep_session_id=principal.session_id)
    audit.record(session, principal, "auth.password_changed", user, details={"other_sessions_ended": ended})
    return ended


# --- personal API tokens -----------------------------------------------------------------------------


def generate_token_secret() -> str:
    return TOKEN_PREFIX + secrets.token_urlsafe(32)


def hash_token_secret(secret: str) -> str:
    """SHA-256, not argon2: the secret carries 256 random bits, so no guessing or dictionary attack on a
    leaked hash is feasible and slow hashing would buy nothing; a fast, deterministic hash lets every
    request find its token by an indexed lookup."""
    return _digest(secret)


def create_token(
    session: Session,
    *,
    user: User,
    name: str,
    scope: TokenScope,
    expires_days: int,
    actor: audit.Actor,
    via: str | None = None,
    now: datetime | None = None,
) -> tuple[ApiToken, str]:
    """A new token; returns the row and the secret, which is shown this once and never stored."""
    now = now or utcnow()
    secret = generate_token_secret()
    token = ApiToken(
        id=uuid.uuid4(),
        user_id=user.id,
        user=user,
        name=name.strip(),
        scope=scope.value,
        token_hash=hash_token_secret(secret),
        prefix=secret[: len(TOKEN_PREFIX) + TOKEN_DISPLAY_CHARS],
        created_at=now,
        expires_at=now + timedelta(days=expires_days),
    )
    session.add(token)
    session.flush()
    audit.record(
        session,
        actor,
        "token.created",
        token,
        details={
            "name": token.name,
            "scope": token.scope,
            "expires_at": token.expires_at,
            "owner": user.email,
        },
        via=via,
    )
    return token, secret


def list_tokens(session: Session, *, user_id: uuid.UUID) -> Sequence[ApiToken]:
    return session.scalars(
        sa.select(ApiToken).where(ApiToken.user_id == user_id).order_by(ApiToken.created_at.desc())
    ).all()


def get_token(session: Session, *, token_id: uuid.UUID, user_id: uuid.UUID) -> ApiToken | None:
    token = session.get(ApiToken, token_id)
    return token if token is not None and token.user_id == user_id else None


def get_token_or_raise(session: Session, *, token_id: uuid.UUID, user_id: uuid.UUID) -> ApiToken:
    token = get_token(session, token_id=token_id, user_id=user_id)
    if token is None:
        raise NotFound("token")
    return token


def revoke_token(
    session: Session,
    *,
    token: ApiToken,
    actor: audit.Actor,
    client: ClientInfo | None = None,
    via: str | None = None,
) -> ApiToken:
    """Revoke (idempotent). The row stays, so the list and the audit log can still name it."""
    if token.revoked_at is None:
        token.revoked_at = utcnow()
        audit.record(
            session,
            actor,
            "token.revoked",
            token,
            details={"name": token.name, "owner": token.user.email},
            client=client,
            via=via,
        )
    return token


def token_status(token: ApiToken, now: datetime | None = None) -> str:
    now = now or utcnow()
    if token.revoked_at is not None:
        return "revoked"
    return "expired" if now >= token.expires_at else "active"


def resolve_token(session: Session, *, secret: str, now: datetime | None = None) -> ApiToken | None:
    """The live token for a bearer secret, or None (unknown, revoked, expired, user inactive)."""
    if not secret.startswith(TOKEN_PREFIX) or len(secret) > 128:
        return None
    now = now or utcnow()
    token = session.scalar(sa.select(ApiToken).where(ApiToken.token_hash == hash_token_secret(secret)))
    if token is None or token_status(token, now) != "active" or not token.user.is_active:
        return None
    if token.last_used_at is None or now - token.last_used_at >= TOUCH_EVERY:
        token.last_used_at = now
    return token
