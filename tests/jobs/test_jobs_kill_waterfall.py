"""SIGKILL of `dmhub serve` in the middle of a long *waterfall* (the real analysis kind, over the demo
wheel campaign): a new server on the same database retries it within the lease, and the result is the
same, bit for bit, as an undisturbed run; nothing half-written is visible in between."""

from __future__ import annotations

import signal
import time
from pathlib import Path
from typing import Any

import pytest
from fastapi.testclient import TestClient

from dmhub.demo.wheel_campaign import load_demo_campaign
from tests.jobs.conftest import make_settings, poll, start, stop_process, wait_for
from tests.jobs.test_jobs_kill_serve import _serve

# Short segments zero-padded to a long FFT: many big FFTs per run, so the job runs long enough (seconds) to be killed half-way.
SLOW_WATERFALL = {
    "segment_samples": 256,
    "overlap": 0.5,
    "nfft": 32768,
    "window": "hanning",
    "channels": ["Fx", "Mz"],
}


@pytest.mark.slow
def test_sigkill_mid_waterfall_is_retried_with_the_same_result(
    app: Any, client_as: Any, demo: Any, tmp_path: Path, database_url: str, jobs_blob_dir: Path
) -> None:
    served = make_settings(tmp_path / "served", database_url, jobs_blob_dir, embedded_workers=1)
    with app.state.db.session() as s:
        campaign = load_demo_campaign(
            s,
            settings=served,
            project_id=demo.project_id,
            organisation_id=demo.organisation_ids["supplier_a"],
            actor_id=demo.user_ids["supplier_a"],
        )
    runs = [str(i) for name, i in campaign.run_ids.items() if name.endswith("rpm")]
    params = {**SLOW_WATERFALL, "run_ids": runs}
    a = client_as("supplier_a")
    proc, _port = _serve(served, tmp_path / "serve.log")
    try:
        undisturbed = wait_for(a, demo, start(a, demo, "waterfall", params)["id"], timeout=120)
        assert undisturbed["status"] == "succeeded", undisturbed
        killed = start(a, demo, "waterfall", params)["id"]
        poll(a, demo, killed, lambda j: j["status"] == "running" and j["progress"] >= 0.3, timeout=60)
        proc.send_signal(signal.SIGKILL)
        proc.wait(10)
        killed_at = time.monotonic()
    finally:
        stop_process(proc)
    during = a.get(f"/api/v1/projects/{demo.project_id}/jobs/{killed}").json()
    assert during["status"] == "running" and during["result"] is None
    assert (
        a.get(f"/api/v1/projects/{demo.project_id}/analyses", params={"kind": "waterfall"})
        .json()["items"]
        .__len__()
        == 1
    )

    from dmhub.main import create_app

    second = create_app(make_settings(tmp_path / "second", database_url, jobs_blob_dir, embedded_workers=1))
    partial: list[dict[str, Any]] = []

    def check(j: dict[str, Any]) -> bool:
        if j["status"] != "succeeded" and j["result"] is not None:
            partial.append(j)
        return j["status"] in ("succeeded", "failed", "cancelled")

    with TestClient(second):
        retried = poll(a, demo, killed, check, timeout=120)
    second.state.db.dispose()
    recovered_s = time.monotonic() - killed_at

    assert retried["status"] == "succeeded", retried
    assert not partial
    assert [h["outcome"] for h in retried["history"]] == ["lost", "succeeded"]
    assert retried["result"]["blobs"] == undisturbed["result"]["blobs"]  # the same waterfall, bit for bit
    assert retried["result"]["summary"] == undisturbed["result"]["summary"]
    assert (
        len(
            a.get(f"/api/v1/projects/{demo.project_id}/analyses", params={"kind": "waterfall"}).json()[
                "items"
            ]
        )
        == 2
    )
    # noticed within the lease and the reaper's period, then one undisturbed run
    from datetime import datetime

    undisturbed_s = (
        datetime.fromisoformat(undisturbed["finished_at"]) - datetime.fromisoformat(undisturbed["started_at"])
    ).total_seconds()
    assert recovered_s < served.job_lease_seconds + served.job_reaper_seconds + 3 * undisturbed_s + 10
