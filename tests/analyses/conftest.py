"""Fixtures of the analysis tests: one app per test module with the embedded job runner running, the demo
accounts and the demo wheel campaign (TYPE-M-like wheel, 8 constant-speed runs 500–4000 rpm at 3 kHz and
background runs before/after) loaded once, signed-in clients, and helpers to run an analysis through the
API and read recordings independently of the analysis code (``read_canonical``)."""

from __future__ import annotations

import tempfile
import uuid
from collections.abc import Iterator, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import pytest
from fastapi.testclient import TestClient
from sqlalchemy import select

from dmhub.core.config import Settings
from dmhub.demo.service import DemoData, load_demo
from dmhub.demo.wheel_campaign import DemoCampaign, load_demo_campaign
from dmhub.equipment import schemas as eq_schemas
from dmhub.equipment import service as eq_service
from dmhub.ingest.canonical import read_canonical
from dmhub.measurements.models import Recording, Run
from tests import support
from tests.support import empty_all_tables, signed_in, start_job, wait_job

PERSONAS = ("supplier_a", "supplier_b", "reviewer", "viewer")


@dataclass
class World:
    app: Any
    demo: DemoData
    campaign: DemoCampaign
    recordings: dict[str, uuid.UUID]  # run name → its recording
    clients: dict[str, TestClient]
    extra: dict[str, Any] = field(default_factory=dict)

    @property
    def base(self) -> str:
        return f"/api/v1/projects/{self.demo.project_id}"

    def rec(self, run_name: str) -> str:
        return str(self.recordings[run_name])

    def run_id(self, run_name: str) -> str:
        return str(self.campaign.run_ids[run_name])

    @property
    def a(self) -> TestClient:
        return self.clients["supplier_a"]


@pytest.fixture(scope="module")
def world(database_url: str) -> Iterator[World]:
    tmp = Path(tempfile.mkdtemp(prefix="dmhub-analyses-"))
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
        with TestClient(app, base_url="http://127.0.0.1") as lifespan_client:  # runs the job runner
            with app.state.db.session() as s:
                demo = load_demo(s, settings=settings)
            with app.state.db.session() as s:
                campaign = load_demo_campaign(
                    s,
                    settings=settings,
                    project_id=demo.project_id,
                    organisation_id=demo.organisation_ids["supplier_a"],
                    actor_id=demo.user_ids["supplier_a"],
                )
            with app.state.db.session() as s:
                recordings = {
                    name: s.scalars(select(Recording.id).where(Recording.run_id == run_id)).one()
                    for name, run_id in campaign.run_ids.items()
                }
            clients = {}
            for key in PERSONAS:
                account = demo.account(key)
                clients[key] = signed_in(app, account.email, account.password)
            assert lifespan_client is not None
            yield World(app, demo, campaign, recordings, clients)
    finally:
        empty_all_tables(app.state.db)
        app.state.db.dispose()


# --- running analyses through the API ------------------------------------------------------------------


def start(client: TestClient, world: World, kind: str, params: dict[str, Any]) -> dict[str, Any]:
    return start_job(client, world.base, kind, params)


def wait(client: TestClient, world: World, job_id: str, timeout: float = 60.0) -> dict[str, Any]:
    return wait_job(client, world.base, job_id, timeout=timeout, poll_s=0.02)


def analyse(
    world: World, kind: str, params: dict[str, Any], client: TestClient | None = None
) -> dict[str, Any]:
    """Start a job, wait for it, and return the analysis (GET …/analyses/{id})."""
    c = client or world.a
    job = wait(c, world, start(c, world, kind, params)["id"])
    assert job["status"] == "succeeded", job
    analysis_id = job["result"]["analysis_id"]
    r = c.get(f"{world.base}/analyses/{analysis_id}")
    assert r.status_code == 200, r.text
    body: dict[str, Any] = r.json()
    body["_job"] = job
    return body


def refused(
    world: World, kind: str, params: dict[str, Any], client: TestClient | None = None
) -> dict[str, Any]:
    """A request that must be refused with 422 before any job exists."""
    c = client or world.a
    before = c.get(f"{world.base}/jobs").json()
    r = c.post(f"{world.base}/jobs", json={"kind": kind, "params": params})
    assert r.status_code == 422, r.text
    assert r.headers["content-type"].startswith("application/problem+json")
    after = c.get(f"{world.base}/jobs").json()
    assert _count(after) == _count(before), "a refused request created a job"
    body: dict[str, Any] = r.json()
    return body


def _count(page: Any) -> int:
    if isinstance(page, dict):
        return int(page.get("total", len(page.get("items", []))))
    return len(page)


def locs(problem: dict[str, Any]) -> list[list[Any]]:
    return [e["loc"] for e in problem.get("errors", [])]


def download_h5(world: World, analysis_id: str, client: TestClient | None = None, **params: Any) -> bytes:
    c = client or world.a
    r = c.get(f"{world.base}/analyses/{analysis_id}/data", params={"format": "h5", **params})
    assert r.status_code == 200, r.text
    return r.content


def result_of(world: World, analysis_id: str) -> Any:
    import io

    from dmhub.analyses.results import read_hdf5

    return read_hdf5(io.BytesIO(download_h5(world, analysis_id)))


# --- data, read independently of the analysis code -------------------------------------------------------


def recording_array(
    world: World, recording_id: str | uuid.UUID, channels: Sequence[str] | None = None
) -> tuple[np.ndarray, float]:
    with world.app.state.db.session() as s:
        rec = s.get(Recording, uuid.UUID(str(recording_id)))
        sha = rec.content_sha256
    data = read_canonical(world.app.state.blobs.path_for(sha))
    if channels is not None:
        data = data.select(list(channels))
    return data.to_array().astype(np.float64), data.fs_hz


def add_recording(world: World, **kwargs: Any) -> tuple[uuid.UUID, uuid.UUID]:
    """A run with one ingested recording in the equipment's first campaign (:func:`tests.support.add_recording`);
    returns (run id, recording id)."""
    return support.add_recording(world.app, **kwargs)


def add_equipment(
    world: World,
    *,
    name: str,
    kind: str = "reaction_wheel",
    organisation: str = "supplier_a",
    properties: Any = None,
) -> uuid.UUID:
    with world.app.state.db.session() as s:
        eq = eq_service.create(
            session=s,
            project_id=world.demo.project_id,
            organisation_id=world.demo.organisation_ids[organisation],
            data=eq_schemas.EquipmentCreate(kind=kind, name=name, properties=properties),  # type: ignore[arg-type]
        )
        return eq.id


def run_of(world: World, run_id: uuid.UUID) -> Run:
    with world.app.state.db.session() as s:
        run = s.get(Run, run_id)
        assert run is not None
        return run
