"""Celery tasks: one task runs one chunk of a stored job."""

import os
from functools import cache
from typing import Any

from billiard.exceptions import SoftTimeLimitExceeded, TimeLimitExceeded
from celery import signals

from gearvib.config import get_settings
from gearvib.jobs.execution import execute_chunk, hard_limit_error, lower_priority
from gearvib.jobs.store import JobStore
from worker.celery_app import TASK_RUN_CHUNK, celery_app


@cache
def _process_store(pid: int) -> JobStore:
    return JobStore(get_settings().job_store_url)


def _store() -> JobStore:
    """This process's store: a pool process forked from the node never shares its connections."""
    return _process_store(os.getpid())


@celery_app.task(name=TASK_RUN_CHUNK)
def run_chunk(job_id: str, idx: int) -> None:
    """Run chunk ``idx`` of job ``job_id``; state and result go to the job store."""
    execute_chunk(_store(), job_id, idx, time_limit_errors=(SoftTimeLimitExceeded,))


@signals.worker_process_init.connect
def _pool_process_start(**_: Any) -> None:
    """A pool process computes below the node (whose heartbeat renews its leases) in priority."""
    lower_priority()


@signals.task_failure.connect
def _hard_time_limit(
    sender: Any = None, exception: BaseException | None = None, args: Any = None, **_: Any
) -> None:
    """The worker killed a chunk's process at the hard limit: the chunk's job fails, naming it."""
    if (
        getattr(sender, "name", None) == TASK_RUN_CHUNK
        and isinstance(exception, TimeLimitExceeded)
        and args
    ):
        job_id, idx = args
        _store().fail_job(job_id, hard_limit_error(int(idx)))
