"""Shared fixtures. The database backend is chosen by DMHUB_TEST_BACKEND:

- ``sqlite`` (default): a migrated SQLite file per test session;
- ``postgresql``: the database at DMHUB_TEST_DATABASE_URL (``make test`` runs the DB-backed tests again
  this way when the variable is set; ``.ci/run`` creates a fresh database for it).

Every test that touches the database (through ``database_url``) is marked ``uses_db`` automatically, so
the PostgreSQL pass selects exactly those with ``-m uses_db``.

Hypothesis runs derandomized (the same examples every run, so CI cannot fail on a lucky draw);
``HYPOTHESIS_PROFILE=explore`` draws fresh random examples, to hunt for new counterexamples locally.
"""

from __future__ import annotations

import os
from collections.abc import Iterator
from pathlib import Path

import pytest
from hypothesis import settings as hypothesis_settings

from dmhub.core.config import Settings
from dmhub.core.db import Database
from dmhub.core.migrate import upgrade
from tests import status_recorder
from tests.support import empty_all_tables, signed_in

REPO_ROOT = Path(__file__).resolve().parents[1]
SHARED_DIR = REPO_ROOT.parent / "shared"
BACKEND = os.environ.get("DMHUB_TEST_BACKEND", "sqlite")

hypothesis_settings.register_profile("ci", derandomize=True, database=None)
hypothesis_settings.register_profile("explore", max_examples=500)
hypothesis_settings.load_profile(os.environ.get("HYPOTHESIS_PROFILE", "ci"))


def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    for item in items:
        if "database_url" in getattr(item, "fixturenames", ()):
            item.add_marker(pytest.mark.uses_db)


def pytest_configure(config: pytest.Config) -> None:
    config.addinivalue_line("markers", "uses_db: touches the database (selected for the PostgreSQL pass)")
    status_recorder.install()


def pytest_sessionfinish(session: pytest.Session, exitstatus: int) -> None:
    """Fail the run when a route answered a status its OpenAPI responses do not list (tests/status_recorder)."""
    problems = status_recorder.undocumented()
    if not problems:
        return
    reporter = session.config.pluginmanager.get_plugin("terminalreporter")
    text = "statuses answered but not in the OpenAPI document (tests/status_recorder.py):\n  " + "\n  ".join(
        problems
    )
    if reporter is not None:
        reporter.write_sep("=", "undocumented statuses", red=True)
        reporter.write_line(text)
    else:
        print(text)
    session.exitstatus = pytest.ExitCode.TESTS_FAILED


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
    empty_all_tables(db)
    db.dispose()


# --- accounts, projects and permissions (dmhub.auth, dmhub.projects, dmhub.demo) ----------------------


@pytest.fixture(scope="session", autouse=True)
def _fast_password_hashing() -> Iterator[None]:
    """argon2id at its lowest cost in tests only; the Settings defaults keep the real cost elsewhere.
    Set in the environment so that `dmhub` subprocesses started by tests inherit it too."""
    with pytest.MonkeyPatch.context() as mp:
        mp.setenv("DMHUB_ARGON2_TIME_COST", "1")
        mp.setenv("DMHUB_ARGON2_MEMORY_KIB", "8")
        mp.setenv("DMHUB_ARGON2_PARALLELISM", "1")
        yield


@pytest.fixture
def demo(app: object) -> object:
    """The demo data (``dmhub demo``) loaded into the test database: a ``DemoData`` with the project id,
    organisation ids and one account per role (keys: site_admin, admin, reviewer, viewer, supplier_a,
    supplier_b; ``demo.account(key).password``)."""
    from dmhub.demo.service import load_demo

    with app.state.db.session() as session:  # type: ignore[attr-defined]
        return load_demo(session, settings=app.state.settings)  # type: ignore[attr-defined]


@pytest.fixture
def client_as(app: object, demo: object) -> object:
    """``client_as("supplier_a")``: a TestClient signed in as a demo account through the real sign-in
    (session cookie), with its ``X-CSRF-Token`` header preset (``csrf=False`` to leave it out)."""
    from fastapi.testclient import TestClient

    def make(key: str, *, csrf: bool = True) -> TestClient:
        account = demo.account(key)  # type: ignore[attr-defined]
        return signed_in(app, account.email, account.password, csrf=csrf)

    return make


@pytest.fixture
def bearer_as(app: object, demo: object) -> object:
    """``bearer_as("reviewer", "read")``: a TestClient that authenticates with a new personal API token
    of a demo account (``Authorization: Bearer …``), no cookie."""
    from fastapi.testclient import TestClient

    from dmhub.auth import service
    from dmhub.core.principal import Principal, TokenScope

    def make(key: str, scope: str = "read-write") -> TestClient:
        with app.state.db.session() as session:  # type: ignore[attr-defined]
            user = service.get_user_or_raise(session, user_id=demo.user_ids[key])  # type: ignore[attr-defined]
            _, secret = service.create_token(
                session,
                user=user,
                name=f"test {scope}",
                scope=TokenScope(scope),
                expires_days=1,
                actor=Principal.cli(user),
            )
        return TestClient(app, base_url="http://127.0.0.1", headers={"Authorization": f"Bearer {secret}"})  # type: ignore[arg-type]

    return make
