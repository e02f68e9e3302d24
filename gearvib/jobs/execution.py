"""Running chunks of stored jobs, wherever they run (local pool process or Celery worker).

The limits every runner applies, and the messages a job fails with when one is reached:

- a chunk started more than ``GEARVIB_MAX_CHUNK_ATTEMPTS`` times was lost with its worker each
  time (the process died mid-chunk): the job fails instead of being retried forever;
- a chunk past ``GEARVIB_TASK_SOFT_TIME_LIMIT_S`` is interrupted inside its process (the runner
  raises one of ``time_limit_errors`` in it) and fails its job;
- a chunk past ``GEARVIB_TASK_HARD_TIME_LIMIT_S`` has its process killed by the runner.

A chunk runs under a lease (:mod:`gearvib.jobs.leases`): a start of a chunk another live process
holds is refused, so that a chunk dispatched twice runs once at a time. Each step is logged as an
event (:mod:`gearvib.logs`).
"""

import logging
import time
from typing import Any

from gearvib.analyses import REGISTRY
from gearvib.analyses.base import JobCancelled
from gearvib.analyses.result_source import use_result_source
from gearvib.config import get_settings
from gearvib.jobs.leases import owner_is_dead_here, process_owner
from gearvib.jobs.result_reuse import StoreResultSource
from gearvib.jobs.spec import parse_spec
from gearvib.jobs.status import TERMINAL
from gearvib.jobs.store import JobStore
from gearvib.logs import log_event

log = logging.getLogger(__name__)


class RunnerUnavailable(RuntimeError):
    """A runner could not accept the chunks of job ``job_id`` (e.g. the broker is down)."""

    def __init__(self, job_id: str, reason: str) -> None:
        super().__init__(reason)
        self.job_id = job_id


def soft_limit_error(idx: int) -> str:
    """Why a job failed whose chunk ``idx`` ran past the soft time limit."""
    seconds = get_settings().task_soft_time_limit_s
    return f"chunk {idx} exceeded the time limit of {seconds} s (GEARVIB_TASK_SOFT_TIME_LIMIT_S)"


def hard_limit_error(idx: int) -> str:
    """Why a job failed whose chunk ``idx`` ran past the hard time limit."""
    seconds = get_settings().task_hard_time_limit_s
    return (
        f"chunk {idx} exceeded the hard time limit of {seconds} s "
        "(GEARVIB_TASK_HARD_TIME_LIMIT_S): its worker process was killed"
    )


def lost_chunk_error(idx: int, losses: int) -> str:
    """Why a job failed whose chunk ``idx`` died with its worker process ``losses`` times."""
    limit = get_settings().max_chunk_attempts
    return (
        f"chunk {idx} was lost with its worker process {losses} times "
        f"(GEARVIB_MAX_CHUNK_ATTEMPTS={limit})"
    )


class StoreProgress:
    """Progress callback writing a chunk's progress to the store at most every ``interval_s``.

    Raises :class:`JobCancelled` once the job has been cancelled.
    """

    def __init__(self, store: JobStore, job_id: str, idx: int, interval_s: float) -> None:
        self.store, self.job_id, self.idx, self.interval_s = store, job_id, idx, interval_s
        self._last = 0.0

    def __call__(self, fraction: float, message: str = "") -> None:
        now = time.monotonic()
        if now - self._last < self.interval_s:
            return
        self._last = now
        if self.store.report_progress(self.job_id, self.idx, fraction, message):
            raise JobCancelled(self.job_id)


def execute_chunk(
    store: JobStore,
    job_id: str,
    idx: int,
    time_limit_errors: tuple[type[BaseException], ...] = (),
) -> None:
    """Run chunk ``idx`` of ``job_id``; the process finishing the last chunk assembles.

    Safe to call twice for the same chunk (a redelivered Celery task): a finished chunk is not
    counted again and only one caller assembles — except that a retry finding the job left
    assembling with every chunk done (its assembling process died) assembles it again, which
    gives the same result. ``time_limit_errors`` are the exceptions the runner raises in this
    process at the soft time limit.
    """
    job = store.get_job(job_id)
    if job is None or job.status in TERMINAL:
        return
    pending = store.pending_chunks(job_id)
    orphaned = job.status == "assembling" and not pending
    if idx not in pending and not orphaned:
        return
    spec = parse_spec(job.spec)
    analysis = REGISTRY[spec.analysis]
    design, options = spec.design, spec.options
    settings = get_settings()
    owner = process_owner()
    event: dict[str, Any] = {"job_id": job_id, "chunk": idx, "worker": owner}
    if not orphaned:
        attempt = _claim(store, job_id, idx, owner)
        if attempt is None:
            log_event(log, "chunk.skipped", reason="held under a live lease", **event)
            return
        event["attempt"] = attempt
        if attempt > settings.max_chunk_attempts:
            store.fail_job(job_id, lost_chunk_error(idx, attempt - 1))
            log_event(
                log, "job.failed", logging.ERROR, error=lost_chunk_error(idx, attempt - 1), **event
            )
            return
        log_event(log, "chunk.retried" if attempt > 1 else "chunk.started", **event)
    progress = StoreProgress(store, job_id, idx, settings.progress_interval_s)
    started = time.monotonic()
    try:
        with use_result_source(StoreResultSource(store)):
            if orphaned:
                log_event(log, "job.assembling_again", logging.WARNING, **event)
            else:
                output = analysis.run_chunk(
                    design, options, store.chunk_descriptor(job_id, idx), progress
                )
                last = store.complete_chunk(job_id, idx, output)
                log_event(log, "chunk.finished", duration_s=time.monotonic() - started, **event)
                if not (last and store.claim_assembly(job_id)):
                    return
            result = analysis.assemble(design, options, store.chunk_results(job_id))
            store.finish_job(job_id, result.model_dump(mode="json"))
            log_event(log, "job.finished", status="succeeded", analysis=spec.analysis, **event)
    except JobCancelled:
        log_event(log, "chunk.cancelled", **event)
    except Exception as error:  # any solver failure is the job's failure
        if _raised_by(error, (SystemExit,)):
            raise  # the process is being stopped (inside numba code): the chunk resumes later
        message = (
            soft_limit_error(idx)
            if _raised_by(error, time_limit_errors)
            else f"{type(error).__name__}: {error}"
        )
        duration = time.monotonic() - started
        log.error(
            "chunk.failed",
            exc_info=not _raised_by(error, time_limit_errors),
            extra={"fields": {**event, "duration_s": duration, "error": message}},
        )
        store.fail_job(job_id, message)
        log_event(log, "job.finished", logging.ERROR, status="failed", error=message, **event)


def _claim(store: JobStore, job_id: str, idx: int, owner: str) -> int | None:
    """Start chunk ``idx`` under a lease for ``owner``; None when a live process holds it.

    A holder that is a dead process of this machine (a pool process killed mid-chunk, whose
    chunk the runner redelivers at once) is taken over without waiting for its lease to end.
    """
    holder = store.lease_owner(job_id, idx)
    takeover = [holder] if holder is not None and owner_is_dead_here(holder) else []
    return store.start_chunk(job_id, idx, owner, get_settings().chunk_lease_s, takeover)


def _raised_by(error: BaseException | None, kinds: tuple[type[BaseException], ...]) -> bool:
    """True when ``error`` or an exception it was raised from or while handling is of ``kinds``.

    A limit signalled while compiled (numba) code runs surfaces as a ``SystemError`` whose
    context is the limit's exception.
    """
    while error is not None:
        if isinstance(error, kinds):
            return True
        error = error.__cause__ or error.__context__
    return False
