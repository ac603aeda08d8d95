"""Settings from the environment (prefix ``DMHUB_``), validated at start-up so a bad deployment fails fast."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path
from typing import Annotated, Literal

from pydantic import Field, field_validator, model_validator
from pydantic_settings import BaseSettings, NoDecode, SettingsConfigDict

PLACEHOLDER_SECRETS = frozenset({"", "changeme", "change-me", "secret", "dev-insecure-secret-key"})
DEV_SECRET = "dev-insecure-secret-key"


class Settings(BaseSettings):
    """Every setting of the service; see the configuration table in the README."""

    model_config = SettingsConfigDict(env_prefix="DMHUB_", env_file=".env", extra="ignore")

    environment: Literal["development", "test", "production"] = "development"
    var_dir: Path = Field(default=Path("var"), description="Folder for the SQLite file and blobs by default")
    database_url: str = Field(
        default="", description="SQLAlchemy URL; default: SQLite file var/dmhub.sqlite3"
    )
    blob_dir: Path | None = Field(default=None, description="Blob folder; default: var/blobs")
    job_backend: Literal["embedded", "celery"] = "embedded"
    redis_url: str = "redis://127.0.0.1:6379/0"
    embedded_workers: int = Field(default=2, ge=1, le=64)
    secret_key: str = DEV_SECRET
    max_upload_bytes: int = Field(default=2 * 1024**3, gt=0, description="Largest accepted upload")
    allowed_origins: Annotated[list[str], NoDecode] = Field(default_factory=list)
    host: str = "127.0.0.1"
    port: int = Field(default=8000, ge=1, le=65535)
    log_level: Literal["DEBUG", "INFO", "WARNING", "ERROR"] = "INFO"
    log_format: Literal["json", "text"] = "json"
    frontend_dist: Path = Field(
        default=Path(__file__).resolve().parents[3] / "frontend" / "dist",
        description="Built frontend served at /",
    )

    @field_validator("allowed_origins", mode="before")
    @classmethod
    def _split_origins(cls, v: object) -> object:
        if isinstance(v, str) and not v.strip().startswith("["):
            return [o.strip() for o in v.split(",") if o.strip()]
        return v

    @model_validator(mode="after")
    def _defaults_and_secret(self) -> Settings:
        if not self.database_url:
            self.database_url = f"sqlite:///{(self.var_dir / 'dmhub.sqlite3').as_posix()}"
        if self.blob_dir is None:
            self.blob_dir = self.var_dir / "blobs"
        if self.environment == "production" and (
            self.secret_key.strip().lower() in PLACEHOLDER_SECRETS or len(self.secret_key) < 32
        ):
            raise ValueError(
                "DMHUB_SECRET_KEY must be set to a random string of at least 32 characters in production "
                "(for example: python -c 'import secrets; print(secrets.token_urlsafe(48))')"
            )
        return self

    @property
    def blob_path(self) -> Path:
        assert self.blob_dir is not None
        return self.blob_dir

    @property
    def is_sqlite(self) -> bool:
        return self.database_url.startswith("sqlite")


@lru_cache
def get_settings() -> Settings:
    return Settings()
