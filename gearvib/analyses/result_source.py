"""Which result source the analyses that build on other analyses (``review``) read through.

The job layers install one around a run: the chunk executor a source backed by the job store
(results computed before under the same idempotency hash are reused), ``gearvib run`` and
:func:`gearvib.jobs.inline.run_spec_inline` one that computes in-process. Outside any of them
there is nothing to read from.
"""

from collections.abc import Iterator
from contextlib import contextmanager
from contextvars import ContextVar
from typing import Any

from gearvib.analyses.base import Progress, no_progress
from gearvib.review.reading import ResultSource, SourcedResult

__all__ = [
    "NoResultSource",
    "ResultSource",
    "SourcedResult",
    "current_result_source",
    "result_source_installed",
    "use_result_source",
]


class NoResultSource:
    """The source outside every runner: it can neither compute nor read a job."""

    def result(self, spec: dict[str, Any], progress: Progress = no_progress) -> SourcedResult:
        """LookupError: nothing can compute ``spec`` here."""
        raise LookupError(
            f"{spec.get('analysis')}: no result source is installed (run the job through "
            "gearvib.jobs, or install one with use_result_source)"
        )

    def job_result(self, job_id: str) -> SourcedResult:
        """LookupError: there is no job store."""
        raise LookupError(f"job {job_id!r}: no job store is available to this run")


_current: ContextVar[ResultSource | None] = ContextVar("gearvib_result_source", default=None)


def current_result_source() -> ResultSource:
    """The source installed by the caller; :class:`NoResultSource` when there is none."""
    return _current.get() or NoResultSource()


def result_source_installed() -> bool:
    """Whether a caller installed a source for the running code."""
    return _current.get() is not None


@contextmanager
def use_result_source(source: ResultSource) -> Iterator[None]:
    """Install ``source`` for the analyses run inside the ``with`` block."""
    token = _current.set(source)
    try:
        yield
    finally:
        _current.reset(token)
