"""A slow upload must not block anyone (issue 14, item 6): one client trickles a file into the single-request
upload route for ~35 s (a slow network: about 1 MB/s) while a second client signs in, starts jobs, polls
them and lists models in a loop. Every one of those requests is timed as its client sees it.

Targets: every request of the second client answers in < 1 s (p100), none fails (status < 500, and the
job starts are 202), and the slow upload itself succeeds.

    .venv/bin/python bench/bench_upload_concurrency.py [--seconds 35] [--database-url postgresql://…]

Without ``--database-url`` it runs on a fresh SQLite file (the embedded default); with it, on that
(empty, migrated here) PostgreSQL database. The baseline is the same mix of requests with no upload
running, measured in the same run, so the cost of the upload is visible as the difference in medians.
"""

from __future__ import annotations

import argparse
import io
import os
import shutil
import signal
import socket
import statistics
import subprocess
import sys
import tempfile
import threading
import time
import urllib.request
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import httpx
import numpy as np

ROOT = Path(__file__).resolve().parents[1]
DMHUB = str(Path(sys.executable).with_name("dmhub"))


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def npz_bytes(n_bytes: int) -> bytes:
    n = n_bytes // (6 * 8)
    buf = io.BytesIO()
    np.savez(
        buf,
        data=np.random.default_rng(5).standard_normal((6, n)),
        channel_names=np.array(["Fx", "Fy", "Fz", "Mx", "My", "Mz"]),
        units=np.array(["N", "N", "N", "N m", "N m", "N m"]),
        fs_hz=np.array(3000.0),
    )
    return buf.getvalue()


def sign_in(base: str, email: str, password: str) -> httpx.Client:
    c = httpx.Client(base_url=base, timeout=120)
    r = c.post("/api/v1/auth/sign-in", json={"email": email, "password": password})
    r.raise_for_status()
    c.headers["X-CSRF-Token"] = r.json()["csrf_token"]
    return c


def traffic(
    base: str, accounts: dict[str, Any], project: str, seconds: float
) -> list[tuple[str, float, int]]:
    """The second client's loop: (request class, seconds, status) of every request."""
    out: list[tuple[str, float, int]] = []
    deadline = time.monotonic() + seconds
    other = sign_in(base, accounts["supplier_b"].email, accounts["supplier_b"].password)
    while time.monotonic() < deadline:
        t = time.perf_counter()
        try:
            sign_in(base, accounts["reviewer"].email, accounts["reviewer"].password).close()
            status = 200
        except httpx.HTTPStatusError as exc:
            status = exc.response.status_code
        out.append(("sign-in", time.perf_counter() - t, status))
        t = time.perf_counter()
        r = other.post(
            f"/api/v1/projects/{project}/jobs", json={"kind": "test.count", "params": {"steps": 1}}
        )
        out.append(("job start", time.perf_counter() - t, r.status_code if r.status_code != 202 else 200))
        if r.status_code == 202:
            t = time.perf_counter()
            s = other.get(f"/api/v1/projects/{project}/jobs/{r.json()['id']}")
            out.append(("job status", time.perf_counter() - t, s.status_code))
        t = time.perf_counter()
        m = other.get(f"/api/v1/projects/{project}/models")
        out.append(("model list", time.perf_counter() - t, m.status_code))
        time.sleep(0.05)
    return out


def summary(rows: list[tuple[str, float, int]]) -> dict[str, tuple[int, float, float, int]]:
    by: dict[str, list[tuple[float, int]]] = {}
    for what, s, status in rows:
        by.setdefault(what, []).append((s, status))
    return {
        k: (
            len(v),
            statistics.median(s for s, _ in v),
            max(s for s, _ in v),
            sum(1 for _, st in v if st >= 500 or st == 0),
        )
        for k, v in by.items()
    }


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--seconds", type=float, default=35.0)
    ap.add_argument("--rate-mb-s", type=float, default=1.0)
    ap.add_argument("--database-url", default=None)
    args = ap.parse_args()
    work = Path(tempfile.mkdtemp(prefix="dmhub-bench-"))
    port = free_port()
    env = {
        **os.environ,
        "DMHUB_VAR_DIR": str(work / "var"),
        "DMHUB_PORT": str(port),
        "DMHUB_ENVIRONMENT": "test",
        "DMHUB_LOG_LEVEL": "WARNING",
        "DMHUB_EXTRA_JOB_MODULES": "tests.jobs.kinds",
        "PYTHONPATH": str(ROOT),
        "DMHUB_ARGON2_TIME_COST": "1",
        "DMHUB_ARGON2_MEMORY_KIB": "8",
        "DMHUB_ARGON2_PARALLELISM": "1",
    }
    if args.database_url:
        env["DMHUB_DATABASE_URL"] = args.database_url
    else:
        env.pop("DMHUB_DATABASE_URL", None)
    subprocess.run([DMHUB, "migrate"], env=env, check=True, capture_output=True, cwd=ROOT)
    subprocess.run([DMHUB, "demo"], env=env, check=True, capture_output=True, cwd=ROOT)
    server = subprocess.Popen(
        [DMHUB, "serve"], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, cwd=ROOT
    )
    base = f"http://127.0.0.1:{port}"
    try:
        for _ in range(300):
            try:
                urllib.request.urlopen(base + "/healthz", timeout=1)
                break
            except OSError:
                time.sleep(0.1)
        from dmhub.demo.service import ACCOUNTS

        accounts = {a.key: a for a in ACCOUNTS}
        up = sign_in(base, accounts["supplier_a"].email, accounts["supplier_a"].password)
        project = up.get("/api/v1/projects").json()[0]["id"]
        pbase = f"/api/v1/projects/{project}"
        eq = up.post(
            f"{pbase}/equipment", json={"kind": "reaction_wheel", "name": "slow wheel", "serial": str(port)}
        )
        eq.raise_for_status()
        camp = up.post(
            f"{pbase}/equipment/{eq.json()['id']}/campaigns",
            json={"name": "slow", "date": "2026-12-25", "method": "dynamometer_6axis"},
        ).json()
        run = up.post(f"{pbase}/campaigns/{camp['id']}/runs", json={"name": "slow"}).json()

        quiet = summary(traffic(base, accounts, project, min(10.0, args.seconds / 3)))

        data = npz_bytes(int(args.seconds * args.rate_mb_s * 1e6))
        step = 64 * 1024
        pause = step / (args.rate_mb_s * 1e6)

        def trickle() -> Iterator[bytes]:
            for i in range(0, len(data), step):
                yield data[i : i + step]
                time.sleep(pause)

        result: dict[str, Any] = {}

        def upload() -> None:
            t = time.perf_counter()
            r = up.post(
                f"{pbase}/runs/{run['id']}/recordings", params={"filename": "slow.npz"}, content=trickle()
            )
            result.update(status=r.status_code, seconds=time.perf_counter() - t, text=r.text[:300])

        th = threading.Thread(target=upload)
        th.start()
        time.sleep(1.0)
        busy_rows = traffic(base, accounts, project, args.seconds - 3)
        th.join()
        busy = summary(busy_rows)
    finally:
        server.send_signal(signal.SIGTERM)
        server.wait(timeout=30)
        shutil.rmtree(work, ignore_errors=True)

    backend = "PostgreSQL" if args.database_url else "SQLite"
    print(
        f"{backend}: slow upload of {len(data) / 1e6:.1f} MB took {result['seconds']:.1f} s → {result['status']}"
    )
    print(
        f"{'request':12s} {'quiet n':>8s} {'median':>8s} {'max':>8s} | {'busy n':>7s} {'median':>8s} {'max':>8s} {'failed':>7s}"
    )
    worst = 0.0
    failed = 0
    for k in busy:
        qn, qm, qx, _ = quiet.get(k, (0, float("nan"), float("nan"), 0))
        n, med, mx, f = busy[k]
        worst, failed = max(worst, mx), failed + f
        print(
            f"{k:12s} {qn:8d} {qm * 1e3:7.1f}ms {qx * 1e3:7.1f}ms | {n:7d} {med * 1e3:7.1f}ms {mx * 1e3:7.1f}ms {f:7d}"
        )
    ok = result["status"] == 201 and worst < 1.0 and failed == 0
    print(
        f"slowest request during the upload: {worst * 1e3:.0f} ms (target < 1000 ms), failed: {failed} (target 0)"
    )
    print("all targets met" if ok else f"TARGET MISSED {result.get('text', '')}")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
