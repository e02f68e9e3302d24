"""No half-written result is ever served: readers polling while jobs finish see either no
result or the whole one, on SQLite and PostgreSQL. A chunk's result is written with its status,
a job's result with ``succeeded``, each in one UPDATE."""

import json
import threading
from pathlib import Path
from typing import Any

import pytest
from sqlalchemy import select

from gearvib.jobs.store import JobStore, chunks, jobs

JOB_COUNT = 10
CHUNKS = 3


def chunk_result(job: int, idx: int) -> dict[str, Any]:
    return {"job": job, "idx": idx, "values": [job + idx + 1e-3 * i for i in range(4_000)]}


def job_result(job: int) -> dict[str, Any]:
    return {"job": job, "rows": [chunk_result(job, idx)["values"] for idx in range(CHUNKS)]}


@pytest.fixture(params=["sqlite", "postgres"])
def store(request: pytest.FixtureRequest, tmp_path: Path) -> Any:
    url = (
        f"sqlite:///{tmp_path / 'jobs.sqlite3'}"
        if request.param == "sqlite"
        else request.getfixturevalue("postgres_url")
    )
    store = JobStore(url)
    yield store
    store.engine.dispose()


def test_readers_never_see_part_of_a_result(store: JobStore) -> None:
    created: list[str] = []
    number: dict[str, int] = {}
    problems: list[str] = []
    seen: dict[str, int] = {"unfinished": 0, "succeeded": 0, "chunk results": 0}
    done = threading.Event()

    def write() -> None:
        try:
            for k in range(JOB_COUNT):
                job = store.create_job(
                    "geometry", {"k": k}, f"{k:064d}", [{"i": i} for i in range(CHUNKS)]
                )
                number[job.id] = k
                created.append(job.id)
                for idx in range(CHUNKS):
                    store.start_chunk(job.id, idx)
                    store.complete_chunk(job.id, idx, chunk_result(k, idx))
                if not store.claim_assembly(job.id):
                    problems.append(f"job {k}: assembly not claimed")
                store.finish_job(job.id, job_result(k))
        finally:
            done.set()

    def read() -> None:
        while not done.is_set():
            for job_id in created:
                k = number[job_id]
                record = store.get_job(job_id)
                # what GET /result does: status first, then the text
                if record is not None and record.status == "succeeded":
                    text = store.job_result_text(job_id)
                    if text is None or json.loads(text) != job_result(k):
                        problems.append(f"job {k}: succeeded with a missing or partial result")
                    seen["succeeded"] += 1
                with store.engine.connect() as connection:
                    status, text = connection.execute(
                        select(jobs.c.status, jobs.c.result).where(jobs.c.id == job_id)
                    ).one()
                    parts = connection.execute(
                        select(chunks.c.idx, chunks.c.status, chunks.c.result).where(
                            chunks.c.job_id == job_id
                        )
                    ).all()
                if (status == "succeeded") != (text is not None):
                    problems.append(
                        f"job {k}: status {status} with result {'set' if text else 'unset'}"
                    )
                if status != "succeeded":
                    seen["unfinished"] += 1
                for idx, chunk_status, chunk_text in parts:
                    if chunk_text is None:
                        continue
                    seen["chunk results"] += 1
                    if chunk_status != "done" or json.loads(chunk_text) != chunk_result(k, idx):
                        problems.append(
                            f"job {k} chunk {idx}: {chunk_status} with a partial result"
                        )

    threads = [threading.Thread(target=write)] + [threading.Thread(target=read) for _ in range(2)]
    for thread in threads:
        thread.start()
    for thread in threads:
        thread.join(120)
    assert problems == []
    assert len(created) == JOB_COUNT and all(
        store.job_result(i) == job_result(number[i]) for i in created
    )
    assert seen["unfinished"] > 0 and seen["succeeded"] > 0 and seen["chunk results"] > 0, seen
