"""A live ``dmhub serve`` for the fuzz suite: the test database with the demo data, and a bearer token per
caller kind (a site administrator and a supplier).

One server for the whole module (starting one per operation would cost more than the fuzzing); every
table is emptied when the module ends, as the ``app`` fixture does for the other tests.
"""

from __future__ import annotations

import os
import subprocess
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import pytest

from dmhub.core.config import Settings
from tests.jobs.conftest import serve, stop_process
from tests.support import empty_all_tables

CALLERS = ("site_admin", "supplier_a")


@dataclass(frozen=True)
class FuzzServer:
    base_url: str
    project_id: str
    tokens: dict[str, str]  # caller kind → bearer token


def _token(app: Any, user_id: Any) -> str:
    from dmhub.auth import service
    from dmhub.core.principal import Principal, TokenScope

    with app.state.db.session() as session:
        user = service.get_user_or_raise(session, user_id=user_id)
        _, secret = service.create_token(
            session,
            user=user,
            name="fuzz",
            scope=TokenScope.READ_WRITE,
            expires_days=1,
            actor=Principal.cli(user),
        )
    return str(secret)


@pytest.fixture(scope="module")
def fuzz_server(database_url: str, tmp_path_factory: pytest.TempPathFactory) -> Iterator[FuzzServer]:
    from dmhub.demo.service import load_demo
    from dmhub.main import create_app

    tmp = tmp_path_factory.mktemp("fuzz")
    settings = Settings(
        environment="test",
        var_dir=tmp,
        database_url=database_url,
        blob_dir=tmp / "blobs",
        log_format="text",
        embedded_workers=1,
    )
    app = create_app(settings)
    with app.state.db.session() as session:
        demo = load_demo(session, settings=settings)
    tokens = {key: _token(app, demo.user_ids[key]) for key in CALLERS}
    log_path = Path(tmp) / "serve.log"
    proc: subprocess.Popen[str] | None = None
    try:
        proc, base_url = serve(settings, log_path, DMHUB_HOST="127.0.0.1")
        yield FuzzServer(base_url=base_url, project_id=str(demo.project_id), tokens=tokens)
    finally:
        if proc is not None:
            stop_process(proc)
        if os.environ.get("DMHUB_FUZZ_SHOW_LOG"):
            print(log_path.read_text())
        empty_all_tables(app.state.db)
        app.state.db.dispose()


# --- the one-line summary ---------------------------------------------------------------------------------

_RESULTS: dict[str, dict[str, float]] = {}


def pytest_runtest_logreport(report: pytest.TestReport) -> None:
    if "tests/fuzz/" not in report.nodeid or "::test_api_as_" not in report.nodeid:
        return
    caller = report.nodeid.split("::test_api_as_", 1)[1].split("[", 1)[0]
    row = _RESULTS.setdefault(caller, {"operations": 0, "failed": 0, "seconds": 0.0})
    row["seconds"] += report.duration
    if report.when == "call" or (report.when == "setup" and report.outcome != "passed"):
        row["operations"] += 1
        row["failed"] += report.outcome == "failed"


def pytest_terminal_summary(terminalreporter: Any) -> None:
    if _RESULTS:
        parts = [
            f"{caller}: {int(r['operations'])} operations, {int(r['failed'])} failed, {r['seconds']:.0f} s"
            for caller, r in sorted(_RESULTS.items())
        ]
        terminalreporter.write_line("fuzz (seed 15, every check) — " + "; ".join(parts))
