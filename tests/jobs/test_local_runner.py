"""The embedded runner: chunks in spawned processes, restart recovery, crash recovery."""

import os
import time
from pathlib import Path

from fault_injection import chunk_processes, embedded_service, kill, niceness
from support import load_example, wait_for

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
        assert wait_status(store, orphan.id) == "succeeded", (
            "a job left queued by an earlier process resumes"
        )
    finally:
        runner.shutdown()


def test_a_killed_worker_process_is_replaced(tmp_path: Path) -> None:
    store = JobStore(f"sqlite:///{tmp_path / 'jobs.sqlite3'}")
    runner = LocalRunner(store, workers=1)
    try:
        wait_for(lambda: chunk_processes(os.getpid()), 30)
        (first,) = chunk_processes(os.getpid())
        kill(first)
        job, _ = submit_job(
            store, runner, parse_spec(load_example("geometry--table2.1-unmodified-spur"))
        )
        assert wait_status(store, job.id) == "succeeded"
        assert first not in chunk_processes(os.getpid())
    finally:
        runner.shutdown()


def test_pool_processes_run_at_the_configured_niceness(tmp_path: Path) -> None:
    """``GEARVIB_WORKER_NICE=7``: each pool process, and the one replacing a killed process,
    runs 7 niceness levels below the service, which keeps its own."""
    base = os.getpriority(os.PRIO_PROCESS, 0)
    with embedded_service(tmp_path, 2, GEARVIB_WORKER_NICE="7") as (service, _):
        assert service.process is not None
        pid = service.process.pid
        assert niceness(pid) == base
        first = chunk_processes(pid)
        wait_for(lambda: all(niceness(p) == min(base + 7, 19) for p in first), 30, service.log)
        kill(first[0])
        wait_for(lambda: len(set(chunk_processes(pid)) - set(first)) == 1, 60, service.log)
        (fresh,) = set(chunk_processes(pid)) - set(first)
        wait_for(lambda: niceness(fresh) == min(base + 7, 19), 30, service.log)
