"""The audit log records an upload and the start of an analysis (who did what to which object, when and from
where): a supplier uploads a CSV recording and runs a spectrum job through the HTTP API, and a reviewer
finds the events through the project's audit log endpoint."""

from __future__ import annotations

import hashlib
from datetime import datetime, timedelta
from typing import Any

import numpy as np
import pytest
from fastapi.testclient import TestClient

from dmhub.core.sqltypes import utcnow
from tests.equipment.test_equipment_api import WHEEL
from tests.support import start_job, wait_job

USER_AGENT = "audit-probe/1.0"
FILENAME = "rw-a 3000rpm.csv"


def csv_recording(n: int = 3000, fs: float = 1000.0) -> bytes:
    t = np.arange(n) / fs
    fx = 0.01 * np.sin(2 * np.pi * 50 * t)
    fz = 0.02 * np.cos(2 * np.pi * 120 * t)
    lines = ["time [s],Fx [N],Fz [N]"] + [
        f"{a:.9g},{b:.9g},{c:.9g}" for a, b, c in zip(t, fx, fz, strict=True)
    ]
    return ("\n".join(lines) + "\n").encode()


def a_run(supplier: TestClient, base: str) -> str:
    eq = supplier.post(f"{base}/equipment", json=WHEEL)
    assert eq.status_code == 201, eq.text
    camp = supplier.post(
        f"{base}/equipment/{eq.json()['id']}/campaigns",
        json={"name": "EM disturbance test", "date": "2026-11-02", "method": "dynamometer_6axis"},
    )
    assert camp.status_code == 201, camp.text
    run = supplier.post(
        f"{base}/campaigns/{camp.json()['id']}/runs",
        json={"name": "3000 rpm", "condition": {"speed_rpm": 3000, "mode": "constant_speed"}},
    )
    assert run.status_code == 201, run.text
    run_id: str = run.json()["id"]
    return run_id


def only(reviewer: TestClient, base: str, **params: Any) -> dict[str, Any]:
    r = reviewer.get(f"{base}/audit", params=params)
    assert r.status_code == 200, r.text
    page = r.json()
    assert page["total"] == 1, page
    event: dict[str, Any] = page["items"][0]
    return event


def recent(event: dict[str, Any]) -> bool:
    occurred = datetime.fromisoformat(event["occurred_at"].replace("Z", "+00:00"))
    return occurred.tzinfo is not None and abs(utcnow() - occurred) < timedelta(minutes=1)


@pytest.fixture
def uploaded_and_analysed(client: TestClient, client_as: Any, demo: Any) -> dict[str, Any]:
    """``client`` runs the app's lifespan, i.e. the embedded job runner."""
    assert client is not None
    supplier = client_as("supplier_a")
    supplier.headers["User-Agent"] = USER_AGENT
    base = f"/api/v1/projects/{demo.project_id}"
    data = csv_recording()
    r = supplier.post(
        f"{base}/runs/{a_run(supplier, base)}/recordings",
        params={"filename": FILENAME},
        content=data,
        headers={"content-type": "application/octet-stream"},
    )
    assert r.status_code == 201, r.text
    recording = r.json()
    job = start_job(supplier, base, "spectrum", {"recording_id": recording["id"]})
    done = wait_job(supplier, base, job["id"])
    assert done["status"] == "succeeded", done
    return {
        "base": base,
        "recording": recording,
        "sha256": hashlib.sha256(data).hexdigest(),
        "job": done,
        "analysis_id": done["result"]["analysis_id"],
    }


def test_the_upload_is_audited_with_who_what_which_when_and_where(
    uploaded_and_analysed: dict[str, Any], client_as: Any, demo: Any
) -> None:
    w = uploaded_and_analysed
    event = only(client_as("reviewer"), w["base"], action="recording.uploaded")
    assert event["object_id"] == w["recording"]["id"]
    assert event["object_type"] == "recordings"  # the table name: Recording has no audit_type
    assert event["project_id"] == str(demo.project_id)
    assert event["actor_user_id"] == str(demo.user_ids["supplier_a"])
    assert event["actor_email"] == demo.account("supplier_a").email
    assert event["auth_method"] == "session" and event["token_id"] is None
    assert event["client_ip"] == "testclient" and event["user_agent"] == USER_AGENT
    assert event["details"] == {"filename": FILENAME, "sha256": w["sha256"]}
    assert recent(event)


def test_the_job_start_is_audited_with_who_and_where(
    uploaded_and_analysed: dict[str, Any], client_as: Any, demo: Any
) -> None:
    w = uploaded_and_analysed
    event = only(client_as("reviewer"), w["base"], action="job.created")
    assert (event["object_type"], event["object_id"]) == ("job", w["job"]["id"])
    assert event["project_id"] == str(demo.project_id)
    assert event["actor_user_id"] == str(demo.user_ids["supplier_a"])
    assert event["actor_email"] == demo.account("supplier_a").email
    assert event["auth_method"] == "session"
    assert event["client_ip"] == "testclient" and event["user_agent"] == USER_AGENT
    assert event["details"] == {"kind": "spectrum"}
    assert recent(event)


def test_the_analysis_creation_is_audited_and_names_its_job(
    uploaded_and_analysed: dict[str, Any], client_as: Any, demo: Any
) -> None:
    w = uploaded_and_analysed
    reviewer = client_as("reviewer")
    event = only(reviewer, w["base"], action="analysis.created")
    assert (event["object_type"], event["object_id"]) == ("analysis", w["analysis_id"])
    assert event["project_id"] == str(demo.project_id)
    assert {k: event["details"][k] for k in ("kind", "job_id")} == {
        "kind": "spectrum",
        "job_id": w["job"]["id"],
    }
    assert recent(event)
    # from where is reached through the job that made it
    started = only(reviewer, w["base"], object_type="job", object_id=event["details"]["job_id"])
    assert started["action"] == "job.created"
    assert started["actor_user_id"] == str(demo.user_ids["supplier_a"])
    # the order of the log: upload, job start, analysis (newest first)
    actions = [
        e["action"]
        for e in reviewer.get(w["base"] + "/audit", params={"limit": 500}).json()["items"]
        if e["action"] in ("recording.uploaded", "job.created", "analysis.created")
    ]
    assert actions == ["analysis.created", "job.created", "recording.uploaded"]


def test_the_analysis_creation_names_who_asked_for_it_and_the_worker(
    uploaded_and_analysed: dict[str, Any], client_as: Any, demo: Any
) -> None:
    """Recorded by the worker on behalf of the requester; where the request came from is on the job.created
    event the analysis names."""
    w = uploaded_and_analysed
    reviewer = client_as("reviewer")
    event = only(reviewer, w["base"], action="analysis.created")
    assert event["actor_user_id"] == str(demo.user_ids["supplier_a"])
    assert event["auth_method"] == "job"
    assert event["details"]["worker"]
    started = only(reviewer, w["base"], action="job.created")
    assert event["details"]["job_id"] == started["object_id"]
    assert started["client_ip"] == "testclient"
