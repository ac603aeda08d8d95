"""The docker-compose deployment and the Dockerfile, checked without a Docker engine (none runs here)."""

from __future__ import annotations

import shutil
import subprocess
from pathlib import Path

import pytest
import yaml

from dmhub.core.config import Settings

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def compose() -> dict:  # type: ignore[type-arg]
    return yaml.safe_load((ROOT / "docker-compose.yml").read_text())


def test_services(compose: dict) -> None:  # type: ignore[type-arg]
    assert set(compose["services"]) == {"postgres", "redis", "migrate", "api", "worker"}
    assert compose["services"]["postgres"]["image"].startswith("postgres:")
    assert compose["services"]["redis"]["image"].startswith("redis:")
    assert compose["services"]["migrate"]["build"] == "."
    for name in ("migrate", "api", "worker"):
        assert compose["services"][name]["image"] == "dmhub:latest"  # one image for all three


def test_commands(compose: dict) -> None:  # type: ignore[type-arg]
    s = compose["services"]
    assert s["migrate"]["command"] == ["dmhub", "migrate"]
    assert s["api"]["command"][:2] == ["dmhub", "serve"]
    assert s["worker"]["command"][:2] == ["dmhub", "worker"]
    assert s["migrate"]["restart"] == "no"


def test_healthchecks_and_start_order(compose: dict) -> None:  # type: ignore[type-arg]
    s = compose["services"]
    assert "pg_isready" in " ".join(s["postgres"]["healthcheck"]["test"])
    assert "ping" in s["redis"]["healthcheck"]["test"]
    assert "/readyz" in " ".join(s["api"]["healthcheck"]["test"])
    assert s["migrate"]["depends_on"] == {"postgres": {"condition": "service_healthy"}}
    for name in ("api", "worker"):
        deps = s[name]["depends_on"]
        assert deps["migrate"] == {"condition": "service_completed_successfully"}
        assert deps["redis"] == {"condition": "service_healthy"}


def test_environment_wiring_matches_settings(compose: dict) -> None:  # type: ignore[type-arg]
    fields = set(Settings.model_fields)
    for name in ("migrate", "api", "worker"):
        env = compose["services"][name]["environment"]
        assert env["DMHUB_JOB_BACKEND"] == "celery"
        assert (
            env["DMHUB_DATABASE_URL"].startswith("postgresql://")
            and "@postgres:5432/" in env["DMHUB_DATABASE_URL"]
        )
        assert env["DMHUB_REDIS_URL"] == "redis://redis:6379/0"
        assert env["DMHUB_ENVIRONMENT"] == "production"
        assert ":?" in env["DMHUB_SECRET_KEY"]  # compose refuses to start without a secret
        for key in env:
            if key.startswith("DMHUB_"):
                assert key[len("DMHUB_") :].lower() in fields, f"{key} is not a setting"


def test_blob_volume_shared_by_api_and_worker(compose: dict) -> None:  # type: ignore[type-arg]
    for name in ("api", "worker"):
        assert "blobs:/var/lib/dmhub/blobs" in compose["services"][name]["volumes"]
    assert {"pgdata", "redisdata", "blobs"} <= set(compose["volumes"])
    assert "pgdata:/var/lib/postgresql/data" in compose["services"]["postgres"]["volumes"]


def test_dockerfile_builds_frontend_and_backend() -> None:
    text = (ROOT / "Dockerfile").read_text()
    assert "npm ci" in text and "npm run build" in text
    assert "pip install --no-cache-dir -r requirements.lock" in text
    assert "COPY migrations/" in text and "COPY --from=frontend" in text
    assert 'CMD ["dmhub", "serve"]' in text


@pytest.mark.skipif(shutil.which("docker") is None, reason="no docker client")
def test_docker_compose_config_if_available() -> None:
    probe = subprocess.run(["docker", "compose", "version"], capture_output=True, text=True)
    if probe.returncode != 0:
        pytest.skip("the docker client has no compose plugin here")
    out = subprocess.run(
        ["docker", "compose", "-f", str(ROOT / "docker-compose.yml"), "config", "--quiet"],
        capture_output=True,
        text=True,
        env={"DMHUB_SECRET_KEY": "x" * 40, "PATH": "/usr/bin:/bin"},
    )
    assert out.returncode == 0, out.stderr
