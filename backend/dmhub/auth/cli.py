"""``dmhub user …`` and ``dmhub token …``: first-time setup, accounts for pipelines, and the administration
an operator does from the server's shell (list, deactivate, reset a password, list and revoke tokens).

Every change is audited with ``auth_method = "cli"`` and the operating-system account as user agent;
refusals print one line on stderr and exit with code 2 (see :func:`dmhub.core.commands.admin_command`).
"""

from __future__ import annotations

import argparse
import getpass
import sys
from typing import TYPE_CHECKING

from dmhub.core.commands import CommandError, admin_command, extension

if TYPE_CHECKING:
    from sqlalchemy.orm import Session

    from dmhub.core.config import Settings


def _read_password(
    args: argparse.Namespace, prompt: str = "password (empty: no password sign-in): "
) -> str | None:
    if args.password_stdin:
        return sys.stdin.readline().rstrip("\r\n")
    if sys.stdin.isatty():
        first = getpass.getpass(prompt)
        if first and getpass.getpass("again: ") != first:
            raise ValueError("the two passwords differ")
        return first or None
    return None


def cmd_user_create(args: argparse.Namespace) -> int:
    from dmhub.auth import service
    from dmhub.auth.passwords import MAX_PASSWORD_LENGTH, MIN_PASSWORD_LENGTH
    from dmhub.core.config import get_settings
    from dmhub.core.db import Database
    from dmhub.core.errors import ProblemError

    settings = get_settings()
    try:
        password = _read_password(args)
        if password is not None and not MIN_PASSWORD_LENGTH <= len(password) <= MAX_PASSWORD_LENGTH:
            raise ValueError(f"a password needs {MIN_PASSWORD_LENGTH} to {MAX_PASSWORD_LENGTH} characters")
        db = Database(settings.database_url)
        try:
            with db.session() as session:
                user = service.create_user(
                    session,
                    email=args.email,
                    display_name=args.name,
                    password=password,
                    is_site_admin=args.site_admin,
                    settings=settings,
                    actor=None,
                    via="cli",
                )
                summary = f"created {user.email} ({'site administrator' if user.is_site_admin else 'user'})"
        finally:
            db.dispose()
    except (ValueError, ProblemError) as exc:
        print(f"dmhub user create: {exc}", file=sys.stderr)
        return 2
    print(summary + ("" if password else "; no password: this account signs in with API tokens only"))
    return 0


def cmd_token_create(args: argparse.Namespace) -> int:
    from dmhub.auth import service
    from dmhub.core.config import get_settings
    from dmhub.core.db import Database
    from dmhub.core.principal import Principal, TokenScope

    settings = get_settings()
    db = Database(settings.database_url)
    try:
        with db.session() as session:
            user = service.get_user_by_email(session, email=args.email)
            if user is None or not user.is_active:
                print(f"dmhub token create: no active account {args.email}", file=sys.stderr)
                return 2
            token, secret = service.create_token(
                session,
                user=user,
                name=args.name,
                scope=TokenScope(args.scope),
                expires_days=args.expires_days,
                actor=Principal.cli(user),
                via="cli",
            )
            info = (
                f"token {token.name!r} for {user.email}: scope {token.scope}, "
                f"expires {token.expires_at:%Y-%m-%d}"
            )
    finally:
        db.dispose()
    # The secret alone on stdout (TOKEN=$(dmhub token create …)); it cannot be shown again.
    print(info + ". It is shown once; store it now.", file=sys.stderr)
    print(secret)
    return 0


def _when(value: object) -> str:
    return "-" if value is None else f"{value:%Y-%m-%d %H:%M}"


def cmd_user_list(args: argparse.Namespace) -> int:
    from dmhub.auth import service

    def work(session: Session, _settings: Settings) -> list[str]:
        users = service.list_users(session)
        rows = [("EMAIL", "NAME", "ACTIVE", "SITE-ADMIN", "PASSWORD", "CREATED")]
        rows += [
            (
                u.email,
                u.display_name,
                "yes" if u.is_active else "no",
                "yes" if u.is_site_admin else "no",
                "yes" if u.password_hash else "no",
                _when(u.created_at),
            )
            for u in users
        ]
        return [*_table(rows), f"{len(users)} account(s)"]

    return admin_command("user list", work)


def cmd_user_active(args: argparse.Namespace) -> int:
    from dmhub.auth import service

    active = args.user_command == "activate"

    def work(session: Session, settings: Settings) -> list[str]:
        user = service.get_user_by_email_or_raise(session, email=args.email)
        changed = service.set_user_active(session, user=user, active=active, settings=settings)
        state = "active" if active else "deactivated (its sessions ended; its tokens refused)"
        return [f"{user.email} {'is now' if changed else 'was already'} {state}"]

    return admin_command(f"user {args.user_command}", work)


def cmd_user_reset_password(args: argparse.Namespace) -> int:
    from dmhub.auth import service

    try:
        password = _read_password(args, prompt=f"new password of {args.email}: ")
    except ValueError as exc:
        print(f"dmhub user reset-password: {exc}", file=sys.stderr)
        return 2

    def work(session: Session, settings: Settings) -> list[str]:
        if not password:
            raise CommandError("no password given: use --password-stdin or run it in a terminal")
        user = service.get_user_by_email_or_raise(session, email=args.email)
        service.reset_password(session, user=user, password=password, settings=settings)
        return [f"new password set for {user.email}; its browser sessions were ended"]

    return admin_command("user reset-password", work)


def cmd_token_list(args: argparse.Namespace) -> int:
    from dmhub.auth import service

    def work(session: Session, _settings: Settings) -> list[str]:
        user_id = None
        if args.email:
            user_id = service.get_user_by_email_or_raise(session, email=args.email).id
        tokens = service.list_all_tokens(session, user_id=user_id)
        rows = [("ID", "OWNER", "NAME", "SCOPE", "PREFIX", "STATUS", "EXPIRES", "LAST USED")]
        rows += [
            (
                str(t.id),
                t.user.email,
                t.name,
                t.scope,
                t.prefix + "…",  # never the secret: only the displayed start of it
                service.token_status(t),
                _when(t.expires_at),
                _when(t.last_used_at),
            )
            for t in tokens
        ]
        return [*_table(rows), f"{len(tokens)} token(s)"]

    return admin_command("token list", work)


def cmd_token_revoke(args: argparse.Namespace) -> int:
    import uuid

    from dmhub.auth import service

    def work(session: Session, _settings: Settings) -> list[str]:
        try:
            token_id = uuid.UUID(args.id)
        except ValueError:
            raise CommandError(f"{args.id!r} is not a token id (see `dmhub token list`)") from None
        token = service.get_any_token_or_raise(session, token_id=token_id)
        already = token.revoked_at is not None
        service.revoke_token(
            session, token=token, actor=None, client=service.cli_client(), via=service.CLI_VIA
        )
        verb = "was already revoked" if already else "revoked"
        return [f"token {token.name!r} of {token.user.email} {verb}"]

    return admin_command("token revoke", work)


def _table(rows: list[tuple[str, ...]]) -> list[str]:
    widths = [max(len(r[i]) for r in rows) for i in range(len(rows[0]))]
    return ["  ".join(cell.ljust(w) for cell, w in zip(r, widths, strict=True)).rstrip() for r in rows]


def _expires_days(value: str) -> int:
    days = int(value)
    if not 1 <= days <= 366:
        raise argparse.ArgumentTypeError("between 1 and 366 days")
    return days


@extension
def add_account_commands(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    user = sub.add_parser("user", help="manage accounts").add_subparsers(dest="user_command", required=True)
    p = user.add_parser(
        "create", help="create an account (the first site administrator, a pipeline's account)"
    )
    p.add_argument("--email", required=True)
    p.add_argument("--name", required=True, help="display name")
    p.add_argument(
        "--password-stdin", action="store_true", help="read the password from the first line of stdin"
    )
    p.add_argument("--site-admin", action="store_true", help="make the account a site administrator")
    p.set_defaults(handler=cmd_user_create)
    p = user.add_parser("list", help="list every account (active or not, site administrator, password)")
    p.set_defaults(handler=cmd_user_list)
    for verb, text in (
        (
            "deactivate",
            "refuse an account's sign-ins and tokens and end its sessions (kept for the audit log)",
        ),
        ("activate", "let a deactivated account sign in again"),
    ):
        p = user.add_parser(verb, help=text)
        p.add_argument("email")
        p.set_defaults(handler=cmd_user_active)
    p = user.add_parser(
        "reset-password", help="set a new password (prompted twice, or --password-stdin); ends its sessions"
    )
    p.add_argument("email")
    p.add_argument(
        "--password-stdin", action="store_true", help="read the password from the first line of stdin"
    )
    p.set_defaults(handler=cmd_user_reset_password)

    token = sub.add_parser("token", help="manage API tokens").add_subparsers(
        dest="token_command", required=True
    )
    p = token.add_parser("create", help="create a personal API token and print its secret (once)")
    p.add_argument("--email", required=True, help="the account the token acts as")
    p.add_argument("--name", required=True, help="what the token is for")
    p.add_argument("--scope", choices=["read", "read-write"], default="read")
    p.add_argument("--expires-days", type=_expires_days, default=90)
    p.set_defaults(handler=cmd_token_create)
    p = token.add_parser("list", help="list tokens (id, owner, scope, status; never a secret)")
    p.add_argument("--email", help="only this account's tokens")
    p.set_defaults(handler=cmd_token_list)
    p = token.add_parser(
        "revoke", help="revoke a token by its id (see `token list`); it stops working at once"
    )
    p.add_argument("id")
    p.set_defaults(handler=cmd_token_revoke)
