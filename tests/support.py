"""Helpers shared by the test worlds (tests/conftest.py, tests/analyses, tests/disturbance_models,
tests/dynamics): signed-in clients, emptying the database, starting a job and waiting for it."""

from __future__ import annotations

import time
from typing import Any

from fastapi.testclient import TestClient
from sqlalchemy import delete

from dmhub.core.db import Base, Database
from dmhub.models import import_all_models

FINISHED = ("succeeded", "failed", "cancelled")


def signed_in(app: Any, email: str, password: str, *, csrf: bool = True) -> TestClient:
    """A client of ``app`` signed in with a browser session (and its CSRF token, unless ``csrf=False``)."""
    c = TestClient(app, base_url="http://127.0.0.1")
    r = c.post("/api/v1/auth/sign-in", json={"email": email, "password": password})
    assert r.status_code == 200, r.text
    if csrf:
        c.headers["X-CSRF-Token"] = r.json()["csrf_token"]
    return c


def empty_all_tables(db: Database) -> None:
    import_all_models()
    with db.session() as s:
        for table in reversed(Base.metadata.sorted_tables):
            s.execute(delete(table))


def start_job(client: TestClient, base: str, kind: str, params: dict[str, Any]) -> dict[str, Any]:
    """``POST {base}/jobs`` (base: ``/api/v1/projects/{id}``); asserts 202 and returns the job."""
    r = client.post(f"{base}/jobs", json={"kind": kind, "params": params})
    assert r.status_code == 202, r.text
    body: dict[str, Any] = r.json()
    return body


def wait_job(
    client: TestClient, base: str, job_id: str, *, timeout: float = 60.0, poll_s: float = 0.02
) -> dict[str, Any]:
    """Poll ``{base}/jobs/{job_id}`` until it has finished (succeeded, failed or cancelled)."""
    deadline = time.monotonic() + timeout
    while True:
        r = client.get(f"{base}/jobs/{job_id}")
        assert r.status_code == 200, r.text
        job: dict[str, Any] = r.json()
        if job["status"] in FINISHED:
            return job
        if time.monotonic() > deadline:
            raise AssertionError(f"job {job_id} did not finish in {timeout} s: {job}")
        time.sleep(poll_s)
