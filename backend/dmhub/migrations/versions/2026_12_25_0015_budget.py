"""budget: the system disturbance budget (issue #21)

Five new tables, nothing else changes: ``budget_installations`` (a model, optionally one of its versions,
the interface point and rotation), ``budget_scenarios`` (per installation on/off, speed or speed range,
duty), ``budget_evaluation_points`` (outputs and their pointing-stability requirements),
``budget_transfer_functions`` (uploaded H(f) as a content-addressed blob) and ``budget_results`` (one row
per finished ``budget.analyse`` job). The downgrade drops them.

Revision ID: 0015
Revises: 0014
Create Date: 2026-12-25
"""

from __future__ import annotations

from collections.abc import Sequence

import sqlalchemy as sa
from alembic import op

revision: str = "0015"
down_revision: str | None = "0014"
branch_labels: str | Sequence[str] | None = None
depends_on: str | Sequence[str] | None = None


def upgrade() -> None:

    op.create_table(
        "budget_evaluation_points",
        sa.Column("project_id", sa.Uuid(), nullable=False),
        sa.Column("name", sa.String(length=64), nullable=False),
        sa.Column("description", sa.Text(), nullable=False),
        sa.Column("outputs", sa.JSON(), nullable=False),
        sa.Column("id", sa.Uuid(), nullable=False),
        sa.Column("created_by_id", sa.Uuid(), nullable=True),
        sa.Column("created_at", sa.DateTime(timezone=True), nullable=False),
        sa.Column("updated_at", sa.DateTime(timezone=True), nullable=False),
        sa.ForeignKeyConstraint(
            ["created_by_id"],
            ["users.id"],
            name=op.f("fk_budget_evaluation_points_created_by_id_users"),
            ondelete="SET NULL",
        ),
        sa.ForeignKeyConstraint(
            ["project_id"],
            ["projects.id"],
            name=op.f("fk_budget_evaluation_points_project_id_projects"),
            ondelete="CASCADE",
        ),
        sa.PrimaryKeyConstraint("id", name=op.f("pk_budget_evaluation_points")),
        sa.UniqueConstraint("project_id", "name", name="uq_budget_evaluation_points_name"),
    )
    with op.batch_alter_table("budget_evaluation_points", schema=None) as batch_op:
        batch_op.create_index(
            "ix_budget_evaluation_points_project_created", ["project_id", "created_at", "id"], unique=False
        )
        batch_op.create_index(
            batch_op.f("ix_budget_evaluation_points_project_id"), ["project_id"], unique=False
        )

    op.create_table(
        "budget_scenarios",
        sa.Column("project_id", sa.Uuid(), nullable=False),
        sa.Column("name", sa.String(length=200), nullable=False),
        sa.Column("description", sa.Text(), nullable=False),
        sa.Column("entries", sa.JSON(), nullable=False),
        sa.Column("id", sa.Uuid(), nullable=False),
        sa.Column("created_by_id", sa.Uuid(), nullable=True),
        sa.Column("created_at", sa.DateTime(timezone=True), nullable=False),
        sa.Column("updated_at", sa.DateTime(timezone=True), nullable=False),
        sa.ForeignKeyConstraint(
            ["created_by_id"],
            ["users.id"],
            name=op.f("fk_budget_scenarios_created_by_id_users"),
            ondelete="SET NULL",
        ),
        sa.ForeignKeyConstraint(
            ["project_id"],
            ["projects.id"],
            name=op.f("fk_budget_scenarios_project_id_projects"),
            ondelete="CASCADE",
        ),
        sa.PrimaryKeyConstraint("id", name=op.f("pk_budget_scenarios")),
        sa.UniqueConstraint("project_id", "name", name="uq_budget_scenarios_name"),
    )
    with op.batch_alter_table("budget_scenarios", schema=None) as batch_op:
        batch_op.create_index(
            "ix_budget_scenarios_project_created", ["project_id", "created_at", "id"], unique=False
        )
        batch_op.create_index(batch_op.f("ix_budget_scenarios_project_id"), ["project_id"], unique=False)

    op.create_table(
        "budget_transfer_functions",
        sa.Column("project_id", sa.Uuid(), nullable=False),
        sa.Column("name", sa.String(length=200), nullable=False),
        sa.Column("description", sa.Text(), nullable=False),
        sa.Column("source_format", sa.String(length=16), nullable=False),
        sa.Column("filename", sa.String(length=255), nullable=False),
        sa.Column("sha256", sa.String(length=64), nullable=False),
        sa.Column("size_bytes", sa.BigInteger(), nullable=False),
        sa.Column("n_freq", sa.Integer(), nullable=False),
        sa.Column("f_min_hz", sa.Float(), nullable=False),
        sa.Column("f_max_hz", sa.Float(), nullable=False),
        sa.Column("outputs", sa.JSON(), nullable=False),
        sa.Column("inputs", sa.JSON(), nullable=False),
        sa.Column("units", sa.JSON(), nullable=False),
        sa.Column("has_structure_mass", sa.Boolean(), nullable=False),
        sa.Column("has_source_mass", sa.Boolean(), nullable=False),
        sa.Column("id", sa.Uuid(), nullable=False),
        sa.Column("created_by_id", sa.Uuid(), nullable=True),
        sa.Column("created_at", sa.DateTime(timezone=True), nullable=False),
        sa.Column("updated_at", sa.DateTime(timezone=True), nullable=False),
        sa.ForeignKeyConstraint(
            ["created_by_id"],
            ["users.id"],
            name=op.f("fk_budget_transfer_functions_created_by_id_users"),
            ondelete="SET NULL",
        ),
        sa.ForeignKeyConstraint(
            ["project_id"],
            ["projects.id"],
            name=op.f("fk_budget_transfer_functions_project_id_projects"),
            ondelete="CASCADE",
        ),
        sa.PrimaryKeyConstraint("id", name=op.f("pk_budget_transfer_functions")),
        sa.UniqueConstraint("project_id", "name", name="uq_budget_transfer_functions_name"),
    )
    with op.batch_alter_table("budget_transfer_functions", schema=None) as batch_op:
        batch_op.create_index(
            "ix_budget_transfer_functions_project_created", ["project_id", "created_at", "id"], unique=False
        )
        batch_op.create_index(
            batch_op.f("ix_budget_transfer_functions_project_id"), ["project_id"], unique=False
        )
        batch_op.create_index(batch_op.f("ix_budget_transfer_functions_sha256"), ["sha256"], unique=False)

    op.create_table(
        "budget_results",
        sa.Column("project_id", sa.Uuid(), nullable=False),
        sa.Column("scenario_id", sa.Uuid(), nullable=True),
        sa.Column("transfer_function_id", sa.Uuid(), nullable=True),
        sa.Column("verdict", sa.String(length=16), nullable=False),
        sa.Column("draft", sa.Boolean(), nullable=False),
        sa.Column("version_ids", sa.JSON(), nullable=False),
        sa.Column("id", sa.Uuid(), nullable=False),
        sa.Column("job_id", sa.Uuid(), nullable=True),
        sa.Column("params", sa.JSON(), nullable=False),
        sa.Column("inputs", sa.JSON(), nullable=False),
        sa.Column("software_version", sa.String(length=200), nullable=False),
        sa.Column("summary", sa.JSON(), nullable=False),
        sa.Column("result_sha256", sa.String(length=64), nullable=False),
        sa.Column("result_size_bytes", sa.BigInteger(), nullable=False),
        sa.Column("created_at", sa.DateTime(timezone=True), nullable=False),
        sa.ForeignKeyConstraint(
            ["project_id"],
            ["projects.id"],
            name=op.f("fk_budget_results_project_id_projects"),
            ondelete="CASCADE",
        ),
        sa.ForeignKeyConstraint(
            ["scenario_id"],
            ["budget_scenarios.id"],
            name=op.f("fk_budget_results_scenario_id_budget_scenarios"),
            ondelete="SET NULL",
        ),
        sa.ForeignKeyConstraint(
            ["transfer_function_id"],
            ["budget_transfer_functions.id"],
            name=op.f("fk_budget_results_transfer_function_id_budget_transfer_functions"),
            ondelete="SET NULL",
        ),
        sa.PrimaryKeyConstraint("id", name=op.f("pk_budget_results")),
        sa.UniqueConstraint("job_id", name=op.f("uq_budget_results_job_id")),
    )
    with op.batch_alter_table("budget_results", schema=None) as batch_op:
        batch_op.create_index(
            "ix_budget_results_project_created", ["project_id", "created_at", "id"], unique=False
        )
        batch_op.create_index(batch_op.f("ix_budget_results_project_id"), ["project_id"], unique=False)
        batch_op.create_index(batch_op.f("ix_budget_results_result_sha256"), ["result_sha256"], unique=False)
        batch_op.create_index(batch_op.f("ix_budget_results_scenario_id"), ["scenario_id"], unique=False)

    op.create_table(
        "budget_installations",
        sa.Column("project_id", sa.Uuid(), nullable=False),
        sa.Column("label", sa.String(length=64), nullable=False),
        sa.Column("group", sa.String(length=64), nullable=False),
        sa.Column("model_id", sa.Uuid(), nullable=False),
        sa.Column("model_version_id", sa.Uuid(), nullable=True),
        sa.Column("position_m", sa.JSON(), nullable=False),
        sa.Column("rotation", sa.JSON(), nullable=False),
        sa.Column("description", sa.Text(), nullable=False),
        sa.Column("id", sa.Uuid(), nullable=False),
        sa.Column("created_by_id", sa.Uuid(), nullable=True),
        sa.Column("created_at", sa.DateTime(timezone=True), nullable=False),
        sa.Column("updated_at", sa.DateTime(timezone=True), nullable=False),
        sa.ForeignKeyConstraint(
            ["created_by_id"],
            ["users.id"],
            name=op.f("fk_budget_installations_created_by_id_users"),
            ondelete="SET NULL",
        ),
        sa.ForeignKeyConstraint(
            ["model_id"],
            ["disturbance_models.id"],
            name=op.f("fk_budget_installations_model_id_disturbance_models"),
            ondelete="CASCADE",
        ),
        sa.ForeignKeyConstraint(
            ["model_version_id"],
            ["model_versions.id"],
            name=op.f("fk_budget_installations_model_version_id_model_versions"),
            ondelete="SET NULL",
        ),
        sa.ForeignKeyConstraint(
            ["project_id"],
            ["projects.id"],
            name=op.f("fk_budget_installations_project_id_projects"),
            ondelete="CASCADE",
        ),
        sa.PrimaryKeyConstraint("id", name=op.f("pk_budget_installations")),
        sa.UniqueConstraint("project_id", "label", name="uq_budget_installations_label"),
    )
    with op.batch_alter_table("budget_installations", schema=None) as batch_op:
        batch_op.create_index(batch_op.f("ix_budget_installations_model_id"), ["model_id"], unique=False)
        batch_op.create_index(
            "ix_budget_installations_project_created", ["project_id", "created_at", "id"], unique=False
        )
        batch_op.create_index(batch_op.f("ix_budget_installations_project_id"), ["project_id"], unique=False)


def downgrade() -> None:

    with op.batch_alter_table("budget_installations", schema=None) as batch_op:
        batch_op.drop_index(batch_op.f("ix_budget_installations_project_id"))
        batch_op.drop_index("ix_budget_installations_project_created")
        batch_op.drop_index(batch_op.f("ix_budget_installations_model_id"))

    op.drop_table("budget_installations")
    with op.batch_alter_table("budget_results", schema=None) as batch_op:
        batch_op.drop_index(batch_op.f("ix_budget_results_scenario_id"))
        batch_op.drop_index(batch_op.f("ix_budget_results_result_sha256"))
        batch_op.drop_index(batch_op.f("ix_budget_results_project_id"))
        batch_op.drop_index("ix_budget_results_project_created")

    op.drop_table("budget_results")
    with op.batch_alter_table("budget_transfer_functions", schema=None) as batch_op:
        batch_op.drop_index(batch_op.f("ix_budget_transfer_functions_sha256"))
        batch_op.drop_index(batch_op.f("ix_budget_transfer_functions_project_id"))
        batch_op.drop_index("ix_budget_transfer_functions_project_created")

    op.drop_table("budget_transfer_functions")
    with op.batch_alter_table("budget_scenarios", schema=None) as batch_op:
        batch_op.drop_index(batch_op.f("ix_budget_scenarios_project_id"))
        batch_op.drop_index("ix_budget_scenarios_project_created")

    op.drop_table("budget_scenarios")
    with op.batch_alter_table("budget_evaluation_points", schema=None) as batch_op:
        batch_op.drop_index(batch_op.f("ix_budget_evaluation_points_project_id"))
        batch_op.drop_index("ix_budget_evaluation_points_project_created")

    op.drop_table("budget_evaluation_points")
