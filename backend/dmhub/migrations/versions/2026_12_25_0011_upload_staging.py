"""upload staging: uploads say whether their client can resume them (single-request uploads cannot)

Staged bytes move from the blob store's temporary folder (swept by age) to its staging folder (kept as long
as the upload row); `staging_path` keeps naming the file.

Revision ID: 0011
Revises: 0010
Create Date: 2026-12-25
"""

from __future__ import annotations

from collections.abc import Sequence

import sqlalchemy as sa
from alembic import op

revision: str = "0011"
down_revision: str | None = "0010"
branch_labels: str | Sequence[str] | None = None
depends_on: str | Sequence[str] | None = None


def upgrade() -> None:
    with op.batch_alter_table("uploads") as batch_op:
        batch_op.add_column(sa.Column("resumable", sa.Boolean(), server_default=sa.true(), nullable=False))


def downgrade() -> None:
    with op.batch_alter_table("uploads") as batch_op:
        batch_op.drop_column("resumable")
