"""``dmhub membership add|remove|list``: project roles managed from the server's shell (the first project
admin, or a fix when no admin can sign in). Audited like the API's membership changes, with
``auth_method = "cli"``; refusals exit with code 2 (see :func:`dmhub.core.commands.admin_command`)."""

from __future__ import annotations

import argparse
import uuid
from typing import TYPE_CHECKING

from dmhub.core.commands import CommandError, admin_command, extension

if TYPE_CHECKING:
    from sqlalchemy.orm import Session

    from dmhub.core.config import Settings
    from dmhub.projects.models import Organisation, Project


def _project(session: Session, ref: str) -> Project:
    """A project by its name or id."""
    from dmhub.projects import service

    project = service.get_project_by_name(session, name=ref)
    if project is None:
        try:
            project = service.get_project(session, project_id=uuid.UUID(ref))
        except ValueError:
            project = None
    if project is None:
        raise CommandError(f"no project named {ref!r} (give its name or id)")
    return project


def _organisation(session: Session, ref: str | None) -> Organisation | None:
    from dmhub.projects import service

    if ref is None:
        return None
    organisation = service.get_organisation_by_name(session, name=ref)
    if organisation is None:
        raise CommandError(f"no organisation named {ref!r}")
    return organisation


def cmd_membership_add(args: argparse.Namespace) -> int:
    from dmhub.auth import service as auth
    from dmhub.auth.roles import Role
    from dmhub.projects import service

    def work(session: Session, _settings: Settings) -> list[str]:
        user = auth.get_user_by_email_or_raise(session, email=args.email)
        project = _project(session, args.project)
        organisation = _organisation(session, args.organisation)
        membership = service.create_membership(
            session,
            project=project,
            user=user,
            role=Role(args.role),
            organisation_id=organisation.id if organisation else None,
            actor=None,
            client=auth.cli_client(),
            via=auth.CLI_VIA,
        )
        where = f" for {organisation.name}" if organisation else ""
        return [f"{user.email} is now {membership.role}{where} in {project.name}"]

    return admin_command("membership add", work)


def cmd_membership_remove(args: argparse.Namespace) -> int:
    import sqlalchemy as sa

    from dmhub.auth import service as auth
    from dmhub.projects import service
    from dmhub.projects.models import Membership

    def work(session: Session, _settings: Settings) -> list[str]:
        user = auth.get_user_by_email_or_raise(session, email=args.email)
        project = _project(session, args.project)
        membership = session.scalar(
            sa.select(Membership).where(Membership.project_id == project.id, Membership.user_id == user.id)
        )
        if membership is None:
            raise CommandError(f"{user.email} is not a member of {project.name}")
        role = membership.role
        service.delete_membership(
            session, membership=membership, actor=None, client=auth.cli_client(), via=auth.CLI_VIA
        )
        return [f"{user.email} ({role}) removed from {project.name}"]

    return admin_command("membership remove", work)


def cmd_membership_list(args: argparse.Namespace) -> int:
    from dmhub.auth import service as auth
    from dmhub.projects import service

    def work(session: Session, _settings: Settings) -> list[str]:
        if args.email:
            user = auth.get_user_by_email_or_raise(session, email=args.email)
            memberships = list(service.memberships_of_user(session, user_id=user.id))
        else:
            memberships = []
        if args.project:
            project = _project(session, args.project)
            if args.email:
                memberships = [m for m in memberships if m.project_id == project.id]
            else:
                memberships = list(service.list_memberships(session, project_id=project.id))
        elif not args.email:
            raise CommandError("give --project or --email (or both)")
        memberships.sort(key=lambda m: (m.project.name, m.user.email))
        rows = [("PROJECT", "EMAIL", "ROLE", "ORGANISATION")]
        rows += [
            (m.project.name, m.user.email, m.role, m.organisation.name if m.organisation else "-")
            for m in memberships
        ]
        widths = [max(len(r[i]) for r in rows) for i in range(4)]
        lines = ["  ".join(c.ljust(w) for c, w in zip(r, widths, strict=True)).rstrip() for r in rows]
        return [*lines, f"{len(memberships)} membership(s)"]

    return admin_command("membership list", work)


@extension
def add_membership_commands(sub: argparse._SubParsersAction) -> None:  # type: ignore[type-arg]
    membership = sub.add_parser("membership", help="manage project roles").add_subparsers(
        dest="membership_command", required=True
    )
    p = membership.add_parser("add", help="give an account a role in a project")
    p.add_argument("--email", required=True)
    p.add_argument("--project", required=True, help="project name or id")
    p.add_argument("--role", required=True, choices=["supplier", "reviewer", "viewer", "admin"])
    p.add_argument("--organisation", help="organisation name (required for the supplier role)")
    p.set_defaults(handler=cmd_membership_add)
    p = membership.add_parser("remove", help="take an account's role in a project away")
    p.add_argument("--email", required=True)
    p.add_argument("--project", required=True, help="project name or id")
    p.set_defaults(handler=cmd_membership_remove)
    p = membership.add_parser("list", help="a project's members, or an account's projects")
    p.add_argument("--project", help="project name or id")
    p.add_argument("--email")
    p.set_defaults(handler=cmd_membership_list)
