"""Generate ``dmhub_api`` (the typed API client) from the backend's OpenAPI document with openapi-python-client.

``python clients/python/generate.py`` (``make python-client``) regenerates ``clients/python/dmhub_api``;
``--check`` only compares a fresh generation with the committed package. Both fail when the generator
says anything but its one "Generating …" line (a warning means an endpoint or schema was left out:
fix the OpenAPI document or ``openapi-python-client.yaml``). tests/client/test_generated_client.py runs
the same functions.

The generator lives in a virtualenv of its own (``.venv-generator``, from
``clients/python/requirements-generator.txt``): every openapi-python-client release requires httpx<0.29,
which dmhub's ``.venv`` has. ``OPENAPI_PYTHON_CLIENT`` names another generator executable.
"""

from __future__ import annotations

import filecmp
import os
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path

HERE = Path(__file__).resolve().parent
REPO_ROOT = HERE.parents[1]
OPENAPI = REPO_ROOT / "frontend" / "src" / "client" / "openapi.json"
CONFIG = HERE / "openapi-python-client.yaml"
PACKAGE = HERE / "dmhub_api"
GENERATOR_VENV = REPO_ROOT / ".venv-generator"


class GenerationError(RuntimeError):
    pass


def generator() -> Path:
    """The openapi-python-client executable (its folder has the ruff its post hooks run)."""
    named = os.environ.get("OPENAPI_PYTHON_CLIENT")
    return Path(named) if named else GENERATOR_VENV / "bin" / "openapi-python-client"


def generate(out_dir: Path, *, openapi: Path = OPENAPI) -> Path:
    """Generate the package into ``out_dir/dmhub_api`` and return that folder; raise
    :class:`GenerationError` when the generator fails or prints anything beyond "Generating …"."""
    exe = generator()
    if not exe.exists():
        raise GenerationError(f"{exe} is missing: run `make python-client` (or set OPENAPI_PYTHON_CLIENT)")
    target = out_dir / "dmhub_api"
    env = {**os.environ, "PATH": os.pathsep.join([str(exe.parent), os.environ.get("PATH", "")])}
    proc = subprocess.run(
        [
            str(exe),
            "generate",
            "--path",
            str(openapi),
            "--config",
            str(CONFIG),
            "--meta",
            "none",
            "--output-path",
            str(target),
        ],
        capture_output=True,
        text=True,
        env=env,
        cwd=out_dir,
        check=False,
    )
    said = [line for line in (proc.stdout + proc.stderr).splitlines() if line.strip()]
    extra = [line for line in said if not line.startswith("Generating ")]
    if proc.returncode != 0 or extra:
        raise GenerationError(f"openapi-python-client (exit {proc.returncode}) said:\n" + "\n".join(said))
    for cache in target.rglob("__pycache__"):
        shutil.rmtree(cache)
    return target


def differences(a: Path, b: Path) -> list[str]:
    """Files (relative paths) that differ between two trees, or exist in one only."""
    out: list[str] = []

    def walk(cmp: filecmp.dircmp[str], prefix: str) -> None:
        out.extend(prefix + n for n in cmp.left_only + cmp.right_only + cmp.funny_files)
        _, mismatch, errors = filecmp.cmpfiles(cmp.left, cmp.right, cmp.common_files, shallow=False)
        out.extend(prefix + n for n in mismatch + errors)
        for name, sub in cmp.subdirs.items():
            walk(sub, f"{prefix}{name}/")

    walk(filecmp.dircmp(a, b, ignore=["__pycache__"]), "")
    return sorted(out)


def main(argv: list[str]) -> int:
    check = "--check" in argv
    with tempfile.TemporaryDirectory(prefix="dmhub-api-") as tmp:
        try:
            fresh = generate(Path(tmp))
        except GenerationError as e:
            print(e, file=sys.stderr)
            return 1
        if check:
            changed = differences(PACKAGE, fresh) if PACKAGE.exists() else ["dmhub_api/ (missing)"]
            if changed:
                print("clients/python/dmhub_api is out of date (run `make python-client`):", file=sys.stderr)
                print("\n".join(f"  {c}" for c in changed), file=sys.stderr)
                return 1
            print("clients/python/dmhub_api is up to date")
            return 0
        if PACKAGE.exists():
            shutil.rmtree(PACKAGE)
        shutil.copytree(fresh, PACKAGE)
        print(f"wrote {PACKAGE.relative_to(REPO_ROOT)}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main(sys.argv[1:]))
