"""Leases on real Celery nodes (private redis-server, fresh PostgreSQL database): a node killed
mid-chunk costs its chunk at most the lease plus a sweep, whatever the time limits (here the
defaults: a 75-minute visibility timeout that would otherwise hold the chunk); SIGTERM lets the
running chunk finish; SIGQUIT hands it back at once to the other node; a node process that
dies on its own is started again by its supervisor."""

import os
import signal
import socket
import time
from collections.abc import Iterator
from pathlib import Path

import httpx
import pytest
from fault_injection import (
    Cluster,
    Worker,
    attempts,
    chunk_states,
    running_sweep_chunks,
    slow_sweep,
)
from sqlalchemy import select
from support import wait_for, wait_for_job

from gearvib.jobs.leases import SWEEP_INTERVAL_S
from gearvib.jobs.store import chunks

LEASE_S, HEARTBEAT_S = 8.0, 2.0
LEASES = {"GEARVIB_CHUNK_LEASE_S": str(LEASE_S), "GEARVIB_CHUNK_HEARTBEAT_S": str(HEARTBEAT_S)}
MARGIN_S = 4.0
"""Time allowed beyond the lease and one sweep for the broker round trip and a loaded machine."""


@pytest.fixture
def cluster(tmp_path: Path, postgres_url: str) -> Iterator[Cluster]:
    with Cluster(tmp_path, postgres_url, LEASES) as running:
        yield running


def held_by(cluster: Cluster, job_id: str, node: Worker) -> list[int]:
    """Running chunks of ``job_id`` whose lease a pool process of ``node`` holds."""
    prefix = f"{socket.gethostname()}:{node.node_pid()}/"
    with cluster.store.engine.connect() as connection:
        rows = connection.execute(
            select(chunks.c.idx).where(
                chunks.c.job_id == job_id,
                chunks.c.status == "running",
                chunks.c.lease_owner.startswith(prefix),
            )
        )
        return [int(row.idx) for row in rows]


def lost_counts(cluster: Cluster, job_id: str) -> list[int]:
    with cluster.store.engine.connect() as connection:
        rows = connection.execute(
            select(chunks.c.lost).where(chunks.c.job_id == job_id).order_by(chunks.c.idx)
        )
        return [int(row.lost) for row in rows]


def sweep_held_by(cluster: Cluster, job_id: str, node: Worker) -> list[int]:
    """The numerical sweep bands (chunks after the first) of ``job_id`` that ``node`` runs."""
    return [idx for idx in held_by(cluster, job_id, node) if idx > 0]


def test_node_killed_mid_chunk_costs_at_most_the_lease(cluster: Cluster) -> None:
    """The killed node runs one sweep band; the other node, started after, runs the other band
    and has a free process for the lost one."""
    doomed = cluster.worker("one")
    with httpx.Client(base_url=cluster.service.url, timeout=30) as client:
        job = client.post("/api/v1/jobs", json=slow_sweep(8, periods=6000)).json()
        wait_for(lambda: sweep_held_by(cluster, job["id"], doomed), 120, cluster.log)
        (lost,) = sweep_held_by(cluster, job["id"], doomed)
        cluster.worker("two", concurrency=2)
        wait_for(lambda: len(running_sweep_chunks(cluster.store, job["id"])) == 2, 120)
        doomed.kill_node()
        killed = time.monotonic()
        wait_for(lambda: attempts(cluster.store, job["id"])[lost] == 2, 60, cluster.log)
        recovery = time.monotonic() - killed
        print(f"node killed: chunk {lost} restarted after {recovery:.1f} s (lease {LEASE_S} s)")
        assert recovery <= LEASE_S + SWEEP_INTERVAL_S + MARGIN_S
        final = wait_for_job(client, job["id"], 300)
        assert final["status"] == "succeeded", final
        assert attempts(cluster.store, job["id"]) == [2 if i == lost else 1 for i in range(3)]
        assert lost_counts(cluster, job["id"]) == [1 if i == lost else 0 for i in range(3)]
        assert len(client.get(f"/api/v1/jobs/{job['id']}/result").json()["numerical"]) > 0
        metrics = client.get("/metrics").text
    assert "gearvib_chunks_lost_total 1.0" in metrics
    wait_for(
        lambda: "gearvib_workers_live 1.0" in httpx.get(f"{cluster.service.url}/metrics").text,
        LEASE_S + 10,
    )


def test_sigterm_lets_the_running_chunk_finish_and_sigquit_hands_it_back(cluster: Cluster) -> None:
    first = cluster.worker("one")
    second = cluster.worker("two")
    with httpx.Client(base_url=cluster.service.url, timeout=30) as client:
        job = client.post("/api/v1/jobs", json=slow_sweep(3, chunks_per_sweep=2)).json()
        wait_for(lambda: sweep_held_by(cluster, job["id"], first), 120, cluster.log)
        (finishing,) = sweep_held_by(cluster, job["id"], first)
        first.process.send_signal(signal.SIGTERM)
        first.process.wait(timeout=180)
        assert chunk_states(cluster.store, job["id"])[finishing] == "done", "finished, not dropped"
        assert attempts(cluster.store, job["id"])[finishing] == 1
        assert wait_for_job(client, job["id"], 300)["status"] == "succeeded"
        assert attempts(cluster.store, job["id"]) == [1] * 5, "nothing ran twice"

        long = client.post("/api/v1/jobs", json=slow_sweep(40)).json()
        wait_for(lambda: sweep_held_by(cluster, long["id"], second), 120, cluster.log)
        (handed,) = sweep_held_by(cluster, long["id"], second)
        third = cluster.worker("three", concurrency=2)
        second.process.send_signal(signal.SIGQUIT)
        stopped = time.monotonic()
        second.process.wait(timeout=60)
        wait_for(lambda: handed in held_by(cluster, long["id"], third), 60, cluster.log)
        moved = time.monotonic() - stopped
        print(f"SIGQUIT: chunk {handed} running on another node {moved:.1f} s later")
        assert attempts(cluster.store, long["id"])[handed] == 2
        assert lost_counts(cluster, long["id"])[handed] == 0, "handed back, not lost"
        client.post(f"/api/v1/jobs/{long['id']}/cancel")
    assert not running_sweep_chunks(cluster.store, long["id"])


def test_a_node_process_that_dies_on_its_own_is_started_again(cluster: Cluster) -> None:
    """``gearvib worker`` supervises its Celery node (gearvib.cli.supervisor): the node process
    killed alone — as the out-of-memory killer would, or as Celery's "Unrecoverable error" on a
    dropped broker connection ends it — is replaced, its chunk comes back through its lease, and
    the new node runs the next jobs."""
    node = cluster.worker("one", concurrency=1)
    first, pool = node.node_pid(), node.pool()
    assert first is not None and len(pool) == 1
    with httpx.Client(base_url=cluster.service.url, timeout=30) as client:
        job = client.post("/api/v1/jobs", json=slow_sweep(4, periods=3000)).json()
        wait_for(lambda: sweep_held_by(cluster, job["id"], node), 120, cluster.log)
        (lost,) = sweep_held_by(cluster, job["id"], node)
        os.kill(first, signal.SIGKILL)
        killed = time.monotonic()
        wait_for(lambda: node.node_pid() not in (None, first) and len(node.pool()) == 1, 60)
        replaced = time.monotonic() - killed
        print(f"node process killed: a new one with its pool after {replaced:.1f} s")
        wait_for(lambda: not any(Path(f"/proc/{pid}").exists() for pid in pool), 60, cluster.log)
        final = wait_for_job(client, job["id"], 300)
        assert final["status"] == "succeeded", final
        assert attempts(cluster.store, job["id"])[lost] == 2, "the lost chunk ran again"
    assert node.process.poll() is None, "the supervisor still runs"
