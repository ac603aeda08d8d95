"""Benchmark: a waterfall of 80 speeds × 4096 bins in the browser (issue 10, browser half).

Workload: 80 constant-speed runs (300 … 6000 rpm, one force channel, fs = 8190 Hz, 2 s each, 1N/2N/3N
lines and a structural resonance on noise) uploaded through the normal ingest path, and a real
``waterfall`` job over them with 1 Hz resolution — 8190-sample segments, so 4096 frequency bins per
speed. A real ``dmhub serve`` then answers the request the waterfall view makes,
``GET …/analyses/{id}/figure?channel=Fx&quantity=narrowband_rms`` (the server decimates to its default
2000 frequency columns, per-bucket maxima, 0.01 dB), and headless Chromium (Playwright, Debian's
/usr/bin/chromium) times, in one page of the server's origin with plotly.js-dist-min loaded:

* **endpoint**: ``fetch`` of that URL → ``response.json()`` → ``Plotly.react`` → plotly's
  ``plotly_afterplot`` event;
* **local** (the baseline): the same figure's JSON, saved to a local file and read into the page
  beforehand → ``JSON.parse`` → ``Plotly.react`` → ``plotly_afterplot``.

Each trial draws into a fresh, already initialised plot div of the waterfall view's size; the two kinds
are interleaved after a warm-up of each, and the medians are compared (the machine is shared).

Targets: the response body ≤ 2 MB (2 000 000 bytes) and median(endpoint) ≤ 2 × median(local). Printed:
sizes (body, and bytes on the wire), both medians and the ratio, and — for reference, no target — the
time the app's own waterfall page takes from navigation to its first drawn waterfall. Exit status 1 when
a target is missed.

    .venv/bin/python bench/bench_waterfall_render.py [--runs 80] [--trials 7]
"""

from __future__ import annotations

import argparse
import json
import math
import os
import shutil
import socket
import statistics
import subprocess
import sys
import tempfile
import time
import urllib.request
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

TARGET_BYTES = 2_000_000
TARGET_RATIO = 2.0
FS_HZ = 8190.0  # 1 Hz resolution → 8190-sample segments → 4096 one-sided bins
DURATION_S = 2.0
PLOTLY_JS = ROOT / "frontend" / "node_modules" / "plotly.js-dist-min" / "plotly.min.js"
CHROMIUM = os.environ.get("BROWSER_PATH") or shutil.which("chromium") or "/usr/bin/chromium"

PAGE = """<!doctype html><html><head><meta charset="utf-8"><title>waterfall render bench</title></head>
<body style="margin:0"><div id="slot"></div></body></html>"""

TRIAL_JS = """
async ([kind, url, width, height]) => {
  const div = document.createElement("div");
  div.style.width = width + "px";
  div.style.height = height + "px";
  document.getElementById("slot").appendChild(div);
  await Plotly.newPlot(div, [], {});            // an initialised, empty plot (as the view has), not timed
  let resolveDone;
  const done = new Promise((r) => (resolveDone = r));
  div.on("plotly_afterplot", () => resolveDone(performance.now()));
  const t0 = performance.now();
  let fig;
  if (kind === "endpoint") {
    const res = await fetch(url, { credentials: "same-origin", headers: { Accept: "application/json" } });
    if (!res.ok) throw new Error("GET " + url + ": " + res.status);
    fig = await res.json();
  } else {
    fig = JSON.parse(window.__localFigure);
  }
  const layout = { ...fig.layout, width, height };
  Plotly.react(div, fig.data, layout, { displaylogo: false });
  const t1 = await done;
  Plotly.purge(div);
  div.remove();
  return t1 - t0;
}
"""


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return int(s.getsockname()[1])


def setup(var: Path, n_runs: int) -> dict[str, object]:
    """Accounts, a wheel, a campaign and ``n_runs`` ingested runs (not timed)."""
    from dmhub.core.config import Settings
    from dmhub.core.migrate import upgrade
    from dmhub.demo.service import load_demo
    from dmhub.equipment import schemas as eq_schemas
    from dmhub.equipment import service as eq_service
    from dmhub.main import create_app
    from dmhub.measurements import receiving as m_receiving
    from dmhub.measurements import schemas as m_schemas
    from dmhub.measurements import service as m_service
    from dmhub.measurements import uploads as m_uploads

    settings = Settings(environment="test", var_dir=var, log_level="WARNING")
    upgrade(settings.database_url)
    app = create_app(settings)
    try:
        with app.state.db.session() as s:
            demo = load_demo(s, settings=settings)
        run_ids: list[str] = []
        rng = np.random.default_rng(2026)
        n = int(FS_HZ * DURATION_S)
        t = np.arange(n) / FS_HZ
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
            for k, rpm in enumerate(np.linspace(300.0, 6000.0, n_runs)):
                run = m_service.create_run(
                    session=s,
                    campaign=campaign,
                    data=m_schemas.RunCreate(
                        name=f"{rpm:.0f} rpm",
                        condition=m_schemas.OperatingCondition(speed_rpm=float(rpm), mode="constant_speed"),
                    ),
                )
                omega = rpm * 2 * math.pi / 60
                x = 1e-3 * rng.standard_normal(n) + 0.02 * np.sin(2 * math.pi * 420.0 * t)
                for h, c in ((1.0, 1e-6), (2.0, 3e-7), (3.0, 1e-7)):
                    x += c * omega**2 * np.sin(h * omega * t + 0.1 * h)
                path = var / f"run{k}.npz"
                np.savez(
                    path,
                    data=x[None, :],
                    channel_names=np.array(["Fx"]),
                    units=np.array(["N"]),
                    fs_hz=np.array(FS_HZ),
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
        account = demo.account("supplier_a")
        return {
            "project_id": str(demo.project_id),
            "run_ids": run_ids,
            "email": account.email,
            "password": account.password,
        }
    finally:
        app.state.db.dispose()


def serve(var: Path, port: int) -> subprocess.Popen[bytes]:
    env = {
        **os.environ,
        "DMHUB_VAR_DIR": str(var),
        "DMHUB_ENVIRONMENT": "test",
        "DMHUB_PORT": str(port),
        "DMHUB_HOST": "127.0.0.1",
        "DMHUB_JOB_BACKEND": "embedded",
        "DMHUB_LOG_LEVEL": "WARNING",
    }
    env.pop("DMHUB_DATABASE_URL", None)
    dmhub = str(Path(sys.executable).with_name("dmhub"))
    log = open(var / "server.log", "wb")  # noqa: SIM115 - the process owns it
    proc = subprocess.Popen([dmhub, "serve"], env=env, stdout=log, stderr=subprocess.STDOUT)
    deadline = time.monotonic() + 30
    while True:
        try:
            with urllib.request.urlopen(f"http://127.0.0.1:{port}/healthz", timeout=1):
                return proc
        except OSError:
            if proc.poll() is not None or time.monotonic() > deadline:
                raise RuntimeError((var / "server.log").read_text()) from None
            time.sleep(0.2)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--runs", type=int, default=80)
    parser.add_argument("--trials", type=int, default=7)
    args = parser.parse_args()
    if not Path(CHROMIUM).exists():
        print(f"Chromium not found at {CHROMIUM}", file=sys.stderr)
        return 2
    if not PLOTLY_JS.is_file():
        print(f"{PLOTLY_JS} missing: run `npm ci` in frontend/", file=sys.stderr)
        return 2

    import httpx
    from playwright.sync_api import sync_playwright

    var = Path(tempfile.mkdtemp(prefix="bench-waterfall-render-"))
    t0 = time.perf_counter()
    print(
        f"setting up {args.runs} runs × 1 channel × {int(FS_HZ * DURATION_S)} samples at {FS_HZ:g} Hz …",
        flush=True,
    )
    info = setup(var, args.runs)
    port = free_port()
    proc = serve(var, port)
    url = f"http://127.0.0.1:{port}"
    base = f"{url}/api/v1/projects/{info['project_id']}"
    try:
        with httpx.Client(timeout=120) as client:
            r = client.post(
                f"{url}/api/v1/auth/sign-in", json={"email": info["email"], "password": info["password"]}
            )
            r.raise_for_status()
            client.headers["X-CSRF-Token"] = r.json()["csrf_token"]
            r = client.post(
                f"{base}/jobs",
                json={"kind": "waterfall", "params": {"run_ids": info["run_ids"], "resolution_hz": 1.0}},
            )
            assert r.status_code == 202, r.text
            job = r.json()
            while job["status"] not in ("succeeded", "failed", "cancelled"):
                time.sleep(0.2)
                job = client.get(f"{base}/jobs/{job['id']}").json()
            assert job["status"] == "succeeded", job
            analysis_id = job["result"]["analysis_id"]
            analysis = client.get(f"{base}/analyses/{analysis_id}").json()
        n_rows = analysis["summary"]["n_rows"]
        n_bins = analysis["resolved"]["spectral"]["nfft"] // 2 + 1
        print(
            f"set up in {time.perf_counter() - t0:.1f} s: waterfall of {n_rows} speeds × {n_bins} bins",
            flush=True,
        )
        # The request the waterfall view makes (views/analysis/WaterfallResult.tsx: channel and quantity).
        figure_url = f"{base}/analyses/{analysis_id}/figure?channel=Fx&quantity=narrowband_rms"

        with sync_playwright() as pw:
            browser = pw.chromium.launch(
                executable_path=CHROMIUM,
                headless=True,
                args=["--no-sandbox", "--disable-gpu", "--no-first-run"],
            )
            context = browser.new_context(viewport={"width": 1280, "height": 900})
            r2 = context.request.post(
                f"{url}/api/v1/auth/sign-in", data={"email": info["email"], "password": info["password"]}
            )
            assert r2.ok, r2.text()
            page = context.new_page()
            page.route(
                f"{url}/bench", lambda route: route.fulfill(status=200, content_type="text/html", body=PAGE)
            )
            page.goto(f"{url}/bench")
            page.add_script_tag(path=str(PLOTLY_JS))
            sizes = page.evaluate(
                """async (url) => {
                    const res = await fetch(url, { credentials: "same-origin" });
                    const text = await res.text();
                    await new Promise((r) => setTimeout(r, 50));
                    const entry = performance.getEntriesByName(new URL(url, location.href).href).pop();
                    return { body: new TextEncoder().encode(text).length, wire: entry ? entry.transferSize : null,
                             encoding: res.headers.get("content-encoding"), text };
                }""",
                figure_url,
            )
            local = var / "waterfall-figure.json"
            local.write_text(sizes.pop("text"), encoding="utf-8")
            page.evaluate("(text) => { window.__localFigure = text; }", local.read_text(encoding="utf-8"))
            fig = json.loads(local.read_text(encoding="utf-8"))
            heat = fig["data"][0]
            n_cols = len(heat["x"])
            width, height = 1200, int(fig["layout"].get("height") or 560)
            times: dict[str, list[float]] = {"endpoint": [], "local": []}
            for kind in ("endpoint", "local"):  # warm-up (JIT, plotly's first draw of a heatmap)
                page.evaluate(TRIAL_JS, [kind, figure_url, width, height])
            for _ in range(args.trials):
                for kind in ("endpoint", "local"):
                    times[kind].append(float(page.evaluate(TRIAL_JS, [kind, figure_url, width, height])))

            # For reference: the app's own waterfall page, navigation → first drawn waterfall.
            app_ms = None
            if (ROOT / "frontend" / "dist" / "index.html").is_file():
                view = context.new_page()
                start = time.perf_counter()
                view.goto(f"{url}/projects/{info['project_id']}/analyses/{analysis_id}")
                view.wait_for_function(
                    "Number(document.querySelector('[data-testid=waterfall-plot]')?.dataset.rendered ?? 0) >= 1",
                    timeout=60_000,
                )
                app_ms = (time.perf_counter() - start) * 1000
            browser.close()
    finally:
        proc.terminate()
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
        shutil.rmtree(var, ignore_errors=True)

    endpoint = statistics.median(times["endpoint"])
    baseline = statistics.median(times["local"])
    ratio = endpoint / baseline
    print(
        f"figure: heatmap {len(heat['y'])} speeds × {n_cols} columns (from {n_bins} bins), {len(fig['data']) - 1} order lines"
    )
    wire = sizes["wire"]
    print(
        f"size: {sizes['body']:,} bytes of JSON (target ≤ {TARGET_BYTES:,}); on the wire "
        f"{wire:,} bytes ({sizes['encoding'] or 'identity'})"
        if wire
        else f"size: {sizes['body']:,} bytes of JSON (target ≤ {TARGET_BYTES:,})"
    )
    print(
        f"render to plotly_afterplot, median of {args.trials}: endpoint {endpoint:.1f} ms "
        f"(fetch + parse + draw; all {', '.join(f'{t:.0f}' for t in times['endpoint'])}), "
        f"local JSON {baseline:.1f} ms (parse + draw; all {', '.join(f'{t:.0f}' for t in times['local'])})"
    )
    print(f"ratio endpoint / local: {ratio:.2f} (target ≤ {TARGET_RATIO:g})")
    if app_ms is not None:
        print(
            f"for reference, the app's waterfall page from navigation to the drawn waterfall: {app_ms:.0f} ms"
        )
    ok = sizes["body"] <= TARGET_BYTES and ratio <= TARGET_RATIO
    print("OK" if ok else "TARGET MISSED")
    return 0 if ok else 1


if __name__ == "__main__":
    raise SystemExit(main())
