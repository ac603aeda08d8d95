"""The docker-compose deployment and the Dockerfile, checked without a Docker engine (none runs here)."""

from __future__ import annotations

import re
import shutil
import subprocess
import tomllib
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
    # the worker checks its own heartbeat, with a command the image has
    assert s["worker"]["healthcheck"]["test"] == ["CMD", "dmhub", "worker-health"]
    from dmhub.cli import _load_extensions, build_parser

    _load_extensions()
    assert build_parser().parse_args(["worker-health"]).handler.__name__ == "cmd_worker_health"
    for name in ("api", "worker", "postgres", "redis"):
        hc = s[name]["healthcheck"]
        assert hc["interval"] and hc["timeout"] and hc["retries"] >= 3, name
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


def test_no_secret_is_written_in_the_compose_file(compose: dict) -> None:  # type: ignore[type-arg]
    text = (ROOT / "docker-compose.yml").read_text()
    assert re.findall(r"\$\{(DMHUB_SECRET_KEY|POSTGRES_PASSWORD):-", text) == []  # no default secret
    for name, service in compose["services"].items():
        for key, value in (service.get("environment") or {}).items():
            if re.search(r"SECRET|PASSWORD|TOKEN", key):
                assert re.fullmatch(r"\$\{[A-Z_]+:\?[^}]+\}", value), f"{name}.{key} is written in the file"
            if key == "DMHUB_DATABASE_URL":
                assert ":${POSTGRES_PASSWORD:?" in value


# --- the image (parsed: no Docker engine can pull the base images here) --------------------------------


def dockerfile_stages() -> dict[str, list[tuple[str, str]]]:
    """{stage name: [(INSTRUCTION, arguments)]} with continuation lines joined and comments dropped."""
    text = (ROOT / "Dockerfile").read_text()
    joined = re.sub(r"\\\n\s*", " ", text)
    stages: dict[str, list[tuple[str, str]]] = {}
    current: list[tuple[str, str]] = []
    for line in joined.splitlines():
        line = line.strip()
        if not line or line.startswith("#"):
            continue
        instruction, _, args = line.partition(" ")
        if instruction.upper() == "FROM":
            match = re.fullmatch(r"(\S+) AS (\S+)", args.strip(), flags=re.IGNORECASE)
            assert match, f"every stage is named: FROM {args}"
            current = stages.setdefault(match.group(2), [("FROM", match.group(1))])
            continue
        current.append((instruction.upper(), args.strip()))
    return stages


def test_dockerfile_stages() -> None:
    stages = dockerfile_stages()
    assert list(stages) == ["frontend", "wheel", "runtime"]  # the last one is the image
    frontend = stages["frontend"]
    npm_ci = frontend.index(("RUN", "npm ci --no-audit --no-fund"))
    copies = [i for i, (ins, args) in enumerate(frontend) if ins == "COPY"]
    # the lock files before npm ci; the sources after it, never a whole folder over node_modules
    assert frontend[copies[0]] == ("COPY", "frontend/package.json frontend/package-lock.json ./")
    assert all(i > npm_ci for i in copies[1:]) and ("COPY", "frontend/ ./") not in frontend
    assert frontend[-1] == ("RUN", "npm run build")
    wheel = stages["wheel"]
    assert ("COPY", "--from=frontend /src/frontend/dist backend/dmhub/frontend_dist") in wheel
    assert any(ins == "RUN" and "pip wheel" in a and "--no-deps" in a for ins, a in wheel)


def test_runtime_stage_installs_only_hashed_runtime_dependencies_and_runs_unprivileged() -> None:
    runtime = dockerfile_stages()["runtime"]
    runs = [a for ins, a in runtime if ins == "RUN"]
    pip_installs = [a for a in runs if "pip install" in a]
    assert len(pip_installs) == 2
    assert "--require-hashes" in pip_installs[0] and "-r /tmp/requirements.txt" in pip_installs[0]
    assert "--no-deps --no-index" in pip_installs[1] and "dmhub-*.whl" in pip_installs[1]
    copied = " ".join(a for ins, a in runtime if ins == "COPY")
    assert "requirements-dev" not in copied and "backend/" not in copied  # the wheel, not the sources
    assert not any(re.search(r"\b(gcc|build-essential|npm|pip-tools|pytest|playwright)\b", a) for a in runs)
    user = [a for ins, a in runtime if ins == "USER"]
    assert user == ["dmhub"]
    assert next(i for i, (ins, _) in enumerate(runtime) if ins == "USER") > max(
        i for i, (ins, a) in enumerate(runtime) if ins == "RUN"
    )  # nothing runs as root after the switch
    health = [a for ins, a in runtime if ins == "HEALTHCHECK"]
    assert len(health) == 1 and "/healthz" in health[0]
    assert runtime[-1] == ("CMD", '["dmhub", "serve"]')


def test_dockerignore_keeps_the_context_small() -> None:
    entries = {
        line.strip()
        for line in (ROOT / ".dockerignore").read_text().splitlines()
        if line.strip() and not line.startswith("#")
    }
    for needed in (".git", ".venv", "var", "frontend/node_modules", "frontend/dist", "**/__pycache__"):
        assert needed in entries, needed
    assert {".pytest_cache", ".mypy_cache", ".ruff_cache", "tests/e2e/artifacts", ".env"} <= entries


# --- the lock files --------------------------------------------------------------------------------------


def pins(path: Path) -> dict[str, list[str]]:
    """{package: [sha256 hashes]} of a pip-compile file (names normalised)."""
    out: dict[str, list[str]] = {}
    current = None
    for line in path.read_text().splitlines():
        match = re.match(r"^([A-Za-z0-9][A-Za-z0-9._-]*)==(\S+)", line)
        if match:
            current = re.sub(r"[-_.]+", "-", match.group(1)).lower()
            out[current] = []
        elif current and (h := re.search(r"--hash=sha256:([0-9a-f]{64})", line)):
            out[current].append(h.group(1))
        elif not line.startswith(" "):
            current = None
    return out


DEV_TOOLS = {"pytest", "pytest-xdist", "hypothesis", "ruff", "mypy", "playwright", "pip-tools", "pypdf"}


def test_requirements_txt_is_runtime_only_and_hashed() -> None:
    runtime = pins(ROOT / "requirements.txt")
    assert runtime and all(hashes for hashes in runtime.values()), "every pin needs --hash=sha256:"
    assert not DEV_TOOLS & set(runtime)
    declared = tomllib.loads((ROOT / "backend" / "pyproject.toml").read_text())["project"]["dependencies"]
    for requirement in declared:
        name = re.sub(r"[-_.]+", "-", re.split(r"[\[<>=!~ ]", requirement, maxsplit=1)[0]).lower()
        assert name in runtime, (
            f"{name} is a dependency of dmhub but not pinned in requirements.txt (make lock)"
        )
    assert not (ROOT / "requirements.lock").exists()  # one source of pins


def test_requirements_dev_adds_hashed_tools_on_top_of_the_runtime_pins() -> None:
    text = (ROOT / "requirements-dev.txt").read_text()
    assert "\n-r requirements.txt\n" in "\n" + text
    dev, runtime = pins(ROOT / "requirements-dev.txt"), pins(ROOT / "requirements.txt")
    assert set(dev) >= DEV_TOOLS and not set(dev) & set(runtime)  # each pin in one file
    assert all(hashes for hashes in dev.values())


def test_nothing_reads_the_old_lock_file() -> None:
    for name in ("Makefile", "Dockerfile", ".ci/run", "README.md"):
        assert "requirements.lock" not in (ROOT / name).read_text(), name


@pytest.mark.skipif(shutil.which("docker") is None, reason="no docker client")
def test_docker_compose_config_if_available() -> None:
    probe = subprocess.run(["docker", "compose", "version"], capture_output=True, text=True)
    if probe.returncode != 0:
        pytest.skip("the docker client has no compose plugin here")
    out = subprocess.run(
        ["docker", "compose", "-f", str(ROOT / "docker-compose.yml"), "config", "--quiet"],
        capture_output=True,
        text=True,
        env={"DMHUB_SECRET_KEY": "x" * 40, "POSTGRES_PASSWORD": "y" * 20, "PATH": "/usr/bin:/bin"},
    )
    assert out.returncode == 0, out.stderr
