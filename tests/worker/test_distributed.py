"""The distributed path: a real ``gearvib worker`` (Celery) on the machine's Redis, the job store
on the machine's PostgreSQL, a multi-chunk job end to end through the API."""

import subprocess
import sys
import time
import uuid
from collections.abc import Iterator
from pathlib import Path

import httpx
import pytest
import redis
from support import REDIS_URL, REPO, Service, load_example, service_env, wait_for, wait_for_job

SWEEP_POINTS = 24


@pytest.fixture
def distributed(tmp_path: Path, postgres_url: str) -> Iterator[tuple[Service, Path]]:
    """A service and one two-process Celery worker sharing a Redis database and PostgreSQL."""
    database = 10 + uuid.uuid4().int % 5
    broker = f"{REDIS_URL}/{database}"
    redis.Redis.from_url(broker).flushdb()
    env = service_env(tmp_path, GEARVIB_BROKER_URL=broker, GEARVIB_DATABASE_URL=postgres_url)
    log = tmp_path / "worker.log"
    worker = subprocess.Popen(
        [
            sys.executable,
            "-m",
            "gearvib",
            "worker",
            "--concurrency",
            "2",
            "--hostname",
            f"test-{database}@%h",
        ],
        env=env,
        stdout=log.open("ab"),
        stderr=subprocess.STDOUT,
        cwd=REPO,
    )
    service = Service(env, tmp_path / "serve.log").start()
    try:
        wait_for(
            lambda: httpx.get(f"{service.url}/health").json()["broker"].get("workers", 0) >= 1,
            60,
            log,
        )
        yield service, log
    finally:
        service.stop()
        worker.terminate()
        try:
            worker.wait(timeout=20)
        except subprocess.TimeoutExpired:
            worker.kill()
        redis.Redis.from_url(broker).flushdb()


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


def test_multi_chunk_job_runs_on_celery_workers(distributed: tuple[Service, Path]) -> None:
    service, log = distributed
    with httpx.Client(base_url=service.url, timeout=30) as client:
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
    assert "gearvib.run_chunk" in log.read_text()


def test_cancel_reaches_the_workers(distributed: tuple[Service, Path]) -> None:
    service, _ = distributed
    with httpx.Client(base_url=service.url, timeout=30) as client:
        job = client.post("/api/v1/jobs", json=sweep_spec()).json()
        cancelled = client.post(f"/api/v1/jobs/{job['id']}/cancel").json()
        assert cancelled["status"] in ("cancelled", "succeeded")
        final = wait_for_job(client, job["id"])
        assert final["status"] == cancelled["status"]
