"""A result source backed by the job store: reuse by idempotency hash, record what is computed."""

from typing import Any

from gearvib.analyses.base import Progress, no_progress
from gearvib.analyses.result_source import SourcedResult
from gearvib.jobs.inline import run_spec_inline
from gearvib.jobs.spec import parse_spec, spec_hash
from gearvib.jobs.store import JobStore


class StoreResultSource:
    """Looks a spec up by its hash among succeeded jobs; computes and stores it otherwise.

    A computed result is stored as a succeeded job of its own, so the next review of the same
    design, and the dashboard, find it.
    """

    def __init__(self, store: JobStore) -> None:
        self.store = store

    def result(self, spec: dict[str, Any], progress: Progress = no_progress) -> SourcedResult:
        """The stored result of an identical job, or a fresh one (then stored); ``"force": true``
        in ``spec`` computes afresh."""
        parsed = parse_spec(spec)
        digest = spec_hash(parsed)
        job_id = None if parsed.force else self.store.find_succeeded_job(digest)
        if job_id is not None and (stored := self.store.job_result(job_id)) is not None:
            return SourcedResult(stored, job_id, True)
        result = run_spec_inline(parsed, progress)
        document = parsed.model_dump(mode="json", exclude={"design_id", "force"})
        return SourcedResult(
            result, self.store.record_job(parsed.analysis, document, digest, result), False
        )

    def job_result(self, job_id: str) -> SourcedResult:
        """The result of the stored job ``job_id``."""
        stored = self.store.job_result(job_id)
        if stored is None:
            raise LookupError(f"job {job_id!r} has no result in the store")
        return SourcedResult(stored, job_id, True)
