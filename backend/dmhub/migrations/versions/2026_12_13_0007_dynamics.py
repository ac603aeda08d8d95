"""dynamics: result rows of the dynamics jobs (wheel_fit, gyro_validity)

Revision ID: 0007
Revises: 0006
Create Date: 2026-12-13
"""

from __future__ import annotations

from collections.abc import Sequence

import sqlalchemy as sa
from alembic import op

revision: str = "0007"
down_revision: str | None = "0006"
branch_labels: str | Sequence[str] | None = None
depends_on: str | Sequence[str] | None = None


def upgrade() -> None:
    op.create_table(
        "dynamics_results",
        sa.Column("id", sa.Uuid(), nullable=False),
        sa.Column("project_id", sa.Uuid(), nullable=False),
        sa.Column("equipment_id", sa.Uuid(), nullable=True),
        sa.Column("organisation_id", sa.Uuid(), nullable=True),
        sa.Column("kind", sa.String(length=32), nullable=False),
        sa.Column("job_id", sa.Uuid(), nullable=True),
        sa.Column("params", sa.JSON(), nullable=False),
        sa.Column("resolved", sa.JSON(), nullable=False),
        sa.Column("inputs", sa.JSON(), nullable=False),
        sa.Column("software_version", sa.String(length=200), nullable=False),
        sa.Column("summary", sa.JSON(), nullable=False),
        sa.Column("result_sha256", sa.String(length=64), nullable=False),
        sa.Column("result_size_bytes", sa.BigInteger(), nullable=False),
        sa.Column("created_at", sa.DateTime(timezone=True), nullable=False),
        sa.ForeignKeyConstraint(
            ["equipment_id"],
            ["equipment.id"],
            name=op.f("fk_dynamics_results_equipment_id_equipment"),
            ondelete="CASCADE",
        ),
        sa.ForeignKeyConstraint(
            ["organisation_id"],
            ["organisations.id"],
            name=op.f("fk_dynamics_results_organisation_id_organisations"),
        ),
        sa.ForeignKeyConstraint(
            ["project_id"],
            ["projects.id"],
            name=op.f("fk_dynamics_results_project_id_projects"),
            ondelete="CASCADE",
        ),
        sa.PrimaryKeyConstraint("id", name=op.f("pk_dynamics_results")),
        sa.UniqueConstraint("job_id", name=op.f("uq_dynamics_results_job_id")),
    )
    with op.batch_alter_table("dynamics_results", schema=None) as batch_op:
        batch_op.create_index(batch_op.f("ix_dynamics_results_equipment_id"), ["equipment_id"], unique=False)
        batch_op.create_index(batch_op.f("ix_dynamics_results_kind"), ["kind"], unique=False)
        batch_op.create_index(
            batch_op.f("ix_dynamics_results_organisation_id"), ["organisation_id"], unique=False
        )
        batch_op.create_index(batch_op.f("ix_dynamics_results_project_id"), ["project_id"], unique=False)
        batch_op.create_index(
            batch_op.f("ix_dynamics_results_result_sha256"), ["result_sha256"], unique=False
        )


def downgrade() -> None:
    with op.batch_alter_table("dynamics_results", schema=None) as batch_op:
        batch_op.drop_index(batch_op.f("ix_dynamics_results_result_sha256"))
        batch_op.drop_index(batch_op.f("ix_dynamics_results_project_id"))
        batch_op.drop_index(batch_op.f("ix_dynamics_results_organisation_id"))
        batch_op.drop_index(batch_op.f("ix_dynamics_results_kind"))
        batch_op.drop_index(batch_op.f("ix_dynamics_results_equipment_id"))
    op.drop_table("dynamics_results")
