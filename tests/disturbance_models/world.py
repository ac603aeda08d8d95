"""A shared test world for the model, requirement and compliance tests: one app per test module with the
embedded job runner running, the demo accounts, the demo wheel campaign (8 constant-speed runs 500–4000 rpm
at 3 kHz, backgrounds before/after) and the demo TYPE-M requirement loaded once, signed-in clients, and
helpers to run analyses through the API and to add synthetic recordings.

Each ``conftest.py`` of tests/disturbance_models, tests/requirements and tests/compliance imports the
``world`` fixture from here.
"""

from __future__ import annotations

import tempfile
import uuid
from collections.abc import Iterator
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import pytest
from fastapi.testclient import TestClient
from sqlalchemy import select

from dmhub.core.config import Settings
from dmhub.demo.requirements import load_demo_requirements
from dmhub.demo.service import DemoData, load_demo
from dmhub.demo.wheel_campaign import DemoCampaign, load_demo_campaign
from dmhub.equipment import schemas as eq_schemas
from dmhub.equipment import service as eq_service
from dmhub.measurements.models import Recording
from tests import support
from tests.support import empty_all_tables, signed_in, start_job, wait_job

PERSONAS = ("supplier_a", "supplier_b", "reviewer", "viewer", "admin")


@dataclass
class World:
    app: Any
    demo: DemoData
    campaign: DemoCampaign
    requirement_set_id: uuid.UUID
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

    @property
    def reviewer(self) -> TestClient:
        return self.clients["reviewer"]


@pytest.fixture(scope="module")
def world(database_url: str) -> Iterator[World]:
    tmp = Path(tempfile.mkdtemp(prefix="dmhub-models-"))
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
        with TestClient(app, base_url="http://127.0.0.1"):  # runs the lifespan: the job runner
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
                requirement = load_demo_requirements(
                    s, project_id=demo.project_id, actor_id=demo.user_ids["reviewer"]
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
            yield World(app, demo, campaign, requirement.requirement_set_id, recordings, clients)
    finally:
        empty_all_tables(app.state.db)
        app.state.db.dispose()


# --- jobs and analyses through the API -------------------------------------------------------------------


def start(client: TestClient, world: World, kind: str, params: dict[str, Any]) -> dict[str, Any]:
    return start_job(client, world.base, kind, params)


def wait(client: TestClient, world: World, job_id: str, timeout: float = 60.0) -> dict[str, Any]:
    return wait_job(client, world.base, job_id, timeout=timeout, poll_s=0.02)


def run_job(
    world: World, kind: str, params: dict[str, Any], client: TestClient | None = None
) -> dict[str, Any]:
    c = client or world.a
    job = wait(c, world, start(c, world, kind, params)["id"])
    assert job["status"] == "succeeded", job
    return job


def analyse(world: World, kind: str, params: dict[str, Any], client: TestClient | None = None) -> str:
    """Run an analysis job through the API; its analysis id."""
    return str(run_job(world, kind, params, client)["result"]["analysis_id"])


def comply(world: World, params: dict[str, Any], client: TestClient | None = None) -> dict[str, Any]:
    """Run a compliance job through the API; the report (GET …/compliance/{id})."""
    c = client or world.a
    job = run_job(world, "compliance", params, c)
    r = c.get(f"{world.base}/compliance/{job['result']['compliance_id']}")
    assert r.status_code == 200, r.text
    body: dict[str, Any] = r.json()
    return body


# --- models through the API ------------------------------------------------------------------------------


def new_model(
    world: World, *, name: str, item: str = "disturbance_vibration", equipment_id: Any = None
) -> str:
    eq = equipment_id or world.campaign.equipment_id
    r = world.a.post(f"{world.base}/equipment/{eq}/models", json={"item": item, "name": name})
    assert r.status_code == 201, r.text
    return str(r.json()["id"])


def new_version(world: World, model_id: str, body: dict[str, Any]) -> dict[str, Any]:
    r = world.a.post(f"{world.base}/models/{model_id}/versions", json=body)
    assert r.status_code == 201, r.text
    out: dict[str, Any] = r.json()
    return out


# --- synthetic data --------------------------------------------------------------------------------------


def add_equipment(
    world: World, *, name: str, organisation: str = "supplier_a", serial: str = ""
) -> uuid.UUID:
    with world.app.state.db.session() as s:
        eq = eq_service.create(
            session=s,
            project_id=world.demo.project_id,
            organisation_id=world.demo.organisation_ids[organisation],
            data=eq_schemas.EquipmentCreate(kind="reaction_wheel", name=name, serial=serial),
        )
        return eq.id


def add_recording(world: World, **kwargs: Any) -> tuple[uuid.UUID, uuid.UUID]:
    """A run with one ingested recording in the equipment's first campaign (:func:`tests.support.add_recording`);
    returns (run id, recording id)."""
    return support.add_recording(world.app, **kwargs)


def problem_locs(body: dict[str, Any]) -> list[list[Any]]:
    return [e["loc"] for e in body.get("errors", [])]
