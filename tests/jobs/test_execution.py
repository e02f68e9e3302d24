"""Running a stored job's chunk in the calling process (gearvib/jobs/execution.py)."""

from datetime import UTC, datetime, timedelta
from pathlib import Path

import pytest
from sqlalchemy import update
from support import load_example

from gearvib.jobs.execution import execute_chunk
from gearvib.jobs.inline import run_job_inline
from gearvib.jobs.leases import Sweeper
from gearvib.jobs.spec import parse_spec
from gearvib.jobs.store import JobStore
from gearvib.jobs.store import chunks as chunks_table

EXAMPLE = "geometry--table2.1-modified-helical"


@pytest.mark.parametrize("assembling", [False, True])
def test_a_job_whose_last_chunk_finished_without_its_assembly_is_assembled_on_a_retry(
    tmp_path: Path, assembling: bool
) -> None:
    """The process that stored the last chunk died before claiming the assembly (the job stays
    running), or while assembling (the job stays assembling): the redelivered chunk assembles."""
    store = JobStore(f"sqlite:///{tmp_path / 'jobs.sqlite3'}")
    document = parse_spec(load_example(EXAMPLE)).model_dump(mode="json")
    job = store.create_job("geometry", document, "a" * 64, [{}])
    assert store.start_chunk(job.id, 0) == 1
    assert store.complete_chunk(job.id, 0, run_job_inline(load_example(EXAMPLE)))
    if assembling:
        assert store.claim_assembly(job.id)
    execute_chunk(store, job.id, 0)
    record = store.get_job(job.id)
    assert record is not None and record.status == "succeeded"
    assert store.job_result(job.id) == run_job_inline(load_example(EXAMPLE))


@pytest.mark.parametrize("assembling", [False, True])
def test_a_sweep_dispatches_a_job_left_unassembled_once_and_its_run_assembles_it(
    tmp_path: Path, assembling: bool
) -> None:
    """Nothing redelivers a done chunk when its node is lost after storing it: the lease sweep
    finds the job (every chunk done over a lease ago, not finished) and dispatches its chunk 0
    once, marked for REDISPATCH_LEASES leases; running that dispatch assembles the job."""
    store = JobStore(f"sqlite:///{tmp_path / 'jobs.sqlite3'}")
    document = parse_spec(load_example(EXAMPLE)).model_dump(mode="json")
    job = store.create_job("geometry", document, "a" * 64, [{}])
    store.start_chunk(job.id, 0)
    store.complete_chunk(job.id, 0, run_job_inline(load_example(EXAMPLE)))
    if assembling:
        store.claim_assembly(job.id)
    sent: list[tuple[str, list[int]]] = []
    sweeper = Sweeper(store, lambda job_id, chunks: sent.append((job_id, chunks)))
    sweeper.lease_s = 60.0
    assert sweeper.sweep() == [] and sent == [], "finished under a lease ago"
    with store.engine.begin() as connection:
        connection.execute(
            update(chunks_table).values(started_at=datetime.now(UTC) - timedelta(hours=1))
        )
    assert sweeper.sweep() == [(job.id, 0)] and sent == [(job.id, [0])]
    assert sweeper.sweep() == [] and len(sent) == 1, "dispatched once while marked"
    execute_chunk(store, job.id, 0)
    record = store.get_job(job.id)
    assert record is not None and record.status == "succeeded"
