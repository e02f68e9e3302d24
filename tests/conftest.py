"""Fixtures shared by the whole suite: stores, a live service, HTTP clients; the service
markers applied from the fixtures a test uses, and one clear line when a selected test needs a
service this machine does not have."""

import os
import shutil
import sys
from collections.abc import Iterator
from pathlib import Path

BLAS_CORE = "Haswell"
"""OpenBLAS kernel family the suite runs on. OpenBLAS picks its kernels by CPU at load time, and
an AVX-512 kernel sums in another order than the AVX2 one: measured on two machines of this
workplace, that round-off alone, amplified by contact on/off decisions and by nonlinear time
integration, moved 17 stored example results far beyond round-off (an RMS DTE by 1e-3, a twist
frequency by 0.13 %). Haswell (AVX2) kernels run on every x86-64 CPU since 2013, so pinning them
makes the stored results reproducible across this workplace's machines."""
if "numpy" in sys.modules and os.environ.get("OPENBLAS_CORETYPE") != BLAS_CORE:
    raise RuntimeError(f"numpy loaded before conftest.py: export OPENBLAS_CORETYPE={BLAS_CORE}")
os.environ["OPENBLAS_CORETYPE"] = BLAS_CORE

import httpx
import pytest
from support import POSTGRES_ADMIN_URL, Service, fresh_database, service_env

CHROMIUM = Path("/usr/bin/chromium")
MARKER_FIXTURES = {
    "browser": ("browser",),
    "postgres": ("postgres_url",),
    "distributed": ("cluster", "distributed"),
}
"""Marker → the fixtures whose use applies it (``cluster`` and ``distributed`` start Celery
workers on a private redis-server)."""
SERVICE_MARKERS = ("distributed", "postgres")
SERVICE_GROUP = "services"
"""The xdist group of every test with a :data:`SERVICE_MARKERS` marker: they run one after the
other on one xdist worker (their timing margins and fault injection assume no sibling service
test beside them), alongside the rest of the suite on the other."""
REMEDY = "run scripts/ensure-test-services.sh as root, or deselect with -m 'not {marker}'"


def postgres_answers() -> bool:
    """True when the PostgreSQL server of ``POSTGRES_ADMIN_URL`` accepts a connection."""
    from sqlalchemy import create_engine, text
    from sqlalchemy.exc import SQLAlchemyError

    engine = create_engine(POSTGRES_ADMIN_URL, connect_args={"connect_timeout": 3})
    try:
        with engine.connect() as connection:
            connection.execute(text("SELECT 1"))
        return True
    except SQLAlchemyError:
        return False
    finally:
        engine.dispose()


MISSING = {
    "browser": lambda: None if CHROMIUM.exists() else f"Chromium ({CHROMIUM})",
    "postgres": lambda: None if postgres_answers() else "PostgreSQL on 127.0.0.1:5432",
    "distributed": lambda: None if shutil.which("redis-server") else "the redis-server binary",
}


def pytest_sessionstart(session: pytest.Session) -> None:
    """In the one process that starts the others (xdist's controller, or the only one), before
    any worker starts: compile the kernels several service processes would otherwise compile
    at once (:mod:`kernel_warmup`)."""
    if not hasattr(session.config, "workerinput"):
        from kernel_warmup import warm_kernels

        warm_kernels()


def pytest_itemcollected(item: pytest.Item) -> None:
    """Mark a test by the fixtures it uses (before ``-m`` selects); a store fixture
    parametrized "postgres" asks for ``postgres_url`` only when it runs, so that parameter
    marks it too."""
    used = set(getattr(item, "fixturenames", ()))
    for marker, fixtures in MARKER_FIXTURES.items():
        if used.intersection(fixtures):
            item.add_marker(marker)
    callspec = getattr(item, "callspec", None)
    if callspec is not None and any(
        isinstance(value, str) and value == "postgres" for value in callspec.params.values()
    ):
        item.add_marker("postgres")
    if any(item.get_closest_marker(marker) for marker in SERVICE_MARKERS):
        item.add_marker(pytest.mark.xdist_group(SERVICE_GROUP))


@pytest.hookimpl(trylast=True)
def pytest_collection_modifyitems(config: pytest.Config, items: list[pytest.Item]) -> None:
    """Stop at once, in one line, if a selected test needs a service that is missing (after
    ``-m`` has deselected what it deselects); put the service tests first, so that under
    ``pytest -n 2 --dist loadgroup`` their group (mostly waiting on workers, brokers and
    restarts) starts at once on one xdist worker while the other works through the CPU-bound
    tests, instead of running last and alone."""
    items.sort(key=lambda item: not any(item.get_closest_marker(m) for m in SERVICE_MARKERS))
    needed = {m for item in items for m in MISSING if item.get_closest_marker(m)}
    for marker in sorted(needed):
        missing = MISSING[marker]()
        if missing:
            pytest.exit(f"{missing} is missing: {REMEDY.format(marker=marker)}", returncode=4)


@pytest.fixture
def postgres_url() -> Iterator[str]:
    """A fresh PostgreSQL database on the machine's server, dropped afterwards."""
    with fresh_database() as url:
        yield url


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
