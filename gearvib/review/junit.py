"""JUnit XML of a review: one testsuite, one testcase per check, ``<failure>`` when it failed
(``<error>`` when it could not be evaluated).

The layout follows the Apache Ant JUnit schema that CI systems (Jenkins, GitLab, GitHub
reporters) read: ``properties``, ``testcase``…, ``system-out``, ``system-err`` in that order.
"""

from datetime import UTC, datetime
from typing import Any
from xml.etree import ElementTree as ET

from gearvib.schemas.review_analysis import CheckEntry, ReviewResult


def _figure(value: float | None) -> str:
    return "n/a" if value is None else f"{value:.6g}"


def _origin(entry: CheckEntry) -> str:
    jobs = ", ".join(
        f"{s.analysis} {s.job_id or '(not stored)'}{' reused' if s.reused else ''}"
        for s in entry.sources
    )
    return f"from {jobs}" if jobs else "no analysis read"


def _summary(review: ReviewResult) -> str:
    lines = [f"verdict: {review.verdict} ({review.passed} passed, {review.failed} failed)"]
    lines += [f"{'PASS' if e.passed else 'FAIL'} {e.name}: {e.explanation}" for e in review.checks]
    if review.comparison is not None:
        lines.append(f"regressions against the baseline: {len(review.comparison.regressions)}")
        lines += [f"REGRESSION {c.message}" for c in review.comparison.regressions]
    return "\n".join(lines) + "\n"


def render_junit(result: ReviewResult | dict[str, Any], timestamp: datetime | None = None) -> str:
    """The JUnit XML document (text, with an XML declaration) of a review result."""
    review = result if isinstance(result, ReviewResult) else ReviewResult.model_validate(result)
    when = (timestamp or datetime.now(UTC)).strftime("%Y-%m-%dT%H:%M:%S")
    errors = sum(bool(entry.details.get("error")) for entry in review.checks)
    suite = ET.Element(
        "testsuite",
        {
            "name": f"gearvib review: {review.design_name or review.design_kind}",
            "timestamp": when,
            "hostname": "gearvib",
            "tests": str(len(review.checks)),
            "failures": str(review.failed - errors),
            "errors": str(errors),
            "skipped": "0",
            "time": "0",
        },
    )
    properties = ET.SubElement(suite, "properties")
    values = {
        "verdict": review.verdict,
        "design_kind": review.design_kind,
        "design_name": review.design_name,
    }
    if review.comparison is not None and review.baseline is not None:
        values |= {
            "baseline": review.baseline.job_id or "design",
            "regressions": str(len(review.comparison.regressions)),
        }
    for name, value in values.items():
        ET.SubElement(properties, "property", {"name": name, "value": value})
    for entry in review.checks:
        case = ET.SubElement(
            suite,
            "testcase",
            {"name": entry.name, "classname": f"gearvib.review.{entry.check}", "time": "0"},
        )
        if not entry.passed:
            tag = "error" if entry.details.get("error") else "failure"
            failure = ET.SubElement(case, tag, {"message": entry.explanation, "type": entry.check})
            failure.text = (
                f"measured {_figure(entry.measured)} {entry.unit}, limit {entry.comparison} "
                f"{entry.limit:g} {entry.unit}; {_origin(entry)}"
            )
    ET.SubElement(suite, "system-out").text = _summary(review)
    ET.SubElement(suite, "system-err")
    ET.indent(suite)
    return (
        '<?xml version="1.0" encoding="UTF-8"?>\n' + ET.tostring(suite, encoding="unicode") + "\n"
    )
