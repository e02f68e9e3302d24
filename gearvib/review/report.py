"""The review report: entries in check order, the verdict, the baseline and the comparison."""

from typing import Literal

from gearvib.review.compare import compare
from gearvib.schemas.review_analysis import (
    BaselineReport,
    CheckEntry,
    CompareSettings,
    ReviewOptions,
    ReviewResult,
)


def verdict(entries: list[CheckEntry]) -> Literal["pass", "fail"]:
    """pass when every check passed."""
    return "pass" if all(entry.passed for entry in entries) else "fail"


def build_report(
    kind: str,
    name: str,
    entries: list[CheckEntry],
    options: ReviewOptions,
    baseline: BaselineReport | None,
) -> ReviewResult:
    """The result of ``review``; a comparison when there is a baseline."""
    failed = sum(not entry.passed for entry in entries)
    return ReviewResult(
        design_kind=kind,
        design_name=name,
        verdict=verdict(entries),
        passed=len(entries) - failed,
        failed=failed,
        checks=entries,
        baseline=baseline,
        comparison=compare(baseline.checks, entries, options.compare or CompareSettings())
        if baseline is not None
        else None,
    )
