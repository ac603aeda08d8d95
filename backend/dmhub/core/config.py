"""Settings from the environment (prefix ``DMHUB_``), validated at start-up so a bad deployment fails fast."""

from __future__ import annotations

from functools import lru_cache
from pathlib import Path
from typing import Annotated, Literal

from pydantic import Field, field_validator, model_validator
from pydantic_settings import BaseSettings, NoDecode, SettingsConfigDict

PLACEHOLDER_SECRETS = frozenset({"", "changeme", "change-me", "secret", "dev-insecure-secret-key"})
DEV_SECRET = "dev-insecure-secret-key"


PACKAGED_FRONTEND_DIST = Path(__file__).resolve().parents[1] / "frontend_dist"
SOURCE_FRONTEND_DIST = Path(__file__).resolve().parents[3] / "frontend" / "dist"


def default_frontend_dist() -> Path:
    """The web interface built into the wheel (``dmhub/frontend_dist``, filled by ``make wheel``), else the
    source tree's ``frontend/dist`` (``make run`` from a checkout)."""
    if (PACKAGED_FRONTEND_DIST / "index.html").is_file():
        return PACKAGED_FRONTEND_DIST
    return SOURCE_FRONTEND_DIST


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
    upload_expiry_hours: float = Field(
        default=168.0,
        gt=0,
        description="An upload not ingested (still receiving or waiting for a mapping) and untouched this long "
        "is deleted with its staged bytes",
    )
    upload_stale_seconds: float = Field(
        default=120.0,
        ge=0,
        description="A single-request upload whose bytes stopped arriving this long ago (its server was killed), and "
        "a staged file without an upload row this old, are removed by the staging sweep (at start-up and every few "
        "minutes); live uploads checkpoint at least every 30 s",
    )
    attachment_max_bytes: int = Field(
        default=25 * 1024**2, gt=0, description="Largest file attached to a model description document"
    )
    allowed_origins: Annotated[list[str], NoDecode] = Field(default_factory=list)
    host: str = "127.0.0.1"
    port: int = Field(default=8000, ge=1, le=65535)
    log_level: Literal["DEBUG", "INFO", "WARNING", "ERROR"] = "INFO"
    log_format: Literal["json", "text"] = "json"
    frontend_dist: Path = Field(
        default_factory=lambda: default_frontend_dist(),
        description="Built frontend served at /; default: the copy packaged in a wheel, else the source tree's",
    )
    # Caches of derived, immutable bytes (docs/performance.md). Each is an LRU counted in bytes; one entry
    # takes at most a quarter of its budget.
    figure_cache_bytes: int = Field(
        default=128 * 1024**2,
        ge=0,
        description="Figure JSON (and its gzip form) kept per (result hash, parameters, language); 0 = off",
    )
    asset_cache_bytes: int = Field(
        default=16 * 1024**2,
        ge=0,
        description="gzip forms of the web interface's hashed files under /assets, compressed once",
    )
    # Accounts and sign-in (dmhub.auth).
    session_idle_minutes: int = Field(default=60, ge=1, description="A session ends after this idle time")
    session_absolute_hours: int = Field(default=12, ge=1, description="... and this long after sign-in")
    signin_max_failures: int = Field(default=5, ge=1, description="Failed sign-ins per account per window")
    signin_max_failures_per_address: int = Field(
        default=50, ge=1, description="Failed sign-ins per client address per window"
    )
    signin_window_minutes: int = Field(default=15, ge=1, description="Sliding window of the sign-in throttle")
    # argon2id cost (pwdlib's recommended defaults); tests lower it, nothing else should.
    argon2_time_cost: int = Field(default=3, ge=1)
    argon2_memory_kib: int = Field(default=65536, ge=8)
    argon2_parallelism: int = Field(default=4, ge=1)

    # Analysis jobs (dmhub.jobs). A worker holds a lease on its running job and renews it by a heartbeat;
    # a job whose lease expired (its worker died) is re-queued, up to its kind's max_attempts.
    job_lease_seconds: float = Field(
        default=60.0, gt=0, description="A running job not heartbeated for this long is taken as lost"
    )
    job_heartbeat_seconds: float = Field(
        default=10.0, gt=0, description="How often a worker renews the lease of its job (< the lease)"
    )
    job_max_attempts: int | None = Field(
        default=None, ge=1, description="When set, overrides every job kind's max_attempts"
    )
    job_max_memory_bytes: int = Field(
        default=4 * 1024**3,
        ge=16 * 1024**2,
        description="Largest working memory a job may need, estimated from its inputs before it is queued",
    )
    job_poll_seconds: float = Field(
        default=2.0, gt=0, description="Idle embedded workers look for queued jobs this often"
    )
    job_reaper_seconds: float = Field(
        default=10.0, gt=0, description="How often expired leases are looked for"
    )
    job_requeue_seconds: float = Field(
        default=600.0, gt=0, description="Celery: a job still queued this long is sent to the broker again"
    )
    job_progress_interval_seconds: float = Field(
        default=0.5, ge=0, description="Least time between two progress writes of one job"
    )
    job_events_poll_seconds: float = Field(
        default=0.5,
        gt=0,
        description="How often a progress event stream looks at its job when no change is pushed to it "
        "(Celery on a database without LISTEN/NOTIFY)",
    )
    job_events_fallback_seconds: float = Field(
        default=5.0,
        gt=0,
        description="A pushed event stream (embedded runner; Celery on PostgreSQL) still reads its job this "
        "often, in case a change was made where this process cannot hear it",
    )
    job_shutdown_grace_seconds: float = Field(
        default=10.0, ge=0, description="How long `dmhub serve` waits for running jobs to stop at shutdown"
    )
    worker_heartbeat_seconds: float = Field(
        default=5.0,
        gt=0,
        le=300,
        description="Celery: each worker announces itself this often; /readyz counts those heard within 3 beats",
    )
    celery_queue: str = Field(default="dmhub", min_length=1, description="Celery queue of the job tasks")
    extra_job_modules: Annotated[list[str], NoDecode] = Field(
        default_factory=list, description="Modules that register job kinds, besides dmhub's own"
    )

    @field_validator("allowed_origins", "extra_job_modules", mode="before")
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
        if self.job_heartbeat_seconds >= self.job_lease_seconds:
            raise ValueError(
                f"job_heartbeat_seconds={self.job_heartbeat_seconds} must be shorter than "
                f"job_lease_seconds={self.job_lease_seconds} (a live worker would lose its jobs)"
            )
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
