"""The authorisation policy in one table: project roles and the permissions each grants
(token scopes are :class:`dmhub.core.principal.TokenScope`).

This module is pure data (no database, no web) so the policy can be read and reviewed on its own. The
machinery that enforces it on every route is in :mod:`dmhub.auth.permissions`.

Suppliers' data is commercially sensitive: a ``supplier`` member is tied to one organisation and every
object that belongs to an organisation (equipment, measurements, analyses, models, their reviews and
documents) is visible to a supplier only when it belongs to the supplier's own organisation. That object
scope is applied by :class:`dmhub.projects.access.ProjectAccess.can_see`, not by this table.
"""

from __future__ import annotations

from enum import StrEnum


class Role(StrEnum):
    SUPPLIER = "supplier"  # sees and edits only its organisation's equipment, data and models
    REVIEWER = "reviewer"  # system engineer: reads everything, reviews models, owns requirements
    VIEWER = "viewer"  # reads everything in the project
    ADMIN = "admin"  # manages the project and its members


class OrganisationKind(StrEnum):
    SUPPLIER = "supplier"
    INTEGRATOR = "integrator"


class Permission(StrEnum):
    """What a project member may do. Later domains attach these to their routes.

    ``*_READ`` permissions are granted to every role (suppliers within their organisation); the others
    are listed per role in :data:`ROLE_PERMISSIONS`.
    """

    PROJECT_READ = "project:read"
    PROJECT_MANAGE = "project:manage"
    MEMBERSHIP_READ = "membership:read"
    MEMBERSHIP_MANAGE = "membership:manage"
    AUDIT_READ = "audit:read"
    EQUIPMENT_READ = "equipment:read"
    EQUIPMENT_WRITE = "equipment:write"
    MEASUREMENT_READ = "measurement:read"
    MEASUREMENT_WRITE = "measurement:write"  # upload, describe, delete a draft measurement
    ANALYSIS_READ = "analysis:read"
    ANALYSIS_RUN = "analysis:run"
    MODEL_READ = "model:read"
    MODEL_WRITE = "model:write"  # create, edit and submit a disturbance model
    MODEL_REVIEW = "model:review"  # approve or reject a submitted model
    REVIEW_READ = "review:read"
    REVIEW_WRITE = "review:write"  # comment on a review
    REQUIREMENT_READ = "requirement:read"
    REQUIREMENT_WRITE = "requirement:write"
    DOCUMENT_READ = "document:read"
    DOCUMENT_WRITE = "document:write"
    BUDGET_READ = "budget:read"  # the system disturbance budget: every source's model, so no supplier
    BUDGET_WRITE = "budget:write"  # spacecraft configuration, transfer functions (system engineers)


READ_PERMISSIONS = frozenset(
    p for p in Permission if p.value.endswith(":read") and p is not Permission.AUDIT_READ
)
# A budget combines the models of every organisation's sources: a supplier (tied to one organisation)
# reads none of it.
SUPPLIER_READ_PERMISSIONS = READ_PERMISSIONS - {Permission.BUDGET_READ}

ROLE_PERMISSIONS: dict[Role, frozenset[Permission]] = {
    Role.SUPPLIER: SUPPLIER_READ_PERMISSIONS
    | {
        Permission.EQUIPMENT_WRITE,
        Permission.MEASUREMENT_WRITE,
        Permission.ANALYSIS_RUN,
        Permission.MODEL_WRITE,
        Permission.REVIEW_WRITE,  # answer a reviewer's comments on its own models
        Permission.DOCUMENT_WRITE,
    },
    Role.REVIEWER: READ_PERMISSIONS
    | {
        Permission.AUDIT_READ,
        Permission.ANALYSIS_RUN,
        Permission.MODEL_REVIEW,
        Permission.REVIEW_WRITE,
        Permission.REQUIREMENT_WRITE,
        Permission.DOCUMENT_WRITE,
        Permission.BUDGET_WRITE,
    },
    Role.VIEWER: READ_PERMISSIONS,
    Role.ADMIN: READ_PERMISSIONS
    | {
        Permission.AUDIT_READ,
        Permission.PROJECT_MANAGE,
        Permission.MEMBERSHIP_MANAGE,
    },
}

# A site administrator acts as a project admin in every project (manages it, reads everything, reads
# the audit log) without being listed as a member; it never gains a supplier's write permissions.
SITE_ADMIN_PERMISSIONS = ROLE_PERMISSIONS[Role.ADMIN]


def permissions_for(role: Role | None, *, site_admin: bool) -> frozenset[Permission]:
    granted = ROLE_PERMISSIONS[role] if role is not None else frozenset()
    return granted | SITE_ADMIN_PERMISSIONS if site_admin else granted
