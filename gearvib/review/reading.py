"""How a check reads the sub-analysis results it needs, and the verdict it returns.

A check names the analysis it needs in a job spec and reads it through a :class:`ResultSource`
its caller provides: the job layers provide one that reuses results from the job store by
idempotency hash inside a stored job and computes in-process otherwise. The review imports no
analysis and no job code.
"""

from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, Protocol

from pydantic import BaseModel

from gearvib.progress import Progress, no_progress
from gearvib.schemas.review_analysis import ResultOrigin

JSON = dict[str, Any]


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


def job_spec(analysis: str, design: BaseModel | JSON, options: JSON, **design_changes: Any) -> JSON:
    """The job spec of ``analysis`` on ``design`` (with ``design_changes`` applied)."""
    document = design.model_dump(mode="json") if isinstance(design, BaseModel) else dict(design)
    return {"analysis": analysis, "design": {**document, **design_changes}, "options": options}


@dataclass
class Reader:
    """Fetches job specs' results for one check and records where each came from."""

    source: ResultSource
    progress: Callable[[float, str], None]
    expected: int = 1
    origins: list[ResultOrigin] = field(default_factory=list)
    reading: str | None = None
    """The analysis being read, while a read is under way (names the culprit of a failure)."""

    def read(self, spec: JSON) -> tuple[JSON, ResultOrigin]:
        """The result of ``spec`` and its origin."""
        done = len(self.origins)

        def sub_progress(fraction: float, message: str = "") -> None:
            self.progress(
                min((done + fraction) / max(self.expected, done + 1), 1.0),
                f"{spec['analysis']}: {message}",
            )

        self.reading = spec["analysis"]
        sourced = self.source.result(spec, sub_progress)
        self.reading = None
        origin = ResultOrigin(
            analysis=spec["analysis"], job_id=sourced.job_id, reused=sourced.reused
        )
        self.origins.append(origin)
        return sourced.result, origin


@dataclass(frozen=True)
class Verdict:
    """What a check found: the deciding figure (against
    the check's limit), and why it passed or failed."""

    passed: bool
    measured: float | None
    origin: ResultOrigin | None
    explanation: str
    details: dict[str, float | int | str | bool | None] = field(default_factory=dict)
    natural_frequencies_Hz: list[float] = field(default_factory=list)
