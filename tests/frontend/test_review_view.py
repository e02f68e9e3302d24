"""The review view: check table with pass/fail, measured-vs-limit bars, baseline comparison and
the changes table, each against the API's result."""

from typing import Any

import httpx
import pytest
from frontend.browser_support import missing_panels, plot, run_through_ui, wait_for_view
from support import load_example, wait_for_job

from gearvib.schemas.review_analysis import ReviewOptions


def open_review(dashboard: Any, example: str) -> dict[str, Any]:
    """Run ``example`` through the API, open its job in the dashboard; the result."""
    with httpx.Client(base_url=dashboard.url, timeout=30) as http:
        job = http.post("/api/v1/jobs", json=load_example(example)).json()
        assert wait_for_job(http, job["id"], timeout_s=120)["status"] == "succeeded"
        result: dict[str, Any] = http.get(f"/api/v1/jobs/{job['id']}/result").json()
    page = dashboard.page
    page.goto(f"{dashboard.url}/#job={job['id']}")
    page.reload()
    page.wait_for_selector("#result-view[data-state=rendered]", timeout=60_000)
    assert page.get_attribute("#result-view", "data-analysis") == "review"
    assert missing_panels(page) == []
    return result


def table_rows(page: Any, table: str) -> list[list[str]]:
    return page.eval_on_selector_all(
        f"#result-view table[data-table={table}] tbody tr",
        "rows => rows.map(r => Array.from(r.cells).map(c => c.textContent))",
    )


def test_review_view_with_comparison(dashboard: Any) -> None:
    result = open_review(dashboard, "review--compare-misaligned-helical")
    page = dashboard.page
    rows = table_rows(page, "checks")
    assert [r[0] for r in rows] == [e["name"] for e in result["checks"]]
    assert [r[1] for r in rows] == ["pass" if e["passed"] else "FAIL" for e in result["checks"]]
    assert "FAIL" in page.text_content("#result-view .panel[data-panel=checks] h4")
    bars = plot(page, "measured-vs-limit")
    measured = next(t for t in bars["traces"] if t["name"] == "measured")
    assert measured["y"] == pytest.approx(
        [e["measured"] / e["limit"] for e in result["checks"]], rel=1e-12
    )
    comparison = plot(page, "comparison")
    baseline = next(t for t in comparison["traces"] if t["name"] == "baseline")
    assert baseline["y"] == pytest.approx(
        [e["measured"] / e["limit"] for e in result["baseline"]["checks"]], rel=1e-12
    )
    changes = table_rows(page, "changes")
    assert len(changes) == len(result["comparison"]["changes"]) > 0
    assert (
        sum(r[2] == "REGRESSION" for r in changes) == len(result["comparison"]["regressions"]) > 0
    )
    dashboard.screenshot("review-compare")


def test_review_view_without_baseline(dashboard: Any) -> None:
    result = open_review(dashboard, "review--table5.1-p4")
    page = dashboard.page
    assert len(table_rows(page, "checks")) == len(result["checks"])
    assert page.locator("#result-view .panel[data-panel=comparison]").count() == 0
    assert page.locator("#result-view .panel[data-panel=changes]").count() == 0
    assert plot(page, "measured-vs-limit")["ytitle"] == "measured / limit [–]"


def test_review_example_runs_from_the_dashboard(dashboard: Any) -> None:
    page = dashboard.page
    job_id = run_through_ui(page, "review--table5.1-p4", force=True)
    wait_for_view(page, job_id)
    spec = httpx.get(f"{dashboard.url}/api/v1/jobs/{job_id}/spec").json()
    example = load_example("review--table5.1-p4")["options"]
    assert ReviewOptions.model_validate(spec["options"]) == ReviewOptions.model_validate(example)
    assert [r[1] for r in table_rows(page, "checks")] == ["pass", "pass", "pass"]
