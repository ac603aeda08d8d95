"""The wheel alone deploys: built like ``make wheel`` (the backend with the built web interface in
``dmhub/frontend_dist``), installed into a fresh virtualenv without its dependencies (they come from the
test's own site-packages on PYTHONPATH, so nothing is downloaded), it migrates a new SQLite file and
serves ``/healthz`` and the UI at ``/`` — from the installed package, not the source tree."""

from __future__ import annotations

import os
import shutil
import site
import subprocess
import sys
import time
import urllib.request
from pathlib import Path

import pytest

from tests.jobs.conftest import free_port

ROOT = Path(__file__).resolve().parents[1]
DIST = ROOT / "frontend" / "dist"

pytestmark = [
    pytest.mark.slow,
    pytest.mark.skipif(not (DIST / "index.html").is_file(), reason="frontend/dist not built (make frontend)"),
]


def run(*argv: str | Path, **kwargs: object) -> subprocess.CompletedProcess[str]:
    out = subprocess.run([str(a) for a in argv], capture_output=True, text=True, timeout=300, **kwargs)  # type: ignore[call-overload]
    assert out.returncode == 0, f"{argv}: {out.stdout}\n{out.stderr}"
    return out


def test_wheel_installs_migrates_and_serves_the_ui(tmp_path: Path) -> None:
    source = tmp_path / "src"
    shutil.copytree(
        ROOT / "backend", source, ignore=shutil.ignore_patterns("*.egg-info", "build", "__pycache__")
    )
    shutil.copytree(DIST, source / "dmhub" / "frontend_dist")
    wheels = tmp_path / "wheels"
    run(
        sys.executable,
        "-m",
        "pip",
        "wheel",
        "--quiet",
        "--no-deps",
        "--no-build-isolation",
        "-w",
        wheels,
        source,
    )
    [wheel] = wheels.glob("dmhub-*.whl")

    venv = tmp_path / "venv"
    run(sys.executable, "-m", "venv", venv)
    python = venv / "bin" / "python"
    run(python, "-m", "pip", "install", "--quiet", "--no-deps", "--no-index", wheel)

    work = tmp_path / "run"  # neither the source tree nor its frontend/dist is reachable from here
    work.mkdir()
    env = {
        "PATH": f"{venv / 'bin'}:/usr/bin:/bin",
        "PYTHONPATH": os.pathsep.join(site.getsitepackages()),  # the dependencies, not dmhub
        "HOME": str(tmp_path),
        "DMHUB_ENVIRONMENT": "test",
        "DMHUB_VAR_DIR": str(work / "var"),
        "DMHUB_LOG_FORMAT": "text",
        "DMHUB_LOG_LEVEL": "WARNING",
    }
    where = run(
        python,
        "-c",
        "import dmhub, dmhub.core.config as c; print(dmhub.__file__); print(c.Settings().frontend_dist)",
        cwd=work,
        env=env,
    )
    module_file, frontend_dist = where.stdout.split()
    assert module_file.startswith(str(venv)), module_file  # the installed copy, not the checkout
    assert frontend_dist == str(Path(module_file).parent / "frontend_dist")

    migrated = run(venv / "bin" / "dmhub", "migrate", cwd=work, env=env)
    assert "database at head" in migrated.stdout
    assert (work / "var" / "dmhub.sqlite3").stat().st_size > 0

    port = free_port()
    server = subprocess.Popen(
        [str(venv / "bin" / "dmhub"), "serve", "--port", str(port)],
        cwd=work,
        env=env,
        stdout=subprocess.PIPE,
        stderr=subprocess.STDOUT,
        text=True,
    )
    try:
        base = f"http://127.0.0.1:{port}"
        deadline = time.monotonic() + 120
        while True:
            try:
                with urllib.request.urlopen(f"{base}/healthz", timeout=10) as r:
                    assert r.status == 200
                    break
            except OSError:
                if server.poll() is not None or time.monotonic() > deadline:
                    raise AssertionError(f"dmhub serve did not start:\n{server.communicate()[0]}") from None
                time.sleep(0.2)
        with urllib.request.urlopen(f"{base}/", timeout=60) as r:
            assert r.status == 200 and r.read().decode() == (DIST / "index.html").read_text()
        with urllib.request.urlopen(f"{base}/readyz", timeout=60) as r:
            assert r.status == 200
    finally:
        server.terminate()
        server.wait(timeout=20)
