"""Organisations, projects and memberships. Plain functions with a keyword-only ``session``."""

from __future__ import annotations

import uuid
from collections.abc import Sequence

import sqlalchemy as sa
from sqlalchemy.orm import Session

from dmhub.audit import service as audit
from dmhub.auth.models import User
from dmhub.auth.roles import OrganisationKind, Role
from dmhub.core.errors import Conflict, NotFound, ProblemError
from dmhub.core.principal import ClientInfo, Principal
from dmhub.core.sqltypes import utcnow
from dmhub.projects.models import Membership, Organisation, Project

# --- organisations -----------------------------------------------------------------------------------


def visible_organisation_ids(session: Session, *, user: User) -> set[uuid.UUID] | None:
    """The organisations a user may see; None means all of them.

    Site administrators and project admins see all (admins assign organisations to new members). A
    supplier member sees its own organisation only; reviewers and viewers see every organisation with
    members in their projects. Suppliers never learn the names of the other suppliers in a project.
    """
    if user.is_site_admin:
        return None
    memberships = memberships_of_user(session, user_id=user.id)
    if any(m.role == Role.ADMIN for m in memberships):
        return None
    visible: set[uuid.UUID] = {m.organisation_id for m in memberships if m.organisation_id is not None}
    broad_projects = [m.project_id for m in memberships if m.role in (Role.REVIEWER, Role.VIEWER)]
    if broad_projects:
        visible |= {
            org_id
            for org_id in session.scalars(
                sa.select(Membership.organisation_id).where(
                    Membership.project_id.in_(broad_projects), Membership.organisation_id.is_not(None)
                )
            )
            if org_id is not None
        }
    return visible


def organisation_visible(session: Session, *, user: User, organisation_id: uuid.UUID) -> bool:
    visible = visible_organisation_ids(session, user=user)
    return session.get(Organisation, organisation_id) is not None and (
        visible is None or organisation_id in visible
    )


def list_organisations(session: Session, *, visible_to: User) -> Sequence[Organisation]:
    stmt = sa.select(Organisation).order_by(Organisation.name)
    visible = visible_organisation_ids(session, user=visible_to)
    if visible is not None:
        stmt = stmt.where(Organisation.id.in_(visible))
    return session.scalars(stmt).all()


def get_organisation(session: Session, *, organisation_id: uuid.UUID) -> Organisation | None:
    return session.get(Organisation, organisation_id)


def get_organisation_or_raise(session: Session, *, organisation_id: uuid.UUID) -> Organisation:
    organisation = get_organisation(session, organisation_id=organisation_id)
    if organisation is None:
        raise NotFound("organisation")
    return organisation


def get_organisation_by_name(session: Session, *, name: str) -> Organisation | None:
    return session.scalar(sa.select(Organisation).where(Organisation.name == name.strip()))


def create_organisation(
    session: Session, *, name: str, kind: OrganisationKind, actor: audit.Actor
) -> Organisation:
    name = name.strip()
    if get_organisation_by_name(session, name=name) is not None:
        raise Conflict(f"an organisation named {name!r} already exists")
    organisation = Organisation(id=uuid.uuid4(), name=name, kind=kind.value, created_at=utcnow())
    session.add(organisation)
    session.flush()
    audit.record(session, actor, "organisation.created", organisation, details={"name": name, "kind": kind})
    return organisation


def update_organisation(
    session: Session, *, organisation: Organisation, name: str | None, actor: audit.Actor
) -> Organisation:
    if name is not None and name.strip() != organisation.name:
        name = name.strip()
        other = get_organisation_by_name(session, name=name)
        if other is not None and other.id != organisation.id:
            raise Conflict(f"an organisation named {name!r} already exists")
        before = organisation.name
        organisation.name = name
        audit.record(session, actor, "organisation.updated", organisation, details={"name": [before, name]})
    return organisation


# --- projects ----------------------------------------------------------------------------------------


def get_project(session: Session, *, project_id: uuid.UUID) -> Project | None:
    return session.get(Project, project_id)


def get_project_by_name(session: Session, *, name: str) -> Project | None:
    return session.scalar(sa.select(Project).where(Project.name == name.strip()))


def list_projects(session: Session, *, user: User) -> list[tuple[Project, Membership | None]]:
    """The projects a user is a member of (every project for a site administrator), by name."""
    mine = {m.project_id: m for m in memberships_of_user(session, user_id=user.id)}
    if user.is_site_admin:
        projects = session.scalars(sa.select(Project).order_by(Project.name)).all()
    else:
        projects = sorted((m.project for m in mine.values()), key=lambda p: p.name)
    return [(p, mine.get(p.id)) for p in projects]


def create_project(session: Session, *, name: str, description: str, actor: audit.Actor) -> Project:
    name = name.strip()
    if get_project_by_name(session, name=name) is not None:
        raise Conflict(f"a project named {name!r} already exists")
    creator = actor.user if isinstance(actor, Principal) else actor
    project = Project(
        id=uuid.uuid4(),
        name=name,
        description=description,
        created_at=utcnow(),
        created_by_id=creator.id if creator else None,
    )
    session.add(project)
    session.flush()
    audit.record(session, actor, "project.created", project, project_id=project.id, details={"name": name})
    return project


def update_project(
    session: Session, *, project: Project, name: str | None, description: str | None, actor: audit.Actor
) -> Project:
    changed: dict[str, object] = {}
    if name is not None and name.strip() != project.name:
        name = name.strip()
        other = get_project_by_name(session, name=name)
        if other is not None and other.id != project.id:
            raise Conflict(f"a project named {name!r} already exists")
        changed["name"] = [project.name, name]
        project.name = name
    if description is not None and description != project.description:
        project.description = description
        changed["description"] = True
    if changed:
        audit.record(session, actor, "project.updated", project, project_id=project.id, details=changed)
    return project


# --- memberships -------------------------------------------------------------------------------------


def memberships_of_user(session: Session, *, user_id: uuid.UUID) -> Sequence[Membership]:
    return session.scalars(sa.select(Membership).where(Membership.user_id == user_id)).unique().all()


def list_memberships(
    session: Session, *, project_id: uuid.UUID, organisation_id: uuid.UUID | None = None
) -> Sequence[Membership]:
    """The project's members; with ``organisation_id`` only that organisation's (a supplier's view)."""
    stmt = sa.select(Membership).where(Membership.project_id == project_id)
    if organisation_id is not None:
        stmt = stmt.where(Membership.organisation_id == organisation_id)
    return session.scalars(stmt.join(Membership.user).order_by(User.email)).unique().all()


def get_membership(session: Session, *, membership_id: uuid.UUID, project_id: uuid.UUID) -> Membership | None:
    membership = session.get(Membership, membership_id)
    return membership if membership is not None and membership.project_id == project_id else None


def get_membership_or_raise(
    session: Session, *, membership_id: uuid.UUID, project_id: uuid.UUID
) -> Membership:
    membership = get_membership(session, membership_id=membership_id, project_id=project_id)
    if membership is None:
        raise NotFound("membership")
    return membership


def _check_organisation(
    session: Session, role: Role, organisation_id: uuid.UUID | None
) -> Organisation | None:
    if organisation_id is None:
        if role is Role.SUPPLIER:
            raise ProblemError(
                422,
                "a supplier member belongs to one supplier organisation: give organisation_id",
                errors=[{"loc": ["body", "organisation_id"], "msg": "required for the supplier role"}],
            )
        return None
    organisation = session.get(Organisation, organisation_id)
    if organisation is None:
        raise ProblemError(
            422,
            f"organisation {organisation_id} does not exist",
            errors=[{"loc": ["body", "organisation_id"], "msg": "no such organisation"}],
        )
    if role is Role.SUPPLIER and organisation.kind != OrganisationKind.SUPPLIER:
        raise ProblemError(
            422,
            f"{organisation.name} is not a supplier organisation; a supplier member needs one",
            errors=[{"loc": ["body", "organisation_id"], "msg": "must be a supplier organisation"}],
        )
    return organisation


def _admin_count(session: Session, project_id: uuid.UUID) -> int:
    return int(
        session.scalar(
            sa.select(sa.func.count())
            .select_from(Membership)
            .where(Membership.project_id == project_id, Membership.role == Role.ADMIN.value)
        )
        or 0
    )


def _keep_an_admin(session: Session, membership: Membership, actor: audit.Actor) -> None:
    """A project admin cannot remove the project's last admin (a site administrator can)."""
    user = actor.user if isinstance(actor, Principal) else actor
    if user is not None and user.is_site_admin:
        return
    if membership.role == Role.ADMIN and _admin_count(session, membership.project_id) <= 1:
        raise Conflict("this is the project's last admin; make another member admin first")


def create_membership(
    session: Session,
    *,
    project: Project,
    user: User,
    role: Role,
    organisation_id: uuid.UUID | None,
    actor: audit.Actor,
    client: ClientInfo | None = None,
    via: str | None = None,
) -> Membership:
    organisation = _check_organisation(session, role, organisation_id)
    existing = session.scalar(
        sa.select(Membership).where(Membership.project_id == project.id, Membership.user_id == user.id)
    )
    if existing is not None:
        raise Conflict(f"{user.email} is already a member of this project (as {existing.role})")
    membership = Membership(
        id=uuid.uuid4(),
        project_id=project.id,
        project=project,
        user_id=user.id,
        user=user,
        role=role.value,
        organisation_id=organisation.id if organisation else None,
        organisation=organisation,
        created_at=utcnow(),
    )
    session.add(membership)
    session.flush()
    audit.record(
        session,
        actor,
        "membership.created",
        membership,
        details={
            "user": user.email,
            "role": role,
            "organisation": organisation.name if organisation else None,
        },
        client=client,
        via=via,
    )
    return membership


def update_membership(
    session: Session,
    *,
    membership: Membership,
    role: Role,
    organisation_id: uuid.UUID | None,
    actor: audit.Actor,
) -> Membership:
    organisation = _check_organisation(session, role, organisation_id)
    before = {"role": membership.role, "organisation_id": membership.organisation_id}
    if role != membership.role:
        _keep_an_admin(session, membership, actor)
    membership.role = role.value
    membership.organisation_id = organisation.id if organisation else None
    membership.organisation = organisation
    after = {"role": membership.role, "organisation_id": membership.organisation_id}
    if before != after:
        audit.record(
            session,
            actor,
            "membership.updated",
            membership,
            details={"user": membership.user.email, "before": before, "after": after},
        )
    return membership


def delete_membership(
    session: Session,
    *,
    membership: Membership,
    actor: audit.Actor,
    client: ClientInfo | None = None,
    via: str | None = None,
) -> None:
    _keep_an_admin(session, membership, actor)
    audit.record(
        session,
        actor,
        "membership.deleted",
        membership,
        details={"user": membership.user.email, "role": membership.role},
        client=client,
        via=via,
    )
    session.delete(membership)
