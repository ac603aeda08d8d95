"""Alembic migrations: upgrade → downgrade → upgrade works, and the ORM agrees with the migrations."""

from __future__ import annotations

import os
import uuid
from collections.abc import Iterator

import pytest
from alembic.autogenerate import compare_metadata
from alembic.migration import MigrationContext
from sqlalchemy import create_engine, inspect, text
from sqlalchemy.engine import make_url

from dmhub.core.db import Base, make_engine, normalise_url
from dmhub.core.migrate import current_heads, downgrade, upgrade
from dmhub.models import import_all_models

BACKEND = os.environ.get("DMHUB_TEST_BACKEND", "sqlite")


@pytest.fixture
def scratch_url(tmp_path, database_url: str) -> Iterator[str]:  # type: ignore[no-untyped-def]
    """A separate, empty database of the backend under test (its own file, or its own PG database)."""
    if BACKEND != "postgresql":
        yield f"sqlite:///{tmp_path / 'scratch.sqlite3'}"
        return
    base = make_url(normalise_url(database_url))
    name = f"dmhub_mig_{uuid.uuid4().hex[:10]}"
    admin = create_engine(base.set(database="postgres"), isolation_level="AUTOCOMMIT")
    with admin.connect() as conn:
        conn.execute(text(f'CREATE DATABASE "{name}"'))
    try:
        yield base.set(database=name).render_as_string(hide_password=False)
    finally:
        with admin.connect() as conn:
            conn.execute(text(f'DROP DATABASE IF EXISTS "{name}" WITH (FORCE)'))
        admin.dispose()


def user_tables(url: str) -> set[str]:
    engine = make_engine(url)
    try:
        return set(inspect(engine).get_table_names()) - {"alembic_version"}
    finally:
        engine.dispose()


def test_upgrade_downgrade_upgrade(scratch_url: str) -> None:
    import_all_models()
    upgrade(scratch_url)
    after_first = user_tables(scratch_url)
    assert after_first == set(Base.metadata.tables)
    downgrade(scratch_url, "base")
    assert user_tables(scratch_url) == set()
    upgrade(scratch_url)
    assert user_tables(scratch_url) == after_first
    engine = make_engine(scratch_url)
    with engine.connect() as conn:
        version = conn.execute(text("SELECT version_num FROM alembic_version")).scalar_one()
    engine.dispose()
    assert [version] == current_heads(scratch_url)


def test_orm_and_migrations_agree(database_url: str) -> None:
    """Autogenerate against the migrated database finds nothing to change."""
    import_all_models()
    engine = make_engine(database_url)
    with engine.connect() as conn:
        ctx = MigrationContext.configure(conn, opts={"compare_type": True, "compare_server_default": True})
        diff = compare_metadata(ctx, Base.metadata)
    engine.dispose()
    assert diff == [], f"the ORM and the migrations differ; generate a revision: {diff}"


def test_single_head(database_url: str) -> None:
    assert len(current_heads(database_url)) == 1
