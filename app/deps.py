"""Dependencies injected into the routes."""

from typing import Annotated

from fastapi import Depends, Request

from app.errors import not_found
from gearvib.jobs.status import JobRecord
from gearvib.jobs.store import JobStore
from gearvib.jobs.submission import Runner


# Coroutines, so that FastAPI does not send these attribute reads to a thread of its pool.
async def _store(request: Request) -> JobStore:
    return request.app.state.store  # type: ignore[no-any-return]


async def _runner(request: Request) -> Runner:
    return request.app.state.runner  # type: ignore[no-any-return]


StoreDep = Annotated[JobStore, Depends(_store)]
RunnerDep = Annotated[Runner, Depends(_runner)]


def _existing_job(job_id: str, store: StoreDep) -> JobRecord:
    job = store.get_job(job_id)
    if job is None:
        raise not_found("job", job_id)
    return job


JobDep = Annotated[JobRecord, Depends(_existing_job)]
