"""The chaos soak sized for CI (tests/chaos_driver.py; the long run is bench/bench_chaos.py): the
API and two Celery nodes on a private append-only redis-server and a fresh PostgreSQL database;
client threads submit distinct jobs and follow them while a pool process is killed every few
seconds, a node is killed and replaced, Redis is restarted and the API is restarted. Every job
ends as expected, every result equals an in-process run, and the store holds each job once
(a job submitted while Redis restarts is accepted and sent once Redis is back)."""

import json
from pathlib import Path

import pytest
from chaos_driver import chaos_specs, run_chaos
from sqlalchemy import create_engine, select

from gearvib.jobs.inline import run_job_inline
from gearvib.jobs.store import finite_json, jobs

JOBS, CLIENTS = 48, 8
SCHEDULE = ["node", "redis", "api"]
POOL_KILL_EVERY_S = 4.0
SUBMIT_EVERY_S = 8.0
"""Each client's six jobs are spread over about 48 s, longer than the schedule of faults takes
(three big faults between pool kills 4 s apart, each with its recovery), however fast the
machine runs the jobs."""


@pytest.mark.distributed
def test_every_job_survives_the_faults_once_and_equals_an_in_process_run(
    tmp_path: Path, postgres_url: str
) -> None:
    specs = chaos_specs(JOBS, cancel_every=12, numerical_every=9)
    report = run_chaos(
        tmp_path,
        postgres_url,
        specs,
        CLIENTS,
        SCHEDULE,
        POOL_KILL_EVERY_S,
        timeout_s=600,
        submit_every_s=SUBMIT_EVERY_S,
    )
    print("\n".join(report.lines()))
    assert sorted(set(report.faults)) == sorted(
        {
            "pool process killed (replaced)",
            "node killed (new node serving)",
            "Redis restarted (health ok)",
            "API restarted (health ok)",
        }
    ), "every kind of fault was injected"
    unexpected = {
        number: report.finals.get(job_id)
        for number, job_id in report.ids.items()
        if report.finals.get(job_id)
        not in (("succeeded", "cancelled") if specs[number]["_cancel"] else ("succeeded",))
    }
    assert len(report.ids) == JOBS and not unexpected, f"jobs not ending as expected {unexpected}"
    engine = create_engine(postgres_url)
    with engine.connect() as connection:
        stored = connection.execute(select(jobs.c.id)).scalars().all()
    engine.dispose()
    assert sorted(stored) == sorted(report.ids.values()) and len(stored) == JOBS, "stored once"
    for number, job_id in report.ids.items():
        if report.finals[job_id] == "succeeded":
            body = {key: value for key, value in specs[number].items() if key != "_cancel"}
            expected = json.loads(json.dumps(finite_json(run_job_inline(body)), allow_nan=False))
            assert report.results[job_id] == expected, f"job {number} differs from in-process"
