"""The embedded runner: chunks run in a local process pool against the job store.

The pool is billiard's, the one Celery's prefork workers use: a process that dies mid-chunk
costs only that chunk (billiard replaces the process and reports ``WorkerLostError`` for the
chunk it held, which is then submitted again until ``GEARVIB_MAX_CHUNK_ATTEMPTS`` starts have
been used); at the soft time limit billiard raises ``SoftTimeLimitExceeded`` inside the chunk,
at the hard limit it kills the process and reports ``TimeLimitExceeded``. (A
``ProcessPoolExecutor`` would instead break every pending future, of every job, when one process
dies.)

The service process is the pool's node: its heartbeat thread renews the leases of the chunks its
processes run and dispatches again, onto the pool, chunks whose lease expired. On shutdown it
hands the running chunks back (their leases end) once the pool has stopped; they resume on the
next start.
"""

import logging
import signal
from typing import Any

import billiard
from billiard.exceptions import SoftTimeLimitExceeded, TimeLimitExceeded, WorkerLostError
from billiard.pool import Pool

from gearvib.config import get_settings
from gearvib.jobs.execution import (
    RunnerUnavailable,
    execute_chunk,
    hard_limit_error,
    lower_priority,
)
from gearvib.jobs.leases import Heartbeat
from gearvib.jobs.store import JobStore
from gearvib.logs import configure_logging

log = logging.getLogger(__name__)
LOST_WORKER_TIMEOUT_S = 1.0
"""How long billiard waits for a dead process's last result before it declares the chunk lost."""

_process_store: JobStore | None = None


def _start_process(store_url: str) -> None:
    global _process_store
    signal.signal(signal.SIGINT, signal.SIG_IGN)  # Ctrl-C stops the service, which stops us
    configure_logging()
    lower_priority()
    _process_store = JobStore(store_url)


def _run_chunk(job_id: str, idx: int) -> None:
    assert _process_store is not None
    execute_chunk(_process_store, job_id, idx, time_limit_errors=(SoftTimeLimitExceeded,))


class LocalRunner:
    """Runs chunks in ``workers`` spawned pool processes; resumes unfinished jobs on start."""

    name = "embedded"

    def __init__(self, store: JobStore, workers: int) -> None:
        settings = get_settings()
        self.store = store
        self.workers = workers
        self._stopping = False
        # spawn, not fork: the service process runs threads (uvicorn) that fork would copy.
        self._pool = Pool(
            processes=workers,
            initializer=_start_process,
            initargs=(store.url,),
            soft_timeout=settings.task_soft_time_limit_s,
            timeout=settings.task_hard_time_limit_s,
            lost_worker_timeout=LOST_WORKER_TIMEOUT_S,
            context=billiard.get_context("spawn"),
        )
        self._heartbeat = Heartbeat(store, self.name, workers, self.submit).start()

    def submit(self, job_id: str, chunk_indices: list[int]) -> None:
        """Queue the chunks on the pool."""
        if self._stopping:
            raise RunnerUnavailable(job_id, "the embedded runner is shutting down")
        for idx in chunk_indices:
            self._pool.apply_async(
                _run_chunk, (job_id, idx), error_callback=self._chunk_error(job_id, idx)
            )

    def resume(self) -> None:
        """Restart the pending chunks of jobs left queued or running by an earlier process."""
        for job_id in self.store.unfinished_jobs():
            self.submit(job_id, self.store.pending_chunks(job_id))

    def health(self) -> dict[str, Any]:
        """Healthy while the pool runs (it replaces dead processes itself)."""
        return {"mode": self.name, "ok": not self._stopping, "workers": self.workers}

    def shutdown(self) -> None:
        """Stop the pool and its processes, and hand back their running chunks (their leases
        end): unfinished chunks resume on the next start."""
        self._stopping = True
        self._pool.terminate()
        self._heartbeat.stop()

    def _chunk_error(self, job_id: str, idx: int) -> Any:
        def callback(info: Any) -> None:
            # billiard hands over an ExceptionInfo: ``type`` is the exception's class
            kind = getattr(info, "type", type(info))
            if self._stopping:
                log.info(
                    "job %s chunk %d stopped with the service: it resumes on the next start",
                    job_id,
                    idx,
                )
            elif issubclass(kind, WorkerLostError):
                log.error("job %s chunk %d: its worker process died", job_id, idx)
                self.submit(job_id, [idx])
            elif issubclass(kind, TimeLimitExceeded):
                log.error(
                    "job %s chunk %d passed the hard time limit: its process was killed",
                    job_id,
                    idx,
                )
                self.store.fail_job(job_id, hard_limit_error(idx))
            else:
                log.error("job %s chunk %d: the pool failed to run it: %s", job_id, idx, info)
                self.store.fail_job(job_id, f"worker process failed: {kind.__name__}")

        return callback
