"""The demo data: a project with two supplier organisations, the system integrator, and one account per
role with a known password. Loading it twice changes nothing the second time."""

from __future__ import annotations

import uuid
from dataclasses import dataclass

from sqlalchemy.orm import Session

from dmhub.auth import service as auth_service
from dmhub.auth.passwords import verify_password
from dmhub.auth.roles import OrganisationKind, Role
from dmhub.core.config import Settings
from dmhub.projects import service as projects_service

DEMO_PROJECT = "DEMO-SAT"
DEMO_PROJECT_DESCRIPTION = (
    "Demonstration satellite programme: reaction wheels from Aster Wheels, cryocoolers from Borealis "
    "Cryogenics, integrated and verified by Meridian Space Systems."
)


@dataclass(frozen=True)
class DemoOrganisation:
    key: str
    name: str
    kind: OrganisationKind


@dataclass(frozen=True)
class DemoAccount:
    key: str
    email: str
    display_name: str
    password: str
    role: Role | None  # None: site administrator without a project role
    organisation: str | None  # key of a DemoOrganisation
    site_admin: bool = False

    @property
    def role_label(self) -> str:
        return "site admin" if self.site_admin else str(self.role)


ORGANISATIONS = (
    DemoOrganisation("supplier_a", "Aster Wheels Ltd", OrganisationKind.SUPPLIER),
    DemoOrganisation("supplier_b", "Borealis Cryogenics", OrganisationKind.SUPPLIER),
    DemoOrganisation("integrator", "Meridian Space Systems", OrganisationKind.INTEGRATOR),
)

ACCOUNTS = (
    DemoAccount(
        "site_admin", "siteadmin@demo.example", "Sam Site-Admin", "demo-siteadmin-pw", None, None, True
    ),
    DemoAccount("admin", "admin@demo.example", "Ada Admin", "demo-admin-pw-1", Role.ADMIN, "integrator"),
    DemoAccount(
        "reviewer", "reviewer@demo.example", "Rei Reviewer", "demo-reviewer-pw", Role.REVIEWER, "integrator"
    ),
    DemoAccount("viewer", "viewer@demo.example", "Vic Viewer", "demo-viewer-pw-1", Role.VIEWER, "integrator"),
    DemoAccount(
        "supplier_a", "supplier-a@demo.example", "Alex Aster", "demo-supplier-a", Role.SUPPLIER, "supplier_a"
    ),
    DemoAccount(
        "supplier_b", "supplier-b@demo.example", "Bo Borealis", "demo-supplier-b", Role.SUPPLIER, "supplier_b"
    ),
)


@dataclass(frozen=True)
class DemoData:
    project_id: uuid.UUID
    organisation_ids: dict[str, uuid.UUID]
    user_ids: dict[str, uuid.UUID]
    accounts: tuple[DemoAccount, ...]
    changes: int  # rows created or corrected by this run (0 when the demo was already complete)

    def account(self, key: str) -> DemoAccount:
        return next(a for a in self.accounts if a.key == key)


def load_demo(session: Session, *, settings: Settings) -> DemoData:
    """Create what is missing and correct what differs (roles, organisations, the demo passwords)."""
    changes = 0
    organisation_ids: dict[str, uuid.UUID] = {}
    for org in ORGANISATIONS:
        existing = projects_service.get_organisation_by_name(session, name=org.name)
        if existing is None:
            existing = projects_service.create_organisation(session, name=org.name, kind=org.kind, actor=None)
            changes += 1
        organisation_ids[org.key] = existing.id

    project = projects_service.get_project_by_name(session, name=DEMO_PROJECT)
    if project is None:
        project = projects_service.create_project(
            session, name=DEMO_PROJECT, description=DEMO_PROJECT_DESCRIPTION, actor=None
        )
        changes += 1

    user_ids: dict[str, uuid.UUID] = {}
    for account in ACCOUNTS:
        user = auth_service.get_user_by_email(session, email=account.email)
        if user is None:
            user = auth_service.create_user(
                session,
                email=account.email,
                display_name=account.display_name,
                password=account.password,
                is_site_admin=account.site_admin,
                settings=settings,
                actor=None,
                via="cli",
            )
            changes += 1
        elif (
            not user.password_hash
            or not verify_password(account.password, user.password_hash, settings)[0]
            or not user.is_active
            or user.is_site_admin != account.site_admin
        ):
            auth_service.update_user(
                session,
                user=user,
                settings=settings,
                actor=None,
                password=account.password,
                is_active=True,
                is_site_admin=account.site_admin,
            )
            changes += 1
        user_ids[account.key] = user.id
        if account.role is None:
            continue
        organisation_id = organisation_ids[account.organisation] if account.organisation else None
        membership = next(
            (
                m
                for m in projects_service.memberships_of_user(session, user_id=user.id)
                if m.project_id == project.id
            ),
            None,
        )
        if membership is None:
            projects_service.create_membership(
                session,
                project=project,
                user=user,
                role=account.role,
                organisation_id=organisation_id,
                actor=None,
            )
            changes += 1
        elif membership.role != account.role or membership.organisation_id != organisation_id:
            projects_service.update_membership(
                session, membership=membership, role=account.role, organisation_id=organisation_id, actor=None
            )
            changes += 1
    session.flush()
    return DemoData(
        project_id=project.id,
        organisation_ids=organisation_ids,
        user_ids=user_ids,
        accounts=ACCOUNTS,
        changes=changes,
    )


def logins_table(data: DemoData) -> str:
    names = {org.key: org.name for org in ORGANISATIONS}
    rows = [("role", "email", "password", "organisation")]
    rows += [(a.role_label, a.email, a.password, names.get(a.organisation or "", "-")) for a in data.accounts]
    widths = [max(len(r[i]) for r in rows) for i in range(4)]
    lines = ["  ".join(cell.ljust(w) for cell, w in zip(row, widths, strict=True)).rstrip() for row in rows]
    lines.insert(1, "  ".join("-" * w for w in widths))
    return "\n".join(lines)
