"""Fixtures shared by the whole suite: stores, a live service, HTTP clients."""

import uuid
from collections.abc import Iterator

import httpx
import pytest
from support import POSTGRES_ADMIN_URL, Service, service_env


@pytest.fixture
def postgres_url() -> Iterator[str]:
    """A fresh PostgreSQL database on the machine's server, dropped afterwards."""
    from sqlalchemy import create_engine, text

    name = f"gearvib_test_{uuid.uuid4().hex[:12]}"
    admin = create_engine(POSTGRES_ADMIN_URL, isolation_level="AUTOCOMMIT")
    with admin.connect() as connection:
        connection.execute(text(f'CREATE DATABASE "{name}"'))
    try:
        yield f"postgresql+psycopg://postgres@127.0.0.1:5432/{name}"
    finally:
        with admin.connect() as connection:
            connection.execute(text(f'DROP DATABASE IF EXISTS "{name}" WITH (FORCE)'))
        admin.dispose()


@pytest.fixture(scope="session")
def service(tmp_path_factory: pytest.TempPathFactory) -> Iterator[Service]:
    """The service on the embedded default (local pool, SQLite), shared by a session."""
    data = tmp_path_factory.mktemp("service")
    running = Service(service_env(data), data / "serve.log").start()
    yield running
    running.stop()


@pytest.fixture
def client(service: Service) -> Iterator[httpx.Client]:
    """An HTTP client of the embedded service."""
    with httpx.Client(base_url=service.url, timeout=30) as http:
        yield http
