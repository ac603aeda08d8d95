"""Helpers shared by the test worlds (tests/conftest.py, tests/analyses, tests/disturbance_models,
tests/dynamics): signed-in clients, emptying the database, starting a job and waiting for it, adding a
synthetic recording."""

from __future__ import annotations

import tempfile
import time
import uuid
from collections.abc import Sequence
from pathlib import Path
from typing import Any

import numpy as np
from fastapi.testclient import TestClient
from sqlalchemy import delete, select

from dmhub.core.db import Base, Database
from dmhub.equipment.models import Equipment
from dmhub.measurements import schemas as m_schemas
from dmhub.measurements import service as m_service
from dmhub.measurements import uploads as m_uploads
from dmhub.measurements.models import Campaign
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


def add_recording(
    app: Any,
    *,
    equipment_id: uuid.UUID,
    run_name: str,
    data: np.ndarray,
    names: Sequence[str],
    units: Sequence[str],
    fs_hz: float,
    condition: dict[str, Any] | None = None,
    role: str = "operating",
    campaign_method: str = "dynamometer_6axis",
) -> tuple[uuid.UUID, uuid.UUID]:
    """A run (in the equipment's first campaign, created when missing) with one recording ingested from an
    NPZ of ``data`` through the upload path; returns (run id, recording id)."""
    settings = app.state.settings
    with app.state.db.session() as s:
        equipment = s.get(Equipment, equipment_id)
        campaign = s.scalars(select(Campaign).where(Campaign.equipment_id == equipment_id)).first()
        if campaign is None:
            campaign = m_service.create_campaign(
                session=s,
                equipment=equipment,
                data=m_schemas.CampaignCreate(
                    name="test campaign", date="2026-12-01", method=campaign_method
                ),  # type: ignore[arg-type]
            )
        run = m_service.create_run(
            session=s,
            campaign=campaign,
            data=m_schemas.RunCreate(
                name=run_name,
                role=role,  # type: ignore[arg-type]
                condition=m_schemas.OperatingCondition(**(condition or {})),
            ),
        )
        with tempfile.TemporaryDirectory() as tmp:
            path = Path(tmp) / f"{uuid.uuid4().hex}.npz"
            np.savez(
                path,
                data=data,
                channel_names=np.array(list(names)),
                units=np.array(list(units)),
                fs_hz=np.array(fs_hz),
            )
            outcome = m_uploads.ingest_local_file(
                session=s,
                blobs=app.state.blobs,
                equipment=equipment,
                run=run,
                source=path,
                max_bytes=settings.max_upload_bytes,
                actor_id=None,
            )
        assert outcome.problem is None, outcome.problem.detail if outcome.problem else ""
        assert outcome.recording is not None
        return run.id, outcome.recording.id
