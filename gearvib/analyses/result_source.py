"""Where an analysis that builds on other analyses (``review``) gets their results.

Inside a stored job the chunk's executor installs a source backed by the job store, so a result
computed before under the same idempotency hash is reused instead of recomputed; in a plain
library or ``gearvib run`` call, the default source computes in-process.
"""

from collections.abc import Iterator
from contextlib import contextmanager
from contextvars import ContextVar
from dataclasses import dataclass
from typing import Any, Protocol

from gearvib.analyses.base import Progress, no_progress


@dataclass(frozen=True)
class SourcedResult:
    """One analysis result and where it came from (``job_id`` None when not stored)."""

    result: dict[str, Any]
    job_id: str | None
    reused: bool


class ResultSource(Protocol):
    """Results of job specs (``{"analysis", "design", "options"}``) and of stored jobs."""

    def result(self, spec: dict[str, Any], progress: Progress = no_progress) -> SourcedResult:
        """The result of ``spec``, reused when possible."""

    def job_result(self, job_id: str) -> SourcedResult:
        """The result of the stored job ``job_id``; LookupError when it has none."""


class InlineResultSource:
    """Computes every spec in this process; knows no stored jobs."""

    def result(self, spec: dict[str, Any], progress: Progress = no_progress) -> SourcedResult:
        """Validate and run ``spec`` in-process."""
        from gearvib.jobs.inline import run_spec_inline
        from gearvib.jobs.spec import parse_spec

        return SourcedResult(run_spec_inline(parse_spec(spec), progress), None, False)

    def job_result(self, job_id: str) -> SourcedResult:
        """There is no store: every job id is unknown."""
        raise LookupError(f"job {job_id!r}: no job store is available to this run")


_current: ContextVar[ResultSource | None] = ContextVar("gearvib_result_source", default=None)


def current_result_source() -> ResultSource:
    """The source installed by the caller, in-process computation by default."""
    return _current.get() or InlineResultSource()


@contextmanager
def use_result_source(source: ResultSource) -> Iterator[None]:
    """Install ``source`` for the analyses run inside the ``with`` block."""
    token = _current.set(source)
    try:
        yield
    finally:
        _current.reset(token)
