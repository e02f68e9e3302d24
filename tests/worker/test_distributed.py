"""The distributed path: a real ``gearvib worker`` (Celery) on a private redis-server, the job
store on a fresh PostgreSQL database, a multi-chunk job end to end through the API, and a cancel
that stops the chunks the worker is computing."""

import time
from collections.abc import Iterator
from pathlib import Path

import httpx
import pytest
from fault_injection import Cluster, Worker, cpu_ticks, running_sweep_chunks, slow_sweep
from sqlalchemy import select
from support import load_example, wait_for, wait_for_job

from gearvib.jobs.store import JobStore, chunks

SWEEP_POINTS = 24
STOP_S = 15.0
"""Bound on how long a chunk computes after its job was cancelled: it stops at its next
progress report (one frequency, about 0.2 s on a free core; far less than this when loaded)."""
IDLE_TICKS = 5
"""CPU clock ticks (1/100 s) the worker's pool processes may use over a 1 s window and count as
idle (a heartbeat, a broker poll)."""


@pytest.fixture
def distributed(tmp_path: Path, postgres_url: str) -> Iterator[tuple[Cluster, Worker]]:
    """A service and one two-process Celery worker on a private redis-server and PostgreSQL."""
    with Cluster(tmp_path, postgres_url, {}) as cluster:
        yield cluster, cluster.worker("test", concurrency=2)


def sweep_spec() -> dict:
    """A planetary-modes sweep of the sun bearing stiffness: one chunk per value."""
    design = load_example("planetary-modes--table5.1-p4")["design"]
    values = [float(v) for v in range(1, SWEEP_POINTS + 1)]
    return {
        "analysis": "planetary-modes",
        "design": design,
        "options": {
            "sweep": {
                "parameter": "sun.bearings.0.k_radial_N_per_m",
                "values": [v * 1e8 for v in values],
            }
        },
        "force": True,
    }


def test_multi_chunk_job_runs_on_celery_workers(distributed: tuple[Cluster, Worker]) -> None:
    cluster, _ = distributed
    with httpx.Client(base_url=cluster.service.url, timeout=30) as client:
        health = client.get("/api/v1/health").json()
        assert health["broker"]["mode"] == "celery" and health["job_store"]["url"].startswith(
            "postgresql"
        )
        job = client.post("/api/v1/jobs", json=sweep_spec()).json()
        assert job["chunk_count"] == SWEEP_POINTS
        seen = []
        deadline = time.monotonic() + 300
        while time.monotonic() < deadline:
            status = client.get(f"/api/v1/jobs/{job['id']}").json()
            seen.append(status["progress"])
            if status["status"] in ("succeeded", "failed", "cancelled"):
                break
            time.sleep(0.02)
        assert status["status"] == "succeeded", status
        assert seen == sorted(seen), "progress never goes back"
        assert any(0 < p < 1 for p in seen), f"progress was never seen moving: {seen[:20]}"
        result = client.get(f"/api/v1/jobs/{job['id']}/result").json()
    assert len(result["sweep"]["points"]) == SWEEP_POINTS
    assert "gearvib.run_chunk" in cluster.log.read_text()


def chunk_progress(store: JobStore, job_id: str) -> list[tuple[str, float, str]]:
    """(status, progress, message) of each chunk of ``job_id``, in chunk order."""
    with store.engine.connect() as connection:
        rows = connection.execute(
            select(chunks.c.status, chunks.c.progress, chunks.c.message)
            .where(chunks.c.job_id == job_id)
            .order_by(chunks.c.idx)
        )
        return [(str(row.status), float(row.progress), str(row.message)) for row in rows]


def pool_ticks_over(node: Worker, window_s: float) -> int:
    """CPU clock ticks the node's pool processes used over ``window_s``."""
    pool = node.pool()
    before = sum(cpu_ticks(pid) for pid in pool)
    time.sleep(window_s)
    return sum(cpu_ticks(pid) for pid in pool) - before


def test_cancel_reaches_the_workers(distributed: tuple[Cluster, Worker]) -> None:
    """Cancel a job while both pool processes compute its sweep chunks (about 8 s each on a free
    core): within ``STOP_S`` the pool goes idle, the chunks' progress stops advancing, and the
    job stays cancelled with its sweep chunks never done."""
    cluster, node = distributed
    with httpx.Client(base_url=cluster.service.url, timeout=30) as client:
        spec = slow_sweep(40)
        spec["options"]["separation_check_points"] = 0  # a quick closed-form chunk frees a process
        job = client.post("/api/v1/jobs", json=spec).json()
        wait_for(lambda: len(running_sweep_chunks(cluster.store, job["id"])) == 2, 120, cluster.log)
        wait_for(lambda: pool_ticks_over(node, 1.0) > 3 * IDLE_TICKS, 30, cluster.log)
        cancelled = client.post(f"/api/v1/jobs/{job['id']}/cancel").json()
        assert cancelled["status"] == "cancelled", cancelled
        wait_for(lambda: pool_ticks_over(node, 1.0) <= IDLE_TICKS, STOP_S, cluster.log)
        stopped = chunk_progress(cluster.store, job["id"])
        assert pool_ticks_over(node, 2.0) <= 2 * IDLE_TICKS, "the pool computes again"
        assert chunk_progress(cluster.store, job["id"]) == stopped, "progress still advances"
        assert all(status != "done" for status, _, _ in stopped[1:]), stopped
        assert wait_for_job(client, job["id"])["status"] == "cancelled"
