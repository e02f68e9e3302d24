"""Turning a job spec into a stored job and handing its chunks to a runner."""

import logging
from typing import Any, Protocol

from pydantic import ValidationError

from gearvib.analyses import REGISTRY
from gearvib.analyses.base import InputRuleError
from gearvib.jobs.execution import RunnerUnavailable
from gearvib.jobs.input_errors import ErrorList, rule_errors, validation_errors
from gearvib.jobs.spec import JobSpecBase, design_adapter, spec_hash, with_design
from gearvib.jobs.status import JobRecord
from gearvib.jobs.store import JobStore
from gearvib.logs import log_event

log = logging.getLogger(__name__)


class Runner(Protocol):
    """How chunks are carried to where they run (local pool or Celery)."""

    name: str

    def submit(self, job_id: str, chunk_indices: list[int]) -> None:
        """Start the given chunks of a stored job."""

    def health(self) -> dict[str, Any]:
        """``{"mode": ..., "ok": bool, ...}``."""


class InputErrors(ValueError):
    """Bad input found after schema validation, in the shared error shape."""

    def __init__(self, errors: ErrorList) -> None:
        super().__init__(errors)
        self.errors = errors


class UnknownDesign(LookupError):
    """A ``design_id`` that is not in the store."""


def resolve_design(spec: JobSpecBase, store: JobStore | None) -> JobSpecBase:
    """``spec`` with its ``design_id`` replaced by the stored design, validated for the analysis."""
    if spec.design_id is None:
        return spec
    record = store.get_design(spec.design_id) if store is not None else None
    if record is None:
        raise UnknownDesign(spec.design_id)
    try:
        design = design_adapter(spec.analysis).validate_python(record.body)
    except ValidationError as error:
        raise InputErrors(validation_errors(error, ("design_id",))) from error
    return with_design(spec, design)


def check_rules(spec: JobSpecBase) -> None:
    """Run the analysis's physical input rules; raises :class:`InputErrors`.

    Numbers so far out of physical range that the rules themselves overflow (a 1e300 mm tip
    diameter) are refused as bad input naming the design, not reported as a server error.
    """
    analysis = REGISTRY[spec.analysis]
    try:
        analysis.check(spec.design, spec.options)
    except InputRuleError as error:
        raise InputErrors(rule_errors(error)) from error
    except ArithmeticError as error:
        message = f"values out of the range the solver can handle ({type(error).__name__}: {error})"
        raise InputErrors(rule_errors(InputRuleError(("design",), message))) from error


def submit_job(store: JobStore, runner: Runner, spec: JobSpecBase) -> tuple[JobRecord, bool]:
    """Store and start a job; an identical earlier job is returned instead unless ``force``.
    A job the runner cannot take now (the broker is down) stays queued, saying so, and is
    dispatched by the lease sweep once the broker is back (:mod:`gearvib.jobs.leases`).

    Returns ``(job, created)``.
    """
    spec = resolve_design(spec, store)
    check_rules(spec)
    digest = spec_hash(spec)
    if not spec.force and (existing := store.find_job(digest)) is not None:
        return existing, False
    analysis = REGISTRY[spec.analysis]
    descriptors = analysis.plan(spec.design, spec.options)
    document = spec.model_dump(mode="json", exclude={"design_id", "force"})
    job = store.create_job(spec.analysis, document, digest, descriptors)
    try:
        runner.submit(job.id, list(range(len(descriptors))))
    except RunnerUnavailable as down:
        store.defer_dispatch(job.id, str(down))
        log_event(log, "job.dispatch_deferred", logging.WARNING, job_id=job.id, reason=str(down))
        job = store.get_job(job.id) or job
    return job, True
