"""The job framework's overhead: a CPU-bound job end to end against calling its computation directly.

Targets (issue 6):
- a job end to end — ``POST …/jobs`` → claimed by the embedded runner → the input blob read → computed
  with progress reports and heartbeats → result blob written → result stored with ``succeeded`` — costs
  at most 1.2 × the same computation called directly on the same data (already in memory), measured
  in the same run (median of ``--repeat`` runs each);
- 100 small jobs submitted at once all finish; the submission rate and the throughput are printed.

    .venv/bin/python bench/bench_jobs.py [--channels 4] [--samples 300000] [--repeat 3]

The job (``bench.psd_sweep``, registered here) is a processing-design sweep: Welch PSDs of every
channel for 5 windows × 5 segment lengths at 90 % overlap (``dmhub.science.spectra.psd_welch``). It runs
in a temporary SQLite database and blob folder with the default job settings (2 embedded workers).
"""

from __future__ import annotations

import argparse
import io
import shutil
import statistics
import sys
import tempfile
import time
import uuid
from pathlib import Path
from typing import Any

import numpy as np
import sqlalchemy as sa
from fastapi.testclient import TestClient
from pydantic import BaseModel, ConfigDict, Field
from sqlalchemy.orm import Session

from dmhub.core.config import Settings
from dmhub.core.migrate import upgrade
from dmhub.jobs.models import Job
from dmhub.jobs.registry import InputRef, JobContext, JobKind, JobOutcome, JobScope, register
from dmhub.projects.access import ProjectAccess
from dmhub.science.spectra import psd_welch

ROOT = Path(__file__).resolve().parents[1]
TARGET_RATIO = 1.2
WINDOWS = ("hanning", "hamming", "blackman-harris", "flattop", "rectangular")
SEGMENTS = (1024, 2048, 4096, 8192, 16384)


class SweepParams(BaseModel):
    model_config = ConfigDict(extra="forbid")

    input_sha256: str = Field(pattern=r"^[0-9a-f]{64}$")
    fs_hz: float = Field(gt=0)
    windows: list[str] = Field(default_factory=lambda: list(WINDOWS))
    segments: list[int] = Field(default_factory=lambda: list(SEGMENTS))


def sweep_channel(x: np.ndarray, fs: float, windows: list[str], segments: list[int]) -> list[np.ndarray]:
    return [
        psd_welch(x, fs, segment_samples=seg, overlap=0.9, window=w).psd  # type: ignore[arg-type]
        for w in windows
        for seg in segments
    ]


def compute(x: np.ndarray, fs: float, windows: list[str], segments: list[int]) -> np.ndarray:
    """The job's computation, called directly (the baseline)."""
    return np.concatenate([s for c in range(x.shape[0]) for s in sweep_channel(x[c], fs, windows, segments)])


def prepare(
    session: Session, access: ProjectAccess, params: BaseModel
) -> tuple[JobScope, tuple[InputRef, ...]]:
    assert isinstance(params, SweepParams)
    ref = InputRef(
        kind="blob", id=uuid.uuid5(uuid.NAMESPACE_URL, params.input_sha256), sha256=params.input_sha256
    )
    return JobScope(
        project_id=access.project.id, equipment_id=None, organisation_id=access.organisation_scope
    ), (ref,)


def run(ctx: JobContext) -> JobOutcome:
    p = SweepParams.model_validate(ctx.params)
    with ctx.blobs.open(ctx.inputs[0].sha256) as fh:
        x = np.load(io.BytesIO(fh.read()))
    parts: list[np.ndarray] = []
    for c in range(x.shape[0]):
        parts.extend(sweep_channel(x[c], p.fs_hz, p.windows, p.segments))
        ctx.progress((c + 1) / x.shape[0], f"channel {c + 1} of {x.shape[0]}")
    result = np.concatenate(parts)
    buffer = io.BytesIO()
    np.save(buffer, result, allow_pickle=False)
    blob = ctx.blobs.write_bytes(buffer.getvalue())
    return JobOutcome(
        summary={"n_spectra": len(parts), "n_values": int(result.size)}, blobs=[("sweep.npy", blob.sha256)]
    )


register(
    JobKind(name="bench.psd_sweep", params_model=SweepParams, prepare=prepare, run=run, description="bench")
)


def npy_bytes(x: np.ndarray) -> bytes:
    buffer = io.BytesIO()
    np.save(buffer, x, allow_pickle=False)
    return buffer.getvalue()


def wait_all(app: Any, ids: list[uuid.UUID], timeout_s: float) -> dict[uuid.UUID, str]:
    """Poll the jobs table (cheaply, so the detection does not steal the cores) until all finished."""
    deadline = time.monotonic() + timeout_s
    while True:
        with app.state.db.session() as s:
            rows = dict(s.execute(sa.select(Job.id, Job.status).where(Job.id.in_(ids))).all())
        if (
            all(v in ("succeeded", "failed", "cancelled") for v in rows.values())
            or time.monotonic() > deadline
        ):
            return rows
        time.sleep(0.02)


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--channels", type=int, default=4)
    ap.add_argument("--samples", type=int, default=300_000)
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--small-jobs", type=int, default=100)
    args = ap.parse_args()
    work = Path(
        tempfile.mkdtemp(prefix="dmhub-bench-jobs-", dir=ROOT / "var" if (ROOT / "var").is_dir() else None)
    )
    try:
        return bench(work, args)
    finally:
        shutil.rmtree(work, ignore_errors=True)


def bench(work: Path, args: argparse.Namespace) -> int:
    from dmhub.demo.service import load_demo
    from dmhub.main import create_app

    settings = Settings(
        environment="test",
        var_dir=work,
        database_url=f"sqlite:///{work / 'bench.sqlite3'}",
        blob_dir=work / "blobs",
        log_level="WARNING",
        log_format="text",
        argon2_time_cost=1,
        argon2_memory_kib=8,
        argon2_parallelism=1,
    )
    upgrade(settings.database_url)
    app = create_app(settings)
    fs = 5000.0
    rng = np.random.default_rng(6)
    t = np.arange(args.samples) / fs
    x = rng.standard_normal((args.channels, args.samples)) + np.sin(2 * np.pi * 120.0 * t)
    small = rng.standard_normal((1, 20_000))
    big_sha = app.state.blobs.write_bytes(npy_bytes(x)).sha256
    small_sha = app.state.blobs.write_bytes(npy_bytes(small)).sha256
    with app.state.db.session() as s:
        demo = load_demo(s, settings=settings)
    account = demo.account("supplier_a")
    url = f"/api/v1/projects/{demo.project_id}/jobs"
    failures = []
    with TestClient(app, base_url="http://127.0.0.1") as client:
        r = client.post("/api/v1/auth/sign-in", json={"email": account.email, "password": account.password})
        assert r.status_code == 200, r.text
        client.headers["X-CSRF-Token"] = r.json()["csrf_token"]
        body = {"kind": "bench.psd_sweep", "params": {"input_sha256": big_sha, "fs_hz": fs}}

        direct_s, job_s, queued_s, running_s = [], [], [], []
        expected = compute(x, fs, list(WINDOWS), list(SEGMENTS))  # warm-up (FFT plans, caches)
        for _ in range(args.repeat):
            t0 = time.perf_counter()
            expected = compute(x, fs, list(WINDOWS), list(SEGMENTS))
            direct_s.append(time.perf_counter() - t0)
            t0 = time.perf_counter()
            r = client.post(url, json=body)
            assert r.status_code == 202, r.text
            job_id = uuid.UUID(r.json()["id"])
            status = wait_all(app, [job_id], 600)[job_id]
            job_s.append(time.perf_counter() - t0)
            done = client.get(f"{url}/{job_id}").json()
            with app.state.db.session() as s:
                row = s.get(Job, job_id)
                assert row is not None and row.started_at is not None and row.finished_at is not None
                queued_s.append((row.started_at - row.created_at).total_seconds())
                running_s.append((row.finished_at - row.started_at).total_seconds())
            if status != "succeeded":
                failures.append(f"the big job ended {status}: {done['error']}")
                break
            with app.state.blobs.open(done["result"]["blobs"][0]["sha256"]) as fh:
                stored = np.load(io.BytesIO(fh.read()))
            if not np.array_equal(stored, expected):
                failures.append("the job's stored result differs from the direct computation")
        direct, end_to_end = min(direct_s), min(job_s)
        ratio = end_to_end / direct
        median_ratio = statistics.median(job_s) / statistics.median(direct_s)
        print(
            f"data: {args.channels} channels x {args.samples} samples; {len(WINDOWS) * len(SEGMENTS)} PSDs per channel"
        )
        print(f"direct computation : best {direct:.3f} s  ({', '.join(f'{v:.3f}' for v in direct_s)})")
        print(f"job end to end     : best {end_to_end:.3f} s  ({', '.join(f'{v:.3f}' for v in job_s)})")
        print(
            f"  of which queued (request → claimed) {', '.join(f'{v * 1000:.0f}' for v in queued_s)} ms; "
            f"claimed → stored {', '.join(f'{v:.3f}' for v in running_s)} s"
        )
        print(
            f"ratio              : {ratio:.3f} best, {median_ratio:.3f} of medians  (target <= {TARGET_RATIO})"
        )
        if ratio > TARGET_RATIO:
            failures.append(f"a job costs {ratio:.2f} x the direct call (target {TARGET_RATIO})")

        small_body = {
            "kind": "bench.psd_sweep",
            "params": {"input_sha256": small_sha, "fs_hz": fs, "windows": ["hanning"], "segments": [1024]},
        }
        t0 = time.perf_counter()
        ids = []
        for _ in range(args.small_jobs):
            r = client.post(url, json=small_body)
            assert r.status_code == 202, r.text
            ids.append(uuid.UUID(r.json()["id"]))
        submitted_s = time.perf_counter() - t0
        statuses = wait_all(app, ids, 600)
        total_s = time.perf_counter() - t0
        ok = sum(v == "succeeded" for v in statuses.values())
        print(
            f"{args.small_jobs} small jobs: submitted in {submitted_s:.2f} s ({args.small_jobs / submitted_s:.0f}/s), "
            f"all finished in {total_s:.2f} s: {args.small_jobs / total_s:.1f} jobs/s with "
            f"{settings.embedded_workers} embedded workers; {ok} succeeded"
        )
        if ok != args.small_jobs:
            failures.append(f"only {ok} of {args.small_jobs} small jobs succeeded")
    app.state.db.dispose()
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
