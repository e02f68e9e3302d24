"""The job store on SQLite and on the machine's PostgreSQL: the same behaviour on both."""

import threading
from collections.abc import Iterator
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import pytest

from gearvib.jobs.store import JobStore


@pytest.fixture(params=["sqlite", "postgres"])
def store(request: pytest.FixtureRequest, tmp_path: Path) -> Iterator[JobStore]:
    if request.param == "sqlite":
        yield JobStore(f"sqlite:///{tmp_path / 'jobs.sqlite3'}")
    else:
        url = request.getfixturevalue("postgres_url")
        store = JobStore(url)
        yield store
        store.engine.dispose()


def test_design_round_trip(store: JobStore) -> None:
    record = store.create_design({"kind": "gear-pair", "name": "a", "x": 1})
    assert store.get_design(record.id).body == {"kind": "gear-pair", "name": "a", "x": 1}
    replaced = store.replace_design(record.id, {"kind": "gear-pair", "name": "b", "x": 2})
    assert replaced is not None and replaced.name == "b" and replaced.body["x"] == 2
    assert [d.id for d in store.list_designs()] == [record.id]
    assert store.delete_design(record.id) and store.get_design(record.id) is None
    assert not store.delete_design(record.id)
    assert store.replace_design("missing", {"kind": "gear-pair"}) is None


def test_chunks_aggregate_progress_and_assemble_once(store: JobStore) -> None:
    job = store.create_job("geometry", {"analysis": "geometry"}, "h" * 64, [{"i": 0}, {"i": 1}])
    assert job.status == "queued" and job.chunk_count == 2 and job.progress == 0
    store.start_chunk(job.id, 0)
    assert not store.report_progress(job.id, 0, 0.5, "half")
    running = store.get_job(job.id)
    assert running.status == "running" and running.progress == pytest.approx(0.25)
    assert not store.complete_chunk(job.id, 0, {"value": 0})
    assert store.complete_chunk(job.id, 1, {"value": 1})
    assert store.complete_chunk(job.id, 1, {"value": 99}), (
        "a redelivered chunk is not counted twice"
    )
    assert store.claim_assembly(job.id) and not store.claim_assembly(job.id)
    assert store.chunk_results(job.id) == [{"value": 0}, {"value": 1}]
    store.finish_job(job.id, {"answer": 42})
    done = store.get_job(job.id)
    assert done.status == "succeeded" and done.to_status().progress == 1.0
    assert store.job_result(job.id) == {"answer": 42}
    assert store.find_job("h" * 64).id == job.id


def test_cancel_and_failure_are_final(store: JobStore) -> None:
    job = store.create_job("geometry", {}, "c" * 64, [{}])
    cancelled = store.cancel_job(job.id)
    assert cancelled.status == "cancelled"
    assert store.report_progress(job.id, 0, 0.1, ""), "progress reports see the cancellation"
    store.fail_job(job.id, "late failure")
    assert store.get_job(job.id).status == "cancelled"
    assert store.find_job("c" * 64) is None
    other = store.create_job("geometry", {}, "d" * 64, [{}])
    store.fail_job(other.id, "ValueError: boom")
    failed = store.get_job(other.id)
    assert failed.status == "failed" and failed.error == "ValueError: boom"
    assert store.unfinished_jobs() == []


def test_results_are_stored_as_strict_json(store: JobStore) -> None:
    job = store.create_job("geometry", {}, "n" * 64, [{}])
    store.complete_chunk(job.id, 0, {"x": float("nan")})
    assert store.claim_assembly(job.id)
    store.finish_job(job.id, {"clearance": float("inf"), "values": [1.0, float("nan")]})
    assert store.job_result_text(job.id) == '{"clearance": null, "values": [1.0, null]}'


def test_a_cancel_during_assembly_is_not_overwritten(store: JobStore) -> None:
    job = store.create_job("geometry", {}, "e" * 64, [{}])
    store.complete_chunk(job.id, 0, {})
    assert store.claim_assembly(job.id)
    store.cancel_job(job.id)
    store.finish_job(job.id, {"late": True})
    ended = store.get_job(job.id)
    assert ended is not None and ended.status == "cancelled"
    assert store.job_result_text(job.id) is None


def test_status_reads_agree_with_the_job_record(store: JobStore) -> None:
    """A status poll's one statement (no spec) serves what the full record does, through a
    job's life; the list reads every job's progress in one statement too. Progress shares:
    0.5 of chunk 0 of 2 is 0.25; a share summing above 0.99 before success is served as 0.99."""
    job = store.create_job("geometry", {"analysis": "geometry"}, "s" * 64, [{}, {}])
    other = store.create_job("geometry", {"analysis": "geometry"}, "t" * 64, [{}])
    assert store.job_status("missing") is None and store.get_job("missing") is None
    store.start_chunk(job.id, 0)
    store.report_progress(job.id, 0, 0.5, "half")
    assert store.job_status(job.id).progress == pytest.approx(0.25)
    assert store.job_status(job.id) == store.get_job(job.id).to_status()
    store.complete_chunk(job.id, 0, {})
    store.complete_chunk(job.id, 1, {})
    store.claim_assembly(job.id)
    assembling = store.job_status(job.id)
    assert (assembling.status, assembling.progress) == ("running", 0.99)
    assert assembling == store.get_job(job.id).to_status()
    store.finish_job(job.id, {})
    assert store.job_status(job.id).progress == 1.0
    listed = store.list_jobs()
    assert [record.id for record in listed] == [other.id, job.id]
    assert [record.to_status() for record in listed] == [
        store.job_status(other.id),
        store.job_status(job.id),
    ]
    assert listed[1].spec == {"analysis": "geometry"}


def test_the_last_two_chunks_finishing_at_once_make_exactly_one_assembler(
    store: JobStore,
) -> None:
    """Two processes store a job's last two chunks at the same moment (a barrier releases
    both): exactly one learns the job is complete, in each of 20 trials. Under PostgreSQL's
    read-committed isolation each transaction would count the other's chunk as not done and
    neither would assemble, unless the job's row is locked first."""
    with ThreadPoolExecutor(2) as pool:
        for trial in range(20):
            job = store.create_job("geometry", {}, f"{trial:064d}", [{}, {}])
            barrier = threading.Barrier(2)

            def finish(idx: int, job_id: str = job.id, gate: threading.Barrier = barrier) -> bool:
                store.start_chunk(job_id, idx)
                gate.wait()
                return store.complete_chunk(job_id, idx, {"idx": idx})

            assert sorted(pool.map(finish, [0, 1])) == [False, True], f"trial {trial}"
