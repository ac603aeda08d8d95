"""A short recording's spectrum job end to end against its science (issue #18 item 3).

    .venv/bin/python bench/bench_spectrum_job.py [--seconds 20] [--repeat 5]

A 6-channel recording of ``--seconds`` at 3 kHz (noise and two lines) is ingested into a temporary SQLite
database with the demo loaded (not timed). Then, interleaved ``--repeat`` times:

* **job**: ``POST …/jobs`` a spectrum (default parameters: Welch PSD, narrow-band RMS, amplitude,
  cumulative RMS, phase) → the embedded runner claims it → result blob and row stored → the client sees
  ``succeeded`` on ``GET …/jobs/{id}/events`` (pushed, not polled); clocked from the request to the ``end``
  event the client reads. Each repetition asks for a slightly different segment length, so no job is an
  idempotent replay.
* **science**: the same computations called directly on the samples already in memory
  (:func:`dmhub.science.spectra.psd_welch`, ``narrowband_rms``, ``amplitude_from_psd``,
  ``cumulative_rms`` and the phase spectrum from the PSD's bins), same parameters.

Target: the job's median ≤ 2 × the science's median + 15 ms. The medians, spreads and the load average are
printed. Exit status 1 when the target is missed.
"""

from __future__ import annotations

import argparse
import json
import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--seconds", type=float, default=20.0)
    ap.add_argument("--repeat", type=int, default=5)
    args = ap.parse_args()
    work = Path(tempfile.mkdtemp(prefix="dmhub-bench-spectrum-job-"))
    try:
        return bench(work, args)
    finally:
        shutil.rmtree(work, ignore_errors=True)


def bench(work: Path, args: argparse.Namespace) -> int:
    from fastapi.testclient import TestClient

    from dmhub.core.config import Settings
    from dmhub.core.migrate import upgrade
    from dmhub.demo.service import load_demo
    from dmhub.demo.wheel_campaign import load_demo_campaign
    from dmhub.main import create_app
    from dmhub.science import spectra
    from dmhub.science.welch_stream import phase_from_psd
    from tests.support import add_recording, signed_in

    settings = Settings(
        environment="test",
        var_dir=work,
        log_level="WARNING",
        log_format="text",
        argon2_time_cost=1,
        argon2_memory_kib=1024,
        argon2_parallelism=1,
    )
    upgrade(settings.database_url)
    app = create_app(settings)
    fs = 3000.0
    n = int(args.seconds * fs)
    rng = np.random.default_rng(2)
    t = np.arange(n) / fs
    x = 0.1 * rng.standard_normal((6, n))
    x[0] += np.sin(2 * np.pi * 50 * t)
    x[5] += 0.2 * np.sin(2 * np.pi * 100 * t)
    load_before = " ".join(Path("/proc/loadavg").read_text().split()[:3])
    with TestClient(app, base_url="http://127.0.0.1"):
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
        _, rec_id = add_recording(
            app,
            equipment_id=campaign.equipment_id,
            run_name=f"bench {args.seconds:g} s",
            data=x,
            names=["Fx", "Fy", "Fz", "Mx", "My", "Mz"],
            units=["N", "N", "N", "N m", "N m", "N m"],
            fs_hz=fs,
            condition={"speed_rpm": 3000},
        )
        account = demo.account("supplier_a")
        c = signed_in(app, account.email, account.password)
        base = f"/api/v1/projects/{demo.project_id}"

        def job(segment_s: float) -> float:
            t0 = time.perf_counter()
            r = c.post(
                f"{base}/jobs",
                json={"kind": "spectrum", "params": {"recording_id": str(rec_id), "segment_s": segment_s}},
            )
            assert r.status_code == 202, r.text
            with c.stream("GET", f"{base}/jobs/{r.json()['id']}/events") as events:
                for line in events.iter_lines():
                    if line.startswith("data:") and '"succeeded"' in line:
                        assert json.loads(line[5:])["status"] == "succeeded"
                        return time.perf_counter() - t0
                    if line.startswith("data:") and ('"failed"' in line or '"cancelled"' in line):
                        raise RuntimeError(line)
            raise RuntimeError("the event stream ended without the job's end")

        def science(segment_s: float) -> float:
            t0 = time.perf_counter()
            y = x - x.mean(axis=1, keepdims=True)
            kw = {"segment_s": segment_s, "overlap": 0.5, "window": "hanning"}
            psd = spectra.psd_welch(y, fs, **kw)  # type: ignore[arg-type]
            spectra.narrowband_rms(psd)
            spectra.amplitude_from_psd(psd)
            spectra.cumulative_rms(psd)
            grid = spectra.make_segment_grid(n, fs, **kw)  # type: ignore[arg-type]
            phase_from_psd([y], psd, grid)
            return time.perf_counter() - t0

        job(1.0)  # warm-up: imports, first claim
        science(1.0)
        jobs, direct = [], []
        for i in range(args.repeat):
            seg = 1.0 + 0.001 * (i + 1)
            jobs.append(job(seg))
            direct.append(science(seg))
    load_after = " ".join(Path("/proc/loadavg").read_text().split()[:3])
    mj, md = statistics.median(jobs), statistics.median(direct)
    limit = 2 * md + 0.015
    print(f"load average {load_before} → {load_after}")
    print(
        f"job (POST → end event seen): median {mj * 1000:.1f} ms ({min(jobs) * 1000:.1f}–{max(jobs) * 1000:.1f})"
    )
    print(
        f"science directly:            median {md * 1000:.1f} ms ({min(direct) * 1000:.1f}–{max(direct) * 1000:.1f})"
    )
    print(f"job / science = {mj / md:.2f}; target job ≤ 2 × science + 15 ms = {limit * 1000:.1f} ms")
    if mj > limit:
        print(f"MISSED job {mj * 1000:.1f} ms > {limit * 1000:.1f} ms")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
