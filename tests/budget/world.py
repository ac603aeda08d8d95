"""The budget test world: one app per test module with the embedded job runner, the demo accounts and
project, and the budget demo (:func:`dmhub.demo.budget.load_demo_budget`) loaded once; signed-in
clients of every persona."""

from __future__ import annotations

import tempfile
import uuid
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pytest
from fastapi.testclient import TestClient

from dmhub.core.config import Settings
from dmhub.demo.budget import DemoBudget, load_demo_budget
from dmhub.demo.service import DemoData, load_demo
from tests.support import empty_all_tables, signed_in

PERSONAS = ("supplier_a", "supplier_b", "reviewer", "viewer", "admin")


@dataclass
class World:
    app: Any
    demo: DemoData
    budget: DemoBudget
    clients: dict[str, TestClient]
    extra: dict[str, Any] = field(default_factory=dict)

    @property
    def base(self) -> str:
        return f"/api/v1/projects/{self.demo.project_id}"

    @property
    def b(self) -> str:
        return f"{self.base}/budget"

    @property
    def reviewer(self) -> TestClient:
        return self.clients["reviewer"]


@pytest.fixture(scope="module")
def world(database_url: str) -> Iterator[World]:
    tmp = Path(tempfile.mkdtemp(prefix="dmhub-budget-"))
    settings = Settings(
        environment="test",
        var_dir=tmp,
        database_url=database_url,
        blob_dir=tmp / "blobs",
        log_format="text",
        embedded_workers=1,
        job_poll_seconds=0.2,
        job_progress_interval_seconds=0.05,
    )
    from dmhub.main import create_app

    app = create_app(settings)
    try:
        with TestClient(app, base_url="http://127.0.0.1"):
            with app.state.db.session() as s:
                demo = load_demo(s, settings=settings)
            with app.state.db.session() as s:
                budget = load_demo_budget(s, settings=settings, demo=demo)
            clients = {}
            for key in PERSONAS:
                account = demo.account(key)
                clients[key] = signed_in(app, account.email, account.password)
            yield World(app, demo, budget, clients)
    finally:
        empty_all_tables(app.state.db)
        app.state.db.dispose()


def problem_locs(body: dict[str, Any]) -> list[list[Any]]:
    return [e["loc"] for e in body.get("errors", [])]


def some_id() -> str:
    return str(uuid.uuid4())
