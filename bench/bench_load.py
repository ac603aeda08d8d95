"""A bounded loopback load test of a live ``dmhub serve`` with the demo loaded (issue #18 items 2 and 7).

    .venv/bin/python bench/bench_load.py [--db sqlite,postgres] [--clients 20] [--duration 60] [--repeat 3]

For each database (SQLite file; PostgreSQL at ``--pg-url``, default ``postgresql://postgres@127.0.0.1:5432``,
on a scratch database created here and dropped afterwards) a server is started with ``dmhub serve`` in a
temporary folder, migrated, and given the demo (``dmhub demo``); four spectrum analyses are computed
beforehand (not timed). Then ``--clients`` threads, each with its own signed-in ``httpx`` session (a
browser's cookies and CSRF token), send requests back to back for ``--duration`` seconds, each picking a
class at random (seeded per client) by these weights:

=============  ======  ===========================================================================
class          weight  request
=============  ======  ===========================================================================
list           30      GET …/analyses, …/jobs, …/equipment, …/models (in turn)
fig_cached     30      GET …/analyses/{id}/figure of a warmed figure (max_points 2000), gzip asked
fig_uncached   10      the same with a max_points never asked before (built, serialised, kept)
status         17      GET …/jobs/{id}/status of a recently started job, with its ETag (304 or 200)
job_start       5      POST …/jobs a spectrum of one of the 10 demo runs
healthz         8      GET /healthz
=============  ======  ===========================================================================

and one more thread keeps one waterfall of all demo runs running at all times (starts the next when the
last ended). Rounds of the databases are interleaved (sqlite, postgres, sqlite, …, ``--repeat`` each)
against servers that stay up; per class it prints requests, errors, req/s and p50/p95/p99 [ms] of every
round and then the median (and min–max) over rounds, with the load average before and after each round.

Targets (checked on the median over rounds): cached figure p95 ≤ 100 ms, lists p95 ≤ 150 ms, uncached
figure p95 ≤ 1 s, no errors, ``/healthz`` p99 ≤ 100 ms. Memory (item 7): the server's RSS (``VmRSS`` of
its process) after the first 100 requests of its first round and after 1 000 requests — and at the end of
the last round — must stay within 1.3 × the first. Exit status 1 when a target is missed.

Everything goes to 127.0.0.1 only; every loop is bounded by ``--duration`` and the whole run by its
rounds. The machine is shared: compare the load average printed with each round.
"""

from __future__ import annotations

import argparse
import os
import random
import shutil
import signal
import socket
import statistics
import subprocess
import sys
import tempfile
import threading
import time
import uuid
from collections import defaultdict
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import httpx

ROOT = Path(__file__).resolve().parents[1]
PYTHON = sys.executable
# the `dmhub` command of this checkout (``python -m dmhub.cli`` would register the sub-commands of the
# extension modules on a second copy of the module)
DMHUB = [PYTHON, "-c", "import sys; from dmhub.cli import main; sys.exit(main(sys.argv[1:]))"]
MIX = {"list": 30, "fig_cached": 30, "fig_uncached": 10, "status": 17, "job_start": 5, "healthz": 8}
TARGETS_MS = {
    ("fig_cached", 95): 100.0,
    ("list", 95): 150.0,
    ("fig_uncached", 95): 1000.0,
    ("healthz", 99): 100.0,
}
RSS_GROWTH_LIMIT = 1.3


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def rss_bytes(pid: int) -> int:
    for line in Path(f"/proc/{pid}/status").read_text().splitlines():
        if line.startswith("VmRSS:"):
            return int(line.split()[1]) * 1024
    return 0


def loadavg() -> str:
    return " ".join(Path("/proc/loadavg").read_text().split()[:3])


@dataclass
class Server:
    name: str
    url: str
    database_url: str
    work: Path
    process: subprocess.Popen[bytes]
    project_id: str = ""
    recordings: list[str] = field(default_factory=list)
    run_ids: list[str] = field(default_factory=list)
    analyses: list[str] = field(default_factory=list)
    email: str = ""
    password: str = ""
    scratch_db: str | None = None
    status_suffix: str = "/status"  # a checkout without the slim status polls the full job
    requests_done: int = 0  # over all rounds: the leak check samples the RSS at 100 and 1 000
    rss: dict[str, int] = field(default_factory=dict)

    @property
    def base(self) -> str:
        return f"/api/v1/projects/{self.project_id}"


def environment(work: Path, database_url: str, code: Path) -> dict[str, str]:
    env = {k: v for k, v in os.environ.items() if not k.startswith("DMHUB_")}
    env.update(
        PYTHONPATH=str(code / "backend"),
        DMHUB_VAR_DIR=str(work),
        DMHUB_DATABASE_URL=database_url,
        DMHUB_LOG_LEVEL="WARNING",
        DMHUB_ENVIRONMENT="development",
        DMHUB_SIGNIN_MAX_FAILURES_PER_ADDRESS="1000",
    )
    return env


def start_server(name: str, database_url: str, *, scratch_db: str | None, code: Path = ROOT) -> Server:
    work = Path(tempfile.mkdtemp(prefix=f"dmhub-load-{name.replace('@', '-')}-"))
    env = environment(work, database_url, code)
    subprocess.run([*DMHUB, "migrate"], env=env, check=True, capture_output=True)
    subprocess.run([*DMHUB, "demo"], env=env, check=True, capture_output=True)
    port = free_port()
    log = open(work / "serve.log", "wb")  # noqa: SIM115 - closed with the process
    process = subprocess.Popen(
        [*DMHUB, "serve", "--host", "127.0.0.1", "--port", str(port)],
        env=env,
        stdout=log,
        stderr=subprocess.STDOUT,
    )
    server = Server(name, f"http://127.0.0.1:{port}", database_url, work, process, scratch_db=scratch_db)
    deadline = time.monotonic() + 240  # a loaded machine: the first start takes a while
    while time.monotonic() < deadline:
        try:
            if httpx.get(f"{server.url}/healthz", timeout=1).status_code == 200:
                break
        except httpx.HTTPError:
            time.sleep(0.2)
    else:
        stop_server(server)
        raise RuntimeError(f"{name}: the server did not answer /healthz in 240 s; see {work / 'serve.log'}")
    describe(server)
    return server


def describe(server: Server) -> None:
    """The demo's project, recordings and runs (read from the database the server uses)."""
    sys.path.insert(0, str(ROOT / "backend"))
    import sqlalchemy as sa

    from dmhub.demo.service import ACCOUNTS
    from dmhub.measurements.models import Recording, Run
    from dmhub.projects.models import Project

    engine = sa.create_engine(server.database_url)
    with engine.connect() as c:
        server.project_id = str(c.execute(sa.select(Project.id)).scalars().first())
        rows = c.execute(
            sa.select(Recording.id, Run.id, Run.role, Run.speed_rad_s)
            .join(Run, Recording.run_id == Run.id)
            .order_by(Recording.created_at)
        ).all()
    engine.dispose()
    server.recordings = [str(r[0]) for r in rows]
    server.run_ids = sorted({str(r[1]) for r in rows if r[2] == "operating" and r[3] is not None})
    account = next(a for a in ACCOUNTS if a.key == "supplier_a")
    server.email, server.password = account.email, account.password


def stop_server(server: Server) -> None:
    log = server.work / "serve.log"
    if log.is_file() and log.stat().st_size:
        tail = log.read_text(errors="replace").splitlines()[-40:]
        print(f"\n{server.name}: the last lines of its log ({log.stat().st_size} bytes):")
        print("\n".join(f"  | {line}" for line in tail))
    if server.process.poll() is None:
        server.process.send_signal(signal.SIGTERM)
        try:
            server.process.wait(30)
        except subprocess.TimeoutExpired:
            server.process.kill()
            server.process.wait()
    if server.scratch_db is not None:
        drop_scratch(server.scratch_db)
    shutil.rmtree(server.work, ignore_errors=True)


def pg_admin_url(pg_url: str) -> str:
    return pg_url.rstrip("/") + "/postgres"


def create_scratch(pg_url: str) -> tuple[str, str]:
    import psycopg

    name = f"dmhub_load_{os.getpid()}_{uuid.uuid4().hex[:6]}"
    with psycopg.connect(pg_admin_url(pg_url), autocommit=True) as conn:
        conn.execute(f'CREATE DATABASE "{name}"')
    return name, f"postgresql+psycopg://{pg_url.split('://', 1)[1].rstrip('/')}/{name}"


_PG_URL = "postgresql://postgres@127.0.0.1:5432"


def drop_scratch(name: str) -> None:
    import psycopg

    with psycopg.connect(pg_admin_url(_PG_URL), autocommit=True) as conn:
        conn.execute(f'DROP DATABASE IF EXISTS "{name}" WITH (FORCE)')


def signed_in(server: Server) -> httpx.Client:
    client = httpx.Client(base_url=server.url, timeout=60, headers={"Accept-Encoding": "gzip"})
    r = client.post("/api/v1/auth/sign-in", json={"email": server.email, "password": server.password})
    r.raise_for_status()
    client.headers["X-CSRF-Token"] = r.json()["csrf_token"]
    return client


def start_job(client: httpx.Client, server: Server, kind: str, params: dict[str, Any]) -> str:
    r = client.post(f"{server.base}/jobs", json={"kind": kind, "params": params})
    if r.status_code != 202:
        raise RuntimeError(f"{kind} job refused: {r.status_code} {r.text[:300]}")
    return str(r.json()["id"])


def wait_job(client: httpx.Client, server: Server, job_id: str, timeout_s: float = 300) -> dict[str, Any]:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        job: dict[str, Any] = client.get(f"{server.base}/jobs/{job_id}").json()
        if job["status"] in ("succeeded", "failed", "cancelled"):
            return job
        time.sleep(0.1)
    raise RuntimeError(f"job {job_id} did not finish in {timeout_s} s")


def warm(server: Server) -> None:
    """Four spectrum analyses to draw, their default figures built once (not timed)."""
    client = signed_in(server)
    try:
        paths = client.get("/api/v1/openapi.json").json()["paths"]
        if "/api/v1/projects/{project_id}/jobs/{job_id}/status" not in paths:
            server.status_suffix = ""
        for rec in server.recordings[:4]:
            job = wait_job(client, server, start_job(client, server, "spectrum", {"recording_id": rec}))
            if job["status"] != "succeeded":
                raise RuntimeError(f"warm-up spectrum failed: {job}")
            server.analyses.append(str(job["result"]["analysis_id"]))
        for analysis_id in server.analyses:
            client.get(f"{server.base}/analyses/{analysis_id}/figure", params={"max_points": 2000})
    finally:
        client.close()


@dataclass
class Round:
    samples: dict[str, list[float]] = field(default_factory=lambda: defaultdict(list))
    errors: dict[str, list[str]] = field(default_factory=lambda: defaultdict(list))
    elapsed_s: float = 0.0
    load_before: str = ""
    load_after: str = ""
    rss: dict[str, int] = field(default_factory=dict)


def run_round(server: Server, *, clients: int, duration_s: float, seed: int) -> Round:
    out = Round(load_before=loadavg())
    lock = threading.Lock()
    sessions = [signed_in(server) for _ in range(clients + 1)]  # before the clock starts (argon2 sign-ins)
    stop_at = time.monotonic() + duration_s
    recent_jobs: list[str] = []
    etags: dict[str, str] = {}
    uncached = iter(range(16 + seed * 100_000, 20_000_000))

    def record(cls: str, seconds: float, error: str | None) -> None:
        with lock:
            out.samples[cls].append(seconds)
            if error:
                out.errors[cls].append(error)
            server.requests_done += 1
            n = server.requests_done
        if n in (100, 1000):
            server.rss[f"after {n}"] = rss_bytes(server.process.pid)

    def waterfall_keeper(client: httpx.Client) -> None:
        while time.monotonic() < stop_at:
            try:
                job_id = start_job(client, server, "waterfall", {"run_ids": server.run_ids})
                while time.monotonic() < stop_at:
                    state = client.get(f"{server.base}/jobs/{job_id}{server.status_suffix}").json()
                    if state["status"] in ("succeeded", "failed", "cancelled"):
                        break
                    time.sleep(0.5)
            except (httpx.HTTPError, RuntimeError) as exc:
                record("waterfall", 0.0, repr(exc))
                time.sleep(1)

    def worker(index: int, client: httpx.Client) -> None:
        rng = random.Random(seed * 1000 + index)
        classes, weights = list(MIX), list(MIX.values())
        lists = ("analyses", "jobs", "equipment", "models")
        turn = index
        while time.monotonic() < stop_at:
            cls = rng.choices(classes, weights)[0]
            headers: dict[str, str] = {}
            method, path, params, body = "GET", "", None, None
            if cls == "list":
                path, turn = f"{server.base}/{lists[turn % len(lists)]}", turn + 1
            elif cls == "fig_cached":
                path = f"{server.base}/analyses/{rng.choice(server.analyses)}/figure"
                params = {"max_points": 2000}
            elif cls == "fig_uncached":
                path = f"{server.base}/analyses/{rng.choice(server.analyses)}/figure"
                with lock:
                    params = {"max_points": 2001 + next(uncached) % 17_999}
            elif cls == "status":
                with lock:
                    job_id = rng.choice(recent_jobs) if recent_jobs else None
                if job_id is None:
                    cls, path = "healthz", "/healthz"
                else:
                    path = f"{server.base}/jobs/{job_id}{server.status_suffix}"
                    if job_id in etags:
                        headers["If-None-Match"] = etags[job_id]
            elif cls == "job_start":
                method, path = "POST", f"{server.base}/jobs"
                body = {"kind": "spectrum", "params": {"recording_id": rng.choice(server.recordings)}}
            else:
                path = "/healthz"
            t0 = time.perf_counter()
            error = None
            try:
                r = client.request(method, path, params=params, json=body, headers=headers)
                _ = r.content
                ok = r.status_code in ((202,) if cls == "job_start" else (200, 304))
                if not ok:
                    error = f"{r.status_code} {r.text[:200]}"
                elif cls == "job_start":
                    with lock:
                        recent_jobs.append(str(r.json()["id"]))
                        del recent_jobs[:-20]
                elif cls == "status" and "etag" in r.headers:
                    etags[str(job_id)] = r.headers["etag"]
            except httpx.HTTPError as exc:
                error = repr(exc)
            record(cls, time.perf_counter() - t0, error)

    threads = [threading.Thread(target=worker, args=(i, s), daemon=True) for i, s in enumerate(sessions[:-1])]
    threads.append(threading.Thread(target=waterfall_keeper, args=(sessions[-1],), daemon=True))
    t0 = time.monotonic()
    for t in threads:
        t.start()
    for t in threads:
        t.join(duration_s + 120)
    out.elapsed_s = time.monotonic() - t0
    out.rss["end"] = server.rss[f"end of round {seed}"] = rss_bytes(server.process.pid)
    out.load_after = loadavg()
    for s in sessions:
        s.close()
    return out


def pct(values: list[float], q: float) -> float:
    if not values:
        return float("nan")
    ordered = sorted(values)
    k = min(len(ordered) - 1, max(0, round(q / 100 * (len(ordered) - 1))))
    return ordered[k] * 1000


def print_round(name: str, i: int, rnd: Round) -> dict[str, dict[str, float]]:
    total = sum(len(v) for v in rnd.samples.values())
    errors = sum(len(v) for v in rnd.errors.values())
    print(
        f"\n{name} round {i + 1}: {total} requests in {rnd.elapsed_s:.1f} s = {total / rnd.elapsed_s:.1f} req/s, "
        f"{errors} errors; load {rnd.load_before} → {rnd.load_after}; "
        + ", ".join(f"RSS {k} {v / 2**20:.0f} MiB" for k, v in rnd.rss.items())
    )
    print(f"  {'class':13s} {'n':>6s} {'err':>4s} {'req/s':>7s} {'p50':>8s} {'p95':>8s} {'p99':>8s}  [ms]")
    stats: dict[str, dict[str, float]] = {}
    for cls in (*MIX, "waterfall"):
        v = rnd.samples.get(cls, [])
        if not v and not rnd.errors.get(cls):
            continue
        row = {
            "n": float(len(v)),
            "errors": float(len(rnd.errors.get(cls, []))),
            "rps": len(v) / rnd.elapsed_s,
            "p50": pct(v, 50),
            "p95": pct(v, 95),
            "p99": pct(v, 99),
        }
        stats[cls] = row
        print(
            f"  {cls:13s} {int(row['n']):6d} {int(row['errors']):4d} {row['rps']:7.1f} "
            f"{row['p50']:8.1f} {row['p95']:8.1f} {row['p99']:8.1f}"
        )
        for e in rnd.errors.get(cls, [])[:3]:
            print(f"      error: {e}")
    stats["all"] = {"rps": total / rnd.elapsed_s, "errors": float(errors), "n": float(total)}
    return stats


def summarise(server: Server, rounds: list[Round], tables: list[dict[str, dict[str, float]]]) -> list[str]:
    name = server.name
    misses: list[str] = []
    print(f"\n{name}: median (min–max) over {len(rounds)} round(s)")
    for cls in ("all", *MIX):
        rows = [t[cls] for t in tables if cls in t]
        if not rows:
            continue
        parts = []
        for key in ("rps", "p50", "p95", "p99"):
            vals = [r[key] for r in rows if key in r]
            if vals:
                parts.append(f"{key} {statistics.median(vals):.1f} ({min(vals):.1f}–{max(vals):.1f})")
        print(f"  {cls:13s} " + ", ".join(parts))
    for (cls, q), limit in TARGETS_MS.items():
        vals = [t[cls][f"p{q}"] for t in tables if cls in t]
        if vals and statistics.median(vals) > limit:
            misses.append(f"{name}: {cls} p{q} median {statistics.median(vals):.0f} ms > {limit:.0f} ms")
    if any(t["all"]["n"] < 100 for t in tables):
        misses.append(f"{name}: a round made fewer than 100 requests")
    errors = sum(int(t["all"]["errors"]) for t in tables)
    if errors:
        misses.append(f"{name}: {errors} errors")
    first = server.rss.get("after 100")
    print(
        f"  {server.requests_done} requests in all; RSS "
        + ", ".join(f"{k} {v / 2**20:.0f} MiB" for k, v in server.rss.items())
    )
    if "after 1000" not in server.rss:
        misses.append(f"{name}: fewer than 1 000 requests in all: no leak check")
    for label in ("after 1000", f"end of round {len(rounds)}"):
        value = server.rss.get(label)
        if first and value:
            ratio = value / first
            print(f"  RSS {label} / after 100 = {ratio:.2f} ({value / 2**20:.0f} / {first / 2**20:.0f} MiB)")
            if ratio > RSS_GROWTH_LIMIT:
                misses.append(f"{name}: RSS {label} is {ratio:.2f} × the RSS after 100 requests")
    return misses


def main() -> int:
    global _PG_URL
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--db", default="sqlite,postgres", help="comma-separated: sqlite, postgres")
    parser.add_argument("--clients", type=int, default=20)
    parser.add_argument("--duration", type=float, default=60.0, help="seconds per round (at most 600)")
    parser.add_argument("--repeat", type=int, default=3, help="rounds per database")
    parser.add_argument("--pg-url", default=_PG_URL)
    parser.add_argument(
        "--compare",
        type=Path,
        default=None,
        help="another checkout (e.g. /work/main): its server runs the same rounds, interleaved, and the "
        "ratios of the medians are printed",
    )
    args = parser.parse_args()
    args.duration = min(args.duration, 600.0)
    _PG_URL = args.pg_url
    servers: dict[str, Server] = {}
    misses: list[str] = []
    try:
        codes = [("", ROOT)] + ([("@" + args.compare.name, args.compare.resolve())] if args.compare else [])
        for db in [n.strip() for n in args.db.split(",") if n.strip()]:
            for suffix, code in codes:
                name = db + suffix
                if db == "sqlite":
                    work_db = Path(tempfile.mkdtemp(prefix="dmhub-load-db-")) / "dmhub.sqlite3"
                    servers[name] = start_server(name, f"sqlite:///{work_db}", scratch_db=None, code=code)
                elif db == "postgres":
                    scratch, url = create_scratch(args.pg_url)
                    try:
                        servers[name] = start_server(name, url, scratch_db=scratch, code=code)
                    except BaseException:
                        drop_scratch(scratch)
                        raise
                else:
                    raise SystemExit(f"unknown --db {db!r}")
                warm(servers[name])
                print(
                    f"{name}: serving {servers[name].url} (pid {servers[name].process.pid}, code {code}), "
                    f"{len(servers[name].recordings)} recordings, {len(servers[name].analyses)} warmed analyses"
                )
        names = list(servers)
        rounds: dict[str, list[Round]] = {n: [] for n in names}
        tables: dict[str, list[dict[str, dict[str, float]]]] = {n: [] for n in names}
        for i in range(args.repeat):
            for name in names:
                rnd = run_round(servers[name], clients=args.clients, duration_s=args.duration, seed=i + 1)
                rounds[name].append(rnd)
                tables[name].append(print_round(name, i, rnd))
        for name in names:
            if "@" in name:  # the comparison checkout: reported, not held to the targets
                summarise(servers[name], rounds[name], tables[name])
            else:
                misses += summarise(servers[name], rounds[name], tables[name])
        for name in [n for n in names if "@" in n]:
            mine = name.split("@")[0]
            print(f"\n{mine} / {name} (median over rounds; rps > 1 is more here, latencies < 1 faster here):")
            for cls in ("all", *MIX):
                for key in ("rps", "p50", "p95"):
                    a = [t[cls][key] for t in tables[mine] if cls in t and key in t[cls]]
                    b = [t[cls][key] for t in tables[name] if cls in t and key in t[cls]]
                    if a and b and statistics.median(b) > 0:
                        print(f"  {cls:13s} {key}: {statistics.median(a) / statistics.median(b):.2f}")
    finally:
        for server in servers.values():
            stop_server(server)
    print()
    for miss in misses:
        print(f"MISSED {miss}")
    print("all targets met" if not misses else f"{len(misses)} target(s) missed")
    return 1 if misses else 0


if __name__ == "__main__":
    sys.exit(main())
