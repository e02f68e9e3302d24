"""Running a job spec in the calling process, without a store (CLI ``gearvib run``, tests)."""

from typing import Any

from gearvib.analyses import REGISTRY
from gearvib.analyses.base import Progress, no_progress
from gearvib.jobs.spec import JobSpecBase, parse_spec


def run_spec_inline(spec: JobSpecBase, progress: Progress = no_progress) -> dict[str, Any]:
    """Plan, run every chunk in turn, assemble; the result as a JSON dict.

    ``spec`` must carry its design (not a ``design_id``).
    """
    analysis = REGISTRY[spec.analysis]
    design, options = spec.design, spec.options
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
