"""The generated API client of the frontend is up to date with the backend.

`frontend/src/client/openapi.json` (the backend's OpenAPI document) and `frontend/src/client/schema.d.ts`
(its TypeScript types, made by openapi-typescript) are committed and never edited by hand. When a route or
a schema changes, `make client` regenerates both; these tests fail until it has been run.
"""

from __future__ import annotations

import difflib
import json
import shutil
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
FRONTEND = ROOT / "frontend"
CLIENT = FRONTEND / "src" / "client"
OPENAPI_TS = FRONTEND / "node_modules" / ".bin" / "openapi-typescript"
FIX = "the generated client is out of date: run `make client` and commit frontend/src/client/"


def _diff(expected: str, actual: str, name: str) -> str:
    lines = difflib.unified_diff(
        actual.splitlines(), expected.splitlines(), f"committed {name}", f"generated {name}", lineterm="", n=1
    )
    return "\n".join(list(lines)[:40])


@pytest.fixture(scope="module")
def fresh_spec(tmp_path_factory: pytest.TempPathFactory) -> str:
    """The document as `make client` writes it: in a process of its own, so the job kinds that tests
    register in this one (``test.count`` …) are not in it."""
    out = tmp_path_factory.mktemp("openapi") / "openapi.json"
    subprocess.run(
        [sys.executable, str(FRONTEND / "scripts" / "write_openapi.py"), str(out)], check=True, timeout=300
    )
    return out.read_text(encoding="utf-8")


def test_committed_openapi_document_matches_the_backend(fresh_spec: str) -> None:
    committed = (CLIENT / "openapi.json").read_text(encoding="utf-8")
    assert committed == fresh_spec, f"{FIX}\n{_diff(fresh_spec, committed, 'openapi.json')}"


def test_openapi_document_names_every_operation(fresh_spec: str) -> None:
    """Operation ids are what the client's types are keyed by: unique, readable ``<tag>_<name>``."""
    document = json.loads(fresh_spec)
    ids = [
        op["operationId"]
        for item in document["paths"].values()
        for op in item.values()
        if "operationId" in op
    ]
    assert len(ids) == len(set(ids))
    assert "auth_sign_in" in ids and "measurements_recordings_preview" in ids


def test_committed_types_match_the_document(fresh_spec: str, tmp_path: Path) -> None:
    if not OPENAPI_TS.exists():
        pytest.skip(
            "frontend/node_modules is not installed (`make test` installs it): cannot run openapi-typescript"
        )
    if shutil.which("node") is None:
        pytest.skip("node is not installed")
    spec = tmp_path / "openapi.json"
    spec.write_text(fresh_spec, encoding="utf-8")
    out = tmp_path / "schema.d.ts"
    subprocess.run(
        [str(OPENAPI_TS), str(spec), "-o", str(out)],
        cwd=FRONTEND,
        check=True,
        capture_output=True,
        timeout=120,
    )
    generated = out.read_text(encoding="utf-8")
    committed = (CLIENT / "schema.d.ts").read_text(encoding="utf-8")
    assert committed == generated, f"{FIX}\n{_diff(generated, committed, 'schema.d.ts')}"
