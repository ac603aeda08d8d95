"""Shared fixtures. The database backend is chosen by DMHUB_TEST_BACKEND:

- ``sqlite`` (default): a migrated SQLite file per test session;
- ``postgresql``: the database at DMHUB_TEST_DATABASE_URL (``make test`` runs the DB-backed tests again
  this way when the variable is set; ``.ci/run`` creates a fresh database for it).

Every test that touches the database (through ``database_url``) is marked ``uses_db`` automatically, so
the PostgreSQL pass selects exactly those with ``-m uses_db``.
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from pathlib import Path

import pytest
from sqlalchemy import delete

from dmhub.core.config import Settings
from dmhub.core.db import Base, Database
from dmhub.core.migrate import upgrade
from dmhub.models import import_all_models

REPO_ROOT = Path(__file__).resolve().parents[1]
SHARED_DIR = REPO_ROOT.parent / "shared"
BACKEND = os.environ.get("DMHUB_TEST_BACKEND", "sqlite")


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    for item in items:
        if "database_url" in getattr(item, "fixturenames", ()):
            item.add_marker(pytest.mark.uses_db)


def pytest_configure(config: pytest.Config) -> None:
    config.addinivalue_line("markers", "uses_db: touches the database (selected for the PostgreSQL pass)")


def pytest_report_header(config: pytest.Config) -> str:
    return f"dmhub database backend: {BACKEND}"


def _postgres_url() -> str:
    url = os.environ.get("DMHUB_TEST_DATABASE_URL")
    if not url:
        pytest.fail("DMHUB_TEST_BACKEND=postgresql needs DMHUB_TEST_DATABASE_URL")
    return url


@pytest.fixture(scope="session")
def database_url(tmp_path_factory: pytest.TempPathFactory) -> str:
    """A migrated, empty database for this test session."""
    if BACKEND == "postgresql":
        url = _postgres_url()
    else:
        url = f"sqlite:///{tmp_path_factory.mktemp('db') / 'test.sqlite3'}"
    upgrade(url)
    return url


@pytest.fixture
def settings(tmp_path: Path, database_url: str) -> Settings:
    return Settings(
        environment="test",
        var_dir=tmp_path,
        database_url=database_url,
        blob_dir=tmp_path / "blobs",
        log_format="text",
    )


@pytest.fixture
def app(settings: Settings) -> Iterator[object]:
    from dmhub.main import create_app

    application = create_app(settings)
    yield application
    _empty_all_tables(application.state.db)


@pytest.fixture
def client(app: object) -> Iterator[object]:
    from fastapi.testclient import TestClient

    with TestClient(app, base_url="http://127.0.0.1") as c:  # type: ignore[arg-type]
        yield c


def _empty_all_tables(db: Database) -> None:
    import_all_models()
    with db.session() as s:
        for table in reversed(Base.metadata.sorted_tables):
            s.execute(delete(table))
    db.dispose()
