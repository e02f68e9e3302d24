"""The job store: designs, jobs and their chunks in SQLite (embedded) or PostgreSQL (distributed).

Job state lives here, not in a broker's expiring result backend. Every writer may be a different
process or machine; the cross-process decisions — who runs a chunk (:meth:`JobStore.start_chunk`,
under a lease: :mod:`gearvib.jobs.leases`), who dispatches a chunk whose lease expired
(:meth:`JobStore.requeue_expired`) and who assembles a finished job
(:meth:`JobStore.claim_assembly`) — are each taken by one conditional UPDATE.
"""

import json
import math
import uuid
from collections.abc import Sequence
from dataclasses import dataclass
from datetime import UTC, datetime, timedelta
from pathlib import Path
from typing import Any

from sqlalchemy import (
    JSON,
    Boolean,
    Column,
    ColumnElement,
    DateTime,
    Float,
    Index,
    Integer,
    MetaData,
    String,
    Table,
    Text,
    TypeDecorator,
    and_,
    case,
    create_engine,
    event,
    func,
    or_,
    select,
    update,
)
from sqlalchemy.engine import Engine
from sqlalchemy.pool import NullPool

from gearvib.jobs.migrations import migrate
from gearvib.jobs.status import TERMINAL, JobRecord, JobStatus, served_status

# The head schema; gearvib.jobs.migrations builds it revision by revision (a test compares them).


class UTCDateTime(TypeDecorator[datetime]):
    """A timezone-aware timestamp; SQLite hands them back naive, so they are read as UTC."""

    impl = DateTime(timezone=True)
    cache_ok = True

    def process_result_value(self, value: datetime | None, dialect: Any) -> datetime | None:
        if value is not None and value.tzinfo is None:
            return value.replace(tzinfo=UTC)
        return value


metadata = MetaData()

designs = Table(
    "designs",
    metadata,
    Column("id", String(32), primary_key=True),
    Column("name", String(200), nullable=False),
    Column("kind", String(40), nullable=False),
    Column("body", JSON, nullable=False),
    Column("created_at", UTCDateTime(), nullable=False),
    Column("updated_at", UTCDateTime(), nullable=False),
)

jobs = Table(
    "jobs",
    metadata,
    Column("id", String(32), primary_key=True),
    Column("spec_hash", String(64), nullable=False, index=True),
    Column("analysis", String(60), nullable=False),
    Column("spec", JSON, nullable=False),
    Column("status", String(16), nullable=False),
    Column("message", Text, nullable=False, default=""),
    Column("error", Text),
    Column("chunk_count", Integer, nullable=False),
    Column("cancel_requested", Boolean, nullable=False, default=False),
    Column("result", Text),
    Column("created_at", UTCDateTime(), nullable=False),
    Column("started_at", UTCDateTime()),
    Column("finished_at", UTCDateTime()),
)

chunks = Table(
    "chunks",
    metadata,
    Column("job_id", String(32), primary_key=True),
    Column("idx", Integer, primary_key=True),
    Column("descriptor", JSON, nullable=False),
    Column("status", String(16), nullable=False),
    Column("progress", Float, nullable=False, default=0.0),
    Column("message", Text, nullable=False, default=""),
    Column("result", Text),
    Column("attempts", Integer, nullable=False, default=0, server_default="0"),
    Column("lease_owner", String(200)),
    Column("lease_expires_at", UTCDateTime()),
    Column("queued_at", UTCDateTime()),
    Column("started_at", UTCDateTime()),
    Column("duration_s", Float),
    Column("lost", Integer, nullable=False, default=0, server_default="0"),
    Index("ix_chunks_status", "status"),
)

workers = Table(
    "workers",
    metadata,
    Column("id", String(200), primary_key=True),
    Column("kind", String(20), nullable=False),
    Column("processes", Integer, nullable=False),
    Column("started_at", UTCDateTime(), nullable=False),
    Column("heartbeat_at", UTCDateTime(), nullable=False),
)

_PROGRESS = (
    select(func.coalesce(func.sum(chunks.c.progress), 0.0))
    .where(chunks.c.job_id == jobs.c.id)
    .scalar_subquery()
    .label("progress")
)
"""A job's progress: the sum of its chunks' progress shares, read in the job's own statement."""
_RECORD_COLUMNS = [column for column in jobs.c if column.name != "result"] + [_PROGRESS]
"""A job's columns but its result document, which a status read has no use for."""
_STATUS_COLUMNS = [column for column in _RECORD_COLUMNS if column.name != "spec"]
"""What a status poll serves: no spec either."""

_held = chunks.c.status.in_(["queued", "running"])
"""Chunks a lease can hold: running, or queued with their message reserved by a node."""

REDISPATCH_LEASES = 5
"""Leases a chunk dispatched again after its lease expired has to start before the next try."""

ChunkRef = tuple[str, int]
"""A chunk by job id and chunk index."""

RESERVED = "/reserved"
"""Suffix of a node's lease owner for the chunks whose messages it has reserved."""


def finite_json(value: Any) -> Any:
    """``value`` with NaN and ±infinity replaced by null, so that any JSON parser reads it."""
    if isinstance(value, float):
        return value if math.isfinite(value) else None
    if isinstance(value, dict):
        return {key: finite_json(item) for key, item in value.items()}
    if isinstance(value, list | tuple):
        return [finite_json(item) for item in value]
    return value


def result_text(result: dict[str, Any]) -> str:
    """How a job's result is stored and served: strict JSON, non-finite numbers as null."""
    return json.dumps(finite_json(result), allow_nan=False)


def _now() -> datetime:
    return datetime.now(UTC)


def _new_id() -> str:
    return uuid.uuid4().hex


POOL_SIZE = 40
"""Connections a server store keeps open per process: one for each thread the API runs
blocking requests in (anyio's default limit, 40); SQLAlchemy's default of 5 (plus 10 opened
and closed again each time) made 16 polling clients open about 50 PostgreSQL sessions a
second, each a new server process. A Celery pool process, single-threaded, opens one or two."""


def make_engine(url: str) -> Engine:
    """An engine for ``url``; SQLite gets WAL, a busy timeout and no cross-process pooling."""
    if not url.startswith("sqlite"):
        return create_engine(url, pool_pre_ping=True, pool_size=POOL_SIZE, future=True)
    path = url.split("///", 1)[-1]
    if path and path != ":memory:":
        Path(path).parent.mkdir(parents=True, exist_ok=True)
    engine = create_engine(url, poolclass=NullPool, connect_args={"timeout": 30}, future=True)

    @event.listens_for(engine, "connect")
    def _sqlite_pragmas(connection: Any, _record: Any) -> None:
        cursor = connection.cursor()
        cursor.execute("PRAGMA journal_mode=WAL")
        cursor.execute("PRAGMA busy_timeout=30000")
        cursor.close()

    return engine


@dataclass
class DesignRecord:
    """A stored design."""

    id: str
    name: str
    kind: str
    body: dict[str, Any]
    created_at: datetime
    updated_at: datetime


class JobStore:
    """Designs, jobs and chunks behind one SQLAlchemy engine."""

    def __init__(self, url: str) -> None:
        self.url = url
        self.engine = make_engine(url)
        migrate(self.engine)

    def ping(self) -> bool:
        """True when the store answers a query."""
        with self.engine.connect() as connection:
            return connection.execute(select(1)).scalar() == 1

    # designs -------------------------------------------------------------------------------
    def create_design(self, body: dict[str, Any]) -> DesignRecord:
        """Store a validated design document."""
        now = _now()
        record = DesignRecord(_new_id(), body.get("name", ""), body["kind"], body, now, now)
        with self.engine.begin() as connection:
            connection.execute(designs.insert().values(**record.__dict__))
        return record

    def list_designs(self) -> list[DesignRecord]:
        """All designs, newest first."""
        with self.engine.connect() as connection:
            rows = connection.execute(select(designs).order_by(designs.c.created_at.desc()))
            return [DesignRecord(**row._mapping) for row in rows]

    def get_design(self, design_id: str) -> DesignRecord | None:
        """The design ``design_id`` or None."""
        with self.engine.connect() as connection:
            row = connection.execute(select(designs).where(designs.c.id == design_id)).first()
        return DesignRecord(**row._mapping) if row else None

    def replace_design(self, design_id: str, body: dict[str, Any]) -> DesignRecord | None:
        """Replace the body of ``design_id``; None when it does not exist."""
        values = {
            "body": body,
            "name": body.get("name", ""),
            "kind": body["kind"],
            "updated_at": _now(),
        }
        with self.engine.begin() as connection:
            changed = connection.execute(
                update(designs).where(designs.c.id == design_id).values(**values)
            ).rowcount
        return self.get_design(design_id) if changed else None

    def delete_design(self, design_id: str) -> bool:
        """Delete ``design_id``; False when it does not exist."""
        with self.engine.begin() as connection:
            return bool(
                connection.execute(designs.delete().where(designs.c.id == design_id)).rowcount
            )

    # jobs ----------------------------------------------------------------------------------
    def create_job(
        self, analysis: str, spec: dict[str, Any], digest: str, descriptors: list[dict[str, Any]]
    ) -> JobRecord:
        """Store a queued job and its chunk descriptors."""
        job_id, now = _new_id(), _now()
        with self.engine.begin() as connection:
            connection.execute(
                jobs.insert().values(
                    id=job_id,
                    spec_hash=digest,
                    analysis=analysis,
                    spec=spec,
                    status="queued",
                    message="queued",
                    chunk_count=len(descriptors),
                    cancel_requested=False,
                    created_at=now,
                )
            )
            connection.execute(
                chunks.insert(),
                [
                    {
                        "job_id": job_id,
                        "idx": i,
                        "descriptor": d,
                        "status": "queued",
                        "progress": 0.0,
                        "message": "",
                        "queued_at": now,
                    }
                    for i, d in enumerate(descriptors)
                ],
            )
        record = self.get_job(job_id)
        assert record is not None
        return record

    def find_job(self, digest: str) -> JobRecord | None:
        """The newest job with this spec hash that has not failed or been cancelled."""
        with self.engine.connect() as connection:
            row = connection.execute(
                select(jobs.c.id)
                .where(jobs.c.spec_hash == digest, jobs.c.status.not_in(["failed", "cancelled"]))
                .order_by(jobs.c.created_at.desc())
            ).first()
        return self.get_job(row.id) if row else None

    def find_succeeded_job(self, digest: str) -> str | None:
        """The id of the newest succeeded job with this spec hash."""
        with self.engine.connect() as connection:
            return connection.execute(  # type: ignore[no-any-return]
                select(jobs.c.id)
                .where(jobs.c.spec_hash == digest, jobs.c.status == "succeeded")
                .order_by(jobs.c.created_at.desc())
            ).scalar()

    def record_job(
        self, analysis: str, spec: dict[str, Any], digest: str, result: dict[str, Any]
    ) -> str:
        """Store a job computed elsewhere (inside another job) as succeeded; returns its id."""
        job = self.create_job(analysis, spec, digest, [{}])
        self.start_chunk(job.id, 0)
        self.complete_chunk(job.id, 0, {})
        self.claim_assembly(job.id)
        self.finish_job(job.id, result)
        return job.id

    def _read(self, statement: Any) -> list[Any]:
        """The rows of one read-only statement, outside any transaction: no BEGIN and no
        ROLLBACK round trips (one statement reads one consistent snapshot by itself)."""
        with self.engine.connect().execution_options(isolation_level="AUTOCOMMIT") as connection:
            return list(connection.execute(statement))

    def get_job(self, job_id: str) -> JobRecord | None:
        """The job ``job_id`` with its aggregated progress, or None."""
        rows = self._read(select(*_RECORD_COLUMNS).where(jobs.c.id == job_id))
        return JobRecord.from_row(rows[0]._mapping) if rows else None

    def job_status(self, job_id: str) -> JobStatus | None:
        """What a status poll of ``job_id`` serves (one statement, no spec), or None."""
        rows = self._read(select(*_STATUS_COLUMNS).where(jobs.c.id == job_id))
        return served_status(rows[0]._mapping) if rows else None

    def list_jobs(self, limit: int = 200) -> list[JobRecord]:
        """The newest jobs first."""
        statement = select(*_RECORD_COLUMNS).order_by(jobs.c.created_at.desc()).limit(limit)
        return [JobRecord.from_row(row._mapping) for row in self._read(statement)]

    def job_result(self, job_id: str) -> dict[str, Any] | None:
        """The result document of a succeeded job."""
        text = self.job_result_text(job_id)
        return json.loads(text) if text else None

    def job_result_text(self, job_id: str) -> str | None:
        """The result document of a succeeded job as stored JSON text."""
        with self.engine.connect() as connection:
            text = connection.execute(select(jobs.c.result).where(jobs.c.id == job_id)).scalar()
        return str(text) if text else None

    def chunk_descriptor(self, job_id: str, idx: int) -> dict[str, Any]:
        """What chunk ``idx`` of ``job_id`` computes."""
        with self.engine.connect() as connection:
            return connection.execute(  # type: ignore[no-any-return]
                select(chunks.c.descriptor).where(chunks.c.job_id == job_id, chunks.c.idx == idx)
            ).scalar_one()

    def pending_chunks(self, job_id: str) -> list[int]:
        """Indices of the chunks of ``job_id`` that have not finished."""
        with self.engine.connect() as connection:
            rows = connection.execute(
                select(chunks.c.idx).where(chunks.c.job_id == job_id, chunks.c.status != "done")
            )
            return [row.idx for row in rows]

    def unfinished_jobs(self) -> list[str]:
        """Ids of queued or running jobs (to resume after a restart of the embedded service)."""
        with self.engine.connect() as connection:
            rows = connection.execute(
                select(jobs.c.id).where(jobs.c.status.in_(["queued", "running"]))
            )
            return [row.id for row in rows]

    # chunk life cycle ----------------------------------------------------------------------
    def start_chunk(
        self,
        job_id: str,
        idx: int,
        owner: str | None = None,
        lease_s: float | None = None,
        takeover: Sequence[str] = (),
    ) -> int | None:
        """Claim a chunk for ``owner`` under a lease of ``lease_s`` seconds and mark it running
        (and its job, the first time); returns its attempt number (1, 2, ...).

        None when the chunk is not claimable: finished, or running under a lease that has not
        expired and whose owner is not one of ``takeover`` (owners known to be dead).
        """
        now = _now()
        where = (chunks.c.job_id == job_id, chunks.c.idx == idx)
        free = or_(
            chunks.c.status != "running",
            chunks.c.lease_expires_at.is_(None),
            chunks.c.lease_expires_at < now,
            chunks.c.lease_owner.in_(list(takeover)),
        )
        expires = now + timedelta(seconds=lease_s) if lease_s is not None else None
        with self.engine.begin() as connection:
            claimed = connection.execute(
                update(chunks)
                .where(*where, chunks.c.status != "done", free)
                .values(
                    status="running",
                    attempts=chunks.c.attempts + 1,
                    lease_owner=owner,
                    lease_expires_at=expires,
                    started_at=now,
                )
            ).rowcount
            if not claimed:
                return None
            connection.execute(
                update(jobs)
                .where(jobs.c.id == job_id, jobs.c.status == "queued")
                .values(status="running", started_at=now, message="running")
            )
            return int(connection.execute(select(chunks.c.attempts).where(*where)).scalar_one())

    def lease_owner(self, job_id: str, idx: int) -> str | None:
        """Who holds the lease of a running chunk (None when nobody does)."""
        with self.engine.connect() as connection:
            return connection.execute(  # type: ignore[no-any-return]
                select(chunks.c.lease_owner).where(
                    chunks.c.job_id == job_id, chunks.c.idx == idx, chunks.c.status == "running"
                )
            ).scalar()

    def reserve_chunk(self, job_id: str, idx: int, owner: str, lease_s: float) -> None:
        """Record that ``owner`` (a node) has taken a queued chunk's message from the broker:
        a lease that, if its node dies before a process starts the chunk, expires and gets the
        chunk dispatched again (a node's prefetched messages wait for the broker's visibility
        timeout otherwise)."""
        with self.engine.begin() as connection:
            connection.execute(
                update(chunks)
                .where(
                    chunks.c.job_id == job_id,
                    chunks.c.idx == idx,
                    chunks.c.status == "queued",
                )
                .values(lease_owner=owner, lease_expires_at=_now() + timedelta(seconds=lease_s))
            )

    def reservations(self, node: str) -> list[ChunkRef]:
        """The queued chunks whose messages ``node`` has reserved (taken, not yet started)."""
        with self.engine.connect() as connection:
            rows = connection.execute(
                select(chunks.c.job_id, chunks.c.idx).where(
                    chunks.c.status == "queued", chunks.c.lease_owner == node + RESERVED
                )
            )
            return [(str(row.job_id), int(row.idx)) for row in rows]

    def release_reservations(self, node: str, refs: Sequence[ChunkRef]) -> int:
        """End now ``node``'s reservations of ``refs`` (messages it no longer holds), so that
        the next sweep dispatches them again, not counted lost; how many."""
        released = 0
        with self.engine.begin() as connection:
            for job_id, idx in refs:
                released += connection.execute(
                    update(chunks)
                    .where(
                        chunks.c.job_id == job_id,
                        chunks.c.idx == idx,
                        chunks.c.status == "queued",
                        chunks.c.lease_owner == node + RESERVED,
                    )
                    .values(lease_owner=None, lease_expires_at=_now())
                ).rowcount
        return released

    def lease_owners(self, node: str) -> list[str]:
        """The owners of the leases of chunks held (running or reserved) by ``node``."""
        with self.engine.connect() as connection:
            rows = connection.execute(
                select(chunks.c.lease_owner)
                .where(_held, chunks.c.lease_owner.startswith(node + "/"))
                .distinct()
            )
            return [str(row.lease_owner) for row in rows]

    def renew_leases(self, owners: Sequence[str], lease_s: float) -> int:
        """Extend the leases of ``owners``' running chunks to ``lease_s`` from now; how many."""
        if not owners:
            return 0
        with self.engine.begin() as connection:
            return int(
                connection.execute(
                    update(chunks)
                    .where(_held, chunks.c.lease_owner.in_(list(owners)))
                    .values(lease_expires_at=_now() + timedelta(seconds=lease_s))
                ).rowcount
            )

    def expire_leases(self, owners: Sequence[str]) -> int:
        """End now the leases of ``owners`` (processes known dead); how many."""
        if not owners:
            return 0
        with self.engine.begin() as connection:
            return int(
                connection.execute(
                    update(chunks)
                    .where(chunks.c.status == "running", chunks.c.lease_owner.in_(list(owners)))
                    .values(lease_expires_at=_now())
                ).rowcount
            )

    def requeue_expired(self, lease_s: float) -> list[ChunkRef]:
        """Move every chunk whose lease has expired back to queued, counting it lost unless it
        was handed back; returns those chunks. Each is returned to exactly one caller, who
        dispatches it.

        A chunk dispatched again this way must start within ``REDISPATCH_LEASES`` leases of
        ``lease_s``, or it is dispatched once more (its message may have gone to a node that
        stopped before running it, or the broker was down); chunks queued by their job's
        submission wait in the broker as long as it takes, unless the broker's queue is empty
        (:meth:`claim_unheld_chunks`)."""
        now = _now()
        was_held = and_(chunks.c.status == "running", chunks.c.lease_owner.is_not(None))
        with self.engine.begin() as connection:
            rows = connection.execute(
                update(chunks)
                .where(chunks.c.status.in_(["queued", "running"]), chunks.c.lease_expires_at < now)
                .values(
                    status="queued",
                    lease_owner=None,
                    lease_expires_at=now + timedelta(seconds=REDISPATCH_LEASES * lease_s),
                    queued_at=now,
                    lost=chunks.c.lost + case((was_held, 1), else_=0),
                )
                .returning(chunks.c.job_id, chunks.c.idx)
            ).all()
        return [(str(row.job_id), int(row.idx)) for row in rows]

    def orphaned_assemblies(self, lease_s: float) -> list[str]:
        """Jobs left unassembled: running or assembling, every chunk done, the last one more
        than ``lease_s`` ago (the process that finished it, or its assembler, died). Each is
        returned to one caller, who dispatches one of its chunks again (which assembles it),
        and not again for ``REDISPATCH_LEASES`` leases: the mark is the lease of its chunk 0,
        which a done chunk does not otherwise use."""
        now = _now()
        stale = [
            job_id
            for job_id, done_at in self._all_done_at().items()
            if done_at < now - timedelta(seconds=lease_s)
        ]
        unmarked = or_(chunks.c.lease_expires_at.is_(None), chunks.c.lease_expires_at < now)
        mark = now + timedelta(seconds=REDISPATCH_LEASES * lease_s)
        claimed = []
        for job_id in stale:
            with self.engine.begin() as connection:
                changed = connection.execute(
                    update(chunks)
                    .where(chunks.c.job_id == job_id, chunks.c.idx == 0, unmarked)
                    .values(lease_expires_at=mark)
                ).rowcount
            if changed == 1:
                claimed.append(job_id)
        return claimed

    def _all_done_at(self) -> dict[str, datetime]:
        """When the last chunk finished, for every running or assembling job whose chunks
        are all done."""
        unfinished = select(chunks.c.job_id).where(chunks.c.status != "done")
        with self.engine.connect() as connection:
            rows = connection.execute(
                select(chunks.c.job_id, chunks.c.started_at, chunks.c.duration_s)
                .join(jobs, jobs.c.id == chunks.c.job_id)
                .where(
                    jobs.c.status.in_(["running", "assembling"]),
                    chunks.c.job_id.not_in(unfinished),
                )
            ).all()
        done_at: dict[str, datetime] = {}
        for row in rows:
            end = (row.started_at or _now()) + timedelta(seconds=row.duration_s or 0.0)
            done_at[row.job_id] = max(done_at.get(row.job_id, end), end)
        return done_at

    def release_leases(self, node: str) -> list[ChunkRef]:
        """Hand back the running chunks of ``node``'s processes: their leases end now, with no
        owner, so that the next sweep anywhere dispatches them again (not counted lost) and a
        start claims them at once; returns them."""
        with self.engine.begin() as connection:
            rows = connection.execute(
                update(chunks)
                .where(_held, chunks.c.lease_owner.startswith(node + "/"))
                .values(lease_owner=None, lease_expires_at=_now())
                .returning(chunks.c.job_id, chunks.c.idx)
            ).all()
        return [(str(row.job_id), int(row.idx)) for row in rows]

    def release_chunk(self, job_id: str, idx: int) -> None:
        """Give a requeued chunk that could not be dispatched back to the next sweep."""
        with self.engine.begin() as connection:
            connection.execute(
                update(chunks)
                .where(chunks.c.job_id == job_id, chunks.c.idx == idx, chunks.c.status == "queued")
                .values(lease_expires_at=_now())
            )

    def defer_dispatch(self, job_id: str, reason: str) -> None:
        """A new job whose chunks the runner did not take (the broker is down): the job stays
        queued, saying why, and its chunks go to the next sweep, which dispatches them once the
        broker is back."""
        now = _now()
        with self.engine.begin() as connection:
            connection.execute(
                update(chunks)
                .where(chunks.c.job_id == job_id, chunks.c.status == "queued")
                .values(lease_expires_at=now)
            )
            connection.execute(
                update(jobs)
                .where(jobs.c.id == job_id, jobs.c.status == "queued")
                .values(message=f"queued; not dispatched yet: {reason}")
            )

    def _unheld_since(self, lease_s: float) -> ColumnElement[bool]:
        """Queued chunks of live jobs that no node holds and no sweep dispatched, queued more
        than ``lease_s`` ago: their message waits in the broker, or was lost with it."""
        live_jobs = select(jobs.c.id).where(jobs.c.status.in_(["queued", "running"]))
        return and_(
            chunks.c.status == "queued",
            chunks.c.lease_owner.is_(None),
            chunks.c.lease_expires_at.is_(None),
            chunks.c.queued_at < _now() - timedelta(seconds=lease_s),
            chunks.c.job_id.in_(live_jobs),
        )

    def has_unheld_chunks(self, lease_s: float) -> bool:
        """Whether a chunk is queued, unheld, for more than ``lease_s`` (:meth:`_unheld_since`)."""
        with self.engine.connect() as connection:
            found = connection.execute(
                select(chunks.c.idx).where(self._unheld_since(lease_s)).limit(1)
            ).first()
        return found is not None

    def claim_unheld_chunks(self, lease_s: float) -> list[ChunkRef]:
        """The chunks queued, unheld, for more than ``lease_s`` while the broker's queue is
        empty — their messages were lost (taken by a node killed before it recorded them, or
        with a broker that keeps nothing); each returned to one caller, who dispatches it, and
        dispatched once more if it has not started within ``REDISPATCH_LEASES`` leases."""
        now = _now()
        with self.engine.begin() as connection:
            rows = connection.execute(
                update(chunks)
                .where(self._unheld_since(lease_s))
                .values(
                    lease_expires_at=now + timedelta(seconds=REDISPATCH_LEASES * lease_s),
                    queued_at=now,
                )
                .returning(chunks.c.job_id, chunks.c.idx)
            ).all()
        return [(str(row.job_id), int(row.idx)) for row in rows]

    # worker heartbeats ---------------------------------------------------------------------
    def beat(self, worker_id: str, kind: str, processes: int) -> None:
        """Record that worker node ``worker_id`` is alive now."""
        now = _now()
        with self.engine.begin() as connection:
            seen = connection.execute(
                update(workers)
                .where(workers.c.id == worker_id)
                .values(heartbeat_at=now, processes=processes)
            ).rowcount
            if not seen:
                connection.execute(
                    workers.insert().values(
                        id=worker_id,
                        kind=kind,
                        processes=processes,
                        started_at=now,
                        heartbeat_at=now,
                    )
                )

    def forget_worker(self, worker_id: str) -> None:
        """Remove a worker node that stops."""
        with self.engine.begin() as connection:
            connection.execute(workers.delete().where(workers.c.id == worker_id))

    def live_workers(self, within_s: float) -> list[dict[str, Any]]:
        """The worker nodes whose last heartbeat is at most ``within_s`` seconds old."""
        since = _now() - timedelta(seconds=within_s)
        with self.engine.connect() as connection:
            rows = connection.execute(
                select(workers).where(workers.c.heartbeat_at >= since).order_by(workers.c.id)
            )
            return [dict(row._mapping) for row in rows]

    def report_progress(self, job_id: str, idx: int, fraction: float, message: str) -> bool:
        """Record a chunk's progress; returns True when the job has been cancelled."""
        share = min(max(fraction, 0.0), 1.0) / self._chunk_count(job_id)
        with self.engine.begin() as connection:
            connection.execute(
                update(chunks)
                .where(chunks.c.job_id == job_id, chunks.c.idx == idx, chunks.c.status != "done")
                .values(progress=share, message=message)
            )
            if message:
                connection.execute(update(jobs).where(jobs.c.id == job_id).values(message=message))
            return bool(
                connection.execute(
                    select(jobs.c.cancel_requested).where(jobs.c.id == job_id)
                ).scalar()
            )

    def complete_chunk(self, job_id: str, idx: int, result: dict[str, Any]) -> bool:
        """Store a chunk's result; True when every chunk of the job is now done.

        The job's row is locked first (PostgreSQL; SQLite serialises writers anyway): two
        chunks finishing at once would otherwise each count the other as not done, under
        read-committed isolation, and neither would assemble the job."""
        text = json.dumps(result, allow_nan=True)
        share = 1.0 / self._chunk_count(job_id)
        now = _now()
        where = and_(chunks.c.job_id == job_id, chunks.c.idx == idx, chunks.c.status != "done")
        with self.engine.begin() as connection:
            connection.execute(select(jobs.c.id).where(jobs.c.id == job_id).with_for_update())
            started = connection.execute(select(chunks.c.started_at).where(where)).scalar()
            connection.execute(
                update(chunks)
                .where(where)
                .values(
                    status="done",
                    progress=share,
                    result=text,
                    lease_owner=None,
                    lease_expires_at=None,
                    duration_s=(now - started).total_seconds() if started else None,
                )
            )
            remaining = connection.execute(
                select(func.count()).where(chunks.c.job_id == job_id, chunks.c.status != "done")
            ).scalar_one()
        return remaining == 0

    def claim_assembly(self, job_id: str) -> bool:
        """Atomically move a job from running to assembling; exactly one caller gets True."""
        with self.engine.begin() as connection:
            changed = connection.execute(
                update(jobs)
                .where(jobs.c.id == job_id, jobs.c.status.in_(["queued", "running"]))
                .values(status="assembling", message="assembling")
            ).rowcount
        return changed == 1

    def chunk_results(self, job_id: str) -> list[dict[str, Any]]:
        """All chunk results of ``job_id`` in chunk order."""
        with self.engine.connect() as connection:
            rows = connection.execute(
                select(chunks.c.result).where(chunks.c.job_id == job_id).order_by(chunks.c.idx)
            )
            return [json.loads(row.result) for row in rows]

    def finish_job(self, job_id: str, result: dict[str, Any]) -> None:
        """Store the assembled result and mark the job succeeded, unless it was cancelled or
        failed while it was being assembled."""
        with self.engine.begin() as connection:
            connection.execute(
                update(jobs)
                .where(jobs.c.id == job_id, jobs.c.status == "assembling")
                .values(
                    status="succeeded",
                    result=result_text(result),
                    message="done",
                    finished_at=_now(),
                )
            )
        self._drop_chunk_results(job_id)

    def fail_job(self, job_id: str, error: str) -> None:
        """Mark a job failed with ``error`` unless it already ended."""
        self._end(job_id, "failed", error)

    def cancel_job(self, job_id: str) -> JobRecord | None:
        """Request cancellation; a job that has not ended is marked cancelled at once."""
        with self.engine.begin() as connection:
            connection.execute(
                update(jobs).where(jobs.c.id == job_id).values(cancel_requested=True)
            )
        self._end(job_id, "cancelled", None)
        return self.get_job(job_id)

    def _end(self, job_id: str, status: str, error: str | None) -> None:
        """End a job that has not ended, and with it the chunks that have not finished."""
        with self.engine.begin() as connection:
            ended = connection.execute(
                update(jobs)
                .where(jobs.c.id == job_id, jobs.c.status.not_in(list(TERMINAL)))
                .values(
                    status=status,
                    error=error,
                    message=status if error is None else error,
                    finished_at=_now(),
                )
            ).rowcount
            if ended:
                connection.execute(
                    update(chunks)
                    .where(chunks.c.job_id == job_id, chunks.c.status != "done")
                    .values(status=status)
                )

    def _drop_chunk_results(self, job_id: str) -> None:
        with self.engine.begin() as connection:
            connection.execute(update(chunks).where(chunks.c.job_id == job_id).values(result=None))

    def _chunk_count(self, job_id: str) -> int:
        with self.engine.connect() as connection:
            count = connection.execute(
                select(jobs.c.chunk_count).where(jobs.c.id == job_id)
            ).scalar()
        return max(int(count or 1), 1)
