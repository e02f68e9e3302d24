"""Job status as stored and as served: ``queued | running | succeeded | failed | cancelled``."""

from collections.abc import Mapping
from dataclasses import dataclass
from datetime import datetime
from typing import Any, Literal

from pydantic import BaseModel, Field

JobState = Literal["queued", "running", "succeeded", "failed", "cancelled"]
TERMINAL = frozenset({"succeeded", "failed", "cancelled"})


class JobStatus(BaseModel):
    """What ``GET /api/v1/jobs/{id}`` returns."""

    id: str
    analysis: str
    status: JobState
    progress: float = Field(ge=0, le=1, description="Fraction done, 0..1, aggregated over chunks.")
    message: str
    error: str | None = None
    chunk_count: int
    spec_hash: str
    created_at: datetime
    started_at: datetime | None = None
    finished_at: datetime | None = None


@dataclass
class JobRecord:
    """A job row with its aggregated progress."""

    id: str
    analysis: str
    spec: dict[str, Any]
    spec_hash: str
    status: str
    message: str
    error: str | None
    chunk_count: int
    progress: float
    created_at: datetime
    started_at: datetime | None
    finished_at: datetime | None

    @classmethod
    def from_row(cls, row: Mapping[str, Any], progress: float) -> "JobRecord":
        """Build from a ``jobs`` row and the sum of its chunks' progress shares."""
        fields = {name: row[name] for name in cls.__dataclass_fields__ if name != "progress"}
        return cls(**fields, progress=progress)

    @property
    def public_status(self) -> JobState:
        """``assembling`` is served as ``running``."""
        return "running" if self.status == "assembling" else self.status  # type: ignore[return-value]

    def to_status(self) -> JobStatus:
        """The served form."""
        progress = 1.0 if self.status == "succeeded" else min(self.progress, 0.99)
        return JobStatus(
            id=self.id,
            analysis=self.analysis,
            status=self.public_status,
            progress=progress,
            message=self.message,
            error=self.error,
            chunk_count=self.chunk_count,
            spec_hash=self.spec_hash,
            created_at=self.created_at,
            started_at=self.started_at,
            finished_at=self.finished_at,
        )
