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
import os
import time
from dataclasses import dataclass
from typing import Any

from gearvib.analyses import REGISTRY
from gearvib.analyses.base import Analysis, JobCancelled
from gearvib.analyses.result_source import use_result_source
from gearvib.config import get_settings
from gearvib.jobs.leases import owner_is_dead_here, process_owner
from gearvib.jobs.result_reuse import StoreResultSource
from gearvib.jobs.spec import JobSpecBase, parse_spec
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


def lower_priority() -> None:
    """Add ``GEARVIB_WORKER_NICE`` to the niceness of this computing process (a pool process of
    either runner, at its start), so that what shares its machine — the API, the node's lease
    heartbeat, the store — gets the CPU first; when nothing else asks for the CPU the chunk
    runs as fast."""
    increment = get_settings().worker_nice
    if increment:
        os.nice(increment)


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


@dataclass(frozen=True)
class ChunkRun:
    """One attempt at chunk ``idx`` of a stored job, and the fields of its log events."""

    store: JobStore
    job_id: str
    idx: int
    spec: JobSpecBase
    orphaned: bool
    event: dict[str, Any]

    @property
    def analysis(self) -> Analysis:
        return REGISTRY[self.spec.analysis]


def execute_chunk(
    store: JobStore,
    job_id: str,
    idx: int,
    time_limit_errors: tuple[type[BaseException], ...] = (),
) -> None:
    """Run chunk ``idx`` of ``job_id``; the process finishing the last chunk assembles.

    Safe to call twice for the same chunk (a redelivered Celery task): a finished chunk is not
    counted again and only one caller assembles — except that a retry finding every chunk done
    and the job not finished (the process that finished the last chunk, or its assembler, died)
    assembles it, which gives the same result. ``time_limit_errors`` are the exceptions the
    runner raises in this process at the soft time limit.
    """
    run = _chunk_to_run(store, job_id, idx)
    if run is None or not (run.orphaned or _start(run)):
        return
    started = time.monotonic()
    try:
        with use_result_source(StoreResultSource(store)):
            if _compute(run, started):
                _assemble(run)
    except JobCancelled:
        log_event(log, "chunk.cancelled", **run.event)
    except Exception as error:  # any solver failure is the job's failure
        if _raised_by(error, (SystemExit,)):
            raise  # the process is being stopped (inside numba code): the chunk resumes later
        _fail(run, error, time.monotonic() - started, time_limit_errors)


def _chunk_to_run(store: JobStore, job_id: str, idx: int) -> ChunkRun | None:
    """The attempt to make, or None when the job has ended or the chunk is done."""
    job = store.get_job(job_id)
    if job is None or job.status in TERMINAL:
        return None
    pending = store.pending_chunks(job_id)
    orphaned = not pending and _assembly_left(store, job_id, job.status)
    if idx not in pending and not orphaned:
        return None
    event: dict[str, Any] = {"job_id": job_id, "chunk": idx, "worker": process_owner()}
    return ChunkRun(store, job_id, idx, parse_spec(job.spec), orphaned, event)


def _assembly_left(store: JobStore, job_id: str, status: str) -> bool:
    """Whether a job whose chunks are all done is left for this caller to assemble: its
    assembler died (``assembling``), or the process that finished the last chunk died before
    claiming the assembly (``running``; the claim makes this caller the one assembler)."""
    return status == "assembling" or (status == "running" and store.claim_assembly(job_id))


def _start(run: ChunkRun) -> bool:
    """Claim the chunk under a lease; False when a live process holds it or it has been lost
    with its worker too often (the job then fails)."""
    attempt = _claim(run.store, run.job_id, run.idx, run.event["worker"])
    if attempt is None:
        log_event(log, "chunk.skipped", reason="held under a live lease", **run.event)
        return False
    run.event["attempt"] = attempt
    if attempt > get_settings().max_chunk_attempts:
        error = lost_chunk_error(run.idx, attempt - 1)
        run.store.fail_job(run.job_id, error)
        log_event(log, "job.failed", logging.ERROR, error=error, **run.event)
        return False
    log_event(log, "chunk.retried" if attempt > 1 else "chunk.started", **run.event)
    return True


def _compute(run: ChunkRun, started: float) -> bool:
    """Compute and store the chunk (nothing for an orphaned assembly); True when this process
    is to assemble the job."""
    if run.orphaned:
        log_event(log, "job.assembling_again", logging.WARNING, **run.event)
        return True
    store, job_id, idx = run.store, run.job_id, run.idx
    progress = StoreProgress(store, job_id, idx, get_settings().progress_interval_s)
    descriptor = store.chunk_descriptor(job_id, idx)
    output = run.analysis.run_chunk(run.spec.design, run.spec.options, descriptor, progress)
    last = store.complete_chunk(job_id, idx, output)
    log_event(log, "chunk.finished", duration_s=time.monotonic() - started, **run.event)
    return last and store.claim_assembly(job_id)


def _assemble(run: ChunkRun) -> None:
    """Build the job's result from its chunks and store it."""
    design, options = run.spec.design, run.spec.options
    result = run.analysis.assemble(design, options, run.store.chunk_results(run.job_id))
    run.store.finish_job(run.job_id, result.model_dump(mode="json"))
    log_event(log, "job.finished", status="succeeded", analysis=run.spec.analysis, **run.event)


def _fail(
    run: ChunkRun,
    error: Exception,
    duration_s: float,
    time_limit_errors: tuple[type[BaseException], ...],
) -> None:
    """Fail the job with the chunk's error (the soft time limit named as such)."""
    timed_out = _raised_by(error, time_limit_errors)
    message = soft_limit_error(run.idx) if timed_out else f"{type(error).__name__}: {error}"
    log.error(
        "chunk.failed",
        exc_info=not timed_out,
        extra={"fields": {**run.event, "duration_s": duration_s, "error": message}},
    )
    run.store.fail_job(run.job_id, message)
    log_event(log, "job.finished", logging.ERROR, status="failed", error=message, **run.event)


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
