"""Celery tasks: one task runs one chunk of a stored job."""

from functools import cache

from gearvib.config import get_settings
from gearvib.jobs.execution import execute_chunk
from gearvib.jobs.store import JobStore
from worker.celery_app import TASK_RUN_CHUNK, celery_app


@cache
def _store() -> JobStore:
    return JobStore(get_settings().job_store_url)


@celery_app.task(name=TASK_RUN_CHUNK)
def run_chunk(job_id: str, idx: int) -> None:
    """Run chunk ``idx`` of job ``job_id``; state and result go to the job store."""
    execute_chunk(_store(), job_id, idx)
