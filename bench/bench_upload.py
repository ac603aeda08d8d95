"""Upload + ingest through the HTTP API, HDF5 and CSV, against the plain alternatives measured in the same run.

Inputs: a 12-channel, 3 kHz float32 HDF5 (``--minutes``, 60 min ≈ 520 MB; one (12, n) dataset, a vendor
layout, not the canonical one) and a CSV of the same kind of data (``--csv-minutes``, 22 min ≈ 520 MB:
a 6-decimal time column and 12 columns at 7 significant digits). The server parses, validates
(time column, NaN/Inf per block), converts to the canonical HDF5 and hashes everything.

Baselines, interleaved with the uploads (A/B, ``--reps`` ≥ 3 rounds; each line reports the median and
the spread min–max):

* HDF5: copy + fsync of the file, and an ``h5py`` read of its data. Target: upload + ingest speed
  ≥ 0.5 × copy + fsync speed.
* CSV: ``pyarrow.csv.read_csv`` of the file (and ``pandas.read_csv`` if pandas is importable) plus a
  copy + fsync of it. Target: upload + ingest time ≤ 1.2 × (fastest library parse + copy).
* The server's peak RSS (VmHWM over all uploads) < 300 MB.

The server runs this source tree (``PYTHONPATH`` = its ``backend``). Each line reports the load average
(``os.getloadavg``) seen during the measurement; the server's VmHWM is reset before each upload
(``/proc/PID/clear_refs``) so the peak of an HDF5 and of a CSV upload are reported separately.

    .venv/bin/python bench/bench_upload.py [--minutes 60] [--csv-minutes 22] [--reps 3]
        [--only hdf5|csv] [--inputs DIR (keep/reuse the generated files)]
"""

from __future__ import annotations

import argparse
import importlib.util
import os
import shutil
import signal
import socket
import statistics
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


def make_csv(path: Path, minutes: float, fs: float = 3000.0, channels: int = 12) -> int:
    n = int(minutes * 60 * fs)
    rng = np.random.default_rng(2)
    names = [f"F{ax}{i}" for i in range(1, 5) for ax in "xyz"][:channels]
    with path.open("w") as fh:
        fh.write("t [s]," + ",".join(f"{name} [N]" for name in names) + "\n")
        block = 1 << 16
        for start in range(0, n, block):
            stop = min(n, start + block)
            t = np.arange(start, stop) / fs
            data = rng.standard_normal((stop - start, channels)) * (0.01 + start % 7)
            np.savetxt(fh, np.column_stack([t, data]), fmt=["%.6f"] + ["%.7g"] * channels, delimiter=",")
    return path.stat().st_size


def timed_h5py_read(src: Path) -> float:
    t = time.perf_counter()
    with h5py.File(src, "r") as f:
        ds = f["data"]
        for start in range(0, ds.shape[1], 1 << 18):
            ds[:, start : start + (1 << 18)]
    return time.perf_counter() - t


def timed_parsers(src: Path) -> dict[str, float]:
    import pyarrow.csv as pacsv

    out: dict[str, float] = {}
    t = time.perf_counter()
    pacsv.read_csv(src)
    out["pyarrow.csv.read_csv"] = time.perf_counter() - t
    if importlib.util.find_spec("pandas") is not None:
        import pandas as pd

        t = time.perf_counter()
        pd.read_csv(src, engine="c")
        out["pandas.read_csv"] = time.perf_counter() - t
    return out


def spread(values: list[float]) -> str:
    return f"median {statistics.median(values):7.2f}  ({min(values):.2f}–{max(values):.2f})"


def load() -> str:
    return "load {:.2f} {:.2f} {:.2f}".format(*os.getloadavg())


def reset_hwm(pid: int) -> bool:
    """Reset the process's VmHWM to its current RSS (Linux ``clear_refs`` 5); False if not allowed."""
    try:
        Path(f"/proc/{pid}/clear_refs").write_text("5")
        return True
    except OSError:
        return False


def vm(pid: int, key: str) -> int:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith(key + ":"):
            return int(line.split()[1]) * 1024
    raise KeyError(key)


def main() -> int:
    ap = argparse.ArgumentParser()
    ap.add_argument("--minutes", type=float, default=60.0)
    ap.add_argument("--csv-minutes", type=float, default=22.0)
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--only", choices=("hdf5", "csv"), default=None)
    ap.add_argument("--inputs", type=Path, default=None, help="folder to keep (and reuse) the input files")
    args = ap.parse_args()
    if args.reps < 3:
        ap.error("--reps must be at least 3")
    work = Path(
        tempfile.mkdtemp(prefix="dmhub-bench-", dir=ROOT / "var" if (ROOT / "var").is_dir() else None)
    )
    times: dict[str, list[float]] = {}

    def note(key: str, seconds: float) -> None:
        times.setdefault(key, []).append(seconds)

    try:
        inputs = args.inputs or work
        inputs.mkdir(parents=True, exist_ok=True)
        h5 = inputs / f"campaign-{args.minutes:g}min.h5"
        csv = inputs / f"campaign-{args.csv_minutes:g}min.csv"
        t = time.perf_counter()
        sizes = {
            "hdf5": h5.stat().st_size if h5.is_file() else make_file(h5, args.minutes),
            "csv": csv.stat().st_size if csv.is_file() else make_csv(csv, args.csv_minutes),
        }
        print(
            f"inputs: {h5.name} {sizes['hdf5'] / 1e6:.1f} MB, {csv.name} {sizes['csv'] / 1e6:.1f} MB"
            f" (generated in {time.perf_counter() - t:.1f} s)"
        )
        port = free_port()
        env = {
            **os.environ,
            "DMHUB_VAR_DIR": str(work / "var"),
            "DMHUB_PORT": str(port),
            "DMHUB_ENVIRONMENT": "test",
            "DMHUB_LOG_LEVEL": "WARNING",
            # the server imports this tree, not whatever dmhub the venv has installed
            "PYTHONPATH": os.pathsep.join(
                [str(ROOT / "backend"), *filter(None, [os.environ.get("PYTHONPATH")])]
            ),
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
            c = httpx.Client(base_url=base, timeout=1800)
            r = c.post("/api/v1/auth/sign-in", json={"email": supplier.email, "password": supplier.password})
            r.raise_for_status()
            c.headers["X-CSRF-Token"] = r.json()["csrf_token"]
            project = next(p for p in c.get("/api/v1/projects").json())
            pbase = f"/api/v1/projects/{project['id']}"
            rss_idle = vm(server.pid, "VmRSS")
            peaks: dict[str, list[int]] = {}
            loads: list[str] = [load()]
            counter = iter(range(1_000_000))

            def upload(src: Path) -> float:
                i = next(counter)  # a new wheel each: no duplicate content
                eq = c.post(
                    f"{pbase}/equipment",
                    json={"kind": "reaction_wheel", "name": f"bench wheel {i}", "serial": f"{port}-{i}"},
                )
                eq.raise_for_status()
                camp = c.post(
                    f"{pbase}/equipment/{eq.json()['id']}/campaigns",
                    json={"name": "bench", "date": "2026-12-13", "method": "dynamometer_6axis"},
                ).json()
                run = c.post(f"{pbase}/campaigns/{camp['id']}/runs", json={"name": "bench"}).json()

                def body():  # type: ignore[no-untyped-def]
                    with open(src, "rb") as fh:
                        while chunk := fh.read(1 << 20):
                            yield chunk

                can_reset = reset_hwm(server.pid)
                t = time.perf_counter()
                r = c.post(
                    f"{pbase}/runs/{run['id']}/recordings",
                    params={"filename": src.name},
                    content=body(),
                    headers={
                        "content-length": str(src.stat().st_size),
                        "content-type": "application/octet-stream",
                    },
                )
                seconds = time.perf_counter() - t
                kind = "hdf5" if src.suffix == ".h5" else "csv"
                peaks.setdefault(kind, []).append(vm(server.pid, "VmHWM") if can_reset else 0)
                if r.status_code != 201:
                    raise RuntimeError(f"upload of {src.name} failed: {r.status_code} {r.text[:500]}")
                return seconds

            for _ in range(args.reps):  # interleaved A/B rounds
                if args.only in (None, "hdf5"):
                    note("hdf5 copy", timed_copy(h5, work / "copy.h5"))
                    (work / "copy.h5").unlink()
                    note("hdf5 upload", upload(h5))
                    note("hdf5 h5py read", timed_h5py_read(h5))
                if args.only in (None, "csv"):
                    note("csv copy", timed_copy(csv, work / "copy.csv"))
                    (work / "copy.csv").unlink()
                    for name, seconds in timed_parsers(csv).items():
                        note(f"csv {name}", seconds)
                    note("csv upload", upload(csv))
                loads.append(load())
            peak = max([vm(server.pid, "VmHWM")] + [v for vs in peaks.values() for v in vs])
        finally:
            server.send_signal(signal.SIGTERM)
            server.wait(timeout=30)
    finally:
        shutil.rmtree(work, ignore_errors=True)

    print(
        f"{args.reps} interleaved rounds; {os.cpu_count()} cores; before/after each round: {'; '.join(loads)}"
    )
    print("seconds per operation:")
    for key, values in times.items():
        kind = key.split()[0]
        mb_s = sizes[kind] / statistics.median(values) / 1e6
        print(f"  {key:28s} {spread(values)} s  {mb_s:8.1f} MB/s")
    ok = peak < 300e6
    if "hdf5 upload" in times:
        h5_ratio = [cp / up for cp, up in zip(times["hdf5 copy"], times["hdf5 upload"], strict=True)]
        print(f"HDF5 upload speed / copy+fsync speed : {spread(h5_ratio)}  (target >= 0.5)")
        ok = ok and statistics.median(h5_ratio) >= 0.5
    if "csv upload" in times:
        parsers = [k for k in times if k.startswith("csv ") and k not in ("csv copy", "csv upload")]
        fastest = [min(times[k][i] for k in parsers) + times["csv copy"][i] for i in range(args.reps)]
        csv_ratio = [up / base for up, base in zip(times["csv upload"], fastest, strict=True)]
        print(f"CSV upload time / (fastest parse + copy): {spread(csv_ratio)}  (target <= 1.2)")
        ok = ok and statistics.median(csv_ratio) <= 1.2
    for kind, values in peaks.items():
        if any(values):
            print(
                f"server VmHWM during {kind} uploads: "
                + ", ".join(f"{v / 2**20:.1f}" for v in values)
                + " MiB"
            )
    print(
        f"server RSS idle / peak: {rss_idle / 2**20:.1f} MiB / {peak / 2**20:.1f} MiB  (target peak < 300 MB)"
    )
    print("all targets met" if ok else "TARGET MISSED")
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
