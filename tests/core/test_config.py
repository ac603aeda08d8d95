from pathlib import Path

import pytest
from pydantic import ValidationError

from dmhub.core.config import Settings


def test_embedded_defaults(tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.chdir(tmp_path)
    for key in ("DMHUB_DATABASE_URL", "DMHUB_BLOB_DIR", "DMHUB_JOB_BACKEND", "DMHUB_ENVIRONMENT"):
        monkeypatch.delenv(key, raising=False)
    s = Settings()
    assert s.database_url == "sqlite:///var/dmhub.sqlite3"
    assert s.blob_path == Path("var/blobs")
    assert s.job_backend == "embedded"
    assert s.environment == "development"


def test_environment_prefix(monkeypatch: pytest.MonkeyPatch) -> None:
    monkeypatch.setenv("DMHUB_DATABASE_URL", "postgresql://postgres@127.0.0.1:5432/x")
    monkeypatch.setenv("DMHUB_JOB_BACKEND", "celery")
    monkeypatch.setenv("DMHUB_MAX_UPLOAD_BYTES", "1048576")
    monkeypatch.setenv("DMHUB_ALLOWED_ORIGINS", "http://a.example, http://b.example")
    s = Settings()
    assert s.database_url.startswith("postgresql://")
    assert s.job_backend == "celery"
    assert s.max_upload_bytes == 1048576
    assert s.allowed_origins == ["http://a.example", "http://b.example"]


@pytest.mark.parametrize("secret", ["dev-insecure-secret-key", "changeme", "short-but-not-placeholder"])
def test_production_refuses_placeholder_secret(secret: str) -> None:
    with pytest.raises(ValidationError, match="DMHUB_SECRET_KEY"):
        Settings(environment="production", secret_key=secret)


def test_production_accepts_a_real_secret() -> None:
    s = Settings(environment="production", secret_key="k" * 48)
    assert s.environment == "production"


def test_bad_values_fail_fast() -> None:
    with pytest.raises(ValidationError, match="job_backend"):
        Settings(job_backend="kafka")  # type: ignore[arg-type]
    with pytest.raises(ValidationError, match="max_upload_bytes"):
        Settings(max_upload_bytes=0)
