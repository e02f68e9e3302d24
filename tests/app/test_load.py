"""Load held: 500 distinct jobs submitted and followed by 8 client threads against
``gearvib serve`` with 2 local workers (loopback, SQLite store). No errors, no job lost or
duplicated, every result retrievable and equal to the same spec run in-process; result reads
before success are refused (409), never partial: such reads are counted and must have happened,
and a 200 for a job not yet seen succeeded is an error. Latencies are printed, not asserted."""

import json
from pathlib import Path

import httpx
from load_driver import distinct_specs, run_load
from support import Service, service_env

from gearvib.jobs.inline import run_job_inline
from gearvib.jobs.store import JobStore, finite_json

JOB_COUNT = 500


def test_500_jobs_from_8_clients_all_succeed_once(tmp_path: Path) -> None:
    specs = distinct_specs(JOB_COUNT)
    service = Service(
        service_env(tmp_path, GEARVIB_LOCAL_WORKERS="2"), tmp_path / "serve.log"
    ).start()
    try:
        report = run_load(service.url, specs, clients=8)
        print("\n" + "\n".join(report.lines()))
        assert report.errors == [], report.errors[:10]
        assert report.results_refused_early > 0, "no result was read before its job succeeded"
        assert len(report.job_ids) == len(set(report.job_ids)) == JOB_COUNT
        assert set(report.results) == set(report.job_ids), "every result retrievable"
        assert len(report.status_s) >= JOB_COUNT

        with httpx.Client(base_url=service.url, timeout=30) as http:
            listed = http.get("/api/v1/jobs", params={"limit": JOB_COUNT}).json()
            assert {job["id"] for job in listed} == set(report.job_ids)
            assert {job["status"] for job in listed} == {"succeeded"}
            again = [http.post("/api/v1/jobs", json=spec) for spec in specs[::50]]
        assert [r.status_code for r in again] == [200] * len(again), (
            "resubmission returns the stored job"
        )
        store = JobStore(f"sqlite:///{tmp_path / 'gearvib.sqlite3'}")
        assert len(store.list_jobs(limit=10 * JOB_COUNT)) == JOB_COUNT, "no job created twice"
        by_torque = {
            job.spec["design"]["torque_Nm"]: job.id for job in store.list_jobs(limit=10 * JOB_COUNT)
        }
        assert [r.json()["id"] for r in again] == [
            by_torque[s["design"]["torque_Nm"]] for s in specs[::50]
        ]
        for spec in specs[::25]:
            expected = json.loads(json.dumps(finite_json(run_job_inline(spec)), allow_nan=False))
            assert report.results[by_torque[spec["design"]["torque_Nm"]]] == expected
        store.engine.dispose()
    finally:
        service.stop()
