"""Backup of the job store: designs and finished jobs as one JSON document, and back.

The document (format version 1)::

    {"format": "gearvib-backup", "format_version": 1, "gearvib_version": "0.1.0",
     "schema_revision": "0002", "exported_at": "2026-12-13T13:00:00+00:00",
     "designs": [{"id", "name", "kind", "body", "created_at", "updated_at"}, ...],
     "jobs": [{"id", "analysis", "spec", "spec_hash", "status", "message", "error",
               "chunk_count", "created_at", "started_at", "finished_at", "result",
               "chunks": [{"idx", "descriptor", "status", "progress", "message", "attempts"}]}]}

Only finished jobs (succeeded, failed, cancelled) are exported; a result is the stored JSON
document, written back with the same serialisation, so it is byte-identical after a round trip.
Timestamps are UTC. Import is idempotent (ids already in the store are skipped, never
overwritten) and all-or-nothing (one transaction, after the whole document has been validated).
"""

import json
from collections import Counter
from dataclasses import dataclass
from datetime import UTC, datetime
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, field_validator, model_validator
from sqlalchemy import Connection, select

from gearvib import __version__
from gearvib.jobs.migrations import current_revision
from gearvib.jobs.status import TERMINAL
from gearvib.jobs.store import JobStore, chunks, designs, jobs, result_text

FORMAT: Literal["gearvib-backup"] = "gearvib-backup"
FORMAT_VERSION: Literal[1] = 1


class BackupFormatError(ValueError):
    """A document that is not a backup this gearvib reads; the message is one line."""


class _Entry(BaseModel):
    model_config = ConfigDict(extra="forbid")

    @field_validator("*", mode="after")
    @classmethod
    def _utc(cls, value: Any) -> Any:
        return _as_utc(value) if isinstance(value, datetime) else value


class BackupDesign(_Entry):
    """A stored design."""

    id: str = Field(min_length=1, max_length=32)
    name: str = Field(max_length=200)
    kind: str = Field(min_length=1, max_length=40)
    body: dict[str, Any]
    created_at: datetime
    updated_at: datetime


class BackupChunk(_Entry):
    """One chunk of a finished job, without its (dropped) partial result."""

    idx: int = Field(ge=0)
    descriptor: dict[str, Any]
    status: str = Field(max_length=16)
    progress: float = Field(ge=0, le=1)
    message: str
    attempts: int = Field(ge=0)


class BackupJob(_Entry):
    """A finished job with its result."""

    id: str = Field(min_length=1, max_length=32)
    analysis: str = Field(min_length=1, max_length=60)
    spec: dict[str, Any]
    spec_hash: str = Field(min_length=1, max_length=64)
    status: Literal["succeeded", "failed", "cancelled"]
    message: str
    error: str | None
    chunk_count: int = Field(ge=1)
    cancel_requested: bool
    created_at: datetime
    started_at: datetime | None
    finished_at: datetime | None
    result: dict[str, Any] | None
    chunks: list[BackupChunk]

    @model_validator(mode="after")
    def _consistent(self) -> "BackupJob":
        if (self.result is not None) != (self.status == "succeeded"):
            raise ValueError("result must be present exactly when status is succeeded")
        if sorted(chunk.idx for chunk in self.chunks) != list(range(self.chunk_count)):
            raise ValueError(f"chunks must be numbered 0..{self.chunk_count - 1} (chunk_count)")
        return self


class Backup(_Entry):
    """The whole document."""

    format: Literal["gearvib-backup"]
    format_version: Literal[1]
    gearvib_version: str
    schema_revision: str | None
    exported_at: datetime
    designs: list[BackupDesign]
    jobs: list[BackupJob]

    @model_validator(mode="after")
    def _unique_ids(self) -> "Backup":
        for kind, ids in (
            ("design", [d.id for d in self.designs]),
            ("job", [j.id for j in self.jobs]),
        ):
            repeated = [item for item, count in Counter(ids).items() if count > 1]
            if repeated:
                raise ValueError(f"{kind} id {repeated[0]} appears more than once")
        return self


@dataclass
class ImportCounts:
    """What an import added and what it found already there."""

    designs_added: int
    designs_skipped: int
    jobs_added: int
    jobs_skipped: int

    def summary(self) -> str:
        """One line for the console."""
        return (
            f"added {self.designs_added} designs and {self.jobs_added} jobs; skipped "
            f"{self.designs_skipped} designs and {self.jobs_skipped} jobs already in the store"
        )


def _as_utc(moment: datetime) -> datetime:
    # A timestamp without an offset is UTC: the store writes UTC.
    return moment.astimezone(UTC) if moment.tzinfo else moment.replace(tzinfo=UTC)


def export_backup(
    store: JobStore,
    with_designs: bool = True,
    with_jobs: bool = True,
    analyses: list[str] | None = None,
) -> dict[str, Any]:
    """The backup document of ``store``; ``analyses`` limits the jobs to those analyses."""
    with store.engine.connect() as connection:
        design_rows = (
            connection.execute(select(designs).order_by(designs.c.created_at)).all()
            if with_designs
            else []
        )
        job_rows = (
            connection.execute(_finished_jobs(analyses).order_by(jobs.c.created_at)).all()
            if with_jobs
            else []
        )
        job_chunks = _chunks_of(connection, analyses) if with_jobs else {}
        revision = current_revision(connection)
    backup = Backup(
        format=FORMAT,
        format_version=FORMAT_VERSION,
        gearvib_version=__version__,
        schema_revision=revision,
        exported_at=datetime.now(UTC),
        designs=[BackupDesign.model_validate(dict(row._mapping)) for row in design_rows],
        jobs=[
            BackupJob.model_validate(
                {
                    **row._mapping,
                    "result": None if row.result is None else json.loads(row.result),
                    "chunks": job_chunks.get(row.id, []),
                }
            )
            for row in job_rows
        ],
    )
    return backup.model_dump(mode="json")


def _finished_jobs(analyses: list[str] | None) -> Any:
    query = select(jobs).where(jobs.c.status.in_(sorted(TERMINAL)))
    return query.where(jobs.c.analysis.in_(analyses)) if analyses else query


def _chunks_of(
    connection: Connection, analyses: list[str] | None
) -> dict[str, list[dict[str, Any]]]:
    """The chunks (without results) of the finished jobs, by job id."""
    finished = _finished_jobs(analyses).with_only_columns(jobs.c.id).scalar_subquery()
    columns = [
        chunks.c.job_id,
        chunks.c.idx,
        chunks.c.descriptor,
        chunks.c.status,
        chunks.c.progress,
        chunks.c.message,
        chunks.c.attempts,
    ]
    query = (
        select(*columns)
        .where(chunks.c.job_id.in_(finished))
        .order_by(chunks.c.job_id, chunks.c.idx)
    )
    grouped: dict[str, list[dict[str, Any]]] = {}
    for row in connection.execute(query):
        grouped.setdefault(row.job_id, []).append(
            {k: v for k, v in row._mapping.items() if k != "job_id"}
        )
    return grouped


def parse_backup(document: Any) -> Backup:
    """Validate a backup document; raises :class:`BackupFormatError` naming the first problem."""
    if not isinstance(document, dict) or document.get("format") != FORMAT:
        raise BackupFormatError(f'not a gearvib backup: expected "format": "{FORMAT}"')
    version = document.get("format_version")
    if version != FORMAT_VERSION:
        raise BackupFormatError(
            f"format_version {version!r} is not readable by gearvib "
            f"{__version__} (reads {FORMAT_VERSION})"
        )
    try:
        return Backup.model_validate(document)
    except ValidationError as error:
        problems = error.errors(include_url=False, include_input=False)
        first = problems[0]
        where = ".".join(str(part) for part in first["loc"]) or "document"
        more = f" (and {len(problems) - 1} more problems)" if len(problems) > 1 else ""
        raise BackupFormatError(f"{where}: {first['msg']}{more}") from error


def import_backup(store: JobStore, document: Any) -> ImportCounts:
    """Add the designs and jobs of a backup that the store does not have, in one transaction."""
    backup = parse_backup(document)
    with store.engine.begin() as connection:
        known_designs = set(connection.execute(select(designs.c.id)).scalars())
        known_jobs = set(connection.execute(select(jobs.c.id)).scalars())
        new_designs = [d for d in backup.designs if d.id not in known_designs]
        new_jobs = [j for j in backup.jobs if j.id not in known_jobs]
        if new_designs:
            connection.execute(designs.insert(), [d.model_dump() for d in new_designs])
        if new_jobs:
            connection.execute(
                jobs.insert(),
                [
                    {
                        **job.model_dump(exclude={"chunks", "result"}),
                        "result": None if job.result is None else result_text(job.result),
                    }
                    for job in new_jobs
                ],
            )
            connection.execute(
                chunks.insert(),
                [
                    {**chunk.model_dump(), "job_id": job.id, "result": None}
                    for job in new_jobs
                    for chunk in job.chunks
                ],
            )
    return ImportCounts(
        len(new_designs),
        len(backup.designs) - len(new_designs),
        len(new_jobs),
        len(backup.jobs) - len(new_jobs),
    )
