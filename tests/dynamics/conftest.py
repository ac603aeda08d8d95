"""Fixtures of the dynamics API tests: one app per test module with the embedded job runner running, the
demo accounts signed in, and helpers to run a job through the API and read its dynamics result."""

from __future__ import annotations

import tempfile
import time
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pytest
from fastapi.testclient import TestClient
from sqlalchemy import delete

from dmhub.core.config import Settings
from dmhub.core.db import Base
from dmhub.demo.service import DemoData, load_demo
from dmhub.models import import_all_models

PERSONAS = ("supplier_a", "supplier_b", "reviewer", "viewer")


@dataclass
class World:
    app: Any
    demo: DemoData
    clients: dict[str, TestClient]
    extra: dict[str, Any] = field(default_factory=dict)

    @property
    def base(self) -> str:
        return f"/api/v1/projects/{self.demo.project_id}"

    @property
    def a(self) -> TestClient:
        return self.clients["supplier_a"]


@pytest.fixture(scope="module")
def world(database_url: str) -> Iterator[World]:
    tmp = Path(tempfile.mkdtemp(prefix="dmhub-dynamics-"))
    settings = Settings(
        environment="test",
        var_dir=tmp,
        database_url=database_url,
        blob_dir=tmp / "blobs",
        log_format="text",
        embedded_workers=2,
        job_poll_seconds=0.2,
        job_progress_interval_seconds=0.05,
    )
    from dmhub.main import create_app

    app = create_app(settings)
    try:
        with TestClient(app, base_url="http://127.0.0.1"):  # runs the lifespan: the embedded job runner
            with app.state.db.session() as s:
                demo = load_demo(s, settings=settings)
            clients = {}
            for key in PERSONAS:
                account = demo.account(key)
                c = TestClient(app, base_url="http://127.0.0.1")
                r = c.post(
                    "/api/v1/auth/sign-in", json={"email": account.email, "password": account.password}
                )
                assert r.status_code == 200, r.text
                c.headers["X-CSRF-Token"] = r.json()["csrf_token"]
                clients[key] = c
            yield World(app, demo, clients)
    finally:
        import_all_models()
        with app.state.db.session() as s:
            for table in reversed(Base.metadata.sorted_tables):
                s.execute(delete(table))
        app.state.db.dispose()


def start(client: TestClient, world: World, kind: str, params: dict[str, Any]) -> dict[str, Any]:
    r = client.post(f"{world.base}/jobs", json={"kind": kind, "params": params})
    assert r.status_code == 202, r.text
    body: dict[str, Any] = r.json()
    return body


def wait(client: TestClient, world: World, job_id: str, timeout: float = 120.0) -> dict[str, Any]:
    deadline = time.monotonic() + timeout
    while True:
        r = client.get(f"{world.base}/jobs/{job_id}")
        assert r.status_code == 200, r.text
        job: dict[str, Any] = r.json()
        if job["status"] in ("succeeded", "failed", "cancelled"):
            return job
        if time.monotonic() > deadline:
            raise AssertionError(f"job {job_id} did not finish in {timeout} s: {job}")
        time.sleep(0.05)


def run_job(client: TestClient, world: World, kind: str, params: dict[str, Any]) -> dict[str, Any]:
    """Start a job, wait for it to succeed, and return its job row (``result`` holds the result id)."""
    job = wait(client, world, start(client, world, kind, params)["id"])
    assert job["status"] == "succeeded", job
    return job


def refused(client: TestClient, world: World, kind: str, params: dict[str, Any]) -> dict[str, Any]:
    """A job request refused with 422 before any job exists."""
    before = client.get(f"{world.base}/jobs").json()
    r = client.post(f"{world.base}/jobs", json={"kind": kind, "params": params})
    assert r.status_code == 422, r.text
    assert r.headers["content-type"].startswith("application/problem+json")
    after = client.get(f"{world.base}/jobs").json()
    assert _count(after) == _count(before), "a refused request created a job"
    body: dict[str, Any] = r.json()
    return body


def _count(page: Any) -> int:
    if isinstance(page, dict):
        return int(page.get("total", len(page.get("items", []))))
    return len(page)


def locs(problem: dict[str, Any]) -> list[list[Any]]:
    return [e["loc"] for e in problem.get("errors", [])]
