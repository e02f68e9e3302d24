"""Job store migrations on SQLite and PostgreSQL: head equals the tables in store.py, a store
released by gearvib 0.1.0 is upgraded in place with its data, concurrent openers migrate once."""

import json
import subprocess
import sys
import threading
from collections.abc import Iterator
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import pytest
from alembic.autogenerate import compare_metadata
from alembic.runtime.migration import MigrationContext
from sqlalchemy import Column, Engine, MetaData, Table, event, inspect, select, text

from gearvib.cli import main
from gearvib.jobs.migrations import current_revision, downgrade, head_revision, migrate
from gearvib.jobs.store import JobStore, chunks, designs, jobs, make_engine, metadata


@pytest.fixture(params=["sqlite", "postgres"])
def url(request: pytest.FixtureRequest, tmp_path: Path) -> str:
    if request.param == "sqlite":
        return f"sqlite:///{tmp_path / 'jobs.sqlite3'}"
    return str(request.getfixturevalue("postgres_url"))


@pytest.fixture
def statements() -> Iterator[list[str]]:
    """Every SQL statement any engine sends while the test runs."""
    sent: list[str] = []

    def record(_conn: Any, _cursor: Any, statement: str, *_args: Any) -> None:
        sent.append(" ".join(statement.split()))

    event.listen(Engine, "before_cursor_execute", record)
    yield sent
    event.remove(Engine, "before_cursor_execute", record)


LEASE_COLUMNS = ("lease_owner", "lease_expires_at", "queued_at", "started_at", "duration_s", "lost")
"""The chunk columns revision 0003 added."""


def released_metadata() -> MetaData:
    """The tables gearvib 0.1.0 (commit 28fb8d6) created with create_all: today's, less attempts
    and the lease columns, without the workers table."""
    old = MetaData()
    for table in (designs, jobs):
        table.to_metadata(old)
    later = {"attempts", *LEASE_COLUMNS}
    kept = [column for column in chunks.c if column.name not in later]
    Table(
        "chunks",
        old,
        *(Column(c.name, c.type, primary_key=c.primary_key, nullable=c.nullable) for c in kept),
    )
    return old


def schema_diff(engine: Engine) -> list[Any]:
    with engine.connect() as connection:
        return list(compare_metadata(MigrationContext.configure(connection), metadata))


def test_migrated_head_schema_equals_the_store_tables(url: str) -> None:
    store = JobStore(url)
    assert schema_diff(store.engine) == []
    with store.engine.connect() as connection:
        assert current_revision(connection) == head_revision() == "0003"
    store.engine.dispose()


def test_released_store_is_upgraded_in_place_with_its_data(url: str) -> None:
    old = released_metadata()
    engine = make_engine(url)
    old.create_all(engine)
    now = datetime(2026, 11, 2, 9, 30, tzinfo=UTC)
    result_text = json.dumps({"contact_ratio": 1.62, "values": [1.0, None]})
    with engine.begin() as connection:
        connection.execute(
            old.tables["designs"]
            .insert()
            .values(
                id="d" * 32,
                name="pair",
                kind="gear-pair",
                body={"kind": "gear-pair", "name": "pair"},
                created_at=now,
                updated_at=now,
            )
        )
        job_row = {
            "spec_hash": "h" * 64,
            "analysis": "geometry",
            "spec": {"analysis": "geometry"},
            "chunk_count": 2,
            "cancel_requested": False,
            "created_at": now,
            "message": "",
        }
        connection.execute(
            old.tables["jobs"]
            .insert()
            .values(**job_row, id="s" * 32, status="succeeded", result=result_text, finished_at=now)
        )
        connection.execute(
            old.tables["jobs"]
            .insert()
            .values(**job_row, id="r" * 32, status="running", started_at=now)
        )
        connection.execute(
            old.tables["chunks"].insert(),
            [
                {
                    "job_id": "s" * 32,
                    "idx": 0,
                    "descriptor": {"i": 0},
                    "status": "done",
                    "progress": 0.5,
                    "message": "",
                    "result": None,
                },
                {
                    "job_id": "s" * 32,
                    "idx": 1,
                    "descriptor": {"i": 1},
                    "status": "done",
                    "progress": 0.5,
                    "message": "",
                    "result": None,
                },
                {
                    "job_id": "r" * 32,
                    "idx": 0,
                    "descriptor": {"i": 0},
                    "status": "done",
                    "progress": 0.5,
                    "message": "",
                    "result": '{"value": 0}',
                },
                {
                    "job_id": "r" * 32,
                    "idx": 1,
                    "descriptor": {"i": 1},
                    "status": "running",
                    "progress": 0.2,
                    "message": "half",
                    "result": None,
                },
            ],
        )
    assert "attempts" not in {c["name"] for c in inspect(engine).get_columns("chunks")}
    engine.dispose()

    store = JobStore(url)
    with store.engine.connect() as connection:
        assert current_revision(connection) == head_revision()
        attempts = connection.execute(text("SELECT attempts FROM chunks")).scalars().all()
    assert attempts == [0, 0, 0, 0]
    assert schema_diff(store.engine) == []
    assert store.get_design("d" * 32).body == {"kind": "gear-pair", "name": "pair"}
    assert store.job_result_text("s" * 32) == result_text
    done = store.get_job("s" * 32)
    assert (
        done.status == "succeeded"
        and done.finished_at.replace(tzinfo=done.finished_at.tzinfo or UTC) == now
        and done.progress == pytest.approx(1.0)
    )
    assert store.unfinished_jobs() == ["r" * 32] and store.pending_chunks("r" * 32) == [1]
    assert store.start_chunk("r" * 32, 1) == 1, "the attempt counter starts at 0 for old chunks"
    assert store.complete_chunk("r" * 32, 1, {"value": 1})
    assert store.chunk_results("r" * 32) == [{"value": 0}, {"value": 1}]
    store.engine.dispose()


def test_store_created_with_attempts_but_no_version_is_stamped_head(
    url: str, statements: list[str]
) -> None:
    """The development snapshot between 0.1.0 and
    migrations created today's tables with create_all."""
    engine = make_engine(url)
    metadata.create_all(engine)
    statements.clear()
    store = JobStore(url)
    with store.engine.connect() as connection:
        assert current_revision(connection) == head_revision()
    assert not any(s.startswith(("ALTER", "DROP")) for s in statements)
    created = [s for s in statements if s.startswith("CREATE")]
    assert created and all("alembic_version" in s for s in created), created
    engine.dispose()
    store.engine.dispose()


OPENER = """
import os, sys, time
from sqlalchemy import Engine, event
ddl = []
event.listen(
    Engine, "before_cursor_execute", lambda c, cur, statement, *a: ddl.append(statement.split()[:2])
)
from gearvib.jobs.store import JobStore
print("ready", flush=True)
while not os.path.exists(sys.argv[2]):
    time.sleep(0.001)
JobStore(sys.argv[1])
print(sum(w == ["CREATE", "TABLE"] for w in ddl), sum(w == ["ALTER", "TABLE"] for w in ddl))
"""


def test_processes_opening_the_store_at_once_migrate_it_once(url: str, tmp_path: Path) -> None:
    """The API, pool workers and Celery workers start together: one of them migrates. Each
    opener imports the store, reports ready and waits for the go file, created once all five
    are ready (a start barrier on the condition, not on a clock)."""
    go = tmp_path / "go"
    openers = [
        subprocess.Popen(
            [sys.executable, "-c", OPENER, url, str(go)],
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
        )
        for _ in range(5)
    ]
    for opener in openers:
        assert opener.stdout is not None and opener.stdout.readline() == b"ready\n", (
            opener.communicate()[1].decode()[-500:]
        )
    go.touch()
    outcomes = [(p.wait(120), *p.communicate()) for p in openers]
    assert [code for code, _, _ in outcomes] == [0] * 5, [
        err.decode()[-500:] for _, _, err in outcomes
    ]
    ddl = [tuple(map(int, out.split())) for _, out, _ in outcomes]
    assert sorted(ddl) == [(0, 0)] * 4 + [(5, 7)], (
        "one process creates alembic_version + 4 tables, adds attempts and 6 lease columns"
    )
    store = JobStore(url)
    with store.engine.connect() as connection:
        assert connection.execute(
            text("SELECT version_num FROM alembic_version")
        ).scalars().all() == ["0003"]
    assert schema_diff(store.engine) == []
    store.engine.dispose()


def test_threads_opening_the_store_at_once_migrate_it_once(url: str, statements: list[str]) -> None:
    barrier = threading.Barrier(4)
    stores: list[JobStore] = []

    def open_store() -> None:
        barrier.wait()
        stores.append(JobStore(url))

    threads = [threading.Thread(target=open_store) for _ in range(4)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join(60)
    assert len(stores) == 4, "an opener raised (see the thread exception warning)"
    assert sum(s.startswith("CREATE TABLE designs") for s in statements) == 1
    for store in stores:
        store.engine.dispose()


def test_store_at_head_is_only_read(url: str, statements: list[str]) -> None:
    JobStore(url).engine.dispose()
    statements.clear()
    JobStore(url).engine.dispose()
    assert statements and all(s.upper().startswith(("SELECT", "PRAGMA")) for s in statements), (
        statements
    )


def test_downgrade_and_upgrade_keep_the_data(url: str, capsys: pytest.CaptureFixture[str]) -> None:
    store = JobStore(url)
    record = store.create_design({"kind": "gear-pair", "name": "kept"})
    downgrade(store.engine, "0001")
    assert "attempts" not in {c["name"] for c in inspect(store.engine).get_columns("chunks")}
    main(["db", "current", "--database-url", url])
    assert capsys.readouterr().out.split() == ["0001", "(head", "is", "0003)"]
    main(["db", "upgrade", "--database-url", url])
    assert "0003" in capsys.readouterr().out
    assert migrate(store.engine) == "0003" and schema_diff(store.engine) == []
    assert store.get_design(record.id).name == "kept"
    with store.engine.connect() as connection:
        assert connection.execute(select(metadata.tables["chunks"].c.attempts)).all() == []
    store.engine.dispose()
