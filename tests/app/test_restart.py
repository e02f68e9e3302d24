"""The embedded service keeps jobs and designs across a restart, and resumes unfinished jobs."""

from pathlib import Path

import httpx
from support import Service, load_example, service_env, wait_for_job

from gearvib.jobs.spec import parse_spec, spec_hash
from gearvib.jobs.store import JobStore


def test_jobs_survive_a_restart_and_queued_jobs_resume(tmp_path: Path) -> None:
    env = service_env(tmp_path)
    first = Service(env, tmp_path / "serve.log").start()
    try:
        with httpx.Client(base_url=first.url, timeout=30) as client:
            design_id = client.post("/api/v1/designs", json=load_example("geometry--table5.1-p4")["design"]).json()["id"]
            job = client.post("/api/v1/jobs", json=load_example("geometry--table2.1-modified-helical")).json()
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
            assert client.get(f"/api/v1/jobs/{job['id']}/result").json()["contact_ratio_transverse"] > 1.4
            assert client.get(f"/api/v1/designs/{design_id}").status_code == 200
            assert wait_for_job(client, orphan.id)["status"] == "succeeded", "a job left queued resumes"
    finally:
        second.stop()
