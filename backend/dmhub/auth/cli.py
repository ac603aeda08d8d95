"""``dmhub user create`` and ``dmhub token create``: first-time setup and accounts for pipelines."""

from __future__ import annotations

import argparse
import getpass
import sys

from dmhub.cli import extension


def _read_password(args: argparse.Namespace) -> str | None:
    if args.password_stdin:
        return sys.stdin.readline().rstrip("\r\n")
    if sys.stdin.isatty():
        first = getpass.getpass("password (empty: no password sign-in): ")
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
        return 1
    print(summary + ("" if password else "; no password: this account signs in with API tokens only"))
    return 0


def cmd_token_create(args: argparse.Namespace) -> int:
    from dmhub.auth import service
    from dmhub.auth.principal import Principal
    from dmhub.auth.roles import TokenScope
    from dmhub.core.config import get_settings
    from dmhub.core.db import Database

    settings = get_settings()
    db = Database(settings.database_url)
    try:
        with db.session() as session:
            user = service.get_user_by_email(session, email=args.email)
            if user is None or not user.is_active:
                print(f"dmhub token create: no active account {args.email}", file=sys.stderr)
                return 1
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

    token = sub.add_parser("token", help="manage API tokens").add_subparsers(
        dest="token_command", required=True
    )
    p = token.add_parser("create", help="create a personal API token and print its secret (once)")
    p.add_argument("--email", required=True, help="the account the token acts as")
    p.add_argument("--name", required=True, help="what the token is for")
    p.add_argument("--scope", choices=["read", "read-write"], default="read")
    p.add_argument("--expires-days", type=_expires_days, default=90)
    p.set_defaults(handler=cmd_token_create)
