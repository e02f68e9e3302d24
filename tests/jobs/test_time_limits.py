"""Job runtime limits and cancellation on both runners, against real processes: a chunk past
the soft time limit is interrupted, one past the hard limit has its process killed, each failing
its job with the limit named; a cancelled sweep stops within a few seconds and its worker takes
the next job. Limits are set small through the environment of the service and workers."""

import time
from collections.abc import Iterator
from datetime import UTC, datetime
from pathlib import Path
from typing import Any

import httpx
import pytest
from fault_injection import Cluster, embedded_service, running_sweep_chunks, slow_sweep
from sqlalchemy import func, select
from support import load_example, wait_for, wait_for_job

from gearvib.jobs.store import JobStore, chunks

SOFT = {"GEARVIB_TASK_SOFT_TIME_LIMIT_S": "3", "GEARVIB_TASK_HARD_TIME_LIMIT_S": "60"}
HARD = {"GEARVIB_TASK_SOFT_TIME_LIMIT_S": "12", "GEARVIB_TASK_HARD_TIME_LIMIT_S": "15"}
"""The soft limit well above the closed-form chunk (under 1 s on a free core, several seconds
when a fresh process compiles it on a loaded machine), so that only the stuck chunk reaches it."""
BROKER = {"GEARVIB_BROKER_VISIBILITY_TIMEOUT_S": "90", **SOFT}
LONG_SWEEP = slow_sweep(150)
"""150 frequencies per sweep chunk: about 30 s on a free core, far past every limit here."""
STUCK_SWEEP = slow_sweep(4, periods=100_000)
"""Each frequency one call of compiled code lasting about 20 s (longer on a loaded core), past
the hard limit: the soft limit's signal is handled only when it returns, so the hard limit has
to kill the process. Its closed-form chunk skips the separation check (numerical integrations
that would otherwise reach the soft limit on a loaded machine)."""
STUCK_SWEEP["options"]["separation_check_points"] = 0


LATE_MARGIN_S = 5.0
"""How late a limit may end its job: the soft limit's exception is raised at the chunk's next
progress report (one frequency, about 0.2 s on a free core, 1 s with the core shared five ways),
the pool checks hard limits about once a second, and the parent then writes the failure."""
EARLY_MARGIN_S = 0.5
"""The chunk's start is stored just after its process picked it up: the limit's clock may run a
little before it."""


def first_chunk_start(store: JobStore, job_id: str) -> datetime:
    """When the first chunk of ``job_id`` to start was started (UTC): the chunk that reaches a
    limit first started then or later, so the job cannot fail at a limit sooner after it."""
    with store.engine.connect() as connection:
        started = connection.execute(
            select(func.min(chunks.c.started_at)).where(chunks.c.job_id == job_id)
        ).scalar_one()
    assert started is not None, "no chunk of the job ever started"
    return started if started.tzinfo else started.replace(tzinfo=UTC)


def assert_fails_at_limit(
    client: httpx.Client, store: JobStore, spec: dict[str, Any], words: str, limit_s: float
) -> float:
    """Run ``spec``, expect it failed with ``words`` in its error no earlier than ``limit_s``
    and at most ``LATE_MARGIN_S`` later after its first chunk started; returns that time."""
    job = client.post("/api/v1/jobs", json=spec).json()
    final = wait_for_job(client, job["id"], 90)
    assert final["status"] == "failed", final
    assert words in final["error"], final["error"]
    ended = datetime.fromisoformat(final["finished_at"])
    elapsed = (ended - first_chunk_start(store, job["id"])).total_seconds()
    assert limit_s - EARLY_MARGIN_S <= elapsed <= limit_s + LATE_MARGIN_S, (
        f"the {limit_s:g} s limit ended the job {elapsed:.2f} s after its chunk started"
    )
    return elapsed


def assert_cancel_frees_the_worker(client: httpx.Client, store: JobStore) -> None:
    """Cancel a running sweep on a one-process runner; the next job must start promptly."""
    job = client.post("/api/v1/jobs", json=LONG_SWEEP).json()
    wait_for(lambda: running_sweep_chunks(store, job["id"]), 60)
    cancelled_at = time.time()
    assert client.post(f"/api/v1/jobs/{job['id']}/cancel").json()["status"] == "cancelled"
    after = client.post(
        "/api/v1/jobs", json=load_example("geometry--table2.1-unmodified-spur") | {"force": True}
    )
    final = wait_for_job(client, after.json()["id"], 60)
    assert final["status"] == "succeeded"
    latency = datetime.fromisoformat(final["started_at"]).timestamp() - cancelled_at
    print(f"cancel → the next job started on the freed worker after {latency:.2f} s")
    assert latency < 10
    assert client.get(f"/api/v1/jobs/{job['id']}").json()["status"] == "cancelled"


SOFT_CASE = (
    SOFT,
    LONG_SWEEP,
    "exceeded the time limit of 3 s (GEARVIB_TASK_SOFT_TIME_LIMIT_S)",
    3.0,
)
HARD_CASE = (
    HARD,
    STUCK_SWEEP,
    "exceeded the hard time limit of 15 s (GEARVIB_TASK_HARD_TIME_LIMIT_S)",
    15.0,
)


@pytest.mark.parametrize(
    ("limits", "spec", "words", "limit_s"), [SOFT_CASE, HARD_CASE], ids=["soft", "hard"]
)
def test_embedded_time_limits(
    tmp_path: Path, limits: dict[str, str], spec: dict[str, Any], words: str, limit_s: float
) -> None:
    with (
        embedded_service(tmp_path, 2, **limits) as (service, store),
        httpx.Client(base_url=service.url, timeout=30) as client,
    ):
        runtime = assert_fails_at_limit(client, store, spec, words, limit_s)
        print(f"embedded: failed {runtime:.2f} s after its chunk started: {words}")
        again = client.post("/api/v1/jobs", json=load_example("geometry--table2.1-unmodified-spur"))
        assert wait_for_job(client, again.json()["id"])["status"] == "succeeded"


def test_embedded_cancel_stops_the_sweep_and_frees_the_worker(tmp_path: Path) -> None:
    with (
        embedded_service(tmp_path, 1) as (service, store),
        httpx.Client(base_url=service.url, timeout=30) as client,
    ):
        assert_cancel_frees_the_worker(client, store)


@pytest.fixture
def cluster(tmp_path: Path, postgres_url: str) -> Iterator[Cluster]:
    with Cluster(tmp_path, postgres_url, BROKER) as running:
        yield running


def test_celery_time_limits(cluster: Cluster) -> None:
    with httpx.Client(base_url=cluster.service.url, timeout=30) as client:
        for name, (limits, spec, words, limit_s) in (("soft", SOFT_CASE), ("hard", HARD_CASE)):
            node = cluster.worker(name, **limits)
            runtime = assert_fails_at_limit(client, cluster.store, spec, words, limit_s)
            print(f"celery: failed {runtime:.2f} s after its chunk started: {words}")
            node.stop()


def test_celery_cancel_stops_the_sweep_and_frees_the_worker(cluster: Cluster) -> None:
    cluster.worker("one", GEARVIB_TASK_SOFT_TIME_LIMIT_S="50")
    with httpx.Client(base_url=cluster.service.url, timeout=30) as client:
        assert_cancel_frees_the_worker(client, cluster.store)
