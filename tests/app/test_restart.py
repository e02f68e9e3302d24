"""Jobs and results survive a restart of the API process: the embedded service (SQLite) resumes
unfinished jobs, stopped mid-chunk or left queued; the distributed service (PostgreSQL) is
restarted while its Celery workers go on with a job."""

from collections.abc import Iterator
from pathlib import Path

import httpx
import pytest
from fault_injection import (
    Cluster,
    attempts,
    embedded_service,
    finished_job,
    running_sweep_chunks,
    slow_sweep,
)
from support import Service, load_example, service_env, wait_for, wait_for_job

from gearvib.jobs.spec import parse_spec, spec_hash
from gearvib.jobs.store import JobStore


def test_jobs_survive_a_restart_and_queued_jobs_resume(tmp_path: Path) -> None:
    env = service_env(tmp_path)
    first = Service(env, tmp_path / "serve.log").start()
    try:
        with httpx.Client(base_url=first.url, timeout=30) as client:
            design_id = client.post(
                "/api/v1/designs", json=load_example("geometry--table5.1-p4")["design"]
            ).json()["id"]
            job = client.post(
                "/api/v1/jobs", json=load_example("geometry--table2.1-modified-helical")
            ).json()
            assert wait_for_job(client, job["id"])["status"] == "succeeded"
    finally:
        first.stop()
    store = JobStore(f"sqlite:///{tmp_path / 'gearvib.sqlite3'}")
    spec = parse_spec(load_example("geometry--table2.1-unmodified-spur"))
    orphan = store.create_job("geometry", spec.model_dump(mode="json"), spec_hash(spec), [{}])
    second = Service(env, tmp_path / "serve.log").start()
    try:
        with httpx.Client(base_url=second.url, timeout=30) as client:
            assert client.get(f"/api/v1/jobs/{job['id']}").json()["status"] == "succeeded"
            assert (
                client.get(f"/api/v1/jobs/{job['id']}/result").json()["contact_ratio_transverse"]
                > 1.4
            )
            assert client.get(f"/api/v1/designs/{design_id}").status_code == 200
            assert wait_for_job(client, orphan.id)["status"] == "succeeded", (
                "a job left queued resumes"
            )
    finally:
        second.stop()


def test_embedded_service_restarted_mid_job_resumes_the_job(tmp_path: Path) -> None:
    with (
        embedded_service(tmp_path, 1) as (service, store),
        httpx.Client(base_url=service.url, timeout=30) as client,
    ):
        job = client.post("/api/v1/jobs", json=slow_sweep(6)).json()
        wait_for(lambda: running_sweep_chunks(store, job["id"]), 60, service.log)
    assert store.get_job(job["id"]).status == "running", "stopped mid-job"
    with (
        embedded_service(tmp_path, 1) as (service, _),
        httpx.Client(base_url=service.url, timeout=30) as client,
    ):
        final = wait_for_job(client, job["id"])
        assert final["status"] == "succeeded", final
        assert max(attempts(store, job["id"])) == 2, "the interrupted chunk ran again"
        assert len(client.get(f"/api/v1/jobs/{job['id']}/result").json()["numerical"]) > 0


@pytest.fixture
def cluster(tmp_path: Path, postgres_url: str) -> Iterator[Cluster]:
    limits = {
        "GEARVIB_BROKER_VISIBILITY_TIMEOUT_S": "60",
        "GEARVIB_TASK_SOFT_TIME_LIMIT_S": "40",
        "GEARVIB_TASK_HARD_TIME_LIMIT_S": "50",
    }
    with Cluster(tmp_path, postgres_url, limits) as running:
        yield running


def test_distributed_service_restarted_while_workers_run(cluster: Cluster) -> None:
    cluster.worker("one", concurrency=2)
    with httpx.Client(base_url=cluster.service.url, timeout=30) as client:
        done, before = finished_job(client)
        job = client.post("/api/v1/jobs", json=slow_sweep(6, chunks_per_sweep=2)).json()
        wait_for(lambda: running_sweep_chunks(cluster.store, job["id"]), 60, cluster.log)
    cluster.service.stop()
    wait_for(lambda: cluster.store.get_job(job["id"]).status == "succeeded", 120, cluster.log)
    cluster.service = Service(cluster.env, cluster.data / "serve.log").start()
    with httpx.Client(base_url=cluster.service.url, timeout=30) as client:
        assert client.get(f"/api/v1/jobs/{job['id']}").json()["status"] == "succeeded"
        assert len(client.get(f"/api/v1/jobs/{job['id']}/result").json()["numerical"]) > 0
        assert client.get(f"/api/v1/jobs/{done}/result").text == before
        again = client.post(
            "/api/v1/jobs", json=load_example("geometry--table2.1-unmodified-spur")
        ).json()
        assert wait_for_job(client, again["id"])["status"] == "succeeded"
