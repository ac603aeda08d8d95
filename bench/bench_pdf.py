"""The demo description document's PDF with the kept-alive export browser (issue #18 item 6).

    .venv/bin/python bench/bench_pdf.py [--repeat 3]

``dmhub demo`` is loaded into a temporary SQLite database (not timed); then the PDF of the demo model's
version 2 (:func:`dmhub.model_documents.render.render_pdf`, what ``GET …/document/render?format=pdf``
runs) is made: once cold (the kept-alive browser starts), then ``--repeat`` times warm, interleaved with
as many renders in a browser started for the call (``keep_alive=False``, what every PDF cost before).

Target: the warm PDF's median ≤ 3 s. Medians, spreads and the load average are printed; exit status 1
when the target is missed.
"""

from __future__ import annotations

import argparse
import shutil
import statistics
import sys
import tempfile
import time
from pathlib import Path

TARGET_S = 3.0


def main() -> int:
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--repeat", type=int, default=3)
    args = ap.parse_args()
    work = Path(tempfile.mkdtemp(prefix="dmhub-bench-pdf-"))
    try:
        return bench(work, args.repeat)
    finally:
        shutil.rmtree(work, ignore_errors=True)


def bench(work: Path, repeat: int) -> int:
    from unittest import mock

    from dmhub.core.config import Settings
    from dmhub.core.db import Database
    from dmhub.core.migrate import upgrade
    from dmhub.demo.models import load_demo_models
    from dmhub.demo.requirements import load_demo_requirements
    from dmhub.demo.service import load_demo
    from dmhub.demo.wheel_campaign import load_demo_campaign
    from dmhub.disturbance_models.models import ModelVersion
    from dmhub.figures import export
    from dmhub.model_documents import render

    settings = Settings(environment="test", var_dir=work, log_level="WARNING", log_format="text")
    upgrade(settings.database_url)
    db = Database(settings.database_url)
    with db.session() as s:
        data = load_demo(s, settings=settings)
        campaign = load_demo_campaign(
            s,
            settings=settings,
            project_id=data.project_id,
            organisation_id=data.organisation_ids["supplier_a"],
            actor_id=data.user_ids["supplier_a"],
        )
        requirement = load_demo_requirements(
            s, project_id=data.project_id, actor_id=data.user_ids["reviewer"]
        )
        models = load_demo_models(
            s,
            settings=settings,
            project_id=data.project_id,
            campaign=campaign,
            supplier_id=data.user_ids["supplier_a"],
            reviewer_id=data.user_ids["reviewer"],
            requirement_set_id=requirement.requirement_set_id,
        )
    version_id = models.version_ids[2]

    def pdf(keep_alive: bool) -> float:
        original = export.export_figures

        def patched(*a: object, **kw: object) -> list[bytes]:
            return original(*a, **{**kw, "keep_alive": keep_alive})  # type: ignore[arg-type]

        t0 = time.perf_counter()
        with db.session() as s, mock.patch.object(export, "export_figures", patched):
            version = s.get(ModelVersion, version_id)
            assert version is not None
            body = render.render_pdf(render.load(s, version))
        assert body.startswith(b"%PDF")
        return time.perf_counter() - t0

    load_before = " ".join(Path("/proc/loadavg").read_text().split()[:3])
    cold = pdf(True)
    warm, alone = [], []
    for _ in range(repeat):
        warm.append(pdf(True))
        alone.append(pdf(False))
    export.close_renderers()
    db.dispose()
    load_after = " ".join(Path("/proc/loadavg").read_text().split()[:3])
    print(f"load average {load_before} → {load_after}")
    print(f"first PDF (the kept-alive browser starts): {cold:.2f} s")
    print(f"warm (kept alive): median {statistics.median(warm):.2f} s ({min(warm):.2f}–{max(warm):.2f})")
    print(f"a browser per PDF: median {statistics.median(alone):.2f} s ({min(alone):.2f}–{max(alone):.2f})")
    if statistics.median(warm) > TARGET_S:
        print(f"MISSED warm PDF median {statistics.median(warm):.2f} s > {TARGET_S} s")
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
