"""Uploads against a real `dmhub serve`: a SIGKILL in the middle of a part, a restart and a resume give the
file's exact bytes; a single-request upload killed midway leaves nothing after the restart; a slow upload
holds no database lock, so sign-ins and job starts answer while it streams (SQLite and PostgreSQL, as the
test session's backend). Plus the start-up cross-check of the staging folder against the upload rows."""

from __future__ import annotations

import contextlib
import hashlib
import io
import os
import signal
import threading
import time
import uuid
from collections.abc import Iterator
from datetime import timedelta
from pathlib import Path
from typing import Any

import httpx
import numpy as np
import pytest
import sqlalchemy as sa

from dmhub.core.sqltypes import utcnow
from dmhub.measurements.models import Recording, Upload
from dmhub.measurements.receiving import CHECKPOINT_BYTES
from dmhub.measurements.staging import reconcile_staging
from tests.jobs.conftest import make_settings, serve, stop_process

MiB = 2**20


def _npz_bytes(n_samples: int, seed: int = 7) -> bytes:
    rng = np.random.default_rng(seed)
    buf = io.BytesIO()
    np.savez(
        buf,
        data=rng.standard_normal((6, n_samples)),
        channel_names=np.array(["Fx", "Fy", "Fz", "Mx", "My", "Mz"]),
        units=np.array(["N", "N", "N", "N m", "N m", "N m"]),
        fs_hz=np.array(3000.0),
    )
    return buf.getvalue()


class Served:
    """A `dmhub serve` process on the test's database and blob folder."""

    def __init__(self, settings: Any, log_path: Path, **env: str) -> None:
        self.proc, self.base_url = serve(settings, log_path, **env)

    def client(self, demo: Any, key: str) -> httpx.Client:
        account = demo.account(key)
        c = httpx.Client(base_url=self.base_url, timeout=60)
        r = c.post("/api/v1/auth/sign-in", json={"email": account.email, "password": account.password})
        assert r.status_code == 200, r.text
        c.headers["X-CSRF-Token"] = r.json()["csrf_token"]
        return c

    def kill(self) -> None:
        self.proc.send_signal(signal.SIGKILL)
        self.proc.wait(10)

    def stop(self) -> None:
        stop_process(self.proc)


@pytest.fixture
def served_settings(tmp_path: Path, database_url: str, settings: Any) -> Any:
    # the test app's blob folder, so that the test sees what the served process staged
    return make_settings(tmp_path / "served", database_url, settings.blob_path, embedded_workers=1)


def _stalling_body(data: bytes, stall_after: int, release: threading.Event) -> Iterator[bytes]:
    """Sends ``stall_after`` bytes, then waits (a client that stopped sending) until released."""
    for i in range(0, stall_after, MiB):
        yield data[i : min(i + MiB, stall_after)]
    release.wait(60)


def _send_in_background(fn: Any) -> threading.Thread:
    def run() -> None:
        with contextlib.suppress(httpx.HTTPError):  # the server was killed under it
            fn()

    t = threading.Thread(target=run, daemon=True)
    t.start()
    return t


def _wait_until(predicate: Any, timeout: float = 30.0) -> None:
    deadline = time.monotonic() + timeout
    while not predicate():
        assert time.monotonic() < deadline, "timed out"
        time.sleep(0.05)


def _upload_row(app: Any, upload_id: str) -> Upload | None:
    with app.state.db.session() as s:
        return s.get(Upload, uuid.UUID(upload_id))


def _staged_files(app: Any) -> list[Path]:
    return sorted(app.state.blobs.staging_dir.glob("*"))


@pytest.mark.slow
@pytest.mark.backend_agnostic
def test_sigkill_mid_upload_restart_and_resume_keeps_every_byte(
    app: Any, demo: Any, wheel_setup: Any, served_settings: Any, tmp_path: Path
) -> None:
    data = _npz_bytes(1_000_000)  # 48 MB: two checkpoints fit before the stall
    stall_after = 2 * CHECKPOINT_BYTES + 3 * MiB
    server = Served(served_settings, tmp_path / "serve.log")
    release = threading.Event()
    try:
        c = server.client(demo, "supplier_a")
        up = c.post(
            f"{wheel_setup.base}/runs/{wheel_setup.run_id}/uploads",
            json={"filename": "long run.npz", "size_bytes": len(data)},
        ).json()
        sender = _send_in_background(
            lambda: c.put(
                f"{wheel_setup.base}/uploads/{up['id']}/content",
                content=_stalling_body(data, stall_after, release),
                headers={"Upload-Offset": "0"},
            )
        )

        def received() -> int:
            row = _upload_row(app, up["id"])
            return row.received_bytes if row is not None else 0

        _wait_until(lambda: received() >= 2 * CHECKPOINT_BYTES)
        durable = received()  # the client sends nothing more: no checkpoint after this one
        server.kill()
    finally:
        release.set()
        server.stop()
    sender.join(10)

    server = Served(served_settings, tmp_path / "serve.log")  # a restart on the same database and folder
    try:
        c = server.client(demo, "supplier_a")
        state = c.get(f"{wheel_setup.base}/uploads/{up['id']}").json()
        assert state["state"] == "receiving"
        offset = state["received_bytes"]
        assert offset == durable >= 2 * CHECKPOINT_BYTES  # the last durable checkpoint before the kill
        rest = c.put(
            f"{wheel_setup.base}/uploads/{up['id']}/content",
            content=data[offset:],
            headers={"Upload-Offset": str(offset)},
        )
        assert rest.status_code == 200, rest.text
        assert rest.json()["received_bytes"] == len(data)
        rec = c.post(f"{wheel_setup.base}/uploads/{up['id']}/ingest", json={})
        assert rec.status_code == 201, rec.text
        original = c.get(f"{wheel_setup.base}/recordings/{rec.json()['id']}/original")
        assert hashlib.sha256(original.content).hexdigest() == hashlib.sha256(data).hexdigest()
        assert rec.json()["original_sha256"] == hashlib.sha256(data).hexdigest()
    finally:
        server.stop()
    assert _staged_files(app) == []  # the staged name went with the ingest


@pytest.mark.slow
@pytest.mark.backend_agnostic
def test_single_request_upload_killed_midway_leaves_nothing_after_restart(
    app: Any, demo: Any, wheel_setup: Any, served_settings: Any, tmp_path: Path
) -> None:
    data = _npz_bytes(400_000)
    server = Served(served_settings, tmp_path / "serve.log")
    release = threading.Event()
    try:
        c = server.client(demo, "supplier_a")
        sender = _send_in_background(
            lambda: c.post(
                f"{wheel_setup.base}/runs/{wheel_setup.run_id}/recordings",
                params={"filename": "one shot.npz"},
                content=_stalling_body(data, CHECKPOINT_BYTES + MiB, release),
            )
        )

        def staged_checkpoint() -> bool:
            with app.state.db.session() as s:
                return bool(s.scalar(sa.select(sa.func.count()).where(Upload.received_bytes > 0)))

        _wait_until(staged_checkpoint)
        assert len(_staged_files(app)) == 1  # the row is committed and its bytes are staged meanwhile
        server.kill()
    finally:
        release.set()
        server.stop()
    sender.join(10)
    # a server starting now takes the killed request's upload as abandoned (with the default grace of
    # DMHUB_UPLOAD_STALE_SECONDS it would wait 2 min, so as not to take another live server's upload for one)
    server = Served(served_settings, tmp_path / "serve.log", DMHUB_UPLOAD_STALE_SECONDS="0")
    server.stop()
    with app.state.db.session() as s:
        assert s.scalar(sa.select(sa.func.count()).select_from(Upload)) == 0
        assert s.scalar(sa.select(sa.func.count()).select_from(Recording)) == 0
    assert _staged_files(app) == []


@pytest.mark.slow
def test_slow_uploads_block_no_other_request(
    app: Any, demo: Any, wheel_setup: Any, served_settings: Any, tmp_path: Path
) -> None:
    """Eight clients trickling files at once for ~5 s (single requests and a resumable part: the rows are
    committed before the bodies, the recordings after, every database step off the event loop) while another
    signs in, creates runs (a write), starts jobs and reads: every other request is answered while the
    uploads still stream, and none fails."""
    server = Served(served_settings, tmp_path / "serve.log")
    try:
        uploader = server.client(demo, "supplier_a")
        results: list[tuple[int, str]] = []
        lock = threading.Lock()

        def trickle(seed: int) -> Iterator[bytes]:
            body = _npz_bytes(20_000, seed=seed)
            step = len(body) // 50
            for i in range(0, len(body), step):
                yield body[i : i + step]
                time.sleep(0.1)

        def single(seed: int) -> None:
            r = uploader.post(
                f"{wheel_setup.base}/runs/{wheel_setup.run_id}/recordings",
                params={"filename": f"slow{seed}.npz"},
                content=trickle(seed),
            )
            with lock:
                results.append((r.status_code, r.text[:200]))

        def part() -> None:
            up = uploader.post(
                f"{wheel_setup.base}/runs/{wheel_setup.run_id}/uploads", json={"filename": "slow part.npz"}
            ).json()
            r = uploader.put(f"{wheel_setup.base}/uploads/{up['id']}/content", content=trickle(99))
            with lock:
                results.append((r.status_code, r.text[:200]))

        threads = [threading.Thread(target=single, args=(k,), daemon=True) for k in range(7)]
        threads.append(threading.Thread(target=part, daemon=True))
        for t in threads:
            t.start()
        time.sleep(0.5)  # the uploads' rows are committed and their bodies streaming

        def streaming() -> bool:
            return any(t.is_alive() for t in threads) and len(results) == 0

        answered_during: list[tuple[str, int]] = []
        other = server.client(demo, "supplier_a")
        jobs_url = f"/api/v1/projects/{demo.project_id}/jobs"
        for k in range(3):
            signed = server.client(demo, "reviewer")  # a sign-in writes a session row
            run = other.post(
                f"{wheel_setup.base}/campaigns/{wheel_setup.campaign_id}/runs", json={"name": f"during {k}"}
            )
            job = other.post(jobs_url, json={"kind": "test.count", "params": {"steps": 1}})
            listed = signed.get(f"/api/v1/projects/{demo.project_id}/models")
            pending = other.get(f"{wheel_setup.base}/runs/{wheel_setup.run_id}/uploads")
            for what, r in (("run", run), ("job start", job), ("list", listed), ("pending", pending)):
                if streaming():
                    answered_during.append((what, r.status_code))
            assert run.status_code == 201, run.text
            assert job.status_code == 202, job.text
            assert listed.status_code == 200 and pending.status_code == 200
        assert streaming(), "the uploads finished before the other requests: the test proves nothing"
        for t in threads:
            t.join(60)
        assert sorted(status for status, _ in results) == [200] + [201] * 7, results
        assert len(answered_during) == 12 and all(s < 500 for _, s in answered_during)
    finally:
        server.stop()


def test_startup_cross_checks_staging_against_rows(app: Any, client_as: Any, wheel_setup: Any) -> None:
    a = client_as("supplier_a")
    blobs, db = app.state.blobs, app.state.db

    def new_upload(name: str, **body: Any) -> str:
        r = a.post(f"{wheel_setup.base}/runs/{wheel_setup.run_id}/uploads", json={"filename": name, **body})
        assert r.status_code == 201, r.text
        return str(r.json()["id"])

    paused = new_upload("paused.npz")
    assert a.put(f"{wheel_setup.base}/uploads/{paused}/content", content=b"x" * 1000).status_code == 200
    expired = new_upload("old.npz")
    shortened = new_upload("short.npz")
    assert a.put(f"{wheel_setup.base}/uploads/{shortened}/content", content=b"y" * 500).status_code == 200
    single = new_upload("single.npz")
    orphan = blobs.staging_path(str(uuid.uuid4()))
    orphan.write_bytes(b"left by a request killed before its row was committed")
    with db.session() as s:
        s.execute(
            sa.update(Upload)
            .where(Upload.id == uuid.UUID(expired))
            .values(updated_at=utcnow() - timedelta(hours=200))
        )
        s.execute(sa.update(Upload).where(Upload.id == uuid.UUID(single)).values(resumable=False))
    with open(blobs.staging_path(shortened), "r+b") as fh:  # a power cut took the last bytes
        fh.truncate(200)

    live_single = new_upload("streaming right now.npz")  # another server process is receiving it
    with db.session() as s:
        s.execute(sa.update(Upload).where(Upload.id == uuid.UUID(live_single)).values(resumable=False))
        s.execute(
            sa.update(Upload)
            .where(Upload.id == uuid.UUID(single))
            .values(updated_at=utcnow() - timedelta(seconds=600))
        )
    fresh_orphan = blobs.staging_path(str(uuid.uuid4()))  # staged a moment ago, its row not committed yet
    fresh_orphan.write_bytes(b"x")
    old = time.time() - 600
    os.utime(orphan, (old, old))

    report = reconcile_staging(db=db, blobs=blobs, expiry_hours=168, stale_seconds=120)

    assert (report.orphan_files, report.expired, report.abandoned_single_requests, report.shortened) == (
        1,
        1,
        1,
        1,
    )
    assert not orphan.exists() and fresh_orphan.exists()
    with db.session() as s:
        left = {str(u.id): u for u in s.scalars(sa.select(Upload))}
    assert set(left) == {paused, shortened, live_single}
    assert left[paused].received_bytes == 1000 and blobs.staging_path(paused).stat().st_size == 1000
    assert left[shortened].received_bytes == 200  # the client resumes from where the bytes really end
    resumed = a.put(
        f"{wheel_setup.base}/uploads/{shortened}/content",
        content=b"y" * 300,
        headers={"Upload-Offset": "200"},
    )
    assert resumed.status_code == 200 and resumed.json()["received_bytes"] == 500
    assert {p.name for p in _staged_files(app)} == {
        f"{paused}.upload",
        f"{shortened}.upload",
        f"{live_single}.upload",
        fresh_orphan.name,
    }
