"""JUnit XML of a review validates against the Ant/Jenkins JUnit schema and says what failed."""

import copy
from datetime import UTC, datetime
from pathlib import Path
from xml.etree import ElementTree as ET

import pytest
from review.xsd_subset import SchemaSubset
from support import load_example

from gearvib.analyses.result_source import SourcedResult, use_result_source
from gearvib.jobs.inline import run_job_inline
from gearvib.review.junit import render_junit

SCHEMA = SchemaSubset(Path(__file__).with_name("junit.xsd"))
DESIGN = load_example("pair-modes--table2.1-modified-helical")["design"]
CHECKS = [
    {
        "check": "transmission-error",
        "peak_to_peak_limit_um": 2.5,
        "name": "STE <2.5 µm & harmonics",
    },
    {"check": "twist-moment", "limit_percent_of_torque": 5.0},
]


@pytest.fixture(scope="module")
def review() -> dict:
    worse = copy.deepcopy(DESIGN)
    worse["relative_twist_deg"] = 0.05
    return run_job_inline(
        {
            "analysis": "review",
            "design": worse,
            "options": {"checks": CHECKS, "baseline_design": DESIGN},
        }
    )


def test_junit_validates_and_reports_each_check(review: dict) -> None:
    text = render_junit(review, datetime(2026, 1, 2, 3, 4, 5, tzinfo=UTC))
    suite = ET.fromstring(text)
    assert SCHEMA.errors(suite) == []
    assert (
        suite.get("tests") == "2"
        and suite.get("failures") == "1"
        and suite.get("timestamp") == "2026-01-02T03:04:05"
    )
    cases = suite.findall("testcase")
    assert [c.get("name") for c in cases] == ["STE <2.5 µm & harmonics", "twist-moment"]
    assert cases[0].find("failure") is None
    failure = cases[1].find("failure")
    assert failure is not None and failure.get("message") == review["checks"][1]["explanation"]
    assert failure.get("type") == "twist-moment" and "limit <= 5 % of torque" in (
        failure.text or ""
    )
    properties = {p.get("name"): p.get("value") for p in suite.iter("property")}
    assert properties["verdict"] == "fail" and properties["regressions"] == str(
        len(review["comparison"]["regressions"])
    )
    assert "REGRESSION" in (suite.findtext("system-out") or "")


def test_the_schema_check_catches_what_the_schema_forbids(review: dict) -> None:
    suite = ET.fromstring(render_junit(review))
    suite.attrib.pop("tests")
    suite.set("failures", "one")
    case = suite.find("testcase")
    assert case is not None
    ET.SubElement(case, "failure")
    ET.SubElement(case, "error", {"type": "x"})
    errors = SCHEMA.errors(suite)
    assert any("attribute tests is required" in e for e in errors)
    assert any("'one' is not a valid xs:int" in e for e in errors)
    assert any("attribute type is required" in e for e in errors)
    assert any("unexpected element error" in e for e in errors)
    reordered = ET.fromstring(render_junit(review))
    properties = reordered.find("properties")
    assert properties is not None
    reordered.remove(properties)
    reordered.append(properties)
    assert any("expected properties" in e for e in SCHEMA.errors(reordered))


class FailingSource:
    """A result source whose every computation fails (a diverged solver, a lost worker)."""

    def result(self, spec: dict, progress: object = None) -> SourcedResult:
        raise RuntimeError(f"{spec['analysis']} diverged")

    def job_result(self, job_id: str) -> SourcedResult:
        raise LookupError(job_id)


def test_a_check_that_cannot_be_evaluated_is_a_junit_error() -> None:
    spec = {
        "analysis": "review",
        "design": load_example("review--table5.1-p4")["design"],
        "options": {"checks": [{"check": "assembly"}]},
    }
    with use_result_source(FailingSource()):
        review = run_job_inline(spec)
    entry = review["checks"][0]
    assert review["verdict"] == "fail" and not entry["passed"] and entry["measured"] is None
    assert entry["explanation"] == "not evaluated: geometry failed: RuntimeError: geometry diverged"
    assert entry["analysis"] == "geometry" and entry["limit"] == 1e-6 and entry["unit"] == "deg"
    suite = ET.fromstring(render_junit(review))
    assert SCHEMA.errors(suite) == [] and (suite.get("errors"), suite.get("failures")) == ("1", "0")
    error = suite.find("testcase/error")
    assert error is not None and error.get("message") == entry["explanation"]
