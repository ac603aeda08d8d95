"""A waterfall job end to end against the science function on the same data (issue 6).

Target: a ``waterfall`` job — ``POST …/jobs`` → the embedded runner claims it → the recordings are read
from their blobs → :func:`dmhub.science.timefreq.waterfall_from_runs` → the HDF5 result blob and the
Analysis row are stored → the job reads ``succeeded`` — costs at most 1.2 × calling
``waterfall_from_runs`` directly on the same data already in memory, measured in the same run.

    .venv/bin/python bench/bench_waterfall_job.py [--runs 80] [--channels 6] [--samples 240000] [--repeat 5]

The data are 80 constant-speed runs (500 … 4000 rpm) of 6 channels × 240 000 samples at 3 kHz (80 s, the
wheel-on-Kistler case of §10.1.3.1) with 1N/2N lines on noise — the campaign of the science waterfall
bench (bench_waterfall.py, issue 5) — uploaded through the normal ingest path beforehand (not timed). A job
has a fixed cost of about 45–70 ms (request and parameter checks, claim, the runs resolved again in the
worker, the result's HDF5 written and fsynced, the commit): with ``--runs 20`` (0.36 s of science) that
is a ratio of 1.17–1.21 on a quiet machine, with 80 runs 1.12–1.17. Both sides use 1 Hz resolution (3000-sample segments), Hanning, 50 % overlap, no
preprocessing. Direct calls and jobs are interleaved; the best of ``--repeat`` of each is compared (the
machine is shared) and the medians are printed too, with the load average before and after. The job's
stored PSD is checked to be bit-identical to the direct result. Exit status 1 when the ratio exceeds 1.2.

The job's time is its ``finished_at`` (written in the transaction that stores the result) minus the
moment the request was sent, so how often the client polls does not count; the client polls every
``--poll`` = 0.5 s, as ``…/events`` does (``job_events_poll_seconds``). It runs in the server's process
(``TestClient``): a poll every 10 ms would put an HTTP request through the app 100 times a second,
competing with the job for the GIL and the second core — a cost of this harness, not of the job (a real
client is another process; measured here, 10 ms polling made the job look 0.3–0.9 × the direct time
slower).

How the job keeps up with the science: each run (one chunk of up to 16 MiB in the canonical blob, its
position recorded at ingest) is mapped read-only by :func:`dmhub.analyses.inputs.map_channels` on the
prefetch thread (:class:`dmhub.analyses.inputs.Prefetcher`), so the science reads the page cache with no
copy and HDF5 is not opened; progress is written by the heartbeat thread. Copying instead (the earlier
reader) cost the FFTs on the other core as much cache and memory bandwidth as the copy took: 1.3–1.4.
"""

from __future__ import annotations

import argparse
import io
import math
import os
import shutil
import statistics
import sys
import tempfile
import time
import uuid
from datetime import datetime
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

TARGET = 1.2


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=80)
    parser.add_argument("--channels", type=int, default=6)
    parser.add_argument("--samples", type=int, default=240_000)
    parser.add_argument("--repeat", type=int, default=5)
    parser.add_argument("--verbose", action="store_true", help="print each job's queue and run times")
    parser.add_argument("--poll", type=float, default=0.5, help="status polling interval [s]")
    args = parser.parse_args()

    from fastapi.testclient import TestClient
    from sqlalchemy import select

    from dmhub.analyses.results import read_hdf5
    from dmhub.core.config import Settings
    from dmhub.core.migrate import upgrade
    from dmhub.demo.service import load_demo
    from dmhub.equipment import schemas as eq_schemas
    from dmhub.equipment import service as eq_service
    from dmhub.ingest.canonical import read_canonical
    from dmhub.main import create_app
    from dmhub.measurements import receiving as m_receiving
    from dmhub.measurements import schemas as m_schemas
    from dmhub.measurements import service as m_service
    from dmhub.measurements import uploads as m_uploads
    from dmhub.measurements.models import Recording
    from dmhub.science.timefreq import waterfall_from_runs

    fs = 3000.0
    tmp = Path(tempfile.mkdtemp(prefix="bench-waterfall-job-"))
    settings = Settings(
        environment="test",
        var_dir=tmp,
        database_url=f"sqlite:///{tmp / 'db.sqlite3'}",
        blob_dir=tmp / "blobs",
        log_format="text",
        log_level="WARNING",
        argon2_time_cost=1,
        argon2_memory_kib=8,
        argon2_parallelism=1,
    )
    upgrade(settings.database_url)
    app = create_app(settings)
    speeds_rpm = np.linspace(500.0, 4000.0, args.runs)
    names = ["Fx", "Fy", "Fz", "Mx", "My", "Mz"][: args.channels] + [
        f"ch{i}" for i in range(6, args.channels)
    ]
    units = (["N", "N", "N", "N m", "N m", "N m"] + ["N"] * args.channels)[: args.channels]
    print(
        f"setting up: {args.runs} runs × {args.channels} channels × {args.samples} samples at {fs:g} Hz …",
        flush=True,
    )
    t_setup = time.perf_counter()
    with TestClient(app, base_url="http://127.0.0.1") as client:
        with app.state.db.session() as s:
            demo = load_demo(s, settings=settings)
        run_ids: list[str] = []
        with app.state.db.session() as s:
            equipment = eq_service.create(
                session=s,
                project_id=demo.project_id,
                organisation_id=demo.organisation_ids["supplier_a"],
                data=eq_schemas.EquipmentCreate(kind="reaction_wheel", name="bench wheel"),
            )
            campaign = m_service.create_campaign(
                session=s,
                equipment=equipment,
                data=m_schemas.CampaignCreate(name="bench", date="2026-12-13", method="dynamometer_6axis"),  # type: ignore[arg-type]
            )
            rng = np.random.default_rng(2026)
            t = np.arange(args.samples) / fs
            for k, rpm in enumerate(speeds_rpm):
                run = m_service.create_run(
                    session=s,
                    campaign=campaign,
                    data=m_schemas.RunCreate(
                        name=f"{rpm:.0f} rpm",
                        condition=m_schemas.OperatingCondition(speed_rpm=float(rpm), mode="constant_speed"),
                    ),
                )
                omega = rpm * 2 * math.pi / 60
                data = 0.01 * rng.standard_normal((args.channels, args.samples))
                data += 1e-6 * omega**2 * np.sin(omega * t) + 3e-7 * omega**2 * np.sin(2 * omega * t + 0.3)
                path = tmp / f"run{k}.npz"
                np.savez(
                    path, data=data, channel_names=np.array(names), units=np.array(units), fs_hz=np.array(fs)
                )
                up = m_receiving.create_upload(
                    session=s,
                    blobs=app.state.blobs,
                    run=run,
                    filename=path.name,
                    size_bytes=None,
                    max_bytes=settings.max_upload_bytes,
                    actor_id=None,
                )
                m_uploads.stage_local_file(upload=up, source=path)
                outcome = m_uploads.ingest_upload(
                    session=s,
                    blobs=app.state.blobs,
                    equipment_id=equipment.id,
                    upload=up,
                    options=m_schemas.IngestOptions(),
                    max_bytes=settings.max_upload_bytes,
                )
                assert outcome.problem is None, outcome.problem.detail if outcome.problem else ""
                path.unlink()
                run_ids.append(str(run.id))
        # the same data, in memory, for the direct call
        pairs = []
        with app.state.db.session() as s:
            for run_id, rpm in zip(run_ids, speeds_rpm, strict=True):
                rec = s.scalars(select(Recording).where(Recording.run_id == uuid.UUID(run_id))).one()
                x = read_canonical(app.state.blobs.path_for(rec.content_sha256)).to_array().astype(np.float64)
                pairs.append((float(rpm) * 2 * math.pi / 60, x))
        account = demo.account("supplier_a")
        r = client.post("/api/v1/auth/sign-in", json={"email": account.email, "password": account.password})
        assert r.status_code == 200, r.text
        client.headers["X-CSRF-Token"] = r.json()["csrf_token"]
        base = f"/api/v1/projects/{demo.project_id}"
        params = {
            "run_ids": run_ids,
            "resolution_hz": 1.0,
            "window": "hanning",
            "overlap": 0.5,
            "remove_mean": False,
        }
        print(f"set up in {time.perf_counter() - t_setup:.1f} s; measuring …", flush=True)

        def direct() -> tuple[float, np.ndarray]:
            start = time.perf_counter()
            wf = waterfall_from_runs(pairs, fs, segment_samples=3000, overlap=0.5, window="hanning")
            return time.perf_counter() - start, wf.psd

        def job() -> tuple[float, str]:
            """Seconds from sending the request to the moment the result was stored (the job's
            ``finished_at``, written in the transaction that stores the Analysis row), so the polling
            interval does not count."""
            wall_start = time.time()
            start = time.perf_counter()
            r = client.post(f"{base}/jobs", json={"kind": "waterfall", "params": params})
            assert r.status_code == 202, r.text
            job_id = r.json()["id"]
            while True:
                body = client.get(f"{base}/jobs/{job_id}").json()
                if body["status"] in ("succeeded", "failed", "cancelled"):
                    break
                time.sleep(args.poll)
            seen = time.perf_counter() - start
            assert body["status"] == "succeeded", body
            created, started, finished = (
                datetime.fromisoformat(body[k]) for k in ("created_at", "started_at", "finished_at")
            )
            stored = finished.timestamp() - wall_start
            if args.verbose:
                print(
                    f"  job: request→queued {created.timestamp() - wall_start:.3f} s, queued→started "
                    f"{(started - created).total_seconds():.3f} s, started→stored {(finished - started).total_seconds():.3f} s, "
                    f"request→stored {stored:.3f} s (seen by polling after {seen:.3f} s)"
                )
            return stored, body["result"]["analysis_id"]

        job()  # warm-up: imports, first FFT plans, page cache
        direct()
        load_before = os.getloadavg()
        t_direct: list[float] = []
        t_job: list[float] = []
        for _ in range(args.repeat):
            seconds, reference = direct()
            t_direct.append(seconds)
            seconds, analysis_id = job()
            t_job.append(seconds)
        load_after = os.getloadavg()
        with app.state.db.session() as s:
            from dmhub.analyses.models import Analysis

            sha = s.get(Analysis, uuid.UUID(analysis_id)).result_sha256
        with app.state.blobs.open(sha) as fh:
            stored = read_hdf5(io.BytesIO(fh.read())).table("waterfall").array("psd").data
        identical = stored.tobytes() == reference.tobytes()
    app.state.db.dispose()
    shutil.rmtree(tmp, ignore_errors=True)

    size_mb = args.runs * args.channels * args.samples * 8 / 1e6
    best_direct, best_job = min(t_direct), min(t_job)
    ratio = best_job / best_direct
    print(
        f"data: {args.runs} runs × {args.channels} ch × {args.samples} samples = {size_mb:.0f} MB (float64)"
    )
    print(
        f"direct waterfall_from_runs (data in memory): best {best_direct:.3f} s, median {statistics.median(t_direct):.3f} s"
    )
    print(
        f"waterfall job end to end (request → stored):  best {best_job:.3f} s, median {statistics.median(t_job):.3f} s"
    )
    print(
        f"ratio job / direct: best {ratio:.3f}, median {statistics.median(t_job) / statistics.median(t_direct):.3f} (target ≤ {TARGET})"
    )
    print(
        f"load average (1, 5, 15 min) before: {', '.join(f'{v:.2f}' for v in load_before)}; after: "
        f"{', '.join(f'{v:.2f}' for v in load_after)} on {os.cpu_count()} CPUs"
    )
    print(f"stored PSD bit-identical to the direct call: {identical}")
    if not identical:
        print("FAIL: the job's result differs from the science function's")
        return 1
    if ratio > TARGET:
        print(f"FAIL: ratio {ratio:.3f} > {TARGET}")
        return 1
    print("OK")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
