"""Progress as Server-Sent Events, read as a stream from a real HTTP server (uvicorn on a socket):
events arrive while the job runs, carry status/progress/message, and the stream ends with the job."""

from __future__ import annotations

import json
import socket
import threading
import time
from collections.abc import Iterator
from typing import Any

import httpx
import pytest
import uvicorn

from dmhub.auth import service as auth_service
from dmhub.core.principal import Principal, TokenScope
from tests.jobs.conftest import jobs_url


@pytest.fixture
def server(app: Any) -> Iterator[str]:
    """The test app served by uvicorn in a thread (its lifespan runs the embedded runner)."""
    sock = socket.socket()
    sock.bind(("127.0.0.1", 0))
    port = sock.getsockname()[1]
    server = uvicorn.Server(uvicorn.Config(app, log_config=None, access_log=False, lifespan="on"))
    thread = threading.Thread(target=server.run, kwargs={"sockets": [sock]}, daemon=True)
    thread.start()
    deadline = time.monotonic() + 20
    while not server.started:
        assert time.monotonic() < deadline, "uvicorn did not start"
        time.sleep(0.02)
    yield f"http://127.0.0.1:{port}"
    server.should_exit = True
    thread.join(20)
    sock.close()


def _bearer(app: Any, demo: Any, key: str) -> dict[str, str]:
    with app.state.db.session() as s:
        user = auth_service.get_user_or_raise(s, user_id=demo.user_ids[key])
        _, secret = auth_service.create_token(
            s, user=user, name="sse", scope=TokenScope.READ_WRITE, expires_days=1, actor=Principal.cli(user)
        )
    return {"Authorization": f"Bearer {secret}"}


def read_events(response: httpx.Response) -> Iterator[tuple[float, dict[str, str]]]:
    """(arrival time, fields) of each event, parsed as it arrives (blank line ends an event)."""
    fields: dict[str, str] = {}
    for line in response.iter_lines():
        if line == "":
            if fields:
                yield time.monotonic(), fields
            fields = {}
        elif not line.startswith(":"):
            name, _, value = line.partition(":")
            fields[name] = value.removeprefix(" ")


def test_events_stream_progress_until_the_job_ends(server: str, app: Any, demo: Any) -> None:
    headers = _bearer(app, demo, "supplier_a")
    with httpx.Client(base_url=server, headers=headers, timeout=30) as http:
        r = http.post(jobs_url(demo), json={"kind": "test.count", "params": {"steps": 8, "step_s": 0.12}})
        assert r.status_code == 202, r.text
        job_id = r.json()["id"]
        events = []
        with http.stream("GET", jobs_url(demo, f"/{job_id}/events")) as stream:
            assert stream.status_code == 200
            assert stream.headers["content-type"].startswith("text/event-stream")
            assert stream.headers["cache-control"] == "no-cache"
            for arrived, fields in read_events(stream):
                events.append((arrived, fields["event"], json.loads(fields["data"]), fields.get("id")))
        ended = time.monotonic()
        final = http.get(jobs_url(demo, f"/{job_id}")).json()
    kinds = [e[1] for e in events]
    assert kinds[-1] == "end" and set(kinds[:-1]) == {"progress"}
    data = [e[2] for e in events]
    assert data[-1]["status"] == "succeeded" and data[-1]["progress"] == 1
    assert data[-1]["result"] == final["result"] and data[-1]["result"]["summary"] == {"count": 8}
    running = [d for d in data if d["status"] == "running" and 0 < d["progress"] < 1]
    assert len(running) >= 3, data  # several progress steps were streamed ...
    progresses = [d["progress"] for d in data]
    assert progresses == sorted(progresses)
    assert all(d["message"] == f"step {round(d['progress'] * 8)} of 8" for d in running)
    # ... as they happened: the first running event came a good while before the job ended
    first_running = next(e[0] for e in events if e[2]["status"] == "running" and e[2]["progress"] > 0)
    assert ended - first_running > 0.3
    assert [e[3] for e in events] == [str(i) for i in range(1, len(events) + 1)]
    assert {"status", "progress", "message", "attempts", "error", "cancel_requested"} <= set(data[0])


def test_events_of_a_cancelled_job_end_with_its_status(server: str, app: Any, demo: Any) -> None:
    headers = _bearer(app, demo, "supplier_a")
    with httpx.Client(base_url=server, headers=headers, timeout=30) as http:
        job_id = http.post(
            jobs_url(demo), json={"kind": "test.count", "params": {"steps": 400, "step_s": 0.02}}
        ).json()["id"]
        last: dict[str, Any] = {}
        with http.stream("GET", jobs_url(demo, f"/{job_id}/events")) as stream:
            for _arrived, fields in read_events(stream):
                last = {"event": fields["event"], **json.loads(fields["data"])}
                if last["status"] == "running" and last["progress"] > 0 and not last["cancel_requested"]:
                    assert http.post(jobs_url(demo, f"/{job_id}/cancel")).status_code == 200
    assert last["event"] == "end" and last["status"] == "cancelled" and last["result"] is None
    assert last["error"] == "cancelled on request"


def test_events_of_a_finished_job_are_one_end_event(client: Any, client_as: Any, demo: Any) -> None:
    from tests.jobs.conftest import start, wait_for

    a = client_as("supplier_a")
    job = wait_for(a, demo, start(a, demo, "test.count", {"steps": 1})["id"])
    r = a.get(jobs_url(demo, f"/{job['id']}/events"))
    assert r.status_code == 200 and r.headers["content-type"].startswith("text/event-stream")
    assert r.text.startswith("event: end\n")
    assert json.loads(r.text.split("data: ", 1)[1].split("\n", 1)[0])["status"] == "succeeded"
