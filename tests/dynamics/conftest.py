"""Fixtures of the dynamics API tests: one app per test module with the embedded job runner running, the
demo accounts signed in, and helpers to run a job through the API and read its dynamics result."""

from __future__ import annotations

import tempfile
from collections.abc import Iterator
from contextlib import contextmanager
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pytest
from fastapi.testclient import TestClient

from dmhub.core.config import Settings
from dmhub.demo.service import DemoData, load_demo
from tests.support import empty_all_tables, signed_in, start_job, wait_job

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
                clients[key] = signed_in(app, account.email, account.password)
            yield World(app, demo, clients)
    finally:
        empty_all_tables(app.state.db)
        app.state.db.dispose()


def start(client: TestClient, world: World, kind: str, params: dict[str, Any]) -> dict[str, Any]:
    return start_job(client, world.base, kind, params)


def wait(client: TestClient, world: World, job_id: str, timeout: float = 120.0) -> dict[str, Any]:
    return wait_job(client, world.base, job_id, timeout=timeout, poll_s=0.05)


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


@contextmanager
def memory_limit(world: World, limit_bytes: int) -> Iterator[None]:
    """The app's ``job_max_memory_bytes`` (DMHUB_JOB_MAX_MEMORY_BYTES) set to ``limit_bytes`` meanwhile."""
    original = world.app.state.settings
    world.app.state.settings = original.model_copy(update={"job_max_memory_bytes": limit_bytes})
    try:
        yield
    finally:
        world.app.state.settings = original


def refused_for_memory(problem: dict[str, Any], loc: list[Any], limit: str) -> str:
    """The message of the memory refusal at ``loc``: it names the estimate and the limit."""
    assert ["body", "params", *loc] in locs(problem), problem
    msg = next(e["msg"] for e in problem["errors"] if e["loc"] == ["body", "params", *loc])
    assert "of working memory" in msg and f"the limit is {limit} (DMHUB_JOB_MAX_MEMORY_BYTES)" in msg, msg
    assert "needs ≈ " in msg, msg
    return str(msg)
