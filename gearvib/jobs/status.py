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


def public_state(status: str) -> JobState:
    """The served state of a stored one: ``assembling`` is served as ``running``."""
    return "running" if status == "assembling" else status  # type: ignore[return-value]


def served_status(row: Mapping[str, Any]) -> JobStatus:
    """The served form of a ``jobs`` row with ``progress``, the sum of its chunks' progress
    shares: 1 once succeeded, at most 0.99 before."""
    status = row["status"]
    return JobStatus(
        id=row["id"],
        analysis=row["analysis"],
        status=public_state(status),
        progress=1.0 if status == "succeeded" else min(row["progress"], 0.99),
        message=row["message"],
        error=row["error"],
        chunk_count=row["chunk_count"],
        spec_hash=row["spec_hash"],
        created_at=row["created_at"],
        started_at=row["started_at"],
        finished_at=row["finished_at"],
    )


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
    def from_row(cls, row: Mapping[str, Any]) -> "JobRecord":
        """Build from a ``jobs`` row with ``progress``, the sum of its chunks' progress shares."""
        fields = {name: row[name] for name in cls.__dataclass_fields__}
        return cls(**{**fields, "progress": float(fields["progress"])})

    @property
    def public_status(self) -> JobState:
        """``assembling`` is served as ``running``."""
        return public_state(self.status)

    def to_status(self) -> JobStatus:
        """The served form."""
        return served_status(vars(self))
