"""list indexes: one index for the filter and sort order of every paged list (issue #17)

Revision ID: 0013
Revises: 0012
Create Date: 2026-12-25
"""

from __future__ import annotations

from collections.abc import Sequence

from alembic import op

revision: str = "0013"
down_revision: str | None = "0012"
branch_labels: str | Sequence[str] | None = None
depends_on: str | Sequence[str] | None = None

# (table, index, columns): the list route's filter column first, then its ORDER BY
INDEXES: tuple[tuple[str, str, list[str]], ...] = (
    ("campaigns", "ix_campaigns_equipment_date", ["equipment_id", "date", "name"]),
    ("runs", "ix_runs_campaign_created", ["campaign_id", "created_at", "id"]),
    ("recordings", "ix_recordings_run_created", ["run_id", "created_at", "id"]),
    ("jig_corrections", "ix_jig_corrections_campaign_created", ["campaign_id", "created_at", "id"]),
    ("uploads", "ix_uploads_run_created", ["run_id", "created_at"]),
    ("disturbance_models", "ix_disturbance_models_project_created", ["project_id", "created_at", "id"]),
    ("model_versions", "ix_model_versions_model_state", ["model_id", "state"]),
    ("analyses", "ix_analyses_project_created", ["project_id", "created_at"]),
    ("dynamics_results", "ix_dynamics_results_project_created", ["project_id", "created_at"]),
    ("compliance_results", "ix_compliance_results_project_created", ["project_id", "created_at"]),
    ("requirement_sets", "ix_requirement_sets_project_created", ["project_id", "created_at", "id"]),
)


def upgrade() -> None:
    for table, name, columns in INDEXES:
        op.create_index(name, table, columns)


def downgrade() -> None:
    for table, name, _columns in reversed(INDEXES):
        op.drop_index(name, table_name=table)
