"""Schema migrations of the job store (Alembic, configured here: no ``alembic.ini``).

:func:`migrate` brings any store to the head revision and is what :class:`JobStore` calls on
opening: an empty database is built from revision 0001 up; a database an older gearvib created
with ``create_all`` (tables, no ``alembic_version``) is stamped with the revision it matches, then
upgraded; a database at head is only read. The API, pool workers and Celery workers open the
store at the same moment, so the check and every migration run under one lock — a PostgreSQL
advisory lock or SQLite's write lock (``BEGIN IMMEDIATE``) — inside one transaction: a second
process waits, then finds the store at head. Both engines have transactional DDL, so a
migration interrupted midway leaves the store at its previous revision.

A new revision is a module in ``versions/`` whose ``down_revision`` is the previous head; the
tables in :mod:`gearvib.jobs.store` describe the head schema, and a test checks that the
migrated schema equals them.
"""

import threading
from collections.abc import Iterator
from contextlib import contextmanager
from functools import lru_cache

from alembic import command
from alembic.config import Config
from alembic.runtime.migration import MigrationContext
from alembic.script import ScriptDirectory
from sqlalchemy import Connection, Engine, create_engine, event, inspect, select, text
from sqlalchemy.pool import NullPool

# Alembic keeps its running context in module globals: one migration per process at a time.
_in_process = threading.Lock()
# pg_advisory_xact_lock key shared by every gearvib process on a server ("gearvib" in ASCII).
ADVISORY_LOCK_KEY = 0x67656172766962


def _config(connection: Connection | None = None) -> Config:
    config = Config()
    # Alembic finds the package through importlib.resources: a wheel works as the source tree.
    config.set_main_option("script_location", "gearvib.jobs:migrations")
    config.attributes["connection"] = connection
    return config


@lru_cache(maxsize=1)
def head_revision() -> str:
    """The newest revision in ``versions/``."""
    with _in_process:
        head = ScriptDirectory.from_config(_config()).get_current_head()
    assert head is not None
    return head


def current_revision(connection: Connection) -> str | None:
    """The revision recorded in the store; None for an empty or pre-migration store."""
    return MigrationContext.configure(connection).get_current_revision()


def _legacy_revision(connection: Connection) -> str | None:
    """The revision a store built by ``create_all`` (no
    ``alembic_version``) matches; None if empty."""
    inspector = inspect(connection)
    if not inspector.has_table("jobs"):
        return None
    columns = {column["name"] for column in inspector.get_columns("chunks")}
    # Stores created by a development snapshot with create_all already had later columns.
    if "lease_owner" in columns:
        return "0003"
    return "0002" if "attempts" in columns else "0001"


def _lock(connection: Connection) -> None:
    if connection.dialect.name == "postgresql":
        connection.execute(select(text(f"pg_advisory_xact_lock({ADVISORY_LOCK_KEY})")))


def _locking_engine(engine: Engine) -> Engine:
    """``engine`` itself on PostgreSQL; on SQLite one
    whose transactions start ``BEGIN IMMEDIATE``."""
    if engine.dialect.name != "sqlite":
        return engine
    # pysqlite only opens transactions before DML; take over so DDL is transactional and locked.
    locking = create_engine(
        engine.url, poolclass=NullPool, connect_args={"timeout": 60, "isolation_level": None}
    )

    @event.listens_for(locking, "begin")
    def _begin_immediate(connection: Connection) -> None:
        connection.exec_driver_sql("BEGIN IMMEDIATE")

    return locking


def upgrade(connection: Connection, revision: str = "head") -> None:
    """Stamp a legacy store, then upgrade to ``revision``; the caller holds the lock."""
    if (
        current_revision(connection) is None
        and (legacy := _legacy_revision(connection)) is not None
    ):
        command.stamp(_config(connection), legacy)
    command.upgrade(_config(connection), revision)


@contextmanager
def locked(engine: Engine) -> Iterator[Connection]:
    """A transaction on the store that no other gearvib process migrates at the same time."""
    locking = _locking_engine(engine)
    try:
        with _in_process, locking.begin() as connection:
            _lock(connection)
            yield connection
    finally:
        if locking is not engine:
            locking.dispose()


def migrate(engine: Engine, revision: str = "head") -> str:
    """Bring the store behind ``engine`` to ``revision`` (default head); returns the revision."""
    if revision == "head":
        with engine.connect() as connection:
            if current_revision(connection) == head_revision():
                return head_revision()
    with locked(engine) as connection:
        upgrade(connection, revision)
        reached = current_revision(connection)
    assert reached is not None
    return reached


def downgrade(engine: Engine, revision: str) -> None:
    """Take the store back to ``revision`` (e.g. before installing an older gearvib)."""
    with locked(engine) as connection:
        command.downgrade(_config(connection), revision)
