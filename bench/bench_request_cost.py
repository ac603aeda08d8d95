"""What the caches save per request, measured in one process (issue #18 items 1 and 3).

    .venv/bin/python bench/bench_request_cost.py [--repeat 5] [--requests 20]

The demo is loaded into a temporary SQLite database; a spectrum and a waterfall of the demo runs are
computed (not timed). Then, interleaved ``--repeat`` times, ``--requests`` sequential requests of each
case through the app in this process (``TestClient``; wall time and this process's CPU time per request,
median and min–max over the repetitions):

* ``figure built``: the spectrum figure with the figure cache switched off (every request reads the
  result, builds the figure and serialises it — what every request cost before the cache);
* ``figure cached``: the same figure from the cache (gzip asked, as a browser does);
* ``figure 304``: the same with its ETag in ``If-None-Match``;
* ``job full`` / ``job status`` / ``job status 304``: the waterfall's ``GET …/jobs/{id}`` (with the result
  summary) against the slim ``…/status``, and the status revalidated.

Target: a cached figure costs at most 1/3 of a built one (CPU, medians). What is left of a cached
figure, a 304 or a slim status is the fixed cost of any signed-in request (the session and the project
access looked up in the database, the middleware): measured here 0.8–0.9 × a cached figure, so the 304
and the status ratios are printed, not held to a target. The CPU time includes the test client's (same
process). The bytes of each response (as sent) are printed. The machine is shared: the load average
is printed before and after. Exit status 1 when a target is missed.
"""

from __future__ import annotations

import argparse
import os
import resource
import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))


def cpu_s() -> float:
    r = resource.getrusage(resource.RUSAGE_SELF)
    return r.ru_utime + r.ru_stime


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeat", type=int, default=5)
    ap.add_argument("--requests", type=int, default=20)
    args = ap.parse_args()
    work = Path(tempfile.mkdtemp(prefix="dmhub-bench-requests-"))
    try:
        return bench(work, args)
    finally:
        shutil.rmtree(work, ignore_errors=True)


def bench(work: Path, args: argparse.Namespace) -> int:
    from fastapi.testclient import TestClient
    from sqlalchemy import select

    from dmhub.core.cache import ByteLRU
    from dmhub.core.config import Settings
    from dmhub.core.migrate import upgrade
    from dmhub.demo.service import load_demo
    from dmhub.demo.wheel_campaign import load_demo_campaign
    from dmhub.main import create_app
    from dmhub.measurements.models import Recording
    from tests.support import signed_in, start_job, wait_job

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
        with app.state.db.session() as s:
            rec = s.scalars(select(Recording.id)).first()
        account = demo.account("supplier_a")
        c = signed_in(app, account.email, account.password)
        c.headers["Accept-Encoding"] = "gzip"
        base = f"/api/v1/projects/{demo.project_id}"
        spectrum = wait_job(c, base, start_job(c, base, "spectrum", {"recording_id": str(rec)})["id"])
        runs = [str(r) for name, r in campaign.run_ids.items() if name.endswith("rpm")]
        waterfall = wait_job(c, base, start_job(c, base, "waterfall", {"run_ids": runs})["id"], timeout=300)
        figure = f"{base}/analyses/{spectrum['result']['analysis_id']}/figure"
        job = f"{base}/jobs/{waterfall['id']}"
        cache: ByteLRU = app.state.figure_cache
        off = ByteLRU(0)
        fig_tag = c.get(figure).headers["etag"]
        status_tag = c.get(f"{job}/status").headers["etag"]
        cases: dict[str, tuple[str, dict[str, str], ByteLRU]] = {
            "figure built": (figure, {}, off),
            "figure cached": (figure, {}, cache),
            "figure 304": (figure, {"If-None-Match": fig_tag}, cache),
            "job full": (job, {}, cache),
            "job status": (f"{job}/status", {}, cache),
            "job status 304": (f"{job}/status", {"If-None-Match": status_tag}, cache),
        }
        wall: dict[str, list[float]] = {k: [] for k in cases}
        cpu: dict[str, list[float]] = {k: [] for k in cases}
        sent: dict[str, int] = {}
        for _ in range(args.repeat):
            for name, (url, headers, figure_cache) in cases.items():
                app.state.figure_cache = figure_cache
                c0, t0 = cpu_s(), time.perf_counter()
                for _ in range(args.requests):
                    with c.stream("GET", url, headers=headers) as r:
                        body = b"".join(r.iter_raw())
                        assert r.status_code in (200, 304), (name, r.status_code)
                wall[name].append((time.perf_counter() - t0) / args.requests * 1000)
                cpu[name].append((cpu_s() - c0) / args.requests * 1000)
                sent[name] = len(body)
        app.state.figure_cache = cache
    load_after = " ".join(Path("/proc/loadavg").read_text().split()[:3])
    print(f"load average {load_before} → {load_after} ({os.cpu_count()} cores)")
    print(f"{'case':16s} {'wall ms':>22s} {'cpu ms':>22s} {'bytes sent':>11s}")

    def spread(v: list[float]) -> str:
        return f"{statistics.median(v):7.1f} ({min(v):.1f}–{max(v):.1f})"

    for name in cases:
        print(f"{name:16s} {spread(wall[name]):>22s} {spread(cpu[name]):>22s} {sent[name]:11d}")
    med: dict[str, Any] = {k: statistics.median(v) for k, v in cpu.items()}
    misses = []
    if med["figure cached"] > med["figure built"] / 3:
        misses.append(
            f"cached figure CPU {med['figure cached']:.1f} ms > 1/3 of built {med['figure built']:.1f} ms"
        )
    print(
        f"cached / built = {med['figure cached'] / med['figure built']:.2f}, "
        f"304 / cached = {med['figure 304'] / med['figure cached']:.2f}, "
        f"status / full = {med['job status'] / med['job full']:.2f} (CPU medians)"
    )
    for m in misses:
        print(f"MISSED {m}")
    return 1 if misses else 0


if __name__ == "__main__":
    sys.exit(main())
