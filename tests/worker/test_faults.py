"""Faults against real processes: worker processes and whole Celery worker nodes killed with
SIGKILL mid-chunk, a chunk that loses its worker every time, the broker stopped and restarted
under queued and running jobs and a job submitted while it is down, the embedded runner's
process killed while other jobs run.

The distributed tests run a private redis-server (append-only, so that queued messages survive
its restart) and a fresh PostgreSQL database; the machine's Redis is never touched."""

import time
from collections.abc import Iterator
from pathlib import Path

import httpx
import pytest
from fault_injection import (
    Cluster,
    attempts,
    busiest,
    chunk_processes,
    chunk_states,
    embedded_service,
    finished_job,
    kill,
    running_sweep_chunks,
    slow_sweep,
)
from support import Service, load_example, wait_for, wait_for_job

from gearvib.analyses import REGISTRY
from gearvib.jobs.execution import execute_chunk
from gearvib.jobs.spec import parse_spec, spec_hash
from gearvib.jobs.store import JobStore

VISIBILITY_S = 24
"""The broker's visibility timeout in these tests: a chunk lost with its node is handed out
again after it (plus at most ``VISIBILITY_S // 4`` for the sweep). The time limits stay under
it, and the chunks run here (at most 6 frequencies, about 1.2 s on a free core) stay under the
soft limit with the machine loaded tenfold."""
LIMITS = {
    "GEARVIB_BROKER_VISIBILITY_TIMEOUT_S": str(VISIBILITY_S),
    "GEARVIB_TASK_SOFT_TIME_LIMIT_S": "18",
    "GEARVIB_TASK_HARD_TIME_LIMIT_S": "21",
}
PICKUP_S = 30.0
"""Bound on how long a worker takes to start a chunk handed to it again (a replacement pool
process spawned and importing, the message read, the chunk's start written) with the machine
loaded."""
ANSWER_S = 5.0
"""Bound on an API answer while the broker is down (it must not wait on the broker)."""
OUTAGE_S = 3
"""How long the broker stays down (the fault itself, not a wait for a condition)."""


# embedded runner ---------------------------------------------------------------------------
@pytest.fixture
def embedded(tmp_path: Path) -> Iterator[tuple[Service, JobStore]]:
    """An embedded service with three worker processes: the two sweep chunks of a long job
    and one of a short job submitted after it run at the same time."""
    with embedded_service(tmp_path, 3) as running:
        yield running


@pytest.fixture
def embedded_single(tmp_path: Path) -> Iterator[tuple[Service, JobStore]]:
    """An embedded service with one worker process: the process running a chunk is known."""
    with embedded_service(tmp_path, 1) as running:
        yield running


def test_embedded_process_killed_mid_chunk_spares_the_other_job(
    embedded: tuple[Service, JobStore],
) -> None:
    service, store = embedded
    assert service.process is not None
    with httpx.Client(base_url=service.url, timeout=30) as client:
        first = client.post("/api/v1/jobs", json=slow_sweep(14)).json()
        second = client.post("/api/v1/jobs", json=slow_sweep(6)).json()
        wait_for(
            lambda: (
                running_sweep_chunks(store, first["id"])
                and running_sweep_chunks(store, second["id"])
            ),
            60,
        )
        kill(busiest(chunk_processes(service.process.pid)))
        assert client.get("/health").status_code == 200, "the service survives its worker process"
        finals = [wait_for_job(client, job["id"]) for job in (first, second)]
        assert [final["status"] for final in finals] == ["succeeded", "succeeded"], finals
        tries = sorted([attempts(store, first["id"]), attempts(store, second["id"])], key=max)
        assert tries[0] == [1, 1, 1], "the other job ran undisturbed"
        assert sorted(tries[1]) == [1, 1, 2], "the killed chunk ran again"
        for job in (first, second):
            result = client.get(f"/api/v1/jobs/{job['id']}/result").json()
            assert len(result["numerical"]) > 0
        assert len(chunk_processes(service.process.pid)) == 3, "the killed process was replaced"


def test_embedded_chunk_losing_its_process_every_time_fails_its_job(
    embedded_single: tuple[Service, JobStore],
) -> None:
    service, store = embedded_single
    assert service.process is not None
    with httpx.Client(base_url=service.url, timeout=30) as client:
        job = client.post("/api/v1/jobs", json=slow_sweep(60)).json()
        for attempt in (1, 2, 3):
            wait_for(
                lambda a=attempt: (
                    attempts(store, job["id"])[1] == a
                    and chunk_states(store, job["id"])[1] == "running"
                ),
                60,
            )
            (process,) = chunk_processes(service.process.pid)
            kill(process)
        final = wait_for_job(client, job["id"])
        assert final["status"] == "failed"
        assert (
            "chunk" in final["error"]
            and "was lost with its worker process 3 times" in final["error"]
        )
        assert "GEARVIB_MAX_CHUNK_ATTEMPTS=3" in final["error"]
        assert "running" not in chunk_states(store, job["id"]), "no chunk is left running"
        after = client.post(
            "/api/v1/jobs",
            json=load_example("geometry--table2.1-unmodified-spur") | {"force": True},
        )
        assert wait_for_job(client, after.json()["id"])["status"] == "succeeded"


# Celery workers ----------------------------------------------------------------------------
@pytest.fixture
def cluster(tmp_path: Path, postgres_url: str) -> Iterator[Cluster]:
    with Cluster(tmp_path, postgres_url, LIMITS) as running:
        yield running


def test_celery_pool_process_killed_mid_chunk_is_redelivered(cluster: Cluster) -> None:
    node = cluster.worker("one")
    with httpx.Client(base_url=cluster.service.url, timeout=30) as client:
        job = client.post("/api/v1/jobs", json=slow_sweep(6)).json()
        wait_for(lambda: running_sweep_chunks(cluster.store, job["id"]), 60, cluster.log)
        (lost,) = running_sweep_chunks(cluster.store, job["id"])
        (process,) = node.pool()
        kill(process)
        killed = time.monotonic()
        wait_for(lambda: attempts(cluster.store, job["id"])[lost] == 2, 30, cluster.log)
        delay = time.monotonic() - killed
        print(f"pool process killed: chunk {lost} restarted after {delay:.2f} s")
        assert delay <= PICKUP_S, "a chunk lost with its pool process is redelivered at once"
        final = wait_for_job(client, job["id"])
        assert final["status"] == "succeeded", final
        assert attempts(cluster.store, job["id"]) == [2 if i == lost else 1 for i in range(3)]
        assert process not in node.pool(), "the pool replaced the killed process"
        assert len(client.get(f"/api/v1/jobs/{job['id']}/result").json()["numerical"]) > 0


def test_celery_chunk_losing_its_process_every_time_fails_its_job(cluster: Cluster) -> None:
    node = cluster.worker("one")
    with httpx.Client(base_url=cluster.service.url, timeout=30) as client:
        job = client.post("/api/v1/jobs", json=slow_sweep(40)).json()
        killed: set[tuple[int, int]] = set()
        deadline = time.monotonic() + 120
        while client.get(f"/api/v1/jobs/{job['id']}").json()["status"] in ("queued", "running"):
            assert time.monotonic() < deadline, "the job never ended"
            tries = attempts(cluster.store, job["id"])
            for idx in running_sweep_chunks(cluster.store, job["id"]):
                if (idx, tries[idx]) not in killed:
                    killed.add((idx, tries[idx]))
                    for process in node.pool():
                        kill(process)
            time.sleep(0.1)
        final = client.get(f"/api/v1/jobs/{job['id']}").json()
        assert final["status"] == "failed", final
        assert (
            "was lost with its worker process 3 times (GEARVIB_MAX_CHUNK_ATTEMPTS=3)"
            in final["error"]
        )
        assert "running" not in chunk_states(cluster.store, job["id"]), "no chunk is left running"
        assert len(killed) >= 3


def test_celery_node_killed_mid_chunk_its_chunk_completes_on_the_other(cluster: Cluster) -> None:
    doomed = cluster.worker("one")
    cluster.worker("two")
    with httpx.Client(base_url=cluster.service.url, timeout=30) as client:
        job = client.post("/api/v1/jobs", json=slow_sweep(6, chunks_per_sweep=2)).json()
        wait_for(lambda: len(running_sweep_chunks(cluster.store, job["id"])) == 2, 60, cluster.log)
        doomed.kill_node()
        killed = time.monotonic()
        wait_for(lambda: 2 in attempts(cluster.store, job["id"]), VISIBILITY_S + 40, cluster.log)
        delay = time.monotonic() - killed
        print(f"node killed: its chunk restarted on the other node after {delay:.2f} s")
        assert delay <= VISIBILITY_S + VISIBILITY_S // 4 + PICKUP_S, (
            "the lost chunk is handed out again once the visibility timeout has passed"
        )
        final = wait_for_job(client, job["id"])
        assert final["status"] == "succeeded", final
        assert sorted(attempts(cluster.store, job["id"])) == [1, 1, 1, 1, 2]
        result = client.get(f"/api/v1/jobs/{job['id']}/result").json()
        assert len(result["numerical"]) > 0
    assert cluster.health()["broker"]["workers"] == 1


def test_broker_stopped_and_restarted_under_queued_and_running_jobs(cluster: Cluster) -> None:
    cluster.worker("one", concurrency=2)
    with httpx.Client(base_url=cluster.service.url, timeout=30) as client:
        done, before = finished_job(client)
        busy = client.post("/api/v1/jobs", json=slow_sweep(5, chunks_per_sweep=3)).json()
        wait_for(lambda: len(running_sweep_chunks(cluster.store, busy["id"])) == 2, 60, cluster.log)
        queued = cluster.redis.queued()
        assert queued > 0, "some chunks are still queued in the broker"
        cluster.redis.stop()
        start = time.monotonic()
        health = client.get("/health")
        answered = time.monotonic() - start
        print(f"broker down: /health answered {health.status_code} in {answered:.2f} s")
        assert answered <= ANSWER_S
        assert health.status_code == 503
        assert health.json()["status"] == "degraded" and health.json()["broker"]["ok"] is False
        start = time.monotonic()
        deferred = client.post(
            "/api/v1/jobs", json=load_example("geometry--table2.1-unmodified-spur")
        )
        answered = time.monotonic() - start
        print(f"broker down: POST /jobs answered {deferred.status_code} in {answered:.2f} s")
        assert answered <= ANSWER_S
        assert deferred.status_code == 202, "accepted while the broker is down"
        status = deferred.json()
        assert status["status"] == "queued" and "broker is unavailable" in status["message"]
        assert client.get(f"/api/v1/jobs/{done}/result").text == before
        time.sleep(OUTAGE_S)
        cluster.redis.start()
        back = time.monotonic()
        final = wait_for_job(client, busy["id"], 120)
        assert final["status"] == "succeeded", final
        print(f"broker back: the job with {queued} chunks queued during the outage succeeded")
        assert len(client.get(f"/api/v1/jobs/{busy['id']}/result").json()["numerical"]) > 0
        late = wait_for_job(client, status["id"], 120)
        assert late["status"] == "succeeded", late
        print(f"the job submitted during the outage ran {time.monotonic() - back:.1f} s after")
        assert late["message"] != status["message"], "its message no longer says it waits"
        wait_for(lambda: client.get("/health").status_code == 200, 30)
        assert client.get(f"/api/v1/jobs/{done}/result").text == before


def test_a_job_left_assembling_by_a_dead_process_is_assembled_by_the_retry(tmp_path: Path) -> None:
    """The process that finished the last chunk died while assembling: the chunk's retry (a
    redelivered task, a requeued embedded chunk) assembles the job instead of leaving it running."""
    store = JobStore(f"sqlite:///{tmp_path / 'jobs.sqlite3'}")
    spec = parse_spec(load_example("geometry--table2.1-unmodified-spur"))
    analysis = REGISTRY[spec.analysis]
    descriptors = analysis.plan(spec.design, spec.options)
    job = store.create_job(
        spec.analysis, spec.model_dump(mode="json"), spec_hash(spec), descriptors
    )
    store.start_chunk(job.id, 0)
    output = analysis.run_chunk(
        spec.design, spec.options, store.chunk_descriptor(job.id, 0), lambda *_: None
    )
    assert store.complete_chunk(job.id, 0, output) and store.claim_assembly(job.id)
    execute_chunk(store, job.id, 0)
    assert store.get_job(job.id).status == "succeeded"
    assert store.job_result(job.id)["contact_ratio_transverse"] > 1.4
    assert attempts(store, job.id) == [1], "the finished chunk did not run again"
