"""Job cost (issue #18 item 3): the slim status with its ETag, and the event stream pushed by the workers
rather than polled — here the stream's own poll is set to 30 s, so every event that arrives sooner was
pushed."""

from __future__ import annotations

import json
import time
from pathlib import Path
from typing import Any

import httpx
import pytest

from dmhub.core.config import Settings
from dmhub.jobs import signals
from tests.jobs.conftest import jobs_url, make_settings, start, wait_for
from tests.jobs.test_jobs_events import _bearer, read_events, server  # noqa: F401 - the fixture

SLOW_POLL = 30.0


@pytest.fixture
def settings(tmp_path: Path, database_url: str, jobs_blob_dir: Path) -> Settings:
    return make_settings(
        tmp_path,
        database_url,
        jobs_blob_dir,
        job_events_poll_seconds=SLOW_POLL,
        job_events_fallback_seconds=SLOW_POLL,
    )


def test_progress_and_the_end_are_pushed_to_the_stream_as_they_happen(
    server: str,  # noqa: F811
    app: Any,
    demo: Any,
) -> None:
    headers = _bearer(app, demo, "supplier_a")
    with httpx.Client(base_url=server, headers=headers, timeout=30) as http:
        job_id = http.post(
            jobs_url(demo), json={"kind": "test.count", "params": {"steps": 6, "step_s": 0.15}}
        ).json()["id"]
        started = time.monotonic()
        events = []
        with http.stream("GET", jobs_url(demo, f"/{job_id}/events")) as stream:
            for arrived, fields in read_events(stream):
                events.append((arrived - started, fields["event"], json.loads(fields["data"])))
    took = events[-1][0]
    assert events[-1][1] == "end" and events[-1][2]["status"] == "succeeded"
    assert took < 5.0, events  # 6 × 0.15 s of work; a polled stream would wait 30 s between reads
    progress = [e[2]["progress"] for e in events if e[2]["status"] == "running" and e[2]["progress"] > 0]
    assert len(progress) >= 3 and progress == sorted(progress)
    assert signals.followed() == 0  # the stream unsubscribed when it ended


def test_a_cancel_is_pushed_to_the_stream(server: str, app: Any, demo: Any) -> None:  # noqa: F811
    headers = _bearer(app, demo, "supplier_a")
    with httpx.Client(base_url=server, headers=headers, timeout=30) as http:
        job_id = http.post(
            jobs_url(demo), json={"kind": "test.count", "params": {"steps": 400, "step_s": 0.02}}
        ).json()["id"]
        cancelled_at = None
        last: dict[str, Any] = {}
        with http.stream("GET", jobs_url(demo, f"/{job_id}/events")) as stream:
            for _arrived, fields in read_events(stream):
                last = {"event": fields["event"], **json.loads(fields["data"])}
                if cancelled_at is None and last["status"] == "running" and last["progress"] > 0:
                    assert http.post(jobs_url(demo, f"/{job_id}/cancel")).status_code == 200
                    cancelled_at = time.monotonic()
        assert cancelled_at is not None and time.monotonic() - cancelled_at < 5.0
    assert last["event"] == "end" and last["status"] == "cancelled"


def test_the_slim_status_has_links_not_the_summary_and_answers_304_while_unchanged(
    client: Any, client_as: Any, demo: Any
) -> None:
    a = client_as("supplier_a")
    job = wait_for(a, demo, start(a, demo, "test.count", {"steps": 2})["id"])
    r = a.get(jobs_url(demo, f"/{job['id']}/status"))
    assert r.status_code == 200, r.text
    body = r.json()
    assert body["status"] == "succeeded" and body["progress"] == 1 and "result" not in body
    assert body["links"]["job"] == jobs_url(demo, f"/{job['id']}")
    assert body["links"]["events"] == jobs_url(demo, f"/{job['id']}/events")
    assert len(r.content) < 1000
    tag = r.headers["etag"]
    again = a.get(jobs_url(demo, f"/{job['id']}/status"), headers={"If-None-Match": tag})
    assert again.status_code == 304 and again.content == b"" and again.headers["etag"] == tag


def test_the_status_etag_changes_with_the_progress(client: Any, client_as: Any, demo: Any) -> None:
    a = client_as("supplier_a")
    job_id = start(a, demo, "test.count", {"steps": 30, "step_s": 0.05})["id"]
    tags = set()
    deadline = time.monotonic() + 20
    while time.monotonic() < deadline:
        r = a.get(jobs_url(demo, f"/{job_id}/status"))
        tags.add(r.headers["etag"])
        if r.json()["status"] == "succeeded":
            break
        time.sleep(0.1)
    assert len(tags) >= 3  # queued/running …, several progress values, succeeded


def test_the_status_of_another_organisations_job_is_a_404(client: Any, client_as: Any, demo: Any) -> None:
    a = client_as("supplier_a")
    job = start(a, demo, "test.count", {"steps": 1})
    r = client_as("supplier_b").get(jobs_url(demo, f"/{job['id']}/status"))
    assert r.status_code == 404 and r.headers["content-type"].startswith("application/problem+json")
