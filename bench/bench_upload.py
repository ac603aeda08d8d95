"""Upload + ingest of a 12-channel, 3 kHz, 1-hour float32 recording (~520 MB) through the HTTP API.

Targets (issue 4): the server's peak memory stays under 300 MB, and upload + ingest runs at no less than a
third of the speed of copying the same file on the same disk (copy + fsync), measured in the same run; both
sides are the best of two (the copy's speed on this VM's disk varies from run to run by up to 1.7×).

    .venv/bin/python bench/bench_upload.py [--minutes 60]

The file is an HDF5 with one (12, n) float32 dataset (a vendor-style layout, not the canonical one), so
the server parses, validates (NaN/Inf per block), converts to the canonical HDF5 and hashes everything.
"""

from __future__ import annotations

import argparse
import os
import shutil
import signal
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request
from pathlib import Path

import h5py
import httpx
import numpy as np

ROOT = Path(__file__).resolve().parents[1]
DMHUB = str(Path(sys.executable).with_name("dmhub"))


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def make_file(path: Path, minutes: float, fs: float = 3000.0, channels: int = 12) -> int:
    n = int(minutes * 60 * fs)
    block = 1 << 18
    rng = np.random.default_rng(1)
    with h5py.File(path, "w") as f:
        f.attrs["fs_hz"] = fs
        ds = f.create_dataset("data", shape=(channels, n), dtype=np.float32, chunks=(channels, 65536))
        ds.attrs["channel_names"] = [f"F{ax}{i}" for i in range(1, 5) for ax in "xyz"][:channels]
        ds.attrs["units"] = ["N"] * channels
        noise = rng.standard_normal((channels, block)).astype(np.float32)
        for start in range(0, n, block):
            stop = min(n, start + block)
            ds[:, start:stop] = noise[:, : stop - start] * np.float32(0.01 + start % 7)
    return path.stat().st_size


def timed_copy(src: Path, dst: Path) -> float:
    t = time.perf_counter()
    shutil.copyfile(src, dst)
    with open(dst, "rb") as fh:
        os.fsync(fh.fileno())
    return time.perf_counter() - t


def vm(pid: int, key: str) -> int:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith(key + ":"):
            return int(line.split()[1]) * 1024
    raise KeyError(key)


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--minutes", type=float, default=60.0)
    args = ap.parse_args()
    work = Path(
        tempfile.mkdtemp(prefix="dmhub-bench-", dir=ROOT / "var" if (ROOT / "var").is_dir() else None)
    )
    try:
        src = work / "campaign_1h.h5"
        t = time.perf_counter()
        size = make_file(src, args.minutes)
        print(f"input: {src.name}, {size / 1e6:.1f} MB (generated in {time.perf_counter() - t:.1f} s)")
        copy_s = min(timed_copy(src, work / f"copy{i}.h5") for i in range(2))
        for i in range(2):
            (work / f"copy{i}.h5").unlink()

        port = free_port()
        env = {
            **os.environ,
            "DMHUB_VAR_DIR": str(work / "var"),
            "DMHUB_PORT": str(port),
            "DMHUB_ENVIRONMENT": "test",
            "DMHUB_LOG_LEVEL": "WARNING",
        }
        env.pop("DMHUB_DATABASE_URL", None)
        subprocess.run([DMHUB, "migrate"], env=env, check=True, capture_output=True)
        subprocess.run([DMHUB, "demo"], env=env, check=True, capture_output=True)
        server = subprocess.Popen(
            [DMHUB, "serve"], env=env, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL
        )
        base = f"http://127.0.0.1:{port}"
        try:
            for _ in range(200):
                try:
                    urllib.request.urlopen(base + "/healthz", timeout=1)
                    break
                except OSError:
                    time.sleep(0.1)
            from dmhub.demo.service import ACCOUNTS

            supplier = next(a for a in ACCOUNTS if a.key == "supplier_a")
            c = httpx.Client(base_url=base, timeout=600)
            r = c.post("/api/v1/auth/sign-in", json={"email": supplier.email, "password": supplier.password})
            r.raise_for_status()
            c.headers["X-CSRF-Token"] = r.json()["csrf_token"]
            project = next(p for p in c.get("/api/v1/projects").json())
            pbase = f"/api/v1/projects/{project['id']}"
            rss_idle = vm(server.pid, "VmRSS")

            def body():  # type: ignore[no-untyped-def]
                with open(src, "rb") as fh:
                    while chunk := fh.read(1 << 20):
                        yield chunk

            times = []
            for attempt in range(2):  # best of 2, as for the copy (a new wheel each: no duplicate content)
                eq = c.post(
                    f"{pbase}/equipment",
                    json={
                        "kind": "reaction_wheel",
                        "name": f"bench wheel {attempt}",
                        "serial": f"{port}-{attempt}",
                    },
                )
                eq.raise_for_status()
                camp = c.post(
                    f"{pbase}/equipment/{eq.json()['id']}/campaigns",
                    json={"name": "bench", "date": "2026-12-13", "method": "dynamometer_6axis"},
                ).json()
                run = c.post(f"{pbase}/campaigns/{camp['id']}/runs", json={"name": "1 h"}).json()
                t = time.perf_counter()
                r = c.post(
                    f"{pbase}/runs/{run['id']}/recordings",
                    params={"filename": src.name},
                    content=body(),
                    headers={"content-length": str(size), "content-type": "application/octet-stream"},
                )
                times.append(time.perf_counter() - t)
                if r.status_code != 201:
                    print(f"upload failed: {r.status_code} {r.text[:500]}")
                    return 1
            upload_s = min(times)
            rec = r.json()
            peak = vm(server.pid, "VmHWM")
        finally:
            server.send_signal(signal.SIGTERM)
            server.wait(timeout=30)
    finally:
        shutil.rmtree(work, ignore_errors=True)

    speed_copy = size / copy_s / 1e6
    speed_upload = size / upload_s / 1e6
    ratio = speed_upload / speed_copy
    print(f"recording: {rec['n_samples']} samples × {len(rec['channels'])} channels at {rec['fs_hz']:g} Hz")
    print(f"copy + fsync (best of 2)   : {copy_s:7.2f} s  {speed_copy:8.1f} MB/s")
    print(
        f"HTTP upload + ingest (best of 2): {upload_s:7.2f} s  {speed_upload:8.1f} MB/s"
        f"  (both: {', '.join(f'{t:.2f}' for t in times)} s)"
    )
    print(f"speed ratio                : {ratio:7.2f}  (target >= 0.33)")
    print(
        f"server RSS idle / peak     : {rss_idle / 2**20:7.1f} MiB / {peak / 2**20:.1f} MiB  (target peak < 300 MB)"
    )
    ok = ratio >= 1 / 3 and peak < 300e6
    print("all targets met" if ok else "TARGET MISSED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
