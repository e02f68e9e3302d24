"""The embedded runner: chunks run in a local process pool against the job store."""

import logging
import multiprocessing
from concurrent.futures import Future, ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from typing import Any

from gearvib.jobs.execution import execute_chunk
from gearvib.jobs.store import JobStore

log = logging.getLogger(__name__)
_process_store: JobStore | None = None


def _run_chunk(store_url: str, job_id: str, idx: int) -> None:
    global _process_store
    if _process_store is None or _process_store.url != store_url:
        _process_store = JobStore(store_url)
    execute_chunk(_process_store, job_id, idx)


class LocalRunner:
    """Runs chunks in ``workers`` spawned processes; resumes unfinished jobs on start."""

    name = "embedded"

    def __init__(self, store: JobStore, workers: int) -> None:
        self.store = store
        self.workers = workers
        self._pool = self._new_pool()

    def _new_pool(self) -> ProcessPoolExecutor:
        # spawn, not fork: the service process runs threads (uvicorn) that fork would copy.
        context = multiprocessing.get_context("spawn")
        return ProcessPoolExecutor(max_workers=self.workers, mp_context=context)

    def submit(self, job_id: str, chunk_indices: list[int]) -> None:
        """Queue the chunks on the pool (a new pool if a crashed worker broke the old one)."""
        for idx in chunk_indices:
            try:
                future = self._pool.submit(_run_chunk, self.store.url, job_id, idx)
            except BrokenProcessPool:
                self._pool = self._new_pool()
                future = self._pool.submit(_run_chunk, self.store.url, job_id, idx)
            future.add_done_callback(self._report_crash(job_id, idx))

    def resume(self) -> None:
        """Restart the pending chunks of jobs left queued or running by an earlier process."""
        for job_id in self.store.unfinished_jobs():
            self.submit(job_id, self.store.pending_chunks(job_id))

    def health(self) -> dict[str, Any]:
        """The pool is in-process: healthy while it accepts work."""
        return {"mode": self.name, "ok": True, "workers": self.workers}

    def shutdown(self) -> None:
        """Stop the pool, cancelling chunks that have not started."""
        self._pool.shutdown(wait=False, cancel_futures=True)

    def _report_crash(self, job_id: str, idx: int) -> Any:
        def callback(future: Future[None]) -> None:
            if future.cancelled():
                return
            error = future.exception()
            if error is not None:
                log.error("chunk %d of job %s crashed its worker: %s", idx, job_id, error)
                self.store.fail_job(job_id, f"worker process failed: {error}")

        return callback
