"""clients/python/dmhub_api is what openapi-python-client (pinned in clients/python/requirements-generator.txt)
generates from frontend/src/client/openapi.json, with no warning: a fresh generation into a temporary
folder equals the committed package file for file (``make python-client`` regenerates it)."""

from __future__ import annotations

import importlib.util
import os
import sys
from pathlib import Path
from types import ModuleType

import pytest

REPO_ROOT = Path(__file__).resolve().parents[2]


def _generate_module() -> ModuleType:
    spec = importlib.util.spec_from_file_location("dmhub_generate", REPO_ROOT / "clients/python/generate.py")
    assert spec and spec.loader
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module
    spec.loader.exec_module(module)
    return module


gen = _generate_module()


@pytest.fixture(scope="module")
def fresh(tmp_path_factory: pytest.TempPathFactory) -> Path:
    if not gen.generator().exists():
        if os.environ.get("CI"):
            pytest.fail(f"{gen.generator()} is missing: `make install` creates it")
        pytest.skip(f"{gen.generator()} is missing (make .venv-generator/.installed)")
    return Path(gen.generate(tmp_path_factory.mktemp("dmhub-api")))  # raises on any warning


def test_generation_says_nothing_but_generating(fresh: Path) -> None:
    assert (fresh / "client.py").is_file() and (fresh / "api" / "jobs" / "jobs_events.py").is_file()
    # the endpoints a warning would have left out, and the models a duplicate name would have dropped
    assert (fresh / "api" / "dynamics" / "dynamics_coupled_response_hdf5.py").is_file()
    assert (fresh / "models" / "diff_line_read.py").is_file() and (
        fresh / "models" / "lines_diff.py"
    ).is_file()


def test_committed_package_equals_a_fresh_generation(fresh: Path) -> None:
    changed = gen.differences(gen.PACKAGE, fresh)
    assert not changed, f"clients/python/dmhub_api is out of date (run `make python-client`): {changed}"


def test_a_warning_fails_the_generation(tmp_path: Path, fresh: Path) -> None:
    import json

    document = json.loads(gen.OPENAPI.read_text())
    body = document["paths"]["/api/v1/projects/{project_id}/dynamics/coupled-response/hdf5"]["post"][
        "requestBody"
    ]
    body["content"] = {"application/x-unknown": body["content"].popitem()[1]}
    broken = tmp_path / "openapi.json"
    broken.write_text(json.dumps(document))
    with pytest.raises(gen.GenerationError, match="will not be generated"):
        gen.generate(tmp_path, openapi=broken)
