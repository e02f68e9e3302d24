"""Job runtime limits and cancellation on both runners, against real processes: a chunk past
the soft time limit is interrupted, one past the hard limit has its process killed, each failing
its job with the limit named; a cancelled sweep stops within a few seconds and its worker takes
the next job. Limits are set small through the environment of the service and workers."""

import time
from collections.abc import Iterator
from datetime import datetime
from pathlib import Path
from typing import Any

import httpx
import pytest
from fault_injection import Cluster, embedded_service, running_sweep_chunks, slow_sweep
from support import load_example, wait_for, wait_for_job

from gearvib.jobs.store import JobStore

SOFT = {"GEARVIB_TASK_SOFT_TIME_LIMIT_S": "3", "GEARVIB_TASK_HARD_TIME_LIMIT_S": "60"}
HARD = {"GEARVIB_TASK_SOFT_TIME_LIMIT_S": "5", "GEARVIB_TASK_HARD_TIME_LIMIT_S": "7"}
BROKER = {"GEARVIB_BROKER_VISIBILITY_TIMEOUT_S": "90", **SOFT}
LONG_SWEEP = slow_sweep(150)
"""150 frequencies per sweep chunk: about 30 s on a free core, far past every limit here."""
STUCK_SWEEP = slow_sweep(4, periods=100_000)
"""Each frequency one call of compiled code lasting about 20 s: the soft limit's signal is
handled only when it returns, so the hard limit has to kill the process."""


def seconds(start: str, end: str) -> float:
    return (datetime.fromisoformat(end) - datetime.fromisoformat(start)).total_seconds()


def assert_fails_at_limit(client: httpx.Client, spec: dict[str, Any], words: str) -> float:
    """Run ``spec``, expect it failed with ``words`` in its error; returns its runtime, s."""
    job = client.post("/api/v1/jobs", json=spec).json()
    final = wait_for_job(client, job["id"], 90)
    assert final["status"] == "failed", final
    assert words in final["error"], final["error"]
    return seconds(final["started_at"], final["finished_at"])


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


SOFT_CASE = (SOFT, LONG_SWEEP, "exceeded the time limit of 3 s (GEARVIB_TASK_SOFT_TIME_LIMIT_S)")
HARD_CASE = (
    HARD,
    STUCK_SWEEP,
    "exceeded the hard time limit of 7 s (GEARVIB_TASK_HARD_TIME_LIMIT_S)",
)


@pytest.mark.parametrize(("limits", "spec", "words"), [SOFT_CASE, HARD_CASE], ids=["soft", "hard"])
def test_embedded_time_limits(
    tmp_path: Path, limits: dict[str, str], spec: dict[str, Any], words: str
) -> None:
    with (
        embedded_service(tmp_path, 2, **limits) as (service, _),
        httpx.Client(base_url=service.url, timeout=30) as client,
    ):
        runtime = assert_fails_at_limit(client, spec, words)
        print(f"embedded: failed {runtime:.2f} s after it started: {words}")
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
        for name, (limits, spec, words) in (("soft", SOFT_CASE), ("hard", HARD_CASE)):
            node = cluster.worker(name, **limits)
            print(
                f"celery: failed {assert_fails_at_limit(client, spec, words):.2f} "
                f"s after it started: {words}"
            )
            node.stop()


def test_celery_cancel_stops_the_sweep_and_frees_the_worker(cluster: Cluster) -> None:
    cluster.worker("one", GEARVIB_TASK_SOFT_TIME_LIMIT_S="50")
    with httpx.Client(base_url=cluster.service.url, timeout=30) as client:
        assert_cancel_frees_the_worker(client, cluster.store)
