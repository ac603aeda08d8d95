"""The Python client's resumable upload (dmhub_client) against the same protocol spoken with plain httpx.

Input: a six-axis 3 kHz float64 ``.npz`` (``--mib``, default 96 MiB). A: ``Client.upload_file`` — create
the upload, send it in parts of at most 1 GiB read 1 MiB at a time with the progress bar counting (to a null
stream), ingest — with an API token. B: the same three requests with plain httpx (one streamed PUT of the
whole file, 1 MiB chunks), same token. Each upload goes to a new equipment (the server refuses the same
content twice within one). Interleaved rounds (``--reps`` ≥ 3), A first in even ones and B first in odd
ones (the first upload of a round paid for the previous one's ingest); each line reports the median and the
spread min–max, with the load average seen.

Target: A's median ≤ 1.10 × B's (the convenience layer costs at most 10 %). Exit status 1 when missed.

    .venv/bin/python bench/bench_client_upload.py [--mib 96] [--reps 3]
"""

from __future__ import annotations

import argparse
import contextlib
import io
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import httpx
import numpy as np

ROOT = Path(__file__).resolve().parents[1]
DMHUB = str(Path(sys.executable).with_name("dmhub"))
sys.path[:0] = [str(ROOT), str(ROOT / "backend"), str(ROOT / "clients" / "python")]

from dmhub_client import Client  # noqa: E402

from tests.jobs.conftest import make_settings, process_env, serve, stop_process  # noqa: E402

TARGET_RATIO = 1.10


def load() -> str:
    return "load {:.2f} {:.2f} {:.2f}".format(*os.getloadavg())


def spread(values: list[float]) -> str:
    return f"median {statistics.median(values):6.2f} s ({min(values):.2f}–{max(values):.2f})"


def make_npz(path: Path, mib: float) -> None:
    n = int(mib * 2**20 / 8 / 6)
    rng = np.random.default_rng(3)
    np.savez(
        path,
        data=rng.standard_normal((6, n)),
        channel_names=np.array(["Fx", "Fy", "Fz", "Mx", "My", "Mz"]),
        units=np.array(["N", "N", "N", "N m", "N m", "N m"]),
        fs_hz=np.array(3000.0),
    )


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--mib", type=float, default=96.0)
    ap.add_argument("--reps", type=int, default=3)
    args = ap.parse_args()
    if args.reps < 3:
        ap.error("--reps must be at least 3")
    work = Path(tempfile.mkdtemp(prefix="dmhub-bench-client-"))
    src = work / "wheel.npz"
    make_npz(src, args.mib)
    size = src.stat().st_size
    # the tests' one live-server starter, on a database of this run (migrated, with the demo data)
    settings = make_settings(work, f"sqlite:///{work / 'bench.sqlite3'}", work / "blobs", embedded_workers=1)
    for command in ("migrate", "demo"):
        subprocess.run([DMHUB, command], env=process_env(settings), check=True, capture_output=True, cwd=ROOT)
    server, base = serve(settings, work / "serve.log")
    try:
        from dmhub.demo.service import ACCOUNTS

        supplier = next(a for a in ACCOUNTS if a.key == "supplier_a")
        with httpx.Client(base_url=base, timeout=60) as s:
            r = s.post("/api/v1/auth/sign-in", json={"email": supplier.email, "password": supplier.password})
            r.raise_for_status()
            r = s.post(
                "/api/v1/me/tokens",
                json={"name": "bench", "scope": "read-write"},
                headers={"X-CSRF-Token": r.json()["csrf_token"]},
            )
            r.raise_for_status()
            token = r.json()["secret"]
        plain = httpx.Client(base_url=base, timeout=1800, headers={"Authorization": f"Bearer {token}"})
        project = plain.get("/api/v1/projects").json()[0]["id"]
        pbase = f"/api/v1/projects/{project}"
        counter = iter(range(1_000_000))

        def new_run() -> str:
            i = next(counter)
            eq = plain.post(f"{pbase}/equipment", json={"kind": "reaction_wheel", "name": f"bench {i}"})
            eq.raise_for_status()
            camp = plain.post(
                f"{pbase}/equipment/{eq.json()['id']}/campaigns",
                json={"name": "bench", "date": "2026-12-25", "method": "dynamometer_6axis"},
            )
            camp.raise_for_status()
            run = plain.post(f"{pbase}/campaigns/{camp.json()['id']}/runs", json={"name": "bench"})
            run.raise_for_status()
            return str(run.json()["id"])

        client = Client(base, token, timeout=1800)

        def with_client() -> float:
            run = new_run()
            t = time.perf_counter()
            with contextlib.redirect_stderr(io.StringIO()):  # the bar counts and draws, to nowhere
                result = client.upload_file(src, project=project, run=run)
            seconds = time.perf_counter() - t
            assert result.recording.size_bytes > 0
            return seconds

        def with_httpx() -> float:
            run = new_run()
            t = time.perf_counter()
            up = plain.post(f"{pbase}/runs/{run}/uploads", json={"filename": src.name, "size_bytes": size})
            up.raise_for_status()

            def body():  # type: ignore[no-untyped-def]
                with open(src, "rb") as fh:
                    while chunk := fh.read(1 << 20):
                        yield chunk

            r = plain.put(
                f"{pbase}/uploads/{up.json()['id']}/content",
                content=body(),
                headers={"content-type": "application/octet-stream", "upload-offset": "0"},
            )
            r.raise_for_status()
            r = plain.post(f"{pbase}/uploads/{up.json()['id']}/ingest")
            assert r.status_code == 201, r.text
            return time.perf_counter() - t

        times: dict[str, list[float]] = {"A dmhub_client": [], "B plain httpx": []}
        loads = [load()]
        for i in range(args.reps):  # ABBA…: the order within a round alternates
            pair = [("A dmhub_client", with_client), ("B plain httpx", with_httpx)]
            for name, upload in pair if i % 2 == 0 else pair[::-1]:
                times[name].append(upload())
            loads.append(load())
        print(
            f"input {src.name}: {size / 2**20:.1f} MiB; {args.reps} interleaved rounds; {' | '.join(loads)}"
        )
        for name, values in times.items():
            print(f"  {name:16s} {spread(values)}  {size / 2**20 / statistics.median(values):6.1f} MiB/s")
        ratio = statistics.median(times["A dmhub_client"]) / statistics.median(times["B plain httpx"])
        ok = ratio <= TARGET_RATIO
        print(f"A/B = {ratio:.3f} (target ≤ {TARGET_RATIO}): {'met' if ok else 'MISSED'}")
        return 0 if ok else 1
    finally:
        stop_process(server)


if __name__ == "__main__":
    raise SystemExit(main())
