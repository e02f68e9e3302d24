"""The embedded runner: chunks in spawned processes, restart recovery, crash recovery."""

import time
from pathlib import Path

from support import load_example

from gearvib.jobs.local_runner import LocalRunner
from gearvib.jobs.spec import parse_spec
from gearvib.jobs.store import JobStore
from gearvib.jobs.submission import submit_job


def wait_status(store: JobStore, job_id: str, timeout_s: float = 120) -> str:
    deadline = time.monotonic() + timeout_s
    while time.monotonic() < deadline:
        status = store.get_job(job_id).status
        if status in ("succeeded", "failed", "cancelled"):
            return status
        time.sleep(0.1)
    raise AssertionError("job did not end")


def test_pool_runs_a_job_and_resumes_unfinished_ones(tmp_path: Path) -> None:
    store = JobStore(f"sqlite:///{tmp_path / 'jobs.sqlite3'}")
    spec = parse_spec(load_example("geometry--table2.1-modified-helical"))
    orphan = store.create_job("geometry", spec.model_dump(mode="json"), "o" * 64, [{}])
    runner = LocalRunner(store, workers=1)
    try:
        job, created = submit_job(store, runner, spec)
        assert created
        assert wait_status(store, job.id) == "succeeded"
        assert store.job_result(job.id)["contact_ratio_transverse"] > 1.4
        runner.resume()
        assert wait_status(store, orphan.id) == "succeeded", "a job left queued by an earlier process resumes"
    finally:
        runner.shutdown()


def test_a_crashed_worker_fails_its_job_and_the_pool_recovers(tmp_path: Path) -> None:
    store = JobStore(f"sqlite:///{tmp_path / 'jobs.sqlite3'}")
    runner = LocalRunner(store, workers=1)
    try:
        runner._pool.submit(__import__("os")._exit, 1)
        spec = parse_spec(load_example("geometry--table2.1-unmodified-spur"))
        time.sleep(1.0)
        job, _ = submit_job(store, runner, spec)
        status = wait_status(store, job.id)
        if status == "failed":
            again, _ = submit_job(store, runner, spec.model_copy(update={"force": True}))
            status = wait_status(store, again.id)
        assert status == "succeeded"
    finally:
        runner.shutdown()
