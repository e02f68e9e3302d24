"""Running a job spec in the calling process, without a store (CLI ``gearvib run``, tests)."""

from contextlib import nullcontext
from typing import Any

from gearvib.analyses import REGISTRY
from gearvib.analyses.base import Progress, no_progress
from gearvib.analyses.result_source import (
    SourcedResult,
    result_source_installed,
    use_result_source,
)
from gearvib.jobs.spec import JobSpecBase, parse_spec


class InlineResultSource:
    """Computes every spec in this process; knows no stored jobs."""

    def result(self, spec: dict[str, Any], progress: Progress = no_progress) -> SourcedResult:
        """Validate and run ``spec`` in-process."""
        return SourcedResult(run_spec_inline(parse_spec(spec), progress), None, False)

    def job_result(self, job_id: str) -> SourcedResult:
        """There is no store: every job id is unknown."""
        raise LookupError(f"job {job_id!r}: no job store is available to this run")


def run_spec_inline(spec: JobSpecBase, progress: Progress = no_progress) -> dict[str, Any]:
    """Plan, run every chunk in turn, assemble; the result as a JSON dict.

    ``spec`` must carry its design (not a ``design_id``). Sub-analyses (of a review) are read
    through the result source the caller installed, computed in-process when there is none.
    """
    analysis = REGISTRY[spec.analysis]
    design, options = spec.design, spec.options
    installed = result_source_installed()
    with nullcontext() if installed else use_result_source(InlineResultSource()):
        analysis.check(design, options)
        descriptors = analysis.plan(design, options)
        outputs = []
        for index, descriptor in enumerate(descriptors):

            def chunk_progress(fraction: float, message: str = "", index: int = index) -> None:
                progress((index + fraction) / len(descriptors), message)

            outputs.append(analysis.run_chunk(design, options, descriptor, chunk_progress))
        return analysis.assemble(design, options, outputs).model_dump(mode="json")


def run_job_inline(document: dict[str, Any]) -> dict[str, Any]:
    """Validate a job spec document and run it in-process; the result as a JSON dict."""
    return run_spec_inline(parse_spec(document))
