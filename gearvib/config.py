"""Settings read from the environment (prefix ``GEARVIB_``); one place for every default."""

import os
from functools import lru_cache
from pathlib import Path
from typing import Literal

from pydantic import Field
from pydantic_settings import BaseSettings, SettingsConfigDict


def default_data_dir() -> Path:
    """``$XDG_DATA_HOME/gearvib``, else ``~/.local/share/gearvib``."""
    base = os.environ.get("XDG_DATA_HOME") or str(Path.home() / ".local" / "share")
    return Path(base) / "gearvib"


MAX_NICE = 19
"""The largest niceness Linux gives a process (the lowest CPU priority)."""


class Settings(BaseSettings):
    """Service settings.

    With no ``broker_url`` jobs run in a local process pool and the job store is SQLite in
    ``data_dir``; with a broker URL they run on Celery workers and ``database_url`` should point
    at a store every machine reaches (PostgreSQL).
    """

    model_config = SettingsConfigDict(env_prefix="GEARVIB_", extra="ignore")

    data_dir: Path = Field(default_factory=default_data_dir)
    database_url: str | None = None
    broker_url: str | None = None
    local_workers: int = Field(default_factory=lambda: os.cpu_count() or 1, ge=1)
    max_body_bytes: int = Field(default=5_000_000, ge=1024)
    task_soft_time_limit_s: int = Field(default=3600, ge=1)
    task_hard_time_limit_s: int = Field(default=3900, ge=1)
    progress_interval_s: float = Field(default=0.25, gt=0)
    max_chunk_attempts: int = Field(default=3, ge=1)
    broker_visibility_timeout_s: int | None = Field(default=None, ge=1)
    api_keys: str = Field(
        default="",
        description="Comma-separated API keys, `sha256:<hex>` (from `gearvib keys new`) or plain; "
        "non-empty turns key checks on (required to serve off the loopback interface).",
    )
    cors_origins: str = Field(
        default="", description="Comma-separated origins CORS allows (empty: no CORS headers)."
    )
    chunk_lease_s: float = Field(
        default=60.0,
        gt=0,
        description="Seconds a running chunk's lease lasts without renewal; a chunk whose lease "
        "ran out (its worker node died) is dispatched again.",
    )
    chunk_heartbeat_s: float | None = Field(
        default=None, gt=0, description="Seconds between lease renewals (default: lease / 4)."
    )
    worker_nice: int = Field(
        default=0,
        description="Niceness added to every computing process (embedded pool and Celery pool "
        "processes), 0..19: on a machine they share with the API, the node's heartbeat or the "
        "store, those get the CPU first; alone on a machine the chunks lose no speed.",
    )
    log_level: Literal["DEBUG", "INFO", "WARNING", "ERROR"] = "INFO"
    log_format: Literal["json", "text"] = Field(
        default="json", description="`json`: one JSON object per line; `text`: for a terminal."
    )

    @property
    def job_store_url(self) -> str:
        """The SQLAlchemy URL of the job store."""
        if self.database_url:
            return self.database_url
        return f"sqlite:///{self.data_dir / 'gearvib.sqlite3'}"

    @property
    def visibility_timeout_s(self) -> int:
        """Seconds before the broker redelivers an
        unacknowledged chunk (default: hard limit + 600)."""
        return self.broker_visibility_timeout_s or self.task_hard_time_limit_s + 600

    @property
    def heartbeat_s(self) -> float:
        """Seconds between two renewals of a node's leases (default: a quarter of the lease)."""
        return self.chunk_heartbeat_s or self.chunk_lease_s / 4

    @property
    def distributed(self) -> bool:
        """True when jobs go to Celery workers."""
        return bool(self.broker_url)


def check_settings(settings: Settings) -> None:
    """Refuse settings out of range or contradicting each other: ValueError, one line naming
    them."""
    if not 0 <= settings.worker_nice <= MAX_NICE:
        raise ValueError(
            f"GEARVIB_WORKER_NICE ({settings.worker_nice}) must be 0..{MAX_NICE}: "
            "a niceness added to the computing processes"
        )
    soft, hard = settings.task_soft_time_limit_s, settings.task_hard_time_limit_s
    visibility, lease = settings.visibility_timeout_s, settings.chunk_lease_s
    if settings.heartbeat_s >= lease:
        raise ValueError(
            f"GEARVIB_CHUNK_HEARTBEAT_S ({settings.heartbeat_s:g}) must be below "
            f"GEARVIB_CHUNK_LEASE_S ({lease:g}): leases would run out between renewals"
        )
    if soft >= hard:
        # Celery's prefork pool arms the hard limit only once the soft one has passed.
        raise ValueError(
            f"GEARVIB_TASK_SOFT_TIME_LIMIT_S ({soft}) must be below "
            f"GEARVIB_TASK_HARD_TIME_LIMIT_S ({hard})"
        )
    if visibility <= hard:
        raise ValueError(
            f"GEARVIB_BROKER_VISIBILITY_TIMEOUT_S ({visibility}) must exceed "
            f"GEARVIB_TASK_HARD_TIME_LIMIT_S ({hard}): a chunk still running would be handed "
            "to a second worker"
        )


@lru_cache(maxsize=1)
def get_settings() -> Settings:
    """The process-wide settings, read once from the environment."""
    return Settings()
