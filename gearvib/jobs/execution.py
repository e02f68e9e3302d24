"""Running chunks of stored jobs, wherever they run (local pool process or Celery worker)."""

import logging
import time
import traceback

from gearvib.analyses import REGISTRY
from gearvib.analyses.base import JobCancelled
from gearvib.analyses.result_source import use_result_source
from gearvib.config import get_settings
from gearvib.jobs.result_reuse import StoreResultSource
from gearvib.jobs.spec import parse_spec
from gearvib.jobs.status import TERMINAL
from gearvib.jobs.store import JobStore

log = logging.getLogger(__name__)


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


def execute_chunk(store: JobStore, job_id: str, idx: int) -> None:
    """Run chunk ``idx`` of ``job_id``; the process finishing the last chunk assembles.

    Safe to call twice for the same chunk (a redelivered Celery task): a finished chunk is not
    counted again and only one caller assembles.
    """
    job = store.get_job(job_id)
    if job is None or job.status in TERMINAL or idx not in store.pending_chunks(job_id):
        return
    spec = parse_spec(job.spec)
    analysis = REGISTRY[spec.analysis]
    design, options = spec.design, spec.options
    store.start_chunk(job_id, idx)
    progress = StoreProgress(store, job_id, idx, get_settings().progress_interval_s)
    try:
        with use_result_source(StoreResultSource(store)):
            output = analysis.run_chunk(design, options, store.chunk_descriptor(job_id, idx), progress)
        if store.complete_chunk(job_id, idx, output) and store.claim_assembly(job_id):
            result = analysis.assemble(design, options, store.chunk_results(job_id))
            store.finish_job(job_id, result.model_dump(mode="json"))
    except JobCancelled:
        log.info("job %s chunk %d stopped: cancelled", job_id, idx)
    except Exception as error:  # noqa: BLE001 - any solver failure is the job's failure
        log.error("job %s chunk %d failed\n%s", job_id, idx, traceback.format_exc())
        store.fail_job(job_id, f"{type(error).__name__}: {error}")
