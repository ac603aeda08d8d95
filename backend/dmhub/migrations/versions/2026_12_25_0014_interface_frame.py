"""equipment: the interface frame in numbers (origin and axes in the unit's mechanical frame)

The ``interface`` JSON column gains three optional keys — ``mechanical_frame``, ``origin_m`` and
``axes_in_mechanical_frame`` — read as null where absent, so the upgrade changes no row. The downgrade
strips them: the older code reads ``interface`` with ``extra="forbid"`` and would refuse a row that has them.

Revision ID: 0014
Revises: 0012
Create Date: 2026-12-25
"""

from __future__ import annotations

import json
from collections.abc import Sequence

import sqlalchemy as sa
from alembic import op

revision: str = "0014"
down_revision: str | None = "0013"
branch_labels: str | Sequence[str] | None = None
depends_on: str | Sequence[str] | None = None

NEW_KEYS = ("mechanical_frame", "origin_m", "axes_in_mechanical_frame")


def upgrade() -> None:
    """Nothing to rewrite: the new keys are optional and absent means null."""


def downgrade() -> None:
    conn = op.get_bind()
    equipment = sa.table("equipment", sa.column("id", sa.Uuid), sa.column("interface", sa.JSON))
    for row in conn.execute(sa.select(equipment.c.id, equipment.c.interface)).all():
        value = row.interface
        if isinstance(value, str):  # a driver that hands JSON back as text
            value = json.loads(value)
        if isinstance(value, dict) and any(k in value for k in NEW_KEYS):
            kept = {k: v for k, v in value.items() if k not in NEW_KEYS}
            conn.execute(sa.update(equipment).where(equipment.c.id == row.id).values(interface=kept))
